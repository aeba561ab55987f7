// One environment, many plans: plans on a prepared lot are those planned from scratch, plans
// between other poses of the lot pass the exact verifier, concurrent plans on one environment
// equal serial ones, and poses the region does not cover, or not finite, are invalid input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "mhs/parking/environment.hpp"
#include "mhs/parking/planner.hpp"
#include "plan_verifier.hpp"
#include "same_plan.hpp"
#include "tpcap_data.hpp"

namespace {

using namespace mhs::parking;
using mhs::pose2d;

TEST(Environment, PlansOnAPreparedLotAreThePlansFromScratchAndItServesOtherPoses) {
  const vehicle v = tpcap_vehicle();
  plan_options o;
  o.direction = search_direction::both_ways;
  for (int i = 1; i <= 20; ++i) {
    const scenario s = tpcap_case(i);
    const environment env(s, v);
    const pose2d start = s.to_file(s.start), goal = s.to_file(s.goal);
    const std::string what = "case " + std::to_string(i);
    expect_same_plan(plan(env, start, goal, o), plan(s, v, o), what);
    // The same lot, the other way: out of the slot and back to where the car came from.
    const plan_result back = plan(env, goal, start, o);
    ASSERT_EQ(back.status, "solved") << what << " reversed";
    scenario reversed = s;
    std::swap(reversed.start, reversed.goal);
    const auto errors = verify::check_plan(reversed, v, back);
    EXPECT_TRUE(errors.empty()) << what << " reversed: " << errors.front();
  }
}

TEST(Environment, ConcurrentPlansOnOneEnvironmentEqualSerialOnes) {
  const scenario s = tpcap_case(3);
  const environment env(s, tpcap_vehicle());
  const pose2d start = s.to_file(s.start), goal = s.to_file(s.goal);
  std::vector<plan_options> options(4);
  options[1].direction = options[3].direction = search_direction::both_ways;
  options[2].planner = options[3].planner = planner_kind::hybrid_astar;
  std::vector<plan_result> serial, parallel(options.size());
  for (const auto& o : options)
    serial.push_back(plan(env, start, goal, o));
  {
    std::vector<std::jthread> threads;
    for (std::size_t k = 0; k < options.size(); ++k)
      threads.emplace_back([&, k] { parallel[k] = plan(env, start, goal, options[k]); });
  }
  for (std::size_t k = 0; k < options.size(); ++k) {
    EXPECT_EQ(serial[k].status, "solved");
    expect_same_plan(parallel[k], serial[k], "options " + std::to_string(k));
  }
}

TEST(Environment, PosesOutsideTheRegionOrNotFiniteAreInvalidInput) {
  const scenario s = tpcap_case(1);
  const environment env(s, tpcap_vehicle());
  const pose2d goal = s.to_file(s.goal);
  // 200 m beyond the lot, and just over the region's edge (the car's nose crosses it).
  const double edge = env.grid().origin().x + s.origin.x;
  for (const pose2d start : {pose2d{goal.x + 200, goal.y, 0}, pose2d{edge + 1.0, goal.y, 3.1}}) {
    const plan_result r = plan(env, start, goal, {});
    EXPECT_EQ(r.status, "invalid_input");
    EXPECT_EQ(r.error, "start pose lies outside the planning region") << r.error;
    EXPECT_TRUE(r.path.empty());
  }
  const plan_result r = plan(env, s.to_file(s.start), pose2d{goal.x, goal.y - 500, 0}, {});
  EXPECT_EQ(r.status, "invalid_input");
  EXPECT_EQ(r.error, "goal pose lies outside the planning region") << r.error;
  const plan_result nan_start = plan(env, pose2d{std::nan(""), goal.y, 0}, goal, {});
  EXPECT_EQ(nan_start.status, "invalid_input");
  EXPECT_EQ(nan_start.error, "start pose is not finite") << nan_start.error;
  const double inf = std::numeric_limits<double>::infinity();
  const plan_result inf_goal = plan(env, s.to_file(s.start), pose2d{goal.x, goal.y, inf}, {});
  EXPECT_EQ(inf_goal.error, "goal pose is not finite") << inf_goal.error;
}

} // namespace
