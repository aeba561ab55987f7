// Path shortcutting: a detour in open space becomes the one cheapest curve; on the TPCAP cases it
// never raises a plan's cost, keeps its ends, and every shortcut plan still passes the exact
// verifier (a collision and kinematics check of its own, independent of the planner).
#include <gtest/gtest.h>

#include <cmath>

#include "mhs/parking/environment.hpp"
#include "mhs/parking/planner.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/shortcut.hpp"
#include "mhs/parking/vehicle.hpp"
#include "plan_verifier.hpp"
#include "tpcap_data.hpp"

namespace {

using namespace mhs::parking;
using sampled_path = std::vector<std::pair<mhs::pose2d, int>>;

/// Straight samples 0.1 m apart from x0 to x1 along y = 0, heading 0, driven in direction dir.
void drive_straight(sampled_path& path, double x0, double x1, int dir) {
  const int n = static_cast<int>(std::round(std::abs(x1 - x0) / 0.1));
  for (int k = 1; k <= n; ++k)
    path.push_back({{x0 + (x1 - x0) * k / n, 0.0, 0.0}, dir});
}

int direction_changes(const sampled_path& path) {
  int changes = 0;
  for (std::size_t i = 2; i < path.size(); ++i)
    changes += path[i].second != path[i - 1].second;
  return changes;
}

TEST(Shortcut, DetourInOpenSpaceBecomesTheStraightLine) {
  scenario s;
  s.name = "open";
  s.goal = {20, 0, 0};
  const vehicle v = tpcap_vehicle();
  const occupancy_grid grid(s, 0.1, 5.0, 10'000'000);
  const collision_checker checker(v, s, grid);
  const hybrid_domain d(v, checker, s.start, s.goal, 0.1, {});
  // Forward 10 m, back 5 m, forward 15 m: 10 + 1.5 * 5 + 15 plus two changes of direction.
  sampled_path path{{s.start, 0}};
  drive_straight(path, 0, 10, 1);
  drive_straight(path, 10, 5, -1);
  drive_straight(path, 5, 20, 1);
  ASSERT_NEAR(sampled_cost(d, path), 10 + 1.5 * 5 + 15 + 2 * 2.0, 1e-9);
  const shortcut_stats stats = shortcut(d, path, 0.1);
  EXPECT_NEAR(stats.cost_after, 20.0, 1e-6);
  EXPECT_NEAR(sampled_cost(d, path), stats.cost_after, 1e-12);
  EXPECT_GE(stats.replaced, 1);
  EXPECT_EQ(direction_changes(path), 0);
  EXPECT_EQ(path.front().first.x, 0.0);
  EXPECT_EQ(path.back().first.x, 20.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto &p = path[i].first, &q = path[i - 1].first;
    EXPECT_LE(std::hypot(p.x - q.x, p.y - q.y), 0.1 + 1e-9) << "sample " << i;
  }
}

TEST(Shortcut, NeverRaisesTheCostAndKeepsEveryPlanVerified) {
  const vehicle v = tpcap_vehicle();
  int shortened = 0;
  for (int i = 1; i <= 20; ++i) {
    const auto s = tpcap_case(i);
    plan_options o;
    o.direction = search_direction::both_ways;
    o.shortcut = false;
    const plan_result raw = plan(s, v, o);
    o.shortcut = true;
    const plan_result cut = plan(s, v, o);
    ASSERT_EQ(raw.status, "solved") << "case " << i;
    ASSERT_EQ(cut.status, "solved") << "case " << i;
    EXPECT_EQ(cut.kpis.expanded_states, raw.kpis.expanded_states) << "case " << i;
    // Both priced by the same rule, from the planner's file-frame samples.
    const environment env(s, v);
    const hybrid_domain d(v, env.checker(), s.start, s.goal, o.sample_step, o.domain);
    const auto local = [&](const plan_result& r) {
      sampled_path p;
      for (const auto& [q, dir] : r.path)
        p.push_back({{q.x - s.origin.x, q.y - s.origin.y, q.theta}, dir});
      return p;
    };
    const double before = sampled_cost(d, local(raw)), after = sampled_cost(d, local(cut));
    EXPECT_LE(after, before + 1e-9) << "case " << i;
    shortened += after < before - 0.01;
    EXPECT_NEAR(cut.path.front().first.x, raw.path.front().first.x, 1e-12) << "case " << i;
    EXPECT_NEAR(cut.path.back().first.y, raw.path.back().first.y, 1e-12) << "case " << i;
    const auto errors = verify::check_plan(s, v, cut);
    EXPECT_TRUE(errors.empty()) << "case " << i << ": " << errors.front();
  }
  EXPECT_GE(shortened, 10);
}

} // namespace
