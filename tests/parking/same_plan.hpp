// Two plans that must be the same: status, KPIs other than time, and every sample bit for bit.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "mhs/parking/planner.hpp"

inline void expect_same_plan(const mhs::parking::plan_result& a, const mhs::parking::plan_result& b,
                             const std::string& what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.proof, b.proof) << what;
  EXPECT_EQ(a.kpis.expanded_states, b.kpis.expanded_states) << what;
  EXPECT_EQ(a.kpis.direction_changes, b.kpis.direction_changes) << what;
  ASSERT_EQ(a.path.size(), b.path.size()) << what;
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].first.x, b.path[i].first.x) << what << ", sample " << i;
    EXPECT_EQ(a.path[i].first.y, b.path[i].first.y) << what << ", sample " << i;
    EXPECT_EQ(a.path[i].first.theta, b.path[i].first.theta) << what << ", sample " << i;
    EXPECT_EQ(a.path[i].second, b.path[i].second) << what << ", sample " << i;
  }
}
