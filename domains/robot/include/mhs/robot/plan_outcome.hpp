// What every robot plan reports, whatever the robot: the status (as the CLI prints it), why a
// search stopped, the cost and its bound, and the search's counters. A domain's plan result
// extends it with its own path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mhs/search/result.hpp"
#include "mhs/search/telemetry.hpp"

namespace mhs::robot {

struct plan_outcome {
  std::string status = "no_solution"; ///< solved | no_solution | stopped | invalid_input
  std::string stopped_by, error;
  std::string proof; ///< what proves a no_solution without a search (empty otherwise)
  double cost = 0.0;
  double bound = 1.0; ///< the planner's suboptimality bound
  std::uint64_t expanded_states = 0, generated = 0;
  std::vector<std::uint64_t> expansions_per_queue;
  std::size_t nodes = 0;
  std::size_t peak_memory_bytes = 0; ///< of the search nodes (search_stats)
  double time_ms = 0.0;              ///< all work after the files are read
  /// Anytime searches: every solution, costs non-increasing; `bound` is then the last one's.
  std::vector<solution_record> solutions;
  search_telemetry telemetry; ///< when the request asked for it

  /// Copies a finished search's status, reason and counters (and its cost, when solved).
  template <class State, class Cost> void take_search(const search_result<State, Cost>& r) {
    status = std::string(to_string(r.status));
    stopped_by = std::string(to_string(r.stats.stopped_by));
    expanded_states = r.stats.expansions;
    generated = r.stats.generated;
    expansions_per_queue = r.stats.expansions_per_queue;
    nodes = r.stats.nodes;
    peak_memory_bytes = r.stats.peak_memory_bytes;
    if (r.solved()) cost = static_cast<double>(r.cost);
    solutions = r.solutions;
    if (!solutions.empty()) bound = solutions.back().bound;
  }
  /// Marks the plan unsolvable, proved by `why` before any search.
  void proved_unsolvable(std::string why) {
    status = "no_solution";
    proof = std::move(why);
  }
  /// The search's KPIs into a JSON object (nlohmann's, a parameter as in report_header.hpp).
  template <class Json> void write_kpis(Json& kpis) const {
    kpis["expanded_states"] = expanded_states;
    kpis["generated_states"] = generated;
    kpis["time_ms"] = time_ms;
    kpis["expansions_per_queue"] = expansions_per_queue;
    kpis["nodes"] = nodes;
    kpis["peak_memory_bytes"] = peak_memory_bytes;
  }
  /// Marks the plan invalid input, with a one-line message.
  void invalid(std::string message) {
    status = "invalid_input";
    error = std::move(message);
  }
};

} // namespace mhs::robot
