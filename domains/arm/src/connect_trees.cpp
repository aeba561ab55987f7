#include "mhs/arm/connect_trees.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <random>
#include <utility>

namespace mhs::arm {

namespace {

/// A tree of states, each reached from its parent by `steps` steps of the straight walk toward
/// `aim`, so that its path can be replayed step by step.
class state_tree {
public:
  state_tree(std::size_t links, bool from_start) : links_(links), from_start_(from_start) {}

  std::size_t add(const arm_state& s, std::size_t parent, const arm_state& aim, int steps) {
    nodes_.push_back({s, parent, aim, steps});
    flat_.insert(flat_.end(), s.steps.begin(), s.steps.end());
    return nodes_.size() - 1;
  }
  std::size_t root(const arm_state& s) { return add(s, none, s, 0); }

  /// The state nearest q by `weight` (the farthest the arm moves per step of each joint).
  std::size_t nearest(const arm_state& q, const std::vector<float>& weight) const {
    std::size_t best = 0;
    float best_d = std::numeric_limits<float>::infinity();
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      const std::int16_t* s = flat_.data() + n * links_;
      float dn = 0;
      for (std::size_t i = 0; i < links_ && dn < best_d; ++i)
        dn = std::max(dn, static_cast<float>(std::abs(s[i] - q.steps[i])) * weight[i]);
      if (dn < best_d) {
        best_d = dn;
        best = n;
      }
    }
    return best;
  }

  /// The states from the root to node n, one step apart.
  std::vector<arm_state> path_to(const arm_domain& d, std::size_t n) const {
    std::vector<std::size_t> chain;
    for (std::size_t k = n; k != none; k = nodes_[k].parent)
      chain.push_back(k);
    std::vector<arm_state> out{nodes_[chain.back()].state};
    for (std::size_t c = chain.size() - 1; c-- > 0;) {
      const node& to = nodes_[chain[c]];
      const arm_state& from = nodes_[to.parent].state;
      arm_state at = from;
      for (int k = 0; k < to.steps; ++k) {
        at = d.walk_step(from, at, to.aim);
        out.push_back(at);
      }
    }
    return out;
  }

  const arm_state& state(std::size_t n) const { return nodes_[n].state; }
  std::size_t size() const { return nodes_.size(); }
  bool from_start() const { return from_start_; }

private:
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  struct node {
    arm_state state;
    std::size_t parent;
    arm_state aim;
    int steps;
  };
  std::size_t links_;
  bool from_start_;
  std::vector<node> nodes_;
  std::vector<std::int16_t> flat_; ///< the nodes' steps, links_ per node, for nearest()
};

/// Per joint, the farthest a point of the arm moves in one of its steps, in cells.
std::vector<float> motion_per_step(const arm_domain& d) {
  const auto& env = d.env();
  std::vector<float> w(d.links());
  double outer = 0;
  for (std::size_t i = d.links(); i-- > 0;) {
    outer += env.link_lengths[i] / env.cell;
    w[i] = static_cast<float>(d.step(i) * outer);
  }
  return w;
}

arm_state random_state(const arm_domain& d, std::mt19937_64& rng) {
  arm_state q = d.start();
  for (std::size_t i = 0; i < d.links(); ++i)
    q.steps[i] = static_cast<std::int16_t>(std::uniform_int_distribution<int>(-d.limit(i), d.limit(i))(rng));
  return q;
}

/// The start-to-goal path through the trees' nodes a and b, which hold the same state.
std::vector<arm_state> joined(const arm_domain& d, const state_tree& t, std::size_t a, const state_tree& u,
                              std::size_t b) {
  std::vector<arm_state> to_start = t.path_to(d, a), to_goal = u.path_to(d, b);
  if (!t.from_start()) std::swap(to_start, to_goal);
  to_start.insert(to_start.end(), to_goal.rbegin() + 1, to_goal.rend());
  return to_start;
}

/// The path with detours cut: from each state, the farthest later one (the gap to the end halved
/// until it is one step) that the straight walk reaches in fewer steps than the path takes, when
/// the walk is free. Stops cutting, and keeps the rest as it is, when `watch` says to stop.
std::vector<arm_state> shortened(const arm_domain& d, const std::vector<arm_state>& path, stop_watch& watch) {
  std::vector<arm_state> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = i + 1;
    for (std::size_t gap = path.size() - 1 - i; gap > 1; gap /= 2) {
      if (watch.check(0, 0, 0) != stop_reason::none) break;
      const arm_state& to = path[i + gap];
      if (arm_domain::steps_between(path[i], to) < static_cast<int>(gap) &&
          d.walk_while_free(path[i], to, static_cast<int>(gap)).at == to) {
        j = i + gap;
        break;
      }
    }
    for (arm_state at = path[i]; at != path[j];) {
      at = d.walk_step(path[i], at, path[j]);
      out.push_back(at);
    }
    i = j;
  }
  return out;
}

} // namespace

connect_result connect_trees(const arm_domain& d, const std::vector<arm_state>& goals,
                             const stop_condition& stop, const connect_options& o) {
  constexpr int all_steps = std::numeric_limits<int>::max(); // each walk goes as far as it is free
  connect_result r;
  state_tree from_start(d.links(), true), from_goals(d.links(), false);
  from_start.root(d.start());
  for (const arm_state& g : goals)
    if (d.at_goal(g) && d.valid(d.angles(g))) from_goals.root(g);
  if (from_goals.size() == 0) return r;
  const std::vector<float> weight = motion_per_step(d);
  std::mt19937_64 rng(o.seed);
  stop_watch watch(stop);
  state_tree* grow = &from_start;
  state_tree* other = &from_goals;
  for (;;) {
    r.nodes = from_start.size() + from_goals.size();
    r.stopped_by = watch.check(r.samples, r.nodes, 0);
    if (r.stopped_by != stop_reason::none) return r;
    const arm_state q = random_state(d, rng);
    ++r.samples;
    // The goal tree's walks run backwards in the path: test each step as it will be driven.
    const std::size_t n = grow->nearest(q, weight);
    const auto out = d.walk_while_free(grow->state(n), q, all_steps, !grow->from_start());
    if (out.steps > 0) {
      const std::size_t fresh = grow->add(out.at, n, q, out.steps);
      const std::size_t m = other->nearest(out.at, weight);
      const auto meet = d.walk_while_free(other->state(m), out.at, all_steps, !other->from_start());
      const std::size_t reached = meet.steps > 0 ? other->add(meet.at, m, out.at, meet.steps) : m;
      if (meet.at == out.at) {
        r.path = joined(d, *grow, fresh, *other, reached);
        // Each pass cuts from new states: repeat while one shortens the path.
        for (std::size_t before = r.path.size() + 1; r.path.size() < before;) {
          before = r.path.size();
          r.path = shortened(d, r.path, watch);
        }
        r.nodes = from_start.size() + from_goals.size();
        return r;
      }
    }
    std::swap(grow, other);
  }
}

} // namespace mhs::arm
