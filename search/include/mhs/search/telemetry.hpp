// Which heuristic did the work: per-queue telemetry of a search, for every domain. An engine's
// visitor passes each expansion (the state's key, the queue, the state's cached heuristic values)
// to a telemetry_recorder, which keeps
// - every `sample_every` expansions, and where each search ends: the time since the plan began,
//   the expansions per queue so far over all searches of the plan, and the heuristic values of
//   the state expanded last (one per queue; a bidirectional search's states carry only their own
//   side's);
// - for each search that found a path, the queue that expanded each state on it.
// Queues are numbered as the engines number them in search_stats::expansions_per_queue: the
// anchor first (a bidirectional search: forward 0, backward 1). The recorder is only reached
// through a visitor that holds it, so a search without telemetry pays nothing.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace mhs {

struct search_telemetry {
  std::vector<std::string> queues; ///< each queue's heuristic, by name
  struct sample {
    double time_ms = 0;
    std::vector<std::uint64_t> expansions; ///< per queue, over the plan so far
    std::vector<double> h;                 ///< the heuristic values of the last state expanded
  };
  static constexpr std::uint64_t sample_every = 64;
  std::vector<sample> expansions_over_time;
  /// For each search that found a path, in the order they ran: the queue that expanded each state
  /// on it, start first; -1 for a state reached but not expanded (the path's last state).
  std::vector<std::vector<int>> path_queues;
};

/// Fills a search_telemetry from one search or several run one after another (a plan's legs).
template <class Key, class Hash = std::hash<Key>> class telemetry_recorder {
public:
  using clock = std::chrono::steady_clock;

  /// `t0`: when the plan began, the samples' clock.
  telemetry_recorder(search_telemetry& out, clock::time_point t0) : out_(&out), t0_(t0) {}

  /// One expansion of the state with key k by `queue`, whose heuristic values are h.
  template <class Cost> void expanded(const Key& k, std::size_t queue, std::span<const Cost> h) {
    if (per_queue_.size() <= queue) per_queue_.resize(queue + 1, 0);
    ++per_queue_[queue];
    expanded_by_[k] = static_cast<int>(queue);
    last_h_.assign(h.begin(), h.end());
    if (++count_ % search_telemetry::sample_every == 0) sample();
  }

  /// At a search's end: its last sample and, when it found one, the queues along its path (the
  /// keys of its states, start first). The next search starts with no states expanded, and the
  /// counts per queue go on.
  void finish(const std::vector<Key>& path_keys) {
    if (count_ == 0) return;
    sample();
    if (!path_keys.empty()) {
      auto& queues = out_->path_queues.emplace_back();
      for (const Key& k : path_keys) {
        const auto it = expanded_by_.find(k);
        queues.push_back(it == expanded_by_.end() ? -1 : it->second);
      }
    }
    expanded_by_.clear();
    count_ = 0;
  }

private:
  void sample() {
    out_->expansions_over_time.push_back(
        {std::chrono::duration<double, std::milli>(clock::now() - t0_).count(), per_queue_,
         last_h_});
  }

  search_telemetry* out_;
  clock::time_point t0_;
  std::uint64_t count_ = 0;                 ///< expansions of the current search
  std::vector<std::uint64_t> per_queue_;    ///< over every search so far
  std::unordered_map<Key, int, Hash> expanded_by_; ///< the last queue that expanded each state
  std::vector<double> last_h_;
};

/// A visitor that passes every expansion to a recorder (none: it does nothing), for problems
/// whose states are their own keys.
template <class Recorder> struct telemetry_visitor {
  Recorder* recorder = nullptr;
  template <class State, class G, class Cost>
  void on_expand(const State& s, G, std::size_t queue, std::span<const Cost> h) const {
    if (recorder) recorder->expanded(s, queue, h);
  }
};

} // namespace mhs
