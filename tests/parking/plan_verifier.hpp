// Bridges the planner's types to the independent exact verifier: a plan_result is checked in
// the case's file coordinates against the case's own polygons.
#pragma once

#include <string>
#include <vector>

#include "exact_verifier.hpp"
#include "mhs/parking/planner.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/vehicle.hpp"

namespace verify {

inline car as_car(const mhs::parking::vehicle& v) {
  return {v.wheelbase, v.front_overhang, v.rear_overhang, v.width, v.max_steer};
}

inline std::vector<std::vector<xy>> obstacles_in_file_frame(const mhs::parking::scenario& s) {
  std::vector<std::vector<xy>> out;
  for (const auto& p : s.obstacles) {
    out.emplace_back();
    for (const auto& q : p)
      out.back().push_back({q.x + s.origin.x, q.y + s.origin.y});
  }
  return out;
}

/// Every error the verifier finds in a solved plan (empty: the plan is good).
inline std::vector<std::string> check_plan(const mhs::parking::scenario& s,
                                           const mhs::parking::vehicle& v,
                                           const mhs::parking::plan_result& r) {
  std::vector<sample> path;
  for (const auto& [p, dir] : r.path)
    path.push_back({p.x, p.y, p.theta, dir});
  const auto start = s.to_file(s.start), goal = s.to_file(s.goal);
  return check_path(as_car(v), obstacles_in_file_frame(s), path, {start.x, start.y, start.theta, 0},
                    {goal.x, goal.y, goal.theta, 0}, 0.1, r.kpis.path_length_m,
                    r.kpis.reverse_length_m, r.kpis.direction_changes);
}

} // namespace verify
