// mhs grid MAP SCEN: solves every scenario line and prints
// index,cost,optimal,expansions,time_us,bound (the bound proven for the reported solution).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/common/shard.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/grid/scenario_solver.hpp"

namespace mhs::app {

namespace {

struct grid_args {
  std::string map_path, scen_path, csv_path, shard;
  planner_options planner;
  int pivots = 4;
};

int run_grid(const grid_args& a) {
  const grid::grid_map map = grid::load_movingai_map(a.map_path);
  const auto scen = grid::load_movingai_scen(a.scen_path, &map);
  std::ofstream csv_file;
  if (!a.csv_path.empty()) {
    csv_file.open(a.csv_path);
    if (!csv_file) throw make_input_error(a.csv_path, 0, "cannot open output file for writing");
  }
  const shard_spec shard = a.shard.empty() ? shard_spec{} : parse_shard(a.shard);
  const grid::scenario_solver solver(map, a.planner, a.pivots);
  std::ostringstream out;
  out << "index,cost,optimal,expansions,time_us,bound\n";
  const double bound = bound_of(a.planner);
  std::size_t attempted = 0, solved = 0, within = 0;
  std::uint64_t expansions = 0;
  double total_us = 0;
  for (std::size_t i = 0; i < scen.size(); ++i) {
    if (!shard.holds(i)) continue;
    ++attempted;
    const auto& s = scen[i];
    const auto r = solver.solve(s);
    const double us = r.stats.time_ms * 1000.0;
    out << i << ',';
    if (r.solved()) out << std::setprecision(10) << r.cost;
    out << ',' << std::setprecision(10) << s.optimal << ',' << r.stats.expansions << ','
        << std::fixed << std::setprecision(1) << us << std::defaultfloat << ',';
    if (r.solved()) out << std::setprecision(6) << bound_of(a.planner, r);
    out << '\n';
    if (r.solved()) {
      ++solved;
      within += solver.within_bound(r.cost, s.optimal, bound_of(a.planner, r));
    }
    expansions += r.stats.expansions;
    total_us += us;
  }
  std::cout << out.str();
  if (csv_file) csv_file << out.str();
  std::cerr << "mhs grid: " << solved << "/" << attempted << " solved, " << within
            << " within [optimal, " << bound << " x optimal], " << expansions << " expansions, "
            << std::fixed << std::setprecision(1) << total_us / 1000.0 << " ms\n";
  return solved == attempted ? 0 : 1;
}

} // namespace

command add_grid_command(CLI::App& app) {
  auto args = std::make_shared<grid_args>();
  CLI::App* cmd = app.add_subcommand(
      "grid", "solve every line of a MovingAI .scen file (8-connected, no corner cutting)");
  cmd->add_option("MAP", args->map_path, "MovingAI .map file")->required();
  cmd->add_option("SCEN", args->scen_path, "MovingAI .map.scen file")->required();
  add_planner_options(*cmd, args->planner, true, true);
  cmd->add_option("--csv", args->csv_path, "also write the CSV to this file");
  cmd->add_option("--pivots", args->pivots, "pivots of the differential heuristic (SMHA*/IMHA*)")
      ->check(CLI::Range(1, 64));
  add_shard_option(*cmd, args->shard, "scenario lines");
  return [args] { return run_grid(*args); };
}

} // namespace mhs::app
