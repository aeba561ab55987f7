#include "mhs/parking/occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "mhs/common/input_error.hpp"

namespace mhs::parking {

occupancy_grid::occupancy_grid(const scenario& s, double resolution, double margin,
                               std::size_t max_cells)
    : res_(resolution) {
  double x0 = std::min(s.start.x, s.goal.x), x1 = std::max(s.start.x, s.goal.x);
  double y0 = std::min(s.start.y, s.goal.y), y1 = std::max(s.start.y, s.goal.y);
  for (const auto& p : s.obstacles)
    for (const auto& q : p)
      x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y),
      y1 = std::max(y1, q.y);
  x0 -= margin, y0 -= margin, x1 += margin, y1 += margin;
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

namespace {
constexpr double unreached = 1e20; // finite stand-in for infinity keeps the parabola algebra exact

/// 1D squared distance transform of f (Felzenszwalb & Huttenlocher 2012) into d.
void dt1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
          std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  const auto meet = [&](int q, int p) {
    return ((f[q] + 1.0 * q * q) - (f[p] + 1.0 * p * p)) / (2.0 * q - 2.0 * p);
  };
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) {
      --k;
      s = meet(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q)
      ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}
} // namespace

void occupancy_grid::distance_transform() {
  // Columns first, by two linear scans (the input is binary, so the 1D distance is a count), both
  // row by row so memory is read in order; then the exact 1D transform along each row, in place.
  // One buffer, never zero-filled: every cell is written before it is read (fresh memory is
  // what a plan's set-up spends most on).
  const std::size_t w = static_cast<std::size_t>(width_), h = static_cast<std::size_t>(height_);
  constexpr float none = 1e9f; // no occupied cell in the column (counts stay exact in float)
  dist_.reset(new float[w * h]);
  float* g = dist_.get();
  for (std::size_t x = 0; x < w; ++x)
    g[x] = occ_[x] ? 0.0f : none;
  for (std::size_t y = 1; y < h; ++y)
    for (std::size_t x = 0, i = y * w; x < w; ++x, ++i)
      g[i] = occ_[i] ? 0.0f : std::min(none, g[i - w] + 1.0f);
  for (std::size_t y = h - 1; y-- > 0;)
    for (std::size_t x = 0, i = y * w; x < w; ++x, ++i)
      g[i] = std::min(g[i], g[i + w] + 1.0f);
  std::vector<double> f(w), d(w), z(w + 1);
  std::vector<int> v(w);
  // No obstacle at all: every cell is as far as the region is wide.
  const double far = res_ * static_cast<double>(w + h);
  for (std::size_t y = 0; y < h; ++y) {
    float* row = g + y * w;
    for (std::size_t x = 0; x < w; ++x)
      f[x] = row[x] >= none ? unreached : static_cast<double>(row[x]) * row[x];
    dt1d(f, d, v, z);
    for (std::size_t x = 0; x < w; ++x) {
      const double dist = d[x] >= unreached / 2 ? far : std::sqrt(d[x]) * res_;
      // Stored as float, rounded down so the clearance bounds stay conservative: 1e-7 below dist
      // is more than the half float ulp (6e-8 relative) that rounding to nearest can add.
      row[x] = static_cast<float>(dist * (1.0 - 1e-7));
    }
  }
}

} // namespace mhs::parking
