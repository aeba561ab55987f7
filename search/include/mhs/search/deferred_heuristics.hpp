// Heuristics whose value can be dear to learn for some states, and the evaluation that defers
// them: a table settled on demand (a Dijkstra from the goal, settled as far as lookups need) is
// cheap where it is settled and dear beyond, where a lookup must settle it further first.
// Such a heuristic offers h.estimate(s, enough): h(s) itself, or a lower bound on it that is at
// least `enough` (heuristic_estimate::exact false). It may work to find one; with enough =
// -infinity it answers from what is at hand.
// SMHA* and IMHA* key a state whose estimate is a bound by that bound and mark its node deferred.
// When a deferred node reaches the top of a queue, the queue's heuristic is asked again, with
// `enough` the value that would key the node at the runner-up's key: it leaves the top with a
// higher bound, or it stays with its exact value. A bound is at most the exact value, so every
// key is at most the node's exact key: a queue expands in the order of exact keys, and the least
// keys that the anchor's rule and the termination test read are exact (the w1 * w2 bound holds;
// docs/algorithms/smha_star.md says where the expansions may differ from eager evaluation's).
// A state that the search never needs exactly is never looked up: its table settles only as
// far as the bound needed, and a thread settling ahead of the search (lattice_heuristics.hpp)
// settles the rest meanwhile.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

namespace mhs {

/// What estimate(s, enough) gives: h(s) itself (exact), or a lower bound on it.
struct heuristic_estimate {
  double value;
  bool exact;
};

/// A heuristic with an estimate besides its exact value h(s).
template <class H, class State>
concept estimating_heuristic = requires(const H& h, const State& s, double enough) {
  { h.estimate(s, enough) } -> std::same_as<heuristic_estimate>;
};

namespace detail {

/// A node whose cached heuristic values include lower bounds, to be evaluated exactly when it
/// tops a queue.
inline constexpr std::uint8_t flag_deferred_h = 1u << 5;

/// How many deferred nodes at the queues' tops an engine estimates again before one choice of
/// queue; beyond it they are evaluated exactly. Each estimate raises a node to the runner-up's
/// key, so with a heuristic that answers no more than it is asked, nodes could otherwise raise
/// one another by rounding's last bits without end.
inline constexpr std::size_t reestimates_per_choice = 64;

/// The value of h that keys a node of cost g at `key`, under key = g + w1 * h: what a deferred
/// node at a queue's top is asked for, with the runner-up's key.
inline double h_keyed_at(double key, double g, double w1) { return (key - g) / w1; }

/// A heuristic itself, where the caller passed it by std::cref.
template <class H> const std::unwrap_reference_t<H>& unwrapped(const H& h) { return h; }

/// The heuristics of an MHA* search, the anchor first. operator() evaluates a state into
/// h[0..n], deferring where a heuristic estimates (it then returns flag_deferred_h, else 0);
/// again() asks a deferred node's heuristics once more, heuristic q for a bound of `enough`;
/// exact() evaluates every one. Without an estimating heuristic operator() is exact() and returns
/// nothing, so the engines compile to what they were.
template <class Cost, class State, class Anchor, class Tuple> class heuristic_set {
  static constexpr std::size_t n_inad = std::tuple_size_v<Tuple>;
  template <std::size_t... I> static constexpr bool any_estimates(std::index_sequence<I...>) {
    return (estimating_heuristic<std::unwrap_reference_t<std::tuple_element_t<I, Tuple>>, State> || ...);
  }
  static constexpr double at_hand = -std::numeric_limits<double>::infinity();

public:
  static constexpr bool defers =
      estimating_heuristic<Anchor, State> || any_estimates(std::make_index_sequence<n_inad>{});

  heuristic_set(const Anchor& anchor, const Tuple& inad) : anchor_(anchor), inad_(inad) {}

  template <class H> void exact(const State& s, H& hv) const {
    exact_each(s, hv, std::make_index_sequence<n_inad>{});
  }

  template <class H> auto operator()(const State& s, H& hv) const {
    if constexpr (!defers) {
      exact(s, hv);
    } else {
      return again(s, hv, 0, at_hand);
    }
  }

  /// Estimates every heuristic into hv, heuristic q for a bound of at least `enough`; returns
  /// flag_deferred_h when some value is a bound.
  template <class H> std::uint8_t again(const State& s, H& hv, std::size_t q, double enough) const {
    bool deferred = false;
    hv[0] = one(anchor_, s, q == 0 ? enough : at_hand, deferred);
    estimate_each(s, hv, q, enough, deferred, std::make_index_sequence<n_inad>{});
    return deferred ? flag_deferred_h : std::uint8_t{0};
  }

private:
  template <class H> static Cost one(const H& h, const State& s, double enough, bool& deferred) {
    if constexpr (estimating_heuristic<H, State>) {
      const heuristic_estimate e = h.estimate(s, enough);
      deferred |= !e.exact;
      return static_cast<Cost>(e.value);
    } else {
      return static_cast<Cost>(h(s));
    }
  }
  template <class H, std::size_t... I>
  void exact_each(const State& s, H& hv, std::index_sequence<I...>) const {
    hv[0] = static_cast<Cost>(anchor_(s));
    ((hv[I + 1] = static_cast<Cost>(std::get<I>(inad_)(s))), ...);
  }
  template <class H, std::size_t... I>
  void estimate_each(const State& s, H& hv, std::size_t q, double enough, bool& deferred,
                     std::index_sequence<I...>) const {
    ((hv[I + 1] = one(unwrapped(std::get<I>(inad_)), s, q == I + 1 ? enough : at_hand, deferred)), ...);
  }

  const Anchor& anchor_;
  const Tuple& inad_;
};

} // namespace detail
} // namespace mhs
