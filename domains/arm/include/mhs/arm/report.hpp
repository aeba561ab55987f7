// An arm plan's JSON (status, planner, cost, bound (null for the trees' path), path of joint
// angles, race, trees, kpis) and its SVG: the grid,
// the arm drawn at intervals along the path, the end effector's trace, start and goal.
#pragma once

#include <string>

#include "mhs/arm/arm_planner.hpp"

namespace mhs::arm {

/// The race of an SMHA* or IMHA* plan, as its JSON's "race" (and Python's plan.race) gives it:
/// the partner's setting and which search won.
template <class Json> Json race_json(const race_report& r) {
  return {{"partner", {{"w1", r.w1}, {"w2", r.w2}, {"schedule", to_string(r.schedule)}}},
          {"winner", r.partner_won ? "partner" : "asked"}};
}

/// The trees from both ends, when they took over from the search, as the JSON's "trees" (and
/// Python's plan.trees) gives them.
template <class Json> Json trees_json(const trees_report& t) {
  return {{"samples", t.samples}, {"nodes", t.nodes}, {"found", t.found}};
}

std::string plan_json(const plan_result& r, const arm_environment& env, const std::string& planner);
std::string plan_svg(const plan_result& r, const arm_environment& env, const std::string& planner);

} // namespace mhs::arm
