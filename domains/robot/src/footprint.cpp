#include "mhs/robot/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mhs::robot {

double footprint::reach() const {
  switch (shape) {
  case kind::point: return 0.0;
  case kind::circle: return radius;
  case kind::polygon: {
    double r = 0.0;
    for (const point2 p : polygon)
      r = std::max(r, std::hypot(p.x, p.y));
    return r;
  }
  }
  return 0.0;
}

namespace {

std::vector<point2> placed_polygon(const footprint& f, double cell, const pose_cells& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  std::vector<point2> out;
  out.reserve(f.polygon.size());
  for (const point2 v : f.polygon)
    out.push_back({p.x + (c * v.x - s * v.y) / cell, p.y + (s * v.x + c * v.y) / cell});
  return out;
}

} // namespace

std::vector<cell2> swept_cells(const footprint& f, double cell, const std::vector<pose_cells>& motion,
                               double slack) {
  std::vector<cell2> out;
  if (motion.empty()) return out;
  const auto seg_end = [&](std::size_t k) { return point2{motion[k].x, motion[k].y}; };
  if (motion.size() == 1) {
    out = covered_cells(f, cell, motion[0]);
    return out;
  }
  for (std::size_t k = 0; k + 1 < motion.size(); ++k) {
    const point2 a = seg_end(k), b = seg_end(k + 1);
    switch (f.shape) {
    case footprint::kind::point: segment_interior_cells(a, b, out); break;
    case footprint::kind::circle: cells_within(a, b, f.radius / cell, out); break;
    case footprint::kind::polygon: {
      const double turn = std::remainder(motion[k + 1].theta - motion[k].theta, 2.0 * std::numbers::pi);
      const double travel = std::hypot(b.x - a.x, b.y - a.y) + f.reach() / cell * std::fabs(turn);
      const int steps = std::max(1, static_cast<int>(std::ceil(travel / slack)));
      for (int i = 0; i <= steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        const pose_cells p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), motion[k].theta + t * turn};
        polygon_cells_within(placed_polygon(f, cell, p), slack, out);
      }
      break;
    }
    }
  }
  sort_unique(out);
  return out;
}

std::vector<cell2> covered_cells(const footprint& f, double cell, const pose_cells& p) {
  std::vector<cell2> out;
  const point2 c{p.x, p.y};
  switch (f.shape) {
  case footprint::kind::point: segment_interior_cells(c, c, out); break;
  case footprint::kind::circle: cells_within(c, c, f.radius / cell, out); break;
  case footprint::kind::polygon: polygon_cells_within(placed_polygon(f, cell, p), 0.0, out); break;
  }
  sort_unique(out);
  return out;
}

} // namespace mhs::robot
