// open_list against a reference ordered set under random pushes, key changes, erases and pops.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "mhs/search/open_list.hpp"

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

} // namespace
