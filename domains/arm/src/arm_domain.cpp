#include "mhs/arm/arm_domain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "mhs/robot/distance_transform.hpp"

namespace mhs::arm {

arm_domain::arm_domain(const arm_environment& env)
    : env_(&env), start_(env.start_angles), base_{env.base_x + 0.5, env.height - 1 + 0.5},
      clearance_(robot::euclidean_distance_transform(env.blocked, env.width, env.height, 1.0)) {
  for (const double l : env.link_lengths) {
    const double cells = l / env.cell;
    const double d = 2.0 * std::asin(1.0 / (2.0 * cells));
    lengths_.push_back(cells);
    delta_.push_back(d);
    reach_.push_back(std::max(reach_.empty() ? 0.0 : reach_.back(), cells * d));
    limit_.push_back(static_cast<int>(std::floor(std::numbers::pi / d)));
    auto& at_step = link_.emplace_back();
    for (int k = -limit_.back(); k <= limit_.back(); ++k) {
      const double q = start_[lengths_.size() - 1] + k * d;
      at_step.push_back({cells * std::cos(q), -(cells * std::sin(q))});
    }
  }
}

std::vector<double> arm_domain::angles(const arm_state& s) const {
  std::vector<double> q(links());
  for (std::size_t i = 0; i < links(); ++i)
    q[i] = start_[i] + s.steps[i] * delta_[i];
  return q;
}

std::vector<robot::point2> arm_domain::joints(const std::vector<double>& q) const {
  std::vector<robot::point2> p{base_};
  for (std::size_t i = 0; i < q.size(); ++i)
    p.push_back({p.back().x + lengths_[i] * std::cos(q[i]), p.back().y - lengths_[i] * std::sin(q[i])});
  return p;
}

std::vector<robot::point2> arm_domain::joints(const arm_state& s) const {
  std::vector<robot::point2> p{base_};
  for (std::size_t i = 0; i < links(); ++i) {
    const robot::point2 v = link_[i][static_cast<std::size_t>(s.steps[i] + limit_[i])];
    p.push_back({p.back().x + v.x, p.back().y + v.y});
  }
  return p;
}

robot::point2 arm_domain::end_effector(const arm_state& s) const {
  robot::point2 e = base_;
  for (std::size_t i = 0; i < links(); ++i) {
    const robot::point2 v = link_[i][static_cast<std::size_t>(s.steps[i] + limit_[i])];
    e = {e.x + v.x, e.y + v.y};
  }
  return e;
}

std::pair<int, int> arm_domain::cell_of(robot::point2 p) const {
  return {std::clamp(static_cast<int>(std::floor(p.x)), 0, env_->width - 1),
          std::clamp(static_cast<int>(std::floor(p.y)), 0, env_->height - 1)};
}

std::pair<int, int> arm_domain::end_cell(const arm_state& s) const { return cell_of(end_effector(s)); }

bool arm_domain::at_goal(const arm_state& s) const {
  return end_cell(s) == std::pair{env_->goal_x, env_->goal_y};
}

bool arm_domain::within(robot::point2 e, double r) const {
  return e.x >= r && e.y >= r && e.x <= env_->width - r && e.y <= env_->height - r;
}

bool arm_domain::clear_by(const moved_links& m, double r, bool& touch, std::uint64_t* near) const {
  touch = false;
  const auto moved = [&m](std::size_t j) {
    return j <= m.from ? m.p[j] : robot::point2{m.p[j].x + m.shift.x, m.p[j].y + m.shift.y};
  };
  bool clear = true;
  for (std::size_t i = m.from; i + 1 < m.p.size(); ++i) {
    if (i < 64 && !(m.only >> i & 1u)) continue;
    const robot::point2 a = moved(i), b = moved(i + 1);
    bool link_clear = true;
    for (const robot::point2 e : {a, b}) {
      if (!within(e, 0.0)) {
        touch = true;
        return false;
      }
      if (!within(e, r)) link_clear = false;
    }
    if (!far_from_blocked(a, b, r) && !band_clear(a, b, r, link_clear)) {
      touch = true;
      return false;
    }
    if (link_clear) continue;
    clear = false;
    if (near && i < 64) *near |= std::uint64_t{1} << i;
  }
  return clear;
}

bool arm_domain::band_clear(robot::point2 a, robot::point2 b, double r, bool& clear) const {
  // Only blocked cells that a point of the segment comes within r of can matter: row by row, the
  // part of the segment within r of the row, widened by r and a cell. Free cells go unmeasured.
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - r)) - 1);
  const int y1 = std::min(env_->height - 1, static_cast<int>(std::floor(std::max(a.y, b.y) + r)) + 1);
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  // A square is at least its centre's distance less sqrt(2)/2 away: centres farther than
  // r + sqrt(2)/2 from the segment need no exact distance.
  const double reach = r + std::numbers::sqrt2 / 2, reach2 = reach * reach;
  for (int y = y0; y <= y1; ++y) {
    double t0 = 0, t1 = 1;
    if (std::fabs(dy) > 1e-12) {
      const double u0 = (y - r - a.y) / dy, u1 = (y + 1 + r - a.y) / dy;
      t0 = std::max(0.0, std::min(u0, u1));
      t1 = std::min(1.0, std::max(u0, u1));
      if (t0 > t1) continue;
    } else if (a.y < y - r || a.y > y + 1 + r) {
      continue;
    }
    const double xa = a.x + t0 * dx, xb = a.x + t1 * dx;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(xa, xb) - r)) - 1);
    const int x1 = std::min(env_->width - 1, static_cast<int>(std::floor(std::max(xa, xb) + r)) + 1);
    const std::uint8_t* row = env_->blocked.data() + static_cast<std::size_t>(y) * env_->width;
    for (int x = x0; x <= x1; ++x) {
      if (!row[x]) continue;
      const double cx = x + 0.5 - a.x, cy = y + 0.5 - a.y;
      const double t = len2 > 0 ? std::clamp((cx * dx + cy * dy) / len2, 0.0, 1.0) : 0.0;
      if ((cx - t * dx) * (cx - t * dx) + (cy - t * dy) * (cy - t * dy) > reach2) continue;
      const double d = robot::segment_square_distance(a, b, {x, y});
      if (d <= 0.0) return false;
      if (d <= r) clear = false;
    }
  }
  return true;
}

bool arm_domain::far_from_blocked(robot::point2 a, robot::point2 b, double r) const {
  // Sphere tracing on the distance transform. A point p of the segment lies within sqrt(2)/2 of
  // its cell's centre, so it is at least clearance - sqrt(2) from every blocked square (the
  // other sqrt(2)/2 for the square round the blocked centre), and so is farther than r from them
  // with a margin m = clearance - sqrt(2) - r: every point within m of p is clear too, and the
  // trace moves on by m. A margin under a tenth of a cell gives up (the cell walk decides).
  constexpr double least_step = 0.1;
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  for (double t = 0;;) {
    const double f = len > 0 ? std::min(1.0, t / len) : 0.0;
    const int x = std::clamp(static_cast<int>(a.x + f * (b.x - a.x)), 0, env_->width - 1);
    const int y = std::clamp(static_cast<int>(a.y + f * (b.y - a.y)), 0, env_->height - 1);
    const double margin =
        clearance_[static_cast<std::size_t>(y) * env_->width + x] - std::numbers::sqrt2 - r;
    if (margin < least_step) return false;
    if (t + margin >= len) return true;
    t += 0.99 * margin; // strictly inside the margin
  }
}

bool arm_domain::valid(const std::vector<double>& q) const { return chain_free(joints(q)); }

bool arm_domain::chain_free(std::span<const robot::point2> chain) const {
  bool touch = false;
  clear_by({chain, 0, {0, 0}}, 0.0, touch);
  return !touch;
}

bool arm_domain::interval_free(std::span<const robot::point2> p, std::size_t i, double at, double q0,
                               double q1, std::uint64_t only) const {
  // Over [q0, q1] no point of links i.. moves farther from its place at the middle than the
  // arc its link-i tip sweeps in half the interval.
  const double mid = 0.5 * (q0 + q1);
  const double r = lengths_[i] * std::fabs(q1 - q0) / 2.0;
  const robot::point2 shift{lengths_[i] * (std::cos(mid) - std::cos(at)),
                            -lengths_[i] * (std::sin(mid) - std::sin(at))};
  bool touch = false;
  // A link farther than r from every blocked cell at the middle stays clear over the interval,
  // and so over both halves: they test only the links that came within r.
  std::uint64_t near = 0;
  if (clear_by({p, i, shift, only}, r, touch, &near)) return true;
  if (touch || r < min_clearance) return false;
  return interval_free(p, i, at, q0, mid, near) && interval_free(p, i, at, mid, q1, near);
}

bool arm_domain::motion_free(const arm_state& s, std::size_t i, int dir) const {
  return step_free(joints(s), s, i, dir);
}

bool arm_domain::step_free(std::span<const robot::point2> p, const arm_state& s, std::size_t i, int dir) const {
  const double q = start_[i] + s.steps[i] * delta_[i]; // as angles(s) has it
  return interval_free(p, i, q, q, q + dir * delta_[i]);
}

std::vector<std::uint8_t> arm_domain::roomy_from(std::span<const robot::point2> p) const {
  // A step of joint i <= j moves link j's points by at most reach_[j], so at the step's middle
  // they are farther than reach_[j] / 2 >= step_free's first growth from everything: its very
  // first test passes, and the decision is the same.
  std::vector<std::uint8_t> roomy(links(), 0);
  for (std::size_t j = links(); j-- > 0;) {
    const double r = reach_[j];
    if (!within(p[j], r) || !within(p[j + 1], r) || !far_from_blocked(p[j], p[j + 1], r)) break;
    roomy[j] = 1;
  }
  return roomy;
}

int arm_domain::steps_between(const arm_state& a, const arm_state& b) {
  int sum = 0;
  for (std::size_t i = 0; i < a.steps.size(); ++i)
    sum += std::abs(a.steps[i] - b.steps[i]);
  return sum;
}

std::size_t arm_domain::walk_joint(const arm_state& from, const arm_state& at, const arm_state& to) const {
  // Joint i has done (total_i - left_i) of total_i steps: the one with the largest share left
  // moves, compared as left_i * total_j > left_j * total_i.
  std::size_t pick = links();
  int pick_left = 0, pick_total = 1;
  for (std::size_t i = 0; i < links(); ++i) {
    const int left = std::abs(to.steps[i] - at.steps[i]), total = std::abs(to.steps[i] - from.steps[i]);
    if (left > 0 && left * pick_total > pick_left * total) {
      pick = i;
      pick_left = left;
      pick_total = total;
    }
  }
  return pick;
}

int arm_domain::walk_direction(const arm_state& at, const arm_state& to, std::size_t i) {
  return to.steps[i] > at.steps[i] ? 1 : -1;
}

arm_state arm_domain::walk_step(const arm_state& from, const arm_state& at, const arm_state& to) const {
  arm_state next = at;
  const std::size_t i = walk_joint(from, at, to);
  next.steps[i] = static_cast<std::int16_t>(at.steps[i] + walk_direction(at, to, i));
  return next;
}

const arm_state* arm_domain::shot_target(const arm_state& s) const {
  const arm_state* best = nullptr;
  int best_steps = 0;
  for (const arm_state& t : targets_)
    if (const int k = steps_between(s, t); !best || k < best_steps) {
      best = &t;
      best_steps = k;
    }
  return best && best_steps > 1 ? best : nullptr;
}

bool arm_domain::walk_free(const arm_state& s, const arm_state& t) const {
  return walk_while_free(s, t, std::numeric_limits<int>::max()).at == t;
}

arm_domain::walk_end arm_domain::walk_while_free(const arm_state& from, const arm_state& to, int max_steps,
                                                 bool backwards) const {
  walk_end w{from, 0};
  while (w.steps < max_steps && w.at != to) {
    const std::size_t i = walk_joint(from, w.at, to);
    const int dir = walk_direction(w.at, to, i);
    arm_state next = w.at;
    next.steps[i] = static_cast<std::int16_t>(next.steps[i] + dir);
    if (backwards ? !motion_free(next, i, -dir) : !motion_free(w.at, i, dir)) break;
    w.at = std::move(next);
    ++w.steps;
  }
  return w;
}

} // namespace mhs::arm
