#include "mhs/robot/swept_cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace mhs::robot {

namespace {

double point_segment_distance(point2 p, point2 a, point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = p.x - (a.x + t * dx), ey = p.y - (a.y + t * dy);
  return std::sqrt(ex * ex + ey * ey); // not hypot: no overflow to guard against, 5x cheaper
}

double point_square_distance(point2 p, cell2 c) {
  const double dx = std::max({c.x - p.x, 0.0, p.x - (c.x + 1.0)});
  const double dy = std::max({c.y - p.y, 0.0, p.y - (c.y + 1.0)});
  return std::sqrt(dx * dx + dy * dy);
}

/// Clips segment [a, b] to the closed square of c (Liang-Barsky): the parameter range [t0, t1],
/// or false when they do not meet.
bool clip(point2 a, point2 b, cell2 c, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double p0[2] = {a.x, a.y};
  const double lo[2] = {static_cast<double>(c.x), static_cast<double>(c.y)};
  for (int k = 0; k < 2; ++k) {
    const double hi = lo[k] + 1.0;
    if (d[k] == 0.0) {
      if (p0[k] < lo[k] || p0[k] > hi) return false;
      continue;
    }
    double ta = (lo[k] - p0[k]) / d[k], tb = (hi - p0[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

/// The cells of the bounding box of [a, b] grown by r, in cell indices.
template <class F> void for_box(point2 a, point2 b, double r, F&& f) {
  const int x0 = static_cast<int>(std::floor(std::min(a.x, b.x) - r)) - 1;
  const int x1 = static_cast<int>(std::floor(std::max(a.x, b.x) + r)) + 1;
  const int y0 = static_cast<int>(std::floor(std::min(a.y, b.y) - r)) - 1;
  const int y1 = static_cast<int>(std::floor(std::max(a.y, b.y) + r)) + 1;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      f(cell2{x, y});
}

} // namespace

double segment_square_distance(point2 a, point2 b, cell2 c) {
  double t0, t1;
  if (clip(a, b, c, t0, t1)) return 0.0;
  // Disjoint convex sets: the closest pair has an end of the segment or a corner of the square.
  double d = std::min(point_square_distance(a, c), point_square_distance(b, c));
  for (const auto& [cx, cy] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{0, 1}, std::pair{1, 1}})
    d = std::min(d, point_segment_distance({c.x + 1.0 * cx, c.y + 1.0 * cy}, a, b));
  return d;
}

bool segment_meets_interior(point2 a, point2 b, cell2 c) {
  double t0, t1;
  if (!clip(a, b, c, t0, t1)) return false;
  // The part of a line inside a closed square is either all on its boundary (along an edge or
  // through a corner) or has its relative interior inside the open square: test its middle.
  const double tm = 0.5 * (t0 + t1);
  const double x = a.x + tm * (b.x - a.x), y = a.y + tm * (b.y - a.y);
  return x > c.x && x < c.x + 1.0 && y > c.y && y < c.y + 1.0;
}

bool polygon_contains(const std::vector<point2>& polygon, point2 p) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const point2 a = polygon[i], b = polygon[j];
    if (point_segment_distance(p, a, b) == 0.0) return true;
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

void segment_interior_cells(point2 a, point2 b, std::vector<cell2>& out) {
  out.push_back({static_cast<int>(std::floor(a.x)), static_cast<int>(std::floor(a.y))});
  out.push_back({static_cast<int>(std::floor(b.x)), static_cast<int>(std::floor(b.y))});
  for_box(a, b, 0.0, [&](cell2 c) {
    if (segment_meets_interior(a, b, c)) out.push_back(c);
  });
}

void cells_within(point2 a, point2 b, double r, std::vector<cell2>& out) {
  for_box(a, b, r, [&](cell2 c) {
    if (segment_square_distance(a, b, c) <= r) out.push_back(c);
  });
}

void polygon_cells_within(const std::vector<point2>& polygon, double r, std::vector<cell2>& out) {
  if (polygon.empty()) return;
  point2 lo = polygon[0], hi = polygon[0];
  for (const point2 p : polygon) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  for_box(lo, hi, r, [&](cell2 c) {
    if (polygon_contains(polygon, {c.x + 0.5, c.y + 0.5})) {
      out.push_back(c);
      return;
    }
    for (std::size_t i = 0; i < polygon.size(); ++i)
      if (segment_square_distance(polygon[i], polygon[(i + 1) % polygon.size()], c) <= r) {
        out.push_back(c);
        return;
      }
  });
}

void sort_unique(std::vector<cell2>& cells) {
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}

} // namespace mhs::robot
