// Grid benchmarks: the engine's A* against boost::astar_search on the same maps and queries,
// plus SMHA*. Names: BM_<Algo>_<Domain>_<Map>. Setup stays outside the timed loop.
#include <benchmark/benchmark.h>

#include <boost/graph/astar_search.hpp>

#include "mhs/grid/bgl_adapter.hpp"
#include "mhs/grid/grid_heuristics.hpp"
#include "mhs/grid/grid_problem.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/search/astar.hpp"
#include "mhs/search/mha_star.hpp"

namespace {

using namespace mhs::grid;

struct map_fixture {
  grid_map map;
  std::vector<scenario> scen; // every 10th line, so one iteration spans all difficulties
  explicit map_fixture(const std::string& name) {
    const std::string dir = std::string(MHS_DATA_DIR) + "/movingai/";
    map = load_movingai_map(dir + name + ".map");
    const auto all = load_movingai_scen(dir + name + ".map.scen", &map);
    for (std::size_t i = 0; i < all.size(); i += 10)
      scen.push_back(all[i]);
  }
};

const map_fixture& fixture(const std::string& name) {
  static std::map<std::string, map_fixture> cache; // benchmark setup only, never engine state
  return cache.try_emplace(name, name).first->second;
}

void BM_AStar_Grid(benchmark::State& st, const std::string& name) {
  const auto& f = fixture(name);
  const grid_problem problem(f.map);
  mhs::astar_engine engine(problem);
  std::uint64_t expansions = 0;
  for (auto _ : st) {
    for (const auto& s : f.scen) {
      const auto goal = problem.cell(s.goal_x, s.goal_y);
      const auto r = engine.solve(
          problem.cell(s.start_x, s.start_y), [goal](std::uint32_t c) { return c == goal; },
          octile_distance{{problem.layout(), s.goal_x, s.goal_y}});
      expansions += r.stats.expansions;
      benchmark::DoNotOptimize(r.cost);
    }
  }
  st.counters["expansions/s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  st.counters["queries"] = static_cast<double>(f.scen.size());
}

struct found_goal {};
struct goal_visitor : boost::default_astar_visitor {
  std::size_t goal;
  std::uint64_t* expansions;
  template <class G> void examine_vertex(std::size_t u, const G&) {
    ++*expansions;
    if (u == goal) throw found_goal{};
  }
};
struct bgl_octile : boost::astar_heuristic<boost_grid_graph, double> {
  octile_distance h;
  explicit bgl_octile(octile_distance d) : h(d) {}
  double operator()(std::size_t v) const { return h(static_cast<std::uint32_t>(v)); }
};

void BM_BoostAStar_Grid(benchmark::State& st, const std::string& name) {
  const auto& f = fixture(name);
  const grid_problem problem(f.map);
  const boost_grid_graph g = to_boost_graph(problem);
  std::vector<double> dist(num_vertices(g));
  std::uint64_t expansions = 0;
  for (auto _ : st) {
    for (const auto& s : f.scen) {
      const std::size_t goal = problem.cell(s.goal_x, s.goal_y);
      try {
        boost::astar_search(
            g, problem.cell(s.start_x, s.start_y),
            bgl_octile(octile_distance{{problem.layout(), s.goal_x, s.goal_y}}),
            boost::distance_map(dist.data()).visitor(goal_visitor{{}, goal, &expansions}));
      } catch (const found_goal&) {
      }
      benchmark::DoNotOptimize(dist[goal]);
    }
  }
  st.counters["expansions/s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  st.counters["queries"] = static_cast<double>(f.scen.size());
}

void BM_Smha_Grid(benchmark::State& st, const std::string& name) {
  const auto& f = fixture(name);
  const grid_problem problem(f.map);
  const differential_tables pivots(f.map, 4);
  std::uint64_t expansions = 0;
  for (auto _ : st) {
    for (const auto& s : f.scen) {
      const auto goal = problem.cell(s.goal_x, s.goal_y);
      const auto r =
          mhs::smha_star(problem, problem.cell(s.start_x, s.start_y),
                         [goal](std::uint32_t c) { return c == goal; },
                         octile_distance{{problem.layout(), s.goal_x, s.goal_y}},
                         std::tuple{pivots.to(problem.layout(), s.goal_x, s.goal_y),
                                    manhattan_distance{{problem.layout(), s.goal_x, s.goal_y}}},
                         {.w1 = 1.5, .w2 = 1.5});
      expansions += r.stats.expansions;
      benchmark::DoNotOptimize(r.cost);
    }
  }
  st.counters["expansions/s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
}

#define MHS_GRID_BENCH(map, id)                                                                    \
  BENCHMARK_CAPTURE(BM_AStar_Grid, id, std::string(map))->Unit(benchmark::kMillisecond);           \
  BENCHMARK_CAPTURE(BM_BoostAStar_Grid, id, std::string(map))->Unit(benchmark::kMillisecond);      \
  BENCHMARK_CAPTURE(BM_Smha_Grid, id, std::string(map))->Unit(benchmark::kMillisecond);

MHS_GRID_BENCH("den312d", den312d)
MHS_GRID_BENCH("Boston_0_256", Boston_0_256)
MHS_GRID_BENCH("brc202d", brc202d)
MHS_GRID_BENCH("random512-40-5", random512_40_5)

} // namespace
