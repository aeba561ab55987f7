// A robot's shape and the cells it sweeps along a motion, shared by the robot domains.
// A motion is a polyline of poses (x, y, heading) in cell units, driven as straight-line
// interpolation of position and heading between consecutive poses. swept_cells() returns a
// superset of every cell the shape meets anywhere along it, so a motion whose cells are all free
// is collision-free over its whole sweep, not only at its poses:
// - point: the cells whose interior each segment crosses, plus the cells of the poses (exact);
// - circle: the cells within the radius of each segment (exact: the sweep of a disk moving on a
//   segment is the segment grown by the radius);
// - polygon: each segment is cut into steps along which no point of the shape moves more than
//   `slack` (|step| + reach * |turn| <= slack, reach = the farthest vertex), and every cell within
//   `slack` of the shape at a step is taken. Every point of the shape stays within `slack` of its
//   place at the nearest earlier step, hence inside the taken cells.
#pragma once

#include <vector>

#include "mhs/robot/swept_cells.hpp"

namespace mhs::robot {

struct footprint {
  enum class kind { point, circle, polygon };
  kind shape = kind::point;
  double radius = 0.0;          ///< metres, for a circle
  std::vector<point2> polygon;  ///< metres in the robot's frame (x forward), for a polygon

  static footprint make_point() { return {}; }
  static footprint make_circle(double r) { return {kind::circle, r, {}}; }
  static footprint make_polygon(std::vector<point2> p) { return {kind::polygon, 0.0, std::move(p)}; }
  /// The largest distance from the reference point to the shape, metres.
  double reach() const;
};

struct pose_cells {
  double x = 0, y = 0, theta = 0; ///< cell units and radians
};

/// The cells `shape` sweeps along `motion` (cell units; the shape is scaled by 1 / cell_size).
/// `slack` (cell units, > 0) bounds the polygon's sampling; the result is sorted and unique.
std::vector<cell2> swept_cells(const footprint& shape, double cell_size,
                               const std::vector<pose_cells>& motion, double slack = 0.25);

/// The cells the shape covers at one pose (for drawing and for checking a start or goal).
std::vector<cell2> covered_cells(const footprint& shape, double cell_size, const pose_cells& pose);

} // namespace mhs::robot
