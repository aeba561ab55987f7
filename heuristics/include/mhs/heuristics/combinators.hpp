// Heuristic combinators: max_of (admissible and consistent if every part is) and weighted
// (w * h: inadmissible for w > 1, the usual extra queue for MHA*). Both are plain callables.
#pragma once

#include <algorithm>
#include <tuple>
#include <utility>

namespace mhs {

template <class... H> struct max_of {
  std::tuple<H...> parts;
  explicit max_of(H... h) : parts(std::move(h)...) {}
  template <class S> auto operator()(const S& s) const {
    return std::apply([&](const auto&... h) { return std::max({h(s)...}); }, parts);
  }
};

template <class H> struct weighted {
  H h;
  double w;
  template <class S> auto operator()(const S& s) const {
    return static_cast<decltype(h(s))>(w * h(s));
  }
};
template <class H> weighted(H, double) -> weighted<H>;

} // namespace mhs
