// The anytime engines and the DTS schedule against MovingAI's published optima: every solution
// ARA*, anytime SMHA* and anytime IMHA* report lies within [opt, bound * opt] for the bound it
// carries, costs and bounds never rise, and run to convergence all return the optimum with bound 1. SMHA* and IMHA*
// with Dynamic Thompson Sampling stay within w1 * w2. A limit that strikes after a solution
// leaves the search solved, with its reason. Four small maps by default, four more under "slow".
#include <gtest/gtest.h>

#include <algorithm>

#include "mhs/grid/grid_heuristics.hpp"
#include "mhs/grid/grid_problem.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/search/arastar.hpp"
#include "mhs/search/mha_star.hpp"

namespace {

using namespace mhs::grid;
const std::string data = std::string(MHS_DATA_DIR) + "/movingai/";

double tolerance(double opt) {
  return 5e-3 + 1e-5 * opt;
}

template <class R> void expect_solutions_within(const R& r, double opt, const std::string& where) {
  ASSERT_TRUE(r.solved()) << where;
  ASSERT_FALSE(r.solutions.empty()) << where;
  for (std::size_t i = 0; i < r.solutions.size(); ++i) {
    const auto& s = r.solutions[i];
    EXPECT_GE(s.cost, opt - tolerance(opt)) << where << " solution " << i;
    EXPECT_LE(s.cost, s.bound * opt + tolerance(opt)) << where << " solution " << i;
    EXPECT_GE(s.bound, 1.0) << where;
    if (i > 0) {
      EXPECT_LE(s.cost, r.solutions[i - 1].cost) << where;
      EXPECT_LE(s.bound, r.solutions[i - 1].bound) << where;
    }
  }
  EXPECT_DOUBLE_EQ(r.cost, r.solutions.back().cost) << where;
}

class AnytimeGrid : public ::testing::TestWithParam<std::string> {
protected:
  void SetUp() override {
    map = load_movingai_map(data + GetParam() + ".map");
    scen = load_movingai_scen(data + GetParam() + ".map.scen", &map);
  }
  /// Every line of the two smallest maps, every 4th of the 256-cell cities, every 16th of the
  /// large maps and every 128th of the maze, whose searches cover most of it (each line runs up
  /// to eight rounds per engine).
  std::size_t stride() const {
    const std::string& n = GetParam();
    if (n == "arena" || n == "den312d") return 1;
    if (n.find("_256") != std::string::npos) return 4;
    return n.starts_with("maze") ? 128 : 16;
  }
  grid_map map;
  std::vector<scenario> scen;
};

TEST_P(AnytimeGrid, ArastarSolutionsKeepTheirBoundsAndConvergeToTheOptimum) {
  const grid_problem<connectivity::eight> p(map);
  for (std::size_t i = 0; i < scen.size(); i += stride()) {
    const auto& s = scen[i];
    const auto goal = p.cell(s.goal_x, s.goal_y);
    const auto r = mhs::arastar(p, p.cell(s.start_x, s.start_y),
                                [goal](std::uint32_t c) { return c == goal; },
                                octile_distance{{p.layout(), s.goal_x, s.goal_y}},
                                {.initial_weight = 3.0});
    const std::string where = GetParam() + " line " + std::to_string(s.line);
    expect_solutions_within(r, s.optimal, where);
    EXPECT_NEAR(r.cost, s.optimal, tolerance(s.optimal)) << where;
    EXPECT_DOUBLE_EQ(r.solutions.back().bound, 1.0) << where;
  }
}

TEST_P(AnytimeGrid, AnytimeSmhaAndImhaSolutionsKeepTheirBoundsAndConvergeToTheOptimum) {
  const grid_problem<connectivity::eight> p(map);
  const differential_tables pivots(map, 4);
  for (std::size_t i = 0; i < scen.size(); i += stride()) {
    const auto& s = scen[i];
    const auto goal = p.cell(s.goal_x, s.goal_y);
    const auto is_goal = [goal](std::uint32_t c) { return c == goal; };
    const auto anchor = octile_distance{{p.layout(), s.goal_x, s.goal_y}};
    const auto inad = std::tuple{pivots.to(p.layout(), s.goal_x, s.goal_y),
                                 manhattan_distance{{p.layout(), s.goal_x, s.goal_y}}};
    const auto start = p.cell(s.start_x, s.start_y);
    for (const auto schedule : {mhs::queue_schedule::round_robin, mhs::queue_schedule::dts}) {
      const mhs::mha_options o{.w1 = 2.0, .w2 = 2.0, .anytime = true, .schedule = schedule};
      const std::string where = GetParam() + " line " + std::to_string(s.line) + " " +
                                std::string(mhs::to_string(schedule));
      for (const auto& [engine, r] : {std::pair{"smha", mhs::smha_star(p, start, is_goal, anchor, inad, o)},
                                      std::pair{"imha", mhs::imha_star(p, start, is_goal, anchor, inad, o)}}) {
        expect_solutions_within(r, s.optimal, where + " " + engine);
        EXPECT_NEAR(r.cost, s.optimal, tolerance(s.optimal)) << where << " " << engine;
        EXPECT_DOUBLE_EQ(r.solutions.back().bound, 1.0) << where << " " << engine;
      }
    }
  }
}

TEST_P(AnytimeGrid, DtsKeepsSmhaAndImhaWithinTheirBound) {
  const grid_problem<connectivity::eight> p(map);
  const differential_tables pivots(map, 4);
  for (std::size_t i = 0; i < scen.size(); i += stride()) {
    const auto& s = scen[i];
    const auto goal = p.cell(s.goal_x, s.goal_y);
    const auto is_goal = [goal](std::uint32_t c) { return c == goal; };
    const auto anchor = octile_distance{{p.layout(), s.goal_x, s.goal_y}};
    const auto inad = std::tuple{pivots.to(p.layout(), s.goal_x, s.goal_y),
                                 manhattan_distance{{p.layout(), s.goal_x, s.goal_y}}};
    const mhs::mha_options o{.w1 = 2.0, .w2 = 1.5, .schedule = mhs::queue_schedule::dts};
    for (const auto& r : {mhs::smha_star(p, p.cell(s.start_x, s.start_y), is_goal, anchor, inad, o),
                          mhs::imha_star(p, p.cell(s.start_x, s.start_y), is_goal, anchor, inad, o)}) {
      ASSERT_TRUE(r.solved()) << GetParam() << " line " << s.line;
      EXPECT_GE(r.cost, s.optimal - tolerance(s.optimal));
      EXPECT_LE(r.cost, 3.0 * s.optimal + tolerance(s.optimal)) << GetParam() << " line " << s.line;
    }
  }
}

TEST_P(AnytimeGrid, ALimitAfterTheFirstSolutionLeavesTheSearchSolved) {
  const grid_problem<connectivity::eight> p(map);
  // The longest query whose ARA* improves its first solution.
  for (std::size_t i = scen.size(); i-- > 0;) {
    const auto& s = scen[i];
    const auto goal = p.cell(s.goal_x, s.goal_y);
    const auto is_goal = [goal](std::uint32_t c) { return c == goal; };
    const auto h = octile_distance{{p.layout(), s.goal_x, s.goal_y}};
    const auto start = p.cell(s.start_x, s.start_y);
    const auto full = mhs::arastar(p, start, is_goal, h, {.initial_weight = 5});
    const std::uint64_t first = full.solutions.front().expansions;
    if (full.solutions.size() < 2 || first + 1 >= full.stats.expansions) continue;
    mhs::stop_condition stop;
    stop.max_expansions = first + 1;
    const auto cut = mhs::arastar(p, start, is_goal, h, {.initial_weight = 5, .stop = stop});
    EXPECT_TRUE(cut.solved());
    EXPECT_EQ(cut.stats.stopped_by, mhs::stop_reason::expansion_limit);
    expect_solutions_within(cut, s.optimal, GetParam());
    EXPECT_FALSE(cut.path.empty());
    EXPECT_LE(cut.cost, full.solutions.front().cost);
    // Stopped before any solution: stopped, as any engine.
    stop.max_expansions = 1;
    const auto none = mhs::arastar(p, start, is_goal, h, {.initial_weight = 5, .stop = stop});
    EXPECT_EQ(none.status, mhs::status::stopped);
    EXPECT_TRUE(none.solutions.empty());
    return;
  }
  // arena is open enough that every first solution is proven optimal at once.
  if (GetParam() != "arena") FAIL() << "no query of " << GetParam() << " improves its first solution";
}

TEST_P(AnytimeGrid, WhereverALimitStrikesEverySolutionKeepsItsBound) {
  const grid_problem<connectivity::eight> p(map);
  const differential_tables pivots(map, 4);
  for (std::size_t i = scen.size() / 2; i < scen.size(); i += std::max<std::size_t>(1, scen.size() / 16)) {
    const auto& s = scen[i];
    const auto goal = p.cell(s.goal_x, s.goal_y);
    const auto is_goal = [goal](std::uint32_t c) { return c == goal; };
    const auto h = octile_distance{{p.layout(), s.goal_x, s.goal_y}};
    const auto inad = std::tuple{pivots.to(p.layout(), s.goal_x, s.goal_y),
                                 manhattan_distance{{p.layout(), s.goal_x, s.goal_y}}};
    const auto start = p.cell(s.start_x, s.start_y);
    const auto full = mhs::arastar(p, start, is_goal, h, {.initial_weight = 5});
    for (int k = 1; k <= 9; ++k) {
      mhs::stop_condition stop;
      stop.max_expansions = std::max<std::uint64_t>(1, full.stats.expansions * k / 10);
      const std::string where = GetParam() + " line " + std::to_string(s.line) + " limit " +
                                std::to_string(stop.max_expansions);
      const auto a = mhs::arastar(p, start, is_goal, h, {.initial_weight = 5, .stop = stop});
      if (a.solved()) expect_solutions_within(a, s.optimal, "arastar " + where);
      const mhs::mha_options o{.w1 = 3, .w2 = 2, .stop = stop, .anytime = true};
      const auto m = mhs::smha_star(p, start, is_goal, h, inad, o);
      if (m.solved()) expect_solutions_within(m, s.optimal, "smha " + where);
      const auto n = mhs::imha_star(p, start, is_goal, h, inad, o);
      if (n.solved()) expect_solutions_within(n, s.optimal, "imha " + where);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Small, AnytimeGrid,
                         ::testing::Values("arena", "den312d", "Boston_0_256", "Berlin_0_256"));
INSTANTIATE_TEST_SUITE_P(Large, AnytimeGrid,
                         ::testing::Values("brc202d", "8room_000", "maze512-32-9",
                                           "random512-40-5"));

} // namespace
