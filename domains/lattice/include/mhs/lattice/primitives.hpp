// Motion primitives for an (x, y, heading) lattice, read from SBPL .mprim files or Nav2 lattice
// output.json files into one primitive_set. A primitive starts at the centre of a cell with a
// heading bin and ends at the centre of the cell (dx, dy) away with another bin; its
// intermediate poses (metres and radians, relative to the start cell's centre, the first being
// the start pose) describe the motion, taken as straight-line interpolation between them.
// Loaders check what SBPL checks (the end pose matches endpose_c, counts agree) and that every
// heading has a primitive; errors are input_error "FILE: line N: ...".
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mhs::lattice {

struct pose2 {
  double x = 0, y = 0, theta = 0;
};

struct primitive {
  int start_heading = 0;
  int dx = 0, dy = 0;   ///< end cell, relative to the start cell
  int end_heading = 0;  ///< normalised to [0, num_headings)
  int cost_mult = 1;    ///< SBPL's additionalactioncostmult (1 for Nav2 files)
  bool reverse = false; ///< the robot backs along it (it moves against its heading)
  std::vector<pose2> poses;
  std::size_t line = 0; ///< where it starts in its file (0 for JSON)
};

struct primitive_set {
  std::string source; ///< file name, for messages
  std::string motion_model = "sbpl"; ///< "sbpl", or Nav2's diff | omni | ackermann
  double resolution = 0.0;           ///< metres per cell
  int num_headings = 0;
  std::vector<double> heading_angles; ///< radians in [0, 2 pi), one per bin
  bool uniform_headings = true;       ///< bins are 2 pi k / num_headings
  std::optional<double> min_turning_radius;
  std::vector<primitive> primitives;

  /// The bin of a continuous heading: SBPL's rule (the bin whose centre is nearest; for uniform
  /// bins, floor((theta + half a bin) / bin) mod n).
  int heading_of(double theta) const;
  /// True when every primitive can be driven backwards: some primitive from its end heading
  /// moves by (-dx, -dy) to its start heading.
  bool reversible() const;
};

/// Adds, for every primitive from heading bin h, the same motion driven backwards from the bin
/// opposite h (the robot faces the other way; marked reverse), where that bin exists. This is how
/// Nav2's lattice planner reverses with its forward-only files.
void add_reverse_primitives(primitive_set& s);

/// SBPL's CONTXY2DISC: the cell index of a coordinate (metres) on cells of this size.
int sbpl_cell_index(double x, double cell);

/// SBPL's angle normalisation to [0, 2 pi).
double normalize_angle(double a);
/// SBPL's smallest unsigned difference of two angles, in [0, pi].
double min_unsigned_angle_diff(double a, double b);

primitive_set parse_mprim(const std::string& text, const std::string& name);
primitive_set parse_nav2_lattice(const std::string& text, const std::string& name);
/// By extension: .json is a Nav2 lattice file, anything else an SBPL .mprim file.
primitive_set load_primitives(const std::string& path);

} // namespace mhs::lattice
