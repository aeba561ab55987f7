// Internal: the steps every engine shares: relaxation, the start of an expansion, and filling
// in a finished result.
// A node that has been expanded is never changed again, so every node's g is exactly its parent's
// g plus the edge cost, and a path's cost is the g of its last node. When such a node is reached
// more cheaply, a fresh node takes over its key (inheriting its flags); an unexpanded node is
// improved in place. For problems whose state differs from its key (hybrid states), the new state
// replaces the old one and the heuristics are evaluated again.
#pragma once

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <type_traits>

#include "mhs/search/deferred_heuristics.hpp"
#include "mhs/search/node_table.hpp"
#include "mhs/search/result.hpp"

namespace mhs::detail {

inline constexpr std::uint8_t flag_expanded = 1u << 0;

struct relax_outcome {
  node_index node = no_node;
  bool improved = false;
  bool created = false; ///< first time this key is seen
};

/// Evaluates s's heuristics into node n. An evaluator that defers some of them
/// (deferred_heuristics.hpp) returns whether it did, as the node's flag_deferred_h.
template <class EvalH, class State, class Node>
[[gnu::always_inline]] inline void evaluate(const EvalH& eval_h, const State& s, Node& n) {
  if constexpr (std::is_void_v<decltype(eval_h(s, n.h))>)
    eval_h(s, n.h);
  else
    n.flags = static_cast<std::uint8_t>((n.flags & ~flag_deferred_h) | eval_h(s, n.h));
}

/// A deferred node at the top of queue q, asked again (heuristic_set::again) for a bound on h_q
/// of at least `enough`; each value kept at the higher of its old and new bounds.
template <class EvalH, class Node>
void estimate_again(const EvalH& eval_h, Node& n, std::size_t q, double enough) {
  const auto before = n.h;
  n.flags = static_cast<std::uint8_t>((n.flags & ~flag_deferred_h) | eval_h.again(n.state, n.h, q, enough));
  for (std::size_t k = 0; k < before.size(); ++k)
    n.h[k] = std::max(n.h[k], before[k]);
}

/// Evaluates a deferred node's heuristics exactly.
template <class EvalH, class Node> void evaluate_exactly(const EvalH& eval_h, Node& n) {
  eval_h.exact(n.state, n.h);
  n.flags &= static_cast<std::uint8_t>(~flag_deferred_h);
}

/// Offers (state s, cost g via parent) to the table; `eval_h(state, h_array&)` fills heuristics.
/// With Reopen false, an expanded node is left alone whatever g is offered. `valid`, when given,
/// is the domain's deferred test of the edge (see concepts.hpp): it runs only once the offer
/// would change the table, and a false leaves the table as it was.
/// It and offer_successor run once per successor and are forced inline: in the bench and the CLI
/// g++ otherwise keeps them out of line (a quarter of the grid A* profile, call overhead included).
template <bool Reopen, class Table, class EvalH, class... Valid>
[[gnu::always_inline]] inline relax_outcome
relax(Table& table, const typename Table::key_type& k, const typename Table::state_type& s,
      typename Table::cost_type g, node_index parent, const EvalH& eval_h, const Valid&... valid) {
  static_assert(!Reopen || Table::reassigns_keys,
                "mhs: reopening needs node storage that can give a key to a fresh node");
  static_assert(sizeof...(Valid) <= 1, "mhs: one deferred edge test at most");
  using node = typename Table::node;
  const node_index existing = table.find(k);
  if (existing == no_node) {
    if (!(valid() && ...)) return {no_node, false, false};
    node n{s, g, {}, parent, 0};
    evaluate(eval_h, s, n);
    return {table.add(k, std::move(n)), true, true};
  }
  node& old = table[existing];
  const bool expanded = old.flags & flag_expanded;
  if (!(g < old.g) || (!Reopen && expanded) || !(valid() && ...)) return {existing, false, false};
  constexpr bool same_state = std::same_as<typename Table::state_type, typename Table::key_type>;
  if constexpr (Reopen) {
    if (expanded) {
      node n{s, g, old.h, parent, old.flags};
      n.flags &= static_cast<std::uint8_t>(~flag_expanded);
      if constexpr (!same_state) evaluate(eval_h, s, n);
      return {table.replace(k, std::move(n)), true, false};
    }
  }
  old.g = g;
  old.parent = parent;
  if constexpr (!same_state) {
    old.state = s;
    evaluate(eval_h, s, old);
  }
  return {existing, true, false};
}

/// Counts and reports a successor `next` reached from `parent` (at g_parent) by an edge of cost c,
/// then relaxes it.
template <bool Reopen, class P, class Table, class Stats, class Visitor, class EvalH, class... Valid>
[[gnu::always_inline]] inline relax_outcome
offer_successor(const P& problem, Table& table, node_index parent, typename P::cost_type g_parent,
                const typename P::state_type& next, typename P::cost_type c, Stats& stats,
                Visitor& visitor, const EvalH& eval_h, const Valid&... valid) {
  ++stats.generated;
  const auto g = static_cast<typename P::cost_type>(g_parent + c);
  notify_generate(visitor, next, g);
  return relax<Reopen>(table, problem.key(next), next, g, parent, eval_h, valid...);
}

/// Marks node `cur` expanded by `queue`, counts it and tells the visitor. The state and g are
/// returned by value: expanding may grow the table and move its nodes.
template <class Table, class Stats, class Visitor>
auto begin_expansion(Table& table, node_index cur, Stats& stats, std::size_t queue,
                     Visitor& visitor) {
  table[cur].flags |= flag_expanded;
  ++stats.expansions;
  ++stats.expansions_per_queue[queue];
  notify_expand(visitor, table[cur].state, table[cur].g, queue, table[cur].h);
  return std::pair{table[cur].state, table[cur].g};
}

/// Fills in the path and cost (when solved), node count and time of a finished search.
template <class Result, class Table>
void finish(Result& result, const Table& table, node_index goal, std::size_t nodes,
            const stop_watch& watch) {
  if (result.status == status::solved) {
    result.path = path_to(table, goal);
    result.cost = table[goal].g;
  }
  result.stats.nodes = nodes;
  result.stats.peak_memory_bytes = nodes * Table::bytes_per_node;
  result.stats.time_ms = watch.elapsed_ms();
}

} // namespace mhs::detail
