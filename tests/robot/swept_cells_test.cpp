// The robots' cell tests (mhs/robot/swept_cells.hpp) against a brute force written here: every
// cell of a box well beyond the shape, each judged by its own distance from the shape, computed
// from scratch (closed sets, so touching counts). Random shapes, plus segments on grid lines and
// through grid corners, where a cell walk most easily drops or adds a neighbour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "mhs/robot/swept_cells.hpp"

namespace {

using mhs::robot::cell2;
using mhs::robot::point2;

double cross(point2 o, point2 a, point2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

double point_to_segment(point2 p, point2 a, point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

bool on_segment(point2 p, point2 a, point2 b) {
  return cross(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

/// Closed segments meet (touching included).
bool segments_meet(point2 a, point2 b, point2 c, point2 d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return on_segment(a, c, d) || on_segment(b, c, d) || on_segment(c, a, b) || on_segment(d, a, b);
}

double segment_to_segment(point2 a, point2 b, point2 c, point2 d) {
  if (segments_meet(a, b, c, d)) return 0.0;
  return std::min({point_to_segment(a, c, d), point_to_segment(b, c, d), point_to_segment(c, a, b),
                   point_to_segment(d, a, b)});
}

bool inside_square(point2 p, cell2 c) { return p.x >= c.x && p.x <= c.x + 1 && p.y >= c.y && p.y <= c.y + 1; }

/// Distance from the closed square of c to the closed segment [a, b].
double square_to_segment(cell2 c, point2 a, point2 b) {
  if (inside_square(a, c) || inside_square(b, c)) return 0.0;
  const point2 k[4] = {{1.0 * c.x, 1.0 * c.y}, {c.x + 1.0, 1.0 * c.y}, {c.x + 1.0, c.y + 1.0}, {1.0 * c.x, c.y + 1.0}};
  double d = 1e300;
  for (int i = 0; i < 4; ++i)
    d = std::min(d, segment_to_segment(a, b, k[i], k[(i + 1) % 4]));
  return d;
}

bool strictly_inside(const std::vector<point2>& poly, point2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < poly[j].x + (p.y - poly[j].y) * (poly[i].x - poly[j].x) / (poly[i].y - poly[j].y))
      in = !in;
  return in;
}

/// Distance from the closed square of c to the closed polygon region.
double square_to_polygon(cell2 c, const std::vector<point2>& poly) {
  if (strictly_inside(poly, {c.x + 0.5, c.y + 0.5})) return 0.0;
  double d = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i)
    d = std::min(d, square_to_segment(c, poly[i], poly[(i + 1) % poly.size()]));
  return d;
}

template <class Near> std::set<std::pair<int, int>> brute_force(double lo_x, double lo_y, double hi_x, double hi_y, Near near) {
  std::set<std::pair<int, int>> out;
  for (int y = static_cast<int>(std::floor(lo_y)) - 4; y <= static_cast<int>(std::floor(hi_y)) + 4; ++y)
    for (int x = static_cast<int>(std::floor(lo_x)) - 4; x <= static_cast<int>(std::floor(hi_x)) + 4; ++x)
      if (near(cell2{x, y})) out.insert({x, y});
  return out;
}

std::set<std::pair<int, int>> as_set(const std::vector<cell2>& v) {
  std::set<std::pair<int, int>> out;
  for (const cell2 c : v)
    out.insert({c.x, c.y});
  return out;
}

std::vector<std::pair<point2, point2>> test_segments() {
  std::vector<std::pair<point2, point2>> s = {
      {{2, 3}, {7, 3}},       {{3, 1}, {3, 6}},     {{1, 1}, {5, 5}},     {{5, 1}, {1, 5}},
      {{2.5, 2.5}, {2.5, 2.5}}, {{4, 4}, {4, 4}},   {{0.5, 2}, {6.5, 2}}, {{1, 0.25}, {8, 3.75}},
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-6, 6);
  for (int i = 0; i < 60; ++i)
    s.push_back({{u(rng), u(rng)}, {u(rng), u(rng)}});
  return s;
}

TEST(SweptCells, SegmentCellsWithinRAreExactlyTheCellsThatNear) {
  for (const double r : {0.0, 0.3, 1.7})
    for (const auto& [a, b] : test_segments()) {
      std::vector<cell2> got;
      mhs::robot::cells_within(a, b, r, got);
      const auto want = brute_force(std::min(a.x, b.x) - r, std::min(a.y, b.y) - r, std::max(a.x, b.x) + r,
                                    std::max(a.y, b.y) + r,
                                    [&](cell2 c) { return square_to_segment(c, a, b) <= r + 1e-12; });
      EXPECT_EQ(as_set(got), want) << "r " << r << " (" << a.x << ", " << a.y << ") - (" << b.x << ", " << b.y << ")";
    }
}

TEST(SweptCells, PolygonCellsWithinRAreExactlyTheCellsThatNear) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), radius(0.5, 6), centre(-3, 3);
  std::vector<std::vector<point2>> polygons = {
      {{1, 1}, {6, 1}, {6, 4}, {1, 4}},                    // on grid lines
      {{0.5, 0.5}, {4.5, 0.5}, {4.5, 2.5}, {0.5, 2.5}},    // through cell centres' rows
      {{2, 0}, {4, 2}, {2, 4}, {0, 2}},                    // through grid corners
  };
  for (int i = 0; i < 40; ++i) { // random star-shaped polygons, most of them not convex
    const point2 c{centre(rng), centre(rng)};
    std::vector<double> angles(3 + i % 8);
    for (double& t : angles)
      t = angle(rng);
    std::sort(angles.begin(), angles.end());
    std::vector<point2> p;
    for (const double t : angles) {
      const double rad = radius(rng);
      p.push_back({c.x + rad * std::cos(t), c.y + rad * std::sin(t)});
    }
    polygons.push_back(p);
  }
  for (const double r : {0.0, 0.3, 1.7})
    for (const auto& poly : polygons) {
      std::vector<cell2> got;
      mhs::robot::polygon_cells_within(poly, r, got);
      double lx = 1e9, ly = 1e9, hx = -1e9, hy = -1e9;
      for (const point2 q : poly)
        lx = std::min(lx, q.x), ly = std::min(ly, q.y), hx = std::max(hx, q.x), hy = std::max(hy, q.y);
      const auto want = brute_force(lx - r, ly - r, hx + r, hy + r,
                                    [&](cell2 c) { return square_to_polygon(c, poly) <= r + 1e-12; });
      EXPECT_EQ(as_set(got), want) << "r " << r << ", a polygon of " << poly.size() << " vertices";
    }
}

TEST(SweptCells, APointRobotOccupiesTheCellsWhoseInteriorItCrosses) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-6, 6);
  for (int i = 0; i < 60; ++i) {
    const point2 a{u(rng), u(rng)}, b{u(rng), u(rng)};
    std::vector<cell2> got;
    mhs::robot::segment_interior_cells(a, b, got);
    // Random ends: the segment touches no cell on its boundary alone, so the closed test serves.
    const auto want = brute_force(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y),
                                  [&](cell2 c) { return square_to_segment(c, a, b) == 0.0; });
    EXPECT_EQ(as_set(got), want);
  }
}

} // namespace
