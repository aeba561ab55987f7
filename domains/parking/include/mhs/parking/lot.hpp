// Parking lots built from the seed paper's description: an entry at (0, 10, 0) on the west side,
// four rows of numbered slots around a central island, parked cars in every other slot, kerbs
// and walls. Slots 1..2k line the entry lane (driving east); slots 2k+1..4k line the far lane
// (driving west), which is reached only around the island's east end, so a far slot near the
// west wall (slot 27 of the default 28) needs a path of about 90 m. Slot sizes follow the car.
// Each slot gives two cases: enter (entry -> slot) and exit (slot -> out through the entry).
#pragma once

#include <string>
#include <vector>

#include "mhs/parking/scenario.hpp"
#include "mhs/parking/vehicle.hpp"

namespace mhs::parking {

enum class lot_layout { parallel, perpendicular };
enum class lot_use { enter, exit };
std::string to_string(lot_layout l);
std::string to_string(lot_use u);

struct lot_options {
  lot_layout layout = lot_layout::parallel;
  int slots = 28;   ///< numbered 1..slots, in rows of ceil(slots / 4)
  double aisle = 0; ///< lane width, metres; 0 picks 6 m (parallel) or 7 m (perpendicular)
};

/// One generated case, in the lot's own coordinates (what a TPCAP file holds).
struct lot_case {
  std::string name; ///< e.g. "parallel_enter_27"
  lot_layout layout{};
  lot_use use{};
  int slot = 0;
  char row =
      'A'; ///< A (south wall), B (island, south side), C (island, north side), D (north wall)
  bool around_island = false; ///< the slot lies on the far lane
  pose2d start, goal;
  std::vector<polygon> obstacles;
};

/// Every slot's enter and exit case, slot by slot. Throws std::invalid_argument for fewer than
/// 1 or more than 400 slots, or an aisle outside [3, 30] m.
std::vector<lot_case> generate_lot(const lot_options& o, const vehicle& v);

/// The case as TPCAP CSV text (one line, CRLF-free), readable by parse_tpcap.
std::string tpcap_csv(const lot_case& c);

} // namespace mhs::parking
