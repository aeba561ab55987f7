// Solves one sliding-tile instance with a planner chosen at run time: A* and weighted A* with the
// Manhattan distance, SMHA* and IMHA* with it as the anchor and linear conflict and Manhattan plus
// misplaced tiles as inadmissible queues, or bidirectional A* (Manhattan distance toward each
// end). `mhs puzzle` and the Python package both solve through it.
#pragma once

#include <string>

#include "mhs/puzzle/instances.hpp"
#include "mhs/search/planner_choice.hpp"

namespace mhs::puzzle {

struct instance_result {
  search_result<int, int> search; ///< status, cost and counters (no path: see moves)
  std::string moves;              ///< moves of the blank, U/D/L/R, when solved
  bool unsolvable_parity = false; ///< no_solution proved by the parity test, with no search
};

instance_result solve_instance(const puzzle_instance& instance, const planner_options& o);

} // namespace mhs::puzzle
