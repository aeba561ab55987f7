// Exact 2D cost-to-go on an occupancy grid: Dijkstra from one source cell over 8-connected moves
// (cost 1 straight, sqrt 2 diagonal, scaled by the cell size), no corner cutting: a diagonal move
// needs both orthogonal neighbours free. Built once in O(V): with two edge costs, two FIFO queues
// replace the heap. Lookups are O(1).
// Unreachable cells read +infinity. It is consistent for any 8- or 4-connected motion on that grid.
#pragma once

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
    const auto free = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < width && y < height &&
             passable[static_cast<std::size_t>(y) * width + x] != 0;
    };
    if (!free(source_x, source_y)) return;
    // Only two edge costs exist, so Dijkstra needs no heap: cells reached by a straight step go
    // into one FIFO queue and cells reached by a diagonal step into another. Cells leave in order
    // of distance, so each queue receives its distances in order too, and the smaller of the two
    // heads is always the next cell. Stale entries (a cell since reached more cheaply) are skipped.
    struct entry {
      double d;
      std::uint32_t cell;
    };
    std::vector<entry> queue[2];
    std::size_t head[2] = {0, 0};
    const auto src = static_cast<std::uint32_t>(source_y * width + source_x);
    dist_[src] = 0.0;
    queue[0].push_back({0.0, src});
    const double step[2] = {cell_size, std::sqrt(2.0) * cell_size};
    static constexpr int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static constexpr int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    for (;;) {
      const bool has0 = head[0] < queue[0].size(), has1 = head[1] < queue[1].size();
      if (!has0 && !has1) break;
      const int q = !has0 || (has1 && queue[1][head[1]].d < queue[0][head[0]].d) ? 1 : 0;
      const auto [d, i] = queue[q][head[q]++];
      if (head[q] >= 1024 && 2 * head[q] >= queue[q].size()) { // keep only the frontier
        queue[q].erase(queue[q].begin(), queue[q].begin() + static_cast<std::ptrdiff_t>(head[q]));
        head[q] = 0;
      }
      if (d > dist_[i]) continue;
      const int x = static_cast<int>(i % static_cast<std::uint32_t>(width));
      const int y = static_cast<int>(i / static_cast<std::uint32_t>(width));
      for (int k = 0; k < 8; ++k) {
        const int nx = x + dx[k], ny = y + dy[k];
        if (!free(nx, ny)) continue;
        const int diagonal = k >= 4 ? 1 : 0;
        if (diagonal && (!free(nx, y) || !free(x, ny))) continue;
        const double nd = d + step[diagonal];
        const auto j = static_cast<std::uint32_t>(ny * width + nx);
        if (nd < dist_[j]) {
          dist_[j] = nd;
          queue[diagonal].push_back({nd, j});
        }
      }
    }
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
