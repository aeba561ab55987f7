// What a search returns and how it is told to stop: status, path, cost, statistics,
// the stop condition (time, expansions, node memory, cancel) and the visitor protocol.
// Stopping is never an exception: an engine checks the condition and returns status::stopped.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace mhs {

enum class status { solved, no_solution, stopped };

constexpr std::string_view to_string(status s) {
  switch (s) {
  case status::solved: return "solved";
  case status::no_solution: return "no_solution";
  case status::stopped: return "stopped";
  }
  return "unknown";
}

/// Why a stopped search stopped.
enum class stop_reason { none, time_limit, expansion_limit, node_limit, cancelled };

constexpr std::string_view to_string(stop_reason r) {
  switch (r) {
  case stop_reason::time_limit: return "time_limit";
  case stop_reason::expansion_limit: return "expansion_limit";
  case stop_reason::node_limit: return "memory_limit";
  case stop_reason::cancelled: return "cancelled";
  case stop_reason::none: return "";
  }
  return "";
}

struct search_stats {
  std::uint64_t expansions = 0; ///< states expanded (a state expanded twice counts twice)
  std::uint64_t generated = 0;  ///< successors produced by the problem
  std::uint64_t iterations = 0; ///< main-loop rounds: queue pops, including discarded ones
  std::vector<std::uint64_t> expansions_per_queue; ///< anchor first, then each inadmissible queue
  std::size_t nodes = 0;                           ///< search nodes allocated
  /// nodes times what one costs across the engine (its table's bytes_per_node): the memory that
  /// the node budget (planner_options::max_memory_gib) bounds. Tables never shrink during a
  /// search, so this is its peak.
  std::size_t peak_memory_bytes = 0;
  double time_ms = 0.0;
  stop_reason stopped_by = stop_reason::none;
};

/// One stop condition for every engine. It is checked every `check_every` expansions for the
/// clock and on every expansion for the counters.
struct stop_condition {
  std::optional<std::chrono::duration<double>> time_limit{};
  /// Where time_limit counts from: a planner's own start, so that its set-up before the search
  /// counts too. Unset, it counts from the search's start.
  std::optional<std::chrono::steady_clock::time_point> since{};
  std::uint64_t max_expansions = std::numeric_limits<std::uint64_t>::max();
  std::size_t max_nodes = std::numeric_limits<std::size_t>::max();
  /// The budget for search nodes, counted at their engine's full cost each (bytes_per_node of
  /// the engine's table: the node, its key and hash slots, its open-list entries).
  std::size_t max_memory_bytes = std::numeric_limits<std::size_t>::max();
  const std::atomic<bool>* cancel = nullptr;
  std::uint32_t check_every = 64;
};

/// A stop condition whose time limit counts from t0 (a planner's start), unless it already
/// counts from an earlier point.
inline stop_condition counted_from(stop_condition c, std::chrono::steady_clock::time_point t0) {
  if (!c.since) c.since = t0;
  return c;
}

/// Tracks elapsed time and evaluates a stop_condition.
class stop_watch {
public:
  using clock = std::chrono::steady_clock;
  explicit stop_watch(const stop_condition& c) : cond_(&c), begin_(clock::now()) {
    if (c.time_limit)
      deadline_ = c.since.value_or(begin_) + std::chrono::duration_cast<clock::duration>(*c.time_limit);
  }

  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(clock::now() - begin_).count();
  }

  /// Returns the reason to stop now, or stop_reason::none, for a search that holds `nodes`
  /// nodes taking `memory_bytes` in all. It runs once per expansion, so its counting part is
  /// forced inline (link-time optimisation otherwise decides differently from build to build)
  /// and the clock, read every check_every calls, is not.
  [[gnu::always_inline]] stop_reason check(std::uint64_t expansions, std::size_t nodes,
                                           std::size_t memory_bytes) {
    if (expansions >= cond_->max_expansions) return stop_reason::expansion_limit;
    if (nodes >= cond_->max_nodes || memory_bytes >= cond_->max_memory_bytes)
      return stop_reason::node_limit;
    if (++tick_ < cond_->check_every) return stop_reason::none;
    return check_clock();
  }

private:
  [[gnu::noinline]] stop_reason check_clock() {
    tick_ = 0;
    if (cond_->cancel && cond_->cancel->load(std::memory_order_relaxed))
      return stop_reason::cancelled;
    if (deadline_ && clock::now() >= *deadline_)
      return stop_reason::time_limit;
    return stop_reason::none;
  }

  const stop_condition* cond_;
  clock::time_point begin_;
  std::optional<clock::time_point> deadline_;
  std::uint32_t tick_ = 0;
};

/// Checks the stop condition; on a stop, records the reason in `stats` and returns true.
[[gnu::always_inline]] inline bool should_stop(stop_watch& watch, search_stats& stats,
                                               std::size_t nodes, std::size_t memory_bytes) {
  const stop_reason why = watch.check(stats.expansions, nodes, memory_bytes);
  if (why == stop_reason::none) return false;
  stats.stopped_by = why;
  return true;
}

/// One solution of an anytime search: when it came, its cost, and the bound proven for it
/// (cost <= bound * optimal).
struct solution_record {
  double time_ms = 0;
  double cost = 0;
  double bound = 1;
  std::uint64_t expansions = 0;
};

template <class State, class Cost> struct search_result {
  mhs::status status = mhs::status::no_solution;
  std::vector<State> path; ///< start first, goal last; empty unless solved
  Cost cost{};             ///< sum of edge costs along path
  search_stats stats;
  /// Anytime engines: every solution found, costs non-increasing; the path is the last one's.
  /// When a limit ends the improvement the status stays solved and stats.stopped_by says which.
  std::vector<solution_record> solutions;

  bool solved() const { return status == mhs::status::solved; }
};

/// Visitor protocol. Every member is optional and detected at compile time:
///   on_generate(const state&, cost g)          a successor was produced (before any pruning)
///   on_expand(const state&, cost g, queue)     a state is about to be expanded by queue q
///   on_expand(const state&, cost g, queue, h)  the same, with the state's cached heuristic
///                                              values (std::span<const cost>: the anchor's
///                                              first, then each queue's); telemetry
///   on_goal(const state&, cost g)              a goal state was found with a new best g
/// For one expansion the order is on_expand, then on_generate for each successor, then on_goal
/// if one of them is the best goal so far.
struct null_visitor {};

namespace detail {
template <class V, class S, class C> void notify_generate(V& v, const S& s, C g) {
  if constexpr (requires { v.on_generate(s, g); }) v.on_generate(s, g);
}
template <class V, class S, class C, class H>
void notify_expand(V& v, const S& s, C g, std::size_t queue, const H& h) {
  if constexpr (requires { v.on_expand(s, g, queue, std::span<const C>(h)); })
    v.on_expand(s, g, queue, std::span<const C>(h));
  else if constexpr (requires { v.on_expand(s, g, queue); })
    v.on_expand(s, g, queue);
}
template <class V, class S, class C> void notify_goal(V& v, const S& s, C g) {
  if constexpr (requires { v.on_goal(s, g); }) v.on_goal(s, g);
}
} // namespace detail

} // namespace mhs
