// Exact 2D cost-to-go on an occupancy grid: Dijkstra from one source cell over 8-connected moves
// (cost 1 straight, sqrt 2 diagonal, scaled by the cell size), no corner cutting: a diagonal move
// needs both orthogonal neighbours free. Built once in O(V): with two edge costs, two FIFO queues
// replace the heap. Lookups are O(1).
// Unreachable cells read +infinity. It is consistent for any 8- or 4-connected motion on that grid.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <utility>
#include <vector>

namespace mhs {

class grid_dijkstra {
public:
  /// passable is row-major, width * height, nonzero = free. The source must be in bounds.
  grid_dijkstra(int width, int height, std::span<const std::uint8_t> passable, int source_x,
                int source_y, double cell_size = 1.0)
      : width_(width), height_(height),
        dist_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
              std::numeric_limits<double>::infinity()) {
    if (source_x < 0 || source_y < 0 || source_x >= width || source_y >= height ||
        passable[static_cast<std::size_t>(source_y) * width + source_x] == 0)
      return;
    // The search runs on a copy framed by one row and column of blocked cells, so a neighbour
    // is one offset away and never out of bounds.
    const std::ptrdiff_t pw = width + 2;
    const auto padded = [&](int x, int y) { return (y + 1) * pw + (x + 1); };
    std::vector<std::uint8_t> open(static_cast<std::size_t>(pw) * (height + 2), 0);
    std::vector<double> dist(open.size(), std::numeric_limits<double>::infinity());
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        open[padded(x, y)] = passable[static_cast<std::size_t>(y) * width + x] != 0;
    // Only two edge costs exist, so Dijkstra needs no heap: cells reached by a straight step go
    // into one FIFO queue and cells reached by a diagonal step into another. Cells leave in order
    // of distance, so each queue receives its distances in order too, and the smaller of the two
    // heads is always the next cell. Stale entries (a cell since reached more cheaply) are skipped.
    struct entry {
      double d;
      std::ptrdiff_t cell;
    };
    std::vector<entry> queue[2];
    std::size_t head[2] = {0, 0};
    const std::ptrdiff_t src = padded(source_x, source_y);
    dist[src] = 0.0;
    queue[0].push_back({0.0, src});
    const double straight = cell_size, diagonal = std::sqrt(2.0) * cell_size;
    const std::ptrdiff_t side[4] = {1, -1, pw, -pw};
    for (;;) {
      const bool has0 = head[0] < queue[0].size(), has1 = head[1] < queue[1].size();
      if (!has0 && !has1) break;
      const int q = !has0 || (has1 && queue[1][head[1]].d < queue[0][head[0]].d) ? 1 : 0;
      const auto [d, i] = queue[q][head[q]++];
      if (head[q] >= 1024 && 2 * head[q] >= queue[q].size()) { // keep only the frontier
        queue[q].erase(queue[q].begin(), queue[q].begin() + static_cast<std::ptrdiff_t>(head[q]));
        head[q] = 0;
      }
      if (d > dist[i]) continue;
      const auto relax = [&](std::ptrdiff_t j, double nd, int kind) {
        if (nd < dist[j]) {
          dist[j] = nd;
          queue[kind].push_back({nd, j});
        }
      };
      for (const std::ptrdiff_t o : side)
        if (open[i + o]) relax(i + o, d + straight, 0);
      // A diagonal step needs both cells it passes free (no corner cutting).
      for (const std::ptrdiff_t ox : {std::ptrdiff_t{1}, std::ptrdiff_t{-1}})
        for (const std::ptrdiff_t oy : {pw, -pw})
          if (open[i + ox + oy] && open[i + ox] && open[i + oy])
            relax(i + ox + oy, d + diagonal, 1);
    }
    for (int y = 0; y < height; ++y)
      std::copy_n(dist.begin() + padded(0, y), width,
                  dist_.begin() + static_cast<std::ptrdiff_t>(y) * width);
  }

  double operator()(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_)
      return std::numeric_limits<double>::infinity();
    return dist_[static_cast<std::size_t>(y) * width_ + x];
  }
  double at(std::size_t index) const { return dist_[index]; }
  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<double>& table() const { return dist_; }

private:
  int width_, height_;
  std::vector<double> dist_;
};

} // namespace mhs
