// Solves a 3x3 map with the installed headers and library; exits 0 when the cost is right.
#include <mhs/grid/grid_heuristics.hpp>
#include <mhs/grid/grid_problem.hpp>
#include <mhs/search/astar.hpp>

int main() {
  const auto m =
      mhs::grid::parse_movingai_map("type octile\nheight 3\nwidth 3\nmap\n...\n.@.\n...\n", "m");
  const mhs::grid::grid_problem p(m);
  const auto r = mhs::astar(
      p, p.cell(0, 0), [&](std::uint32_t c) { return c == p.cell(2, 2); },
      mhs::grid::octile_distance{{p.layout(), 2, 2}});
  return r.solved() && r.cost == 4.0 ? 0 : 1;
}
