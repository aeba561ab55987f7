#include "mhs/arm/robarm.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "mhs/common/input_error.hpp"

namespace mhs::arm {

arm_environment parse_robarm(const std::string& text, const std::string& name) {
  arm_environment env;
  env.source = name;
  const auto lines = split_lines(text);
  std::size_t i = 0;
  const auto fail = [&](std::size_t line, const std::string& msg) { throw make_input_error(name, line, msg); };
  const auto header = [&](const std::string& key) {
    while (i < lines.size() && split_fields(lines[i]).empty())
      ++i;
    if (i >= lines.size()) fail(i, "truncated file: expected '" + key + "'");
    const auto f = split_fields(lines[i]);
    if (f[0] != key) fail(i + 1, "expected '" + key + "'");
    ++i;
    return std::vector<std::string_view>(f.begin() + 1, f.end());
  };
  const auto number = [&](std::string_view t) {
    const auto v = parse_double(t);
    if (!v) fail(i, "'" + std::string(t) + "' is not a finite number");
    return *v;
  };
  // A value of the line just read (a header's) or, with `line`, of that 1-based line.
  const auto whole = [&](std::string_view t, long long hi, std::size_t line = 0) {
    const auto v = parse_count(t);
    if (!v || *v > hi) {
      std::ostringstream m; // not operator+ on literals: g++ 12 warns falsely (-Wrestrict)
      m << '\'' << t << "' must be a whole number in [0, " << hi << ']';
      fail(line ? line : i, m.str());
    }
    return static_cast<int>(*v);
  };
  const auto size = header("environmentsize(meters):");
  if (size.size() != 2) fail(i, "environmentsize needs 2 values");
  env.width_m = number(size[0]);
  env.height_m = number(size[1]);
  const auto cells = header("discretization(cells):");
  if (cells.size() != 2) fail(i, "discretization needs 2 values");
  env.width = whole(cells[0], 1 << 14);
  env.height = whole(cells[1], 1 << 14);
  if (env.width < 1 || env.height < 1) fail(i, "the grid needs at least one cell");
  if (!(env.width_m > 0 && env.height_m > 0)) fail(i - 1, "environmentsize must be positive");
  env.cell = env.width_m / env.width;
  if (std::fabs(env.height_m / env.height - env.cell) > 1e-9 * env.cell)
    fail(i, "cells must be square: the sizes give different widths and heights");
  const auto base = header("basex(cells):");
  if (base.size() != 1) fail(i, "basex needs 1 value");
  env.base_x = whole(base[0], env.width - 1);
  const auto lengths = header("linklengths(meters):");
  if (lengths.empty()) fail(i, "no link lengths");
  for (const auto t : lengths) {
    const double l = number(t);
    // A step turns a link so that its tip moves one cell: that needs the link at least half one.
    if (!(l >= env.cell / 2)) fail(i, "a link must be at least half a cell long ('" + std::string(t) + "')");
    env.link_lengths.push_back(l);
  }
  const auto angles = header("linkstartangles(degrees):");
  if (angles.size() != lengths.size())
    fail(i, std::to_string(angles.size()) + " start angles for " + std::to_string(lengths.size()) +
                " links: the counts must agree");
  for (const auto t : angles)
    env.start_angles.push_back(number(t) * std::numbers::pi / 180.0);
  const auto goal = header("endeffectorgoal(cells):");
  if (goal.size() != 2) fail(i, "endeffectorgoal needs 2 values");
  env.goal_x = whole(goal[0], env.width - 1);
  env.goal_y = whole(goal[1], env.height - 1);
  if (!header("environment:").empty()) fail(i, "'environment:' takes no values");
  const std::size_t n = static_cast<std::size_t>(env.width) * env.height;
  env.blocked.reserve(std::min(n, text.size())); // not what a header claims
  for (; i < lines.size() && env.blocked.size() < n; ++i)
    for (const auto t : split_fields(lines[i])) {
      if (env.blocked.size() == n) fail(i + 1, "more cells than the grid's " + std::to_string(env.width) + " x " + std::to_string(env.height));
      env.blocked.push_back(whole(t, 255, i + 1) != 0 ? 1 : 0);
    }
  if (env.blocked.size() < n)
    fail(lines.size(), "truncated grid: " + std::to_string(env.blocked.size()) + " cells, expected " +
                           std::to_string(env.width) + " x " + std::to_string(env.height));
  while (i < lines.size() && split_fields(lines[i]).empty())
    ++i;
  if (i < lines.size()) fail(i + 1, "more cells than the grid's " + std::to_string(env.width) + " x " + std::to_string(env.height));
  return env;
}

arm_environment load_robarm(const std::string& path) { return parse_robarm(read_text_file(path), path); }

} // namespace mhs::arm
