// Front-to-end bidirectional best-first search with a pluggable connector.
// A forward search from the start (heuristic toward the goal) and a backward search from the goal
// (on the backward problem, heuristic toward the start) take turns, the smaller open list first.
// Whenever a search reaches a state, the connector names keys of the other search near it and
// tries to join the two states; mu is the best joined cost. The search stops when
// mu <= max(min key forward, min key backward). With consistent heuristics, weight 1 and an exact
// connector (one that joins equal keys at cost 0) the result is optimal; with weight w it is at
// most w times optimal. Connectors that bridge a gap (a Reeds-Shepp curve, say) return the states
// between the two ends.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "mhs/search/concepts.hpp"
#include "mhs/search/detail_relax.hpp"
#include "mhs/search/node_table.hpp"
#include "mhs/search/open_list.hpp"
#include "mhs/search/result.hpp"

namespace mhs {

/// What a connector returns for a successful join of a forward state to a backward state.
template <class State, class Cost> struct join_result {
  Cost cost{};
  std::vector<State> bridge; ///< states strictly between the two ends, forward order
};

/// A connector for problem P: `for_each_near(s, f)` calls f(key) for keys of the other search
/// worth trying, and `join(forward_state, backward_state)` returns an optional join_result.
template <class C, class P>
concept connector_for = search_problem<P> &&
    requires(const C& c, const typename P::state_type& s, void (*f)(const typename P::key_type&)) {
  c.for_each_near(s, f);
  {
    c.join(s, s)
    } -> std::convertible_to<
        std::optional<join_result<typename P::state_type, typename P::cost_type>>>;
};

/// The exact connector: two searches meet when they reach the same key.
template <class P> struct same_key_connector {
  const P* problem;
  template <class F> void for_each_near(const typename P::state_type& s, F&& f) const {
    f(problem->key(s));
  }
  std::optional<join_result<typename P::state_type, typename P::cost_type>>
  join(const typename P::state_type&, const typename P::state_type&) const {
    return join_result<typename P::state_type, typename P::cost_type>{};
  }
};

struct bidirectional_options {
  double weight = 1.0;
  stop_condition stop{};
};

/// Bidirectional search. `backward` must generate predecessors of the forward problem (for an
/// undirected problem, pass the same object twice). stats.expansions_per_queue = {forward,
/// backward}.
template <class P, class B, class HF, class HB, class Connector, class Visitor = null_visitor>
search_result<typename P::state_type, typename P::cost_type>
bidirectional_search(const P& forward, const B& backward, const typename P::state_type& start,
                     const typename P::state_type& goal, const HF& h_forward, const HB& h_backward,
                     const Connector& connector, const bidirectional_options& options = {},
                     Visitor&& visitor = {}) {
  MHS_CHECK_PROBLEM(P);
  MHS_CHECK_PROBLEM(B);
  MHS_CHECK_HEURISTIC(HF, P);
  MHS_CHECK_HEURISTIC(HB, B);
  static_assert(std::same_as<typename P::state_type, typename B::state_type> &&
                    std::same_as<typename P::key_type, typename B::key_type>,
                "mhs: the forward and backward problems must share state and key types");
  static_assert(connector_for<Connector, P>,
                "mhs: the connector needs for_each_near(state, f(key)) and "
                "join(state, state) -> optional<join_result>");
  using state = typename P::state_type;
  using cost = typename P::cost_type;

  search_result<state, cost> result;
  result.stats.expansions_per_queue.assign(2, 0);
  stop_watch watch(options.stop);
  node_table<P, 1> fwd_table(forward);
  node_table<B, 1> bwd_table(backward);
  open_list<> fwd_open, bwd_open;
  const double w = options.weight;

  double mu = std::numeric_limits<double>::infinity();
  node_index meet_fwd = no_node, meet_bwd = no_node;
  join_result<state, cost> meet_join;

  // Tries to join node i of one side with the other side's nodes that the connector proposes.
  const auto try_join = [&](bool from_forward, node_index i) {
    const state& s = from_forward ? fwd_table[i].state : bwd_table[i].state;
    const cost g = from_forward ? fwd_table[i].g : bwd_table[i].g;
    connector.for_each_near(s, [&](const typename P::key_type& k) {
      const node_index j = from_forward ? bwd_table.find(k) : fwd_table.find(k);
      if (j == no_node) return;
      const state& t = from_forward ? bwd_table[j].state : fwd_table[j].state;
      const cost gt = from_forward ? bwd_table[j].g : fwd_table[j].g;
      if (static_cast<double>(g) + static_cast<double>(gt) >= mu) return;
      auto joined = from_forward ? connector.join(s, t) : connector.join(t, s);
      if (!joined) return;
      const double total = static_cast<double>(g + gt + joined->cost);
      if (total >= mu) return;
      mu = total;
      meet_fwd = from_forward ? i : j;
      meet_bwd = from_forward ? j : i;
      meet_join = std::move(*joined);
      detail::notify_goal(visitor, from_forward ? s : t, static_cast<cost>(total));
    });
  };

  // One expansion on one side (its open list is not empty).
  const auto step = [&](auto& problem, auto& table, auto& open, const auto& h, bool is_forward) {
    const auto eval_h = [&](const state& s, auto& hv) { hv[0] = static_cast<cost>(h(s)); };
    const node_index cur = open.pop();
    ++result.stats.iterations;
    // Plain variables, not a structured binding: the successor lambda captures them.
    const auto expanded =
        detail::begin_expansion(table, cur, result.stats, is_forward ? 0 : 1, visitor);
    const auto& s = expanded.first;
    const auto g = expanded.second;
    problem.successors(s, [&](const state& next, cost c) {
      const auto r = detail::offer_successor<false>(problem, table, cur, g, next, c, result.stats,
                                                    visitor, eval_h);
      if (!r.improved) return;
      const auto& n = table[r.node];
      open.push_or_update(r.node, static_cast<double>(n.g) + w * static_cast<double>(n.h[0]),
                          static_cast<double>(n.g));
      try_join(is_forward, r.node);
    });
  };

  const auto seed = [&](auto& problem, auto& table, auto& open, const auto& h, const state& s) {
    const auto eval_h = [&](const state& x, auto& hv) { hv[0] = static_cast<cost>(h(x)); };
    const auto r = detail::relax<false>(table, problem.key(s), s, cost{}, no_node, eval_h);
    open.push_or_update(r.node, w * static_cast<double>(table[r.node].h[0]), 0.0);
    return r.node;
  };
  seed(forward, fwd_table, fwd_open, h_forward, start);
  const node_index b0 = seed(backward, bwd_table, bwd_open, h_backward, goal);
  try_join(false, b0);

  for (;;) {
    if (mu <= std::max(fwd_open.min_key(), bwd_open.min_key())) {
      result.status = status::solved;
      break;
    }
    if (fwd_open.empty() || bwd_open.empty()) {
      result.status =
          mu < std::numeric_limits<double>::infinity() ? status::solved : status::no_solution;
      break;
    }
    if (should_stop(watch, result.stats, fwd_table.size() + bwd_table.size(),
                    fwd_table.size() * decltype(fwd_table)::bytes_per_node +
                        bwd_table.size() * decltype(bwd_table)::bytes_per_node)) {
      result.status = status::stopped;
      break;
    }
    if (fwd_open.size() <= bwd_open.size())
      step(forward, fwd_table, fwd_open, h_forward, true);
    else
      step(backward, bwd_table, bwd_open, h_backward, false);
  }

  if (result.status == status::solved) {
    result.path = path_to(fwd_table, meet_fwd);
    result.path.insert(result.path.end(), meet_join.bridge.begin(), meet_join.bridge.end());
    std::vector<state> back = path_to(bwd_table, meet_bwd);
    // With an exact join the meeting state is on both halves: keep it once.
    if (meet_join.bridge.empty() && !back.empty() && !result.path.empty() &&
        forward.key(back.back()) == forward.key(result.path.back()))
      back.pop_back();
    result.path.insert(result.path.end(), back.rbegin(), back.rend());
    result.cost = static_cast<cost>(fwd_table[meet_fwd].g + bwd_table[meet_bwd].g + meet_join.cost);
  }
  result.stats.nodes = fwd_table.size() + bwd_table.size();
  result.stats.peak_memory_bytes = fwd_table.size() * decltype(fwd_table)::bytes_per_node +
                                   bwd_table.size() * decltype(bwd_table)::bytes_per_node;
  result.stats.time_ms = watch.elapsed_ms();
  return result;
}

} // namespace mhs
