// Anytime parking plans on the 20 TPCAP cases: each passes the exact verifier written apart from
// the planner, lists its solutions with non-increasing costs and bounds of at least 1, returns
// and the last one.
#include <gtest/gtest.h>

#include "mhs/common/input_error.hpp"
#include "mhs/parking/planner.hpp"
#include "plan_verifier.hpp"
#include "tpcap_data.hpp"

namespace {

using namespace mhs::parking;

TEST(AnytimePlan, EveryTpcapCaseImprovesWithinItsBoundsAndPassesTheVerifier) {
  const vehicle v = tpcap_vehicle();
  for (int i = 1; i <= 20; ++i) {
    const scenario s = tpcap_case(i);
    plan_options o;
    o.anytime = true;
    o.time_limit_s = 30; // the expansion limit ends the improvement, so ASan builds agree
    o.max_expansions = 60000;
    const plan_result r = plan(s, v, o);
    ASSERT_EQ(r.status, "solved") << "case " << i;
    ASSERT_FALSE(r.solutions.empty()) << "case " << i;
    for (std::size_t k = 0; k < r.solutions.size(); ++k) {
      EXPECT_GE(r.solutions[k].bound, 1.0) << "case " << i;
      EXPECT_LE(r.solutions[k].bound, o.w1 * o.w2) << "case " << i;
      if (k > 0) {
        EXPECT_LE(r.solutions[k].cost, r.solutions[k - 1].cost) << "case " << i;
      }
      EXPECT_LE(r.solutions[k].time_ms, r.kpis.time_ms) << "case " << i;
    }
    const auto errors = verify::check_plan(s, v, r);
    EXPECT_TRUE(errors.empty()) << "case " << i << ": " << (errors.empty() ? "" : errors.front());
  }
}

TEST(AnytimePlan, OnlyOneWaySmhaPlansAreAnytime) {
  const vehicle v = tpcap_vehicle();
  const scenario s = tpcap_case(1);
  plan_options o;
  o.anytime = true;
  o.bidirectional = true;
  EXPECT_THROW(plan(s, v, o), mhs::input_error);
  o.bidirectional = false;
  o.planner = planner_kind::hybrid_astar;
  EXPECT_THROW(plan(s, v, o), mhs::input_error);
}

} // namespace
