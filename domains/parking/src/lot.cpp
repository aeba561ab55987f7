#include "mhs/parking/lot.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "mhs/parking/collision.hpp"

namespace mhs::parking {

std::string to_string(lot_layout l) {
  return l == lot_layout::parallel ? "parallel" : "perpendicular";
}
std::string to_string(lot_use u) {
  return u == lot_use::enter ? "enter" : "exit";
}

namespace {

constexpr double wall = 0.3;   // wall thickness
constexpr double median = 1.0; // the island's kerb between its two rows
constexpr double apron = 3.0;  // free space between the west wall and the first slot
constexpr double entry_y = 10.0;
constexpr double road = 10.0; // the entry road west of the gate, closed at its far end

polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// The lot's geometry: four rows of slots along two lanes around the island.
struct lot_geometry {
  double along = 0, depth = 0, aisle = 0; // slot size along the row and into it; lane width
  int per_row = 0;
  double x_end = 0, x_east = 0; // end of the rows; the east wall
  double row_y[4]{};            // lower edge of rows A, B, C, D
  double y_south = 0, y_north = 0;

  lot_geometry(const lot_options& o, const vehicle& v) {
    const bool parallel = o.layout == lot_layout::parallel;
    along = parallel ? v.length() + 1.5 : v.width + 0.7;
    depth = parallel ? v.width + 0.5 : v.length() + 0.5;
    aisle = o.aisle > 0 ? o.aisle : parallel ? 6.0 : 7.0;
    per_row = (o.slots + 3) / 4;
    x_end = apron + per_row * along;
    x_east = x_end + aisle;
    row_y[0] = entry_y - aisle / 2 - depth;
    row_y[1] = entry_y + aisle / 2;
    row_y[2] = row_y[1] + depth + median;
    row_y[3] = row_y[2] + depth + aisle;
    y_south = row_y[0];
    y_north = row_y[3] + depth;
  }

  /// Row (0..3) and the slot's west edge; rows C and D are numbered from the east.
  std::pair<int, double> place(int slot) const {
    const int i = slot - 1, row = i / per_row, pos = i % per_row;
    return {row, row < 2 ? apron + pos * along : x_end - (pos + 1) * along};
  }

  /// The rear-axle pose that centres the car in the slot. Parallel: along the lane's driving
  /// direction (east on the entry lane, west on the far lane). Perpendicular: backed in, the nose
  /// toward the lane.
  pose2d slot_pose(int slot, const vehicle& v, lot_layout layout) const {
    const auto [row, x] = place(slot);
    constexpr double pi = std::numbers::pi;
    const double theta = layout == lot_layout::parallel ? (row < 2 ? 0.0 : pi)
                                                        : (row == 0 || row == 2 ? pi / 2 : -pi / 2);
    const double cx = x + along / 2, cy = row_y[row] + depth / 2;
    const double centre_offset = (v.front() + v.rear()) / 2;
    return {cx - centre_offset * std::cos(theta), cy - centre_offset * std::sin(theta), theta};
  }

  /// Walls with the entry gap and the entry road (so the lot is closed: no way around it
  /// outside), and the island (its kerb plus a block closing the far lane's west end).
  std::vector<polygon> fixed_obstacles() const {
    const double lane_lo = entry_y - aisle / 2, lane_hi = entry_y + aisle / 2;
    return {box(-road - wall, lane_lo - wall, 0, lane_lo),
            box(-road - wall, lane_hi, 0, lane_hi + wall),
            box(-road - wall, lane_lo, -road, lane_hi),
            box(-wall, y_south - wall, x_east + wall, y_south),
            box(-wall, y_north, x_east + wall, y_north + wall),
            box(x_east, y_south, x_east + wall, y_north),
            box(-wall, y_south, 0, lane_lo),
            box(-wall, lane_hi, 0, y_north),
            box(0, row_y[1] + depth, x_end, row_y[2]),
            box(0, row_y[1], apron, row_y[2] + depth)};
  }
};

polygon car_polygon(const vehicle& v, const pose2d& p) {
  const auto corners = footprint(v, p);
  return {corners.begin(), corners.end()};
}

} // namespace

std::vector<lot_case> generate_lot(const lot_options& o, const vehicle& v) {
  if (o.slots < 1 || o.slots > 400) throw std::invalid_argument("the lot needs 1 to 400 slots");
  if (o.aisle != 0 && (o.aisle < 3 || o.aisle > 30))
    throw std::invalid_argument("the aisle must be 3 to 30 m wide");
  const lot_geometry g(o, v);
  const std::vector<polygon> fixed = g.fixed_obstacles();
  const pose2d entry{0, entry_y, 0}, way_out{0, entry_y, std::numbers::pi};
  std::vector<lot_case> cases;
  for (int slot = 1; slot <= o.slots; ++slot) {
    std::vector<polygon> obstacles = fixed;
    for (int other = 1; other <= o.slots; ++other)
      if (other != slot) obstacles.push_back(car_polygon(v, g.slot_pose(other, v, o.layout)));
    const int row = g.place(slot).first;
    const pose2d in_slot = g.slot_pose(slot, v, o.layout);
    for (const lot_use use : {lot_use::enter, lot_use::exit}) {
      lot_case c;
      c.name = to_string(o.layout) + "_" + to_string(use) + "_" + std::to_string(slot);
      c.layout = o.layout;
      c.use = use;
      c.slot = slot;
      c.row = static_cast<char>('A' + row);
      c.around_island = row >= 2;
      c.start = use == lot_use::enter ? entry : in_slot;
      c.goal = use == lot_use::enter ? in_slot : way_out;
      c.obstacles = obstacles;
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

std::string tpcap_csv(const lot_case& c) {
  std::ostringstream o;
  o.precision(12);
  o << c.start.x << ',' << c.start.y << ',' << c.start.theta << ',' << c.goal.x << ',' << c.goal.y
    << ',' << c.goal.theta << ',' << c.obstacles.size();
  for (const auto& p : c.obstacles)
    o << ',' << p.size();
  for (const auto& p : c.obstacles)
    for (const auto& q : p)
      o << ',' << q.x << ',' << q.y;
  o << '\n';
  return o.str();
}

} // namespace mhs::parking
