#include "mhs/lattice/environment.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mhs/common/input_error.hpp"

namespace mhs::lattice {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

} // namespace

environment parse_sbpl_environment(const std::string& text, const std::string& name) {
  environment env;
  env.source = name;
  env.format = "sbpl";
  const auto lines = split_lines(text);
  std::size_t i = 0;
  const auto fail = [&](std::size_t line, const std::string& msg) -> void {
    throw make_input_error(name, line, msg);
  };
  // The header, in SBPL's order: "key: values".
  const auto header = [&](const std::string& key, std::size_t n) {
    while (i < lines.size() && split_fields(lines[i]).empty())
      ++i;
    if (i >= lines.size()) fail(i, "truncated file: expected '" + key + "'");
    const auto f = split_fields(lines[i]);
    if (f.empty() || f[0] != key) fail(i + 1, "expected '" + key + "'");
    if (f.size() != n + 1)
      fail(i + 1, "'" + key + "' needs " + std::to_string(n) + " value(s)");
    ++i;
    return std::vector<std::string_view>(f.begin() + 1, f.end());
  };
  const auto number = [&](std::string_view t) {
    const auto v = parse_double(t);
    if (!v) fail(i, "'" + std::string(t) + "' is not a finite number");
    return *v;
  };
  // A value of the line just read (the header's) or, with `line`, of that 1-based line.
  const auto whole = [&](std::string_view t, long long lo, long long hi, std::size_t line = 0) {
    const auto v = parse_count(t);
    if (!v || *v < lo || *v > hi) {
      std::ostringstream msg; // not operator+ on literals: g++ 12 warns falsely (-Wrestrict)
      msg << '\'' << t << "' must be a whole number in [" << lo << ", " << hi << ']';
      fail(line ? line : i, msg.str());
    }
    return static_cast<int>(*v);
  };
  const auto size = header("discretization(cells):", 2);
  env.map.width = whole(size[0], 1, 1 << 15);
  env.map.height = whole(size[1], 1, 1 << 15);
  env.body_threshold = static_cast<std::uint8_t>(whole(header("obsthresh:", 1)[0], 0, 255));
  env.center_threshold = static_cast<std::uint8_t>(whole(header("cost_inscribed_thresh:", 1)[0], 0, 255));
  whole(header("cost_possibly_circumscribed_thresh:", 1)[0], 0, 255);
  env.map.cell_size = number(header("cellsize(meters):", 1)[0]);
  if (!(env.map.cell_size > 0)) fail(i, "cellsize must be positive");
  env.source_cell_size = env.map.cell_size;
  env.nominal_velocity = number(header("nominalvel(mpersecs):", 1)[0]);
  if (!(env.nominal_velocity > 0)) fail(i, "nominalvel must be positive");
  env.time_to_turn_45 = number(header("timetoturn45degsinplace(secs):", 1)[0]);
  if (!(env.time_to_turn_45 > 0)) fail(i, "timetoturn45degsinplace must be positive");
  const auto s = header("start(meters,rads):", 3);
  env.start = pose2{number(s[0]), number(s[1]), number(s[2])};
  const auto g = header("end(meters,rads):", 3);
  env.goal = pose2{number(g[0]), number(g[1]), number(g[2])};
  header("environment:", 0);
  // W * H costs, row by row as the file lists them (SBPL's y). Like SBPL's reader, line breaks
  // are only white space: a row may wrap.
  const std::size_t cells = static_cast<std::size_t>(env.map.width) * env.map.height;
  env.map.cost.reserve(std::min(cells, text.size())); // not what a header claims
  for (; i < lines.size() && env.map.cost.size() < cells; ++i)
    for (const auto t : split_fields(lines[i])) {
      if (env.map.cost.size() == cells) fail(i + 1, "more cells than the header's " + std::to_string(env.map.width) + " x " + std::to_string(env.map.height));
      env.map.cost.push_back(static_cast<std::uint8_t>(whole(t, 0, 255, i + 1)));
    }
  if (env.map.cost.size() < cells)
    fail(lines.size(), "truncated map: " + std::to_string(env.map.cost.size()) + " cells, header says " +
                           std::to_string(env.map.width) + " x " + std::to_string(env.map.height));
  while (i < lines.size() && split_fields(lines[i]).empty())
    ++i;
  if (i < lines.size()) fail(i + 1, "more cells than the header's " + std::to_string(env.map.width) + " x " + std::to_string(env.map.height));
  return env;
}

environment load_environment(const std::string& path, double movingai_cell_size) {
  if (ends_with(path, ".cfg")) return parse_sbpl_environment(read_text_file(path), path);
  environment env;
  env.source = path;
  if (ends_with(path, ".yaml") || ends_with(path, ".yml")) {
    env.format = "ros";
    env.map = robot::load_ros_map(path);
  } else if (ends_with(path, ".map")) {
    env.format = "movingai";
    env.map = robot::load_movingai_costmap(path, movingai_cell_size);
  } else {
    throw make_input_error(path, 0, "unknown map format: expected .cfg, .yaml or .map");
  }
  env.source_cell_size = env.map.cell_size;
  return env;
}

void match_resolution(environment& env, double resolution) {
  if (std::fabs(env.map.cell_size - resolution) <= 1e-9 * resolution) return;
  env.map = robot::resample_max(env.map, resolution);
  env.resampled = true;
}

} // namespace mhs::lattice
