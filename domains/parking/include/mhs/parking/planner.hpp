// The parking planners: Hybrid A* (one queue, max(h_rs, h_2d)), SMHA* and IMHA* (anchor h_rs,
// which is consistent; inadmissible queues h_2d and max(h_rs, h_2d)), each optionally bidirectional
// as in the paper's Algorithm 1. One call does all the work after the case is read: grids, distance
// transform, heuristic tables, search and path sampling; `time_ms` covers all of it. Re-planning in
// one lot builds its environment (environment.hpp) once and plans on it.
#pragma once

#include <atomic>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "mhs/parking/environment.hpp"
#include "mhs/parking/hybrid_domain.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/vehicle.hpp"
#include "mhs/search/result.hpp"
#include "mhs/search/telemetry.hpp"

namespace mhs::parking {

enum class planner_kind { hybrid_astar, smha, imha };
std::string to_string(planner_kind k);

/// One way, both ways (Algorithm 1: forward, backward, joined), or the planner's choice: both
/// ways for a single plan; for an anytime plan, both ways for the first solution and then one
/// way, which only a one-way search improves (docs/parking.md, "The strategy").
enum class search_direction { automatic, one_way, both_ways };

struct plan_options {
  planner_kind planner = planner_kind::smha;
  search_direction direction = search_direction::automatic;
  double w1 = 2.0, w2 = 5.0;  ///< SMHA*/IMHA* weights (cost bound w1 * w2)
  double hybrid_weight = 1.0; ///< Hybrid A*'s weight (w1*w2 for the equal-bound comparison)
  double time_limit_s = 10.0;
  std::uint64_t max_expansions = 2'000'000;
  double max_memory_bytes = 4.0 * (1u << 30); ///< search nodes are counted against this
  domain_options domain{};
  double sample_step = 0.1; ///< output and collision sampling, metres
  double d_fw1 = 8.0;       ///< bidirectional: the forward leg stops within this of the goal
  /// ... and within this of it along the 2D route: a state 8 m from the goal across a wall is
  /// not near it (the backward leg would then drive the whole detour, guided by an anchor that
  /// sees only the 8 m).
  double d_fw1_route = 16.0;
  /// bidirectional: the backward leg tries joins from states within this of the forward end
  /// (infinite by default: every backward state tries, and the first good join ends the leg)
  double d_fw2 = std::numeric_limits<double>::infinity();
  bool record_expansions = false; ///< keep expanded poses and their queues (for pictures)
  /// Record what each queue did (plan_result::telemetry). Off, it costs nothing.
  bool record_telemetry = false;
  /// Shortcut the found path with cheaper collision-free Reeds-Shepp curves (shortcut.hpp).
  bool shortcut = true;
  /// Bidirectional: when the backward leg cannot leave the goal's pocket on the coarse lattice,
  /// it is retried with the fine lattice wherever the room beyond the disks is below this.
  double tight_room = 0.0;
  /// Expansion budget of each retry finer than the coarse lattice (the medium and fine ones)
  std::uint64_t tight_expansions = 200'000;
  /// What tells a pose in a tight pocket: the coarse lattice runs dry within this many
  /// expansions from it. Unidirectional, a goal's probe; bidirectional, a start's probe when
  /// the forward leg is empty, and the test that sends a backward leg whose coarse attempts ran
  /// dry on to the finer lattices at once (a pocket), or tries each level forwards first (a
  /// narrow lane).
  std::uint64_t pocket_probe_expansions = 64;
  /// A search that has made this many expansions without reaching its goal asks whether the
  /// car's footprint can get there at all (footprint_reachability.hpp), as a leg whose coarse
  /// lattice runs dry does; a no ends the plan with no_solution.
  std::uint64_t reachability_after_expansions = 10'000;
  /// Anytime SMHA* or IMHA* (automatic or one way): the search goes on improving its solution
  /// until it converges or the time limit; the plan lists every solution and returns the last,
  /// shortcut. In the automatic direction Algorithm 1's plan is the first solution.
  bool anytime = false;
  /// Set from another thread to stop the plan: it then ends stopped, by "cancelled".
  const std::atomic<bool>* cancel = nullptr;
  /// More inadmissible SMHA*/IMHA* queues (up to max_extra_heuristics), each an estimate of the
  /// cost to go from a pose in the file's coordinates to the goal. The anchor stays, so the
  /// w1 * w2 bound holds whatever they return. They guide the legs that drive toward the goal;
  /// a backward leg (time-reversed, aimed at the start or the forward leg's end) keeps the
  /// built-in queues. Hybrid A* has one queue and takes none.
  std::vector<std::function<double(const pose2d&)>> extra_heuristics{};
  static constexpr std::size_t max_extra_heuristics = 4;
};

struct plan_kpis {
  std::uint64_t expanded_states = 0, iterations = 0;
  double time_ms = 0, path_length_m = 0, reverse_length_m = 0;
  int direction_changes = 0;
  std::vector<std::uint64_t> expansions_per_queue;
  /// The most any one leg's search nodes took (legs run one after another, each within
  /// --max-memory).
  std::size_t peak_memory_bytes = 0;
  /// The plan JSON's `kpis` (and Python's plan.kpis); Json is nlohmann's ordered_json.
  template <class Json> void write(Json& kpis) const {
    kpis = Json{{"expanded_states", expanded_states},
                {"iterations", iterations},
                {"time_ms", time_ms},
                {"path_length_m", path_length_m},
                {"reverse_length_m", reverse_length_m},
                {"direction_changes", direction_changes},
                {"expansions_per_queue", expansions_per_queue},
                {"peak_memory_bytes", peak_memory_bytes}};
  }
};

struct plan_result {
  std::string status;     ///< solved | no_solution | stopped | invalid_input
  std::string error;      ///< for invalid_input
  std::string stopped_by; ///< for stopped: time_limit | expansion_limit | memory_limit
  /// For no_solution, what proves it: "2d_table" (no 2D way for the rear axle), "footprint" (no
  /// motion of the footprint at all, footprint_reachability.hpp); empty when every lattice ran
  /// dry, which proves nothing.
  std::string proof;
  std::vector<std::pair<pose2d, int>> path; ///< file coordinates, with direction into each pose
  plan_kpis kpis;
  std::vector<pose2d> expanded; ///< file coordinates, when record_expansions
  std::vector<std::uint8_t> expanded_queues; ///< the queue that expanded each of `expanded`
  search_telemetry telemetry;                ///< when record_telemetry (search/telemetry.hpp)
  /// Anytime plans: each solution the search found (time from the plan's start, its search cost,
  /// proven bound and expansions), costs non-increasing; the path is the last one's.
  std::vector<solution_record> solutions;
};

/// Throws mhs::input_error when o cannot be planned with: a shortest primitive longer than the
/// longest; more extra heuristics than max_extra_heuristics, or any with Hybrid A*; anytime other
/// than SMHA* or IMHA*, automatic or one way.
void check_plan_options(const plan_options& o);

/// Whether a plan with these options runs both ways alone: o.direction, or the automatic choice
/// for a single plan (an automatic anytime plan runs both ways and then one way).
bool plans_both_ways(const plan_options& o);
/// The planner's name as the JSON, the tables and the pictures give it: "smha",
/// "smha-bidirectional", "hybrid-astar", ...
std::string planner_name(const plan_options& o);

/// Plans case s from scratch: builds its environment (collision map, checker, 2D raster), then
/// plans from s.start to s.goal; time_ms covers both. Throws mhs::input_error when the region is
/// too large for m.max_cells.
plan_result plan(const scenario& s, const vehicle& v, const plan_options& o,
                 const map_options& m = {});

/// Plans from start to goal, in the file's coordinates (those of env.lot()'s file), in a lot
/// prepared once: time_ms covers this plan alone. A pose whose footprint leaves the region, or
/// overlaps an obstacle, is invalid_input.
plan_result plan(const environment& env, const pose2d& start, const pose2d& goal,
                 const plan_options& o);

} // namespace mhs::parking
