// MovingAI benchmark files: .map (octile maps) and .map.scen (problem lists).
// Loaders accept CRLF, blank lines, tabs or spaces, and "version 1" / "version 1.0". They throw
// mhs::input_error with a one-line "FILE: line N: ..." message on any malformed input.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mhs::grid {

/// A rectangular map; (0, 0) is the upper-left cell, x the column and y the row.
struct grid_map {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> passable; ///< row-major, 1 = free

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  bool free(int x, int y) const {
    return in_bounds(x, y) && passable[static_cast<std::size_t>(y) * width + x] != 0;
  }
};

/// One scenario line.
struct scenario {
  int bucket = 0;
  std::string map; ///< basename of the map file
  int map_width = 0, map_height = 0;
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;
  double optimal = 0.0;
  std::size_t line = 0; ///< 1-based line in the .scen file
};

/// Parses a .map text; `name` is used in error messages. '.', 'G' and 'S' are passable;
/// '@', 'O', 'T' and 'W' are not (W is water: not passable from regular terrain).
grid_map parse_movingai_map(const std::string& text, const std::string& name);
grid_map load_movingai_map(const std::string& path);

/// Parses a .scen text. If `map` is given, every line is checked against it (size, bounds,
/// start and goal on free cells).
std::vector<scenario> parse_movingai_scen(const std::string& text, const std::string& name,
                                          const grid_map* map = nullptr);
std::vector<scenario> load_movingai_scen(const std::string& path, const grid_map* map = nullptr);

} // namespace mhs::grid
