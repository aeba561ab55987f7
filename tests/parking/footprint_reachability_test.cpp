// The footprint reachability proof: its blocked test against the independent exact verifier, and
// its answers where the truth is known (every TPCAP case has a solution; a car cannot turn round
// in a box narrower than it is long, nor turn out of a corridor barely wider than it is).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "mhs/parking/environment.hpp"
#include "mhs/parking/footprint_reachability.hpp"
#include "mhs/parking/lot.hpp"
#include "plan_verifier.hpp"
#include "tight_spaces.hpp"
#include "tpcap_data.hpp"

namespace {

using namespace mhs::parking;
using mhs::pose2d;

// surely_overlaps(c, shrink) claims that every pose whose footprint points each stay within
// shrink of c's overlaps an obstacle. Poses drawn in that set, near the obstacles of a case with
// many kinds of them, are checked by the exact verifier (polygon clipping, written apart).
TEST(FootprintReachability, EveryPoseNearABlockedOneCollidesByTheExactVerifier) {
  const vehicle v = tpcap_vehicle();
  const double farthest = std::hypot(v.front(), v.half_width());
  std::mt19937 rng(7);
  for (const int i : {4, 7, 13, 19}) {
    const scenario s = tpcap_case(i);
    const environment env(s, v);
    // The local frame: Case 13 lies near 4.5e9 m, where the verifier's areas lose their digits.
    std::vector<std::vector<verify::xy>> obstacles;
    for (const auto& poly : s.obstacles) {
      obstacles.emplace_back();
      for (const auto& q : poly)
        obstacles.back().push_back({q.x, q.y});
    }
    std::uniform_int_distribution<std::size_t> pick(0, s.obstacles.size() - 1);
    std::uniform_real_distribution<double> unit(-1, 1), turn(-std::numbers::pi, std::numbers::pi);
    int blocked = 0;
    for (int n = 0; n < 4000; ++n) {
      // A pose near a vertex of some obstacle, so that about half of them collide.
      const auto& poly = s.obstacles[pick(rng)];
      const point q = poly[std::uniform_int_distribution<std::size_t>(0, poly.size() - 1)(rng)];
      const pose2d c{q.x + 3 * unit(rng), q.y + 3 * unit(rng), turn(rng)};
      const double shrink = 0.05 + 0.1 * (unit(rng) + 1);
      if (!env.checker().surely_overlaps(c, shrink)) continue;
      ++blocked;
      // Any pose moving no footprint point more than shrink: split the budget between the
      // position and the heading (a point at r from the rear axle moves r * angle).
      const double a = (unit(rng) + 1) / 2, dir = turn(rng);
      const double dxy = a * shrink * 0.999, dth = (1 - a) * shrink * 0.999 / farthest;
      const pose2d p{c.x + dxy * std::cos(dir), c.y + dxy * std::sin(dir),
                     c.theta + (unit(rng) < 0 ? -dth : dth)};
      EXPECT_TRUE(verify::collides(verify::as_car(v), obstacles, p.x, p.y, p.theta))
          << "case " << i << ": pose " << p.x << ", " << p.y << ", " << p.theta << " (shrink "
          << shrink << ") is free";
    }
    EXPECT_GT(blocked, 400) << "case " << i << ": too few blocked poses to test anything";
  }
}

/// The proof's answer for s, from its start to its goal or (backward) the other way.
reachability reach(const scenario& s, bool backward = false) {
  const environment env(s, tpcap_vehicle());
  return backward ? footprint_reachability(env, s.goal, s.start)
                  : footprint_reachability(env, s.start, s.goal);
}

TEST(FootprintReachability, EveryTpcapCaseIsConnectedBothWays) {
  for (int i = 1; i <= 20; ++i) {
    const scenario s = tpcap_case(i);
    EXPECT_EQ(reach(s), reachability::connected) << i;
    EXPECT_EQ(reach(s, true), reachability::connected) << i;
  }
}

// Every case of both default lots and of the 3 m-lane perpendicular lot, enter and exit: the
// sweeps solve all of the default lots' and some of the narrow lot's, so none may be separated.
TEST(FootprintReachability, EveryLotCaseIsConnected) {
  for (const lot_options& lot : {lot_options{.layout = lot_layout::parallel},
                                 lot_options{.layout = lot_layout::perpendicular},
                                 lot_options{.layout = lot_layout::perpendicular, .aisle = 3}}) {
    for (const lot_case& c : generate_lot(lot, tpcap_vehicle())) {
      const scenario s = parse_tpcap(tpcap_csv(c), c.name);
      EXPECT_EQ(reach(s), reachability::connected) << c.name << ", aisle " << lot.aisle;
    }
  }
}

TEST(FootprintReachability, TurningRoundInABoxNarrowerThanTheCarIsSeparated) {
  const vehicle v = tpcap_vehicle();
  const double ahead = v.length() - 2 * v.rear_overhang - 0.02;
  EXPECT_EQ(reach(tight::boxed_car(0.18, {ahead, 0, std::numbers::pi})), reachability::separated);
  // The same box, the goal 5 cm to the left: a wiggle gets there.
  EXPECT_EQ(reach(tight::boxed_car(0.18, {0, 0.05, 0})), reachability::connected);
}

TEST(FootprintReachability, ACorridorCornerTooTightForTheCarIsSeparated) {
  EXPECT_EQ(reach(tight::corridor_corner(2.4)), reachability::separated);
  EXPECT_EQ(reach(tight::corridor_corner(4.0)), reachability::connected);
}

// TPCAP Case 11's goal walled into a room: the start roams the whole lot, the goal only its
// room, so it is the goal's own search that runs out and proves it.
TEST(FootprintReachability, AGoalInARoomWhoseDoorIsNarrowerThanTheCarIsSeparated) {
  const scenario shut = tight::room_round_goal(tpcap_case(11), 1.5);
  EXPECT_EQ(reach(shut), reachability::separated);
  EXPECT_EQ(reach(shut, true), reachability::separated);
  EXPECT_EQ(reach(tight::room_round_goal(tpcap_case(11), 3.0)), reachability::connected);
}

TEST(FootprintReachability, AnExhaustedBudgetIsUnknown) {
  const vehicle v = tpcap_vehicle();
  const scenario s = tight::corridor_corner(2.4);
  const environment env(s, v);
  reachability_options o;
  o.max_cells = 100;
  EXPECT_EQ(footprint_reachability(env, s.start, s.goal, o), reachability::unknown);
}

} // namespace
