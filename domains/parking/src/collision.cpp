#include "mhs/parking/collision.hpp"

#include <algorithm>
#include <cmath>

namespace mhs::parking {

std::array<point, 4> footprint(const vehicle& v, const pose2d& p, double inflate) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const auto at = [&](double dx, double dy) {
    return point{p.x + c * dx - s * dy, p.y + s * dx + c * dy};
  };
  const double hw = v.half_width() + inflate, front = v.front() + inflate,
               rear = v.rear() - inflate;
  return {at(rear, -hw), at(front, -hw), at(front, hw), at(rear, hw)};
}

namespace {

double cross(point o, point a, point b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Closed segments intersect (touching included).
bool segments_meet(point a, point b, point c, point d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  const auto on = [](point p, point q, point r) { // r on segment pq, given collinear
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return (d1 == 0 && on(c, d, a)) || (d2 == 0 && on(c, d, b)) || (d3 == 0 && on(a, b, c)) ||
         (d4 == 0 && on(a, b, d));
}

/// Point in simple polygon by winding number (any orientation).
bool inside_polygon(point p, const polygon& poly) {
  int wn = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const point a = poly[i], b = poly[(i + 1) % poly.size()];
    if (a.y <= p.y) {
      if (b.y > p.y && cross(a, b, p) > 0) ++wn;
    } else if (b.y <= p.y && cross(a, b, p) < 0) {
      --wn;
    }
  }
  return wn != 0;
}

bool inside_rectangle(point p, const std::array<point, 4>& r) {
  for (std::size_t i = 0; i < 4; ++i)
    if (cross(r[i], r[(i + 1) % 4], p) < 0) return false;
  return true;
}

} // namespace

bool rectangle_overlaps(const std::array<point, 4>& r, const polygon& poly) {
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < poly.size(); ++j)
      if (segments_meet(r[i], r[(i + 1) % 4], poly[j], poly[(j + 1) % poly.size()])) return true;
  return inside_rectangle(poly[0], r) || inside_polygon(r[0], poly);
}

collision_checker::collision_checker(const vehicle& v, const scenario& s,
                                     const occupancy_grid& grid, int disks, double safety_margin)
    : vehicle_(&v), scenario_(&s), grid_(&grid), margin_(safety_margin) {
  const int k = disks > 0 ? disks : static_cast<int>(std::ceil(v.length() / v.width)) + 1;
  const double section = v.length() / k;
  for (int i = 0; i < k; ++i)
    offsets_.push_back(v.rear() + (i + 0.5) * section);
  radius_ = std::hypot(section / 2, v.half_width()) + safety_margin;
  inner_ = std::min(section / 2, v.half_width());
  for (const auto& p : s.obstacles) {
    std::array<double, 4> b{p[0].x, p[0].y, p[0].x, p[0].y};
    for (const auto& q : p)
      b = {std::min(b[0], q.x), std::min(b[1], q.y), std::max(b[2], q.x), std::max(b[3], q.y)};
    boxes_.push_back(b);
  }
  bucket_origin_ = grid.origin();
  buckets_x_ =
      std::max(1, static_cast<int>(std::ceil(grid.width() * grid.resolution() / bucket_size_)));
  buckets_y_ =
      std::max(1, static_cast<int>(std::ceil(grid.height() * grid.resolution() / bucket_size_)));
  buckets_.resize(static_cast<std::size_t>(buckets_x_) * buckets_y_);
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const auto& b = boxes_[i];
    const int x0 = bucket_x(b[0]), x1 = bucket_x(b[2]), y0 = bucket_y(b[1]), y1 = bucket_y(b[3]);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        buckets_[static_cast<std::size_t>(y) * buckets_x_ + x].push_back(
            static_cast<std::uint32_t>(i));
  }
}

double collision_checker::clearance(const pose2d& p) const {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  double worst = std::numeric_limits<double>::infinity();
  for (double o : offsets_)
    worst = std::min(worst, grid_->clearance_lower({p.x + c * o, p.y + s * o}));
  return worst;
}

bool collision_checker::free(const pose2d& p) const {
  return free(p, std::cos(p.theta), std::sin(p.theta));
}

bool collision_checker::free(const pose2d& p, double c, double s) const {
  ++stats_.checks;
  bool all_clear = true;
  for (double o : offsets_) {
    const point q{p.x + c * o, p.y + s * o};
    const int cx = grid_->cell_x(q.x), cy = grid_->cell_y(q.y);
    if (!grid_->in_bounds(cx, cy)) return false; // outside the planning region
    if (grid_->clearance_upper(q) < inner_) {
      ++stats_.decided_hit;
      return false;
    }
    if (grid_->clearance_lower(q) <= radius_) all_clear = false;
  }
  if (all_clear) {
    ++stats_.decided_free;
    return true;
  }
  ++stats_.exact;
  return exact_free(p);
}

template <class F> bool collision_checker::visit_near(const std::array<point, 4>& r, F&& f) const {
  double x0 = r[0].x, y0 = r[0].y, x1 = r[0].x, y1 = r[0].y;
  for (const auto& q : r)
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  for (int by = bucket_y(y0); by <= bucket_y(y1); ++by)
    for (int bx = bucket_x(x0); bx <= bucket_x(x1); ++bx)
      for (const std::uint32_t i : buckets_[static_cast<std::size_t>(by) * buckets_x_ + bx]) {
        const auto& b = boxes_[i];
        if (b[0] > x1 || b[2] < x0 || b[1] > y1 || b[3] < y0) continue;
        if (f(i)) return true;
      }
  return false;
}

bool collision_checker::exact_free(const pose2d& p) const {
  // As first_hit, but any hit will do: no allocation, no sorting, and the first overlap ends it.
  // A polygon spanning several buckets is tested once (a short list of those already tested).
  const auto r = footprint(*vehicle_, p, margin_);
  std::array<std::uint32_t, 32> tested{};
  std::size_t n_tested = 0;
  return !visit_near(r, [&](std::uint32_t i) {
    if (std::find(tested.begin(), tested.begin() + n_tested, i) != tested.begin() + n_tested)
      return false;
    if (rectangle_overlaps(r, scenario_->obstacles[i])) return true;
    if (n_tested < tested.size()) tested[n_tested++] = i; // a full list only repeats tests
    return false;
  });
}

int collision_checker::first_hit(const pose2d& p, double inflate) const {
  const auto r = footprint(*vehicle_, p, inflate);
  std::vector<std::uint32_t> near;
  visit_near(r, [&](std::uint32_t i) {
    near.push_back(i);
    return false;
  });
  std::sort(near.begin(), near.end()); // file order: the first hit is the lowest index
  near.erase(std::unique(near.begin(), near.end()), near.end());
  for (const std::uint32_t i : near)
    if (rectangle_overlaps(r, scenario_->obstacles[i])) return static_cast<int>(i);
  return -1;
}

} // namespace mhs::parking
