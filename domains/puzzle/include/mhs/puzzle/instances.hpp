// Puzzle instance files. Two layouts, mixed freely:
//  - Korf's: a line "ID OPTIMAL IDA_NODES", then a line of N*N tiles (row-major, 0 = blank);
//  - a bare line of N*N tiles (id = running number, optimal unknown).
// N*N must be 9, 16 or 25, and every line of a file must have the same size. Throws
// mhs::input_error on a wrong tile count, a tile out of range or a duplicate tile.
#pragma once

#include <string>
#include <vector>

namespace mhs::puzzle {

struct puzzle_instance {
  int id = 0;
  int optimal = -1;         ///< -1 when the file does not give it
  long long ida_nodes = -1; ///< Korf's IDA* node count, -1 when absent
  int n = 0;                ///< side length
  std::vector<int> tiles;
  std::size_t line = 0;
};

std::vector<puzzle_instance> parse_instances(const std::string& text, const std::string& name);
std::vector<puzzle_instance> load_instances(const std::string& path);

} // namespace mhs::puzzle
