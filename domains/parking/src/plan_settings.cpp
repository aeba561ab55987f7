#include "mhs/parking/plan_settings.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "mhs/common/input_error.hpp"

namespace mhs::parking {

namespace {
constexpr double gib = 1u << 30;
} // namespace

const std::vector<plan_setting>& plan_settings() {
  using P = plan_options;
  using M = map_options;
  static const std::vector<plan_setting> table{
      {"w1", "SMHA*/IMHA* inflation, >= 1 (default 2)", 1, 1e6, false,
       [](P& o, M&, double v) { o.w1 = v; }, [](const P& o, const M&) { return o.w1; }},
      {"w2", "SMHA*/IMHA* anchor factor, >= 1 (default 5)", 1, 1e6, false,
       [](P& o, M&, double v) { o.w2 = v; }, [](const P& o, const M&) { return o.w2; }},
      {"hybrid_weight", "Hybrid A* weight, >= 1", 1, 1e6, false,
       [](P& o, M&, double v) { o.hybrid_weight = v; },
       [](const P& o, const M&) { return o.hybrid_weight; }},
      {"time_limit", "seconds (default 10)", 0.001, 1e6, false,
       [](P& o, M&, double v) { o.time_limit_s = v; },
       [](const P& o, const M&) { return o.time_limit_s; }},
      {"max_expansions", "expansion limit", 1, 1e12, true,
       [](P& o, M&, double v) { o.max_expansions = static_cast<std::uint64_t>(v); },
       [](const P& o, const M&) { return static_cast<double>(o.max_expansions); }},
      {"max_memory", "memory for search nodes, GiB (default 4)", 0.0001, 1024, false,
       [](P& o, M&, double v) { o.max_memory_bytes = v * gib; },
       [](const P& o, const M&) { return o.max_memory_bytes / gib; }},
      {"margin", "planning region margin around everything, metres", 0, 1000, false,
       [](P&, M& m, double v) { m.margin = v; }, [](const P&, const M& m) { return m.margin; }},
      {"reverse_factor", "cost factor for reverse motion, >= 1", 1, 100, false,
       [](P& o, M&, double v) { o.domain.reverse_factor = v; },
       [](const P& o, const M&) { return o.domain.reverse_factor; }},
      {"switch_penalty", "cost of a direction change, metres", 0, 1000, false,
       [](P& o, M&, double v) { o.domain.switch_penalty = v; },
       [](const P& o, const M&) { return o.domain.switch_penalty; }},
      {"xy_resolution", "lattice cell, metres", 0.02, 10, false,
       [](P& o, M&, double v) { o.domain.xy_resolution = v; },
       [](const P& o, const M&) { return o.domain.xy_resolution; }},
      {"heading_bins", "lattice heading bins", 8, 3600, true,
       [](P& o, M&, double v) { o.domain.heading_bins = static_cast<int>(v); },
       [](const P& o, const M&) { return static_cast<double>(o.domain.heading_bins); }},
      {"steering_angles", "odd number of steering angles per direction, >= 3", 3, 15, true,
       [](P& o, M&, double v) { o.domain.steering_angles = static_cast<int>(v); },
       [](const P& o, const M&) { return static_cast<double>(o.domain.steering_angles); }},
      {"min_step", "shortest primitive, metres", 0.02, 10, false,
       [](P& o, M&, double v) { o.domain.min_step = v; },
       [](const P& o, const M&) { return o.domain.min_step; }},
      {"max_step", "longest primitive, metres", 0.02, 50, false,
       [](P& o, M&, double v) { o.domain.max_step = v; },
       [](const P& o, const M&) { return o.domain.max_step; }},
  };
  return table;
}

void apply_plan_setting(plan_options& o, map_options& m, std::string_view name, double value) {
  for (const auto& s : plan_settings()) {
    if (s.name != name) continue;
    std::ostringstream e;
    e << name << ": " << value;
    if (std::isnan(value) || value < s.lo || value > s.hi)
      e << " is out of range [" << s.lo << ", " << s.hi << "]";
    else if (s.integral && value != std::floor(value))
      e << " is not a whole number";
    else
      return s.set(o, m, value);
    throw input_error(e.str());
  }
  std::string known;
  for (const auto& s : plan_settings())
    known += (known.empty() ? "" : ", ") + std::string(s.name);
  throw input_error("unknown setting '" + std::string(name) + "' (settings: " + known +
                    ", bidirectional, shortcut, anytime)");
}

std::string describe_plan_settings(const plan_options& o, const map_options& m) {
  static constexpr const char* directions[] = {"automatic", "one_way", "both_ways"};
  std::ostringstream d;
  d.precision(17);
  d << "planner=" << to_string(o.planner)
    << " direction=" << directions[static_cast<int>(o.direction)];
  for (const auto& s : plan_settings())
    d << ' ' << s.name << '=' << s.get(o, m);
  d << " shortcut=" << o.shortcut << " anytime=" << o.anytime
    << " extra_heuristics=" << o.extra_heuristics.size()
    << " collision_resolution=" << m.collision_resolution
    << " heuristic_resolution=" << m.heuristic_resolution;
  return d.str();
}

} // namespace mhs::parking
