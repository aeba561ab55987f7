// An exact path verifier for the tests, written apart from the planner's collision code: the
// footprint rectangle is clipped against each obstacle polygon (Sutherland-Hodgman, the
// rectangle as the convex clip window), and a pose collides when the overlap has positive area.
// It also checks what a drivable plan must satisfy: dense samples, start and goal, curvature,
// no sideways slip, and the KPIs.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace verify {

struct xy {
  double x, y;
};
struct car {
  double wheelbase, front_overhang, rear_overhang, width, max_steer;
};
struct sample {
  double x, y, theta;
  int dir;
};

inline double wrap(double a) {
  return std::remainder(a, 2 * M_PI);
}

inline std::vector<xy> rectangle(const car& c, double x, double y, double th) {
  const double ct = std::cos(th), st = std::sin(th), f = c.wheelbase + c.front_overhang,
               r = -c.rear_overhang, h = c.width / 2;
  std::vector<xy> out;
  for (auto [dx, dy] : {std::pair{r, -h}, std::pair{f, -h}, std::pair{f, h}, std::pair{r, h}})
    out.push_back({x + ct * dx - st * dy, y + st * dx + ct * dy});
  return out; // counter-clockwise
}

/// Area of the part of `subject` inside the convex counter-clockwise `window`.
inline double overlap_area(const std::vector<xy>& subject, const std::vector<xy>& window) {
  std::vector<xy> poly = subject;
  for (std::size_t e = 0; e < window.size() && !poly.empty(); ++e) {
    const xy a = window[e], b = window[(e + 1) % window.size()];
    const auto side = [&](xy p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
    std::vector<xy> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const xy p = poly[i], q = poly[(i + 1) % poly.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) {
        const double t = sp / (sp - sq);
        out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
      }
    }
    poly = std::move(out);
  }
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const xy p = poly[i], q = poly[(i + 1) % poly.size()];
    area += p.x * q.y - q.x * p.y;
  }
  return std::abs(area) / 2;
}

inline bool collides(const car& c, const std::vector<std::vector<xy>>& obstacles, double x,
                     double y, double th) {
  const auto r = rectangle(c, x, y, th);
  for (const auto& o : obstacles)
    if (overlap_area(o, r) > 1e-10) return true;
  return false;
}

/// Everything wrong with a path, as text; empty when it is a valid plan.
inline std::vector<std::string> check_path(const car& c,
                                           const std::vector<std::vector<xy>>& obstacles,
                                           const std::vector<sample>& path, const sample& start,
                                           const sample& goal, double max_step, double length_kpi,
                                           double reverse_kpi, int changes_kpi) {
  std::vector<std::string> errors;
  if (path.size() < 2) return {"fewer than 2 samples"};
  if (std::hypot(path[0].x - start.x, path[0].y - start.y) > 1e-6 ||
      std::abs(wrap(path[0].theta - start.theta)) > 1e-6)
    errors.push_back("does not start at the start pose");
  const auto& e = path.back();
  if (std::hypot(e.x - goal.x, e.y - goal.y) > 1e-3 || std::abs(wrap(e.theta - goal.theta)) > 1e-3)
    errors.push_back("does not end at the goal pose");
  const double kmax = std::tan(c.max_steer) / c.wheelbase;
  double length = 0, reverse = 0;
  int changes = 0, last = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto& p = path[i];
    if (collides(c, obstacles, p.x, p.y, p.theta))
      errors.push_back("sample " + std::to_string(i) + " collides");
    if (i == 0) continue;
    const auto& q = path[i - 1];
    const double ds = std::hypot(p.x - q.x, p.y - q.y);
    if (ds > max_step + 1e-9)
      errors.push_back("step " + std::to_string(i) + " is " + std::to_string(ds) + " m");
    const double mid = q.theta + wrap(p.theta - q.theta) / 2;
    if (collides(c, obstacles, (p.x + q.x) / 2, (p.y + q.y) / 2, mid))
      errors.push_back("midpoint " + std::to_string(i) + " collides");
    if (ds > 1e-6) {
      const double along = (p.x - q.x) * std::cos(mid) + (p.y - q.y) * std::sin(mid);
      const double side = -(p.x - q.x) * std::sin(mid) + (p.y - q.y) * std::cos(mid);
      if (along * p.dir <= 0)
        errors.push_back("step " + std::to_string(i) + " moves against its direction");
      if (std::abs(side) > 0.02 * ds)
        errors.push_back("step " + std::to_string(i) + " slips sideways");
      if (std::abs(wrap(p.theta - q.theta)) > kmax * ds * 1.01 + 1e-6)
        errors.push_back("step " + std::to_string(i) + " turns too sharply");
      if (last != 0 && p.dir != last) ++changes;
      last = p.dir;
    }
    length += ds;
    if (p.dir < 0) reverse += ds;
  }
  if (std::abs(length - length_kpi) > 1e-6 * std::max(1.0, length))
    errors.push_back("path_length_m KPI is wrong");
  if (std::abs(reverse - reverse_kpi) > 1e-6 * std::max(1.0, reverse))
    errors.push_back("reverse_length_m KPI is wrong");
  if (changes != changes_kpi) errors.push_back("direction_changes KPI is wrong");
  return errors;
}

} // namespace verify
