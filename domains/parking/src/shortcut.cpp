#include "mhs/parking/shortcut.hpp"

#include <cmath>
#include <cstddef>

namespace mhs::parking {

namespace {

using sampled_path = std::vector<std::pair<pose2d, int>>;

/// Cost (by d's rule) and arc length from the start to each sample.
struct running_totals {
  std::vector<double> cost, arc;
};

running_totals totals_of(const hybrid_domain& d, const sampled_path& path) {
  running_totals t{std::vector<double>(path.size(), 0.0), std::vector<double>(path.size(), 0.0)};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const pose2d &p = path[i].first, &q = path[i - 1].first;
    const double ds = std::hypot(p.x - q.x, p.y - q.y);
    const int prev = i >= 2 ? path[i - 1].second : 0; // the start has no direction yet
    t.cost[i] = t.cost[i - 1] + d.motion_cost(prev, path[i].second, ds);
    t.arc[i] = t.arc[i - 1] + ds;
  }
  return t;
}

/// The start, the end, every cusp, and a sample every `spacing` metres in between.
std::vector<std::size_t> waypoints_of(const sampled_path& path, const std::vector<double>& arc,
                                      double spacing) {
  std::vector<std::size_t> out{0};
  double next = spacing;
  for (std::size_t i = 1; i + 1 < path.size(); ++i)
    if (path[i + 1].second != path[i].second || arc[i] >= next) {
      out.push_back(i);
      next = arc[i] + spacing;
    }
  if (path.size() > 1) out.push_back(path.size() - 1);
  return out;
}

} // namespace

double sampled_cost(const hybrid_domain& d, const sampled_path& path) {
  return path.empty() ? 0.0 : totals_of(d, path).cost.back();
}

shortcut_stats shortcut(const hybrid_domain& d, sampled_path& path, double step,
                        const shortcut_options& o) {
  if (path.empty()) return {};
  const double penalty = d.options().switch_penalty;
  std::size_t a = 0; // the waypoint shortcuts start from
  // The running totals and the waypoints change only when a piece is replaced.
  running_totals t = totals_of(d, path);
  std::vector<std::size_t> waypoints = waypoints_of(path, t.arc, o.waypoint_spacing);
  shortcut_stats stats;
  stats.cost_before = t.cost.back();
  while (a + 1 < path.size() && stats.attempts < o.max_attempts) {
    const pose2d from = path[a].first;
    const int dir_in = a == 0 ? 0 : path[a].second;
    bool replaced = false;
    for (std::size_t w = waypoints.size(); w-- > 0 && stats.attempts < o.max_attempts;) {
      const std::size_t b = waypoints[w];
      if (b <= a) break;
      const pose2d to = path[b].first;
      const bool has_next = b + 1 < path.size();
      // What the piece (a, b] costs now, the change of direction where it ends included; no
      // curve between its ends can cost less than their distance.
      const double old_cost = t.cost[b] - t.cost[a] +
                              (has_next && path[b + 1].second != path[b].second ? penalty : 0.0);
      if (std::hypot(to.x - from.x, to.y - from.y) >= old_cost - o.min_gain) continue;
      ++stats.attempts;
      const reeds_shepp_path word = d.cheapest_between(from, to, dir_in);
      if (word.length() < 1e-6) continue;
      const double new_cost =
          d.path_cost(dir_in, word.lengths) +
          (has_next && word.last_direction() != path[b + 1].second ? penalty : 0.0);
      if (new_cost >= old_cost - o.min_gain || !d.path_free(from, word)) continue;
      sampled_path piece;
      hybrid_domain::rs_samples(from, word, step, 1).append_to(piece);
      piece.back().first = to; // end exactly on the waypoint
      path.erase(path.begin() + static_cast<std::ptrdiff_t>(a) + 1,
                 path.begin() + static_cast<std::ptrdiff_t>(b) + 1);
      path.insert(path.begin() + static_cast<std::ptrdiff_t>(a) + 1, piece.begin(), piece.end());
      ++stats.replaced;
      a += piece.size(); // the piece is the cheapest curve between its ends: go on from its end
      t = totals_of(d, path);
      waypoints = waypoints_of(path, t.arc, o.waypoint_spacing);
      replaced = true;
      break;
    }
    if (replaced) continue;
    // Nothing cheaper from here: the next waypoint.
    std::size_t next = path.size();
    for (const std::size_t w : waypoints)
      if (w > a) {
        next = w;
        break;
      }
    a = next;
  }
  stats.cost_after = t.cost.back();
  return stats;
}

} // namespace mhs::parking
