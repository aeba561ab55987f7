// The planning region rasterised: an occupancy grid over the bounding box of the start, goal and
// obstacles plus a margin, and its Euclidean distance transform (Felzenszwalb & Huttenlocher,
// exact, O(cells)). A cell is occupied when an obstacle polygon may touch it (its centre is inside,
// or an edge sample falls in it), so distances are conservative within `slack()`.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mhs/parking/scenario.hpp"
#include "mhs/search/page_buffer.hpp"

namespace mhs::parking {

/// floor(v) as an int, for v within int's range: the truncation, less one below a negative
/// non-integer (std::floor is a library call on the baseline x86-64 target).
inline int floor_int(double v) {
  const int i = static_cast<int>(v);
  return i - (v < i ? 1 : 0);
}

class occupancy_grid {
public:
  /// Throws mhs::input_error when the region would exceed max_cells.
  occupancy_grid(const scenario& s, double resolution, double margin, std::size_t max_cells);

  double resolution() const { return res_; }
  int width() const { return width_; }
  int height() const { return height_; }
  point origin() const { return origin_; }
  std::span<const std::uint8_t> occupied() const { return {occ_.data(), occ_.size()}; }
  /// Free cells (1) and occupied (0), for grid searches.
  std::vector<std::uint8_t> passable() const;

  int cell_x(double x) const { return floor_int((x - origin_.x) / res_); }
  int cell_y(double y) const { return floor_int((y - origin_.y) / res_); }
  bool in_bounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  point center(int cx, int cy) const {
    return {origin_.x + (cx + 0.5) * res_, origin_.y + (cy + 0.5) * res_};
  }

  /// Distance from the centre of cell (cx, cy) to the nearest occupied cell centre; 0 outside.
  double distance(int cx, int cy) const {
    return in_bounds(cx, cy) ? dist_[static_cast<std::size_t>(cy) * width_ + cx] : 0.0;
  }
  /// Lower and upper bounds on the true clearance of point p to every obstacle, from one lookup,
  /// and whether p lies in the region at all (outside, the bounds say nothing).
  struct clearance_bounds {
    double lower, upper;
    bool inside;
  };
  clearance_bounds clearance(point p) const {
    const int cx = cell_x(p.x), cy = cell_y(p.y);
    const double d = distance(cx, cy);
    // (An occupied cell holds an obstacle point within half a diagonal of its centre.)
    return {d - slack(), d + 2 * 0.7072 * res_, in_bounds(cx, cy)};
  }
  double clearance_lower(point p) const { return clearance(p).lower; }
  /// The error of the raster for a lower bound: the point is up to half a cell diagonal from its
  /// cell's centre, the nearest obstacle point up to half a diagonal plus half the edge-sampling
  /// step from the centre of an occupied cell.
  double slack() const { return res_ * (2 * 0.7072 + 0.125); }

private:
  void rasterise(const polygon& p);
  void distance_transform();

  double res_;
  int width_ = 0, height_ = 0;
  point origin_;
  page_buffer<std::uint8_t> occ_; // written whole at once, as dist_ is
  page_buffer<float> dist_;       // metres; float halves the memory (and page faults) of a plan
};

} // namespace mhs::parking
