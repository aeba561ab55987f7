#include "mhs/parking/planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "mhs/common/input_error.hpp"
#include "mhs/heuristics/combinators.hpp"
#include "mhs/heuristics/grid_dijkstra.hpp"
#include "mhs/parking/footprint_reachability.hpp"
#include "mhs/parking/shortcut.hpp"
#include "mhs/search/telemetry.hpp"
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

/// 2D cost-to-go to the nearest of one or more poses on the environment's coarse grid of cells
/// the rear-axle centre may occupy (the targets' own cells are let in, so a target beside an
/// obstacle still has a table). The table is settled only as far as the leg's lookups reach, so
/// it is owned by that one leg.
class holonomic_heuristic {
public:
  holonomic_heuristic(const axle_raster& cells, std::span<const pose2d> targets)
      : res_(cells.resolution), origin_(cells.origin), table_(cells.table_to(targets)) {}
  holonomic_heuristic(const axle_raster& cells, const pose2d& target)
      : holonomic_heuristic(cells, {&target, 1}) {}
  double operator()(const car_state& s) const {
    const double d = table_(cell(s.x, origin_.x), cell(s.y, origin_.y));
    return std::isfinite(d) ? d : unreachable;
  }
  /// Alignment of heading theta with the table's steepest descent at (x, y), the direction of
  /// the 2D route toward the target: the cosine between the two, or 1 where no neighbour is
  /// lower (at the target).
  double alignment(double x, double y, double theta) const {
    const int cx = cell(x, origin_.x), cy = cell(y, origin_.y);
    const double d = table_(cx, cy);
    double best = 0;
    int bx = 0, by = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const double n = table_(cx + dx, cy + dy);
        const double slope = (d - n) * (dx != 0 && dy != 0 ? std::numbers::sqrt2 / 2 : 1.0);
        if (slope > best) { // false for the cell itself and for unreachable neighbours
          best = slope;
          bx = dx;
          by = dy;
        }
      }
    if (bx == 0 && by == 0) return 1.0;
    const double norm = bx != 0 && by != 0 ? std::numbers::sqrt2 / 2 : 1.0;
    return (std::cos(theta) * bx + std::sin(theta) * by) * norm;
  }
  bool reachable(const pose2d& p) const {
    return std::isfinite(table_(cell(p.x, origin_.x), cell(p.y, origin_.y)));
  }
  static constexpr double unreachable = 1e9;

private:
  int cell(double v, double o) const { return floor_int((v - o) / res_); }
  double res_;
  point origin_;
  // Settled on demand: lookups change which cells are settled, never what a lookup returns.
  mutable resumable_grid_dijkstra table_;
};

/// The 2D cost-to-go, told which way the car faces: a car whose cheap direction of travel (ahead,
/// or behind when the leg is time-reversed) points against the 2D route must reverse along it or
/// turn round, so the extra min((reverse_factor - 1) * h, turn) is added in proportion.
struct directed_heuristic {
  const holonomic_heuristic* table;
  double reverse_factor, turn;
  bool time_reversed;
  double operator()(const car_state& s) const {
    const double h = (*table)(s);
    if (h >= holonomic_heuristic::unreachable) return h;
    const double c = table->alignment(s.x, s.y, s.theta) * (time_reversed ? -1.0 : 1.0);
    return c >= 0 ? h : h - c * std::min((reverse_factor - 1) * h, turn);
  }
};

/// Reeds-Shepp to the goal: the shortest word's length (`by_cost` false; admissible, the anchor's
/// heuristic) or the least cost of a word by the domain's rule (reverse factor, switch penalty
/// after the state's own direction), which estimates the cost-to-go better but may exceed it,
/// since the 48 words are those that can be shortest, not those that can be cheapest. SMHA*'s
/// queues ask about the same state one after the other, so the last answers are kept in a cache
/// that the leg owns (and every copy shares), both from one pass over the words when the leg
/// asks for costs at all (`with_cost`). A domain with a second goal gets the smaller value over
/// the two (a minimum of consistent heuristics, each to one of the goals, is consistent for
/// reaching either); the second goal's words are solved only when the straight line to it, which
/// bounds them from below, is shorter than the first goal's value.
struct rs_heuristic {
  struct cache {
    bool with_cost = false;
    pose2d pose{std::nan(""), 0, 0};
    int dir = 0;
    double length = 0, cost = 0;
  };
  const hybrid_domain* domain;
  cache* last;
  bool by_cost = false;
  double operator()(const car_state& s) const {
    if (s.x != last->pose.x || s.y != last->pose.y || s.theta != last->pose.theta ||
        s.dir != last->dir) {
      last->pose = s.pose();
      last->dir = s.dir;
      if (last->with_cost) {
        const auto [shortest, cheapest] = domain->words_to_goal(s);
        last->length = shortest.length();
        last->cost = domain->path_cost(s.dir, cheapest.lengths);
      } else {
        last->length = shortest_length(s, domain->goal());
      }
      if (const pose2d* other = domain->second_goal()) to_second_goal(s, *other);
    }
    return by_cost ? last->cost : last->length;
  }
  double shortest_length(const car_state& s, const pose2d& to) const {
    return reeds_shepp_shortest(s.pose(), to, domain->turning_radius()).length();
  }
  void to_second_goal(const car_state& s, const pose2d& other) const {
    const double line = std::hypot(s.x - other.x, s.y - other.y);
    if (line >= (last->with_cost ? last->cost : last->length)) return; // costs >= lengths
    if (!last->with_cost) {
      last->length = std::min(last->length, shortest_length(s, other));
      return;
    }
    const auto [shortest, cheapest] = domain->words_between(s, other);
    last->length = std::min(last->length, shortest.length());
    last->cost = std::min(last->cost, domain->path_cost(s.dir, cheapest.lengths));
  }
};

/// What a leg's search does besides searching: records its expanded poses (for pictures), and
/// after `ask_after` expansions asks whether the goal can be reached at all; `ask` returns true
/// when it cannot, which cancels the search.
/// `cancel`, the caller's flag (plan_options::cancel), stops the search as soon as it is set.
struct leg_hooks {
  std::vector<pose2d>* expanded = nullptr;
  std::uint64_t ask_after = 0;
  std::function<bool()> ask{};
  const std::atomic<bool>* cancel = nullptr;
  point origin{}; ///< the lot's local frame in the file's coordinates
  std::vector<std::uint8_t>* expanded_queues = nullptr; ///< with `expanded`
  telemetry_recorder<hybrid_domain::key_type>* telemetry = nullptr;
};

/// What a leg's searches tell the plan: expanded poses and queues, the telemetry's samples and
/// which queue expanded which state, the caller's cancel, and the reachability question.
struct leg_visitor {
  const leg_hooks* hooks;
  std::atomic<bool>* cancel;
  const hybrid_domain* domain;
  std::uint64_t count = 0;

  void on_expand(const car_state& s, double, std::size_t queue, std::span<const double> h) {
    if (hooks->expanded) {
      hooks->expanded->push_back(s.pose());
      hooks->expanded_queues->push_back(static_cast<std::uint8_t>(queue));
    }
    if (hooks->telemetry) hooks->telemetry->expanded(domain->key(s), queue, h);
    if (hooks->cancel && hooks->cancel->load(std::memory_order_relaxed))
      cancel->store(true, std::memory_order_relaxed);
    if (++count == hooks->ask_after && hooks->ask && hooks->ask())
      cancel->store(true, std::memory_order_relaxed);
  }
  /// At the leg's end: its last sample, and the queues along its path.
  void finish(const std::vector<car_state>& path) {
    if (!hooks->telemetry) return;
    std::vector<hybrid_domain::key_type> keys;
    for (const car_state& s : path)
      keys.push_back(domain->key(s));
    hooks->telemetry->finish(keys);
  }
};

/// A caller's heuristic (plan_options::extra_heuristics) as one more queue: it is asked about
/// poses in the file's coordinates, `origin` away from the lot's local frame.
struct extra_heuristic {
  const std::function<double(const pose2d&)>* estimate;
  point origin;
  double operator()(const car_state& s) const {
    return (*estimate)({s.x + origin.x, s.y + origin.y, s.theta});
  }
};

/// SMHA* or IMHA* with the given queues.
template <class Goal, class Anchor, class Queues>
search_result<car_state, double>
run_mha(planner_kind k, const hybrid_domain& d, const car_state& start, const Goal& goal_test,
        const Anchor& anchor, const Queues& queues, const mha_options& mo, leg_visitor& rec) {
  if (k == planner_kind::imha) return imha_star(d, start, goal_test, anchor, queues, mo, rec);
  return smha_star(d, start, goal_test, anchor, queues, mo, rec);
}

/// SMHA* or IMHA* with the built-in queues and N of the caller's after them.
template <std::size_t N, class Anchor, class Builtin, std::size_t... I>
search_result<car_state, double>
run_with_extras(planner_kind k, const hybrid_domain& d, const car_state& start,
                const std::function<bool(const car_state&)>& goal_test, const Anchor& anchor,
                const Builtin& builtin, const plan_options& o, point origin, const mha_options& mo,
                leg_visitor& rec, std::index_sequence<I...>) {
  const auto queues =
      std::tuple_cat(builtin, std::tuple{extra_heuristic{&o.extra_heuristics[I], origin}...});
  return run_mha(k, d, start, goal_test, anchor, queues, mo, rec);
}

/// The chosen engine on one leg, with the limits and visitor run_leg set up.
template <class Goal>
search_result<car_state, double> search_leg(const hybrid_domain& d, const car_state& start,
                                            const Goal& goal_test, const holonomic_heuristic& h2d,
                                            const plan_options& o, const stop_condition& stop,
                                            leg_visitor& rec) {
  rs_heuristic::cache rs_cache{.with_cost = o.planner != planner_kind::hybrid_astar};
  const rs_heuristic hrs{&d, &rs_cache};
  const rs_heuristic hrs_cost{&d, &rs_cache, true};
  const leg_hooks& hooks = *rec.hooks;
  // A U-turn costs about half a circle at full lock.
  const directed_heuristic hdir{&h2d, d.options().reverse_factor,
                                std::numbers::pi * d.turning_radius(), d.options().time_reversed};
  if (o.planner == planner_kind::hybrid_astar)
    return astar(d, start, goal_test, max_of(hrs, std::cref(h2d)),
                 {.weight = o.hybrid_weight, .stop = stop}, rec);
  // SMHA*/IMHA*: the consistent anchor h_rs; inadmissible queues h_dir (the 2D cost-to-go, which
  // sees obstacles, told which way the car faces) and max(h_rs, h_dir) (with the heading at the
  // goal, which h_dir lacks near it); then the caller's, on legs toward the goal.
  const auto builtin = std::tuple{hdir, max_of(hrs_cost, hdir)};
  const mha_options mo{.w1 = o.w1, .w2 = o.w2, .stop = stop, .anytime = o.anytime};
  const std::size_t extras = d.options().time_reversed ? 0 : o.extra_heuristics.size();
  const auto with = [&]<std::size_t N>(std::integral_constant<std::size_t, N>) {
    return run_with_extras<N>(o.planner, d, start, goal_test, hrs, builtin, o, hooks.origin, mo,
                              rec, std::make_index_sequence<N>{});
  };
  static_assert(plan_options::max_extra_heuristics == 4);
  switch (extras) {
  case 1: return with(std::integral_constant<std::size_t, 1>{});
  case 2: return with(std::integral_constant<std::size_t, 2>{});
  case 3: return with(std::integral_constant<std::size_t, 3>{});
  case 4: return with(std::integral_constant<std::size_t, 4>{});
  default: return run_mha(o.planner, d, start, goal_test, hrs, builtin, mo, rec);
  }
}

/// One leg: the chosen engine from `start` until `goal_test`, toward `target`.
template <class Goal>
search_result<car_state, double> run_leg(const hybrid_domain& d, const car_state& start,
                                         const Goal& goal_test, const holonomic_heuristic& h2d,
                                         const plan_options& o, clock_type::time_point deadline,
                                         std::uint64_t max_exp, const leg_hooks& hooks) {
  stop_condition stop;
  stop.time_limit = std::chrono::duration<double>(
      std::max(0.0, std::chrono::duration<double>(deadline - clock_type::now()).count()));
  stop.max_expansions = max_exp;
  stop.max_memory_bytes = static_cast<std::size_t>(o.max_memory_bytes);
  stop.check_every = 16;
  std::atomic<bool> cancel{false};
  stop.cancel = &cancel;
  leg_visitor rec{&hooks, &cancel, &d};
  auto result = search_leg(d, start, goal_test, h2d, o, stop, rec);
  rec.finish(result.path);
  return result;
}

/// The heuristic of each queue, by name, in kpis.expansions_per_queue's order.
std::vector<std::string> queue_names(const plan_options& o) {
  if (o.planner == planner_kind::hybrid_astar) return {"max(h_rs, h_2d)"};
  std::vector<std::string> names{"h_rs (anchor)", "h_dir", "max(c_rs, h_dir)"};
  for (std::size_t i = 0; i < o.extra_heuristics.size(); ++i)
    names.push_back("caller's " + std::to_string(i + 1));
  return names;
}

/// Adds a search's or another plan's counts to a plan's: expansions, iterations and expansions
/// per queue add up, and the peak memory is the larger (searches run one after another).
void add_counts(plan_kpis& k, std::uint64_t expansions, std::uint64_t iterations, std::size_t peak,
                std::span<const std::uint64_t> per_queue) {
  k.expanded_states += expansions;
  k.iterations += iterations;
  k.peak_memory_bytes = std::max(k.peak_memory_bytes, peak);
  if (k.expansions_per_queue.size() < per_queue.size())
    k.expansions_per_queue.resize(per_queue.size(), 0);
  for (std::size_t i = 0; i < per_queue.size(); ++i)
    k.expansions_per_queue[i] += per_queue[i];
}

void add_stats(plan_kpis& k, const search_stats& s) {
  add_counts(k, s.expansions, s.iterations, s.peak_memory_bytes, s.expansions_per_queue);
}

/// Samples a state path of domain d into poses with their direction of travel.
std::vector<std::pair<pose2d, int>>
sample_states(const hybrid_domain& d, const std::vector<car_state>& states, double step) {
  std::vector<std::pair<pose2d, int>> out;
  if (states.empty()) return out;
  out.emplace_back(states.front().pose(), 0);
  for (std::size_t i = 1; i < states.size(); ++i)
    d.sample_motion(states[i - 1], states[i], step, out);
  return out;
}

/// One rung of a leg's ladder of lattices, in the order solve_leg climbs it. A lattice that runs
/// dry proves nothing (one state per cell can lose the way), so a leg retries: on the coarse
/// lattice shifted by half a cell, then on a medium lattice (half the cell, twice the headings,
/// primitives from one coarse cell on: a lane too narrow for the coarse one's turns), then with
/// a fine lattice in tight spots (a pocket with centimetres to spare), first at twice the fine
/// cell and a fifth of its headings, then at the fine cell, each plain and shifted. A coarser
/// fine lattice has far fewer states to search or to run dry in, and most pockets are left on
/// it; the finest is for the pockets it cannot leave. The medium, tight and fine rungs get a bounded share of the expansions, so that
/// what follows keeps its chance.
struct rung {
  enum class lattice { coarse, medium, tight, fine } level;
  bool shifted; ///< by half a cell
  bool finer() const { return level != lattice::coarse; }
};
constexpr rung ladder[] = {{rung::lattice::coarse, false}, {rung::lattice::coarse, true},
                           {rung::lattice::medium, false}, {rung::lattice::tight, false},
                           {rung::lattice::tight, true},   {rung::lattice::fine, false},
                           {rung::lattice::fine, true}};

/// A range of the ladder's rungs, and the four levels as ranges.
struct attempts {
  int first, end;
};
constexpr attempts every{0, 7}, coarse{0, 2}, medium{2, 3}, tight{3, 5}, fine{5, 7};
constexpr attempts levels[] = {coarse, medium, tight, fine};

/// The lattice options of one rung, from a leg's own.
domain_options options_for(const rung& r, domain_options opts, const plan_options& o) {
  if (r.shifted) opts.lattice_shift = 0.5;
  if (r.level == rung::lattice::medium) {
    // A lane too narrow for the coarse lattice's turns is driven in short moves: primitives
    // from one coarse cell on (docs/parking.md, "Search space and motions").
    opts.min_step = std::min(opts.min_step, opts.xy_resolution);
    opts.xy_resolution /= 2;
    opts.heading_bins *= 2;
  } else if (r.level == rung::lattice::tight || r.level == rung::lattice::fine) {
    opts.tight_room = o.tight_room;
    opts.analytic_radius = std::numeric_limits<double>::infinity();
    if (r.level == rung::lattice::tight) {
      opts.tight_xy_resolution *= 2;
      opts.tight_heading_bins = std::max(1, opts.tight_heading_bins / 5);
    }
  }
  return opts;
}

/// A status or a stop reason by its JSON name.
template <class E> std::string name_of(E e) {
  return std::string(mhs::to_string(e));
}

/// One leg's outcome: its domain (for sampling its path) and its search.
struct leg {
  std::optional<hybrid_domain> domain;
  search_result<car_state, double> result;
  bool cut = false;      ///< a finer attempt ran out of its share (then no_solution proves nothing)
  double started_ms = 0; ///< when its last attempt began, from the plan's start
};

/// A leg that found nothing on its lattices, whether they ran dry or a finer one's share ran out.
bool ran_dry(const leg& l) {
  return l.result.status == status::no_solution || (l.cut && l.result.status == status::stopped);
}

/// The planner's strategy for one plan, in named stages that share the plan's state: check the
/// inputs, then plan one way (a pocket probe picks the direction) or by Algorithm 1 (forward,
/// backward, joined), each leg on the ladder of lattices, and finish with the samples, the
/// shortcut and the KPIs. Poses are in the lot's local frame; time_ms counts from t0.
class plan_strategy {
public:
  plan_strategy(const environment& env, const pose2d& start, const pose2d& goal,
                const plan_options& o, clock_type::time_point t0)
      : env_(env), v_(env.car()), checker_(env.checker()), lot_(env.lot()), o_(o),
        start_pose_(start), goal_pose_(goal), t0_(t0),
        deadline_(t0 + std::chrono::duration_cast<clock_type::duration>(
                           std::chrono::duration<double>(o.time_limit_s))),
        start_{start.x, start.y, start.theta, 0, 0, false, 0},
        goal_state_{goal.x, goal.y, goal.theta, 0, 0, false, 0} {
    // A backward leg searches time-reversed from its root toward its target; a join within d_fw2
    // of the target (an analytic shot, aimed at it) ends it, and so does a shot at the start
    // from within d_fw1 of it (where the forward leg would have stopped for the goal).
    back_opts_ = o.domain;
    back_opts_.time_reversed = true;
    back_opts_.analytic_radius = o.d_fw2;
    back_opts_.second_goal_radius = o.d_fw1;
  }

  plan_result run() {
    if (const auto why = invalid_input(); !why.empty()) {
      result_.status = "invalid_input";
      result_.error = why;
      result_.kpis.time_ms = elapsed_ms();
      return std::move(result_);
    }
    h_goal_.emplace(env_.axle_cells(), goal_pose_);
    // The 2D table tells at once when the goal is cut off from the start.
    if (!h_goal_->reachable(start_pose_)) {
      result_.proof = "2d_table";
      return finish("no_solution");
    }
    set_up_hooks();
    return plans_both_ways(o_) ? plan_both_ways() : plan_one_way();
  }

private:
  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(clock_type::now() - t0_).count();
  }

  /// What is wrong with the start or goal pose, or empty.
  std::string invalid_input() const {
    for (const auto& [what, pose] : {std::pair{"start", start_pose_}, std::pair{"goal", goal_pose_}}) {
      if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
        return std::string(what) + " pose is not finite";
      if (!env_.covers(pose)) return std::string(what) + " pose lies outside the planning region";
      if (const int hit = checker_.first_hit(pose); hit >= 0)
        return std::string(what) + " pose collides with obstacle " + std::to_string(hit + 1);
    }
    return {};
  }

  /// What every search of the plan reports to: the pictures' expansions, the telemetry, the
  /// caller's cancel, and the reachability question, asked after reachability_after_expansions
  /// (a goal the car cannot get to at all may lie beyond a lot that the coarse lattice takes far
  /// longer than the time limit to exhaust).
  void set_up_hooks() {
    if (o_.record_telemetry) {
      result_.telemetry.queues = queue_names(o_);
      recorder_.emplace(result_.telemetry, t0_);
    }
    const bool pictures = o_.record_expansions;
    hooks_ = {.expanded = pictures ? &result_.expanded : nullptr,
              .ask_after = o_.reachability_after_expansions,
              .ask = [this] { return ask_reachability(); },
              .cancel = o_.cancel,
              .origin = lot_.origin,
              .expanded_queues = pictures ? &result_.expanded_queues : nullptr,
              .telemetry = telemetry()};
  }
  telemetry_recorder<hybrid_domain::key_type>* telemetry() {
    return recorder_ ? &*recorder_ : nullptr;
  }

  /// Whether the footprint can get from the start to the goal at all, however it steers
  /// (footprint_reachability.hpp): asked once per plan, when a leg's coarse lattice has run dry
  /// (before the finer lattices' long searches) or a search has run long. A no is a proof, and
  /// ends every leg at once.
  bool ask_reachability() {
    if (!reach_) reach_ = footprint_reachability(env_, start_pose_, goal_pose_, {.deadline = deadline_});
    return proven_apart();
  }
  bool proven_apart() const { return reach_ == reachability::separated; }

  /// The expansion limit covers all legs and retries of one plan together.
  std::uint64_t expansions_left() const {
    return o_.max_expansions > result_.kpis.expanded_states
               ? o_.max_expansions - result_.kpis.expanded_states
               : 0;
  }

  /// A search that ran dry when some attempt had run out of its share proves nothing: it stopped
  /// (unless the footprint cannot get there at all).
  void unproven(search_result<car_state, double>& r) const {
    if (r.status != status::no_solution || proven_apart()) return;
    r.status = status::stopped;
    r.stats.stopped_by = stop_reason::expansion_limit;
  }

  /// One leg from `from` on lattices rooted at `root`, aimed at `target` (and at `second`, if
  /// given), climbing the ladder's rungs in `tries` until one does not run dry.
  template <class Goal>
  leg solve_leg(const domain_options& base, const pose2d& root, const pose2d& target,
                const car_state& from, const Goal& goal_test, const holonomic_heuristic& h,
                attempts tries = every, std::optional<pose2d> second = std::nullopt) {
    leg out;
    for (int attempt = tries.first; attempt < tries.end; ++attempt) {
      const rung& r = ladder[attempt];
      if (proven_apart() || (r.finer() && ask_reachability())) {
        out.result.status = status::no_solution;
        break;
      }
      out.domain.emplace(v_, checker_, root, target, o_.sample_step, options_for(r, base, o_),
                         second);
      const std::uint64_t left = expansions_left();
      const std::uint64_t budget = r.finer() ? std::min(left, o_.tight_expansions) : left;
      out.started_ms = elapsed_ms();
      out.result = run_leg(*out.domain, from, goal_test, h, o_, deadline_, budget, hooks_);
      add_stats(result_.kpis, out.result.stats);
      auto& s = out.result;
      if (proven_apart()) { // asked during the search, which it then cancelled
        s.status = status::no_solution;
        s.stats.stopped_by = stop_reason::none;
        break;
      }
      if (r.finer() && s.status == status::stopped &&
          s.stats.stopped_by == stop_reason::expansion_limit && budget < left) {
        s.status = status::no_solution;
        out.cut = true;
      }
      if (s.status != status::no_solution) break;
    }
    // Every attempt failed, but one only for want of expansions: the plan stopped, unproven.
    if (out.cut) unproven(out.result);
    return out;
  }

  /// A short search on the coarse lattice, pocket_probe_expansions at most: from a pose in a
  /// pocket that lattice cannot leave, it runs dry within a few expansions. A probe borrows the
  /// goal's 2D table (a table of its own would cost a Dijkstra on every plan): it only orders a
  /// search whose question is whether it runs dry.
  leg probe(const domain_options& opts, const pose2d& root, const pose2d& target,
            const car_state& from) {
    leg out;
    out.domain.emplace(v_, checker_, root, target, o_.sample_step, opts);
    out.result = run_leg(*out.domain, from, is_goal, *h_goal_, o_, deadline_,
                         std::min(expansions_left(), o_.pocket_probe_expansions),
                         leg_hooks{.cancel = o_.cancel, .origin = lot_.origin, .telemetry = telemetry()});
    add_stats(result_.kpis, out.result.stats);
    return out;
  }

  static bool is_goal(const car_state& c) { return c.analytic; }

  /// One way. A goal in a pocket that the coarse lattice cannot leave (a slot with centimetres to
  /// spare) is reached only by a long wiggle, which a forward search finds only by exhausting the
  /// open lot first. A short backward probe on the coarse lattice tells: in such a pocket it runs
  /// dry within a few expansions. The one search then runs from the goal to the start,
  /// time-reversed, the way a car leaves such a slot, and its path is driven back.
  plan_result plan_one_way() {
    if (probe(back_opts_, goal_pose_, start_pose_, goal_state_).result.status != status::no_solution)
      return plan_forward();
    const holonomic_heuristic h_start(env_.axle_cells(), start_pose_);
    const leg back = solve_leg(back_opts_, goal_pose_, start_pose_, goal_state_, is_goal, h_start);
    if (!back.result.solved()) return fail(back.result);
    take_solutions(back);
    result_.path.emplace_back(start_pose_, 0);
    append_reversed(back);
    return finish("solved");
  }

  /// The one search, forward from the start with every retry, ends the plan.
  plan_result plan_forward() {
    const leg only = solve_leg(o_.domain, start_pose_, goal_pose_, start_, is_goal, *h_goal_);
    if (!only.result.solved()) return fail(only.result);
    take_solutions(only);
    result_.path = sample_states(*only.domain, only.result.path, o_.sample_step);
    return finish("solved");
  }

  /// Algorithm 1: forward to within d_fw1 of the goal, and within d_fw1_route of it along the 2D
  /// route (or straight onto it), then backward from the goal to join the forward end.
  plan_result plan_both_ways() {
    const auto near_goal = [&](const car_state& c) {
      return c.analytic || (std::hypot(c.x - goal_pose_.x, c.y - goal_pose_.y) <= o_.d_fw1 &&
                            (*h_goal_)(c) <= o_.d_fw1_route);
    };
    const leg fwd = solve_leg(o_.domain, start_pose_, goal_pose_, start_, near_goal, *h_goal_);
    if (!fwd.result.solved()) return fail(fwd.result);
    auto fwd_samples = sample_states(*fwd.domain, fwd.result.path, o_.sample_step);
    if (fwd.result.path.back().analytic) {
      result_.path = std::move(fwd_samples);
      return finish("solved");
    }
    if (fwd.result.path.size() == 1 && checker_.clearance(start_pose_) < checker_.disk_radius()) {
      // The start is near the goal already, so the backward leg would have to reach the start
      // itself; when the start is in a pocket that the coarse lattice cannot enter, that leg
      // explores the whole lot first (the mirror of the one-way probe's case). So a start in a
      // tight spot (the covering disks reach obstacles) gets a short forward probe on the coarse
      // lattice: it runs dry in such a pocket, and then the one search runs forward from the
      // start, with the fine retry that wiggles out. A probe that solves is the plan.
      const leg tried = probe(o_.domain, start_pose_, goal_pose_, start_);
      if (tried.result.solved()) {
        result_.path = sample_states(*tried.domain, tried.result.path, o_.sample_step);
        return finish("solved");
      }
      if (tried.result.status == status::no_solution) return plan_forward();
    }
    return join_backward(fwd.result.path.back(), fwd.result.path.size() > 1,
                         std::move(fwd_samples));
  }

  /// Algorithm 1's backward leg, from the goal toward the forward end. Within d_fw2 of it, every
  /// expansion tries to join the two with a collision-free Reeds-Shepp curve (the backward
  /// domain's analytic shot, aimed at the forward end); a failed join is retried from the next
  /// state expanded. The leg aims at the start as well (`moved`: the forward leg left it), with
  /// shots to it from within d_fw1 and the nearer of the two in its heuristics: a forward end
  /// whose pose is awkward to join (a heading that needs a long manoeuvre) may then be passed by
  /// for the start, and the plan depends less on where the forward leg happened to stop (TPCAP
  /// Case 9's start variants: docs/parking.md). A leg that reaches the start is the whole plan.
  /// Where it cannot join, the plan finishes forwards from the forward end instead, where
  /// analytic shots into the goal may still succeed.
  plan_result join_backward(const car_state& fwd_end, bool moved,
                            std::vector<std::pair<pose2d, int>> fwd_samples) {
    const pose2d aims[] = {fwd_end.pose(), start_pose_};
    const holonomic_heuristic h_back(env_.axle_cells(), std::span(aims, moved ? 2 : 1));
    const auto second = moved ? std::optional(start_pose_) : std::nullopt;
    const auto backward = [&](attempts tries) {
      return solve_leg(back_opts_, goal_pose_, aims[0], goal_state_, is_goal, h_back, tries, second);
    };
    const auto forward_rest = [&](attempts tries) {
      return solve_leg(o_.domain, start_pose_, goal_pose_, fwd_end, is_goal, *h_goal_, tries);
    };
    const auto finish_forward = [&](leg rest, bool cut) {
      if (cut) unproven(rest.result);
      if (!rest.result.solved()) return fail(rest.result);
      auto more = sample_states(*rest.domain, rest.result.path, o_.sample_step);
      result_.path = std::move(fwd_samples);
      result_.path.insert(result_.path.end(), more.begin() + 1, more.end());
      return finish("solved");
    };
    leg back = backward(coarse);
    // The coarse lattice cannot join. When it ran dry at once, the goal sits in a pocket that
    // only a finer lattice leaves (a slot with centimetres to spare), so the backward leg goes on
    // with the finer levels first. When it ran dry only after searching the neighbourhood (a lane
    // too narrow for the coarse lattice's turns), each level is tried forwards from the forward
    // end, with shots into the goal, before the backward leg takes the next finer one: a coarser
    // level is far cheaper when it succeeds.
    const bool pocket = back.result.stats.expansions <= o_.pocket_probe_expansions;
    std::size_t forward_levels = 0; // levels already tried forwards
    bool cut = back.cut;            // some attempt ran out of its share: running dry then proves nothing
    for (std::size_t level = 1; level < std::size(levels) && ran_dry(back); ++level) {
      if (!pocket) {
        leg rest = forward_rest(levels[level - 1]);
        forward_levels = level;
        if (!ran_dry(rest)) return finish_forward(std::move(rest), false);
        cut = cut || rest.cut;
      }
      back = backward(levels[level]);
      cut = cut || back.cut;
    }
    // A goal pocket that every lattice ran dry in, backwards, is the one-way plan's answer: it
    // ends the plan at once. A forward finish would end only by a shot into the pocket, after
    // searching the whole lot. Otherwise the goal's neighbourhood cannot be left backwards, or
    // not within the finer shares: the plan finishes forwards.
    if (ran_dry(back) && pocket && !cut) return fail(back.result);
    if (ran_dry(back)) return finish_forward(forward_rest({levels[forward_levels].first, every.end}), cut);
    if (!back.result.solved()) return fail(back.result);
    if (back.domain->at_second_goal(back.result.path.back()))
      result_.path = {{start_pose_, 0}};
    else
      result_.path = std::move(fwd_samples);
    append_reversed(back);
    return finish("solved");
  }

  /// An anytime plan (one leg, from the start or from the goal) lists the solving leg's
  /// solutions, timed from the plan's start, and says what ended their improvement.
  void take_solutions(const leg& l) {
    for (auto s : l.result.solutions) {
      s.time_ms += l.started_ms;
      result_.solutions.push_back(s);
    }
    if (o_.anytime) result_.stopped_by = name_of(l.result.stats.stopped_by);
  }

  /// Appends the samples of a backward leg, driven in forward time: reversed, directions flipped.
  void append_reversed(const leg& back) {
    const auto b = sample_states(*back.domain, back.result.path, o_.sample_step);
    for (std::size_t i = b.size(); i-- > 1;)
      result_.path.emplace_back(b[i - 1].first, -b[i].second);
  }

  /// A search that did not solve ends the plan with its status and the reason it stopped.
  plan_result fail(const search_result<car_state, double>& r) {
    result_.stopped_by = name_of(r.stats.stopped_by);
    return finish(name_of(r.status));
  }

  /// Ends the plan: the shortcut (priced in forward time, by the forward domain's rule), the KPIs
  /// from the samples themselves, as a checker would measure them, and the file's coordinates.
  plan_result finish(std::string st) {
    result_.status = std::move(st);
    if (result_.status == "no_solution" && proven_apart()) result_.proof = "footprint";
    auto& path = result_.path;
    if (o_.shortcut && result_.status == "solved") {
      const hybrid_domain forward(v_, checker_, start_pose_, goal_pose_, o_.sample_step, o_.domain);
      shortcut(forward, path, o_.sample_step);
    }
    int last = 0;
    for (std::size_t i = 1; i < path.size(); ++i) {
      const auto& [p, dir] = path[i];
      const auto& q = path[i - 1].first;
      const double ds = std::hypot(p.x - q.x, p.y - q.y);
      result_.kpis.path_length_m += ds;
      if (dir < 0) result_.kpis.reverse_length_m += ds;
      if (ds > 1e-9) {
        if (last != 0 && dir != last) ++result_.kpis.direction_changes;
        last = dir;
      }
    }
    if (!path.empty()) {
      path.front().second = path.size() > 1 ? path[1].second : 1;
      for (auto& [p, dir] : path)
        p = lot_.to_file(p);
    }
    for (auto& p : result_.expanded)
      p = lot_.to_file(p);
    result_.kpis.time_ms = elapsed_ms();
    return std::move(result_);
  }

  const environment& env_;
  const vehicle& v_;
  const collision_checker& checker_;
  const scenario& lot_;
  const plan_options& o_;
  const pose2d start_pose_, goal_pose_;
  const clock_type::time_point t0_, deadline_;
  const car_state start_, goal_state_;
  domain_options back_opts_;
  plan_result result_;
  std::optional<holonomic_heuristic> h_goal_;
  std::optional<reachability> reach_;
  std::optional<telemetry_recorder<hybrid_domain::key_type>> recorder_;
  leg_hooks hooks_;
};

/// A returned path's cost under the search's own rule (the lattice's: length, reverse length
/// times the reverse factor, a penalty per change of direction), from its KPIs.
double path_cost(const plan_result& r, const domain_options& d) {
  const auto& k = r.kpis;
  return k.path_length_m + (d.reverse_factor - 1.0) * k.reverse_length_m +
         d.switch_penalty * k.direction_changes;
}

/// An anytime plan whose direction is automatic. Algorithm 1's plan comes first: a one-way search
/// reaches a goal in a pocket only after exploring the lot (TPCAP Case 9: 207 ms one way, 20 ms
/// both ways), and the joined path is often the shorter. Its cost is its returned path's, and its
/// bound that cost over the Reeds-Shepp length from start to goal (the anchor's h at the start),
/// a lower bound on any drivable path's cost. Then the one-way anytime search improves on it until
/// the limit, within the expansions left: its solutions are listed once they cost less, each with
/// the smaller of its own bound and its cost over that length, and its path is returned once its
/// last solution costs less. Both searches count in the KPIs. Poses are the lot's local ones.
plan_result plan_anytime(const environment& env, const pose2d& start, const pose2d& goal,
                         const plan_options& o, clock_type::time_point t0) {
  plan_options first_o = o;
  first_o.anytime = false;
  first_o.direction = search_direction::both_ways;
  plan_result first = plan_strategy(env, start, goal, first_o, t0).run();
  if (first.status == "invalid_input" || !first.proof.empty()) return first;
  plan_options rest_o = o;
  rest_o.direction = search_direction::one_way;
  rest_o.max_expansions -= std::min(o.max_expansions, first.kpis.expanded_states); // one budget
  plan_result rest = plan_strategy(env, start, goal, rest_o, t0).run();
  if (first.status != "solved") return rest;
  const double cost = path_cost(first, o.domain);
  const double least = reeds_shepp_shortest(start, goal, env.car().min_turning_radius()).length();
  const auto over_least = [&](double c) { // the bound that the lower bound proves for cost c
    if (c <= least) return 1.0;
    return least > 0 ? c / least : std::numeric_limits<double>::infinity();
  };
  std::vector<solution_record> listed{{.time_ms = first.kpis.time_ms,
                                       .cost = cost,
                                       .bound = over_least(cost),
                                       .expansions = first.kpis.expanded_states}};
  for (solution_record s : rest.solutions)
    if (s.cost < listed.back().cost) {
      s.bound = std::min(s.bound, over_least(s.cost)); // both bound it: bounds never rise
      s.expansions += first.kpis.expanded_states;
      listed.push_back(s);
    }
  const bool improved = listed.size() > 1;
  plan_result out = std::move(improved ? rest : first);
  const plan_result& other = improved ? first : rest;
  out.solutions = std::move(listed);
  out.stopped_by = rest.stopped_by; // what ended the improvement
  out.kpis.time_ms = std::max(first.kpis.time_ms, rest.kpis.time_ms);
  const plan_kpis& k = other.kpis;
  add_counts(out.kpis, k.expanded_states, k.iterations, k.peak_memory_bytes, k.expansions_per_queue);
  out.expanded.insert(out.expanded.end(), other.expanded.begin(), other.expanded.end());
  out.expanded_queues.insert(out.expanded_queues.end(), other.expanded_queues.begin(),
                             other.expanded_queues.end());
  return out;
}

/// One plan from scratch or in a prepared lot, local poses: the strategy, or for an anytime plan
/// in the automatic direction, both ways first and then one way.
plan_result plan_local(const environment& env, const pose2d& start, const pose2d& goal,
                       const plan_options& o, clock_type::time_point t0) {
  if (o.anytime && o.direction == search_direction::automatic) return plan_anytime(env, start, goal, o, t0);
  return plan_strategy(env, start, goal, o, t0).run();
}

} // namespace

bool plans_both_ways(const plan_options& o) {
  return o.direction == search_direction::both_ways ||
         (o.direction == search_direction::automatic && !o.anytime);
}

std::string planner_name(const plan_options& o) {
  return to_string(o.planner) + (plans_both_ways(o) ? "-bidirectional" : "");
}

void check_plan_options(const plan_options& o) {
  if (!(o.domain.min_step <= o.domain.max_step))
    throw input_error("min_step: the shortest primitive (" + std::to_string(o.domain.min_step) +
                      " m) is longer than the longest (max_step " +
                      std::to_string(o.domain.max_step) + " m)");
  if (o.anytime && (o.direction == search_direction::both_ways || o.planner == planner_kind::hybrid_astar))
    throw input_error("anytime: anytime plans are SMHA* or IMHA*, in the automatic direction or one "
                      "way (not bidirectional, not hybrid-astar)");
  if (o.extra_heuristics.empty()) return;
  if (o.planner == planner_kind::hybrid_astar)
    throw input_error("heuristics: Hybrid A* has one queue; extra heuristics need smha or imha");
  if (o.extra_heuristics.size() > plan_options::max_extra_heuristics)
    throw input_error("heuristics: at most " + std::to_string(plan_options::max_extra_heuristics) +
                      " extra heuristics, got " + std::to_string(o.extra_heuristics.size()));
  for (const auto& f : o.extra_heuristics)
    if (!f) throw input_error("heuristics: an extra heuristic is empty");
}

plan_result plan(const environment& env, const pose2d& start, const pose2d& goal,
                 const plan_options& o) {
  check_plan_options(o);
  const auto t0 = clock_type::now();
  const point origin = env.lot().origin;
  const auto local = [&](const pose2d& p) {
    return pose2d{p.x - origin.x, p.y - origin.y, p.theta};
  };
  return plan_local(env, local(start), local(goal), o, t0);
}

plan_result plan(const scenario& s, const vehicle& v, const plan_options& o, const map_options& m) {
  check_plan_options(o);
  const auto t0 = clock_type::now();
  const environment env(s, v, m);
  return plan_local(env, s.start, s.goal, o, t0);
}

} // namespace mhs::parking
