// A parking lot prepared once for many plans: its obstacles, the collision map (occupancy grid and
// exact distance transform), the collision checker for one car, and the coarse raster of the cells
// its rear-axle centre may occupy (the 2D heuristic's grid). They depend on the lot and the car
// alone, and they are most of an easy plan's set-up, so re-planning between other poses of the same
// lot reuses them. An environment never changes once built: plans on one may run concurrently.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mhs/heuristics/grid_dijkstra.hpp"
#include "mhs/parking/collision.hpp"
#include "mhs/parking/occupancy.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/vehicle.hpp"

namespace mhs::parking {

struct map_options {
  double collision_resolution = 0.1; ///< distance-map cell, metres
  double heuristic_resolution = 0.3; ///< 2D Dijkstra cell, metres
  double margin = 5.0;               ///< planning region: bounding box plus this, metres
  std::size_t max_cells = 50'000'000;
};

/// A coarse grid over the planning region: a cell is passable (1) when the rear-axle centre may
/// stand at its centre, that is, the clearance there exceeds the footprint's smallest half-extent
/// (less the raster's errors, so that no reachable cell is lost).
struct axle_raster {
  double resolution = 0;
  point origin;
  int width = 0, height = 0;
  std::vector<std::uint8_t> passable; ///< row-major

  int cell_x(double x) const { return floor_int((x - origin.x) / resolution); }
  int cell_y(double y) const { return floor_int((y - origin.y) / resolution); }
  /// The 2D cost-to-go to the nearest of the targets' cells over these cells, with the targets'
  /// own cells let in (so a target beside an obstacle still has a table), settled only as far as
  /// it is asked.
  resumable_grid_dijkstra table_to(std::span<const pose2d> targets) const;
  resumable_grid_dijkstra table_to(const pose2d& target) const { return table_to({&target, 1}); }
};

class environment {
public:
  /// The region is the bounding box of the case's start, goal and obstacles, grown by the margin
  /// (the start and goal only widen it; plans may use any poses inside). Throws mhs::input_error
  /// when the collision map would need more than max_cells cells.
  environment(scenario lot, const vehicle& car, const map_options& options = {});
  // The checker points into the environment, which therefore stays where it was built.
  environment(const environment&) = delete;
  environment& operator=(const environment&) = delete;

  const scenario& lot() const { return lot_; }
  const vehicle& car() const { return car_; }
  const map_options& options() const { return options_; }
  const occupancy_grid& grid() const { return grid_; }
  const collision_checker& checker() const { return checker_; }
  const axle_raster& axle_cells() const { return axle_; }

  /// Whether the car's footprint at p (in the lot's local frame) lies inside the region.
  bool covers(const pose2d& p) const;

private:
  scenario lot_;
  vehicle car_;
  map_options options_;
  occupancy_grid grid_;
  collision_checker checker_;
  axle_raster axle_;
};

} // namespace mhs::parking
