// Path shortcutting: a planned path (dense samples, each with its direction of travel) is made
// cheaper by replacing pieces of it with Reeds-Shepp curves, which a car drives exactly (full lock
// or straight). A piece between two waypoints is replaced when the cheapest word between its ends
// costs less by the domain's own rule (length, times the reverse factor when reversing, plus the
// switch penalty at every change of direction, the changes where the piece meets the rest of the
// path included) and is collision-free. The search works on a lattice and stops at the first
// path within its bound; this takes out the detours and wiggles that leaves, as path
// simplification does for sampling planners. Waypoints are the path's cusps and points spaced
// along it; from each one, the farthest waypoint first. Passes from the start to the end repeat
// until one replaces nothing, since a replacement brings new waypoints and new directions at its
// ends; a later pass tries only the pieces that start or end at a sample changed since (any other
// would fail again: the same word, against a piece that costs no more than it did).
// Deterministic, and bounded in attempts over all passes.
#pragma once

#include <utility>
#include <vector>

#include "mhs/parking/hybrid_domain.hpp"

namespace mhs::parking {

struct shortcut_options {
  double waypoint_spacing = 1.5; ///< metres of path between waypoints (cusps are waypoints too)
  int max_attempts = 300;        ///< Reeds-Shepp words tried, at most, over all passes
  double min_gain = 0.01;        ///< a replacement must save at least this much cost
};

struct shortcut_stats {
  int attempts = 0, replaced = 0;
  double cost_before = 0, cost_after = 0;
};

/// The cost of a sampled path by d's rule (d must not be time-reversed: the samples are driven
/// in forward time). path[0] is the start (its direction is ignored).
double sampled_cost(const hybrid_domain& d, const std::vector<std::pair<pose2d, int>>& path);

/// Shortcuts `path` in place, resampled at `step` metres along each replacement. Its ends stay.
shortcut_stats shortcut(const hybrid_domain& d, std::vector<std::pair<pose2d, int>>& path,
                        double step, const shortcut_options& o = {});

} // namespace mhs::parking
