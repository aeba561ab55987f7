// Trees from both ends (RRT-Connect, after Kuffner and LaValle 2000) on the arm's joint steps:
// one tree grows from the start and one from the goal configurations (goal_configurations.hpp).
// Each round draws a state at random (every joint uniform over its steps), walks the nearer tree
// from its nearest state toward it by the straight walk (arm_domain::walk_step) as far as the
// steps are free, and then walks the other tree from its nearest state to the new one as far as
// they are free. The trees swap roles every round. When a walk reaches its target, the two
// trees' paths join, and the joined path's detours are cut: from each state, the farthest later
// one that a free straight walk reaches in fewer steps, pass after pass while one shortens it.
// Nearest is by the farthest any point of the arm moves: the largest over joints of the steps
// apart times delta_i times the length of links i..N-1.
// Every step of the joined path is tested as it is driven, from the start toward the goal (the
// goal tree's walks are tested backwards), so the path is collision-free over its whole motion,
// as a search's is. It has no bound on its cost, and finding nothing proves nothing. This is
// what the arm planner falls back on when its search runs out of its share of the time: the
// search's heuristics follow the end effector, and an arm that must first fold away from the
// goal leaves them in a local minimum that random states get out of (docs/robots.md).
// Deterministic for a seed, up to the stop condition.
#pragma once

#include <cstdint>
#include <vector>

#include "mhs/arm/arm_domain.hpp"
#include "mhs/search/result.hpp"

namespace mhs::arm {

struct connect_options {
  std::uint64_t seed = 1;
};

struct connect_result {
  std::vector<arm_state> path; ///< start first, one joint step apart; empty when none was found
  std::uint64_t samples = 0;   ///< random states drawn
  std::size_t nodes = 0;       ///< states in both trees
  stop_reason stopped_by = stop_reason::none;
};

/// A path from d's start to one of `goals` (valid configurations in the goal cell), or none when
/// there are no goals or `stop` ends the search first (stopped_by says why). The stop
/// condition's time limit, cancel flag and node limit apply; `max_expansions` counts samples.
connect_result connect_trees(const arm_domain& d, const std::vector<arm_state>& goals,
                             const stop_condition& stop, const connect_options& o = {});

} // namespace mhs::arm
