#include "mhs/lattice/environment.hpp"

#include <algorithm>
#include <cmath>

#include "mhs/common/input_error.hpp"
#include "mhs/common/line_reader.hpp"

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
  line_reader in(text, name);
  // The header, in SBPL's order.
  const auto size = in.values("discretization(cells)", 2);
  env.map.width = static_cast<int>(in.whole(size[0], 1, 1 << 15));
  env.map.height = static_cast<int>(in.whole(size[1], 1, 1 << 15));
  env.body_threshold = static_cast<std::uint8_t>(in.whole(in.value("obsthresh"), 0, 255));
  env.center_threshold = static_cast<std::uint8_t>(in.whole(in.value("cost_inscribed_thresh"), 0, 255));
  in.whole(in.value("cost_possibly_circumscribed_thresh"), 0, 255);
  const auto positive = [&](const char* key) {
    const double v = in.number(in.value(key));
    if (!(v > 0)) in.fail(std::string(key) + " must be positive");
    return v;
  };
  env.map.cell_size = positive("cellsize(meters)");
  env.source_cell_size = env.map.cell_size;
  env.nominal_velocity = positive("nominalvel(mpersecs)");
  env.time_to_turn_45 = positive("timetoturn45degsinplace(secs)");
  const auto pose = [&](const char* key) {
    const auto v = in.values(key, 3);
    return pose2{in.number(v[0]), in.number(v[1]), in.number(v[2])};
  };
  env.start = pose("start(meters,rads)");
  env.goal = pose("end(meters,rads)");
  in.values("environment", 0);
  // W * H costs, row by row as the file lists them (SBPL's y). Like SBPL's reader, line breaks
  // are only white space: a row may wrap.
  const std::size_t cells = static_cast<std::size_t>(env.map.width) * env.map.height;
  env.map.cost.reserve(std::min(cells, text.size())); // not what a header claims
  while (env.map.cost.size() < cells && !in.at_end())
    for (const auto t : in.fields("")) {
      if (env.map.cost.size() == cells) in.fail("more cells than the header's width x height");
      env.map.cost.push_back(static_cast<std::uint8_t>(in.whole(t, 0, 255)));
    }
  if (env.map.cost.size() < cells)
    in.fail("truncated map: " + std::to_string(env.map.cost.size()) + " cells, header says " +
            std::to_string(env.map.width) + " x " + std::to_string(env.map.height));
  if (!in.at_end()) {
    in.fields("");
    in.fail("more cells than the header's width x height");
  }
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
