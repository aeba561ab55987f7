// Heuristics for the state lattice, each a callable state -> cost:
// - relaxed_cost_to_go: SBPL's 2D cost-to-go, made exact for this lattice. A Dijkstra from the
//   goal cell over the cells, where a move by (dx, dy) stands for every action with that
//   displacement: it costs their least base cost times 1 + the largest cost among the centre
//   cells they all read, and needs free only the cells they all need free. Every lattice move
//   projects onto such a move that costs no more and is allowed whenever it is, so the table is
//   a lower bound on the cost-to-go and consistent (h(s) <= c(s, s') + h(s')).
//   It is never below the Euclidean bound: a move's base cost is at least the least cost per
//   cell of any action times its length, and its multiplier at least 1. So a max of the two, which
//   the table once took at every cell, would change nothing.
// - euclidean_cost_to_go: the straight-line distance times the least base cost per metre of any
//   moving action; consistent for the same reason.
// - free_space_cost_to_go: the exact lattice cost-to-go with no obstacles and no cell costs, in
//   a window around the goal (heading aware), 0 outside it; with a 2D table, the extra queues'.
// - turn_aware_cost_to_go: the 2D table plus the turn to face its best move (inadmissible).
// The heading-aware table over the whole map, on blocks, is block_heading_table.hpp.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <stop_token>
#include <vector>

#include "mhs/lattice/lattice_domain.hpp"
#include "mhs/search/bucket_queue.hpp"
#include "mhs/search/deferred_heuristics.hpp"
#include "mhs/search/page_buffer.hpp"
#include "mhs/search/result.hpp"

namespace mhs::lattice {

struct relaxed_move;

class euclidean_cost_to_go {
public:
  euclidean_cost_to_go(const lattice_domain& d, int x, int y);
  double operator()(lattice_domain::state_type s) const;

private:
  const lattice_domain* domain_;
  int gx_, gy_;
  double per_cell_ = 0; ///< least base cost per cell of displacement
};

/// The relaxed table is settled lazily, nearest cell first (by buckets as wide as the least
/// move's cost, which settle the same values as a heap: bucket_queue.hpp), only as far as
/// lookups need: a lookup settles cells until its own is. The values are those of the whole
/// table, so the heuristic is the same function, consistent, whatever order the lookups come
/// in. One object serves one search at a time (lookups change its internals), and a second
/// thread may settle it ahead of that search (settle_ahead): the cells settle in the same order
/// whoever settles them, so the values, and the best moves, are the same.
class relaxed_cost_to_go {
public:
  /// The cost from every cell to (x, y); with from_source, the cost from (x, y) to every cell
  /// (the backward search's heuristic).
  relaxed_cost_to_go(const lattice_domain& d, int x, int y, bool from_source = false);
  ~relaxed_cost_to_go();
  relaxed_cost_to_go(const relaxed_cost_to_go&) = delete;
  relaxed_cost_to_go& operator=(const relaxed_cost_to_go&) = delete;

  double operator()(lattice_domain::state_type s) const { return at(domain_->cell_of(s)); }
  /// The value where s's cell is settled, else a lower bound on it of at least `enough`: the
  /// least value that an unsettled cell can still take, settling cells until it reaches
  /// `enough` or s's cell settles (deferred_heuristics.hpp).
  heuristic_estimate estimate(lattice_domain::state_type s, double enough) const {
    const std::uint32_t c = domain_->cell_of(s);
    if (is_settled(c)) return {dist_[c], true}; // without reading the settler's cache line
    // The bound holds for every cell still unsettled when it was written, so for c if c is
    // found unsettled after the bound was read.
    const double below = unsettled_from_.load(std::memory_order_acquire);
    if (is_settled(c)) return {dist_[c], true};
    return below >= enough ? heuristic_estimate{below, false} : settle_towards(c, enough);
  }
  /// The value at a padded cell (+infinity where the relaxed graph cannot reach).
  double at(std::uint32_t padded_cell) const;
  double at_cell(int x, int y) const;
  /// The direction (radians, map frame) of the cheapest relaxed move at a settled cell: towards
  /// the target for a cost-to-go, arriving for a cost-from-source.
  double travel(std::uint32_t padded_cell) const { return travel_[padded_cell]; }
  /// Settles cells until padded_cell is settled, or until `watch` says to stop (then it says
  /// why; the table stays whole and resumes where it stopped). A search cannot stop inside a
  /// lookup, so a planner settles out to its start cell this way first, under the plan's limits.
  stop_reason settle(std::uint32_t padded_cell, stop_watch& watch) const;
  /// Settles every cell (for pictures and tests).
  void settle_all() const;
  /// Settles cells, nearest first, until `stop` is requested or every reachable cell is
  /// settled; meant for a thread of its own while one search looks cells up. A lookup reads a
  /// settled cell without waiting; for another, it takes over the settling (this thread then
  /// waits its turn) until its cell is settled.
  void settle_ahead(std::stop_token stop) const;

private:
  bool step() const;
  heuristic_estimate settle_towards(std::uint32_t padded_cell, double enough) const;
  bool is_settled(std::uint32_t padded_cell) const {
    return std::atomic_ref<std::uint8_t>(settled_[padded_cell]).load(std::memory_order_acquire);
  }

  static constexpr double blocked = -1; ///< a blocked cell's value in dist_, never settled

  const lattice_domain* domain_;
  std::vector<relaxed_move> moves_;
  bool from_source_;
  // By padded cell; a map's worth each, so they come in huge pages.
  mutable page_buffer<double> dist_;          ///< filled at once
  mutable page_buffer<float> travel_;         ///< written with the value, read where settled
  mutable page_buffer<std::uint8_t> settled_; ///< filled at once
  mutable bucket_queue<std::int32_t> open_; ///< buckets as wide as the least move's cost
  mutable std::mutex settling_;           ///< held by whoever steps the Dijkstra
  mutable std::atomic<bool> wanted_{false}; ///< a lookup waits for settling_
  /// No cell unsettled now will settle below this (+infinity once every reachable cell is).
  mutable std::atomic<double> unsettled_from_{0.0};
};

/// For the extra queues: the 2D table plus the least cost of turning from the state's heading to
/// the table's best move there (or to backing along it). Not admissible: it guides, the anchor
/// bounds.
/// The least base cost per radian of heading change over the actions.
double least_cost_per_radian(const lattice_domain& d);
/// The smaller turn from s's heading to face `direction` or to back along it.
double turn_to_face(const lattice_domain& d, lattice_domain::state_type s, double direction);

template <class Table> class turn_aware_cost_to_go {
public:
  turn_aware_cost_to_go(const lattice_domain& d, const Table& table)
      : domain_(&d), table_(&table), per_radian_(least_cost_per_radian(d)) {}
  double operator()(lattice_domain::state_type s) const {
    const std::uint32_t c = domain_->cell_of(s);
    return turned(s, c, table_->at(c)); // settles c, so its direction is known
  }
  /// The table's estimate, with the turn where that is exact (the bound leaves the turn out).
  heuristic_estimate estimate(lattice_domain::state_type s, double enough) const {
    const heuristic_estimate e = table_->estimate(s, enough);
    return e.exact ? heuristic_estimate{turned(s, domain_->cell_of(s), e.value), true} : e;
  }

private:
  double turned(lattice_domain::state_type s, std::uint32_t c, double h) const {
    if (!(h < lattice_domain::infinite) || h == 0) return h;
    return h + per_radian_ * turn_to_face(*domain_, s, table_->travel(c));
  }

  const lattice_domain* domain_;
  const Table* table_;
  double per_radian_ = 0; ///< least base cost per radian of heading change
};



class free_space_cost_to_go {
public:
  /// The cost to (x, y, heading), or with from_source the cost from it; 0 outside the window.
  free_space_cost_to_go(const lattice_domain& d, int x, int y, int heading, bool from_source = false,
                        int radius_cells = 32);
  double operator()(lattice_domain::state_type s) const;

private:
  const lattice_domain* domain_;
  int gx_, gy_, r_, side_;
  std::vector<double> table_;
};

} // namespace mhs::lattice
