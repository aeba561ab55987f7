// A monotone priority queue (radix heap, Ahuja, Mehlhorn, Orlin and Tarjan 1990) for Dijkstra-like
// searches whose popped keys never decrease: every key pushed must be >= the last key popped.
// Keys are non-negative doubles, ordered by their bit patterns; an entry lives in the bucket of
// the highest bit in which it differs from the last popped key, so push is O(1) and a pop moves
// each entry down at most 64 times over its life. Memory is sequential, which is what makes it
// faster than a binary heap on tables of millions of cells. Equal keys pop last in, first out.
#pragma once

#include <array>
#include <bit>
#include <cassert>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "mhs/search/page_buffer.hpp"

namespace mhs {

template <class Value> class radix_heap {
public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  /// Adds (key, v); key >= the last popped key and not negative.
  void push(double key, Value v) {
    const std::uint64_t k = bits(key);
    assert(k >= last_ && "mhs::radix_heap: keys must not decrease below the last popped");
    buckets_[bucket_of(k)].push_back({k, v});
    ++size_;
  }

  /// The least key (the queue must not be empty).
  double min_key() { return top().first; }

  /// An entry of least key, the one pop() removes next (the queue must not be empty).
  std::pair<double, Value> top() {
    settle();
    const entry& e = buckets_[0].back();
    return {std::bit_cast<double>(e.key), e.value};
  }

  /// Removes and returns an entry of least key (the queue must not be empty).
  std::pair<double, Value> pop() {
    settle();
    const entry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return {std::bit_cast<double>(e.key), e.value};
  }

  void clear() {
    for (auto& b : buckets_)
      b.clear();
    size_ = 0;
    last_ = 0;
  }

private:
  struct entry {
    std::uint64_t key;
    Value value;
  };

  static std::uint64_t bits(double key) { return std::bit_cast<std::uint64_t>(key + 0.0); }
  /// A key below the last popped (a caller's broken promise) joins bucket 0: the order is then
  /// inexact, never undefined.
  std::size_t bucket_of(std::uint64_t k) const {
    return k <= last_ ? 0 : 64 - static_cast<std::size_t>(std::countl_zero(k ^ last_));
  }

  /// Makes bucket 0 hold the least key: the first non-empty bucket's least entry becomes the new
  /// reference, and the rest of that bucket moves to lower buckets.
  void settle() {
    if (!buckets_[0].empty()) return;
    std::size_t i = 1;
    while (buckets_[i].empty())
      ++i;
    std::uint64_t least = std::numeric_limits<std::uint64_t>::max();
    for (const entry& e : buckets_[i])
      least = e.key < least ? e.key : least;
    last_ = least;
    for (const entry& e : buckets_[i])
      buckets_[bucket_of(e.key)].push_back(e);
    buckets_[i].clear();
  }

  // Buckets grow to megabytes in a table of millions of cells, each block written whole.
  std::array<std::vector<entry, page_allocator<entry>>, 65> buckets_;
  std::size_t size_ = 0;
  std::uint64_t last_ = 0;
};

} // namespace mhs
