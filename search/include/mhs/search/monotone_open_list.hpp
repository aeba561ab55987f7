// An open list for searches whose keys never fall below the last key popped: A* (weight 1) with
// a consistent heuristic, and Dijkstra. It keeps open_list's interface (push_or_update, pop,
// erase, min_key, contains) over a radix heap: a changed key is pushed again and the old entry
// is skipped when it surfaces. Push is O(1), pop amortised O(log of the key range); memory is
// read in sequence, which beats a d-ary heap's cache misses when millions of nodes are open.
// With keys that do fall (an inconsistent heuristic, weight > 1) the order is no longer exact:
// use open_list there. Equal keys pop last in, first out (deeper first, as open_list's
// tie-break on g usually picks).
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "mhs/search/node_table.hpp"
#include "mhs/search/radix_heap.hpp"
#include "mhs/search/zeroed_array.hpp"

namespace mhs {

class monotone_open_list {
public:
  bool empty() const { return live_ == 0; }
  std::size_t size() const { return live_; }
  bool contains(node_index n) const { return n < key_.size() && key_[n] != absent; }

  /// Sizes the key index for node indices below `bound` at once (see open_list::reserve_index).
  void reserve_index(std::size_t bound) { key_.reserve(bound); }

  void push_or_update(node_index n, double key, double /*g*/) {
    key_.ensure(n);
    if (key_[n] == absent) ++live_;
    key_[n] = code_of(key);
    heap_.push(key, n);
  }

  double min_key() {
    if (live_ == 0) return std::numeric_limits<double>::infinity();
    drop_stale();
    return heap_.min_key();
  }

  node_index pop() {
    drop_stale();
    const node_index n = heap_.pop().second;
    key_[n] = absent;
    --live_;
    return n;
  }

  void erase(node_index n) {
    if (!contains(n)) return;
    key_[n] = absent;
    --live_;
  }

  /// Empties the list, touching only the entries it holds.
  void clear() {
    while (!heap_.empty())
      key_[heap_.pop().second] = absent;
    heap_.clear(); // and forget the last key popped: the next query's keys start low again
    live_ = 0;
  }

private:
  static constexpr std::uint64_t absent = 0;
  /// A key's bits plus one: keys are never negative, so no key codes as `absent`.
  static std::uint64_t code_of(double key) { return std::bit_cast<std::uint64_t>(key + 0.0) + 1; }

  /// Pops entries whose node has left the list or has since been given another key.
  void drop_stale() {
    for (auto e = heap_.top(); key_[e.second] != code_of(e.first); e = heap_.top())
      heap_.pop();
  }

  radix_heap<node_index> heap_;
  zeroed_array<std::uint64_t> key_; ///< the node's current key's code, or absent
  std::size_t live_ = 0;
};

} // namespace mhs
