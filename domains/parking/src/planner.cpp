#include "mhs/parking/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "mhs/heuristics/combinators.hpp"
#include "mhs/heuristics/grid_dijkstra.hpp"
#include "mhs/parking/collision.hpp"
#include "mhs/parking/occupancy.hpp"
#include "mhs/search/astar.hpp"
#include "mhs/search/mha_star.hpp"
#include "mhs/search/node_table.hpp"

namespace mhs::parking {

std::string to_string(planner_kind k) {
  switch (k) {
    case planner_kind::hybrid_astar: return "hybrid-astar";
    case planner_kind::smha: return "smha";
    case planner_kind::imha: return "imha";
  }
  return "unknown";
}

namespace {

using clock_type = std::chrono::steady_clock;

/// 2D cost-to-go from one pose on a coarse grid whose free cells are those the rear-axle centre
/// may occupy (clearance at least the footprint's smallest half-extent around it).
class holonomic_heuristic {
 public:
  holonomic_heuristic(const occupancy_grid& fine, const vehicle& v, double res, const pose2d& target)
      : res_(res), origin_(fine.origin()) {
    width_ = std::max(1, static_cast<int>(std::ceil(fine.width() * fine.resolution() / res)));
    height_ = std::max(1, static_cast<int>(std::ceil(fine.height() * fine.resolution() / res)));
    const double need = std::min(v.half_width(), v.rear_overhang) - fine.slack() - res * 0.7072;
    std::vector<std::uint8_t> passable(static_cast<std::size_t>(width_) * height_, 0);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const point c{origin_.x + (x + 0.5) * res, origin_.y + (y + 0.5) * res};
        passable[static_cast<std::size_t>(y) * width_ + x] =
            fine.distance(fine.cell_x(c.x), fine.cell_y(c.y)) > need ? 1 : 0;
      }
    const int tx = cell(target.x, origin_.x), ty = cell(target.y, origin_.y);
    passable[static_cast<std::size_t>(std::clamp(ty, 0, height_ - 1)) * width_ + std::clamp(tx, 0, width_ - 1)] = 1;
    table_.emplace(width_, height_, passable, std::clamp(tx, 0, width_ - 1), std::clamp(ty, 0, height_ - 1), res);
  }
  double operator()(const car_state& s) const {
    const double d = (*table_)(cell(s.x, origin_.x), cell(s.y, origin_.y));
    return std::isfinite(d) ? d : unreachable;
  }
  bool reachable(const pose2d& p) const {
    return std::isfinite((*table_)(cell(p.x, origin_.x), cell(p.y, origin_.y)));
  }
  static constexpr double unreachable = 1e9;

 private:
  int cell(double v, double o) const { return static_cast<int>(std::floor((v - o) / res_)); }
  double res_;
  point origin_;
  int width_ = 0, height_ = 0;
  std::optional<grid_dijkstra> table_;
};

struct rs_heuristic {
  pose2d goal;
  double radius;
  double operator()(const car_state& s) const { return reeds_shepp_shortest(s.pose(), goal, radius).length(); }
};

struct recorder {
  std::vector<pose2d>* out;
  void on_expand(const car_state& s, double, std::size_t) {
    if (out) out->push_back(s.pose());
  }
};

/// One leg: the chosen engine from `start` until `goal_test`, toward `target`.
template <class Goal>
search_result<car_state, double> run_leg(const hybrid_domain& d, const car_state& start, const Goal& goal_test,
                                         const holonomic_heuristic& h2d, const plan_options& o,
                                         clock_type::time_point deadline, std::uint64_t max_exp,
                                         std::vector<pose2d>* expanded) {
  const rs_heuristic hrs{d.goal(), d.turning_radius()};
  stop_condition stop;
  stop.time_limit = std::chrono::duration<double>(std::max(0.0, std::chrono::duration<double>(deadline - clock_type::now()).count()));
  stop.max_expansions = max_exp;
  // Each queue keeps its own table in IMHA*; SMHA* and Hybrid A* share one.
  using table = node_table<hybrid_domain, 3>;
  stop.max_nodes = static_cast<std::size_t>(o.max_memory_bytes / static_cast<double>(table::bytes_per_node));
  stop.check_every = 16;
  recorder rec{expanded};
  switch (o.planner) {
    case planner_kind::hybrid_astar:
      return astar(d, start, goal_test, max_of(hrs, std::cref(h2d)), {.weight = o.hybrid_weight, .stop = stop}, rec);
    // SMHA*/IMHA*: the consistent anchor h_rs; inadmissible queues h_2d (sees obstacles, blind to
    // heading) and max(h_rs, h_2d) (Hybrid A*'s own guidance, which h_2d lacks near the goal).
    case planner_kind::smha:
      return smha_star(d, start, goal_test, hrs, std::tuple{std::cref(h2d), max_of(hrs, std::cref(h2d))},
                       {.w1 = o.w1, .w2 = o.w2, .stop = stop}, rec);
    case planner_kind::imha:
      return imha_star(d, start, goal_test, hrs, std::tuple{std::cref(h2d), max_of(hrs, std::cref(h2d))},
                       {.w1 = o.w1, .w2 = o.w2, .stop = stop}, rec);
  }
  return {};
}

void add_stats(plan_kpis& k, const search_stats& s) {
  k.expanded_states += s.expansions;
  k.iterations += s.iterations;
  if (k.expansions_per_queue.size() < s.expansions_per_queue.size()) k.expansions_per_queue.resize(s.expansions_per_queue.size(), 0);
  for (std::size_t i = 0; i < s.expansions_per_queue.size(); ++i) k.expansions_per_queue[i] += s.expansions_per_queue[i];
}

/// Samples a state path of domain d into poses with their direction of travel.
std::vector<std::pair<pose2d, int>> sample_states(const hybrid_domain& d, const std::vector<car_state>& states, double step) {
  std::vector<std::pair<pose2d, int>> out;
  if (states.empty()) return out;
  out.emplace_back(states.front().pose(), 0);
  for (std::size_t i = 1; i < states.size(); ++i) d.sample_motion(states[i - 1], states[i], step, out);
  return out;
}

std::string status_name(status s) { return std::string(mhs::to_string(s)); }


}  // namespace

plan_result plan(const scenario& s, const vehicle& v, const plan_options& o) {
  const auto t0 = clock_type::now();
  const auto deadline = t0 + std::chrono::duration_cast<clock_type::duration>(std::chrono::duration<double>(o.time_limit_s));
  plan_result result;
  const occupancy_grid grid(s, o.collision_resolution, o.margin, o.max_cells);
  const collision_checker checker(v, s, grid);

  for (const auto& [what, pose] : {std::pair{"start", s.start}, std::pair{"goal", s.goal}}) {
    if (const int hit = checker.first_hit(pose); hit >= 0) {
      result.status = "invalid_input";
      result.error = std::string(what) + " pose collides with obstacle " + std::to_string(hit + 1);
      result.kpis.time_ms = std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
      return result;
    }
  }

  const holonomic_heuristic h_goal(grid, v, o.heuristic_resolution, s.goal);
  const hybrid_domain forward(v, checker, s.start, s.goal, o.sample_step, o.domain);
  std::vector<pose2d>* rec = o.record_expansions ? &result.expanded : nullptr;
  const car_state start{s.start.x, s.start.y, s.start.theta, 0, 0, false, 0};

  const auto finish = [&](std::string st) {
    result.status = std::move(st);
    // KPIs from the samples themselves, as a checker would measure them.
    int last = 0;
    for (std::size_t i = 1; i < result.path.size(); ++i) {
      const auto& [p, dir] = result.path[i];
      const auto& q = result.path[i - 1].first;
      const double ds = std::hypot(p.x - q.x, p.y - q.y);
      result.kpis.path_length_m += ds;
      if (dir < 0) result.kpis.reverse_length_m += ds;
      if (ds > 1e-9) {
        if (last != 0 && dir != last) ++result.kpis.direction_changes;
        last = dir;
      }
    }
    if (!result.path.empty()) {
      result.path.front().second = result.path.size() > 1 ? result.path[1].second : 1;
      for (auto& [p, dir] : result.path) p = s.to_file(p);
    }
    for (auto& p : result.expanded) p = s.to_file(p);
    result.kpis.time_ms = std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
    return result;
  };

  // A search that did not solve ends the plan with its status and the reason it stopped.
  const auto fail = [&](const search_result<car_state, double>& r) {
    result.stopped_by = std::string(mhs::to_string(r.stats.stopped_by));
    return finish(status_name(r.status));
  };

  // The 2D table tells at once when the goal is cut off from the start.
  if (!h_goal.reachable(s.start)) return finish("no_solution");

  const auto is_goal = [](const car_state& c) { return c.analytic; };
  // The expansion limit covers all legs and retries of one plan together.
  const auto expansions_left = [&]() -> std::uint64_t {
    return o.max_expansions > result.kpis.expanded_states ? o.max_expansions - result.kpis.expanded_states : 0;
  };
  if (!o.bidirectional) {
    auto r = run_leg(forward, start, is_goal, h_goal, o, deadline, o.max_expansions, rec);
    add_stats(result.kpis, r.stats);
    std::optional<hybrid_domain> retry;
    // The coarse lattice ran dry (a start or goal pocket with little room): retry on a lattice
    // shifted by half a cell, then with the fine lattice in tight spots.
    for (int attempt = 0; attempt < 2 && r.status == status::no_solution; ++attempt) {
      domain_options retry_opts = o.domain;
      retry_opts.lattice_shift = 0.5;
      if (attempt == 1) retry_opts.tight_room = o.tight_room;
      retry.emplace(v, checker, s.start, s.goal, o.sample_step, retry_opts);
      const std::uint64_t left = expansions_left();
      r = run_leg(*retry, start, is_goal, h_goal, o, deadline, left, rec);
      add_stats(result.kpis, r.stats);
    }
    if (!r.solved()) return fail(r);
    result.path = sample_states(retry ? *retry : forward, r.path, o.sample_step);
    return finish("solved");
  }

  // Algorithm 1: forward to within d_fw1 of the goal (or straight onto it) ...
  const auto near_goal = [&](const car_state& c) {
    return c.analytic || std::hypot(c.x - s.goal.x, c.y - s.goal.y) <= o.d_fw1;
  };
  const auto fr = run_leg(forward, start, near_goal, h_goal, o, deadline, o.max_expansions, rec);
  add_stats(result.kpis, fr.stats);
  if (!fr.solved()) return fail(fr);
  auto fwd_samples = sample_states(forward, fr.path, o.sample_step);
  if (fr.path.back().analytic) {
    result.path = std::move(fwd_samples);
    return finish("solved");
  }
  // ... then backward from the goal toward the forward end. Within d_fw2 of it, every expansion
  // tries to join the two with a collision-free Reeds-Shepp curve (the backward domain's analytic
  // shot, aimed at the forward end); a failed join is retried from the next state expanded.
  const pose2d fwd_end = fr.path.back().pose();
  domain_options back_opts = o.domain;
  back_opts.time_reversed = true;
  back_opts.analytic_radius = o.d_fw2;
  const holonomic_heuristic h_fwd_end(grid, v, o.heuristic_resolution, fwd_end);
  const car_state goal_state{s.goal.x, s.goal.y, s.goal.theta, 0, 0, false, 0};
  std::optional<hybrid_domain> backward;
  search_result<car_state, double> br;
  // If the coarse lattice cannot leave the goal's pocket (a slot with centimetres to spare),
  // retry with the fine lattice in tight spots and joins allowed from every state.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (attempt == 1) {
      back_opts.tight_room = o.tight_room;
      back_opts.analytic_radius = std::numeric_limits<double>::infinity();
    }
    backward.emplace(v, checker, s.goal, fwd_end, o.sample_step, back_opts);
    const std::uint64_t left = expansions_left();
    // The fine retry gets a bounded share, so the forward fallback below keeps its chance.
    const std::uint64_t budget = attempt == 1 ? std::min(left, o.tight_expansions) : left;
    br = run_leg(*backward, goal_state, is_goal, h_fwd_end, o, deadline, budget, rec);
    add_stats(result.kpis, br.stats);
    if (attempt == 1 && br.status == status::stopped && br.stats.stopped_by == stop_reason::expansion_limit && budget < left)
      br.status = status::no_solution;
    if (br.status != status::no_solution) break;
  }
  if (br.status == status::no_solution) {
    // The goal's neighbourhood cannot be left backwards at all: finish forwards from the
    // forward end instead, where analytic shots into the goal may still succeed.
    const car_state from = fr.path.back();
    const std::uint64_t left = expansions_left();
    const auto rest = run_leg(forward, from, is_goal, h_goal, o, deadline, left, rec);
    add_stats(result.kpis, rest.stats);
    if (!rest.solved()) return fail(rest);
    auto more = sample_states(forward, rest.path, o.sample_step);
    result.path = std::move(fwd_samples);
    result.path.insert(result.path.end(), more.begin() + 1, more.end());
    return finish("solved");
  }
  if (!br.solved()) return fail(br);
  // The backward samples driven in forward time: reversed, directions flipped.
  const auto back_samples = sample_states(*backward, br.path, o.sample_step);
  result.path = std::move(fwd_samples);
  for (std::size_t i = back_samples.size(); i-- > 1;)
    result.path.emplace_back(back_samples[i - 1].first, -back_samples[i].second);
  return finish("solved");
}

}  // namespace mhs::parking
