#include "mhs/parking/collision.hpp"

#include <algorithm>
#include <cmath>

namespace mhs::parking {

namespace {

/// The footprint at a pose in the car's own frame: a box centred at `centre` metres ahead of the
/// rear axle, with half-extents hx along the axis and hy across it.
struct car_box {
  pose2d pose;
  double c, s; ///< cos and sin of the heading
  double centre, hx, hy;
  /// World coordinates of the car-frame point (dx, dy) from the rear axle.
  point world(double dx, double dy) const {
    return {pose.x + c * dx - s * dy, pose.y + s * dx + c * dy};
  }
  std::array<point, 4> corners() const { // counter-clockwise
    return {world(centre - hx, -hy), world(centre + hx, -hy), world(centre + hx, hy),
            world(centre - hx, hy)};
  }
  /// A world point in the box's frame (origin at the box's centre, x along the axis).
  point local(point q) const {
    const double dx = q.x - pose.x, dy = q.y - pose.y;
    return {c * dx + s * dy - centre, -s * dx + c * dy};
  }
};

car_box box_at(const vehicle& v, const pose2d& p, double c, double s, double inflate) {
  const double back = v.rear() - inflate, front = v.front() + inflate;
  return {p, c, s, (back + front) / 2, (front - back) / 2, v.half_width() + inflate};
}

/// Does the closed segment ab (box frame) meet the closed box [-hx, hx] x [-hy, hy]? Separating
/// axes of a segment and a box: the box's two and the segment's normal.
bool segment_meets_box(point a, point b, double hx, double hy) {
  if (std::max(a.x, b.x) < -hx || std::min(a.x, b.x) > hx || std::max(a.y, b.y) < -hy ||
      std::min(a.y, b.y) > hy)
    return false;
  const double nx = a.y - b.y, ny = b.x - a.x; // the segment's normal
  // The box's centre (the origin) against the segment's line, and the box's half-extent on it.
  return std::abs(nx * a.x + ny * a.y) <= std::abs(nx) * hx + std::abs(ny) * hy;
}

/// Closed box (in its frame) and simple polygon overlap: an edge meets the box, or else the box
/// lies wholly inside (the winding number of its centre) or wholly outside.
bool box_overlaps(const car_box& box, const polygon& poly) {
  point a = box.local(poly.back());
  int winding = 0;
  for (const point& q : poly) {
    const point b = box.local(q);
    if (segment_meets_box(a, b, box.hx, box.hy)) return true;
    const double side = a.x * b.y - a.y * b.x; // > 0: the origin is left of ab
    if (a.y <= 0) {
      if (b.y > 0 && side > 0) ++winding;
    } else if (b.y <= 0 && side < 0) {
      --winding;
    }
    a = b;
  }
  return winding != 0;
}

} // namespace

std::array<point, 4> footprint(const vehicle& v, const pose2d& p, double inflate) {
  return box_at(v, p, std::cos(p.theta), std::sin(p.theta), inflate).corners();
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
  bool all_clear = true;
  for (const double o : offsets_) {
    const auto b = grid_->clearance({p.x + c * o, p.y + s * o});
    if (!b.inside) return false; // outside the planning region
    if (b.upper < inner_) return false;
    if (b.lower <= radius_) all_clear = false;
  }
  return all_clear || exact_free(p, c, s);
}

template <class F> bool collision_checker::visit_near(const std::array<point, 4>& r, F&& f) const {
  double x0 = r[0].x, y0 = r[0].y, x1 = r[0].x, y1 = r[0].y;
  for (const auto& q : r)
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  const int bx0 = bucket_x(x0), bx1 = bucket_x(x1), by0 = bucket_y(y0), by1 = bucket_y(y1);
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx)
      for (const std::uint32_t i : buckets_[static_cast<std::size_t>(by) * buckets_x_ + bx]) {
        const auto& b = boxes_[i];
        if (b[0] > x1 || b[2] < x0 || b[1] > y1 || b[3] < y0) continue;
        if (f(i)) return true;
      }
  return false;
}

bool collision_checker::exact_free(const pose2d& p, double c, double s) const {
  // As first_hit, but any hit will do: no allocation, no sorting, and the first overlap ends it.
  // A polygon spanning several buckets is tested once (a short list of those already tested).
  const car_box box = box_at(*vehicle_, p, c, s, margin_);
  std::array<std::uint32_t, 32> tested{};
  std::size_t n_tested = 0;
  return !visit_near(box.corners(), [&](std::uint32_t i) {
    if (std::find(tested.begin(), tested.begin() + n_tested, i) != tested.begin() + n_tested)
      return false;
    if (box_overlaps(box, scenario_->obstacles[i])) return true;
    if (n_tested < tested.size()) tested[n_tested++] = i; // a full list only repeats tests
    return false;
  });
}

int collision_checker::first_hit(const pose2d& p, double inflate) const {
  const car_box box = box_at(*vehicle_, p, std::cos(p.theta), std::sin(p.theta), inflate);
  std::vector<std::uint32_t> near;
  visit_near(box.corners(), [&](std::uint32_t i) {
    near.push_back(i);
    return false;
  });
  std::sort(near.begin(), near.end()); // file order: the first hit is the lowest index
  near.erase(std::unique(near.begin(), near.end()), near.end());
  for (const std::uint32_t i : near)
    if (box_overlaps(box, scenario_->obstacles[i])) return static_cast<int>(i);
  return -1;
}

} // namespace mhs::parking
