// Grid search against MovingAI's published optimal lengths (8-connected, no corner cutting):
// A* exactly, WA*/SMHA*/IMHA* within [opt, w1*w2*opt], bidirectional search exactly.
// Four small maps run by default; the four 512-cell maps run under the "slow" label.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <span>

#include "mhs/grid/grid_heuristics.hpp"
#include "mhs/grid/grid_problem.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/search/astar.hpp"
#include "mhs/search/bidirectional.hpp"
#include "mhs/search/mha_star.hpp"

namespace {

using namespace mhs::grid;
const std::string data = std::string(MHS_DATA_DIR) + "/movingai/";

/// Scen files round to 6 significant digits or 8 decimals.
double tolerance(double opt) {
  return 5e-3 + 1e-5 * opt;
}

struct loaded {
  grid_map map;
  std::vector<scenario> scen;
  explicit loaded(const std::string& name)
      : map(load_movingai_map(data + name + ".map")),
        scen(load_movingai_scen(data + name + ".map.scen", &map)) {}
};

template <class P> double path_cost_checked(const P& p, const std::vector<std::uint32_t>& path) {
  const grid_map& m = p.map();
  const cell_layout& c = p.layout();
  double sum = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int x0 = c.x_of(path[i - 1]), y0 = c.y_of(path[i - 1]);
    const int x1 = c.x_of(path[i]), y1 = c.y_of(path[i]);
    const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
    EXPECT_TRUE(m.free(x1, y1));
    EXPECT_TRUE(dx <= 1 && dy <= 1 && dx + dy > 0);
    if (dx == 1 && dy == 1) {
      EXPECT_TRUE(m.free(x0, y1) && m.free(x1, y0)) << "corner cut";
      sum += std::sqrt(2.0);
    } else {
      sum += 1.0;
    }
  }
  return sum;
}

class MovingAiMap : public ::testing::TestWithParam<std::string> {
protected:
  /// Every line on the small maps; every 32nd line on the large ones for the engines that run
  /// 12 searches per line (A* still checks every line there), to keep the slow suite bounded.
  static std::size_t stride() {
    const std::string n = GetParam();
    return n == "arena" || n == "den312d" || n == "Boston_0_256" || n == "Berlin_0_256" ? 1 : 32;
  }
};

/// A* on `Open` against every `stride`-th line's published optimum, with the path's cost checked.
template <class Open> void expect_astar_optimal(const std::string& name, std::size_t stride) {
  const loaded l(name);
  const grid_problem problem(l.map);
  mhs::astar_engine<grid_problem<connectivity::eight>, Open> engine(problem);
  for (std::size_t i = 0; i < l.scen.size(); i += stride) {
    const auto& s = l.scen[i];
    const auto goal = problem.cell(s.goal_x, s.goal_y);
    const auto r = engine.solve(
        problem.cell(s.start_x, s.start_y), [goal](std::uint32_t c) { return c == goal; },
        octile_distance{{problem.layout(), s.goal_x, s.goal_y}});
    ASSERT_TRUE(r.solved()) << "line " << s.line;
    EXPECT_NEAR(r.cost, s.optimal, tolerance(s.optimal)) << name << " line " << s.line;
    EXPECT_NEAR(path_cost_checked(problem, r.path), r.cost, 1e-6);
  }
}

TEST_P(MovingAiMap, AStarMatchesPublishedOptimum) { expect_astar_optimal<mhs::open_list<>>(GetParam(), 1); }

TEST_P(MovingAiMap, AStarOnTheMonotoneOpenListMatchesPublishedOptimum) {
  // Octile distance is consistent, so A*'s keys never fall: the radix-heap open list applies.
  expect_astar_optimal<mhs::monotone_open_list>(GetParam(), stride());
}

TEST_P(MovingAiMap, BoundedEnginesStayWithinBound) {
  const loaded l(GetParam());
  const grid_problem problem(l.map);
  const differential_tables pivots(l.map, 4);
  const std::pair<double, double> weights[] = {{1, 1}, {1.5, 1.5}, {2, 2}, {3, 1.5}};
  for (std::size_t i = 0; i < l.scen.size(); i += stride()) {
    const auto& s = l.scen[i];
    const auto start = problem.cell(s.start_x, s.start_y);
    const auto goal = problem.cell(s.goal_x, s.goal_y);
    const auto is_goal = [goal](std::uint32_t c) { return c == goal; };
    const octile_distance anchor{{problem.layout(), s.goal_x, s.goal_y}};
    const auto inad = std::tuple{pivots.to(problem.layout(), s.goal_x, s.goal_y),
                                 manhattan_distance{{problem.layout(), s.goal_x, s.goal_y}}};
    for (auto [w1, w2] : weights) {
      const double lo = s.optimal - tolerance(s.optimal),
                   hi = w1 * w2 * s.optimal + tolerance(s.optimal);
      const auto wa = mhs::astar(problem, start, is_goal, anchor, {.weight = w1 * w2});
      const auto sm = mhs::smha_star(problem, start, is_goal, anchor, inad, {.w1 = w1, .w2 = w2});
      const auto im = mhs::imha_star(problem, start, is_goal, anchor, inad, {.w1 = w1, .w2 = w2});
      for (const auto* r : {&wa, &sm, &im}) {
        ASSERT_TRUE(r->solved()) << "line " << s.line;
        EXPECT_GE(r->cost, lo) << GetParam() << " line " << s.line << " w " << w1 << "," << w2;
        EXPECT_LE(r->cost, hi) << GetParam() << " line " << s.line << " w " << w1 << "," << w2;
        EXPECT_NEAR(path_cost_checked(problem, r->path), r->cost, 1e-6);
      }
    }
  }
}

/// A heuristic that withholds its value on every third cell, as a table settled on demand does
/// beyond its frontier (mhs/search/deferred_heuristics.hpp): there its estimate is half the
/// value, or what is asked for up to 0.9 of the value, and the value itself only when more is
/// asked. It counts the cells made (first estimates) and the values it gave on those cells.
template <class H> struct withholding {
  H h;
  mutable std::size_t made = 0, given = 0;
  static bool hidden(std::uint32_t s) { return s % 3 == 0; }
  double operator()(std::uint32_t s) const {
    given += hidden(s);
    return h(s);
  }
  mhs::heuristic_estimate estimate(std::uint32_t s, double enough) const {
    const double v = h(s);
    if (!hidden(s)) return {v, true};
    made += enough == -std::numeric_limits<double>::infinity();
    if (enough <= 0.5 * v) return {0.5 * v, false};
    if (enough <= 0.9 * v) return {enough, false};
    ++given;
    return {v, true};
  }
};

// SMHA* and IMHA* defer the values that heuristics withhold: the costs stay within the bound of
// the published optimum, every expanded state carries its exact values, and some withheld values
// are never asked for.
TEST_P(MovingAiMap, DeferredHeuristicsStayWithinBoundAndExpandOnExactValues) {
  const loaded l(GetParam());
  const grid_problem problem(l.map);
  const differential_tables pivots(l.map, 4);
  for (std::size_t i = 0; i < l.scen.size(); i += 16 * stride()) {
    const auto& s = l.scen[i];
    const auto start = problem.cell(s.start_x, s.start_y);
    const auto goal = problem.cell(s.goal_x, s.goal_y);
    const auto is_goal = [goal](std::uint32_t c) { return c == goal; };
    const octile_distance octile{{problem.layout(), s.goal_x, s.goal_y}};
    const auto differential = pivots.to(problem.layout(), s.goal_x, s.goal_y);
    const manhattan_distance manhattan{{problem.layout(), s.goal_x, s.goal_y}};
    struct exact_values {
      const octile_distance* h0;
      const decltype(differential)* h1;
      const manhattan_distance* h2;
      std::size_t checked = 0;
      void on_expand(std::uint32_t c, double, std::size_t, std::span<const double> h) {
        ASSERT_EQ(h.size(), 3u);
        ASSERT_EQ(h[0], (*h0)(c));
        ASSERT_EQ(h[1], (*h1)(c));
        ASSERT_EQ(h[2], (*h2)(c));
        ++checked;
      }
    };
    for (auto [w1, w2] : {std::pair{1.5, 1.5}, std::pair{3.0, 1.5}})
      for (const bool shared : {true, false})
        for (const int mode : {0, 1, 2}) { // plain, DTS, anytime
          SCOPED_TRACE(GetParam() + " line " + std::to_string(s.line) + (shared ? " SMHA* " : " IMHA* ") +
                       std::to_string(mode));
          const withholding<octile_distance> anchor{octile};
          const auto inad = std::tuple{withholding<decltype(differential)>{differential},
                                       withholding<manhattan_distance>{manhattan}};
          exact_values v{&octile, &differential, &manhattan};
          const mhs::mha_options o{.w1 = w1,
                                   .w2 = w2,
                                   .anytime = mode == 2,
                                   .schedule = mode == 1 ? mhs::queue_schedule::dts
                                                         : mhs::queue_schedule::round_robin};
          const auto r = shared ? mhs::smha_star(problem, start, is_goal, anchor, inad, o, v)
                                : mhs::imha_star(problem, start, is_goal, anchor, inad, o, v);
          ASSERT_TRUE(r.solved());
          EXPECT_GE(r.cost, s.optimal - tolerance(s.optimal));
          EXPECT_LE(r.cost, w1 * w2 * s.optimal + tolerance(s.optimal));
          EXPECT_NEAR(path_cost_checked(problem, r.path), r.cost, 1e-6);
          EXPECT_EQ(v.checked, r.stats.expansions);
          std::size_t made = anchor.made, given = anchor.given;
          std::apply([&](const auto&... h) { ((made += h.made, given += h.given), ...); }, inad);
          if (r.stats.expansions > 20 && mode != 1) { // DTS's reward reads every value
            EXPECT_LT(given, made);
          }
        }
  }
}

TEST_P(MovingAiMap, BidirectionalMatchesPublishedOptimum) {
  const loaded l(GetParam());
  const grid_problem problem(l.map);
  for (std::size_t i = 0; i < l.scen.size(); i += stride()) {
    const auto& s = l.scen[i];
    const auto start = problem.cell(s.start_x, s.start_y);
    const auto goal = problem.cell(s.goal_x, s.goal_y);
    const auto r = mhs::bidirectional_search(
        problem, problem, start, goal, octile_distance{{problem.layout(), s.goal_x, s.goal_y}},
        octile_distance{{problem.layout(), s.start_x, s.start_y}},
        mhs::same_key_connector<grid_problem<>>{&problem});
    ASSERT_TRUE(r.solved()) << "line " << s.line;
    EXPECT_NEAR(r.cost, s.optimal, tolerance(s.optimal)) << GetParam() << " line " << s.line;
    ASSERT_EQ(r.path.front(), start);
    ASSERT_EQ(r.path.back(), goal);
    EXPECT_NEAR(path_cost_checked(problem, r.path), r.cost, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Small, MovingAiMap,
                         ::testing::Values("arena", "den312d", "Boston_0_256", "Berlin_0_256"));
INSTANTIATE_TEST_SUITE_P(Large, MovingAiMap,
                         ::testing::Values("brc202d", "8room_000", "maze512-32-9",
                                           "random512-40-5"));

TEST(GridProblem, FourConnectedMatchesManhattanOnOpenMap) {
  const auto m = parse_movingai_map(
      "type octile\nheight 5\nwidth 6\nmap\n......\n......\n......\n......\n......\n", "open");
  const grid_problem<connectivity::four> p(m);
  const auto r = mhs::astar(
      p, p.cell(0, 0), [&](std::uint32_t c) { return c == p.cell(5, 4); },
      manhattan_distance{{p.layout(), 5, 4}});
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.cost, 9.0);
}

TEST(GridProblem, NoCornerCutting) {
  // From (0,0) to (1,1) past a wall at (1,0): the diagonal is forbidden, cost 2.
  const auto m = parse_movingai_map("type octile\nheight 2\nwidth 2\nmap\n.@\n..\n", "c");
  const grid_problem p(m);
  const auto r = mhs::astar(
      p, p.cell(0, 0), [&](std::uint32_t c) { return c == p.cell(1, 1); },
      octile_distance{{p.layout(), 1, 1}});
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.cost, 2.0);
}

TEST(GridProblem, WalledOffGoalHasNoSolution) {
  const auto m = parse_movingai_map("type octile\nheight 3\nwidth 3\nmap\n.@.\n@@.\n...\n", "w");
  const grid_problem p(m);
  const auto r = mhs::astar(
      p, p.cell(0, 0), [&](std::uint32_t c) { return c == p.cell(2, 2); },
      octile_distance{{p.layout(), 2, 2}});
  EXPECT_EQ(r.status, mhs::status::no_solution);
}

} // namespace
