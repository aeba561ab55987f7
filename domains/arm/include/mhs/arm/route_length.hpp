// The shortest route from a point to a cell's square that enters no blocked cell: a bound on the
// arm a goal takes. A valid arm's links form such a route from the base to the end effector, so
// an arm whose links sum to less than the route from its base to the goal cell cannot reach it
// (the plan's proof "route"; the straight line, proof "reach", is the case with nothing in the
// way).
// Exact inside the world (a link stays inside it, and a segment between two points of the world
// does too): a taut route bends only at corners of blocked squares that have one blocked square
// of the four round them, or two diagonal ones, the world's outside counting as blocked. So it
// is a Dijkstra over those corners, where
// two see each other when the segment between them enters no blocked square's interior (one
// that only touches a square counts as clear, which again can only shorten a route). A route
// ends at a corner of the goal square, or at the point of the square nearest its last corner
// where the segment there is clear. With over 256 corners that a route shorter than `beyond`
// could bend round (a cluttered world), it gives the straight line's length instead, still a
// bound, so that the test stays within milliseconds.
#pragma once

#include "mhs/arm/robarm.hpp"
#include "mhs/robot/swept_cells.hpp"

namespace mhs::arm {

/// The length of the shortest route from `from` (cell units, as arm_domain's points) to the
/// square of cell (gx, gy), if it is at most `beyond`; otherwise some value above `beyond` (the
/// search for it stops once every route is known to be longer).
double shortest_route_to_cell(const arm_environment& env, robot::point2 from, int gx, int gy, double beyond);

/// Whether segment [a, b] enters the interior of a blocked cell of env (cells outside the world
/// count as free).
bool enters_blocked_cell(const arm_environment& env, robot::point2 a, robot::point2 b);

} // namespace mhs::arm
