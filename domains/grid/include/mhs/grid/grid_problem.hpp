// The grid search problem: cells of a grid_map, 8-connected octile moves (cost 1 or sqrt 2, no
// corner cutting: a diagonal needs both orthogonal neighbours free) or 4-connected unit moves.
// State and key are the cell index y * width + x, so engines use a flat node index.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "mhs/grid/movingai.hpp"

namespace mhs::grid {

enum class connectivity { four, eight };

template <connectivity C = connectivity::eight>
class grid_problem {
 public:
  using state_type = std::uint32_t;
  using key_type = std::uint32_t;
  using cost_type = double;

  explicit grid_problem(const grid_map& map) : map_(&map) {}

  key_type key(state_type s) const { return s; }
  std::size_t key_bound() const { return map_->passable.size(); }
  const grid_map& map() const { return *map_; }

  template <class Sink>
  void successors(state_type s, Sink&& sink) const {
    const int w = map_->width;
    const int x = static_cast<int>(s % static_cast<std::uint32_t>(w));
    const int y = static_cast<int>(s / static_cast<std::uint32_t>(w));
    const bool e = map_->free(x + 1, y), wst = map_->free(x - 1, y);
    const bool n = map_->free(x, y - 1), so = map_->free(x, y + 1);
    if (e) sink(s + 1, 1.0);
    if (wst) sink(s - 1, 1.0);
    if (n) sink(s - static_cast<std::uint32_t>(w), 1.0);
    if (so) sink(s + static_cast<std::uint32_t>(w), 1.0);
    if constexpr (C == connectivity::eight) {
      constexpr double d = std::numbers::sqrt2;
      if (n && e && map_->free(x + 1, y - 1)) sink(s - static_cast<std::uint32_t>(w) + 1, d);
      if (n && wst && map_->free(x - 1, y - 1)) sink(s - static_cast<std::uint32_t>(w) - 1, d);
      if (so && e && map_->free(x + 1, y + 1)) sink(s + static_cast<std::uint32_t>(w) + 1, d);
      if (so && wst && map_->free(x - 1, y + 1)) sink(s + static_cast<std::uint32_t>(w) - 1, d);
    }
  }

 private:
  const grid_map* map_;
};

}  // namespace mhs::grid
