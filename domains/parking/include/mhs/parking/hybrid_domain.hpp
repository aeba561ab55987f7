// The hybrid-state parking domain (Dolgov et al. 2008): continuous (x, y, theta) states, one kept
// per cell of an (x, y, heading) lattice. Successors are the motion primitives — forward or
// reverse at maximum left, straight, maximum right steering (more angles as an option) — whose
// arc length adapts to the clearance (short near obstacles, long in free space), plus an analytic
// Reeds-Shepp shot to the goal. Every motion is collision-checked at poses no farther apart than
// the collision grid, and certified between them: every pose of an accepted motion clears every
// obstacle by at least `certified_clearance` (docs/parking.md, "Collision-free between
// samples"). Costs: length, times `reverse_factor` when reversing, plus `switch_penalty` at every
// change of direction; the same rules price the analytic shot.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "mhs/heuristics/reeds_shepp.hpp"
#include "mhs/parking/collision.hpp"
#include "mhs/parking/vehicle.hpp"
#include "mhs/search/zeroed_array.hpp"

namespace mhs::parking {

/// A car state and the motion that reached it (replayable from the parent).
struct car_state {
  double x = 0, y = 0, theta = 0;
  std::int8_t dir = 0;   ///< +1 forward, -1 reverse, 0 at the root
  std::int8_t steer = 0; ///< steering index into the domain's steering set
  bool analytic = false; ///< reached by the Reeds-Shepp shot (then it is the exact goal)
  float length = 0;      ///< arc length of the motion in metres
  pose2d pose() const { return {x, y, theta}; }
};

struct domain_options {
  double xy_resolution = 0.3; ///< lattice cell, metres
  int heading_bins = 72;      ///< lattice heading bins
  int steering_angles = 3;    ///< odd, >= 3: max left ... straight ... max right
  double min_step = 2.0;      ///< shortest primitive, metres (docs/parking.md)
  double max_step = 3.0;      ///< longest primitive, in free space
  /// In tight spots — where the room beyond the covering disks is below `tight_room` — the
  /// lattice and the shortest step become fine, so that a car in a slot with centimetres to
  /// spare can still wiggle out. Off by default; the planner turns it on (at room 0, where the
  /// disks reach obstacles) only for a goal whose pocket the coarse lattice cannot leave.
  double tight_room = -std::numeric_limits<double>::infinity();
  double tight_xy_resolution = 0.02;
  int tight_heading_bins = 3600;
  /// In tight spots every primitive drives on until contact, but at most this far: the wiggle
  /// out of a tight slot is a sequence of such moves at full lock.
  double tight_step = 1.0;
  double tight_min_step = 0.02; ///< the shortest move in tight spots
  /// A blocked motion stops this close to the contact (bisected between two checked poses).
  double contact_tolerance = 0.01;
  /// Shifts the lattice by this fraction of a cell in x and y (a retry on a shifted lattice
  /// keeps other states apart than the first try did).
  double lattice_shift = 0.0;
  double reverse_factor = 1.5;
  double switch_penalty = 2.0;
  bool analytic_expansion = true;
  /// Analytic shots are tried only from states within this distance of the goal, metres.
  double analytic_radius = 1e9;
  /// The same for the second goal, if the domain has one.
  double second_goal_radius = 1e9;
  /// For the backward leg of a bidirectional search: motions are driven backwards in time, so a
  /// "forward" motion here is a real reverse one and pays the reverse factor.
  bool time_reversed = false;
};

class hybrid_domain {
public:
  using state_type = car_state;
  using key_type = std::uint64_t;
  using cost_type = double;

  /// `root` is where the search starts: the lattice is aligned to it, so the root's own cell
  /// is centred the same way for the forward and the backward leg. With `second_goal`, the
  /// analytic shots aim at it too, and reaching either goal ends the search.
  hybrid_domain(const vehicle& v, const collision_checker& checker, const pose2d& root,
                const pose2d& goal, double sample_step, const domain_options& o,
                std::optional<pose2d> second_goal = std::nullopt);

  key_type key(const car_state& s) const;

  template <class Sink> void successors(const car_state& s, Sink&& sink) const {
    const motion_limits lim = limits(s);
    double start_room = std::numeric_limits<double>::quiet_NaN(); // measured once, if needed
    for (std::int8_t dir : {std::int8_t{1}, std::int8_t{-1}})
      for (std::size_t k = 0; k < curvatures_.size(); ++k) {
        car_state next;
        if (!drive(s, dir, static_cast<std::int8_t>(k), lim, start_room, next)) continue;
        sink(next, motion_cost(s.dir, dir, next.length));
      }
    if (!options_.analytic_expansion) return;
    const auto shot_at = [&](const pose2d& target, double radius) {
      car_state g;
      double c;
      if (std::hypot(s.x - target.x, s.y - target.y) <= radius && shoot(s, target, g, c))
        sink(g, c);
    };
    shot_at(goal_, options_.analytic_radius);
    if (second_goal_) shot_at(*second_goal_, options_.second_goal_radius);
  }

  /// Cost of driving `length` in direction dir after a motion in direction prev.
  double motion_cost(int prev, int dir, double length) const {
    const bool real_reverse = (dir < 0) != options_.time_reversed;
    return length * (real_reverse ? options_.reverse_factor : 1.0) +
           (prev != 0 && prev != dir ? options_.switch_penalty : 0.0);
  }
  /// Cost of a Reeds-Shepp path (segment lengths in units of the turning radius) entered after
  /// a motion in direction prev.
  double path_cost(int prev, const std::array<double, 5>& lengths) const;
  /// The analytic shot from `from` to the goal: the Reeds-Shepp word of least cost by the
  /// domain's own rule (reverse factor, switch penalty), not merely the shortest.
  reeds_shepp_path cheapest_shot(const car_state& from) const;
  /// The shortest Reeds-Shepp word from s to the goal and the cheapest (cheapest_shot's), from
  /// one pass over the candidates, for a heuristic. The cheapest is remembered, so the shot
  /// tried when s is expanded takes it from memory instead of solving the 48 words again.
  std::pair<reeds_shepp_path, reeds_shepp_path> words_to_goal(const car_state& s) const;
  /// The same two words from s to any pose, by the same rule, remembering nothing.
  std::pair<reeds_shepp_path, reeds_shepp_path> words_between(const car_state& s,
                                                              const pose2d& to) const;
  /// The Reeds-Shepp word of least cost by that rule between two poses, entered after a motion
  /// in direction prev.
  reeds_shepp_path cheapest_between(const pose2d& from, const pose2d& to, int prev) const;
  /// Is the Reeds-Shepp path from `from` collision-free over its whole motion? Checked at half
  /// the sample step, coarse to fine: every 16th check first, then those halfway between, and so
  /// on, so a blocked path (most shots are, often far along) is found out after a few checks. A
  /// path that passes is then certified segment by segment, as the primitives are.
  bool path_free(const pose2d& from, const reeds_shepp_path& path) const;

  /// Samples of the motion from `from` into `to` (excluding `from`), at most `step` apart, each
  /// with the direction of travel into it; cusps are samples.
  void sample_motion(const car_state& from, const car_state& to, double step,
                     std::vector<std::pair<pose2d, int>>& out) const;

  /// The samples of a Reeds-Shepp path from `from`, numbered 1..size(): every segment split
  /// into `sub` * ceil(length / step) equal parts, so a cusp is always a sample and the samples
  /// at sub = 1 are a subset of those at sub = 2. Any sample is computed on its own, so they can
  /// be visited in any order.
  class rs_samples {
  public:
    rs_samples(const pose2d& from, const reeds_shepp_path& path, double step, int sub);
    int size() const { return total_; }
    /// Sample k (1 <= k <= size()), the direction of travel into it, and its heading's cosine
    /// and sine (for the collision check).
    struct sample {
      pose2d pose;
      int dir;
      double cos_theta, sin_theta;
    };
    sample operator[](int k) const;
    /// Appends every sample, in order, with its direction of travel.
    void append_to(std::vector<std::pair<pose2d, int>>& out) const;

    struct segment {
      pose2d start;
      double cos_theta, sin_theta; ///< of the start's heading
      rs_segment type;
      double length; ///< in units of the radius, negative in reverse
      int parts;
    };
    /// The path's segments of nonzero length, in order; their parts number the samples.
    std::span<const segment> segments() const { return {segments_.data(), used_}; }

  private:
    std::array<segment, 5> segments_{};
    std::size_t used_ = 0;
    int total_ = 0;
    double radius_;
  };

  const pose2d& goal() const { return goal_; }
  /// The second goal, or null.
  const pose2d* second_goal() const { return second_goal_ ? &*second_goal_ : nullptr; }
  /// Is s the analytic shot's end at the second goal?
  bool at_second_goal(const car_state& s) const {
    return s.analytic && second_goal_ && s.x == second_goal_->x && s.y == second_goal_->y &&
           s.theta == second_goal_->theta;
  }
  const vehicle& car() const { return *vehicle_; }
  double turning_radius() const { return radius_; }
  const domain_options& options() const { return options_; }

  /// Every pose of every motion the domain accepts clears every obstacle by at least this much,
  /// metres: more than the error of a checker that interpolates between the output samples.
  static constexpr double certified_clearance = 0.001;

private:
  /// Output samples along a primitive of stored (float) length: equal parts no longer than
  /// `step`. The float is a little off the driven length, so 10 um of slack keeps every part,
  /// the last one to the exact end included, within `step`. drive() checks at twice this count.
  int samples_along(float length, double step) const {
    return std::max(1, static_cast<int>(std::ceil((static_cast<double>(length) + 1e-5) / step)));
  }
  int samples_along(float length) const { return samples_along(length, sample_step_); }

  /// How far the primitives from s drive (they stop short at a contact), and the shortest
  /// motion that still counts as a move.
  struct motion_limits {
    double step, min_move;
  };
  motion_limits limits(const car_state& s) const;
  double room(const car_state& s) const {
    return checker_->clearance(s.pose()) - checker_->disk_radius();
  }
  bool drive(const car_state& s, std::int8_t dir, std::int8_t steer, const motion_limits& lim,
             double& start_room, car_state& out) const;
  /// The analytic shot from s to `target` (the goal or the second goal).
  bool shoot(const car_state& s, const pose2d& target, car_state& out, double& cost) const;
  /// The cheapest word from `from` to `target`: the goal's from the memo when it is there.
  reeds_shepp_path cheapest_to(const car_state& from, const pose2d& target) const;
  pose2d arc_pose(const pose2d& p, int dir, double curvature, double d) const;
  /// The pose `d` metres along the arc from p, given p's sine and cosine, with its own.
  struct arc_point {
    pose2d pose;
    double sin_theta, cos_theta;
  };
  static arc_point arc_pose(const pose2d& p, double sin0, double cos0, int dir, double curvature,
                            double d);
  /// The pose of heading th on the curved arc (curvature k != 0) from p, given the sines and
  /// cosines of both headings: what arc_pose computes once it has them.
  static arc_point turned_to(const pose2d& p, double sin0, double cos0, double k, double th,
                             double st, double ct) {
    return {{p.x + (st - sin0) / k, p.y - (ct - cos0) / k, th}, st, ct};
  }

  /// One arc of a motion: from `from` (its heading's sine and cosine known), in direction dir,
  /// of curvature k. `start_room`, if given, keeps the footprint_room of `from` once measured
  /// (NaN before), for the other motions from the same state.
  struct arc {
    pose2d from;
    double sin0, cos0;
    int dir;
    double k;
    double* start_room = nullptr;
    arc_point at(double d) const { return arc_pose(from, sin0, cos0, dir, k, d); }
  };
  /// The poses length * i / n along an arc, for i increasing: each heading's sine and cosine come
  /// from the last by one rotation per step, in place of a sine and a cosine per pose. After n
  /// steps they are within some n * 1e-16 of the exact ones, a displacement of no more than that
  /// over the curvature: far below certified_clearance.
  class arc_steps {
  public:
    arc_steps(const arc& a, double length, int n);
    arc_point at(int i);

  private:
    const arc* arc_;
    double length_;
    int n_, i_ = 0;
    double step_cos_ = 1, step_sin_ = 0, cos_, sin_;
  };
  /// A pose `at` metres along an arc that is free, and how far along the arc, either way, its
  /// check proves every pose to clear the obstacles by certified_clearance. `exact`: the cover
  /// comes from footprint_room itself, not from the bounds of the planner's check.
  struct proven_span {
    double at, cover;
    bool exact;
  };
  /// Is the arc free over its whole motion, up to `length`? The planner's check runs at
  /// length * i / n, i = 1..n, and skips what the disks' room proves; bridge certifies the motion
  /// between. On failure, the checks passed up to `reached`, and the one at `blocked` failed (or
  /// the motion before it could not be certified).
  bool arc_free(const arc& a, double length, int n, double& reached, double& blocked) const;
  /// Is the motion between two free poses of an arc proven free? Where their covers do not
  /// meet, they are measured exactly, and then the pose halfway between is, and so on down; a
  /// footprint point moves at most `speed` per metre of the arc.
  bool bridge(const arc& a, double speed, proven_span& from, proven_span& to) const;
  /// Does `end` clear the obstacles by enough for a cover of `want`? If so, that is its cover.
  bool widen(const arc& a, double speed, proven_span& end, double want) const;
  /// The cover of the pose d metres along the arc, from footprint_room; < 0 when that pose does
  /// not clear the obstacles by certified_clearance.
  double measured_cover(const arc& a, double d, double speed) const;

  /// The cheapest words to the goal from recently seen states (words_to_goal fills it,
  /// cheapest_shot reads it). Direct-mapped: a slot keeps the last state hashed to it, so a
  /// state generated long before its expansion may have to be solved again. It is a cache,
  /// so the domain stays logically const; like the search that uses it, it serves one thread.
  /// Its slots read as zero (empty) until written: a plan of a few expansions touches a few of
  /// its pages. 512 slots (52 KB, 13 pages): a plan of a few hundred expansions writes every page
  /// of the memo, and with 2,048 slots its 52 fresh pages per leg cost more than the words they
  /// saved (cold TPCAP plans 5% faster at 512, docs/benchmarks.md).
  struct remembered_word {
    pose2d from;
    int dir;
    bool filled; // false in a slot never written
    reeds_shepp_path path;
  };
  static constexpr unsigned memo_bits = 9;
  static std::size_t memo_slot(const car_state& s);
  mutable zeroed_array<remembered_word> memo_; // allocated at the first words_to_goal

  const vehicle* vehicle_;
  const collision_checker* checker_;
  pose2d root_;
  pose2d goal_;
  std::optional<pose2d> second_goal_;
  double sample_step_;
  double radius_;
  domain_options options_;
  std::vector<double> curvatures_;
};

} // namespace mhs::parking
