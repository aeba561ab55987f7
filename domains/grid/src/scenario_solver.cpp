#include "mhs/grid/scenario_solver.hpp"

#include "mhs/search/bidirectional.hpp"

namespace mhs::grid {

scenario_solver::scenario_solver(const grid_map& map, const planner_options& o, int pivots)
    : options_(o), problem_(map) {
  if (o.which == planner::smha || o.which == planner::imha)
    pivots_ = std::make_unique<differential_tables>(map, pivots);
}

scenario_solver::~scenario_solver() = default;

search_result<std::uint32_t, double> scenario_solver::solve(const scenario& s) const {
  const auto& problem = problem_;
  const std::uint32_t start = problem.cell(s.start_x, s.start_y);
  const std::uint32_t goal = problem.cell(s.goal_x, s.goal_y);
  const octile_distance to_goal{{problem.layout(), s.goal_x, s.goal_y}};
  const auto is_goal = [goal](std::uint32_t c) { return c == goal; };
  if (options_.which == planner::bidirectional) {
    const octile_distance to_start{{problem.layout(), s.start_x, s.start_y}};
    return bidirectional_search(problem, problem, start, goal, to_goal, to_start,
                                same_key_connector<grid_problem<connectivity::eight>>{&problem},
                                {.weight = options_.w1, .stop = stop_for(options_)});
  }
  if (pivots_)
    return run_planner(options_, problem, start, is_goal, to_goal,
                       std::tuple{pivots_->to(problem.layout(), s.goal_x, s.goal_y),
                                  manhattan_distance{{problem.layout(), s.goal_x, s.goal_y}}});
  return run_planner(options_, problem, start, is_goal, to_goal, std::tuple<>{});
}

std::pair<int, int> scenario_solver::xy(std::uint32_t cell) const {
  return {problem_.layout().x_of(cell), problem_.layout().y_of(cell)};
}

bool scenario_solver::within_bound(double cost, double optimal, double bound) {
  // The scen files round to 6 significant digits or 8 decimals.
  const double tol = 5e-3 + 1e-5 * optimal;
  return cost >= optimal - tol && cost <= bound * optimal + tol;
}

} // namespace mhs::grid
