#include "mhs/arm/report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "mhs/common/report_header.hpp"
#include "mhs/robot/svg_map.hpp"

namespace mhs::arm {

std::string plan_json(const plan_result& r, const arm_environment& env,
                      const std::string& planner) {
  nlohmann::ordered_json j;
  write_plan_header(j, r, planner);
  j["environment"] = env.source;
  j["links"] = env.link_lengths.size();
  j["cost"] = static_cast<long long>(std::llround(r.cost)); // joint steps
  j["bound"] = r.bound;
  j["goal_cell"] = {env.goal_x, env.goal_y};
  j["path"] = r.path;
  if (r.race) j["race"] = race_json<nlohmann::ordered_json>(*r.race);
  if (r.trees) j["trees"] = trees_json<nlohmann::ordered_json>(*r.trees);
  r.write_kpis(j["kpis"]);
  write_solutions(j, r.solutions);
  write_telemetry(j, r.telemetry);
  return j.dump(1) + "\n";
}

std::string plan_svg(const plan_result& r, const arm_environment& env, const std::string& planner) {
  robot::costmap m;
  m.width = env.width;
  m.height = env.height;
  m.cell_size = env.cell;
  m.cost.resize(env.blocked.size());
  for (std::size_t i = 0; i < m.cost.size(); ++i)
    m.cost[i] = env.blocked[i] ? robot::lethal_cost : robot::free_cost;
  robot::svg_canvas svg(m, robot::lethal_cost, true);
  const arm_domain d(env);
  const auto metres = [&](const std::vector<robot::point2>& cells) {
    std::vector<robot::point2> out;
    for (const auto p : cells)
      out.push_back({p.x * env.cell, p.y * env.cell});
    return out;
  };
  svg.polygon(metres({{env.goal_x + 0.0, env.goal_y + 0.0},
                      {env.goal_x + 1.0, env.goal_y + 0.0},
                      {env.goal_x + 1.0, env.goal_y + 1.0},
                      {env.goal_x + 0.0, env.goal_y + 1.0}}),
              "#1f77b4", "#1f77b4");
  std::vector<robot::point2> trace;
  for (const auto& q : r.path)
    trace.push_back(d.joints(q).back());
  const std::size_t every = std::max<std::size_t>(1, r.path.size() / 8);
  for (std::size_t i = every; i + 1 < r.path.size(); i += every)
    svg.polyline(metres(d.joints(r.path[i])), "#fdae6b", 1.5);
  if (!r.path.empty()) svg.polyline(metres(d.joints(r.path.back())), "#d62728", 2.5);
  svg.polyline(metres(d.joints(env.start_angles)), "#2ca02c", 2.5);
  svg.polyline(metres(trace), "#756bb1", 1);
  std::string title = planner + ", " + std::to_string(env.link_lengths.size()) + " links, " +
                      env.source.substr(env.source.find_last_of('/') + 1) + ": " + r.status;
  if (r.status == "solved")
    title += ", " + robot::rounded(r.cost, 0) + " steps, " + std::to_string(r.expanded_states) +
             " expansions, " + robot::rounded(r.time_ms, 1) + " ms";
  return svg.finish(title, {{"#2ca02c", "start"},
                            {"#fdae6b", "arm along the path"},
                            {"#d62728", "final arm"},
                            {"#756bb1", "end effector's trace"},
                            {"#1f77b4", "goal cell"},
                            {"rgb(60,60,60)", "blocked cell"}});
}

} // namespace mhs::arm
