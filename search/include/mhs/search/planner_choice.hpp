// A planner chosen by name at run time (a command-line flag, a Python argument): A*, weighted A*
// (weight w1*w2, SMHA*'s bound), SMHA*, IMHA* or bidirectional A*, with its weights and limits,
// dispatched to the engine templates. The commands and the Python package share it, so both
// offer the same planners with the same meaning.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <tuple>

#include "mhs/search/arastar.hpp"
#include "mhs/search/astar.hpp"
#include "mhs/search/mha_star.hpp"
#include "mhs/search/node_table.hpp"
#include "mhs/search/queue_schedule.hpp"
#include "mhs/search/result.hpp"

namespace mhs {

enum class planner { astar, wastar, smha, imha, bidirectional, arastar };

inline constexpr std::pair<std::string_view, planner> planner_names[] = {
    {"astar", planner::astar},
    {"wastar", planner::wastar},
    {"smha", planner::smha},
    {"imha", planner::imha},
    {"bidirectional", planner::bidirectional},
    {"arastar", planner::arastar}};

constexpr std::string_view planner_name(planner p) {
  for (const auto& [name, which] : planner_names)
    if (which == p) return name;
  return "";
}

constexpr std::optional<planner> parse_planner(std::string_view name) {
  for (const auto& [n, which] : planner_names)
    if (n == name) return which;
  return std::nullopt;
}

/// A planner and its weights and limits.
struct planner_options {
  planner which = planner::astar;
  double w1 = 1.0;
  double w2 = 1.0;
  double time_limit_s = 10.0; ///< per problem; 0 = none
  std::uint64_t max_expansions = std::numeric_limits<std::uint64_t>::max();
  double max_memory_gib = 4.0;               ///< search nodes are counted against this
  const std::atomic<bool>* cancel = nullptr; ///< set from another thread to stop the search
  /// Anytime: wastar becomes ARA* from w1 * w2, smha and imha anytime SMHA* and IMHA*; each
  /// solution is recorded.
  bool anytime = false;
  queue_schedule schedule = queue_schedule::round_robin; ///< SMHA*/IMHA*'s choice of queue
};

/// The stop condition for one problem.
inline stop_condition stop_for(const planner_options& o) {
  stop_condition stop;
  if (o.time_limit_s > 0) stop.time_limit = std::chrono::duration<double>(o.time_limit_s);
  stop.max_expansions = o.max_expansions;
  stop.max_memory_bytes = static_cast<std::size_t>(o.max_memory_gib * (1u << 30));
  stop.cancel = o.cancel;
  return stop;
}

/// Whether a planner choice runs an anytime engine (ARA*, anytime SMHA* or anytime IMHA*).
inline bool runs_anytime(const planner_options& o) {
  return o.which == planner::arastar ||
         (o.anytime && (o.which == planner::wastar || o.which == planner::smha ||
                        o.which == planner::imha));
}

/// Runs A*, WA* (weight w1*w2), ARA* (from w1*w2), SMHA* or IMHA* on one problem (bidirectional
/// search needs a backward problem, so its callers dispatch it themselves). With no inadmissible
/// heuristics, SMHA* and IMHA* fall back to A* with weight w1*w2 (ARA* when anytime).
template <class P, class Goal, class Anchor, class... Inad>
auto run_planner(const planner_options& o, const P& problem, const typename P::state_type& start,
                 const Goal& goal, const Anchor& anchor, const std::tuple<Inad...>& inadmissible) {
  if constexpr (sizeof...(Inad) > 0) {
    const mha_options mo{.w1 = o.w1,
                         .w2 = o.w2,
                         .stop = stop_for(o),
                         .anytime = runs_anytime(o),
                         .schedule = o.schedule};
    if (o.which == planner::smha) return smha_star(problem, start, goal, anchor, inadmissible, mo);
    if (o.which == planner::imha) return imha_star(problem, start, goal, anchor, inadmissible, mo);
  }
  const double weight = o.which == planner::astar ? 1.0 : o.w1 * o.w2;
  if (runs_anytime(o))
    return arastar(problem, start, goal, anchor, {.initial_weight = weight, .stop = stop_for(o)});
  return astar(problem, start, goal, anchor, {.weight = weight, .stop = stop_for(o)});
}

/// The suboptimality bound a planner guarantees with these weights (an anytime engine's first
/// solution; each later one carries its own, in search_result::solutions).
inline double bound_of(const planner_options& o) {
  return o.which == planner::astar ? 1.0 : o.which == planner::bidirectional ? o.w1 : o.w1 * o.w2;
}

/// The bound proven for the solution a search returned.
template <class R> double bound_of(const planner_options& o, const R& result) {
  return result.solutions.empty() ? bound_of(o) : result.solutions.back().bound;
}

} // namespace mhs
