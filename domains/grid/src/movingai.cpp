#include "mhs/grid/movingai.hpp"

#include <string_view>

#include "mhs/common/input_error.hpp"

namespace mhs::grid {

namespace {

bool parse_int(std::string_view s, int& out) {
  const auto v = parse_count(s);
  if (!v || *v > 1'000'000) return false;
  out = static_cast<int>(*v);
  return true;
}

} // namespace

grid_map parse_movingai_map(const std::string& text, const std::string& name) {
  const auto lines = split_lines(text);
  grid_map m;
  bool have_h = false, have_w = false;
  std::size_t i = 0;
  for (; i < lines.size(); ++i) {
    const auto f = split_fields(lines[i]);
    if (f.empty()) continue;
    if (f[0] == "map" && f.size() == 1) {
      ++i;
      break;
    }
    if (f.size() != 2)
      throw make_input_error(name, i + 1, "expected 'type', 'height', 'width' or 'map' header");
    if (f[0] == "type") continue;
    if (f[0] == "height") {
      if (!parse_int(f[1], m.height) || m.height == 0)
        throw make_input_error(name, i + 1, "bad height");
      have_h = true;
    } else if (f[0] == "width") {
      if (!parse_int(f[1], m.width) || m.width == 0)
        throw make_input_error(name, i + 1, "bad width");
      have_w = true;
    } else {
      throw make_input_error(name, i + 1, "unknown header field '" + std::string(f[0]) + "'");
    }
  }
  if (!have_h || !have_w) throw make_input_error(name, 0, "missing height or width header");
  if (static_cast<long long>(m.width) * m.height > 100'000'000)
    throw make_input_error(name, 0, "map larger than 1e8 cells");
  m.passable.assign(static_cast<std::size_t>(m.width) * m.height, 0);
  int row = 0;
  for (; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    if (line.empty()) continue;
    if (row >= m.height)
      throw make_input_error(name, i + 1,
                             "more rows than the header's height " + std::to_string(m.height));
    if (static_cast<int>(line.size()) != m.width)
      throw make_input_error(name, i + 1,
                             "row has " + std::to_string(line.size()) +
                                 " cells, header says width " + std::to_string(m.width));
    for (int x = 0; x < m.width; ++x) {
      const char c = line[static_cast<std::size_t>(x)];
      std::uint8_t v = 0;
      switch (c) {
      case '.':
      case 'G':
      case 'S': v = 1; break;
      case '@':
      case 'O':
      case 'T':
      case 'W': v = 0; break;
      default:
        throw make_input_error(name, i + 1,
                               std::string("unknown terrain character '") + c + "' at column " +
                                   std::to_string(x));
      }
      m.passable[static_cast<std::size_t>(row) * m.width + x] = v;
    }
    ++row;
  }
  if (row != m.height)
    throw make_input_error(name, 0,
                           "map has " + std::to_string(row) + " rows, header says height " +
                               std::to_string(m.height));
  return m;
}

grid_map load_movingai_map(const std::string& path) {
  return parse_movingai_map(read_text_file(path), path);
}

std::vector<scenario> parse_movingai_scen(const std::string& text, const std::string& name,
                                          const grid_map* map) {
  const auto lines = split_lines(text);
  std::vector<scenario> out;
  bool header = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto f = split_fields(lines[i]);
    if (f.empty()) continue;
    if (!header) {
      if (f.size() != 2 || f[0] != "version" || !parse_double(f[1]) || *parse_double(f[1]) != 1.0)
        throw make_input_error(name, i + 1, "expected 'version 1' header");
      header = true;
      continue;
    }
    if (f.size() != 9)
      throw make_input_error(name, i + 1, "expected 9 fields, found " + std::to_string(f.size()));
    scenario s;
    s.line = i + 1;
    std::string_view map_name = f[1];
    if (const auto slash = map_name.find_last_of("/\\"); slash != std::string_view::npos)
      map_name.remove_prefix(slash + 1);
    s.map = std::string(map_name);
    const auto opt = parse_double(f[8]);
    if (!parse_int(f[0], s.bucket) || !parse_int(f[2], s.map_width) ||
        !parse_int(f[3], s.map_height) || !parse_int(f[4], s.start_x) ||
        !parse_int(f[5], s.start_y) || !parse_int(f[6], s.goal_x) || !parse_int(f[7], s.goal_y) ||
        !opt || *opt < 0)
      throw make_input_error(name, i + 1, "bad number");
    s.optimal = *opt;
    if (map) {
      if (s.map_width != map->width || s.map_height != map->height)
        throw make_input_error(name, i + 1,
                               "map size " + std::to_string(s.map_width) + "x" +
                                   std::to_string(s.map_height) + " differs from the map's " +
                                   std::to_string(map->width) + "x" + std::to_string(map->height));
      if (!map->in_bounds(s.start_x, s.start_y) || !map->in_bounds(s.goal_x, s.goal_y))
        throw make_input_error(name, i + 1, "start or goal off the map");
      if (!map->free(s.start_x, s.start_y) || !map->free(s.goal_x, s.goal_y))
        throw make_input_error(name, i + 1, "start or goal on a blocked cell");
    }
    out.push_back(std::move(s));
  }
  if (!header) throw make_input_error(name, 0, "empty scenario file");
  return out;
}

std::vector<scenario> load_movingai_scen(const std::string& path, const grid_map* map) {
  return parse_movingai_scen(read_text_file(path), path, map);
}

} // namespace mhs::grid
