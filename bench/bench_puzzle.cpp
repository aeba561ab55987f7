// 15-puzzle: SMHA*(w1, w2) against weighted A* at the same bound w1*w2, on Korf's 100.
#include <benchmark/benchmark.h>

#include "mhs/puzzle/instances.hpp"
#include "mhs/puzzle/puzzle_heuristics.hpp"
#include "mhs/puzzle/sliding_puzzle.hpp"
#include "mhs/search/astar.hpp"
#include "mhs/search/mha_star.hpp"

namespace {

using namespace mhs::puzzle;
using state = puzzle_state<4>;

std::vector<state> korf_starts() {
  std::vector<state> s;
  for (const auto& k : load_instances(std::string(MHS_DATA_DIR) + "/korf100/korf100.txt"))
    s.push_back(state::from(k.tiles));
  return s;
}

template <bool Smha> void run(benchmark::State& st) {
  const auto starts = korf_starts();
  const sliding_puzzle<4> p;
  const state goal = state::goal();
  const auto is_goal = [&](const state& s) { return s == goal; };
  std::uint64_t expansions = 0;
  long long cost = 0;
  for (auto _ : st) {
    for (const auto& s : starts) {
      const auto r = Smha
                         ? mhs::smha_star(p, s, is_goal, manhattan{},
                                          std::tuple{linear_conflict{}, manhattan_plus_misplaced{}},
                                          {.w1 = 2, .w2 = 2})
                         : mhs::astar(p, s, is_goal, manhattan{}, {.weight = 4});
      expansions += r.stats.expansions;
      cost += r.cost;
    }
  }
  st.counters["expansions/s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  st.counters["expansions/iter"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kAvgIterations);
  st.counters["mean_cost"] =
      static_cast<double>(cost) / static_cast<double>(st.iterations() * starts.size());
}

void BM_Smha_Puzzle15_Korf100(benchmark::State& st) {
  run<true>(st);
}
void BM_WAStar_Puzzle15_Korf100(benchmark::State& st) {
  run<false>(st);
}
BENCHMARK(BM_Smha_Puzzle15_Korf100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WAStar_Puzzle15_Korf100)->Unit(benchmark::kMillisecond);

} // namespace
