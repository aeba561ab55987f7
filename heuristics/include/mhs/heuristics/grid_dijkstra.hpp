// Exact 2D cost-to-go on an occupancy grid: Dijkstra from one source cell over 8-connected moves
// (cost 1 straight, sqrt 2 diagonal, scaled by the cell size), no corner cutting: a diagonal move
// needs both orthogonal neighbours free. Built once, O(V log V); lookups are O(1).
// Unreachable cells read +infinity. It is consistent for any 8- or 4-connected motion on that grid.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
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
    using item = std::pair<double, std::uint32_t>;
    std::priority_queue<item, std::vector<item>, std::greater<>> open;
    const auto src = static_cast<std::uint32_t>(source_y * width + source_x);
    dist_[src] = 0.0;
    open.emplace(0.0, src);
    const double diag = std::sqrt(2.0) * cell_size;
    static constexpr int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static constexpr int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
      const auto [d, i] = open.top();
      open.pop();
      if (d > dist_[i]) continue;
      const int x = static_cast<int>(i % static_cast<std::uint32_t>(width));
      const int y = static_cast<int>(i / static_cast<std::uint32_t>(width));
      for (int k = 0; k < 8; ++k) {
        const int nx = x + dx[k], ny = y + dy[k];
        if (!free(nx, ny)) continue;
        if (k >= 4 && (!free(nx, y) || !free(x, ny))) continue;
        const double nd = d + (k < 4 ? cell_size : diag);
        const auto j = static_cast<std::uint32_t>(ny * width + nx);
        if (nd < dist_[j]) {
          dist_[j] = nd;
          open.emplace(nd, j);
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
