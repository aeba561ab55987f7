// Multi-Heuristic A* (Aine, Swaminathan, Narayanan, Hwang, Likhachev; IJRR 2016):
// SMHA* (shared g, each state expanded at most once by the anchor and once by an inadmissible
// queue) and IMHA* (an independent g, parent and CLOSED per search). One consistent anchor
// heuristic plus n >= 1 arbitrary heuristics, queues visited round robin, key g + w1*h_i, and an
// inadmissible queue i is used only while its min key <= w2 * the anchor's min key.
// Termination (the paper's): stop when the best goal's g <= the min key of the queue about to
// be expanded. Both return cost <= w1*w2*optimal (w1, w2 >= 1). See docs/algorithms/smha_star.md.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <tuple>
#include <utility>

#include "mhs/search/concepts.hpp"
#include "mhs/search/detail_relax.hpp"
#include "mhs/search/node_table.hpp"
#include "mhs/search/open_list.hpp"
#include "mhs/search/result.hpp"

namespace mhs {

struct mha_options {
  double w1 = 1.0; ///< inflation of every heuristic in its queue's key
  double w2 = 1.0; ///< an inadmissible queue runs while its min key <= w2 * anchor min key
  stop_condition stop{};
};

namespace detail {

inline constexpr std::uint8_t flag_closed_anchor = 1u << 1;
inline constexpr std::uint8_t flag_closed_inad = 1u << 2;

/// Evaluates the anchor into h[0] and inadmissible heuristic i into h[i + 1].
template <class Cost, class Anchor, class Tuple, std::size_t... I>
auto make_eval(const Anchor& anchor, const Tuple& inad, std::index_sequence<I...>) {
  return [&anchor, &inad](const auto& s, auto& hv) {
    hv[0] = static_cast<Cost>(anchor(s));
    ((hv[I + 1] = static_cast<Cost>(std::get<I>(inad)(s))), ...);
  };
}

/// The readable compile-time checks both MHA* entry points start with.
template <class P, class Goal, class Anchor, class... Inadmissible>
constexpr void check_mha_arguments() {
  MHS_CHECK_PROBLEM(P);
  MHS_CHECK_HEURISTIC(Anchor, P);
  static_assert((heuristic_for<Inadmissible, P> && ...),
                "mhs: every inadmissible heuristic must be callable as h(const state_type&) and "
                "return a value convertible to cost_type");
  MHS_CHECK_GOAL(Goal, P);
  static_assert(sizeof...(Inadmissible) >= 1,
                "mhs: MHA* needs at least one inadmissible heuristic");
}

} // namespace detail

/// Shared Multi-Heuristic A*.
template <class P, class Goal, class Anchor, class... Inadmissible, class Visitor = null_visitor>
search_result<typename P::state_type, typename P::cost_type>
smha_star(const P& problem, const typename P::state_type& start, const Goal& is_goal,
          const Anchor& anchor, const std::tuple<Inadmissible...>& inadmissible,
          const mha_options& options = {}, Visitor&& visitor = {}) {
  detail::check_mha_arguments<P, Goal, Anchor, Inadmissible...>();
  using state = typename P::state_type;
  using cost = typename P::cost_type;
  constexpr std::size_t n_inad = sizeof...(Inadmissible);
  constexpr std::size_t n_queues = n_inad + 1;

  search_result<state, cost> result;
  result.stats.expansions_per_queue.assign(n_queues, 0);
  stop_watch watch(options.stop);
  node_table<P, n_queues, /*Reopens=*/true> table(problem);
  std::array<open_list<>, n_queues> open;
  const double w1 = options.w1, w2 = options.w2;
  const auto eval_h =
      detail::make_eval<cost>(anchor, inadmissible, std::make_index_sequence<n_inad>{});
  const auto key = [&](const auto& n, std::size_t q) {
    return static_cast<double>(n.g) + w1 * static_cast<double>(n.h[q]);
  };

  node_index best_goal = no_node;
  const auto goal_g = [&] {
    return best_goal == no_node ? std::numeric_limits<double>::infinity()
                                : static_cast<double>(table[best_goal].g);
  };
  const auto consider_goal = [&](node_index i) {
    const auto& n = table[i];
    if ((best_goal == no_node || n.g < table[best_goal].g) && is_goal(n.state)) {
      best_goal = i;
      detail::notify_goal(visitor, n.state, n.g);
    }
  };

  // Inserts or updates node i in the anchor and, where the key passes the w2 test, in the
  // inadmissible queues (the paper's ExpandState, lines for a successor whose g improved).
  const auto enqueue = [&](node_index i) {
    const auto& n = table[i];
    if (n.flags & detail::flag_closed_anchor) return;
    const double k0 = key(n, 0);
    open[0].push_or_update(i, k0, static_cast<double>(n.g));
    if (n.flags & detail::flag_closed_inad) return;
    for (std::size_t q = 1; q < n_queues; ++q) {
      const double kq = key(n, q);
      if (kq <= w2 * k0) open[q].push_or_update(i, kq, static_cast<double>(n.g));
    }
  };

  const auto expand = [&](node_index cur, std::size_t queue) {
    for (auto& o : open)
      o.erase(cur);
    table[cur].flags |= queue == 0 ? detail::flag_closed_anchor : detail::flag_closed_inad;
    // Plain variables, not a structured binding: the successor lambda captures them.
    const auto expanded = detail::begin_expansion(table, cur, result.stats, queue, visitor);
    const auto& s = expanded.first;
    const auto g = expanded.second;
    problem.successors(s, [&](const state& next, cost c) {
      const auto r = detail::offer_successor<true>(problem, table, cur, g, next, c, result.stats,
                                                   visitor, eval_h);
      if (!r.improved) return;
      consider_goal(r.node);
      enqueue(r.node);
    });
  };

  {
    const auto r = detail::relax<true>(table, problem.key(start), start, cost{}, no_node, eval_h);
    consider_goal(r.node);
    enqueue(r.node);
  }

  result.status = status::no_solution;
  bool done = false;
  while (!done && !open[0].empty()) {
    for (std::size_t q = 1; q < n_queues && !done; ++q) {
      if (open[0].empty()) break;
      if (should_stop(watch, result.stats, table.size())) {
        result.status = status::stopped;
        done = true;
        break;
      }
      const std::size_t use = open[q].min_key() <= w2 * open[0].min_key() ? q : 0;
      if (goal_g() <= open[use].min_key()) {
        result.status = status::solved;
        done = true;
        break;
      }
      ++result.stats.iterations;
      expand(open[use].top().node, use);
    }
  }
  if (!done && best_goal != no_node) result.status = status::solved;

  detail::finish(result, table, best_goal, table.size(), watch);
  return result;
}

/// Independent Multi-Heuristic A*: n + 1 searches with their own g, parents and CLOSED lists,
/// scheduled round robin with the same w2 test against the anchor.
template <class P, class Goal, class Anchor, class... Inadmissible, class Visitor = null_visitor>
search_result<typename P::state_type, typename P::cost_type>
imha_star(const P& problem, const typename P::state_type& start, const Goal& is_goal,
          const Anchor& anchor, const std::tuple<Inadmissible...>& inadmissible,
          const mha_options& options = {}, Visitor&& visitor = {}) {
  detail::check_mha_arguments<P, Goal, Anchor, Inadmissible...>();
  using state = typename P::state_type;
  using cost = typename P::cost_type;
  constexpr std::size_t n_inad = sizeof...(Inadmissible);
  constexpr std::size_t n_queues = n_inad + 1;

  search_result<state, cost> result;
  result.stats.expansions_per_queue.assign(n_queues, 0);
  stop_watch watch(options.stop);
  // Every search keeps all n + 1 heuristic values (h[q] is the one it orders by), so one
  // evaluation routine serves them all.
  std::array<node_table<P, n_queues>, n_queues> tables = [&]<std::size_t... Q>(
      std::index_sequence<Q...>) {
    return std::array<node_table<P, n_queues>, n_queues>{
        ((void)Q, node_table<P, n_queues>(problem))...};
  }
  (std::make_index_sequence<n_queues>{});
  std::array<open_list<>, n_queues> open;
  std::array<node_index, n_queues> best_goal;
  best_goal.fill(no_node);
  const double w1 = options.w1, w2 = options.w2;
  const auto eval_h =
      detail::make_eval<cost>(anchor, inadmissible, std::make_index_sequence<n_inad>{});
  const auto key = [&](const auto& n, std::size_t q) {
    return static_cast<double>(n.g) + w1 * static_cast<double>(n.h[q]);
  };
  const auto goal_g = [&](std::size_t q) {
    return best_goal[q] == no_node ? std::numeric_limits<double>::infinity()
                                   : static_cast<double>(tables[q][best_goal[q]].g);
  };
  const auto offer = [&](std::size_t q, const state& s, cost g, node_index parent) {
    auto& t = tables[q];
    const auto r = detail::relax<false>(t, problem.key(s), s, g, parent, eval_h);
    if (!r.improved) return;
    const auto& n = t[r.node];
    open[q].push_or_update(r.node, key(n, q), static_cast<double>(n.g));
    if ((best_goal[q] == no_node || n.g < t[best_goal[q]].g) && is_goal(n.state)) {
      best_goal[q] = r.node;
      detail::notify_goal(visitor, n.state, n.g);
    }
  };

  for (std::size_t q = 0; q < n_queues; ++q)
    offer(q, start, cost{}, no_node);

  const auto total_nodes = [&] {
    std::size_t n = 0;
    for (const auto& t : tables)
      n += t.size();
    return n;
  };

  std::size_t winner = n_queues;
  bool stopped = false;
  while (winner == n_queues && !stopped && !open[0].empty()) {
    for (std::size_t q = 1; q < n_queues; ++q) {
      if (open[0].empty()) break;
      if (should_stop(watch, result.stats, total_nodes())) {
        stopped = true;
        break;
      }
      const std::size_t use = open[q].min_key() <= w2 * open[0].min_key() ? q : 0;
      if (goal_g(use) <= open[use].min_key()) {
        winner = use;
        break;
      }
      ++result.stats.iterations;
      auto& t = tables[use];
      const node_index cur = open[use].pop();
      // Plain variables, not a structured binding: the successor lambda captures them.
      const auto expanded = detail::begin_expansion(t, cur, result.stats, use, visitor);
      const auto& s = expanded.first;
      const auto g = expanded.second;
      problem.successors(s, [&](const state& next, cost c) {
        ++result.stats.generated;
        const cost g2 = static_cast<cost>(g + c);
        detail::notify_generate(visitor, next, g2);
        offer(use, next, g2, cur);
      });
    }
  }
  if (winner == n_queues && !stopped) {
    // The anchor ran dry: return the best goal any search holds, if any.
    for (std::size_t q = 0; q < n_queues; ++q)
      if (best_goal[q] != no_node && (winner == n_queues || goal_g(q) < goal_g(winner))) winner = q;
  }

  result.status = winner < n_queues ? status::solved
                  : stopped         ? status::stopped
                                    : status::no_solution;
  const std::size_t w = winner < n_queues ? winner : 0;
  detail::finish(result, tables[w], best_goal[w], total_nodes(), watch);
  return result;
}

} // namespace mhs
