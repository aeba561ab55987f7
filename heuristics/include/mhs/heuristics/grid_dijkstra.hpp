// Exact 2D cost-to-go on an occupancy grid: Dijkstra from a source cell (or several, for the cost
// to the nearest) over 8-connected moves (cost 1 straight, sqrt 2 diagonal, scaled by the cell
// size), no corner cutting: a diagonal move needs both orthogonal neighbours free. With two edge
// costs, two FIFO queues replace the heap, so the whole table costs O(V). Unreachable cells read
// +infinity. It is consistent for any 8- or 4-connected motion on that grid.
// Two forms of the one search: resumable_grid_dijkstra settles cells in order of distance only as
// far as its lookups need (a search from a start near the source never pays for the far side of
// the map); grid_dijkstra runs it to the end and answers every lookup in O(1), const.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "mhs/search/page_buffer.hpp"

namespace mhs {

class resumable_grid_dijkstra {
public:
  /// passable is row-major, width * height, nonzero = free. A source out of bounds or blocked
  /// leaves every cell unreachable.
  resumable_grid_dijkstra(int width, int height, std::span<const std::uint8_t> passable,
                          int source_x, int source_y, double cell_size = 1.0)
      : width_(width), height_(height), pw_(width + 2),
        state_(static_cast<std::size_t>(pw_) * (height + 2), blocked), dist_(state_.size()),
        straight_(cell_size),
        diagonal_(std::sqrt(2.0) * cell_size) {
    // The search runs on a copy framed by one row and column of blocked cells, so a neighbour
    // is one offset away and never out of bounds.
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        state_[padded(x, y)] =
            passable[static_cast<std::size_t>(y) * width + x] != 0 ? open : blocked;
    add_source(source_x, source_y);
  }

  /// Makes (x, y) a source too, before the first lookup: every cell's value is then its cost to
  /// the nearest source. A source out of bounds or blocked adds nothing.
  void add_source(int x, int y) {
    if (!in_bounds(x, y) || state_[padded(x, y)] != open) return;
    const std::ptrdiff_t src = padded(x, y);
    dist_[src] = 0.0;
    state_[src] = reached;
    queue_[0].push_back({0.0, src});
  }

  /// The cost-to-go of cell (x, y): cells are settled, nearest first, until this one is.
  double operator()(int x, int y) {
    if (!in_bounds(x, y)) return std::numeric_limits<double>::infinity();
    const std::ptrdiff_t i = padded(x, y);
    if (state_[i] == blocked) return std::numeric_limits<double>::infinity();
    while (state_[i] != settled && step()) {
    }
    return state_[i] == settled ? dist_[i] : std::numeric_limits<double>::infinity();
  }

  /// Settles every reachable cell.
  void settle_all() {
    while (step()) {
    }
  }

  int width() const { return width_; }
  int height() const { return height_; }
  /// The distance of (x, y) as settled so far (+infinity if not yet settled or unreachable).
  double settled_distance(int x, int y) const {
    const std::ptrdiff_t i = padded(x, y);
    return state_[i] == settled ? dist_[i] : std::numeric_limits<double>::infinity();
  }

private:
  // Nonzero: passable. A cell's distance is written when it is first reached, and read only
  // after: the table is never filled. Both arrays are page buffers: from 128 KB on they come in
  // huge pages, one fault per 2 MB, where a table settled over a lot's lanes took a fault for
  // every 4 KB of them (docs/benchmarks.md).
  static constexpr std::uint8_t blocked = 0, open = 1, reached = 2, settled = 3;
  struct entry {
    double d;
    std::ptrdiff_t cell;
  };

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  std::ptrdiff_t padded(int x, int y) const { return (y + 1) * pw_ + (x + 1); }

  /// Settles the nearest unsettled cell; false when none is left. Cells reached by a straight
  /// step go into one FIFO queue and cells reached by a diagonal step into another. Cells leave
  /// in order of distance, so each queue receives its distances in order too, and the smaller of
  /// the two heads is always the next cell. Stale entries (a cell since reached more cheaply) are
  /// skipped.
  bool step() {
    for (;;) {
      const bool has0 = head_[0] < queue_[0].size(), has1 = head_[1] < queue_[1].size();
      if (!has0 && !has1) return false;
      const int q = !has0 || (has1 && queue_[1][head_[1]].d < queue_[0][head_[0]].d) ? 1 : 0;
      const auto [d, i] = queue_[q][head_[q]++];
      if (head_[q] >= 1024 && 2 * head_[q] >= queue_[q].size()) { // keep only the frontier
        queue_[q].erase(queue_[q].begin(),
                        queue_[q].begin() + static_cast<std::ptrdiff_t>(head_[q]));
        head_[q] = 0;
      }
      if (d > dist_[i]) continue;
      state_[i] = settled;
      const auto relax = [&](std::ptrdiff_t j, double nd, int kind) {
        if (state_[j] == open || (state_[j] == reached && nd < dist_[j])) {
          state_[j] = reached;
          dist_[j] = nd;
          queue_[kind].push_back({nd, j});
        }
      };
      const std::ptrdiff_t side[4] = {1, -1, pw_, -pw_};
      for (const std::ptrdiff_t o : side)
        if (state_[i + o]) relax(i + o, d + straight_, 0);
      // A diagonal step needs both cells it passes free (no corner cutting).
      for (const std::ptrdiff_t ox : {std::ptrdiff_t{1}, std::ptrdiff_t{-1}})
        for (const std::ptrdiff_t oy : {pw_, -pw_})
          if (state_[i + ox + oy] && state_[i + ox] && state_[i + oy])
            relax(i + ox + oy, d + diagonal_, 1);
      return true;
    }
  }

  int width_, height_;
  std::ptrdiff_t pw_;
  page_buffer<std::uint8_t> state_; // blocked, open, reached or settled; padded layout
  page_buffer<double> dist_;         // padded layout; set from reached on
  double straight_, diagonal_;
  std::vector<entry> queue_[2];
  std::size_t head_[2] = {0, 0};
};

class grid_dijkstra {
public:
  /// passable is row-major, width * height, nonzero = free. A source out of bounds or blocked
  /// leaves every cell unreachable.
  grid_dijkstra(int width, int height, std::span<const std::uint8_t> passable, int source_x,
                int source_y, double cell_size = 1.0)
      : width_(width), height_(height),
        dist_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    resumable_grid_dijkstra search(width, height, passable, source_x, source_y, cell_size);
    search.settle_all();
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        dist_[static_cast<std::size_t>(y) * width + x] = search.settled_distance(x, y);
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
