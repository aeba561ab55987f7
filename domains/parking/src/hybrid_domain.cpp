#include "mhs/parking/hybrid_domain.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace mhs::parking {

namespace {
/// A word's cost by d's rule, entered after a motion in direction prev, as the Reeds-Shepp
/// searches ask for it.
auto priced_by(const hybrid_domain& d, int prev) {
  return [&d, prev](const auto&, const std::array<double, 5>& lengths) {
    return d.path_cost(prev, lengths);
  };
}
} // namespace

hybrid_domain::hybrid_domain(const vehicle& v, const collision_checker& checker, const pose2d& root,
                             const pose2d& goal, double sample_step, const domain_options& o,
                             std::optional<pose2d> second_goal)
    : vehicle_(&v), checker_(&checker), root_(root), goal_(goal), second_goal_(second_goal),
      sample_step_(sample_step), radius_(v.min_turning_radius()), options_(o) {
  const int n = std::max(3, o.steering_angles | 1);
  for (int i = 0; i < n; ++i) {
    const double steer = v.max_steer * (1.0 - 2.0 * i / (n - 1)); // left first
    curvatures_.push_back(std::tan(steer) / v.wheelbase);
  }
}

hybrid_domain::key_type hybrid_domain::key(const car_state& s) const {
  // Each analytic goal is its own node, apart from the lattice.
  if (s.analytic) return at_second_goal(s) ? ~1ull : ~0ull;
  // The clearance lookup is skipped when the fine lattice is off (the usual case): key() runs
  // for every successor.
  const bool tight = options_.tight_room > -std::numeric_limits<double>::infinity() &&
                     room(s) < options_.tight_room;
  const double res = tight ? options_.tight_xy_resolution : options_.xy_resolution;
  const int bins = tight ? options_.tight_heading_bins : options_.heading_bins;
  const double shift = 0.5 + options_.lattice_shift;
  const auto ix = static_cast<std::int64_t>(std::floor((s.x - root_.x) / res + shift));
  const auto iy = static_cast<std::int64_t>(std::floor((s.y - root_.y) / res + shift));
  const double t = wrap_angle(s.theta - root_.theta) + std::numbers::pi; // (0, 2 pi]
  auto it = static_cast<std::int64_t>(std::floor(t / (2 * std::numbers::pi) * bins));
  it %= bins;
  const auto u = [](std::int64_t v) {
    return static_cast<std::uint64_t>(v + (1 << 22)) & 0x7FFFFF;
  };
  return (static_cast<std::uint64_t>(tight) << 63) | (u(ix) << 40) | (u(iy) << 16) |
         static_cast<std::uint64_t>(it);
}

hybrid_domain::motion_limits hybrid_domain::limits(const car_state& s) const {
  const double r = room(s);
  if (r < options_.tight_room) return {options_.tight_step, options_.tight_min_step};
  return {std::clamp(r, options_.min_step, options_.max_step), options_.min_step / 4};
}

hybrid_domain::arc_point hybrid_domain::arc_pose(const pose2d& p, double sin0, double cos0, int dir,
                                                 double k, double d) {
  const double sd = dir * d;
  if (std::abs(k) < 1e-12) return {{p.x + sd * cos0, p.y + sd * sin0, p.theta}, sin0, cos0};
  const double th = p.theta + k * sd;
  return turned_to(p, sin0, cos0, k, th, std::sin(th), std::cos(th));
}

pose2d hybrid_domain::arc_pose(const pose2d& p, int dir, double k, double d) const {
  return arc_pose(p, std::sin(p.theta), std::cos(p.theta), dir, k, d).pose;
}

bool hybrid_domain::drive(const car_state& s, std::int8_t dir, std::int8_t steer,
                          const motion_limits& lim, double& start_room, car_state& out) const {
  const double k = curvatures_[static_cast<std::size_t>(steer)];
  // Checked twice as densely as the output samples (sample_motion), at the same points: every
  // output sample and every midpoint between two of them is a checked pose.
  // The start's sine and cosine are shared by every sample, and each sample's own go on to the
  // collision check: one sincos per checked pose.
  const arc a{s.pose(), std::sin(s.theta), std::cos(s.theta), dir, k, &start_room};
  const auto free_at = [&](double d) {
    const arc_point p = a.at(d);
    return checker_->free(p.pose, p.cos_theta, p.sin_theta);
  };
  const auto free_along = [&](double len, double& reached, double& blocked) {
    return arc_free(a, len, 2 * samples_along(static_cast<float>(len)), reached, blocked);
  };
  double length = lim.step, reached = 0, blocked = 0;
  if (!free_along(length, reached, blocked)) {
    // Blocked: drive as far as the obstacle allows (in a tight slot the car needs all the room
    // there is), provided that is still a real move. The contact lies between the last free
    // check and the first blocked one; bisection finds it to within the tolerance, and the
    // shorter motion is then checked again in full, at its own sample points.
    double lo = reached, hi = blocked;
    while (hi - lo > options_.contact_tolerance) {
      const double mid = 0.5 * (lo + hi);
      (free_at(mid) ? lo : hi) = mid;
    }
    if (lo < lim.min_move || !free_along(lo, reached, blocked)) return false;
    length = lo;
  }
  const pose2d p = a.at(length).pose;
  out = {p.x, p.y, wrap_angle(p.theta), dir, steer, false, static_cast<float>(length)};
  return true;
}

hybrid_domain::arc_steps::arc_steps(const arc& a, double length, int n)
    : arc_(&a), length_(length), n_(n), cos_(a.cos0), sin_(a.sin0) {
  if (std::abs(a.k) >= 1e-12) {
    const double turn = a.k * a.dir * length / n;
    step_cos_ = std::cos(turn);
    step_sin_ = std::sin(turn);
  }
}

hybrid_domain::arc_point hybrid_domain::arc_steps::at(int i) {
  const arc& a = *arc_;
  const double d = length_ * i / n_;
  if (std::abs(a.k) < 1e-12) return a.at(d);
  for (; i_ < i; ++i_) {
    const double c = cos_ * step_cos_ - sin_ * step_sin_;
    sin_ = sin_ * step_cos_ + cos_ * step_sin_;
    cos_ = c;
  }
  return turned_to(a.from, a.sin0, a.cos0, a.k, a.from.theta + a.k * (a.dir * d), sin_, cos_);
}

bool hybrid_domain::arc_free(const arc& a, double length, int n, double& reached,
                             double& blocked) const {
  // No disk centre moves faster than disk_speed per metre of the arc, no footprint point
  // faster than speed.
  const double far = checker_->farthest_disk();
  const double disk_speed = std::sqrt(1 + a.k * a.k * far * far);
  const double speed = checker_->footprint_speed(a.k);
  const double per_check = length / n * disk_speed;
  // A pose whose disk centres are within a check's disk room has its grown sections free, so
  // its exact footprint clears the obstacles by the margin: it proves a margin's cover more.
  const double margin_cover = (checker_->safety_margin() - certified_clearance) / speed;
  // The checks fall every length / n. A check that the disks pass with room to spare proves the
  // next ones free, as far as no disk centre has moved by the room: those are skipped, with
  // the same outcome as checking them.
  proven_span last{0, 0, false}; // the start, measured if it is needed
  reached = 0;
  arc_steps steps(a, length, n);
  for (int i = 1; i <= n;) {
    blocked = length * i / n;
    const arc_point p = steps.at(i);
    const auto c = checker_->check(p.pose, p.cos_theta, p.sin_theta);
    if (c.disk_room < 0) return false;
    proven_span here{blocked,
                     std::max(c.disk_room / disk_speed + margin_cover,
                              (c.footprint_room - certified_clearance) / speed),
                     false};
    if (!bridge(a, speed, last, here)) return false;
    const double skip = std::min<double>(n - i, c.disk_room / per_check * (1 - 1e-9));
    const int proven = i + static_cast<int>(skip);
    reached = length * proven / n;
    i = proven + 1;
    last = here;
  }
  return true;
}

double hybrid_domain::measured_cover(const arc& a, double d, double speed) const {
  const auto measure = [&] {
    const arc_point p = a.at(d);
    return checker_->footprint_room(p.pose, p.cos_theta, p.sin_theta);
  };
  double room;
  if (d == 0 && a.start_room) {
    if (std::isnan(*a.start_room)) *a.start_room = measure();
    room = *a.start_room;
  } else {
    room = measure();
  }
  return room > certified_clearance ? (room - certified_clearance) / speed : -1.0;
}

bool hybrid_domain::widen(const arc& a, double speed, proven_span& end, double want) const {
  if (end.at == 0 && a.start_room) { // the start: measured once for every motion from it
    end.cover = std::max(end.cover, measured_cover(a, 0, speed));
    end.exact = true;
    return end.cover >= want;
  }
  const double room = want * speed + certified_clearance;
  if (room > checker_->clears_up_to()) return false;
  const arc_point p = a.at(end.at);
  if (!checker_->clears(p.pose, p.cos_theta, p.sin_theta, room)) return false;
  end.cover = want;
  return true;
}

bool hybrid_domain::bridge(const arc& a, double speed, proven_span& from, proven_span& to) const {
  // A pose within `cover` of a proven one along the arc has no footprint point more than
  // (room - certified_clearance) from where it was there, so it clears by certified_clearance.
  const auto gap = [&] { return (to.at - to.cover) - (from.at + from.cover); };
  if (gap() <= 0) return true;
  // Does one end clear the obstacles by as much as would close the gap? The newest first; one
  // narrow-phase test each.
  for (proven_span* end : {&to, &from})
    if (!end->exact && widen(a, speed, *end, end->cover + gap())) return true;
  // Both ends measured, then the pose halfway between, and so on down. Every measured cover is
  // positive, so halving ends; 0.1 mm apart, give up (and count the motion blocked).
  for (proven_span* end : {&from, &to})
    if (!end->exact) {
      end->cover = std::max(end->cover, measured_cover(a, end->at, speed));
      end->exact = true;
    }
  if (gap() <= 0) return true;
  if (from.cover < 0 || to.cover < 0 || to.at - from.at < 1e-4) return false;
  proven_span mid{(from.at + to.at) / 2, 0, true};
  mid.cover = measured_cover(a, mid.at, speed);
  return mid.cover >= 0 && bridge(a, speed, from, mid) && bridge(a, speed, mid, to);
}

double hybrid_domain::path_cost(int prev, const std::array<double, 5>& lengths) const {
  double c = 0;
  for (const double unit : lengths) {
    const double l = unit * radius_;
    if (std::abs(l) < 1e-9) continue;
    const int dir = l > 0 ? 1 : -1;
    c += motion_cost(prev, dir, std::abs(l));
    prev = dir;
  }
  return c;
}

std::size_t hybrid_domain::memo_slot(const car_state& s) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  const std::uint64_t h =
      (bits(s.x) * 0x9E3779B97F4A7C15ull) ^ (bits(s.y) * 0xC2B2AE3D27D4EB4Full) ^
      (bits(s.theta) * 0x165667B19E3779F9ull) ^ static_cast<std::uint64_t>(s.dir + 1);
  return static_cast<std::size_t>((h * 0x9E3779B97F4A7C15ull) >> (64 - memo_bits));
}

reeds_shepp_path hybrid_domain::cheapest_shot(const car_state& from) const {
  if (memo_.size() != 0) {
    const remembered_word& m = memo_[memo_slot(from)];
    if (m.filled && m.from.x == from.x && m.from.y == from.y && m.from.theta == from.theta &&
        m.dir == from.dir)
      return m.path;
  }
  return cheapest_between(from.pose(), goal_, from.dir);
}

std::pair<reeds_shepp_path, reeds_shepp_path>
hybrid_domain::words_to_goal(const car_state& s) const {
  auto words = words_between(s, goal_);
  memo_.reserve(std::size_t{1} << memo_bits);
  memo_[memo_slot(s)] = {s.pose(), s.dir, true, words.second};
  return words;
}

std::pair<reeds_shepp_path, reeds_shepp_path>
hybrid_domain::words_between(const car_state& s, const pose2d& to) const {
  return reeds_shepp_shortest_and_cheapest(s.pose(), to, radius_, priced_by(*this, s.dir));
}

reeds_shepp_path hybrid_domain::cheapest_between(const pose2d& from, const pose2d& to,
                                                 int prev) const {
  return reeds_shepp_cheapest(from, to, radius_, priced_by(*this, prev));
}

bool hybrid_domain::path_free(const pose2d& from, const reeds_shepp_path& path) const {
  const rs_samples samples(from, path, sample_step_, 2);
  for (int stride = 16; stride >= 1; stride /= 2)
    for (int k = stride; k <= samples.size(); k += stride)
      if (stride == 16 || k % (2 * stride) != 0) {
        const auto sample = samples[k];
        if (!checker_->free(sample.pose, sample.cos_theta, sample.sin_theta)) return false;
      }
  // Free at every sample: now certified between them, each segment an arc checked at its own
  // samples.
  for (const rs_samples::segment& g : samples.segments()) {
    const double k = g.type == rs_segment::left    ? 1 / path.radius
                     : g.type == rs_segment::right ? -1 / path.radius
                                                   : 0.0;
    const arc a{g.start, g.sin_theta, g.cos_theta, g.length > 0 ? 1 : -1, k};
    double reached, blocked;
    if (!arc_free(a, std::abs(g.length) * path.radius, g.parts, reached, blocked)) return false;
  }
  return true;
}

reeds_shepp_path hybrid_domain::cheapest_to(const car_state& from, const pose2d& target) const {
  return &target == &goal_ ? cheapest_shot(from) : cheapest_between(from.pose(), target, from.dir);
}

bool hybrid_domain::shoot(const car_state& s, const pose2d& target, car_state& out,
                          double& cost) const {
  const auto path = cheapest_to(s, target);
  if (!path_free(s.pose(), path)) return false;
  const int last_dir = path.last_direction() != 0 ? path.last_direction() : s.dir;
  out = {target.x,
         target.y,
         target.theta,
         static_cast<std::int8_t>(last_dir),
         0,
         true,
         static_cast<float>(path.length())};
  cost = path_cost(s.dir, path.lengths);
  return true;
}

void hybrid_domain::sample_motion(const car_state& from, const car_state& to, double step,
                                  std::vector<std::pair<pose2d, int>>& out) const {
  if (!to.analytic) {
    const double k = curvatures_[static_cast<std::size_t>(to.steer)];
    const int n = samples_along(to.length, step);
    for (int i = 1; i < n; ++i)
      out.emplace_back(arc_pose(from.pose(), to.dir, k, to.length * i / n), to.dir);
    out.emplace_back(to.pose(), to.dir); // the stored end, exactly
    return;
  }
  const pose2d& target = at_second_goal(to) ? *second_goal_ : goal_;
  rs_samples(from.pose(), cheapest_to(from, target), step, 1).append_to(out);
  if (!out.empty()) out.back().first = target; // end exactly on the goal
}

hybrid_domain::rs_samples::rs_samples(const pose2d& from, const reeds_shepp_path& path, double step,
                                      int sub)
    : radius_(path.radius) {
  pose2d p = from;
  double c = std::cos(p.theta), s = std::sin(p.theta);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double l = path.lengths[i], len = std::abs(l) * path.radius;
    if (len < 1e-9) continue;
    const int n = sub * std::max(1, static_cast<int>(std::ceil(len / step)));
    segments_[used_++] = {p, c, s, path.type[i], l, n};
    total_ += n;
    p = reeds_shepp_path::advance(p, c, s, path.type[i], l * n / n, path.radius, c, s);
  }
}

void hybrid_domain::rs_samples::append_to(std::vector<std::pair<pose2d, int>>& out) const {
  for (int k = 1; k <= size(); ++k) {
    const sample at = (*this)[k];
    out.emplace_back(at.pose, at.dir);
  }
}

hybrid_domain::rs_samples::sample hybrid_domain::rs_samples::operator[](int k) const {
  std::size_t i = 0;
  while (k > segments_[i].parts)
    k -= segments_[i++].parts;
  const segment& g = segments_[i];
  sample out;
  out.pose =
      reeds_shepp_path::advance(g.start, g.cos_theta, g.sin_theta, g.type, g.length * k / g.parts,
                                radius_, out.cos_theta, out.sin_theta);
  out.dir = g.length > 0 ? 1 : -1;
  return out;
}

} // namespace mhs::parking
