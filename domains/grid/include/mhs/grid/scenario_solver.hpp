// Solves MovingAI scenarios on one map with a planner chosen at run time: A* and weighted A* with
// the octile distance, SMHA* and IMHA* with it as the anchor and a differential heuristic and the
// Manhattan distance as inadmissible queues, or bidirectional A*. `mhs grid` and the Python
// package both solve through it.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "mhs/grid/grid_heuristics.hpp"
#include "mhs/grid/grid_problem.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/search/planner_choice.hpp"

namespace mhs::grid {

class scenario_solver {
public:
  /// `pivots` is the differential heuristic's pivot count (built only for SMHA* and IMHA*).
  scenario_solver(const grid_map& map, const planner_options& o, int pivots = 4);
  ~scenario_solver();

  search_result<std::uint32_t, double> solve(const scenario& s) const;
  /// The (x, y) of a state of a returned path.
  std::pair<int, int> xy(std::uint32_t cell) const;
  /// Whether a solved cost lies within [optimal, bound * optimal], to the scen file's rounding.
  static bool within_bound(double cost, double optimal, double bound);

private:
  planner_options options_;
  grid_problem<connectivity::eight> problem_;
  std::unique_ptr<differential_tables> pivots_;
};

} // namespace mhs::grid
