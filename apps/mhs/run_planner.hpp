// Dispatches a planner name to an engine call, so every subcommand offers the same planners.
#pragma once

#include <chrono>
#include <tuple>

#include "commands.hpp"
#include "mhs/search/astar.hpp"
#include "mhs/search/mha_star.hpp"
#include "mhs/search/node_table.hpp"
#include "mhs/search/result.hpp"

namespace mhs::app {

/// The stop condition for one problem; the memory budget becomes a node count.
inline stop_condition stop_for(const planner_options& o, std::size_t bytes_per_node) {
  stop_condition stop;
  if (o.time_limit_s > 0) stop.time_limit = std::chrono::duration<double>(o.time_limit_s);
  stop.max_expansions = o.max_expansions;
  stop.max_nodes =
      static_cast<std::size_t>(o.max_memory_gib * (1u << 30) / static_cast<double>(bytes_per_node));
  return stop;
}

/// Runs A*, WA* (weight w1*w2), SMHA* or IMHA* on one problem.
template <class P, class Goal, class Anchor, class... Inad>
auto run_planner(const planner_options& o, const P& problem, const typename P::state_type& start,
                 const Goal& goal, const Anchor& anchor, const std::tuple<Inad...>& inadmissible) {
  // The keyed table's figure: it is the larger of the two forms, and the one SMHA* always uses.
  const std::size_t node_bytes = keyed_node_table<P, 1 + sizeof...(Inad)>::bytes_per_node;
  if constexpr (sizeof...(Inad) > 0) {
    if (o.which == planner::smha)
      return smha_star(problem, start, goal, anchor, inadmissible,
                       {.w1 = o.w1, .w2 = o.w2, .stop = stop_for(o, node_bytes)});
    if (o.which == planner::imha)
      return imha_star(problem, start, goal, anchor, inadmissible,
                       {.w1 = o.w1, .w2 = o.w2, .stop = stop_for(o, node_bytes)});
  }
  const double weight = o.which == planner::astar ? 1.0 : o.w1 * o.w2;
  return astar(problem, start, goal, anchor, {.weight = weight, .stop = stop_for(o, node_bytes)});
}

/// The suboptimality bound a planner guarantees with these weights.
inline double bound_of(const planner_options& o) {
  return o.which == planner::astar ? 1.0 : o.which == planner::bidirectional ? o.w1 : o.w1 * o.w2;
}

} // namespace mhs::app
