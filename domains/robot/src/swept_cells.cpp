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

/// Every cell that may lie within distance r of segment [a, b], row by row: in each row of
/// cells, those under the part of the segment within r of the row's strip, widened by r. A cell
/// within r of the segment is within r of one of its points, so none is missed, and a row holds
/// about as many cells as the shape is wide there, not the bounding box's width.
template <class F> void for_segment_rows(point2 a, point2 b, double r, F&& f) {
  if (a.y > b.y) std::swap(a, b);
  const int y0 = static_cast<int>(std::floor(a.y - r)) - 1;
  const int y1 = static_cast<int>(std::floor(b.y + r)) + 1;
  const double dy = b.y - a.y;
  for (int y = y0; y <= y1; ++y) {
    // The segment's parameters with y in [y - r, y + 1 + r], then its x there.
    double t0 = 0.0, t1 = 1.0;
    if (dy > 0) {
      t0 = std::max(0.0, (y - r - a.y) / dy);
      t1 = std::min(1.0, (y + 1 + r - a.y) / dy);
      if (t0 > t1) continue;
    } else if (a.y < y - r || a.y > y + 1 + r) {
      continue;
    }
    const double xa = a.x + t0 * (b.x - a.x), xb = a.x + t1 * (b.x - a.x);
    const int x0 = static_cast<int>(std::floor(std::min(xa, xb) - r)) - 1;
    const int x1 = static_cast<int>(std::floor(std::max(xa, xb) + r)) + 1;
    for (int x = x0; x <= x1; ++x)
      f(cell2{x, y});
  }
}

/// The cells whose centres lie inside the polygon (even-odd rule), by scanlines through the
/// centres: each row costs its edges plus the cells it fills.
void cells_with_centre_inside(const std::vector<point2>& polygon, std::vector<cell2>& out) {
  double lo = polygon[0].y, hi = polygon[0].y;
  for (const point2 p : polygon)
    lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  std::vector<double> xs;
  const std::size_t n = polygon.size();
  for (int y = static_cast<int>(std::floor(lo - 0.5)); y <= static_cast<int>(std::floor(hi)); ++y) {
    const double yc = y + 0.5;
    xs.clear();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const point2 p = polygon[i], q = polygon[j];
      if ((p.y > yc) != (q.y > yc)) xs.push_back(p.x + (yc - p.y) * (q.x - p.x) / (q.y - p.y));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2)
      for (int x = static_cast<int>(std::ceil(xs[k] - 0.5)); x + 0.5 <= xs[k + 1]; ++x)
        out.push_back({x, y});
  }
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
  for_segment_rows(a, b, 0.0, [&](cell2 c) {
    if (segment_meets_interior(a, b, c)) out.push_back(c);
  });
}

void cells_within(point2 a, point2 b, double r, std::vector<cell2>& out) {
  for_segment_rows(a, b, r, [&](cell2 c) {
    if (segment_square_distance(a, b, c) <= r) out.push_back(c);
  });
}

void polygon_cells_within(const std::vector<point2>& polygon, double r, std::vector<cell2>& out) {
  if (polygon.empty()) return;
  // A cell within r of the closed region either lies within r of its boundary or, meeting the
  // region but not its boundary, lies inside it with its centre.
  cells_with_centre_inside(polygon, out);
  for (std::size_t i = 0; i < polygon.size(); ++i)
    cells_within(polygon[i], polygon[(i + 1) % polygon.size()], r, out);
}

void sort_unique(std::vector<cell2>& cells) {
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}

} // namespace mhs::robot
