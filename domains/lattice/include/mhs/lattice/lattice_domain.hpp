// The (x, y, heading) state lattice as a search problem: states are cells of the map with a
// heading bin, successors are the primitives of the state's heading. Every primitive is turned
// once, at construction, into an action: its end offset, its cost without the map, and the
// cells it must find free, as offsets into a padded copy of the map (a border of unknown cells
// as wide as the widest primitive, so no successor needs a bounds check):
// - the centre cells SBPL's cost reads (the cells of its intermediate poses, with the start and
//   end cells), below center_threshold;
// - every other cell the centre sweeps between those poses, below center_threshold;
// - every cell the footprint sweeps (robot/footprint.hpp), below body_threshold.
// So an accepted motion is free over its whole sweep. Costs (cost_model):
// - sbpl: SBPL's EnvironmentNAVXYTHETALAT action cost, ceil(1000 * max(linear time, turning
//   time)) * additionalactioncostmult * (1 + the largest cost of its centre cells);
// - length: metres along the poses (times reverse_penalty when it backs), plus
//   rotation_penalty metres per radian turned in place.
// States are one integer, padded cell * headings + heading, below key_bound(): engines index
// nodes directly, and the headings of a cell share cache lines. predecessors() runs the same actions backwards, for backward and bidirectional search.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "mhs/lattice/environment.hpp"
#include "mhs/lattice/primitives.hpp"
#include "mhs/robot/footprint.hpp"

namespace mhs::lattice {

enum class cost_model { sbpl, length };

struct cost_options {
  cost_model model = cost_model::sbpl;
  double reverse_penalty = 1.0;  ///< length model: factor on a motion that backs
  double rotation_penalty = 0.2; ///< length model: metres per radian turned in place
};

class lattice_domain {
public:
  using state_type = std::uint32_t;
  using key_type = std::uint32_t;
  using cost_type = double;
  static constexpr double infinite = std::numeric_limits<double>::infinity();

  struct action {
    std::int32_t target = 0;     ///< padded-cell offset of the end cell
    std::int32_t dx = 0, dy = 0; ///< end cell, relative
    std::uint16_t start_heading = 0, end_heading = 0;
    double base_cost = 0;        ///< the cost before the map's multiplier
    std::uint32_t cost_begin = 0, center_begin = 0, body_begin = 0, body_end = 0; ///< into offsets
    std::uint32_t primitive = 0; ///< index in the primitive set
    std::uint8_t reach = 0;      ///< the largest |dx| or |dy| of any cell it checks
  };

  lattice_domain(const environment& env, const primitive_set& prims, const robot::footprint& shape,
                 const cost_options& costs);

  key_type key(state_type s) const { return s; }
  std::size_t key_bound() const { return static_cast<std::size_t>(cells_) * headings_; }

  template <class Sink> void successors(state_type s, Sink&& sink) const {
    const std::uint32_t c = cell_of(s);
    for (const action& a : actions_[s - c * headings_]) {
      const double cost = cost_from(a, static_cast<std::int32_t>(c));
      if (cost < infinite) sink(make(c + static_cast<std::uint32_t>(a.target), a.end_heading), cost);
    }
  }

  template <class Sink> void predecessors(state_type s, Sink&& sink) const {
    const std::uint32_t c = cell_of(s);
    for (const action& a : into_[s - c * headings_]) {
      const std::int32_t from = static_cast<std::int32_t>(c) - a.target;
      // A start in the border (or past it) reads unknown: test it before the action's offsets.
      if (from < 0 || from >= static_cast<std::int32_t>(cells_) ||
          cost_[static_cast<std::size_t>(from)] >= center_threshold_)
        continue;
      const double cost = cost_from(a, from);
      if (cost < infinite) sink(make(static_cast<std::uint32_t>(from), a.start_heading), cost);
    }
  }

  /// What a motion from a cell must find: its base cost, its reach (the largest |dx| or |dy| of
  /// its cells) and its cells as offsets: those SBPL's cost reads, the rest of the centre's, the
  /// footprint's.
  struct cell_test {
    std::uint8_t reach;
    double base;
    std::span<const std::int32_t> cost, center, body;
  };

  /// The cost of a motion from padded cell c, or infinite when a cell it needs is blocked. The
  /// one cell test, for the actions and for the relaxed moves of the 2D table alike.
  double cost_over(std::int32_t c, const cell_test& t) const {
    // Every cell within the motion's reach is free and costs nothing: no cell to test.
    if (quiet_[static_cast<std::size_t>(c)] > t.reach) return t.base;
    std::uint8_t worst = 0;
    const std::uint8_t* m = cost_.data() + c;
    for (const std::int32_t o : t.cost) {
      const std::uint8_t v = m[o];
      if (v >= center_threshold_) return infinite;
      worst = v > worst ? v : worst;
    }
    for (const std::int32_t o : t.center)
      if (m[o] >= center_threshold_) return infinite;
    for (const std::int32_t o : t.body)
      if (m[o] >= body_threshold_) return infinite;
    return multiplied_ ? t.base * (worst + 1) : t.base;
  }

  /// The cost of action a from padded cell c, or infinite when a cell it needs is blocked.
  double cost_from(const action& a, std::int32_t c) const {
    const std::int32_t* o = offsets_.data();
    return cost_over(c, {a.reach, a.base_cost, {o + a.cost_begin, o + a.center_begin},
                         {o + a.center_begin, o + a.body_begin}, {o + a.body_begin, o + a.body_end}});
  }

  // Coordinates: map cells (x, y) and heading bins.
  state_type state(int x, int y, int heading) const {
    return make(static_cast<std::uint32_t>(padded(x, y)), static_cast<std::uint32_t>(heading));
  }
  state_type make(std::uint32_t cell, std::uint32_t heading) const { return cell * headings_ + heading; }
  /// The padded cell of a state (a shift when the heading count is a power of two).
  std::uint32_t cell_of(state_type s) const { return shift_ >= 0 ? s >> shift_ : s / headings_; }
  int heading_of(state_type s) const { return static_cast<int>(s - cell_of(s) * headings_); }
  int x_of(state_type s) const { return static_cast<int>(cell_of(s) % static_cast<std::uint32_t>(pw_)) - pad_; }
  int y_of(state_type s) const { return static_cast<int>(cell_of(s) / static_cast<std::uint32_t>(pw_)) - pad_; }
  std::int32_t padded(int x, int y) const { return (y + pad_) * pw_ + (x + pad_); }

  /// True when the footprint at the centre of (x, y) with this heading covers no blocked cell.
  bool pose_free(int x, int y, int heading) const;
  /// The cheapest action leading from `from` to `to`, or nullptr.
  const action* edge(state_type from, state_type to) const;
  /// The motion of action a from state s as world poses (metres, radians), the start included.
  std::vector<pose2> motion(state_type s, const action& a) const;

  const std::vector<action>& actions(int heading) const { return actions_[static_cast<std::size_t>(heading)]; }
  const std::vector<action>& all_actions() const { return all_; }
  const std::vector<std::int32_t>& offsets() const { return offsets_; }
  const std::vector<std::uint8_t>& padded_costs() const { return cost_; }
  bool multiplied() const { return multiplied_; }
  std::uint8_t center_threshold() const { return center_threshold_; }
  std::uint8_t body_threshold() const { return body_threshold_; }
  int headings() const { return static_cast<int>(headings_); }
  int pad() const { return pad_; }
  int padded_width() const { return pw_; }
  /// Cells in the padded map.
  std::uint32_t cells() const { return cells_; }
  const environment& env() const { return *env_; }
  const primitive_set& primitives() const { return *prims_; }
  double cell_size() const { return env_->map.cell_size; }

private:
  /// The padded map (pad_ known): its size, the state shift, the costs and their quiet distance.
  void pad_map();
  /// Action a's cells as offsets into the padded map, and its reach.
  void take_cells(action& a, const std::vector<robot::cell2>& cost, const std::vector<robot::cell2>& center,
                  const std::vector<robot::cell2>& body);

  const environment* env_;
  const primitive_set* prims_;
  robot::footprint shape_;
  std::uint32_t headings_ = 0;
  int shift_ = -1; ///< log2(headings_) when it is a power of two
  int pad_ = 0, pw_ = 0, ph_ = 0;
  std::uint32_t cells_ = 0;
  std::uint8_t center_threshold_ = 0, body_threshold_ = 0;
  bool multiplied_ = true;
  std::vector<std::uint8_t> cost_; ///< padded map
  std::vector<std::uint8_t> quiet_; ///< robot::quiet_distance of cost_ (0 if a threshold is 0)
  std::vector<std::int32_t> offsets_;
  std::vector<action> all_;
  std::vector<std::vector<action>> actions_;        ///< by start heading
  std::vector<std::vector<action>> into_;           ///< by end heading
};

/// SBPL's time-based cost of a primitive without the map: ceil(1000 * max(linear distance / v,
/// turned angle / (pi / 4 / time_to_turn_45))) * cost_mult, computed as SBPL computes it.
long long sbpl_base_cost(const primitive& p, const primitive_set& s, double nominal_velocity,
                         double time_to_turn_45);

} // namespace mhs::lattice
