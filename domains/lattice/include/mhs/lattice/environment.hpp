// What a lattice plan runs on: a costmap with its thresholds and, for SBPL's cost model, the
// robot's speeds. Loaders for SBPL's nav3d .cfg files (EnvironmentNAVXYTHETALAT), ROS
// map_server maps (.yaml) and MovingAI maps (.map) fill the one type; load_environment picks by
// extension. Errors are input_error "FILE: line N: ...".
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "mhs/lattice/primitives.hpp"
#include "mhs/robot/costmap.hpp"

namespace mhs::lattice {

struct environment {
  std::string source;   ///< file name
  std::string format;   ///< "sbpl", "ros" or "movingai"
  robot::costmap map;
  /// A cell is blocked for the robot's centre at or above center_threshold (SBPL's
  /// cost_inscribed_thresh) and for any cell its footprint covers at or above body_threshold
  /// (SBPL's obsthresh).
  std::uint8_t center_threshold = robot::lethal_cost;
  std::uint8_t body_threshold = robot::lethal_cost;
  double nominal_velocity = 1.0;   ///< m/s (SBPL's nominalvel)
  double time_to_turn_45 = 2.0;    ///< s (SBPL's timetoturn45degsinplace)
  std::optional<pose2> start, goal; ///< the file's own, in the map frame (SBPL only)
  bool resampled = false;          ///< the map was resampled to the primitives' cell size
  double source_cell_size = 0.0;   ///< the file's cell size before any resampling
};

environment parse_sbpl_environment(const std::string& text, const std::string& name);
/// .cfg: SBPL; .yaml / .yml: ROS; .map: MovingAI (cell_size = the primitives' resolution).
environment load_environment(const std::string& path, double movingai_cell_size);

/// Resamples the map to the primitives' resolution when it differs (conservatively: a cell takes
/// the largest cost of the pixels it overlaps) and records that it did.
void match_resolution(environment& env, double resolution);

} // namespace mhs::lattice
