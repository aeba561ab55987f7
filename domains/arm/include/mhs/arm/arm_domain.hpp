// A planar N-link arm as a search problem, with SBPL's geometry: absolute link angles, the base
// at the centre of cell (basex, H - 1), y growing down the rows (a positive angle points up the
// file). Joint i turns in steps of delta_i = 2 asin(cell / (2 L_i)), so one step moves link i's
// tip, and so the end effector, by exactly one cell. A state is each joint's step count from its
// start angle, within +-floor(pi / delta_i); every step costs 1.
// A configuration is valid when every link stays inside the world and touches no blocked cell
// (closed squares: a link that clips a corner is blocked). A step is valid when the whole motion
// is: the arm is checked at the middle of the step with every link grown by the farthest any of
// its points moves in that half (L_i * delta_i / 2 of the interval), and an interval whose
// check fails is halved until it passes, or until it touches, or until that growth is under
// min_clearance (counted as a collision: a step that passes closer than 1/100 cell to a blocked
// cell without touching it is refused). So an accepted motion is collision-free over its whole
// sweep.
// Costs O(N * cells along the links) per step checked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mhs/arm/robarm.hpp"
#include "mhs/robot/swept_cells.hpp"
#include "mhs/search/page_buffer.hpp"

namespace mhs::arm {

struct arm_state {
  std::vector<std::int16_t> steps; ///< per joint, from its start angle
  friend bool operator==(const arm_state&, const arm_state&) = default;
};

struct arm_state_hash {
  std::size_t operator()(const arm_state& s) const {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::int16_t k : s.steps)
      h = (h ^ static_cast<std::uint16_t>(k)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

class arm_domain {
public:
  using state_type = arm_state;
  using key_type = arm_state;
  using key_hash = arm_state_hash;
  using cost_type = double;

  static constexpr double min_clearance = 0.01; ///< cells; see the header comment

  explicit arm_domain(const arm_environment& env);

  const arm_state& key(const arm_state& s) const { return s; }
  /// Each step's motion test, and the shot's walk, is deferred to the engine (concepts.hpp): it
  /// runs only for a successor that the search would take, which on 20 links is a minority.
  template <class Sink> void successors(const arm_state& s, Sink&& sink) const {
    const std::vector<robot::point2> p = joints(s);
    std::vector<std::uint8_t> roomy; // roomy_from(p), once a step is tested
    arm_state next = s;
    for (std::size_t i = 0; i < links(); ++i)
      for (const int dir : {1, -1}) {
        const int k = s.steps[i] + dir;
        if (k > limit_[i] || k < -limit_[i]) continue;
        next.steps[i] = static_cast<std::int16_t>(k);
        sink(next, 1.0, [&] {
          if (roomy.empty()) roomy = roomy_from(p);
          return roomy[i] || step_free(p, s, i, dir);
        });
        next.steps[i] = s.steps[i];
      }
    if (const arm_state* t = shot_target(s))
      sink(*t, static_cast<double>(steps_between(s, *t)), [&] { return walk_free(s, *t); });
  }

  /// Configurations to shoot at (goal_configurations.hpp): from every expanded state, the
  /// nearest of them in joint steps is tried by the straight walk below, and when the whole walk
  /// is free it is a successor that costs its steps. Set before a search; none by default.
  void aim_at(std::vector<arm_state> targets) { targets_ = std::move(targets); }
  /// The joint steps between two states (the cost of a straight walk, when it is free).
  static int steps_between(const arm_state& a, const arm_state& b);
  /// The next state of the straight walk from `from` to `to`, now at `at` (not yet at `to`): one
  /// step of the joint furthest behind its share of the walk (the lowest such joint on a tie).
  /// The path of a shot is this walk, step by step.
  arm_state walk_step(const arm_state& from, const arm_state& at, const arm_state& to) const;
  /// Where the straight walk from `from` toward `to` gets while its steps are free, in at most
  /// max_steps of them, and how many it took. With `backwards`, each step is tested as the
  /// motion from its end back to its start, for a path that runs the walk in reverse.
  struct walk_end {
    arm_state at;
    int steps = 0;
  };
  walk_end walk_while_free(const arm_state& from, const arm_state& to, int max_steps,
                           bool backwards = false) const;

  std::size_t links() const { return lengths_.size(); }
  arm_state start() const { return {std::vector<std::int16_t>(links(), 0)}; }
  /// Joint angles (radians, absolute) of a state.
  std::vector<double> angles(const arm_state& s) const;
  /// The joint positions (cell units, base first, end effector last) of given angles.
  std::vector<robot::point2> joints(const std::vector<double>& angles) const;
  /// The same for a state, from a table of each link's vector at each of its steps (no trig).
  std::vector<robot::point2> joints(const arm_state& s) const;
  robot::point2 end_effector(const arm_state& s) const;
  /// The end effector's cell (floor of its position).
  std::pair<int, int> end_cell(const arm_state& s) const;
  /// The cell whose closed square holds point p of a valid arm (cell units; a point on the
  /// world's far edge counts in the last cell).
  std::pair<int, int> cell_of(robot::point2 p) const;
  bool at_goal(const arm_state& s) const;
  /// No link leaves the world or touches a blocked cell.
  bool valid(const std::vector<double>& angles) const;
  /// The same test of the segments between consecutive points (cell units) of any chain: part
  /// of an arm, say, before the rest of it is known.
  bool chain_free(std::span<const robot::point2> chain) const;
  /// The step of joint i by dir from s is free over its whole motion (s itself valid).
  bool motion_free(const arm_state& s, std::size_t i, int dir) const;
  double step(std::size_t i) const { return delta_[i]; }
  /// Joint i keeps within +-limit(i) steps of its start angle.
  int limit(std::size_t i) const { return limit_[i]; }
  const arm_environment& env() const { return *env_; }

private:
  /// Links from..N-1 of the arm whose joints are p, with link `from` turned about its joint so
  /// that its tip, and so every later joint (angles are absolute), moves by `shift`.
  /// `only`: of the links below 64, those whose bit is set (later links are always tested).
  struct moved_links {
    std::span<const robot::point2> p;
    std::size_t from;
    robot::point2 shift;
    std::uint64_t only = ~std::uint64_t{0};
  };
  /// Point e is inside the world and at least r from its edge.
  bool within(robot::point2 e, double r) const;
  /// True when the links stay farther than r from every blocked cell and the world's edge;
  /// `touch` is set when they touch one (r = 0 distance). `near` gets the bits of the links
  /// below 64 that come within r.
  bool clear_by(const moved_links& links, double r, bool& touch, std::uint64_t* near = nullptr) const;
  /// True when the distance transform alone shows segment [a, b] farther than r from every
  /// blocked cell (see clearance_); false says nothing.
  bool far_from_blocked(robot::point2 a, robot::point2 b, double r) const;
  /// The exact test of segment [a, b] against the blocked cells it may come within r of: false
  /// when it touches one; `clear` set false when one is within r.
  bool band_clear(robot::point2 a, robot::point2 b, double r, bool& clear) const;
  /// roomy[i]: every link from i on is farther than its reach_ from every blocked cell and the
  /// world's edge, so that any step of joint i passes (step_free would accept it at once).
  std::vector<std::uint8_t> roomy_from(std::span<const robot::point2> p) const;
  /// motion_free for the arm whose joints are p.
  bool step_free(std::span<const robot::point2> p, const arm_state& s, std::size_t i, int dir) const;
  /// Link i of the arm with joints p, at angle `at` there, turned anywhere in [q0, q1]. Only the
  /// links in `only` (as moved_links) need testing: the others are known clear.
  bool interval_free(std::span<const robot::point2> p, std::size_t i, double at, double q0, double q1,
                     std::uint64_t only = ~std::uint64_t{0}) const;
  /// The nearest target to shoot at from s when it is more than one step away (one step is an
  /// ordinary successor), else nullptr; walk_free says whether the shot is free.
  const arm_state* shot_target(const arm_state& s) const;
  /// The straight walk from s to t is free, step by step.
  bool walk_free(const arm_state& s, const arm_state& t) const;
  /// The joint that the straight walk from `from` to `to` moves next, at `at` (walk_step), and
  /// which way.
  std::size_t walk_joint(const arm_state& from, const arm_state& at, const arm_state& to) const;
  static int walk_direction(const arm_state& at, const arm_state& to, std::size_t joint);

  const arm_environment* env_;
  std::vector<double> lengths_, delta_, start_; ///< lengths in cells
  /// reach_[j]: the farthest a step of joint j or of any joint before it moves a point of link j
  /// (the largest L_i * delta_i for i <= j).
  std::vector<double> reach_;
  std::vector<int> limit_;
  robot::point2 base_;
  /// Per cell, the distance from its centre to the nearest blocked cell's centre: a point within
  /// d of a cell's centre is at least clearance - d - sqrt(2)/2 from every blocked square.
  page_buffer<float> clearance_;
  /// link_[i][k + limit_[i]]: link i's vector (tip minus joint) at step k, as joints(angles)
  /// computes it.
  std::vector<std::vector<robot::point2>> link_;
  std::vector<arm_state> targets_;
};

} // namespace mhs::arm
