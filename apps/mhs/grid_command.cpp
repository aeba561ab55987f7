// mhs grid MAP SCEN: solves every scenario line and prints index,cost,optimal,expansions,time_us.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/grid/grid_heuristics.hpp"
#include "mhs/grid/grid_problem.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/search/bidirectional.hpp"
#include "run_planner.hpp"

namespace mhs::app {

namespace {

struct grid_args {
  std::string map_path, scen_path, csv_path;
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
  const grid::grid_problem<grid::connectivity::eight> problem(map);
  const bool multi = a.planner.which == planner::smha || a.planner.which == planner::imha;
  std::unique_ptr<grid::differential_tables> pivots;
  if (multi) pivots = std::make_unique<grid::differential_tables>(map, a.pivots);

  std::ostringstream out;
  out << "index,cost,optimal,expansions,time_us\n";
  const double bound = bound_of(a.planner);
  std::size_t solved = 0, within = 0;
  std::uint64_t expansions = 0;
  double total_us = 0;
  for (std::size_t i = 0; i < scen.size(); ++i) {
    const auto& s = scen[i];
    const std::uint32_t start = problem.cell(s.start_x, s.start_y);
    const std::uint32_t goal = problem.cell(s.goal_x, s.goal_y);
    const grid::octile_distance to_goal{{problem.layout(), s.goal_x, s.goal_y}};
    const auto is_goal = [goal](std::uint32_t c) { return c == goal; };
    search_result<std::uint32_t, double> r;
    if (a.planner.which == planner::bidirectional) {
      const grid::octile_distance to_start{{problem.layout(), s.start_x, s.start_y}};
      r = bidirectional_search(
          problem, problem, start, goal, to_goal, to_start,
          same_key_connector<grid::grid_problem<grid::connectivity::eight>>{&problem},
          {.weight = a.planner.w1, .stop = stop_for(a.planner, 64)});
    } else if (multi) {
      r = run_planner(a.planner, problem, start, is_goal, to_goal,
                      std::tuple{pivots->to(problem.layout(), s.goal_x, s.goal_y),
                                 grid::manhattan_distance{{problem.layout(), s.goal_x, s.goal_y}}});
    } else {
      r = run_planner(a.planner, problem, start, is_goal, to_goal, std::tuple<>{});
    }
    const double us = r.stats.time_ms * 1000.0;
    out << i << ',';
    if (r.solved()) out << std::setprecision(10) << r.cost;
    out << ',' << std::setprecision(10) << s.optimal << ',' << r.stats.expansions << ','
        << std::fixed << std::setprecision(1) << us << std::defaultfloat << '\n';
    if (r.solved()) {
      ++solved;
      // The scen files round to 6 significant digits or 8 decimals.
      const double tol = 5e-3 + 1e-5 * s.optimal;
      if (r.cost >= s.optimal - tol && r.cost <= bound * s.optimal + tol) ++within;
    }
    expansions += r.stats.expansions;
    total_us += us;
  }
  std::cout << out.str();
  if (csv_file) csv_file << out.str();
  std::cerr << "mhs grid: " << solved << "/" << scen.size() << " solved, " << within
            << " within [optimal, " << bound << " x optimal], " << expansions << " expansions, "
            << std::fixed << std::setprecision(1) << total_us / 1000.0 << " ms\n";
  return solved == scen.size() ? 0 : 1;
}

} // namespace

command add_grid_command(CLI::App& app) {
  auto args = std::make_shared<grid_args>();
  CLI::App* cmd = app.add_subcommand(
      "grid", "solve every line of a MovingAI .scen file (8-connected, no corner cutting)");
  cmd->add_option("MAP", args->map_path, "MovingAI .map file")->required();
  cmd->add_option("SCEN", args->scen_path, "MovingAI .map.scen file")->required();
  add_planner_options(*cmd, args->planner, true);
  cmd->add_option("--csv", args->csv_path, "also write the CSV to this file");
  cmd->add_option("--pivots", args->pivots, "pivots of the differential heuristic (SMHA*/IMHA*)")
      ->check(CLI::Range(1, 64));
  return [args] { return run_grid(*args); };
}

} // namespace mhs::app
