// An arm plan's JSON (status, planner, cost, path of joint angles, kpis) and its SVG: the grid,
// the arm drawn at intervals along the path, the end effector's trace, start and goal.
#pragma once

#include <string>

#include "mhs/arm/arm_planner.hpp"

namespace mhs::arm {

std::string plan_json(const plan_result& r, const arm_environment& env, const std::string& planner);
std::string plan_svg(const plan_result& r, const arm_environment& env, const std::string& planner);

} // namespace mhs::arm
