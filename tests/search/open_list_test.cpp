// open_list against a reference ordered set under random pushes, key changes, erases and pops.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <random>
#include <set>

#include "mhs/search/monotone_open_list.hpp"
#include "mhs/search/open_list.hpp"
#include "mhs/search/page_buffer.hpp"
#include "mhs/search/radix_heap.hpp"
#include "mhs/search/zeroed_array.hpp"

namespace {

TEST(OpenList, MatchesReferenceUnderRandomOperations) {
  std::mt19937 rng(7);
  mhs::open_list<> heap;
  std::map<mhs::node_index, std::pair<double, double>> ref; // node -> (key, g)
  const auto best = [&] {
    auto it = ref.begin();
    for (auto j = ref.begin(); j != ref.end(); ++j) {
      const auto& [k, g] = j->second;
      if (k < it->second.first || (k == it->second.first && g > it->second.second)) it = j;
    }
    return it;
  };
  for (int step = 0; step < 20000; ++step) {
    const int op = static_cast<int>(rng() % 4);
    const auto n = static_cast<mhs::node_index>(rng() % 300);
    if (op <= 1) {
      // Negative and fractional values too: the heap orders by the keys' bit patterns.
      const double k = (static_cast<double>(rng() % 50) - 25.0) * 0.75;
      const double g = (static_cast<double>(rng() % 7) - 2.0) * 0.5;
      heap.push_or_update(n, k, g);
      ref[n] = {k, g};
    } else if (op == 2) {
      heap.erase(n);
      ref.erase(n);
    } else if (!ref.empty()) {
      const auto it = best();
      ASSERT_EQ(heap.min_key(), it->second.first);
      double second = std::numeric_limits<double>::infinity();
      for (auto j = ref.begin(); j != ref.end(); ++j)
        if (j != it) second = std::min(second, j->second.first);
      ASSERT_EQ(heap.second_key(), second);
      const auto top = heap.top();
      ASSERT_EQ(top.key(), it->second.first);
      ASSERT_EQ(top.g(), it->second.second); // ties broken the same way
      ref.erase(heap.pop());
    }
    ASSERT_EQ(heap.size(), ref.size());
    ASSERT_EQ(heap.contains(n), ref.count(n) == 1);
  }
}

TEST(OpenList, EmptyMinKeyIsInfinite) {
  mhs::open_list<> heap;
  EXPECT_TRUE(std::isinf(heap.min_key()));
}

TEST(RadixHeap, PopsInKeyOrderWhenKeysNeverFallBelowTheLastPop) {
  std::mt19937 rng(11);
  mhs::radix_heap<int> heap;
  std::multiset<double> ref;
  double last = 0;
  for (int step = 0; step < 50000; ++step) {
    if (ref.empty() || rng() % 3 != 0) {
      // Keys at or above the last popped one, with exact repeats and fractions.
      const double k = last + static_cast<double>(rng() % 40) * 0.25;
      heap.push(k, step);
      ref.insert(k);
    } else {
      ASSERT_DOUBLE_EQ(heap.min_key(), *ref.begin());
      const auto [k, v] = heap.pop();
      ASSERT_DOUBLE_EQ(k, *ref.begin());
      ref.erase(ref.begin());
      last = k;
      (void)v;
    }
    ASSERT_EQ(heap.size(), ref.size());
  }
}

TEST(MonotoneOpenList, MatchesReferenceWithDecreasingKeysAndErases) {
  std::mt19937 rng(5);
  mhs::monotone_open_list open;
  std::map<mhs::node_index, double> ref;
  double last = 0;
  for (int step = 0; step < 30000; ++step) {
    const auto n = static_cast<mhs::node_index>(rng() % 200);
    const int op = static_cast<int>(rng() % 5);
    if (op <= 2) {
      // A key change may lower a key, but never below the last popped (A*'s case).
      const double k = last + static_cast<double>(rng() % 30) * 0.5;
      open.push_or_update(n, k, 0.0);
      ref[n] = k;
    } else if (op == 3) {
      open.erase(n);
      ref.erase(n);
    } else if (!ref.empty()) {
      double least = ref.begin()->second;
      for (const auto& [m, k] : ref)
        least = std::min(least, k);
      ASSERT_DOUBLE_EQ(open.min_key(), least);
      const mhs::node_index got = open.pop();
      ASSERT_TRUE(ref.count(got));
      ASSERT_DOUBLE_EQ(ref[got], least);
      ref.erase(got);
      last = least;
    }
    ASSERT_EQ(open.size(), ref.size());
    ASSERT_EQ(open.empty(), ref.empty());
    ASSERT_EQ(open.contains(n), ref.count(n) == 1);
  }
}

TEST(MonotoneOpenList, ClearedListTakesLowKeysAgainAndForgetsItsNodes) {
  mhs::monotone_open_list open;
  for (mhs::node_index n = 0; n < 100; ++n)
    open.push_or_update(n, 1000.0 + n, 0.0);
  for (int i = 0; i < 40; ++i)
    EXPECT_EQ(open.pop(), static_cast<mhs::node_index>(i)); // the last key popped is now 1039
  open.clear();
  EXPECT_TRUE(open.empty());
  for (mhs::node_index n = 0; n < 100; ++n)
    EXPECT_FALSE(open.contains(n));
  // A reused engine's next query starts from keys below the last one popped before.
  open.push_or_update(7, 3.0, 0.0);
  open.push_or_update(5, 1.0, 0.0);
  open.push_or_update(9, 2.0, 0.0);
  EXPECT_EQ(open.pop(), 5u);
  EXPECT_EQ(open.pop(), 9u);
  EXPECT_EQ(open.pop(), 7u);
  EXPECT_TRUE(open.empty());
}

TEST(OpenList, SparseNodeIndicesAcrossAReservedRange) {
  mhs::open_list<> heap;
  heap.reserve_index(std::size_t{1} << 26); // a direct table's key bound: pages stay unmapped
  const mhs::node_index far[] = {(1u << 26) - 1, 3u, 1u << 20, 12345678u};
  double key = 4;
  for (const auto n : far)
    heap.push_or_update(n, key--, 0.0);
  for (const auto n : far)
    EXPECT_TRUE(heap.contains(n));
  EXPECT_FALSE(heap.contains(4u));
  EXPECT_EQ(heap.pop(), 12345678u);
  EXPECT_EQ(heap.pop(), 1u << 20);
  EXPECT_FALSE(heap.contains(1u << 20));
  heap.push_or_update(far[0], 0.5, 0.0); // a key change
  EXPECT_EQ(heap.pop(), far[0]);
  EXPECT_EQ(heap.pop(), 3u);
  EXPECT_TRUE(heap.empty());
}

TEST(ZeroedArray, ReadsZeroUntilWrittenAndKeepsValuesAsItGrows) {
  mhs::zeroed_array<std::uint32_t> a;
  EXPECT_EQ(a.size(), 0u);
  a.ensure(10);
  ASSERT_GE(a.size(), 11u);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], 0u);
  a[3] = 7;
  a[10] = 9;
  a.ensure(100000); // grows past doubling to the index asked for
  ASSERT_GE(a.size(), 100001u);
  EXPECT_EQ(a[3], 7u);
  EXPECT_EQ(a[10], 9u);
  EXPECT_EQ(a[99999], 0u);
  const mhs::zeroed_array<std::uint32_t> copy = a; // deep
  a[3] = 1;
  EXPECT_EQ(copy[3], 7u);
  EXPECT_EQ(copy.size(), a.size());
}

// Below the threshold the heap serves; from it on the buffer is mapped on its own, at a 2 MB
// boundary. Either way every element holds what was written, and a move hands the block over.
TEST(PageBuffer, HoldsWhatIsWrittenOnTheHeapAndMappedOnItsOwn) {
  using buffer = mhs::page_buffer<std::uint32_t>;
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1000},
                              mhs::huge_page_from / 4, std::size_t{3'000'000}}) {
    buffer b(n);
    ASSERT_EQ(b.size(), n);
    for (std::size_t i = 0; i < n; ++i)
      b[i] = static_cast<std::uint32_t>(i * 2654435761u);
#if defined(__linux__)
    if (n * sizeof(std::uint32_t) >= mhs::huge_page_from) {
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.data()) % mhs::huge_page, 0u) << n;
    }
#endif
    buffer moved(std::move(b));
    EXPECT_EQ(b.size(), 0u);
    EXPECT_EQ(b.data(), nullptr);
    buffer assigned(5);
    assigned = std::move(moved);
    ASSERT_EQ(assigned.size(), n);
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(assigned[i], static_cast<std::uint32_t>(i * 2654435761u)) << n << " at " << i;
  }
  buffer filled(mhs::huge_page_from, 7u); // mapped on its own, every element written
  for (std::size_t i = 0; i < filled.size(); ++i)
    ASSERT_EQ(filled[i], 7u) << i;
}

// A vector on page_allocator grows through heap blocks and mapped ones (from a huge page on)
// and keeps every element across each move from one to the next.
TEST(PageAllocator, AVectorKeepsItsElementsAsItGrowsFromTheHeapToMappedBlocks) {
  std::vector<std::uint64_t, mhs::page_allocator<std::uint64_t>> v;
  const std::size_t n = 3 * mhs::huge_page / sizeof(std::uint64_t);
  bool mapped_seen = false;
  for (std::size_t i = 0; i < n; ++i) {
    v.push_back(i * 0x9E3779B97F4A7C15ull);
    if (v.capacity() * sizeof(std::uint64_t) >= mhs::huge_page) {
#if defined(__linux__)
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % mhs::huge_page, 0u) << v.capacity();
#endif
      mapped_seen = true;
    }
  }
  EXPECT_TRUE(mapped_seen);
  for (std::size_t i = 0; i < n; ++i)
    ASSERT_EQ(v[i], i * 0x9E3779B97F4A7C15ull) << i;
  v.clear();
  v.shrink_to_fit(); // hands the mapped block back
  EXPECT_EQ(v.capacity(), 0u);
}

} // namespace
