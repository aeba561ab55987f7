// Generated parking lots (geometry checked with the independent exact verifier, and planned
// through) and the sweep (thread count never changes a result; improvements are ratios of means).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "mhs/parking/collision.hpp"
#include "mhs/parking/lot.hpp"
#include "mhs/parking/occupancy.hpp"
#include "mhs/parking/sweep.hpp"
#include "plan_verifier.hpp"

namespace {

using namespace mhs::parking;

scenario as_scenario(const lot_case& c) {
  return parse_tpcap(tpcap_csv(c), c.name);
}

const lot_case& find_case(const std::vector<lot_case>& cases, const std::string& name) {
  for (const auto& c : cases)
    if (c.name == name) return c;
  throw std::runtime_error("no case " + name);
}

/// Plans lot case `name` for the TPCAP car, bidirectionally, with `planner`; a solved plan must
/// pass the exact verifier.
plan_result plan_checked(const std::vector<lot_case>& cases, const std::string& name,
                         planner_kind planner) {
  const vehicle v = tpcap_vehicle();
  plan_options o;
  o.planner = planner;
  o.direction = search_direction::both_ways;
  const scenario s = as_scenario(find_case(cases, name));
  auto r = plan(s, v, o);
  if (r.status == "solved") {
    const auto errors = verify::check_plan(s, v, r);
    EXPECT_TRUE(errors.empty()) << name << ": " << errors.front();
  }
  return r;
}

TEST(Lot, DefaultLotHasTwentyEightSlotsEachEnteredAndLeft) {
  const auto cases = generate_lot({}, tpcap_vehicle());
  ASSERT_EQ(cases.size(), 56u);
  std::set<std::string> names;
  for (const auto& c : cases)
    names.insert(c.name);
  EXPECT_EQ(names.size(), 56u);
  const auto& c27 = find_case(cases, "parallel_enter_27");
  EXPECT_EQ(c27.slot, 27);
  EXPECT_TRUE(c27.around_island);
  EXPECT_EQ(c27.row, 'D');
  EXPECT_FALSE(find_case(cases, "parallel_enter_3").around_island);
  // Enter starts at the entry; exit ends there, facing out.
  EXPECT_EQ(c27.start.x, 0.0);
  EXPECT_EQ(c27.start.y, 10.0);
  EXPECT_EQ(c27.start.theta, 0.0);
  const auto& e27 = find_case(cases, "parallel_exit_27");
  EXPECT_EQ(e27.start.x, c27.goal.x);
  EXPECT_NEAR(std::abs(e27.goal.theta), M_PI, 1e-12);
}

class LotGeometry : public ::testing::TestWithParam<lot_layout> {};

TEST_P(LotGeometry, StartsAndGoalsAreFreeAndEverySlotButTheTargetIsTaken) {
  for (const auto& v : {tpcap_vehicle(), leon_vehicle()}) {
    const auto cases = generate_lot({.layout = GetParam()}, v);
    const auto car = verify::as_car(v);
    for (const auto& c : cases) {
      const scenario s = as_scenario(c); // the written CSV reads back
      ASSERT_EQ(s.obstacles.size(), c.obstacles.size());
      const auto obs = verify::obstacles_in_file_frame(s);
      EXPECT_FALSE(verify::collides(car, obs, c.start.x, c.start.y, c.start.theta)) << c.name;
      EXPECT_FALSE(verify::collides(car, obs, c.goal.x, c.goal.y, c.goal.theta)) << c.name;
      // The target slot is empty and the other slots hold a car: the slot pose of the same car
      // in its own slot collides with exactly the parked car there in every other case.
      std::size_t taken = 0;
      for (const auto& other : cases)
        if (other.slot != c.slot && other.use == lot_use::enter)
          taken += verify::collides(car, obs, other.goal.x, other.goal.y, other.goal.theta);
      EXPECT_EQ(taken, cases.size() / 2 - 1) << c.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Layouts, LotGeometry,
                         ::testing::Values(lot_layout::parallel, lot_layout::perpendicular),
                         [](const auto& info) { return to_string(info.param); });

TEST(Lot, FarSlotIsReachedOnlyAroundTheIsland) {
  const auto cases = generate_lot({}, tpcap_vehicle());
  for (const auto& [name, lo, hi] :
       {std::tuple{"parallel_enter_27", 80.0, 110.0}, std::tuple{"parallel_enter_2", 5.0, 25.0}}) {
    const auto r = plan_checked(cases, name, planner_kind::hybrid_astar);
    ASSERT_EQ(r.status, "solved") << name;
    EXPECT_GE(r.kpis.path_length_m, lo) << name;
    EXPECT_LE(r.kpis.path_length_m, hi) << name;
  }
}

// A car in a far-lane slot faces away from the exit. The 2D cost-to-go alone would lead SMHA*'s
// queues to reverse all the way to the entry (50 to 90 m); told which way the car faces, they
// turn round instead, and the plan reverses no more than a slot's manoeuvre.
TEST(Lot, LeavingAFarParallelSlotTurnsRoundInsteadOfReversingOut) {
  const auto cases = generate_lot({}, tpcap_vehicle());
  for (int slot = 15; slot <= 28; ++slot) {
    const std::string name = "parallel_exit_" + std::to_string(slot);
    const auto r = plan_checked(cases, name, planner_kind::smha);
    ASSERT_EQ(r.status, "solved") << name;
    EXPECT_GT(r.kpis.path_length_m, 40.0) << name; // the way round the island
    EXPECT_LT(r.kpis.reverse_length_m, 10.0) << name;
  }
}

// A pose a plan once went through: its front corner overlaps a parked car's corner by 0.2 mm.
TEST(Lot, CornerGrazingPoseIsNotFree) {
  const vehicle v = tpcap_vehicle();
  const scenario s = as_scenario(
      find_case(generate_lot({.layout = lot_layout::perpendicular}, v), "perpendicular_enter_5"));
  const occupancy_grid grid(s, 0.1, 5.0, 10'000'000);
  const collision_checker checker(v, s, grid);
  const mhs::pose2d file_pose{7.734431779808129, 7.838487476986383, -0.16875515301408625};
  const mhs::pose2d p{file_pose.x - s.origin.x, file_pose.y - s.origin.y, file_pose.theta};
  ASSERT_TRUE(verify::collides(verify::as_car(v), verify::obstacles_in_file_frame(s), file_pose.x,
                               file_pose.y, file_pose.theta));
  EXPECT_FALSE(checker.free(p));
  EXPECT_GE(checker.first_hit(p), 0);
}

// Every case of both lots, entered and left, by the baseline and by SMHA* (both bidirectional):
// each path passes the independent verifier.
TEST(Lot, EveryCaseIsPlannedAndVerified) {
  const vehicle v = tpcap_vehicle();
  std::size_t verified = 0;
  for (const lot_layout layout : {lot_layout::parallel, lot_layout::perpendicular})
    for (const auto& c : generate_lot({.layout = layout}, v)) {
      const scenario s = as_scenario(c);
      for (const planner_kind kind : {planner_kind::hybrid_astar, planner_kind::smha}) {
        plan_options o;
        o.planner = kind;
        o.direction = search_direction::both_ways;
        const auto r = plan(s, v, o);
        ASSERT_EQ(r.status, "solved") << c.name << " " << to_string(kind);
        const auto errors = verify::check_plan(s, v, r);
        EXPECT_TRUE(errors.empty()) << c.name << " " << to_string(kind) << ": " << errors.front();
        ++verified;
      }
    }
  EXPECT_EQ(verified, 224u);
}

// A 3 m lane is too narrow for the coarse lattice's turns: leaving these slots backwards on it
// runs dry after searching the lane, and so does entering them forwards. They are then left
// backwards on the medium lattice, whose primitives are short (slot 3 by SMHA*: entered
// forwards on it). Hybrid A* takes 58,561 expansions there on slot 5, SMHA* 41,095. Before the
// medium lattice and this order, SMHA* took 385,335 expansions on slot 5 (the fine lattice) and
// ran out of time on slots 2 and 3; on the coarse lattice's 0.3 m primitives of before the 2 m
// ones, slot 5 was entered forwards on it, in 13-17 k expansions.
TEST(Lot, NarrowLaneSlotsAreReachedOnTheCoarseOrMediumLattice) {
  const auto cases =
      generate_lot({.layout = lot_layout::perpendicular, .aisle = 3.0}, tpcap_vehicle());
  for (const char* name :
       {"perpendicular_enter_2", "perpendicular_enter_3", "perpendicular_enter_5"})
    for (const planner_kind kind : {planner_kind::smha, planner_kind::hybrid_astar}) {
      const auto r = plan_checked(cases, name, kind);
      ASSERT_EQ(r.status, "solved") << name << " " << to_string(kind);
      EXPECT_LT(r.kpis.expanded_states, 100'000u) << name << " " << to_string(kind);
    }
}

// Finer lattices get a bounded share of the expansions. When every share runs out, nothing is
// proven: the plan stopped for want of expansions, it does not claim there is no solution.
TEST(Lot, FinerAttemptsOutOfTheirShareStopTheirPlan) {
  const vehicle v = tpcap_vehicle();
  const auto cases = generate_lot({.layout = lot_layout::perpendicular, .aisle = 3.0}, v);
  plan_options o;
  o.direction = search_direction::both_ways;
  o.tight_expansions = 50;
  const auto r = plan(as_scenario(find_case(cases, "perpendicular_enter_2")), v, o);
  EXPECT_EQ(r.status, "stopped");
  EXPECT_EQ(r.stopped_by, "expansion_limit");
}

TEST(Lot, BadOptionsAreRejected) {
  EXPECT_THROW(generate_lot({.slots = 0}, tpcap_vehicle()), std::invalid_argument);
  EXPECT_THROW(generate_lot({.slots = 401}, tpcap_vehicle()), std::invalid_argument);
  EXPECT_THROW(generate_lot({.aisle = 2.0}, tpcap_vehicle()), std::invalid_argument);
  EXPECT_EQ(generate_lot({.slots = 5}, tpcap_vehicle()).size(), 10u);
}

TEST(Sweep, ThreadCountDoesNotChangeAnyResult) {
  const vehicle v = tpcap_vehicle();
  const auto lot = generate_lot({.layout = lot_layout::perpendicular, .slots = 8}, v);
  std::vector<scenario> cases;
  for (const auto& c : lot)
    cases.push_back(as_scenario(c));
  plan_options base;
  base.direction = search_direction::both_ways;
  const std::vector<sweep_planner> planners{make_sweep_planner("hybrid-astar", base),
                                            make_sweep_planner("smha", base)};
  std::size_t calls = 0;
  const auto serial = run_sweep(cases, v, {}, planners, 1);
  const auto threaded =
      run_sweep(cases, v, {}, planners, 2, [&](std::size_t done, std::size_t total, auto...) {
        ++calls;
        EXPECT_LE(done, total);
      });
  EXPECT_EQ(calls, serial.size());
  ASSERT_EQ(serial.size(), cases.size() * planners.size());
  for (std::size_t i = 0; i < serial.size(); ++i) {
    const auto &a = serial[i], &b = threaded[i];
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.kpis.expanded_states, b.kpis.expanded_states);
    EXPECT_EQ(a.kpis.path_length_m, b.kpis.path_length_m);
    ASSERT_EQ(a.path.size(), b.path.size());
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      EXPECT_EQ(a.path[k].first.x, b.path[k].first.x);
      EXPECT_EQ(a.path[k].first.theta, b.path[k].first.theta);
    }
  }
}

TEST(Sweep, ImprovementsAreRatiosOfMeansOverCasesBothSolved) {
  sweep_table t;
  t.cases = {"a", "b", "c"};
  t.planners = {"hybrid-astar", "smha"};
  const auto run = [](const char* status, std::uint64_t exp, double time) {
    plan_result r;
    r.status = status;
    r.kpis.expanded_states = exp;
    r.kpis.time_ms = time;
    r.kpis.path_length_m = 10;
    return r;
  };
  // Case c is not solved by SMHA*, so it is left out of both means.
  t.results = {run("solved", 100, 10), run("solved", 50, 4), run("solved", 200, 30),
               run("solved", 100, 4),  run("solved", 5, 1),  run("stopped", 1, 1)};
  const auto imp = sweep_improvements(t);
  ASSERT_EQ(imp.size(), 1u);
  EXPECT_EQ(imp[0].planner, "smha");
  EXPECT_EQ(imp[0].cases, 2u);
  const auto value = [&](const std::string& kpi) {
    for (const auto& [name, v] : imp[0].by_kpi)
      if (name == kpi) return v;
    return std::nan("");
  };
  EXPECT_DOUBLE_EQ(value("expanded_states"), 0.5); // 1 - 75 / 150
  EXPECT_DOUBLE_EQ(value("time_ms"), 0.8);         // 1 - 4 / 20
  EXPECT_DOUBLE_EQ(value("path_length_m"), 0.0);
  EXPECT_EQ(value("direction_changes"), 0.0); // 0 against 0
  const std::string csv = sweep_csv(t);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "case,planner,status,stopped_by,expanded_states,"
                                           "iterations,time_ms,path_length_m,reverse_length_m,"
                                           "direction_changes,proof");
  EXPECT_NE(sweep_markdown(t).find("| c | 5 | stopped |"), std::string::npos);
  // A proven no says what proves it, in both outputs.
  t.results[5] = run("no_solution", 14, 1);
  t.results[5].proof = "footprint";
  EXPECT_NE(sweep_csv(t).find("\nc,smha,no_solution,,14,0,1.000,10.000,0.000,0,footprint\n"),
            std::string::npos)
      << sweep_csv(t);
  EXPECT_NE(sweep_markdown(t).find("| c | 5 | no_solution (footprint) |"), std::string::npos);
  EXPECT_THROW(make_sweep_planner("rrt", {}), std::invalid_argument);
  EXPECT_EQ(make_sweep_planner("weighted-hybrid-astar", {.w1 = 2, .w2 = 3}).options.hybrid_weight,
            6.0);
}

} // namespace
