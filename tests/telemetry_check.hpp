// What any recorded telemetry (search/telemetry.hpp) must satisfy, whatever the domain: one name
// per queue; samples whose times and per-queue counts never fall, each with the heuristic values
// of a state (one per queue; a bidirectional search's states carry their own side's alone); a last sample whose counts are the search's expansions per queue; and, for each
// search that found a path, a queue in range for every state on it but the last.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "mhs/search/telemetry.hpp"

inline void expect_consistent_telemetry(const mhs::search_telemetry& t,
                                        const std::vector<std::uint64_t>& expansions_per_queue,
                                        const std::string& what, bool bidirectional = false) {
  ASSERT_EQ(t.queues.size(), expansions_per_queue.size()) << what;
  ASSERT_FALSE(t.expansions_over_time.empty()) << what;
  for (std::size_t k = 0; k < t.expansions_over_time.size(); ++k) {
    const auto& b = t.expansions_over_time[k];
    EXPECT_EQ(b.h.size(), bidirectional ? 1 : t.queues.size()) << what;
    if (k == 0) continue;
    const auto& a = t.expansions_over_time[k - 1];
    EXPECT_LE(a.time_ms, b.time_ms) << what;
    for (std::size_t q = 0; q < a.expansions.size(); ++q)
      EXPECT_LE(a.expansions[q], b.expansions[q]) << what;
  }
  auto last = t.expansions_over_time.back().expansions;
  last.resize(t.queues.size(), 0);
  EXPECT_EQ(last, expansions_per_queue) << what;
  ASSERT_FALSE(t.path_queues.empty()) << what;
  for (const auto& path : t.path_queues) {
    ASSERT_FALSE(path.empty()) << what;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      EXPECT_GE(path[k], 0) << what;
      EXPECT_LT(path[k], static_cast<int>(t.queues.size())) << what;
    }
  }
}
