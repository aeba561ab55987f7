#include "mhs/lattice/report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "mhs/common/report_header.hpp"
#include "mhs/robot/svg_map.hpp"

namespace mhs::lattice {

namespace {

nlohmann::ordered_json footprint_json(const robot::footprint& f) {
  switch (f.shape) {
  case robot::footprint::kind::circle: return {{"shape", "circle"}, {"radius", f.radius}};
  case robot::footprint::kind::polygon: {
    auto pts = nlohmann::json::array();
    for (const auto p : f.polygon)
      pts.push_back({p.x, p.y});
    return {{"shape", "polygon"}, {"points", pts}};
  }
  case robot::footprint::kind::point: break;
  }
  return {{"shape", "point"}};
}

} // namespace

std::string plan_json(const plan_result& r, const report_context& c) {
  nlohmann::ordered_json j;
  write_plan_header(j, r, c.planner);
  j["environment"] = c.env ? c.env->source : "";
  j["primitives"] = c.primitives_file;
  j["cost_model"] = c.cost_model;
  if (c.cost_model == "sbpl")
    j["cost"] = static_cast<long long>(std::llround(r.cost));
  else
    j["cost"] = r.cost;
  j["bound"] = r.bound;
  if (c.env) {
    j["map"] = {{"format", c.env->format},
                {"width", c.env->map.width},
                {"height", c.env->map.height},
                {"cell_size", c.env->map.cell_size},
                {"source_cell_size", c.env->source_cell_size},
                {"resampled", c.env->resampled}};
  }
  j["reversible"] = r.reversible;
  if (c.request) j["footprint"] = footprint_json(c.request->shape);
  auto path = nlohmann::json::array();
  for (const pose2& p : r.path)
    path.push_back({p.x, p.y, p.theta});
  j["path"] = std::move(path);
  r.write_kpis(j["kpis"]);
  j["kpis"]["path_length_m"] = r.path_length_m;
  write_solutions(j, r.solutions);
  write_telemetry(j, r.telemetry);
  return j.dump(1) + "\n";
}

std::string plan_svg(const plan_result& r, const report_context& c, bool show_expanded) {
  const environment& env = *c.env;
  const bool y_down = env.format != "ros";
  robot::svg_canvas svg(env.map, env.center_threshold, y_down);
  const double cell = env.map.cell_size;
  if (show_expanded)
    for (const auto& [x, y] : r.expanded)
      svg.dot({env.map.center_x(x), env.map.center_y(y)}, 0.8, "#9ecae1");
  std::vector<robot::point2> line;
  for (const pose2& p : r.path)
    line.push_back({p.x, p.y});
  // The footprint every metre or so (at least every tenth of the path).
  const robot::footprint& f = c.request->shape;
  const auto draw_robot = [&](const pose2& p, const std::string& colour) {
    if (f.shape == robot::footprint::kind::polygon) {
      std::vector<robot::point2> poly;
      const double co = std::cos(p.theta), si = std::sin(p.theta);
      for (const auto v : f.polygon)
        poly.push_back({p.x + co * v.x - si * v.y, p.y + si * v.x + co * v.y});
      svg.polygon(poly, colour, "none");
    } else {
      svg.circle({p.x, p.y}, f.shape == robot::footprint::kind::circle ? f.radius : 2 * cell,
                 colour, "none");
    }
  };
  const bool point = f.shape == robot::footprint::kind::point;
  if (!r.path.empty() && !point) {
    const double every = std::max(r.path_length_m / 10, 1.0);
    double since = every;
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      if (i > 0) since += std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y);
      if (since >= every) {
        draw_robot(r.path[i], "#fd8d3c");
        since = 0;
      }
    }
  }
  if (!line.empty()) svg.polyline(line, "#d62728", 2);
  if (!point) {
    draw_robot(c.request->start, "#2ca02c");
    draw_robot(c.request->goal, "#1f77b4");
  }
  svg.dot({c.request->start.x, c.request->start.y}, 3, "#2ca02c");
  svg.dot({c.request->goal.x, c.request->goal.y}, 3, "#1f77b4");
  std::string title =
      c.planner + " on " + env.source.substr(env.source.find_last_of('/') + 1) + ": " + r.status;
  if (r.status == "solved")
    title += ", cost " + robot::rounded(r.cost, c.cost_model == "sbpl" ? 0 : 2) + ", " +
             robot::rounded(r.path_length_m, 1) + " m, " + std::to_string(r.expanded_states) +
             " expansions, " + robot::rounded(r.time_ms, 1) + " ms";
  std::vector<std::pair<std::string, std::string>> legend{
      {"#2ca02c", "start"}, {"#1f77b4", "goal"}, {"#d62728", "path"}};
  if (!point) legend.push_back({"#fd8d3c", "footprint along the path"});
  legend.push_back({"rgb(60,60,60)", "blocked cell"});
  legend.push_back({"rgb(215,215,215)", "passable cell with a cost"});
  if (show_expanded) legend.push_back({"#9ecae1", "expanded state (cell)"});
  return svg.finish(title, legend);
}

} // namespace mhs::lattice
