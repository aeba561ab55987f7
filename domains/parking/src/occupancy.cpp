#include "mhs/parking/occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>

#include "mhs/common/input_error.hpp"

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

/// The lower envelope of the parabolas (x - v)^2 + f(v) of one row (Felzenszwalb & Huttenlocher
/// 2012), in integers: with integer sites and heights, the point where two parabolas meet is a
/// fraction, kept as numerator and (positive) denominator, so every comparison is exact and no
/// division is done.
class row_envelope {
public:
  explicit row_envelope(std::size_t n) : v_(n), height_(n), num_(n), den_(n) {}

  /// Sites are added left to right: a parabola of height f at x.
  void clear() { k_ = -1; }
  void add(std::int64_t x, std::int64_t f) {
    const std::int64_t h = f + x * x; // f(x) + x^2: the meeting points need only these
    while (k_ >= 0) {
      const std::int64_t num = h - height_[k_], den = 2 * (x - v_[k_]);
      // The new parabola is below the top one from num / den on; the top one is hidden when
      // that is left of where the top one itself began.
      if (k_ > 0 && num * den_[k_] <= num_[k_] * den) {
        --k_;
        continue;
      }
      push(x, h, num, den);
      return;
    }
    push(x, h, 0, 0);
  }
  bool empty() const { return k_ < 0; }
  /// The envelope's squared distances at 0 .. n-1, in order: call once per x, increasing.
  template <class Out> void scan(std::size_t n, Out&& out) const {
    std::ptrdiff_t j = 0;
    for (std::size_t q = 0; q < n; ++q) {
      const auto x = static_cast<std::int64_t>(q);
      while (j < k_ && num_[j + 1] < x * den_[j + 1]) // the next parabola begins left of x
        ++j;
      const std::int64_t d = x - v_[j];
      out(q, d * d + height_[j] - v_[j] * v_[j]);
    }
  }

private:
  void push(std::int64_t x, std::int64_t h, std::int64_t num, std::int64_t den) {
    ++k_;
    v_[k_] = x, height_[k_] = h, num_[k_] = num, den_[k_] = den;
  }
  std::vector<std::int64_t> v_, height_, num_, den_;
  std::ptrdiff_t k_ = -1;
};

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
  row_envelope envelope(w);
  // No obstacle at all: every cell is as far as the region is wide (rounded down as below).
  const auto far = static_cast<float>(res_ * static_cast<double>(w + h) * (1.0 - 1e-7));
  for (std::size_t y = 0; y < h; ++y) {
    float* row = g + y * w;
    envelope.clear();
    for (std::size_t x = 0; x < w; ++x)
      if (row[x] < none) {
        const auto c = static_cast<std::int64_t>(row[x]);
        envelope.add(static_cast<std::int64_t>(x), c * c);
      }
    if (envelope.empty()) {
      std::fill(row, row + w, far);
      continue;
    }
    envelope.scan(w, [&](std::size_t x, std::int64_t d2) {
      // Stored as float, rounded down so the clearance bounds stay conservative: 1e-7 below the
      // distance is more than the half float ulp (6e-8 relative) that rounding to nearest adds.
      row[x] = static_cast<float>(std::sqrt(static_cast<double>(d2)) * res_ * (1.0 - 1e-7));
    });
  }
}

} // namespace mhs::parking
