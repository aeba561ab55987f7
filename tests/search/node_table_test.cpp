// The hashed key index against std::unordered_map under random assignments, re-assignments and
// lookups, through many incremental growths (lookups made while an old table is still draining).
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>
#include <vector>

#include "mhs/search/node_table.hpp"

namespace {

TEST(HashedKeyIndex, MatchesUnorderedMapThroughIncrementalGrowth) {
  std::mt19937_64 rng(3);
  mhs::detail::hashed_key_index<std::uint64_t, std::hash<std::uint64_t>> index;
  std::vector<std::uint64_t> keys; // node -> key, as the node table keeps them
  std::unordered_map<std::uint64_t, mhs::node_index> ref;
  for (int step = 0; step < 400000; ++step) {
    // Keys from a range a few times the number of steps: new ones mostly, repeats too.
    const std::uint64_t k = rng() % 1000000;
    if (rng() % 4 != 0) {
      // A new key goes in unchecked (the node table's add); a known one is re-pointed (replace).
      const auto n = static_cast<mhs::node_index>(keys.size());
      keys.push_back(k);
      if (ref.count(k)) index.assign(k, n, keys);
      else index.insert_absent(k, n);
      ref[k] = n;
    }
    const std::uint64_t probe = rng() % 1000000;
    const auto it = ref.find(probe);
    ASSERT_EQ(index.find(probe, keys), it == ref.end() ? mhs::no_node : it->second) << "step " << step;
  }
  for (const auto& [k, n] : ref)
    ASSERT_EQ(index.find(k, keys), n);
}

} // namespace
