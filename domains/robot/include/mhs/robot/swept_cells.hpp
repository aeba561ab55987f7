// Exact cell tests for motions on a grid, shared by the robot domains. Coordinates are in cell
// units: cell (i, j) is the square [i, i + 1] x [j, j + 1]. Each function appends the cells a
// shape meets to `out` (duplicates possible; callers sort and unique them once per primitive).
// - segment_interior_cells: the cells whose open interior a segment passes through, plus the
//   cells holding its two ends. A point robot following the segment occupies exactly these.
// - cells_within: the cells whose closed square lies within distance r of a segment (r = 0: the
//   cells the closed segment touches). A disk of radius r following the segment sweeps exactly
//   these.
// - polygon_cells_within: the cells within distance r of a polygon's closed region.
// Each walks the shape row by row: its cost is about the cells it returns, plus a few per row.
#pragma once

#include <vector>

namespace mhs::robot {

struct point2 {
  double x = 0, y = 0;
};
struct cell2 {
  int x = 0, y = 0;
  friend bool operator==(const cell2&, const cell2&) = default;
  friend auto operator<=>(const cell2&, const cell2&) = default;
};

/// Distance between segment [a, b] and the closed unit square of cell c (0 when they meet).
double segment_square_distance(point2 a, point2 b, cell2 c);
/// True when segment [a, b] passes through the open interior of cell c.
bool segment_meets_interior(point2 a, point2 b, cell2 c);
/// True when point p lies in the closed polygon (even-odd rule; boundary counts as inside).
bool polygon_contains(const std::vector<point2>& polygon, point2 p);

void segment_interior_cells(point2 a, point2 b, std::vector<cell2>& out);
void cells_within(point2 a, point2 b, double r, std::vector<cell2>& out);
void polygon_cells_within(const std::vector<point2>& polygon, double r, std::vector<cell2>& out);

/// Sorts and removes duplicates.
void sort_unique(std::vector<cell2>& cells);

} // namespace mhs::robot
