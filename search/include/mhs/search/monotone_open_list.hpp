// An open list for searches whose keys never fall below the last key popped: A* (weight 1) with
// a consistent heuristic, and Dijkstra. It keeps open_list's interface (push_or_update, pop,
// erase, min_key, contains) over a radix heap: a changed key is pushed again and the old entry
// is skipped when it surfaces. Push is O(1), pop amortised O(log of the key range); memory is
// read in sequence, which beats a d-ary heap's cache misses when millions of nodes are open.
// With keys that do fall (an inconsistent heuristic, weight > 1) the order is no longer exact:
// use open_list there. Equal keys pop last in, first out (deeper first, as open_list's
// tie-break on g usually picks).
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "mhs/search/node_table.hpp"
#include "mhs/search/radix_heap.hpp"

namespace mhs {

class monotone_open_list {
public:
  bool empty() const { return live_ == 0; }
  std::size_t size() const { return live_; }
  bool contains(node_index n) const { return n < key_.size() && key_[n] != absent; }

  void push_or_update(node_index n, double key, double /*g*/) {
    if (n >= key_.size()) key_.resize(std::max<std::size_t>(n + 1, key_.size() * 2), absent);
    if (key_[n] == absent) ++live_;
    key_[n] = key;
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

  void clear() {
    heap_.clear();
    std::fill(key_.begin(), key_.end(), absent);
    live_ = 0;
  }

private:
  static constexpr double absent = -1.0;

  /// Pops entries whose node has left the list or has since been given another key.
  void drop_stale() {
    for (auto e = heap_.top(); key_[e.second] != e.first; e = heap_.top())
      heap_.pop();
  }

  radix_heap<node_index> heap_;
  std::vector<double> key_; ///< the node's current key, or absent
  std::size_t live_ = 0;
};

} // namespace mhs
