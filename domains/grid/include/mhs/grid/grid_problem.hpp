// The grid search problem: cells of a grid_map, 8-connected octile moves (cost 1 or sqrt 2, no
// corner cutting: a diagonal needs both orthogonal neighbours free) or 4-connected unit moves.
// States are cell indices in a padded layout: rows of 2^shift cells with a blocked border, so a
// neighbour is one add away, decoding a cell is a mask and a shift (no division), and successor
// generation needs no bounds checks. key_bound() lets engines index nodes with a flat array.
#pragma once

#include <cstdint>
#include <numbers>
#include <vector>

#include "mhs/grid/movingai.hpp"

namespace mhs::grid {

enum class connectivity { four, eight };

/// A cell's coordinates, decoded from a padded index.
struct cell_layout {
  unsigned shift = 0;
  std::uint32_t cell(int x, int y) const {
    return (static_cast<std::uint32_t>(y + 1) << shift) | static_cast<std::uint32_t>(x + 1);
  }
  int x_of(std::uint32_t s) const { return static_cast<int>(s & ((1u << shift) - 1)) - 1; }
  int y_of(std::uint32_t s) const { return static_cast<int>(s >> shift) - 1; }
};

template <connectivity C = connectivity::eight> class grid_problem {
public:
  using state_type = std::uint32_t;
  using key_type = std::uint32_t;
  using cost_type = double;

  explicit grid_problem(const grid_map& map) : map_(&map) {
    while ((1 << layout_.shift) < map.width + 2)
      ++layout_.shift;
    stride_ = 1u << layout_.shift;
    free_.assign(static_cast<std::size_t>(map.height + 2) << layout_.shift, 0);
    for (int y = 0; y < map.height; ++y)
      for (int x = 0; x < map.width; ++x)
        free_[layout_.cell(x, y)] = map.free(x, y) ? 1 : 0;
  }

  key_type key(state_type s) const { return s; }
  std::size_t key_bound() const { return free_.size(); }
  const grid_map& map() const { return *map_; }
  const cell_layout& layout() const { return layout_; }
  state_type cell(int x, int y) const { return layout_.cell(x, y); }
  bool free(state_type s) const { return free_[s] != 0; }

  template <class Sink> void successors(state_type s, Sink&& sink) const {
    const bool e = free_[s + 1], w = free_[s - 1];
    const bool n = free_[s - stride_], so = free_[s + stride_];
    if (e) sink(s + 1, 1.0);
    if (w) sink(s - 1, 1.0);
    if (n) sink(s - stride_, 1.0);
    if (so) sink(s + stride_, 1.0);
    if constexpr (C == connectivity::eight) {
      constexpr double d = std::numbers::sqrt2;
      if (n && e && free_[s - stride_ + 1]) sink(s - stride_ + 1, d);
      if (n && w && free_[s - stride_ - 1]) sink(s - stride_ - 1, d);
      if (so && e && free_[s + stride_ + 1]) sink(s + stride_ + 1, d);
      if (so && w && free_[s + stride_ - 1]) sink(s + stride_ - 1, d);
    }
  }

private:
  const grid_map* map_;
  cell_layout layout_;
  std::uint32_t stride_ = 0;
  std::vector<std::uint8_t> free_;
};

} // namespace mhs::grid
