// Plan output: the JSON document (schema in docs/parking.md, read by independent checkers) and
// an SVG picture: obstacles, start and goal footprints, the path (forward and reverse in two
// colours) with a footprint about every metre, and optionally the expanded states.
#pragma once

#include <string>

#include "mhs/parking/planner.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/vehicle.hpp"

namespace mhs::parking {

std::string plan_json(const plan_result& r, const std::string& planner,
                      const std::string& case_name, const vehicle& v);
std::string plan_svg(const plan_result& r, const scenario& s, const vehicle& v, bool show_expanded);

} // namespace mhs::parking
