// Grid heuristics toward one goal cell. Octile is consistent for 8-connected moves without corner
// cutting; Euclidean is consistent for both connectivities; Manhattan is consistent for 4-connected
// moves and inadmissible for 8-connected ones (a useful extra queue for MHA*). The differential
// heuristic max_p |d(p, s) - d(p, goal)| over a few pivots is consistent and sees walls.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "mhs/grid/grid_problem.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/heuristics/grid_dijkstra.hpp"

namespace mhs::grid {

/// A goal cell and the layout that decodes grid_problem states.
struct cell_target {
  cell_layout layout;
  int gx, gy;
  int dx(std::uint32_t s) const { return std::abs(layout.x_of(s) - gx); }
  int dy(std::uint32_t s) const { return std::abs(layout.y_of(s) - gy); }
};

struct octile_distance : cell_target {
  double operator()(std::uint32_t s) const {
    const int a = dx(s), b = dy(s);
    return std::max(a, b) + (std::numbers::sqrt2 - 1.0) * std::min(a, b);
  }
};

struct euclidean_distance : cell_target {
  double operator()(std::uint32_t s) const {
    return std::hypot(static_cast<double>(dx(s)), static_cast<double>(dy(s)));
  }
};

struct manhattan_distance : cell_target {
  double operator()(std::uint32_t s) const { return static_cast<double>(dx(s) + dy(s)); }
};

/// Pivot tables built once per map (farthest-point pivots); `to(goal)` makes the heuristic.
class differential_tables {
public:
  differential_tables(const grid_map& map, int pivots)
      : width_(static_cast<std::size_t>(map.width)) {
    // First pivot: the free cell farthest from the first free cell; then farthest from all pivots.
    std::size_t seed = 0;
    while (seed < map.passable.size() && !map.passable[seed])
      ++seed;
    if (seed == map.passable.size()) return;
    std::vector<double> nearest(map.passable.size(), std::numeric_limits<double>::infinity());
    std::size_t next = farthest(grid_dijkstra(map.width, map.height, map.passable,
                                              static_cast<int>(seed % map.width),
                                              static_cast<int>(seed / map.width))
                                    .table());
    for (int p = 0; p < pivots; ++p) {
      tables_.emplace_back(map.width, map.height, map.passable, static_cast<int>(next % map.width),
                           static_cast<int>(next / map.width));
      const auto& d = tables_.back().table();
      for (std::size_t i = 0; i < d.size(); ++i)
        nearest[i] = std::min(nearest[i], d[i]);
      next = farthest(nearest);
    }
  }

  std::size_t pivots() const { return tables_.size(); }

  /// The heuristic toward goal cell (gx, gy), for states in the given layout.
  struct heuristic {
    const differential_tables* t;
    cell_layout layout;
    std::size_t goal; // row-major index in the map
    double operator()(std::uint32_t s) const {
      const auto i = static_cast<std::size_t>(layout.y_of(s)) * t->width_ + layout.x_of(s);
      double best = 0.0;
      for (const auto& d : t->tables_) {
        const double a = d.at(i), b = d.at(goal);
        if (std::isfinite(a) && std::isfinite(b)) best = std::max(best, std::abs(a - b));
      }
      return best;
    }
  };
  heuristic to(cell_layout layout, int gx, int gy) const {
    return {this, layout, static_cast<std::size_t>(gy) * width_ + gx};
  }

private:
  static std::size_t farthest(const std::vector<double>& d) {
    std::size_t best = 0;
    double bd = -1;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (std::isfinite(d[i]) && d[i] > bd) bd = d[i], best = i;
    return best;
  }
  std::size_t width_;
  std::vector<grid_dijkstra> tables_;
};

} // namespace mhs::grid
