// Reeds-Shepp lengths against OMPL 1.5.2 on 3000 pose pairs (tests/data/reeds_shepp), and the
// sampled path ending on the target pose; grid_dijkstra against the MovingAI optimal lengths, and
// its resumable form against the whole table.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "mhs/grid/movingai.hpp"
#include "mhs/heuristics/grid_dijkstra.hpp"
#include "mhs/heuristics/reeds_shepp.hpp"

namespace {

struct rs_row {
  mhs::pose2d from, to;
  double radius, length;
  std::string word;
};

std::vector<rs_row> ompl_rows() {
  std::ifstream in(std::string(MHS_DATA_DIR) + "/reeds_shepp/ompl_reference.csv");
  std::string line;
  std::getline(in, line); // header
  std::vector<rs_row> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::stringstream ss(line);
    std::string f[9];
    for (auto& x : f)
      std::getline(ss, x, ',');
    rows.push_back({{std::stod(f[0]), std::stod(f[1]), std::stod(f[2])},
                    {std::stod(f[3]), std::stod(f[4]), std::stod(f[5])},
                    std::stod(f[6]),
                    std::stod(f[7]),
                    f[8]});
  }
  return rows;
}

TEST(ReedsShepp, MatchesOmplOnEveryReferenceRow) {
  const auto rows = ompl_rows();
  ASSERT_EQ(rows.size(), 3000u);
  std::size_t same_word = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const auto p = mhs::reeds_shepp_shortest(r.from, r.to, r.radius);
    ASSERT_NEAR(p.length(), r.length, 1e-6 * std::max(1.0, r.length))
        << "row " << i + 2 << " " << p.word();
    const auto end = p.at(r.from, p.length());
    ASSERT_NEAR(end.x, r.to.x, 1e-6) << "row " << i + 2;
    ASSERT_NEAR(end.y, r.to.y, 1e-6) << "row " << i + 2;
    ASSERT_NEAR(mhs::wrap_angle(end.theta - r.to.theta), 0.0, 1e-6) << "row " << i + 2;
    same_word += p.word() == r.word;
  }
  // Words may differ only where several words tie; that is rare.
  EXPECT_GT(same_word, rows.size() * 95 / 100);
}

TEST(ReedsShepp, CheapestWordMinimisesItsCostAndEndsOnTarget) {
  // Reverse at three times the price, plus 2 per change of direction: the cheapest word never
  // costs more than the shortest one, is never shorter, and still reaches the target.
  const auto cost = [](const auto&, const std::array<double, 5>& l) {
    double c = 0;
    int prev = 0;
    for (const double d : l) {
      if (std::abs(d) < 1e-12) continue;
      const int dir = d > 0 ? 1 : -1;
      c += std::abs(d) * (dir < 0 ? 3.0 : 1.0) + (prev != 0 && prev != dir ? 2.0 : 0.0);
      prev = dir;
    }
    return c;
  };
  const auto rows = ompl_rows();
  std::size_t cheaper = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const auto shortest = mhs::reeds_shepp_shortest(r.from, r.to, r.radius);
    const auto cheapest = mhs::reeds_shepp_cheapest(r.from, r.to, r.radius, cost);
    const double c_short = cost(shortest.type, shortest.lengths);
    const double c_cheap = cost(cheapest.type, cheapest.lengths);
    ASSERT_LE(c_cheap, c_short + 1e-9) << "row " << i + 2;
    ASSERT_GE(cheapest.length(), shortest.length() - 1e-9) << "row " << i + 2;
    const auto end = cheapest.at(r.from, cheapest.length());
    ASSERT_NEAR(end.x, r.to.x, 1e-6) << "row " << i + 2;
    ASSERT_NEAR(end.y, r.to.y, 1e-6) << "row " << i + 2;
    ASSERT_NEAR(mhs::wrap_angle(end.theta - r.to.theta), 0.0, 1e-6) << "row " << i + 2;
    cheaper += c_cheap < c_short - 1e-9;
    // One pass over the words gives both choices, word for word.
    const auto [shortest_too, cheapest_too] =
        mhs::reeds_shepp_shortest_and_cheapest(r.from, r.to, r.radius, cost);
    ASSERT_EQ(shortest_too.word(), shortest.word()) << "row " << i + 2;
    ASSERT_EQ(shortest_too.length(), shortest.length()) << "row " << i + 2;
    ASSERT_EQ(cheapest_too.word(), cheapest.word()) << "row " << i + 2;
    ASSERT_EQ(cheapest_too.length(), cheapest.length()) << "row " << i + 2;
  }
  // The pricing changes the choice on a good share of the rows.
  EXPECT_GT(cheaper, rows.size() / 20);
}

TEST(ReedsShepp, SamplesAreDenseAndEndOnTarget) {
  const mhs::pose2d a{0, 0, 0}, b{-3, 4, 2.5};
  const auto p = mhs::reeds_shepp_shortest(a, b, 3.0);
  const auto pts = mhs::sample(p, a, 0.1);
  ASSERT_GE(pts.size(), 2u);
  for (std::size_t i = 1; i < pts.size(); ++i)
    EXPECT_LE(std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y), 0.1 + 1e-9);
  EXPECT_NEAR(pts.back().x, b.x, 1e-9);
  EXPECT_NEAR(pts.back().y, b.y, 1e-9);
  EXPECT_NEAR(pts.front().x, 0.0, 1e-12);
}

TEST(ReedsShepp, SymmetricAndZeroAtGoal) {
  const mhs::pose2d a{1, 2, 0.3}, b{7, -1, -2.0};
  EXPECT_NEAR(mhs::reeds_shepp_shortest(a, b, 2).length(),
              mhs::reeds_shepp_shortest(b, a, 2).length(), 1e-9);
  EXPECT_NEAR(mhs::reeds_shepp_shortest(a, a, 2).length(), 0.0, 1e-9);
}

TEST(GridDijkstra, MatchesMovingAiOptimalLengths) {
  const std::string dir = std::string(MHS_DATA_DIR) + "/movingai/";
  const auto map = mhs::grid::load_movingai_map(dir + "den312d.map");
  const auto scen = mhs::grid::load_movingai_scen(dir + "den312d.map.scen", &map);
  for (std::size_t i = 0; i < scen.size(); i += 5) {
    const auto& s = scen[i];
    const mhs::grid_dijkstra d(map.width, map.height, map.passable, s.goal_x, s.goal_y);
    EXPECT_NEAR(d(s.start_x, s.start_y), s.optimal, 1e-6) << "line " << s.line;
  }
  const mhs::grid_dijkstra blocked(map.width, map.height, map.passable, 0, 0);
  EXPECT_TRUE(std::isinf(blocked(0, 0))); // (0, 0) is a wall in den312d
}

TEST(GridDijkstra, ResumableLookupsInAnyOrderEqualTheWholeTable) {
  // The resumable form settles only what its lookups need; each answer must be final at once,
  // whatever was asked before. Scenario lines give the MovingAI optimum as well.
  const std::string dir = std::string(MHS_DATA_DIR) + "/movingai/";
  const auto map = mhs::grid::load_movingai_map(dir + "den312d.map");
  const auto scen = mhs::grid::load_movingai_scen(dir + "den312d.map.scen", &map);
  std::mt19937 rng(7);
  for (std::size_t i = 0; i < scen.size(); i += 37) {
    const auto& s = scen[i];
    const mhs::grid_dijkstra whole(map.width, map.height, map.passable, s.goal_x, s.goal_y, 0.5);
    mhs::resumable_grid_dijkstra lazy(map.width, map.height, map.passable, s.goal_x, s.goal_y, 0.5);
    EXPECT_NEAR(lazy(s.start_x, s.start_y), 0.5 * s.optimal, 1e-6) << "line " << s.line;
    std::uniform_int_distribution<int> x(-2, map.width + 1), y(-2, map.height + 1);
    for (int k = 0; k < 300; ++k) {
      const int cx = x(rng), cy = y(rng);
      EXPECT_EQ(lazy(cx, cy), whole(cx, cy)) << "line " << s.line << " at " << cx << ", " << cy;
    }
  }
}

TEST(GridDijkstra, TwoSourcesGiveTheNearerSourcesDistance) {
  // With a second source, every cell's value is the smaller of the two one-source tables; each
  // of those equals MovingAI's optimum at its scenario's start.
  const std::string dir = std::string(MHS_DATA_DIR) + "/movingai/";
  const auto map = mhs::grid::load_movingai_map(dir + "den312d.map");
  const auto scen = mhs::grid::load_movingai_scen(dir + "den312d.map.scen", &map);
  for (std::size_t i = 0; i + 1 < scen.size(); i += 53) {
    const auto &a = scen[i], &b = scen[i + 1];
    const mhs::grid_dijkstra from_a(map.width, map.height, map.passable, a.goal_x, a.goal_y);
    const mhs::grid_dijkstra from_b(map.width, map.height, map.passable, b.goal_x, b.goal_y);
    EXPECT_NEAR(from_a(a.start_x, a.start_y), a.optimal, 1e-6) << "line " << a.line;
    EXPECT_NEAR(from_b(b.start_x, b.start_y), b.optimal, 1e-6) << "line " << b.line;
    mhs::resumable_grid_dijkstra both(map.width, map.height, map.passable, a.goal_x, a.goal_y);
    both.add_source(b.goal_x, b.goal_y);
    for (int y = 0; y < map.height; y += 3)
      for (int x = 0; x < map.width; x += 3)
        EXPECT_EQ(both(x, y), std::min(from_a(x, y), from_b(x, y)))
            << "lines " << a.line << ", " << b.line << " at " << x << ", " << y;
  }
}

} // namespace
