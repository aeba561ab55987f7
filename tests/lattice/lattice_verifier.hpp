// An independent check of a lattice path, written apart from the domain's collision code: it
// walks the motion (straight-line interpolation of position and heading between the path's
// poses) in steps of 1/50 cell and tests the robot at every step against the costmap cell by
// cell. A point is free when some cell whose closed square holds it is below the threshold; a
// circle when every cell within its radius is; a polygon when every point of a dense sampling of
// its edges and interior is. It also checks the ends and that no two poses are over 2 cells apart.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "mhs/lattice/primitives.hpp"
#include "mhs/robot/costmap.hpp"
#include "mhs/robot/footprint.hpp"

namespace lattice_test {

struct verdict {
  bool ok = true;
  std::string why;
  void fail(const std::string& w) {
    if (ok) why = w;
    ok = false;
  }
};

class lattice_verifier {
public:
  lattice_verifier(const mhs::robot::costmap& m, int center_threshold, int body_threshold,
                   const mhs::robot::footprint& f)
      : m_(m), ct_(center_threshold), bt_(body_threshold), f_(f) {}

  verdict check(const std::vector<mhs::lattice::pose2>& path, int sx, int sy, int gx, int gy,
                double goal_theta) const {
    verdict v;
    if (path.empty()) {
      v.fail("empty path");
      return v;
    }
    const auto cell_of = [&](const mhs::lattice::pose2& p) {
      return std::pair{static_cast<int>(std::floor((p.x - m_.origin_x) / m_.cell_size)),
                       static_cast<int>(std::floor((p.y - m_.origin_y) / m_.cell_size))};
    };
    if (cell_of(path.front()) != std::pair{sx, sy}) v.fail("does not start in the start cell");
    if (cell_of(path.back()) != std::pair{gx, gy}) v.fail("does not end in the goal cell");
    const double turn = std::remainder(path.back().theta - goal_theta, 2 * M_PI);
    if (std::fabs(turn) > 0.2) v.fail("does not end at the goal heading");
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const auto& a = path[i];
      const auto& b = path[i + 1];
      const double len = std::hypot(b.x - a.x, b.y - a.y) / m_.cell_size;
      if (len > 2.0 + 1e-9) v.fail("poses " + std::to_string(i) + " and " + std::to_string(i + 1) + " are over 2 cells apart");
      const double dt = std::remainder(b.theta - a.theta, 2 * M_PI);
      const int steps = std::max(1, static_cast<int>(std::ceil(len * 50)));
      for (int k = 0; k <= steps; ++k) {
        const double t = static_cast<double>(k) / steps;
        if (!robot_free(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.theta + t * dt)) {
          v.fail("collision between poses " + std::to_string(i) + " and " + std::to_string(i + 1));
          return v;
        }
      }
    }
    return v;
  }

private:
  /// Some closed cell holding world point (x, y) is below the threshold.
  bool point_free(double x, double y, int threshold) const {
    const double cx = (x - m_.origin_x) / m_.cell_size, cy = (y - m_.origin_y) / m_.cell_size;
    const int x0 = static_cast<int>(std::floor(cx)), y0 = static_cast<int>(std::floor(cy));
    for (int yy = y0 - 1; yy <= y0 + 1; ++yy)
      for (int xx = x0 - 1; xx <= x0 + 1; ++xx)
        if (cx >= xx && cx <= xx + 1 && cy >= yy && cy <= yy + 1 && m_.inside(xx, yy) &&
            m_.at(xx, yy) < threshold)
          return true;
    return false;
  }

  bool robot_free(double x, double y, double theta) const {
    if (!point_free(x, y, ct_)) return false;
    using kind = mhs::robot::footprint::kind;
    if (f_.shape == kind::circle) {
      const double r = f_.radius / m_.cell_size;
      const double cx = (x - m_.origin_x) / m_.cell_size, cy = (y - m_.origin_y) / m_.cell_size;
      for (int yy = static_cast<int>(std::floor(cy - r)); yy <= static_cast<int>(std::floor(cy + r)); ++yy)
        for (int xx = static_cast<int>(std::floor(cx - r)); xx <= static_cast<int>(std::floor(cx + r)); ++xx) {
          const double dx = std::max({xx - cx, 0.0, cx - (xx + 1)});
          const double dy = std::max({yy - cy, 0.0, cy - (yy + 1)});
          // Strictly inside the disk: a cell the rim only grazes is not entered.
          if (std::hypot(dx, dy) < r - 1e-9 && m_.at(xx, yy) >= bt_) return false;
        }
    } else if (f_.shape == kind::polygon) {
      const double c = std::cos(theta), s = std::sin(theta);
      const auto world = [&](double px, double py) {
        return std::pair{x + c * px - s * py, y + s * px + c * py};
      };
      const std::size_t n = f_.polygon.size();
      const double step = m_.cell_size / 50;
      for (std::size_t i = 0; i < n; ++i) {
        const auto a = f_.polygon[i], b = f_.polygon[(i + 1) % n];
        const int k = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / step)));
        for (int j = 0; j <= k; ++j) {
          const auto [wx, wy] = world(a.x + (b.x - a.x) * j / k, a.y + (b.y - a.y) * j / k);
          if (!point_free(wx, wy, bt_)) return false;
        }
      }
      // Interior: points of the fan from the first vertex, under half a cell apart, so a blocked
      // cell wholly inside the shape holds one of them.
      for (std::size_t i = 1; i + 1 < n; ++i)
        for (double u = 0; u <= 1; u += 0.4 * m_.cell_size / std::max(2 * f_.reach(), m_.cell_size))
          for (double w = 0; u + w <= 1; w += 0.4 * m_.cell_size / std::max(2 * f_.reach(), m_.cell_size)) {
            const auto p0 = f_.polygon[0], p1 = f_.polygon[i], p2 = f_.polygon[i + 1];
            const auto [wx, wy] = world(p0.x + u * (p1.x - p0.x) + w * (p2.x - p0.x),
                                        p0.y + u * (p1.y - p0.y) + w * (p2.y - p0.y));
            if (!point_free(wx, wy, bt_)) return false;
          }
    }
    return true;
  }

  const mhs::robot::costmap& m_;
  int ct_, bt_;
  mhs::robot::footprint f_;
};

} // namespace lattice_test
