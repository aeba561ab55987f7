// The Boost.Graph adapter: the engine on a BGL graph agrees with boost::astar_search and
// boost::dijkstra_shortest_paths on the same MovingAI map, and with the native grid problem.
#include <gtest/gtest.h>

#include <boost/graph/astar_search.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include "mhs/grid/bgl_adapter.hpp"
#include "mhs/grid/grid_heuristics.hpp"
#include "mhs/search/astar.hpp"

namespace {

using namespace mhs::grid;

struct found_goal {};
struct goal_visitor : boost::default_astar_visitor {
  std::size_t goal;
  explicit goal_visitor(std::size_t g) : goal(g) {}
  template <class G> void examine_vertex(std::size_t u, const G&) {
    if (u == goal) throw found_goal{};
  }
};
struct bgl_octile : boost::astar_heuristic<boost_grid_graph, double> {
  octile_distance h;
  explicit bgl_octile(octile_distance d) : h(d) {}
  double operator()(std::size_t v) const { return h(static_cast<std::uint32_t>(v)); }
};

TEST(BoostGraph, EngineAgreesWithBoostAstarAndDijkstra) {
  const auto map = load_movingai_map(std::string(MHS_DATA_DIR) + "/movingai/den312d.map");
  const auto scen =
      load_movingai_scen(std::string(MHS_DATA_DIR) + "/movingai/den312d.map.scen", &map);
  const grid_problem grid(map);
  const boost_grid_graph g = to_boost_graph(grid);
  const auto weights = get(boost::edge_weight, g);
  const bgl_problem problem(g, weights);
  for (std::size_t i = 0; i < scen.size(); i += 7) {
    const auto& s = scen[i];
    const std::size_t start = grid.cell(s.start_x, s.start_y), goal = grid.cell(s.goal_x, s.goal_y);
    const octile_distance h{{grid.layout(), s.goal_x, s.goal_y}};

    const auto mine = mhs::astar(
        problem, start, [goal](std::size_t v) { return v == goal; },
        [&h](std::size_t v) { return h(static_cast<std::uint32_t>(v)); });
    ASSERT_TRUE(mine.solved());

    std::vector<double> dist(num_vertices(g));
    try {
      boost::astar_search(g, start, bgl_octile(h),
                          boost::distance_map(dist.data()).visitor(goal_visitor(goal)));
      FAIL() << "boost::astar_search did not reach the goal";
    } catch (const found_goal&) {
    }
    std::vector<double> dij(num_vertices(g));
    boost::dijkstra_shortest_paths(g, start, boost::distance_map(dij.data()));

    EXPECT_NEAR(mine.cost, dist[goal], 1e-9);
    EXPECT_NEAR(mine.cost, dij[goal], 1e-9);
    EXPECT_NEAR(mine.cost, s.optimal, 1e-6);
  }
}

} // namespace
