// An exact path verifier for the tests, written apart from the planner's collision code: the
// footprint rectangle is clipped against each obstacle polygon (Sutherland-Hodgman, the
// rectangle as the convex clip window), and a pose collides when the overlap has positive area.
// It also checks what a drivable plan must satisfy: dense samples, start and goal, curvature,
// no sideways slip, and the KPIs. Between two samples the car drives the circular arc that
// leaves the first one along its heading and turns to the second's (what a step with no slip
// and constant steering is); that motion is checked every `dense_step` metres of the farthest
// corner's travel.
#pragma once

#include <algorithm>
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
  double x0 = r[0].x, x1 = x0, y0 = r[0].y, y1 = y0;
  for (const xy& q : r)
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  for (const auto& o : obstacles) {
    double ox0 = o[0].x, ox1 = ox0, oy0 = o[0].y, oy1 = oy0;
    for (const xy& q : o)
      ox0 = std::min(ox0, q.x), ox1 = std::max(ox1, q.x), oy0 = std::min(oy0, q.y),
      oy1 = std::max(oy1, q.y);
    if (ox1 < x0 || ox0 > x1 || oy1 < y0 || oy0 > y1) continue; // the boxes are apart
    if (overlap_area(o, r) > 1e-10) return true;
  }
  return false;
}

/// The pose a fraction t of the way along the arc from q to p: it leaves q along q's heading
/// and turns by the heading change between them, in p's direction of travel.
inline sample along_arc(const sample& q, const sample& p, double t) {
  const double turn = wrap(p.theta - q.theta), chord = std::hypot(p.x - q.x, p.y - q.y);
  if (std::abs(turn) < 1e-9) return {q.x + t * (p.x - q.x), q.y + t * (p.y - q.y), q.theta, p.dir};
  // The arc's signed length s and curvature turn / s: the chord subtends the whole turn.
  const double s = p.dir * chord * (turn / 2) / std::sin(turn / 2), k = turn / s;
  const double th = q.theta + t * turn;
  return {q.x + (std::sin(th) - std::sin(q.theta)) / k,
          q.y - (std::cos(th) - std::cos(q.theta)) / k, th, p.dir};
}

/// Everything wrong with a path, as text; empty when it is a valid plan.
inline std::vector<std::string> check_path(const car& c,
                                           const std::vector<std::vector<xy>>& obstacles,
                                           const std::vector<sample>& path, const sample& start,
                                           const sample& goal, double max_step, double length_kpi,
                                           double reverse_kpi, int changes_kpi,
                                           double dense_step = 0.002) {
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
    // No corner is farther than `reach` from the rear axle, so none moves more than
    // ds + reach * |turn| over the step.
    const double reach =
        std::hypot(std::max(c.wheelbase + c.front_overhang, c.rear_overhang), c.width / 2);
    const int parts =
        static_cast<int>(std::ceil((ds + reach * std::abs(wrap(p.theta - q.theta))) / dense_step));
    for (int j = 1; j < parts; ++j) {
      const sample at = along_arc(q, p, static_cast<double>(j) / parts);
      if (collides(c, obstacles, at.x, at.y, at.theta)) {
        errors.push_back("step " + std::to_string(i) + " collides between its samples");
        break;
      }
    }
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
