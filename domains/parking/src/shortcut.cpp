#include "mhs/parking/shortcut.hpp"

#include <algorithm>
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

/// The samples strictly between lo and hi that are waypoints: every cusp, and a sample every
/// `spacing` metres of path from lo on.
void append_waypoints_between(const sampled_path& path, const std::vector<double>& arc,
                              std::size_t lo, std::size_t hi, double spacing,
                              std::vector<std::size_t>& out) {
  double next = arc[lo] + spacing;
  for (std::size_t i = lo + 1; i < hi; ++i)
    if (path[i + 1].second != path[i].second || arc[i] >= next) {
      out.push_back(i);
      next = arc[i] + spacing;
    }
}

/// Sample indices [lo, hi] where the path changed (new samples, or a new direction into them).
struct index_range {
  std::size_t lo, hi;
};

bool in_any(const std::vector<index_range>& ranges, std::size_t i) {
  return std::any_of(ranges.begin(), ranges.end(),
                     [&](const index_range& r) { return r.lo <= i && i <= r.hi; });
}

/// Puts `piece` in place of the samples (a, b] and keeps the rest in step: the running totals,
/// the waypoints (the replaced ones out, the piece's own in, those elsewhere the same poses) and
/// the changed ranges, whose indices after the piece move by the change in its number of
/// samples while those inside it become its end. The piece's samples are changed (a's pose and
/// the direction into it stay). Returns the index of the piece's end.
std::size_t replace_piece(const hybrid_domain& d, sampled_path& path, std::size_t a, std::size_t b,
                          const sampled_path& piece, double waypoint_spacing, running_totals& t,
                          std::vector<std::size_t>& waypoints, std::vector<index_range>& changed,
                          std::vector<index_range>& changed_now) {
  path.erase(path.begin() + static_cast<std::ptrdiff_t>(a) + 1,
             path.begin() + static_cast<std::ptrdiff_t>(b) + 1);
  path.insert(path.begin() + static_cast<std::ptrdiff_t>(a) + 1, piece.begin(), piece.end());
  t = totals_of(d, path);
  const std::size_t end = a + piece.size();
  const auto moved = [&](std::size_t i) { return i <= a ? i : i <= b ? end : i - b + end; };
  std::vector<std::size_t> edited;
  for (const std::size_t i : waypoints)
    if (i <= a) edited.push_back(i);
  append_waypoints_between(path, t.arc, a, end, waypoint_spacing, edited);
  for (const std::size_t i : waypoints)
    if (i >= b) edited.push_back(moved(i));
  waypoints = std::move(edited);
  for (auto* list : {&changed, &changed_now})
    for (index_range& r : *list)
      r = {moved(r.lo), moved(r.hi)};
  changed_now.push_back({a + 1, end});
  return end;
}

} // namespace

double sampled_cost(const hybrid_domain& d, const sampled_path& path) {
  return path.empty() ? 0.0 : totals_of(d, path).cost.back();
}

shortcut_stats shortcut(const hybrid_domain& d, sampled_path& path, double step,
                        const shortcut_options& o) {
  if (path.empty()) return {};
  const double penalty = d.options().switch_penalty;
  // The running totals change only when a piece is replaced. The waypoints are edited with the
  // path (the replaced ones out, the new piece's in), so those elsewhere stay the same poses.
  running_totals t = totals_of(d, path);
  std::vector<std::size_t> waypoints{0};
  append_waypoints_between(path, t.arc, 0, path.size() - 1, o.waypoint_spacing, waypoints);
  if (path.size() > 1) waypoints.push_back(path.size() - 1);
  shortcut_stats stats;
  stats.cost_before = t.cost.back();

  // Passes from the start to the end, until one replaces nothing: a replacement gives new
  // waypoints and new directions at its ends, and pieces from or to them are worth trying.
  std::vector<index_range> changed, changed_now;
  for (bool first = true; (first || !changed.empty()) && stats.attempts < o.max_attempts;
       first = false) {
    changed_now.clear();
    // An attempt reads the poses at a and b, the directions into a and after b, and the cost
    // of the piece between. When none of those samples changed since the attempt was last made,
    // it would fail again: its word is the same, and the piece costs no more than it did (every
    // replacement lowers the cost of the pieces over it).
    const auto changed_since = [&](std::size_t i) {
      return first || in_any(changed, i) || in_any(changed_now, i);
    };
    std::size_t a = 0; // the waypoint shortcuts start from
    while (a + 1 < path.size() && stats.attempts < o.max_attempts) {
      const pose2d from = path[a].first;
      const int dir_in = a == 0 ? 0 : path[a].second;
      bool replaced = false;
      for (std::size_t w = waypoints.size(); w-- > 0 && stats.attempts < o.max_attempts;) {
        const std::size_t b = waypoints[w];
        if (b <= a) break;
        const bool has_next = b + 1 < path.size();
        if (!changed_since(a) && !changed_since(b) && !(has_next && changed_since(b + 1))) continue;
        const pose2d to = path[b].first;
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
        ++stats.replaced;
        const std::size_t end =
            replace_piece(d, path, a, b, piece, o.waypoint_spacing, t, waypoints, changed, changed_now);
        a = end; // the piece is the cheapest curve between its ends: go on from its end
        replaced = true;
        break;
      }
      if (replaced) continue;
      // Nothing cheaper from here: the next waypoint.
      const auto next = std::upper_bound(waypoints.begin(), waypoints.end(), a);
      a = next == waypoints.end() ? path.size() : *next;
    }
    changed.swap(changed_now);
  }
  stats.cost_after = t.cost.back();
  return stats;
}

} // namespace mhs::parking
