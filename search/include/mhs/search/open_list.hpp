// An indexed d-ary min-heap of node indices with decrease-key (any key change, in fact).
// push / update / pop are O(d log_d n); contains and min_key are O(1). Ties on the key go to the
// entry with the larger g (deeper first), which cuts expansions on grids and tiles.
// Each entry's priority is kept as two unsigned integers whose order is the (key, -g) order, so
// comparing two entries is two integer compares combined without a branch: choosing the least of
// a node's children then costs no mispredicted jumps, which is most of a pop's time otherwise.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "mhs/search/node_table.hpp"
#include "mhs/search/zeroed_array.hpp"

namespace mhs {

template <std::size_t Arity = 4> class open_list {
  static_assert(Arity >= 2, "mhs::open_list: arity must be at least 2");

public:
  /// 16 bytes, so a node's four children share one cache line. The tie-break is the g value
  /// as a float: it only orders entries of equal key, so rounding cannot break a bound.
  struct entry {
    std::uint64_t rank; ///< the key's bits, mapped so that unsigned order is the key's order
    std::uint32_t tie;  ///< g's float bits, mapped so that unsigned order is descending g
    node_index node;

    double key() const { return std::bit_cast<double>(from_ordered(rank)); }
    float g() const { return std::bit_cast<float>(from_ordered(~tie)); }
  };

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  const entry& top() const { return heap_.front(); }

  /// Smallest key, or +infinity when empty.
  double min_key() const {
    return heap_.empty() ? std::numeric_limits<double>::infinity() : heap_.front().key();
  }

  /// The least key after the top's (the least of its children), or +infinity.
  double second_key() const {
    const std::size_t last = std::min(heap_.size(), Arity + 1);
    if (last < 2) return std::numeric_limits<double>::infinity();
    std::uint64_t least = heap_[1].rank;
    for (std::size_t c = 2; c < last; ++c)
      least = std::min(least, heap_[c].rank);
    return std::bit_cast<double>(from_ordered(least));
  }

  bool contains(node_index n) const { return n < pos_.size() && pos_[n] != 0; }

  /// Sizes the position index for node indices below `bound` at once (a direct node table's
  /// key bound), so that pages of it that no node uses are never mapped.
  void reserve_index(std::size_t bound) { pos_.reserve(bound); }

  /// Every entry, in heap order (for a scan over what is open).
  const std::vector<entry>& entries() const { return heap_; }

  /// Inserts n, or moves it to its new key if already present.
  void push_or_update(node_index n, double key, double g) {
    const entry e{to_rank(key), tie_of(static_cast<float>(g)), n};
    pos_.ensure(n);
    if (pos_[n] == 0) {
      heap_.push_back(e);
      sift_up(heap_.size() - 1, e);
      return;
    }
    const std::size_t i = pos_[n] - 1;
    if (before(e, heap_[i]))
      sift_up(i, e);
    else
      sift_down(i, e);
  }

  node_index pop() {
    const node_index n = heap_.front().node;
    remove_at(0);
    return n;
  }

  void erase(node_index n) {
    if (contains(n)) remove_at(pos_[n] - 1);
  }

  void clear() {
    for (const entry& e : heap_)
      pos_[e.node] = 0;
    heap_.clear();
  }

private:
  /// The order-preserving map from IEEE bits to an unsigned integer, and its inverse: negative
  /// values have every bit flipped, non-negative ones only the sign bit.
  template <class U> static U to_ordered(U bits) {
    constexpr U sign = U{1} << (8 * sizeof(U) - 1);
    return bits & sign ? ~bits : bits ^ sign;
  }
  template <class U> static U from_ordered(U r) {
    constexpr U sign = U{1} << (8 * sizeof(U) - 1);
    return r & sign ? r ^ sign : ~r;
  }
  // Adding zero makes -0 rank as +0.
  static std::uint64_t to_rank(double key) {
    return to_ordered(std::bit_cast<std::uint64_t>(key + 0.0));
  }
  static std::uint32_t tie_of(float g) {
    return ~to_ordered(std::bit_cast<std::uint32_t>(g + 0.0f));
  }

  static bool before(const entry& a, const entry& b) {
    return (a.rank < b.rank) | ((a.rank == b.rank) & (a.tie < b.tie));
  }

  void place(std::size_t i, const entry& e) {
    heap_[i] = e;
    pos_[e.node] = static_cast<std::uint32_t>(i + 1);
  }

  void remove_at(std::size_t i) {
    pos_[heap_[i].node] = 0;
    const entry last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    if (i > 0 && before(last, heap_[(i - 1) / Arity]))
      sift_up(i, last);
    else
      sift_down(i, last);
  }

  /// Places e at slot i or above it.
  [[gnu::always_inline]] void sift_up(std::size_t i, const entry& e) {
    while (i > 0) {
      const std::size_t parent = (i - 1) / Arity;
      if (!before(e, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }

  /// Places e at slot i or below it.
  void sift_down(std::size_t i, const entry& e) {
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t first = i * Arity + 1;
      if (first >= n) break;
      std::size_t best = first;
      if (Arity == 4 && first + 4 <= n) {
        // All four children: a tournament of pairs, two compares deep instead of three, and no
        // loop. Both ways pick the first of the least children.
        const std::size_t a = select(before(heap_[first + 1], heap_[first]), first + 1, first);
        const std::size_t b =
            select(before(heap_[first + 3], heap_[first + 2]), first + 3, first + 2);
        best = select(before(heap_[b], heap_[a]), b, a);
      } else {
        const std::size_t last = std::min(first + Arity, n);
        for (std::size_t c = first + 1; c < last; ++c)
          best = select(before(heap_[c], heap_[best]), c, best);
      }
      if (!before(heap_[best], e)) break;
      place(i, heap_[best]);
      i = best;
    }
    place(i, e);
  }

  /// `take ? a : b` by masking, which the compiler cannot turn back into a jump.
  static std::size_t select(bool take, std::size_t a, std::size_t b) {
    const std::size_t mask = std::size_t{0} - static_cast<std::size_t>(take);
    return (a & mask) | (b & ~mask);
  }

  std::vector<entry> heap_;
  zeroed_array<std::uint32_t> pos_; ///< each node's heap slot + 1, or 0 when it is not open
};

} // namespace mhs
