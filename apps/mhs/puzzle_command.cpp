// mhs puzzle INSTANCES: solves sliding-tile instances and prints
// id,cost,optimal,expansions,time_ms,moves,bound (moves of the blank as U/D/L/R; the bound
// proven for the reported solution).
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "commands.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/common/shard.hpp"
#include "mhs/puzzle/instance_solver.hpp"
#include "mhs/puzzle/instances.hpp"

namespace mhs::app {

namespace {

struct puzzle_args {
  std::string path;
  std::string ids, shard;
  planner_options planner;
};

/// Parses "1,5-9" into a set of ids; throws input_error on anything else.
std::set<int> parse_ids(const std::string& text) {
  std::set<int> ids;
  for (auto part : split_fields(text, ",")) {
    const auto dash = part.find('-');
    const auto lo = parse_count(part.substr(0, dash));
    const auto hi = dash == std::string_view::npos ? lo : parse_count(part.substr(dash + 1));
    if (!lo || !hi || *hi < *lo || *hi - *lo > 1'000'000)
      throw make_input_error("--ids", 0, "bad id range '" + std::string(part) + "'");
    for (long long i = *lo; i <= *hi; ++i)
      ids.insert(static_cast<int>(i));
  }
  if (ids.empty()) throw make_input_error("--ids", 0, "no ids given");
  return ids;
}

int solve_all(const puzzle_args& a, const std::vector<puzzle::puzzle_instance>& instances,
              const std::set<int>& ids) {
  std::cout << "id,cost,optimal,expansions,time_ms,moves,bound\n";
  const shard_spec shard = a.shard.empty() ? shard_spec{} : parse_shard(a.shard);
  std::size_t chosen = 0, attempted = 0, solved = 0, optimal_matches = 0;
  for (const auto& inst : instances) {
    if (!ids.empty() && !ids.count(inst.id)) continue;
    if (!shard.holds(chosen++)) continue;
    ++attempted;
    const auto [r, moves, parity] = puzzle::solve_instance(inst, a.planner);
    std::cout << inst.id << ',';
    if (r.solved()) std::cout << r.cost;
    std::cout << ',';
    if (inst.optimal >= 0) std::cout << inst.optimal;
    std::cout << ',' << r.stats.expansions << ',' << std::fixed << std::setprecision(3)
              << r.stats.time_ms << std::defaultfloat << ',' << moves << ',';
    if (r.solved()) std::cout << std::setprecision(6) << bound_of(a.planner, r);
    std::cout << '\n';
    if (r.solved()) {
      ++solved;
      if (r.cost == inst.optimal) ++optimal_matches;
    } else {
      std::cerr << "mhs puzzle: instance " << inst.id << ": " << to_string(r.status)
                << (parity ? " (unsolvable parity)" : "")
                << (r.stats.stopped_by == stop_reason::none
                        ? ""
                        : " by " + std::string(to_string(r.stats.stopped_by)))
                << "\n";
    }
  }
  std::cerr << "mhs puzzle: " << solved << "/" << attempted << " solved, " << optimal_matches
            << " at the published optimum\n";
  return solved == attempted ? 0 : 1;
}

int run_puzzle(const puzzle_args& a) {
  const auto instances = puzzle::load_instances(a.path);
  const std::set<int> ids = a.ids.empty() ? std::set<int>{} : parse_ids(a.ids);
  return solve_all(a, instances, ids);
}

} // namespace

command add_puzzle_command(CLI::App& app) {
  auto args = std::make_shared<puzzle_args>();
  CLI::App* cmd = app.add_subcommand(
      "puzzle", "solve sliding-tile instances (Korf's format or one board per line)");
  cmd->add_option("INSTANCES", args->path, "instance file")->required();
  add_planner_options(*cmd, args->planner, true, true);
  cmd->add_option("--ids", args->ids, "instance ids to solve, e.g. 1,5-9 (default: all)");
  add_shard_option(*cmd, args->shard, "instances (of those --ids picks)");
  return [args] { return run_puzzle(*args); };
}

} // namespace mhs::app
