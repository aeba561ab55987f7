// open_list against a reference ordered set under random pushes, key changes, erases and pops.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "mhs/search/monotone_open_list.hpp"
#include "mhs/search/open_list.hpp"
#include "mhs/search/radix_heap.hpp"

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

} // namespace
