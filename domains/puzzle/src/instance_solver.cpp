#include "mhs/puzzle/instance_solver.hpp"

#include <cstdlib>

#include "mhs/puzzle/puzzle_heuristics.hpp"
#include "mhs/puzzle/sliding_puzzle.hpp"
#include "mhs/search/bidirectional.hpp"

namespace mhs::puzzle {

namespace {

/// The Manhattan distance toward an arbitrary target board (the backward search's heuristic).
template <int N> struct manhattan_to_board {
  puzzle_state<N> target;
  int operator()(const puzzle_state<N>& s) const {
    int h = 0;
    for (int i = 0; i < N * N; ++i) {
      if (s.tiles[i] == 0) continue;
      int j = 0;
      while (target.tiles[j] != s.tiles[i])
        ++j;
      h += std::abs(i / N - j / N) + std::abs(i % N - j % N);
    }
    return h;
  }
};

template <int N> instance_result solve(const puzzle_instance& inst, const planner_options& o) {
  using state = puzzle_state<N>;
  const sliding_puzzle<N> problem;
  const state goal = state::goal();
  const state start = state::from(inst.tiles);
  instance_result out;
  if (!solvable(start)) {
    out.search.status = status::no_solution;
    out.unsolvable_parity = true;
    return out;
  }
  search_result<state, int> r;
  if (o.which == planner::bidirectional) {
    r = bidirectional_search(
        problem, problem, start, goal, manhattan{}, manhattan_to_board<N>{start},
        same_key_connector<sliding_puzzle<N>>{&problem}, {.weight = o.w1, .stop = stop_for(o)});
  } else {
    const auto is_goal = [&goal](const state& s) { return s == goal; };
    r = run_planner(o, problem, start, is_goal, manhattan{},
                    std::tuple{linear_conflict{}, manhattan_plus_misplaced{}});
  }
  out.search.status = r.status;
  out.search.cost = r.cost;
  out.search.stats = r.stats;
  out.search.solutions = r.solutions;
  if (r.solved()) out.moves = moves_of<N>(r.path);
  return out;
}

} // namespace

instance_result solve_instance(const puzzle_instance& instance, const planner_options& o) {
  switch (instance.n) {
  case 3: return solve<3>(instance, o);
  case 4: return solve<4>(instance, o);
  default: return solve<5>(instance, o);
  }
}

} // namespace mhs::puzzle
