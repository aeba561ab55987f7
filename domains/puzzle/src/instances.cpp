#include "mhs/puzzle/instances.hpp"

#include <cmath>

#include "mhs/common/input_error.hpp"

namespace mhs::puzzle {

std::vector<puzzle_instance> parse_instances(const std::string& text, const std::string& name) {
  const auto lines = split_lines(text);
  std::vector<puzzle_instance> out;
  puzzle_instance pending;
  bool have_header = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto f = split_fields(lines[i], ",");
    if (f.empty()) continue;
    std::vector<long long> v;
    for (auto x : f) {
      const auto c = parse_count(x);
      if (!c)
        throw make_input_error(name, i + 1,
                               "'" + std::string(x) + "' is not a non-negative integer");
      v.push_back(*c);
    }
    if (v.size() == 3 && !have_header) {
      pending = {};
      pending.id = static_cast<int>(v[0]);
      pending.optimal = static_cast<int>(v[1]);
      pending.ida_nodes = v[2];
      have_header = true;
      continue;
    }
    const auto n = static_cast<int>(std::lround(std::sqrt(static_cast<double>(v.size()))));
    if (n * n != static_cast<int>(v.size()) || (n != 3 && n != 4 && n != 5))
      throw make_input_error(name, i + 1,
                             "expected 9, 16 or 25 tiles, found " + std::to_string(v.size()));
    if (!out.empty() && out.front().n != n)
      throw make_input_error(name, i + 1, "puzzle size differs from the file's first instance");
    std::vector<bool> seen(v.size(), false);
    for (long long t : v) {
      if (t >= static_cast<long long>(v.size()))
        throw make_input_error(name, i + 1,
                               "tile " + std::to_string(t) + " out of range 0.." +
                                   std::to_string(v.size() - 1));
      if (seen[static_cast<std::size_t>(t)])
        throw make_input_error(name, i + 1, "duplicate tile " + std::to_string(t));
      seen[static_cast<std::size_t>(t)] = true;
    }
    puzzle_instance inst = have_header ? pending : puzzle_instance{};
    if (!have_header) inst.id = static_cast<int>(out.size()) + 1;
    inst.n = n;
    inst.tiles.assign(v.begin(), v.end());
    inst.line = i + 1;
    out.push_back(std::move(inst));
    have_header = false;
  }
  if (have_header)
    throw make_input_error(name, lines.size(), "instance header without a tile line");
  if (out.empty()) throw make_input_error(name, 0, "no puzzle instances");
  return out;
}

std::vector<puzzle_instance> load_instances(const std::string& path) {
  return parse_instances(read_text_file(path), path);
}

} // namespace mhs::puzzle
