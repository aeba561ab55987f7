// Anytime parking plans on the 20 TPCAP cases (SMHA*; IMHA* on every other case): each passes the
// exact verifier written apart from the planner and lists its solutions with non-increasing costs
// and bounds. The first solution is Algorithm 1's plan, whose bound must cover its cost over the
// Reeds-Shepp length (a lower bound on any drivable path); the one-way search's later ones keep
// within w1 * w2.
#include <gtest/gtest.h>

#include "mhs/common/input_error.hpp"
#include "mhs/heuristics/reeds_shepp.hpp"
#include "mhs/parking/planner.hpp"
#include "plan_verifier.hpp"
#include "tpcap_data.hpp"

namespace {

using namespace mhs::parking;

TEST(AnytimePlan, EveryTpcapCaseImprovesWithinItsBoundsAndPassesTheVerifier) {
  const vehicle v = tpcap_vehicle();
  for (int n = 0; n < 30; ++n) {
    // Anytime SMHA* on every case, anytime IMHA* on every other one.
    const int i = n < 20 ? n + 1 : 2 * (n - 20) + 1;
    const scenario s = tpcap_case(i);
    plan_options o;
    o.planner = n < 20 ? planner_kind::smha : planner_kind::imha;
    o.anytime = true;
    o.time_limit_s = 30; // the expansion limit ends the improvement, so ASan builds agree
    o.max_expansions = 60000;
    const plan_result r = plan(s, v, o);
    ASSERT_EQ(r.status, "solved") << (n < 20 ? "smha" : "imha") << " case " << i;
    ASSERT_FALSE(r.solutions.empty()) << (n < 20 ? "smha" : "imha") << " case " << i;
    const double least = mhs::reeds_shepp_shortest(s.start, s.goal, v.min_turning_radius()).length();
    EXPECT_GE(r.solutions[0].bound * least, r.solutions[0].cost * (1 - 1e-12)) << "case " << i;
    for (std::size_t k = 0; k < r.solutions.size(); ++k) {
      EXPECT_GE(r.solutions[k].bound, 1.0) << (n < 20 ? "smha" : "imha") << " case " << i;
      if (k > 0) {
        EXPECT_LE(r.solutions[k].bound, o.w1 * o.w2) << (n < 20 ? "smha" : "imha") << " case " << i;
        EXPECT_LE(r.solutions[k].bound, r.solutions[k - 1].bound) << (n < 20 ? "smha" : "imha") << " case " << i;
        EXPECT_LE(r.solutions[k].cost, r.solutions[k - 1].cost) << (n < 20 ? "smha" : "imha") << " case " << i;
      }
      EXPECT_LE(r.solutions[k].time_ms, r.kpis.time_ms) << (n < 20 ? "smha" : "imha") << " case " << i;
    }
    const auto errors = verify::check_plan(s, v, r);
    EXPECT_TRUE(errors.empty()) << (n < 20 ? "smha" : "imha") << " case " << i << ": " << (errors.empty() ? "" : errors.front());
  }
}

TEST(AnytimePlan, BidirectionalAndHybridAStarPlansAreNotAnytime) {
  const vehicle v = tpcap_vehicle();
  const scenario s = tpcap_case(1);
  plan_options o;
  o.anytime = true;
  o.direction = search_direction::both_ways;
  EXPECT_THROW(plan(s, v, o), mhs::input_error);
  o.direction = search_direction::one_way;
  o.planner = planner_kind::hybrid_astar;
  EXPECT_THROW(plan(s, v, o), mhs::input_error);
  o.planner = planner_kind::imha;
  EXPECT_EQ(plan(s, v, o).status, "solved");
}

// The automatic direction is Algorithm 1 for a single plan, and Algorithm 1 and then one way for
// an anytime plan. Case 9 tells them apart: one way, the search explores the lot (1,092
// expansions); both ways, 218.
TEST(PlanDirection, AutomaticIsBothWaysForOnePlanAndBothThenOneWayWhenAnytime) {
  const vehicle v = tpcap_vehicle();
  const scenario s = tpcap_case(9);
  plan_options o; // automatic
  const plan_result chosen = plan(s, v, o);
  o.direction = search_direction::both_ways;
  const plan_result both = plan(s, v, o);
  o.direction = search_direction::one_way;
  const plan_result one = plan(s, v, o);
  ASSERT_EQ(chosen.status, "solved");
  ASSERT_EQ(one.status, "solved");
  EXPECT_EQ(chosen.kpis.expanded_states, both.kpis.expanded_states);
  EXPECT_DOUBLE_EQ(chosen.kpis.path_length_m, both.kpis.path_length_m);
  EXPECT_LT(chosen.kpis.expanded_states, one.kpis.expanded_states);
  const auto errors = verify::check_plan(s, v, chosen);
  EXPECT_TRUE(errors.empty()) << (errors.empty() ? "" : errors.front());

  // Anytime: Algorithm 1's plan first (the same searches, priced on its path), then one way, in
  // the expansions left. A later solution costs less than the one before.
  plan_options anytime;
  anytime.anytime = true;
  anytime.time_limit_s = 30;
  anytime.max_expansions = both.kpis.expanded_states + 20000;
  EXPECT_FALSE(plans_both_ways(anytime));
  EXPECT_EQ(planner_name(anytime), "smha");
  const plan_result improved = plan(s, v, anytime);
  ASSERT_EQ(improved.status, "solved");
  ASSERT_FALSE(improved.solutions.empty());
  EXPECT_EQ(improved.solutions[0].expansions, both.kpis.expanded_states);
  const auto cost = [&](const plan_kpis& k) { // the lattice's rule, on the returned path
    return k.path_length_m + (anytime.domain.reverse_factor - 1) * k.reverse_length_m +
           anytime.domain.switch_penalty * k.direction_changes;
  };
  EXPECT_DOUBLE_EQ(improved.solutions[0].cost, cost(both.kpis));
  EXPECT_LE(improved.kpis.expanded_states, anytime.max_expansions);
  EXPECT_GT(improved.kpis.expanded_states, both.kpis.expanded_states); // the one way ran too
  EXPECT_LE(cost(improved.kpis), cost(both.kpis) + 1e-9);
  EXPECT_TRUE(plans_both_ways(plan_options{}));
  EXPECT_EQ(planner_name(o), "smha");
  o.planner = planner_kind::hybrid_astar;
  o.direction = search_direction::automatic;
  EXPECT_EQ(planner_name(o), "hybrid-astar-bidirectional");
}

} // namespace
