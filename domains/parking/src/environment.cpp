#include "mhs/parking/environment.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace mhs::parking {

namespace {

axle_raster rasterise_axle_cells(const occupancy_grid& fine, const vehicle& v, double res) {
  axle_raster out;
  out.resolution = res;
  out.origin = fine.origin();
  out.width = std::max(1, static_cast<int>(std::ceil(fine.width() * fine.resolution() / res)));
  out.height = std::max(1, static_cast<int>(std::ceil(fine.height() * fine.resolution() / res)));
  // The distance map's lower bound at the cell centre, less half the coarse cell's diagonal:
  // a cell is kept when some point of it may be far enough from every obstacle.
  const double need = std::min(v.half_width(), v.rear_overhang) - fine.slack() - res * 0.7072;
  out.passable.assign(static_cast<std::size_t>(out.width) * out.height, 0);
  for (int y = 0; y < out.height; ++y) {
    const int fy = fine.cell_y(out.origin.y + (y + 0.5) * res);
    for (int x = 0; x < out.width; ++x) {
      const int fx = fine.cell_x(out.origin.x + (x + 0.5) * res);
      out.passable[static_cast<std::size_t>(y) * out.width + x] =
          fine.distance(fx, fy) > need ? 1 : 0;
    }
  }
  return out;
}

} // namespace

environment::environment(scenario lot, const vehicle& car, const map_options& options)
    : lot_(std::move(lot)), car_(car), options_(options),
      grid_(lot_, options.collision_resolution, options.margin, options.max_cells),
      checker_(car_, lot_, grid_),
      axle_(rasterise_axle_cells(grid_, car_, options.heuristic_resolution)) {}

resumable_grid_dijkstra axle_raster::table_to(std::span<const pose2d> targets) const {
  std::vector<std::uint8_t> open = passable;
  std::vector<std::pair<int, int>> cells;
  for (const pose2d& t : targets) {
    const int tx = std::clamp(cell_x(t.x), 0, width - 1);
    const int ty = std::clamp(cell_y(t.y), 0, height - 1);
    open[static_cast<std::size_t>(ty) * width + tx] = 1;
    cells.emplace_back(tx, ty);
  }
  resumable_grid_dijkstra table(width, height, open, cells.front().first, cells.front().second,
                                resolution);
  for (const auto& [x, y] : std::span(cells).subspan(1))
    table.add_source(x, y);
  return table;
}

bool environment::covers(const pose2d& p) const {
  for (const point& c : footprint(car_, p))
    if (!grid_.in_bounds(grid_.cell_x(c.x), grid_.cell_y(c.y))) return false;
  return true;
}

} // namespace mhs::parking
