// What the anytime engines (ARA*, anytime SMHA* and IMHA*) share: the weight schedule, the flags
// of the INCONS bookkeeping, and the proven bound of a solution.
//
// The bound. Every generated state whose g has not been passed on to its successors (it was
// never expanded with its current g) is in OPEN or INCONS. Follow an optimal path from the
// start: the first such state s on it has g(s) = g*(s), so with an admissible h,
// g(s) + h(s) <= g*(goal). Hence LB = min over OPEN and INCONS of g + h is a lower bound on
// the optimal cost at any moment, and a goal found at cost g is within g / LB of optimal. An
// anytime engine reports, for each solution, the tighter of this and its weights' bound.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "mhs/search/node_table.hpp"
#include "mhs/search/result.hpp"

namespace mhs {

/// The weights' schedule: after each solution, w <- 1 + decay * (w - 1), and 1 once within 2% of
/// it, so a search from w = 3 runs at 3, 2, 1.5, 1.25, 1.125, 1.0625, 1.03, 1.
struct anytime_schedule {
  double decay = 0.5;
  double lower(double w) const {
    const double next = 1 + decay * (w - 1);
    return next < 1.02 ? 1.0 : next;
  }
};

namespace detail {

inline constexpr std::uint8_t flag_closed_now = 1u << 3; ///< closed in this anytime round
inline constexpr std::uint8_t flag_in_incons = 1u << 4;  ///< listed in INCONS

/// The proven bound of a goal at cost g given the lower bound lb, no looser than `weights`.
inline double proven_bound(double g, double lb, double weights) {
  if (g <= lb) return 1.0; // lb is infinite when nothing is left open: the search is exhaustive
  if (!(lb > 0)) return weights;
  return std::min(weights, g / lb);
}

/// min over the entries of `open` and the nodes of `incons` of g + h[0]: the lower bound LB.
template <class Table, class Open>
double open_lower_bound(const Table& table, const Open& open, const std::vector<node_index>& incons) {
  double lb = std::numeric_limits<double>::infinity();
  const auto f = [&](node_index i) {
    lb = std::min(lb, static_cast<double>(table[i].g) + static_cast<double>(table[i].h[0]));
  };
  for (const auto& e : open.entries())
    f(e.node);
  for (const node_index i : incons)
    f(i);
  return lb;
}

/// Begins the next round of one ARA*-style search (ARA*'s, and each of anytime IMHA*'s): CLOSED
/// empties, INCONS joins OPEN, and OPEN is re-keyed by `key(node)`, the new weight's key.
template <class Table, class Open, class Key>
void next_round_of(Table& table, Open& open, std::vector<node_index>& incons,
                   std::vector<node_index>& closed, const Key& key) {
  constexpr auto clear = static_cast<std::uint8_t>(~(flag_closed_now | flag_in_incons));
  for (const node_index i : closed)
    table[i].flags &= clear;
  closed.clear();
  std::vector<node_index> nodes;
  for (const auto& e : open.entries())
    nodes.push_back(e.node);
  for (const node_index i : incons) {
    table[i].flags &= clear;
    nodes.push_back(i);
  }
  incons.clear();
  open.clear();
  for (const node_index i : nodes)
    open.push_or_update(i, key(table[i]), static_cast<double>(table[i].g));
}

/// Records a goal at cost g, proven within min(weights, g / lb) and any earlier bound (a cheaper
/// path is within it too), unless it improves neither the cost nor the bound of the last one.
/// `weights` is infinite mid-round, where the round's weights are not proven yet.
inline void record_solution(std::vector<solution_record>& out, double time_ms, double g,
                            double lb, double weights, std::uint64_t expansions) {
  double bound = proven_bound(g, lb, weights);
  if (!out.empty()) {
    bound = std::min(bound, out.back().bound);
    if (g >= out.back().cost && bound >= out.back().bound) return;
  }
  out.push_back({time_ms, g, bound, expansions});
}

} // namespace detail

} // namespace mhs
