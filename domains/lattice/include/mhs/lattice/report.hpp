// A lattice plan's JSON (the shape of `mhs plan --json`: status, planner, cost, path, kpis) and
// its SVG picture: the map, the path with the footprint drawn at intervals, start and goal, and
// optionally the expanded cells, with a legend and a scale bar.
#pragma once

#include <string>

#include "mhs/lattice/planner.hpp"

namespace mhs::lattice {

struct report_context {
  std::string planner, primitives_file, cost_model;
  const environment* env = nullptr;
  const primitive_set* prims = nullptr;
  const plan_request* request = nullptr;
};

std::string plan_json(const plan_result& r, const report_context& c);
std::string plan_svg(const plan_result& r, const report_context& c, bool show_expanded);

} // namespace mhs::lattice
