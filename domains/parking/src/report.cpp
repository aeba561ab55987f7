#include "mhs/parking/report.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mhs/common/report_header.hpp"
#include "mhs/parking/collision.hpp"

namespace mhs::parking {

std::string plan_json(const plan_result& r, const std::string& planner,
                      const std::string& case_name, const vehicle& v) {
  nlohmann::ordered_json j;
  write_plan_header(j, r, planner);
  j["case"] = case_name;
  j["vehicle"] = {{"wheelbase", v.wheelbase},
                  {"front_overhang", v.front_overhang},
                  {"rear_overhang", v.rear_overhang},
                  {"width", v.width},
                  {"max_steer", v.max_steer}};
  auto path = nlohmann::json::array();
  for (const auto& [p, dir] : r.path)
    path.push_back({p.x, p.y, p.theta, dir});
  j["path"] = std::move(path);
  j["kpis"] = {{"expanded_states", r.kpis.expanded_states},
               {"iterations", r.kpis.iterations},
               {"time_ms", r.kpis.time_ms},
               {"path_length_m", r.kpis.path_length_m},
               {"reverse_length_m", r.kpis.reverse_length_m},
               {"direction_changes", r.kpis.direction_changes},
               {"expansions_per_queue", r.kpis.expansions_per_queue},
               {"peak_memory_bytes", r.kpis.peak_memory_bytes}};
  write_solutions(j, r.solutions);
  write_telemetry(j, r.telemetry);
  return j.dump(1) + "\n";
}

namespace {
/// The colour of queue q's expanded states in a picture: the anchor orange, as when one queue
/// drew them all.
const char* queue_colour(std::size_t q) {
  static constexpr const char* colours[] = {"#f0a030", "#3070e0", "#30a050",
                                            "#b040c0", "#d03030", "#808020", "#20a0a0"};
  return colours[std::min(q, std::size(colours) - 1)];
}
} // namespace

std::string plan_svg(const plan_result& r, const scenario& s, const vehicle& v,
                     bool show_expanded) {
  // Everything is drawn in file coordinates, shifted by the case origin for a sane viewBox.
  const auto local = [&](const pose2d& p) {
    return pose2d{p.x - s.origin.x, p.y - s.origin.y, p.theta};
  };
  const bounding_box b = s.bounds();
  const double x0 = b.x0 - 3, y0 = b.y0 - 3, x1 = b.x1 + 3, y1 = b.y1 + 3;
  const double scale = 800.0 / std::max(x1 - x0, y1 - y0);
  const auto X = [&](double x) { return (x - x0) * scale; };
  const auto Y = [&](double y) { return (y1 - y) * scale; };
  std::ostringstream o;
  o.precision(5);
  o << std::fixed;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << X(x1) << "' height='" << Y(y0)
    << "' viewBox='0 0 " << X(x1) << ' ' << Y(y0)
    << "'>\n<rect width='100%' height='100%' fill='white'/>\n";
  const auto poly = [&](const auto& pts, const char* style) {
    o << "<polygon points='";
    for (const auto& q : pts)
      o << X(q.x) << ',' << Y(q.y) << ' ';
    o << "' style='" << style << "'/>\n";
  };
  for (const auto& p : s.obstacles)
    poly(p, "fill:#888;stroke:#333;stroke-width:1");
  if (show_expanded) {
    // Coloured by the queue that expanded each state, so the picture shows which heuristic
    // did the work where.
    std::size_t queues = 1;
    for (std::size_t i = 0; i < r.expanded.size(); ++i) {
      const auto p = local(r.expanded[i]);
      const std::size_t q = i < r.expanded_queues.size() ? r.expanded_queues[i] : 0;
      queues = std::max(queues, q + 1);
      o << "<circle cx='" << X(p.x) << "' cy='" << Y(p.y) << "' r='1.5' fill='" << queue_colour(q)
        << "' opacity='0.5'/>\n";
    }
    if (queues > 1)
      for (std::size_t q = 0; q < queues; ++q)
        o << "<text x='10' y='" << 40 + 14 * q << "' font-family='sans-serif' font-size='12' fill='"
          << queue_colour(q) << "'>" << (q == 0 ? "expanded by the anchor" : "expanded by queue ")
          << (q == 0 ? "" : std::to_string(q)) << "</text>\n";
  }
  poly(footprint(v, s.start), "fill:none;stroke:#2a7;stroke-width:2");
  poly(footprint(v, s.goal), "fill:none;stroke:#c22;stroke-width:2");
  double since = 1e9;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const auto a = local(r.path[i - 1].first), b = local(r.path[i].first);
    o << "<line x1='" << X(a.x) << "' y1='" << Y(a.y) << "' x2='" << X(b.x) << "' y2='" << Y(b.y)
      << "' stroke='" << (r.path[i].second < 0 ? "#d33" : "#27c") << "' stroke-width='2'/>\n";
    since += std::hypot(b.x - a.x, b.y - a.y);
    if (since >= 1.0) {
      poly(footprint(v, b), r.path[i].second < 0
                                ? "fill:none;stroke:#d33;stroke-width:0.5;opacity:0.6"
                                : "fill:none;stroke:#27c;stroke-width:0.5;opacity:0.6");
      since = 0;
    }
  }
  o << "<text x='10' y='20' font-family='sans-serif' font-size='14'>" << s.name << ": " << r.status
    << ", " << r.kpis.path_length_m << " m, " << r.kpis.reverse_length_m << " m reverse, "
    << r.kpis.direction_changes << " direction changes, " << r.kpis.expanded_states
    << " expansions, " << r.kpis.time_ms << " ms</text>\n</svg>\n";
  return o.str();
}

} // namespace mhs::parking
