// Parking benchmarks: the per-plan set-up stages on their own (distance transform, 2D Dijkstra
// table) as the lot grows in area and the grid in resolution; Reeds-Shepp evaluation; and whole
// plans of the generated lot's slot 27. Names: BM_<What>_<Variant>. Inputs are built outside the
// timed loop.
#include <benchmark/benchmark.h>

#include <random>

#include "mhs/heuristics/grid_dijkstra.hpp"
#include "mhs/heuristics/reeds_shepp.hpp"
#include "mhs/parking/lot.hpp"
#include "mhs/parking/occupancy.hpp"
#include "mhs/parking/planner.hpp"

namespace {

using namespace mhs::parking;

/// The parallel lot with `slots` slots (area grows with it), enter case of its last far slot.
scenario lot_case_with(int slots) {
  const auto cases = generate_lot({.slots = slots}, tpcap_vehicle());
  return parse_tpcap(tpcap_csv(cases[cases.size() - 4]), "lot");
}

double area_m2(const scenario& s) {
  const bounding_box b = s.bounds();
  return (b.x1 - b.x0 + 10) * (b.y1 - b.y0 + 10); // with the 5 m margin each side
}

// Args: slots (28 -> about 73 x 38 m with the margin), resolution in cm.
void BM_DistanceTransform_Lot(benchmark::State& state) {
  const scenario s = lot_case_with(static_cast<int>(state.range(0)));
  const double res = static_cast<double>(state.range(1)) / 100.0;
  std::size_t cells = 0;
  for (auto _ : state) {
    const occupancy_grid g(s, res, 5.0, 100'000'000);
    cells = static_cast<std::size_t>(g.width()) * g.height();
    benchmark::DoNotOptimize(g.distance(0, 0));
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["area_m2"] = area_m2(s);
  state.counters["ns_per_cell"] =
      benchmark::Counter(static_cast<double>(cells) * state.iterations() * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DistanceTransform_Lot)
    ->ArgsProduct({{8, 28, 112}, {20, 10, 5}})
    ->Unit(benchmark::kMillisecond);

// The 2D cost-to-go table from the goal on the passable cells of a grid at the given resolution.
void BM_GridDijkstra_Lot(benchmark::State& state) {
  const scenario s = lot_case_with(static_cast<int>(state.range(0)));
  const double res = static_cast<double>(state.range(1)) / 100.0;
  const occupancy_grid g(s, res, 5.0, 100'000'000);
  const auto passable = g.passable();
  const int gx = g.cell_x(s.goal.x), gy = g.cell_y(s.goal.y);
  for (auto _ : state) {
    const mhs::grid_dijkstra table(g.width(), g.height(), passable, gx, gy, res);
    benchmark::DoNotOptimize(table(0, 0));
  }
  const double cells = static_cast<double>(g.width()) * g.height();
  state.counters["cells"] = cells;
  state.counters["area_m2"] = area_m2(s);
  state.counters["ns_per_cell"] = benchmark::Counter(
      cells * state.iterations() * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GridDijkstra_Lot)
    ->ArgsProduct({{8, 28, 112}, {60, 30, 15}})
    ->Unit(benchmark::kMillisecond);

/// Random pose pairs within 20 m, the same for every Reeds-Shepp benchmark.
std::vector<std::pair<mhs::pose2d, mhs::pose2d>> pose_pairs() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-20, 20), th(-M_PI, M_PI);
  std::vector<std::pair<mhs::pose2d, mhs::pose2d>> out(1024);
  for (auto& [a, b] : out)
    a = {xy(rng), xy(rng), th(rng)}, b = {xy(rng), xy(rng), th(rng)};
  return out;
}

void BM_ReedsShepp_Distance_Mhs(benchmark::State& state) {
  const auto pairs = pose_pairs();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ & 1023];
    benchmark::DoNotOptimize(mhs::reeds_shepp_shortest(a, b, 3.0).length());
  }
  state.counters["evals/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReedsShepp_Distance_Mhs);

// Whole plans of slot 27 of the default lot, entering (the paper's headline case), per planner.
void BM_Plan_ParallelLotSlot27(benchmark::State& state) {
  const scenario s = lot_case_with(28);
  plan_options o;
  o.planner = static_cast<planner_kind>(state.range(0));
  o.direction = state.range(1) != 0 ? search_direction::both_ways : search_direction::one_way;
  plan_result r;
  for (auto _ : state)
    r = plan(s, tpcap_vehicle(), o);
  state.SetLabel(planner_name(o) + " " + r.status);
  state.counters["expansions"] = static_cast<double>(r.kpis.expanded_states);
  state.counters["path_m"] = r.kpis.path_length_m;
}
BENCHMARK(BM_Plan_ParallelLotSlot27)
    ->ArgsProduct({{static_cast<int>(planner_kind::hybrid_astar),
                    static_cast<int>(planner_kind::smha), static_cast<int>(planner_kind::imha)},
                   {0, 1}})
    ->Unit(benchmark::kMillisecond);

// The same plans on the lot's environment prepared once (collision map, checker, 2D raster), as
// re-planning in one lot runs them.
void BM_Plan_ParallelLotSlot27Prepared(benchmark::State& state) {
  const scenario s = lot_case_with(28);
  const environment env(s, tpcap_vehicle());
  plan_options o;
  o.planner = static_cast<planner_kind>(state.range(0));
  o.direction = state.range(1) != 0 ? search_direction::both_ways : search_direction::one_way;
  plan_result r;
  for (auto _ : state)
    r = plan(env, s.to_file(s.start), s.to_file(s.goal), o);
  state.SetLabel(planner_name(o) + " " + r.status);
  state.counters["expansions"] = static_cast<double>(r.kpis.expanded_states);
  state.counters["path_m"] = r.kpis.path_length_m;
}
BENCHMARK(BM_Plan_ParallelLotSlot27Prepared)
    ->ArgsProduct({{static_cast<int>(planner_kind::smha)}, {1}})
    ->Unit(benchmark::kMillisecond);

} // namespace
