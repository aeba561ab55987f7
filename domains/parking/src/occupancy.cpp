#include "mhs/parking/occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>

#include "mhs/common/input_error.hpp"
#include "mhs/robot/distance_transform.hpp"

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
  occ_ = page_buffer<std::uint8_t>(static_cast<std::size_t>(width_) * height_, 0);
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
  const auto mark = [&](double x, double y) {
    const int cx = cell_x(x), cy = cell_y(y);
    if (in_bounds(cx, cy)) occ_[static_cast<std::size_t>(cy) * width_ + cx] = 1;
  };
  // Boundary: samples every quarter cell along each edge.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const point a = p[i], b = p[(i + 1) % p.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * res_))));
    for (int k = 0; k <= n; ++k)
      mark(a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n);
  }
  // Interior: cell centres inside the polygon (even-odd scanline; works for any simple polygon).
  double ymin = p[0].y, ymax = p[0].y;
  for (const auto& q : p)
    ymin = std::min(ymin, q.y), ymax = std::max(ymax, q.y);
  const int cy0 = std::max(0, cell_y(ymin)), cy1 = std::min(height_ - 1, cell_y(ymax));
  std::vector<double> xs;
  for (int cy = cy0; cy <= cy1; ++cy) {
    const double y = origin_.y + (cy + 0.5) * res_;
    xs.clear();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const point a = p[i], b = p[(i + 1) % p.size()];
      if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
      const int c0 = std::max(0, static_cast<int>(std::ceil((xs[i] - origin_.x) / res_ - 0.5)));
      const int c1 =
          std::min(width_ - 1, static_cast<int>(std::floor((xs[i + 1] - origin_.x) / res_ - 0.5)));
      for (int cx = c0; cx <= c1; ++cx)
        occ_[static_cast<std::size_t>(cy) * width_ + cx] = 1;
    }
  }
}

void occupancy_grid::distance_transform() {
  dist_ = robot::euclidean_distance_transform(occupied(), width_, height_, res_);
}

} // namespace mhs::parking
