// The state lattice against SBPL's own results: every shipped file parses, A* returns SBPL's
// optimal cost exactly (reference_costs.csv, read here, not copied into code), SMHA*, IMHA*,
// weighted A* and bidirectional search stay within their bounds, and every path passes the
// independent verifier. Also: Nav2 primitives on ROS maps, resampling, and bad input.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "../expect_input_error.hpp"
#include "../telemetry_check.hpp"
#include "lattice_verifier.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/lattice/block_heading_table.hpp"
#include "mhs/lattice/environment.hpp"
#include "mhs/lattice/lattice_heuristics.hpp"
#include "mhs/lattice/planner.hpp"
#include "mhs/robot/costmap.hpp"

namespace {

using namespace mhs::lattice;
const std::string data = std::string(MHS_DATA_DIR) + "/";

/// SBPL's cost at eps = 1 for (environment, primitives), from reference_costs.csv.
long long sbpl_optimum(const std::string& env, const std::string& mprim) {
  std::ifstream in(data + "sbpl/reference_costs.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');)
      f.push_back(x);
    if (f.size() >= 5 && f[0] == env && f[1] == mprim && f[2] == "1") return std::stoll(f[4]);
  }
  ADD_FAILURE() << "no eps = 1 row for " << env << " " << mprim;
  return -1;
}

struct query {
  environment env;
  primitive_set prims;
};

query load(const std::string& env, const std::string& mprim) {
  query q{load_environment(data + env, 0.05), load_primitives(data + mprim)};
  match_resolution(q.env, q.prims.resolution);
  return q;
}

plan_result run(const query& q, planner_kind p, double w1 = 1, double w2 = 1, bool backward = false,
                mhs::robot::footprint shape = {}) {
  plan_request r;
  r.start = *q.env.start;
  r.goal = *q.env.goal;
  r.planner = p;
  r.w1 = w1;
  r.w2 = w2;
  r.backward = backward;
  r.shape = shape;
  return plan(q.env, q.prims, r);
}

void expect_verified(const query& q, const plan_result& r, const pose2& start, const pose2& goal,
                     const mhs::robot::footprint& shape = {}) {
  ASSERT_EQ(r.status, "solved");
  const lattice_test::lattice_verifier v(q.env.map, q.env.center_threshold, q.env.body_threshold, shape);
  const auto& m = q.env.map;
  const auto verdict = v.check(r.path, m.cell_x(start.x), m.cell_y(start.y), m.cell_x(goal.x),
                               m.cell_y(goal.y),
                               q.prims.heading_angles[static_cast<std::size_t>(q.prims.heading_of(goal.theta))]);
  EXPECT_TRUE(verdict.ok) << verdict.why;
}

TEST(LatticeFiles, EveryShippedPrimitiveSetParses) {
  for (const char* f : {"pr2", "pr2_10cm", "pr2_all_2.5cm_20turncost", "unicycle_noturninplace",
                        "non_uniform_res01_rad3_err005"}) {
    const auto s = load_primitives(data + "sbpl/mprim/" + f + ".mprim");
    EXPECT_EQ(s.num_headings, 16) << f;
    EXPECT_FALSE(s.primitives.empty()) << f;
  }
  const auto nonuniform = load_primitives(data + "sbpl/mprim/non_uniform_res01_rad3_err005.mprim");
  EXPECT_FALSE(nonuniform.uniform_headings);
  ASSERT_TRUE(nonuniform.min_turning_radius);
  EXPECT_DOUBLE_EQ(*nonuniform.min_turning_radius, 3.0);
  EXPECT_NEAR(nonuniform.heading_angles[1], std::atan2(1.0, 2.0), 1e-7);
  for (const char* f : {"diff_5cm_0.5m", "omni_5cm_0.5m", "ackermann_5cm_0.5m", "ackermann_5cm_1m"}) {
    const auto s = load_primitives(data + "nav2/lattice/" + f + ".json");
    EXPECT_EQ(s.num_headings, 16) << f;
    EXPECT_DOUBLE_EQ(s.resolution, 0.05) << f;
  }
  EXPECT_EQ(load_primitives(data + "nav2/lattice/diff_5cm_0.5m.json").motion_model, "diff");
}

TEST(LatticeFiles, EveryShippedMapParses) {
  const auto env1 = load_environment(data + "sbpl/nav3d/env1.cfg", 0);
  EXPECT_EQ(env1.map.width, 15);
  EXPECT_EQ(env1.map.at(6, 0), 1);
  const auto cubicle = load_environment(data + "sbpl/nav3d/cubicle-25mm-inflated-env.cfg", 0);
  EXPECT_EQ(cubicle.map.width, 436);
  EXPECT_EQ(cubicle.map.height, 473);
  EXPECT_EQ(cubicle.center_threshold, 253);
  EXPECT_EQ(cubicle.body_threshold, 254);
  for (const char* f : {"depot", "tb3_sandbox"}) {
    const auto m = load_environment(data + "nav2/maps/" + f + ".yaml", 0);
    EXPECT_EQ(m.format, "ros");
    EXPECT_DOUBLE_EQ(m.map.cell_size, 0.05);
  }
  const auto tb3 = load_environment(data + "nav2/maps/tb3_sandbox.yaml", 0);
  EXPECT_DOUBLE_EQ(tb3.map.origin_x, -10.0);
  const auto grid = load_environment(data + "movingai/arena.map", 0.1);
  EXPECT_EQ(grid.format, "movingai");
  EXPECT_DOUBLE_EQ(grid.map.cell_size, 0.1);
}

TEST(LatticeFiles, Reversibility) {
  // One heading: forward by a cell, and (in the second set) back by a cell.
  const std::string head = "resolution_m: 0.025\nnumberofangles: 1\ntotalnumberofprimitives: ";
  const std::string forward = "primID: 0\nstartangle_c: 0\nendpose_c: 1 0 0\nadditionalactioncostmult: 1\n"
                              "intermediateposes: 2\n0 0 0\n0.025 0 0\n";
  const std::string back = "primID: 1\nstartangle_c: 0\nendpose_c: -1 0 0\nadditionalactioncostmult: 5\n"
                           "intermediateposes: 2\n0 0 0\n-0.025 0 0\n";
  EXPECT_FALSE(parse_mprim(head + "1\n" + forward, "f.mprim").reversible());
  const auto both = parse_mprim(head + "2\n" + forward + back, "b.mprim");
  EXPECT_TRUE(both.reversible());
  EXPECT_FALSE(both.primitives[0].reverse);
  EXPECT_TRUE(both.primitives[1].reverse);
  // Nav2's forward-only sets are not; driving them backwards adds a reverse twin of each.
  auto ackermann = load_primitives(data + "nav2/lattice/ackermann_5cm_0.5m.json");
  EXPECT_FALSE(ackermann.reversible());
  const std::size_t n = ackermann.primitives.size();
  add_reverse_primitives(ackermann);
  ASSERT_EQ(ackermann.primitives.size(), 2 * n);
  EXPECT_TRUE(ackermann.primitives[n].reverse);
  EXPECT_EQ(ackermann.primitives[n].dx, ackermann.primitives[0].dx);
  EXPECT_EQ(ackermann.primitives[n].start_heading, (ackermann.primitives[0].start_heading + 8) % 16);
}

TEST(LatticeSbpl, AStarReturnsSbplOptimumOnEnv1BothWays) {
  const auto q = load("sbpl/nav3d/env1.cfg", "sbpl/mprim/pr2.mprim");
  const long long opt = sbpl_optimum("nav3d/env1.cfg", "pr2.mprim");
  for (const bool backward : {false, true}) {
    const auto r = run(q, planner_kind::astar, 1, 1, backward);
    EXPECT_EQ(std::llround(r.cost), opt) << (backward ? "backward" : "forward");
    expect_verified(q, r, *q.env.start, *q.env.goal);
  }
}

TEST(LatticeSbpl, AStarReturnsSbplOptimumOnCubicle) {
  for (const char* m : {"pr2.mprim", "unicycle_noturninplace.mprim", "pr2_all_2.5cm_20turncost.mprim"}) {
    const auto q = load("sbpl/nav3d/cubicle-25mm-inflated-env.cfg", std::string("sbpl/mprim/") + m);
    const auto r = run(q, planner_kind::astar, 1, 1, true);
    EXPECT_EQ(std::llround(r.cost), sbpl_optimum("nav3d/cubicle-25mm-inflated-env.cfg", m)) << m;
    expect_verified(q, r, *q.env.start, *q.env.goal);
  }
}

// A search cannot stop inside a heuristic lookup, and the first lookup settles most of the 2D
// table: the planner settles it first, under the plan's limits. A limit already spent then stops
// the plan before any expansion.
TEST(LatticeLimits, ASpentLimitStopsThePlanWhileItsTableIsSettled) {
  const auto q = load("sbpl/nav3d/cubicle-25mm-inflated-env.cfg", "sbpl/mprim/pr2.mprim");
  for (const planner_kind p : {planner_kind::astar, planner_kind::smha, planner_kind::bidirectional}) {
    plan_request r;
    r.start = *q.env.start;
    r.goal = *q.env.goal;
    r.planner = p;
    r.w1 = 2;
    r.w2 = 1.5;
    r.stop.time_limit = std::chrono::milliseconds(1);
    r.stop.since = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    const plan_result out = plan(q.env, q.prims, r);
    EXPECT_EQ(out.status, "stopped") << static_cast<int>(p);
    EXPECT_EQ(out.stopped_by, "time_limit") << static_cast<int>(p);
    EXPECT_EQ(out.expanded_states, 0u) << static_cast<int>(p);
  }
}

TEST(LatticeSbpl, EveryPlannerWithinItsBound) {
  const auto q = load("sbpl/nav3d/cubicle-25mm-inflated-env.cfg", "sbpl/mprim/unicycle_noturninplace.mprim");
  const double opt = static_cast<double>(sbpl_optimum("nav3d/cubicle-25mm-inflated-env.cfg", "unicycle_noturninplace.mprim"));
  struct variant {
    planner_kind p;
    double w1, w2;
    bool backward;
  };
  for (const variant v : {variant{planner_kind::smha, 2, 1.5, true}, variant{planner_kind::imha, 2, 1.5, true},
                          variant{planner_kind::wastar, 3, 1, true}, variant{planner_kind::bidirectional, 1, 1, false}}) {
    const auto r = run(q, v.p, v.w1, v.w2, v.backward);
    EXPECT_GE(r.cost, opt - 1e-9);
    EXPECT_LE(r.cost, bound_of(v.p, v.w1, v.w2) * opt + 1e-9);
    expect_verified(q, r, *q.env.start, *q.env.goal);
  }
  const auto smha = run(load("sbpl/nav3d/env1.cfg", "sbpl/mprim/pr2.mprim"), planner_kind::smha, 2, 2);
  EXPECT_LE(smha.cost, 4 * static_cast<double>(sbpl_optimum("nav3d/env1.cfg", "pr2.mprim")));
}

// A plan's tables settle on threads of their own: SMHA*'s heading-aware tables beside the
// anchor's, bidirectional search's two 2D tables side by side, and each 2D table ahead of the
// search's lookups. Two such plans at once (under ThreadSanitizer in the tsan preset) return
// what each returns alone, within its bound of SBPL's optimum.
TEST(LatticeThreads, ConcurrentPlansWithTablesSettledSideBySide) {
  const auto q = load("sbpl/nav3d/cubicle-25mm-inflated-env.cfg", "sbpl/mprim/pr2.mprim");
  const double opt = static_cast<double>(sbpl_optimum("nav3d/cubicle-25mm-inflated-env.cfg", "pr2.mprim"));
  const auto e1 = load("sbpl/nav3d/env1.cfg", "sbpl/mprim/pr2.mprim");
  const double e1_opt = static_cast<double>(sbpl_optimum("nav3d/env1.cfg", "pr2.mprim"));
  const auto alone_smha = run(q, planner_kind::smha, 2, 1.5, true);
  const auto alone_bidir = run(e1, planner_kind::bidirectional, 1.5);
  plan_result smha, bidir;
  {
    std::jthread a([&] { smha = run(q, planner_kind::smha, 2, 1.5, true); });
    std::jthread b([&] { bidir = run(e1, planner_kind::bidirectional, 1.5); });
  }
  ASSERT_EQ(smha.status, "solved");
  ASSERT_EQ(bidir.status, "solved");
  EXPECT_GE(smha.cost, opt - 1e-9);
  EXPECT_LE(smha.cost, 3 * opt + 1e-9);
  EXPECT_GE(bidir.cost, e1_opt - 1e-9);
  EXPECT_LE(bidir.cost, 1.5 * e1_opt + 1e-9);
  expect_verified(q, smha, *q.env.start, *q.env.goal);
  expect_verified(e1, bidir, *e1.env.start, *e1.env.goal);
  EXPECT_EQ(smha.cost, alone_smha.cost);
  EXPECT_EQ(smha.expanded_states, alone_smha.expanded_states);
  EXPECT_EQ(bidir.cost, alone_bidir.cost);
  EXPECT_EQ(bidir.expanded_states, alone_bidir.expanded_states);
}

// Anytime SMHA* and ARA*, run to convergence: every solution lies within its proven bound of
// SBPL's optimum, costs never rise, and the last is SBPL's optimum with bound 1. DTS keeps
// SMHA* within w1 * w2.
TEST(LatticeSbpl, AnytimeSolutionsStayWithinTheirBoundsAndConvergeToSbplsOptimum) {
  const auto q = load("sbpl/nav3d/env1.cfg", "sbpl/mprim/pr2.mprim");
  const double opt = static_cast<double>(sbpl_optimum("nav3d/env1.cfg", "pr2.mprim"));
  for (const planner_kind p : {planner_kind::smha, planner_kind::wastar}) {
    plan_request r;
    r.start = *q.env.start;
    r.goal = *q.env.goal;
    r.planner = p;
    r.w1 = 3;
    r.w2 = p == planner_kind::smha ? 2 : 1;
    r.anytime = true;
    const auto out = plan(q.env, q.prims, r);
    ASSERT_EQ(out.status, "solved");
    ASSERT_FALSE(out.solutions.empty());
    for (std::size_t i = 0; i < out.solutions.size(); ++i) {
      const auto& s = out.solutions[i];
      EXPECT_GE(s.cost, opt - 1e-9);
      EXPECT_LE(s.cost, s.bound * opt + 1e-9);
      if (i > 0) {
        EXPECT_LE(s.cost, out.solutions[i - 1].cost);
      }
    }
    EXPECT_EQ(std::llround(out.cost), std::llround(opt));
    EXPECT_DOUBLE_EQ(out.bound, 1.0);
    expect_verified(q, out, *q.env.start, *q.env.goal);
  }
  plan_request dts;
  dts.start = *q.env.start;
  dts.goal = *q.env.goal;
  dts.planner = planner_kind::smha;
  dts.w1 = 2;
  dts.w2 = 2;
  dts.schedule = mhs::queue_schedule::dts;
  const auto r = plan(q.env, q.prims, dts);
  ASSERT_EQ(r.status, "solved");
  EXPECT_LE(r.cost, 4 * opt + 1e-9);
  expect_verified(q, r, *q.env.start, *q.env.goal);
}

TEST(LatticeHeuristics, AnchorIsConsistentAndAdmissible) {
  // Consistency on every edge out of a sample of states, and admissibility against A*'s costs.
  const auto q = load("sbpl/nav3d/env1.cfg", "sbpl/mprim/pr2.mprim");
  const lattice_domain d(q.env, q.prims, {}, {});
  const int gx = q.env.map.cell_x(q.env.goal->x), gy = q.env.map.cell_y(q.env.goal->y);
  const relaxed_cost_to_go h(d, gx, gy);
  int edges = 0;
  for (int y = 0; y < 15; ++y)
    for (int x = 0; x < 15; ++x)
      for (int t = 0; t < 16; ++t) {
        const auto s = d.state(x, y, t);
        if (!d.pose_free(x, y, t) || !(h(s) < 1e300)) continue;
        d.successors(s, [&](auto next, double c) {
          ++edges;
          EXPECT_LE(h(s), c + h(next) + 1e-9);
        });
      }
  EXPECT_GT(edges, 500);
  const auto r = run(q, planner_kind::astar);
  EXPECT_LE(h(d.state(q.env.map.cell_x(q.env.start->x), q.env.map.cell_y(q.env.start->y), 0)), r.cost);
}

// The 2D table needs no max with the Euclidean bound: at every cell it reaches, under SBPL's
// costs and under the length model (with Nav2's Ackermann arcs and reverse motions), it is at
// least the straight-line distance times the least cost per cell of any action. On a blocked
// cell, which the table marks below every value, it reads infinite.
TEST(LatticeHeuristics, TableIsNeverBelowTheEuclideanBound) {
  struct table_case {
    std::string env, prims;
    cost_options costs;
  };
  const cost_options length{cost_model::length, 1.5, 0.2};
  for (const table_case& c : {table_case{"sbpl/nav3d/env1.cfg", "sbpl/mprim/pr2.mprim", {}},
                              table_case{"sbpl/nav3d/env1.cfg", "sbpl/mprim/unicycle_noturninplace.mprim", {}},
                              table_case{"nav2/maps/tb3_sandbox.yaml", "nav2/lattice/ackermann_5cm_0.5m.json", length},
                              table_case{"nav2/maps/tb3_sandbox.yaml", "nav2/lattice/diff_5cm_0.5m.json", length}}) {
    SCOPED_TRACE(c.env + " " + c.prims);
    query q{load_environment(data + c.env, 0), load_primitives(data + c.prims)};
    match_resolution(q.env, q.prims.resolution);
    const lattice_domain d(q.env, q.prims, {}, c.costs);
    const int gx = q.env.map.width / 2, gy = q.env.map.height / 2;
    for (const bool from_source : {false, true}) {
      const relaxed_cost_to_go table(d, gx, gy, from_source);
      const euclidean_cost_to_go straight(d, gx, gy);
      int reached = 0, blocked = 0;
      for (int y = 0; y < q.env.map.height; ++y)
        for (int x = 0; x < q.env.map.width; ++x) {
          const double h = table.at_cell(x, y);
          if (q.env.map.at(x, y) >= d.center_threshold()) { // no move ends on a blocked cell
            ++blocked;
            ASSERT_EQ(h, lattice_domain::infinite) << "blocked " << x << ", " << y;
          }
          if (!(h < lattice_domain::infinite)) continue;
          ++reached;
          ASSERT_GE(h, straight(d.state(x, y, 0))) << x << ", " << y;
        }
      EXPECT_GT(reached, 150); // env1 has 198 such cells, tb3_sandbox 7,898
      EXPECT_GT(blocked, 0);
    }
  }
}

// The 2D table settled ahead on a second thread while lookups come in any order on this one
// (each lookup then settles until its own cell is): every value and best move equals the table
// settled whole on one thread.
/// Cubicle with pr2, and its 2D table to the file's goal settled whole on one thread: what the
/// thread tests compare a table settled otherwise with.
struct cubicle_settled_whole {
  query q = load("sbpl/nav3d/cubicle-25mm-inflated-env.cfg", "sbpl/mprim/pr2.mprim");
  lattice_domain d{q.env, q.prims, {}, {}};
  int gx = q.env.map.cell_x(q.env.goal->x), gy = q.env.map.cell_y(q.env.goal->y);
  relaxed_cost_to_go whole{d, gx, gy};
  cubicle_settled_whole() { whole.settle_all(); }
};

TEST(LatticeThreads, TableSettledAheadEqualsTheTableSettledWhole) {
  const cubicle_settled_whole c;
  const auto& [q, d, gx, gy, whole] = c;
  const relaxed_cost_to_go ahead(d, gx, gy);
  const int w = q.env.map.width, h = q.env.map.height;
  std::vector<std::pair<int, int>> order;
  for (int k = 0; k < w * h; k += 7)
    order.push_back({(k * 37) % w, (k / w * 53 + k) % h}); // scattered over the map
  int reached = 0;
  {
    const std::jthread settler([&](std::stop_token stop) { ahead.settle_ahead(stop); });
    for (const auto& [x, y] : order) {
      const double v = ahead.at_cell(x, y);
      EXPECT_EQ(v, whole.at_cell(x, y)) << x << ", " << y;
      if (v < lattice_domain::infinite) {
        ++reached;
        const auto c = static_cast<std::uint32_t>(d.padded(x, y));
        EXPECT_EQ(ahead.travel(c), whole.travel(c)) << x << ", " << y;
      }
    }
  }
  EXPECT_GT(reached, static_cast<int>(order.size()) / 4);
}

// A lookup's estimate (deferred_heuristics.hpp), first on this thread alone and then while a
// second thread settles the table ahead: either the value of the table settled whole, or a bound
// at most that value and at least what was asked for. With nothing asked for (-infinity) it
// settles nothing, so the first estimates of far cells are bounds.
TEST(LatticeThreads, EstimatesAreTheValueOrABoundAtLeastTheOneAskedFor) {
  const cubicle_settled_whole c;
  const auto& [q, d, gx, gy, whole] = c;
  const int w = q.env.map.width, h = q.env.map.height;
  double largest = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (const double v = whole.at_cell(x, y); v < lattice_domain::infinite) largest = std::max(largest, v);
  const relaxed_cost_to_go lazy(d, gx, gy);
  std::mt19937 rng(3);
  int bounds = 0, exact = 0;
  const auto estimates = [&](int n, double most_asked) {
    for (int k = 0; k < n; ++k) {
      const int x = static_cast<int>(rng() % static_cast<unsigned>(w));
      const int y = static_cast<int>(rng() % static_cast<unsigned>(h));
      const double truth = whole.at_cell(x, y);
      const double asked = k % 2 ? -lattice_domain::infinite
                                 : std::uniform_real_distribution<double>(0, most_asked)(rng);
      const auto e = lazy.estimate(d.state(x, y, 0), asked);
      if (e.exact) {
        ++exact;
        ASSERT_EQ(e.value, truth) << x << ", " << y;
      } else {
        ++bounds;
        ASSERT_LE(e.value, truth) << x << ", " << y;
        ASSERT_GE(e.value, asked) << x << ", " << y;
      }
    }
  };
  estimates(1000, 0.3 * largest); // the table settles only as far as asked
  EXPECT_GT(bounds, 400);
  {
    const std::jthread settler([&](std::stop_token stop) { lazy.settle_ahead(stop); });
    estimates(4000, 1.2 * largest);
  }
  EXPECT_GT(exact, 0);
}

TEST(LatticeNav2, RosMapsWithDiffAndAckermannPrimitives) {
  struct ros_query {
    const char* map;
    pose2 start, goal;
  };
  for (const ros_query rq : {ros_query{"depot", {2, 2, 0}, {10, 10, 0}},
                             ros_query{"tb3_sandbox", {-2, -0.5, 0}, {1.5, 0.5, 0}}})
    for (const char* p : {"diff_5cm_0.5m", "ackermann_5cm_0.5m"}) {
      query q{load_environment(data + "nav2/maps/" + rq.map + ".yaml", 0),
              load_primitives(data + "nav2/lattice/" + p + ".json")};
      match_resolution(q.env, q.prims.resolution);
      plan_request r;
      r.start = rq.start;
      r.goal = rq.goal;
      r.shape = mhs::robot::footprint::make_circle(0.15);
      r.costs.model = cost_model::length;
      const auto out = plan(q.env, q.prims, r);
      SCOPED_TRACE(std::string(rq.map) + " " + p);
      expect_verified(q, out, rq.start, rq.goal, r.shape);
      EXPECT_NEAR(out.cost, out.path_length_m, 1e-6); // no reverse, no rotation in place used
    }
}

TEST(LatticeNav2, PolygonFootprintIsCheckedAlongTheMotion) {
  query q{load_environment(data + "nav2/maps/depot.yaml", 0),
          load_primitives(data + "nav2/lattice/ackermann_5cm_0.5m.json")};
  plan_request r;
  r.start = {2, 2, 0};
  r.goal = {6, 4, 0};
  r.shape = mhs::robot::footprint::make_polygon({{0.3, 0.15}, {-0.1, 0.15}, {-0.1, -0.15}, {0.3, -0.15}});
  r.costs.model = cost_model::length;
  const auto out = plan(q.env, q.prims, r);
  expect_verified(q, out, r.start, r.goal, r.shape);
}

TEST(LatticeMaps, ResamplingIsConservative) {
  mhs::robot::costmap m;
  m.width = 4;
  m.height = 2;
  m.cell_size = 0.025;
  m.cost = {0, 0, 0, 7, 0, 254, 0, 0};
  const auto coarse = mhs::robot::resample_max(m, 0.05);
  ASSERT_EQ(coarse.width, 2);
  ASSERT_EQ(coarse.height, 1);
  EXPECT_EQ(coarse.at(0, 0), 254); // one lethal pixel blocks the whole cell
  EXPECT_EQ(coarse.at(1, 0), 7);
  const auto odd = mhs::robot::resample_max(m, 0.075); // 3 pixels a cell: the last reaches outside
  ASSERT_EQ(odd.width, 2);
  EXPECT_EQ(odd.at(1, 0), mhs::robot::unknown_cost);
  environment env = load_environment(data + "nav2/maps/depot.yaml", 0);
  match_resolution(env, 0.1);
  EXPECT_TRUE(env.resampled);
  EXPECT_EQ(env.map.width, 302);
}

TEST(LatticeInput, BadFilesNameTheFileAndLine) {
  const auto mprim = [](const std::string& text) { return [text] { parse_mprim(text, "bad.mprim"); }; };
  expect_input_error(mprim("resolution_m: 0.025\nnumberofangles: 2\ntotalnumberofprimitives: 1\n"
                           "primID: 0\nstartangle_c: 0\nendpose_c: 1 0 0\nadditionalactioncostmult: 1\n"
                           "intermediateposes: 2\n0 0 0\n0.025 0 0\n"),
                     {"bad.mprim", "no primitive starts at heading 1"});
  expect_input_error(mprim("resolution_m: 0.025\nnumberofangles: 1\ntotalnumberofprimitives: 1\n"
                           "primID: 0\nstartangle_c: 0\nendpose_c: 2 0 0\nadditionalactioncostmult: 1\n"
                           "intermediateposes: 2\n0 0 0\n0.025 0 0\n"),
                     {"bad.mprim: line", "does not match endpose_c"});
  expect_input_error(mprim("resolution_m: 0.025\nnumberofangles: 1\ntotalnumberofprimitives: 2\n"
                           "primID: 0\nstartangle_c: 0\nendpose_c: 1 0 0\nadditionalactioncostmult: 1\n"
                           "intermediateposes: 2\n0 0 0\n0.025 0 0\n"),
                     {"bad.mprim: line", "truncated file"});
  expect_input_error([] { parse_nav2_lattice("{\"lattice_metadata\": {", "bad.json"); }, {"bad.json: line 1", "not valid JSON"});
  expect_input_error([] { parse_nav2_lattice("{\"primitives\": []}", "bad.json"); }, {"bad.json", "lattice_metadata"});
  expect_input_error([] { parse_sbpl_environment("discretization(cells): 2 2\nobsthresh: 1\n", "bad.cfg"); },
                     {"bad.cfg", "truncated file"});
  const std::string header = "discretization(cells): 2 2\nobsthresh: 1\ncost_inscribed_thresh: 1\n"
                             "cost_possibly_circumscribed_thresh: 0\ncellsize(meters): 0.025\n"
                             "nominalvel(mpersecs): 1.0\ntimetoturn45degsinplace(secs): 2.0\n"
                             "start(meters,rads): 0.01 0.01 0\nend(meters,rads): 0.04 0.04 0\nenvironment:\n";
  expect_input_error([&] { parse_sbpl_environment(header + "0 0\n0\n", "bad.cfg"); }, {"bad.cfg: line", "truncated map"});
  expect_input_error([&] { parse_sbpl_environment(header + "0 0\n0 x\n", "bad.cfg"); }, {"bad.cfg: line 12", "'x'"});
  // A move that costs nothing (backing at a reverse penalty of 0, which the command line and
  // Python refuse but the C++ options allow) has no place in the 2D table's buckets.
  const environment env = parse_sbpl_environment(header + "0 0\n0 0\n", "ok.cfg");
  const primitive_set both = parse_mprim(
      "resolution_m: 0.025\nnumberofangles: 1\ntotalnumberofprimitives: 2\n"
      "primID: 0\nstartangle_c: 0\nendpose_c: 1 0 0\nadditionalactioncostmult: 1\nintermediateposes: 2\n0 0 0\n0.025 0 0\n"
      "primID: 1\nstartangle_c: 0\nendpose_c: -1 0 0\nadditionalactioncostmult: 1\nintermediateposes: 2\n0 0 0\n-0.025 0 0\n",
      "free.mprim");
  expect_input_error([&] { lattice_domain(env, both, {}, {.model = cost_model::length, .reverse_penalty = 0}); },
                     {"free.mprim", "primitive 1 moves at no cost"});
}

TEST(LatticeInput, BadRosMaps) {
  const std::string dir = ::testing::TempDir();
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + name, std::ios::binary) << text;
    return dir + name;
  };
  const std::string pgm = write("ok.pgm", std::string("P5\n2 2\n255\n") + std::string(4, '\xfe'));
  expect_input_error([&] { mhs::robot::load_ros_map(write("a.yaml", "image: ok.pgm\nresolution: 0.05\n")); },
                     {"a.yaml", "missing key 'origin'"});
  expect_input_error([&] {
    mhs::robot::load_ros_map(write("b.yaml", "image: ok.pgm\nresolution: 0.05\norigin: [0, 0]\n"));
  }, {"b.yaml: line 3", "origin must be [x, y, yaw]"});
  const std::string yaml = "resolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n";
  write("magic.pgm", "P6\n2 2\n255\n....");
  expect_input_error([&] { mhs::robot::load_ros_map(write("c.yaml", "image: magic.pgm\n" + yaml)); },
                     {"magic.pgm", "magic must be P5 or P2"});
  write("short.pgm", "P5\n2 2\n255\n\x01");
  expect_input_error([&] { mhs::robot::load_ros_map(write("d.yaml", "image: short.pgm\n" + yaml)); },
                     {"short.pgm", "truncated PGM"});
  const auto m = mhs::robot::load_ros_map(write("e.yaml", "image: ok.pgm\n" + yaml + "mode: scale\n"));
  EXPECT_EQ(m.at(0, 0), mhs::robot::free_cost);
  (void)pgm;
}

TEST(LatticeInput, StartOrGoalOffTheMapOrBlocked) {
  auto q = load("sbpl/nav3d/env1.cfg", "sbpl/mprim/pr2.mprim");
  plan_request r;
  r.start = {5, 5, 0};
  r.goal = *q.env.goal;
  auto out = plan(q.env, q.prims, r);
  EXPECT_EQ(out.status, "invalid_input");
  EXPECT_NE(out.error.find("off the map"), std::string::npos) << out.error;
  r.start = {0.16, 0.01, 0}; // cell (6, 0) is blocked
  out = plan(q.env, q.prims, r);
  EXPECT_EQ(out.status, "invalid_input");
  EXPECT_NE(out.error.find("blocked"), std::string::npos) << out.error;
}

TEST(SlowLatticeSbpl, AStarReturnsSbplOptimumOnWillow) {
  const std::string dir = ::testing::TempDir() + "/willow";
  const std::string cmd = "mkdir -p " + dir + " && cd " + dir + " && cmake -E tar xf " + data +
                          "sbpl/nav3d/willow-25mm-inflated-env.zip";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  query q{load_environment(dir + "/willow-25mm-inflated-env.cfg", 0), load_primitives(data + "sbpl/mprim/pr2.mprim")};
  const auto r = run(q, planner_kind::astar);
  EXPECT_EQ(std::llround(r.cost), sbpl_optimum("nav3d/willow-25mm-inflated-env.cfg", "pr2.mprim"));
  expect_verified(q, r, *q.env.start, *q.env.goal);
  const auto s = run(q, planner_kind::smha, 2, 1.5);
  EXPECT_LE(s.cost, 3 * r.cost);
  expect_verified(q, s, *q.env.start, *q.env.goal);
  // The table on blocks leads it out of the start room: 62,775 expansions (394,382 without).
  EXPECT_LE(s.expanded_states, 100000u);
}

} // namespace

// Telemetry, as the car's: the samples add up to the expansions per queue, every state on the
// path but the last was expanded by a queue in range, and recording changes nothing of the plan.
TEST(LatticeTelemetry, SamplesAddUpAndEveryPathStateHasItsQueue) {
  const auto q = load("sbpl/nav3d/env1.cfg", "sbpl/mprim/pr2.mprim");
  for (const auto p : {planner_kind::astar, planner_kind::smha, planner_kind::imha,
                       planner_kind::bidirectional})
    for (const bool backward : {false, true}) {
      plan_request r;
      r.start = *q.env.start;
      r.goal = *q.env.goal;
      r.planner = p;
      r.w1 = r.w2 = 2;
      r.backward = backward;
      const auto plain = plan(q.env, q.prims, r);
      r.record_telemetry = true;
      const auto out = plan(q.env, q.prims, r);
      const std::string what = std::to_string(static_cast<int>(p)) + (backward ? " backward" : "");
      ASSERT_EQ(out.status, "solved") << what;
      EXPECT_EQ(out.cost, plain.cost) << what;
      EXPECT_EQ(out.expanded_states, plain.expanded_states) << what;
      expect_consistent_telemetry(out.telemetry, out.expansions_per_queue, what,
                                  p == planner_kind::bidirectional);
      ASSERT_EQ(out.telemetry.path_queues.size(), 1u) << what;
      EXPECT_EQ(out.telemetry.path_queues[0].size(), out.states.size()) << what;
      EXPECT_TRUE(plain.telemetry.queues.empty()) << what;
    }
}

namespace {

/// An open world of `side` cells at the primitives' resolution, all free, with a wall 8 cells
/// thick across it from x = wall when wall >= 0 (and a door `door` cells tall at its middle).
environment open_world(const primitive_set& prims, int side, int wall = -1, int door = 0) {
  environment env;
  env.source = "open";
  env.format = "sbpl";
  env.map.width = side;
  env.map.height = side;
  env.map.cell_size = prims.resolution;
  env.map.cost.assign(static_cast<std::size_t>(side) * side, 0);
  for (int y = 0; wall >= 0 && y < side; ++y) {
    if (std::abs(y - side / 2) < door / 2) continue; // the door
    for (int x = wall; x < wall + 8; ++x)
      env.map.cost[static_cast<std::size_t>(y) * side + x] = 254;
  }
  env.center_threshold = 253;
  env.body_threshold = 254;
  return env;
}

} // namespace

// The heading-aware block table against the lattice's exact cost in an open world (the
// free-space table: a Dijkstra over the primitives themselves): a coarse guess, but it knows what
// turning costs. States at least two blocks from the target, every third heading.
TEST(LatticeHeuristics, BlockTableFollowsTheLatticeCostInTheOpen) {
  const auto prims = load_primitives(data + "sbpl/mprim/pr2.mprim");
  const environment env = open_world(prims, 160);
  const lattice_domain d(env, prims, {}, {});
  ASSERT_EQ(block_heading_table::longest_move(d), 8);
  const block_heading_table blocks(d, 80, 80, 0, false);
  const free_space_cost_to_go exact(d, 80, 80, 0, false, 64);
  std::vector<double> ratios;
  for (int y = 20; y < 140; y += 7)
    for (int x = 20; x < 140; x += 7) {
      if (std::max(std::abs(x - 80), std::abs(y - 80)) < 16) continue;
      for (int h = 0; h < 16; h += 3) {
        const auto s = d.state(x, y, h);
        ASSERT_GT(exact(s), 0);
        ratios.push_back(blocks(s) / exact(s));
      }
    }
  std::sort(ratios.begin(), ratios.end());
  ASSERT_GT(ratios.size(), 1000u);
  const auto share = [&](double f) { return ratios[static_cast<std::size_t>(f * (ratios.size() - 1))]; };
  EXPECT_GT(share(0.05), 0.85);
  EXPECT_NEAR(share(0.5), 1.0, 0.05);
  EXPECT_LT(share(0.95), 1.15);
}

// SMHA* on cubicle, backwards as SBPL is fastest there, at the lattice's default weights: within
// w1 * w2 of SBPL's optimum, on a path the verifier accepts, and led by the table on blocks
// (15,068 expansions; 22,046 without it).
TEST(LatticeSbpl, SmhaWithTheTableOnBlocksOnCubicle) {
  const auto q = load("sbpl/nav3d/cubicle-25mm-inflated-env.cfg", "sbpl/mprim/pr2.mprim");
  const double opt = static_cast<double>(sbpl_optimum("nav3d/cubicle-25mm-inflated-env.cfg", "pr2.mprim"));
  const auto r = run(q, planner_kind::smha, default_w1, default_w2, true);
  EXPECT_LE(r.cost, default_w1 * default_w2 * opt + 1e-9);
  expect_verified(q, r, *q.env.start, *q.env.goal);
  EXPECT_LE(r.expanded_states, 18000u);
}

namespace {

/// A planner at w1 = 2, w2 = 1.5, anytime or not, forwards or backwards, applied to a request.
struct planner_variant {
  planner_kind p;
  bool anytime, backward;
  plan_request applied_to(plan_request r) const {
    r.planner = p;
    r.w1 = 2;
    r.w2 = 1.5;
    r.anytime = anytime;
    r.backward = backward;
    return r;
  }
  std::string name() const {
    return "planner " + std::to_string(static_cast<int>(p)) + (anytime ? " anytime" : "") +
           (backward ? " backward" : "");
  }
};

} // namespace

// A wall with no door between start and goal: every planner, anytime or not, says no_solution.
// The 2D table is infinite on the start's side, so the searches hold nothing but dead ends; ARA*
// and bidirectional search once took that for a solution and read a path that was not there.
TEST(LatticeSbpl, EveryPlannerSaysNoSolutionBehindAWall) {
  const auto prims = load_primitives(data + "sbpl/mprim/pr2.mprim");
  const environment env = open_world(prims, 120, 60);
  plan_request base;
  base.start = {20 * prims.resolution, 60 * prims.resolution, 0};
  base.goal = {100 * prims.resolution, 60 * prims.resolution, 0};
  for (const planner_variant v : {planner_variant{planner_kind::astar, false, false},
                                  planner_variant{planner_kind::wastar, false, false},
                                  planner_variant{planner_kind::wastar, true, false},
                                  planner_variant{planner_kind::wastar, true, true},
                                  planner_variant{planner_kind::smha, false, false},
                                  planner_variant{planner_kind::smha, true, false},
                                  planner_variant{planner_kind::imha, false, true},
                                  planner_variant{planner_kind::imha, true, false},
                                  planner_variant{planner_kind::bidirectional, false, false}}) {
    const plan_result out = plan(env, prims, v.applied_to(base));
    EXPECT_EQ(out.status, "no_solution") << v.name();
    EXPECT_TRUE(out.path.empty());
  }
}

// Random worlds that no shipped file has: every planner agrees with A* on whether a path exists
// (all are complete without limits), and every path it returns passes the verifier. SBPL's pr2
// set and Nav2's forward-only Ackermann set, which cannot turn round in a narrow place, so that
// some queries have no path; a point and a 0.1 m disk; blocked rectangles and costly patches.
TEST(LatticeSbpl, EveryPlannerAgreesWithAStarOnRandomWorlds) {
  const primitive_set sets[] = {load_primitives(data + "sbpl/mprim/pr2.mprim"),
                                load_primitives(data + "nav2/lattice/ackermann_5cm_0.5m.json")};
  std::mt19937 rng(20261224);
  int solved = 0, unsolvable = 0;
  for (int world = 0; world < 24; ++world) {
    const primitive_set& prims = sets[world % 2];
    environment env = open_world(prims, 40 + static_cast<int>(rng() % 40));
    const int side = env.map.width;
    const auto cell = [&](int x, int y) -> std::uint8_t& {
      return env.map.cost[static_cast<std::size_t>(y) * side + x];
    };
    for (int k = 0; k < 12; ++k) {
      const int x0 = static_cast<int>(rng() % side), y0 = static_cast<int>(rng() % side);
      const int w = 1 + static_cast<int>(rng() % (side / 4)), h = 1 + static_cast<int>(rng() % (side / 4));
      const std::uint8_t v = k % 3 == 0 ? static_cast<std::uint8_t>(1 + rng() % 200) : 254;
      for (int y = y0; y < std::min(side, y0 + h); ++y)
        for (int x = x0; x < std::min(side, x0 + w); ++x)
          cell(x, y) = v;
    }
    const auto shape = world % 4 < 2 ? mhs::robot::footprint::make_point()
                                     : mhs::robot::footprint::make_circle(0.1);
    const auto free_pose = [&]() -> std::optional<pose2> {
      for (int tries = 0; tries < 200; ++tries) {
        // Clear by 6 cells, more than the disk's radius on the finest set (4 cells of 2.5 cm).
        const int x = 6 + static_cast<int>(rng() % (side - 12)), y = 6 + static_cast<int>(rng() % (side - 12));
        bool clear = true;
        for (int dy = -6; dy <= 6; ++dy)
          for (int dx = -6; dx <= 6; ++dx)
            clear = clear && cell(x + dx, y + dy) < 128;
        const double th = prims.heading_angles[rng() % prims.heading_angles.size()];
        if (clear) return pose2{(x + 0.5) * prims.resolution, (y + 0.5) * prims.resolution, th};
      }
      return std::nullopt;
    };
    const auto start = free_pose(), goal = free_pose();
    if (!start || !goal) continue;
    const query q{env, prims};
    plan_request r;
    r.start = *start;
    r.goal = *goal;
    r.shape = shape;
    const plan_result exact = plan(env, prims, r);
    ASSERT_TRUE(exact.status == "solved" || exact.status == "no_solution") << world << ": " << exact.error;
    (exact.status == "solved" ? solved : unsolvable) += 1;
    for (const planner_variant v : {planner_variant{planner_kind::wastar, false, false},
                                    planner_variant{planner_kind::wastar, true, true},
                                    planner_variant{planner_kind::smha, false, false},
                                    planner_variant{planner_kind::smha, true, true},
                                    planner_variant{planner_kind::imha, false, false},
                                    planner_variant{planner_kind::bidirectional, false, false}}) {
      const plan_request rv = v.applied_to(r);
      const plan_result out = plan(env, prims, rv);
      const std::string which = "world " + std::to_string(world) + ", " + v.name();
      ASSERT_EQ(out.status, exact.status) << which;
      if (out.status != "solved") continue;
      EXPECT_GE(out.cost, exact.cost - 1e-9) << which;
      EXPECT_LE(out.cost, bound_of(v.p, rv.w1, rv.w2) * exact.cost + 1e-9) << which;
      expect_verified(q, out, *start, *goal, shape);
    }
  }
  EXPECT_GE(solved, 8);
  EXPECT_GE(unsolvable, 2);
}

// A wall as thick as a block cuts the table; a door in it lets it through.
TEST(LatticeHeuristics, BlockTableIsCutByWallsAndPassesDoors) {
  const auto prims = load_primitives(data + "sbpl/mprim/pr2.mprim");
  for (const int door : {0, 12}) {
    const environment env = open_world(prims, 160, 80, door);
    const lattice_domain d(env, prims, {}, {});
    const block_heading_table blocks(d, 40, 80, 0, false);
    const double beyond = blocks(d.state(120, 80, 0)), near = blocks(d.state(60, 80, 0));
    EXPECT_TRUE(std::isfinite(near)) << door;
    EXPECT_EQ(std::isfinite(beyond), door > 0) << door;
    if (door > 0) {
      EXPECT_GT(beyond, near);
    }
  }
}
