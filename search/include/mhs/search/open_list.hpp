// An indexed d-ary min-heap of node indices with decrease-key (any key change, in fact).
// push / update / pop are O(d log_d n); contains and min_key are O(1). Ties on the primary key
// go to the entry with the larger g (deeper first), which cuts expansions on grids and tiles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "mhs/search/node_table.hpp"

namespace mhs {

template <class Cost, std::size_t Arity = 4> class open_list {
  static_assert(Arity >= 2, "mhs::open_list: arity must be at least 2");

public:
  /// 16 bytes for double keys, so a node's four children share one cache line. The tie-break
  /// is stored as float: it only orders entries of equal key, so rounding cannot break a bound.
  struct entry {
    Cost key; ///< priority, smaller first
    float g;  ///< tie-break, larger first
    node_index node;
  };

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  const entry& top() const { return heap_.front(); }

  /// Smallest key, or +infinity (max for integers) when empty.
  Cost min_key() const {
    if (heap_.empty()) {
      if constexpr (std::numeric_limits<Cost>::has_infinity)
        return std::numeric_limits<Cost>::infinity();
      else
        return std::numeric_limits<Cost>::max();
    }
    return heap_.front().key;
  }

  bool contains(node_index n) const { return n < pos_.size() && pos_[n] != absent; }

  /// Inserts n, or moves it to its new key if already present.
  void push_or_update(node_index n, Cost key, double g_value) {
    const auto g = static_cast<float>(g_value);
    if (n >= pos_.size()) pos_.resize(std::max<std::size_t>(n + 1, pos_.size() * 2), absent);
    if (pos_[n] == absent) {
      pos_[n] = static_cast<std::uint32_t>(heap_.size());
      heap_.push_back(entry{key, g, n});
      sift_up(heap_.size() - 1);
      return;
    }
    const std::size_t i = pos_[n];
    const entry old = heap_[i];
    heap_[i].key = key;
    heap_[i].g = g;
    if (before(heap_[i], old))
      sift_up(i);
    else
      sift_down(i);
  }

  node_index pop() {
    const node_index n = heap_.front().node;
    remove_at(0);
    return n;
  }

  void erase(node_index n) {
    if (contains(n)) remove_at(pos_[n]);
  }

  void clear() {
    for (const entry& e : heap_)
      pos_[e.node] = absent;
    heap_.clear();
  }

private:
  static constexpr std::uint32_t absent = std::numeric_limits<std::uint32_t>::max();

  static bool before(const entry& a, const entry& b) {
    return a.key < b.key || (a.key == b.key && a.g > b.g);
  }

  void place(std::size_t i, const entry& e) {
    heap_[i] = e;
    pos_[e.node] = static_cast<std::uint32_t>(i);
  }

  void remove_at(std::size_t i) {
    pos_[heap_[i].node] = absent;
    const entry last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    place(i, last);
    sift_up(i);
    sift_down(pos_[last.node]);
  }

  void sift_up(std::size_t i) {
    const entry e = heap_[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / Arity;
      if (!before(e, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }

  void sift_down(std::size_t i) {
    const entry e = heap_[i];
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t first = i * Arity + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t last = std::min(first + Arity, n);
      for (std::size_t c = first + 1; c < last; ++c)
        if (before(heap_[c], heap_[best])) best = c;
      if (!before(heap_[best], e)) break;
      place(i, heap_[best]);
      i = best;
    }
    place(i, e);
  }

  std::vector<entry> heap_;
  std::vector<std::uint32_t> pos_;
};

} // namespace mhs
