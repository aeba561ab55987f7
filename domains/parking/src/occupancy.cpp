#include "mhs/parking/occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>

#include "mhs/common/input_error.hpp"
#include "mhs/robot/distance_transform.hpp"
#include "mhs/robot/swept_cells.hpp"

namespace mhs::parking {

occupancy_grid::occupancy_grid(const scenario& s, double resolution, double margin,
                               std::size_t max_cells)
    : res_(resolution) {
  const bounding_box b = s.bounds();
  const double x0 = b.x0 - margin, y0 = b.y0 - margin, x1 = b.x1 + margin, y1 = b.y1 + margin;
  const double cells = std::ceil((x1 - x0) / res_) * std::ceil((y1 - y0) / res_);
  if (!(cells <= static_cast<double>(max_cells)))
    throw make_input_error(s.name, 0,
                           "planning region " + std::to_string(static_cast<long long>(x1 - x0)) +
                               " x " + std::to_string(static_cast<long long>(y1 - y0)) +
                               " m needs " + std::to_string(static_cast<long long>(cells)) +
                               " cells at " + std::to_string(res_) + " m, over the limit of " +
                               std::to_string(max_cells));
  origin_ = {x0, y0};
  width_ = static_cast<int>(std::ceil((x1 - x0) / res_));
  height_ = static_cast<int>(std::ceil((y1 - y0) / res_));
  occ_.assign(static_cast<std::size_t>(width_) * height_, 0);
  for (const auto& p : s.obstacles)
    rasterise(p);
  distance_transform();
}

std::vector<std::uint8_t> occupancy_grid::passable() const {
  std::vector<std::uint8_t> out(occ_.size());
  for (std::size_t i = 0; i < occ_.size(); ++i)
    out[i] = occ_[i] ? 0 : 1;
  return out;
}

void occupancy_grid::rasterise(const polygon& p) {
  // Every cell whose closed square meets the polygon's closed region, by the robots' exact test.
  std::vector<robot::point2> in_cells;
  in_cells.reserve(p.size());
  for (const point& q : p)
    in_cells.push_back({(q.x - origin_.x) / res_, (q.y - origin_.y) / res_});
  std::vector<robot::cell2> cells;
  robot::polygon_cells_within(in_cells, 0.0, cells);
  for (const robot::cell2 c : cells)
    if (in_bounds(c.x, c.y)) occ_[static_cast<std::size_t>(c.y) * width_ + c.x] = 1;
}

void occupancy_grid::distance_transform() {
  dist_ = robot::euclidean_distance_transform(occ_, width_, height_, res_);
}

} // namespace mhs::parking
