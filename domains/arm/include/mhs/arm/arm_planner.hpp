// Plans a planar arm to put its end effector in the goal cell. The anchor is the larger of two
// bounds that hold because every step moves the end effector by exactly one cell at cost 1:
// the distance from the end effector to the goal cell's square, and the king-move distance (8
// neighbours, each 1) from its cell to the goal cell over free cells. The end effector's cell is
// always free (it lies on a link that touches no blocked cell) and one step moves it to a
// neighbouring cell at most, so both are consistent and so is their max. SMHA* and IMHA* add
// SBPL's heuristic, the 2D Dijkstra distance with diagonal steps of sqrt 2, and the king-move
// distance, as inadmissible queues.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mhs/arm/arm_domain.hpp"
#include "mhs/arm/robarm.hpp"
#include "mhs/search/result.hpp"

namespace mhs::arm {

enum class planner_kind { astar, wastar, smha, imha };

struct plan_request {
  planner_kind planner = planner_kind::smha;
  double w1 = 1.0, w2 = 1.0;
  stop_condition stop{};
};

struct plan_result {
  std::string status = "no_solution"; ///< solved | no_solution | stopped | invalid_input
  std::string stopped_by, error;
  double cost = 0;                    ///< joint steps
  double bound = 1.0;
  std::vector<std::vector<double>> path; ///< joint angles (radians), start first
  std::uint64_t expanded_states = 0, generated = 0;
  std::vector<std::uint64_t> expansions_per_queue;
  std::size_t nodes = 0;
  double time_ms = 0.0;
};

plan_result plan(const arm_environment& env, const plan_request& req);

} // namespace mhs::arm
