#include "mhs/parking/footprint_reachability.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <queue>
#include <vector>

namespace mhs::parking {

namespace {

/// What is known of a cell, in one byte per cell reached: which searches reached it, whether it
/// has been tested, and whether it is blocked.
enum : std::uint8_t {
  reached_from_start = 1,
  reached_from_goal = 2,
  tested = 4,
  unblocked = 8,
};

/// The flags of the cells reached so far, by cell index: an open-addressing table with linear
/// probing, so memory follows the cells reached (a dense array over a large region would spend
/// most of a proof's time on fresh pages).
class cell_flags {
public:
  /// The flags of cell i, zero when first asked for.
  std::uint8_t& operator[](std::uint64_t i) {
    if ((count_ + 1) * 2 > keys_.size()) grow();
    for (std::size_t k = slot_of(i);; k = (k + 1) & mask_) {
      if (keys_[k] == i) return flags_[k];
      if (keys_[k] == empty) {
        keys_[k] = i;
        ++count_;
        return flags_[k];
      }
    }
  }

private:
  static constexpr std::uint64_t empty = ~std::uint64_t{0};
  std::size_t slot_of(std::uint64_t i) const { return (i * 0x9E3779B97F4A7C15ull) >> shift_; }
  void grow() {
    std::vector<std::uint64_t> keys = std::move(keys_);
    std::vector<std::uint8_t> flags = std::move(flags_);
    const std::size_t n = keys.empty() ? 4096 : keys.size() * 2;
    keys_.assign(n, empty);
    flags_.assign(n, 0);
    mask_ = n - 1;
    shift_ = 64 - static_cast<unsigned>(std::countr_zero(n));
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (keys[k] == empty) continue;
      std::size_t j = slot_of(keys[k]);
      while (keys_[j] != empty)
        j = (j + 1) & mask_;
      keys_[j] = keys[k];
      flags_[j] = flags[k];
    }
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint8_t> flags_;
  std::size_t count_ = 0, mask_ = 0;
  unsigned shift_ = 64;
};

/// The cells of (x, y, heading) over the planning region, numbered (y * w + x) * bins + k.
struct pose_cells {
  point origin;
  double cell, bin;
  std::int64_t w, h, bins;

  std::int64_t bin_of(double theta) const {
    const auto k = static_cast<std::int64_t>(std::lround(theta / bin)) % bins;
    return k < 0 ? k + bins : k;
  }
  std::int64_t cell_of(const pose2d& p) const {
    const std::int64_t x = std::clamp<std::int64_t>(floor_int((p.x - origin.x) / cell), 0, w - 1);
    const std::int64_t y = std::clamp<std::int64_t>(floor_int((p.y - origin.y) / cell), 0, h - 1);
    return (y * w + x) * bins + bin_of(p.theta);
  }
  pose2d centre(std::int64_t i) const {
    const std::int64_t k = i % bins, xy = i / bins;
    return pose2d{origin.x + (static_cast<double>(xy % w) + 0.5) * cell,
                  origin.y + (static_cast<double>(xy / w) + 0.5) * cell,
                  static_cast<double>(k) * bin};
  }
};

/// Two searches, one from either pose, each best first toward the other's cell: the way there
/// (the 2D table for the start's search, the straight distance for the goal's), plus a little
/// for the heading. A cell that both reach joins them; a search that runs out of cells has
/// proved the other pose out of reach. The start's search takes three turns in four: a pose that
/// can be reached is mostly found by it, while a goal in a small closed place is still proved
/// out of reach at a few times the cost of its own cells. Each cell is tested once, for both.
class two_way_search {
public:
  two_way_search(const environment& env, const pose_cells& cells, double shrink,
                 const std::int64_t (&roots)[2], const pose2d& to, const reachability_options& o)
      : env_(env), cells_(cells), shrink_(shrink), o_(o), axle_(env.axle_cells()),
        to_goal_(axle_.table_to(to)), aims_{cells.centre(roots[1]), cells.centre(roots[0])} {
    // The poses' own cells hold a free pose each, so they are not blocked.
    for (int a = 0; a < 2; ++a) {
      flags_[static_cast<std::uint64_t>(roots[a])] |= reached_by[a] | tested | unblocked;
      open_[a].push({0.0f, roots[a]});
    }
  }

  reachability run() {
    for (std::size_t turn = 0;; ++turn) {
      const int a = turn % 4 == 3 ? 1 : 0;
      if (open_[a].empty()) return reachability::separated;
      const std::int64_t i = open_[a].top().second;
      open_[a].pop();
      if (const auto verdict = expand(a, i)) return *verdict;
    }
  }

private:
  static constexpr std::uint8_t reached_by[2] = {reached_from_start, reached_from_goal};

  /// Search a's step from cell i to its 26 neighbours; a verdict when one settles the question.
  std::optional<reachability> expand(int a, std::int64_t i) {
    const std::int64_t bins = cells_.bins, w = cells_.w, h = cells_.h;
    const std::int64_t k = i % bins, xy = i / bins, x = xy % w, y = xy / w;
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      if (y + dy < 0 || y + dy >= h) continue;
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        if (x + dx < 0 || x + dx >= w) continue;
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          if (dx == 0 && dy == 0 && dk == 0) continue;
          const std::int64_t j = ((y + dy) * w + x + dx) * bins + (k + dk + bins) % bins;
          std::uint8_t& f = flags_[static_cast<std::uint64_t>(j)];
          if (f & reached_by[a]) continue;
          f |= reached_by[a];
          const pose2d c = cells_.centre(j);
          if (!(f & tested)) {
            if (++count_ > o_.max_cells) return reachability::unknown;
            if (count_ % 4096 == 0 && std::chrono::steady_clock::now() >= o_.deadline)
              return reachability::unknown;
            f |= tested;
            if (!env_.checker().surely_overlaps(c, shrink_)) f |= unblocked;
          }
          if (!(f & unblocked)) continue;
          if (f & reached_by[1 - a]) return reachability::connected;
          open_[a].push({priority(a, c), j});
        }
      }
    }
    return std::nullopt;
  }

  /// The start's search goes by the goal's 2D table, the goal's by the straight distance.
  double way(int a, const pose2d& p) {
    if (a == 1) return std::hypot(p.x - aims_[1].x, p.y - aims_[1].y);
    const double d = to_goal_(axle_.cell_x(p.x), axle_.cell_y(p.y));
    return std::isfinite(d) ? d : 1e9;
  }
  float priority(int a, const pose2d& p) {
    const double turn = std::abs(std::remainder(p.theta - aims_[a].theta, 2 * std::numbers::pi));
    return static_cast<float>(way(a, p) + 0.5 * turn);
  }

  const environment& env_;
  const pose_cells& cells_;
  double shrink_;
  const reachability_options& o_;
  const axle_raster& axle_;
  resumable_grid_dijkstra to_goal_;
  pose2d aims_[2];
  cell_flags flags_;
  std::priority_queue<std::pair<float, std::int64_t>, std::vector<std::pair<float, std::int64_t>>,
                      std::greater<>>
      open_[2];
  std::size_t count_ = 0;
};

} // namespace

reachability footprint_reachability(const environment& env, const pose2d& from, const pose2d& to,
                                    const reachability_options& o) {
  const occupancy_grid& grid = env.grid();
  const vehicle& car = env.car();
  const double cell = o.xy_cell, bin = 2 * std::numbers::pi / o.heading_bins;
  const pose_cells cells{grid.origin(), cell, bin,
                         static_cast<std::int64_t>(std::ceil(grid.width() * grid.resolution() / cell)),
                         static_cast<std::int64_t>(std::ceil(grid.height() * grid.resolution() / cell)),
                         o.heading_bins};
  // A pose within the cell of centre c differs from c by at most half the cell's diagonal in
  // position and half a bin in heading, which moves a footprint point at distance r from the
  // rear axle by at most r times that angle.
  const double farthest = std::hypot(std::max(car.front(), -car.rear()), car.half_width());
  const double shrink = cell * std::numbers::sqrt2 / 2 + farthest * bin / 2;
  if (shrink >= car.half_width()) return reachability::unknown;
  const std::int64_t roots[2] = {cells.cell_of(from), cells.cell_of(to)};
  if (roots[0] == roots[1]) return reachability::connected;
  return two_way_search(env, cells, shrink, roots, to, o).run();
}

} // namespace mhs::parking
