// A parking case: start and goal poses (rear-axle centre) and obstacle polygons. The TPCAP
// loader moves the origin to the start pose (in double: Cases 13-15 sit near 1e10) and keeps the
// offset to move results back; headings are normalised; repeated vertices are dropped.
#pragma once

#include <string>
#include <vector>

#include "mhs/heuristics/reeds_shepp.hpp"

namespace mhs::parking {

struct point {
  double x = 0, y = 0;
};
using polygon = std::vector<point>;

/// An axis-aligned box, [x0, x1] x [y0, y1].
struct bounding_box {
  double x0, y0, x1, y1;
};

struct scenario {
  std::string name;
  pose2d start, goal;             ///< in the local frame (origin at the start position)
  std::vector<polygon> obstacles; ///< in the local frame
  point origin;                   ///< the local frame's origin in the file's coordinates

  pose2d to_file(const pose2d& p) const { return {p.x + origin.x, p.y + origin.y, p.theta}; }
  /// The bounding box of the start and goal positions and every obstacle vertex.
  bounding_box bounds() const;
};

/// Parses TPCAP CSV text (see tests/data/tpcap/SOURCE.md). Throws mhs::input_error.
scenario parse_tpcap(const std::string& text, const std::string& name);
scenario load_tpcap(const std::string& path);

} // namespace mhs::parking
