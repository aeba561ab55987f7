// Can the car's footprint get from one pose to another at all, however it steers? A lattice
// search that runs dry proves nothing (one state per cell can lose the way), so this is what
// lets a plan say no_solution and mean it.
// The poses (x, y, heading) of the planning region are cut into cells. A cell is blocked when
// every pose in it overlaps an obstacle, which holds when the footprint at the cell's centre,
// shrunk on every side by the farthest any footprint point moves within the cell, meets one
// (collision_checker::surely_overlaps). A collision-free motion of any kind, steered or not,
// forwards or back, passes only through cells that are not blocked, each touching the one
// before (26 neighbours, headings wrapping round). So when no chain of such cells joins the
// two poses' cells, no collision-free motion joins the poses.
// Two searches, one from each pose and best first toward the other, share the turns: when the
// poses are joined they meet after few cells, and when they are not, the pose with fewer
// reachable cells (a goal in a closed room, a car boxed in) runs out first. The start's search
// is led by the goal's 2D table (the way round obstacles): led by the straight line, it fills
// every cell of poses behind an island before it goes round.
#pragma once

#include <chrono>
#include <cstddef>

#include "mhs/parking/environment.hpp"

namespace mhs::parking {

enum class reachability {
  connected, ///< a chain of cells joins the poses (a motion may or may not exist)
  separated, ///< no collision-free motion of the footprint joins the poses
  unknown    ///< the cell budget or the deadline ran out first
};

struct reachability_options {
  double xy_cell = 0.1;            ///< metres
  int heading_bins = 240;          ///< 1.5 degrees each
  std::size_t max_cells = 500'000; ///< cells tested before giving up (about 0.25 s)
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// Whether the footprint can move from `from` to `to` (both in env's local frame, both free)
/// without touching an obstacle, by any motion that keeps its rear axle in the region.
reachability footprint_reachability(const environment& env, const pose2d& from, const pose2d& to,
                                    const reachability_options& options = {});

} // namespace mhs::parking
