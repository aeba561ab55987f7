#include "mhs/arm/robarm.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mhs/common/input_error.hpp"
#include "mhs/common/line_reader.hpp"

namespace mhs::arm {

arm_environment parse_robarm(const std::string& text, const std::string& name) {
  arm_environment env;
  env.source = name;
  line_reader in(text, name);
  const auto size = in.values("environmentsize(meters)", 2);
  env.width_m = in.number(size[0]);
  env.height_m = in.number(size[1]);
  if (!(env.width_m > 0 && env.height_m > 0)) in.fail("environmentsize must be positive");
  const auto cells = in.values("discretization(cells)", 2);
  env.width = static_cast<int>(in.whole(cells[0], 1, 1 << 14));
  env.height = static_cast<int>(in.whole(cells[1], 1, 1 << 14));
  env.cell = env.width_m / env.width;
  if (std::fabs(env.height_m / env.height - env.cell) > 1e-9 * env.cell)
    in.fail("cells must be square: the sizes give different widths and heights");
  env.base_x = static_cast<int>(in.whole(in.value("basex(cells)"), 0, env.width - 1));
  for (const auto t : in.values("linklengths(meters)")) {
    const double l = in.number(t);
    // A step turns a link so that its tip moves one cell: that needs the link at least half one.
    if (!(l >= env.cell / 2)) in.fail("a link must be at least half a cell long ('" + std::string(t) + "')");
    env.link_lengths.push_back(l);
  }
  if (env.link_lengths.empty()) in.fail("no link lengths");
  const auto angles = in.values("linkstartangles(degrees)");
  if (angles.size() != env.link_lengths.size())
    in.fail(std::to_string(angles.size()) + " start angles for " + std::to_string(env.link_lengths.size()) +
            " links: the counts must agree");
  for (const auto t : angles)
    env.start_angles.push_back(in.number(t) * std::numbers::pi / 180.0);
  const auto goal = in.values("endeffectorgoal(cells)", 2);
  env.goal_x = static_cast<int>(in.whole(goal[0], 0, env.width - 1));
  env.goal_y = static_cast<int>(in.whole(goal[1], 0, env.height - 1));
  in.values("environment", 0);
  const std::size_t n = static_cast<std::size_t>(env.width) * env.height;
  env.blocked.reserve(std::min(n, text.size())); // not what a header claims
  const std::string grid = std::to_string(env.width) + " x " + std::to_string(env.height);
  while (env.blocked.size() < n && !in.at_end())
    for (const auto t : in.fields("")) {
      if (env.blocked.size() == n) in.fail("more cells than the grid's " + grid);
      env.blocked.push_back(in.whole(t, 0, 255) != 0 ? 1 : 0);
    }
  if (env.blocked.size() < n)
    in.fail("truncated grid: " + std::to_string(env.blocked.size()) + " cells, expected " + grid);
  if (!in.at_end()) {
    in.fields("");
    in.fail("more cells than the grid's " + grid);
  }
  return env;
}

arm_environment load_robarm(const std::string& path) { return parse_robarm(read_text_file(path), path); }

} // namespace mhs::arm
