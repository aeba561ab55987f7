// The subcommands of the mhs tool. Each registers its options on the CLI11 app and returns the
// callback that runs it; the callback returns the process exit status
// (0 done, 1 some problem not solved, 2 bad input or usage).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace mhs::parking {
struct plan_options;
struct map_options;
} // namespace mhs::parking

namespace mhs::app {

using command = std::function<int()>;

command add_grid_command(CLI::App& app);
command add_puzzle_command(CLI::App& app);
command add_plan_command(CLI::App& app);
command add_lot_command(CLI::App& app);
command add_bench_command(CLI::App& app);
command add_lattice_command(CLI::App& app);
command add_arm_command(CLI::App& app);

/// The tuning options of a parking plan (weights, limits, lattice, costs, --bidirectional) and of
/// its maps (--margin), shared by `mhs plan` and `mhs bench sweep`.
void add_plan_options(CLI::App& cmd, parking::plan_options& o, parking::map_options& m);

/// Planner names shared by the grid and puzzle commands.
enum class planner { astar, wastar, smha, imha, bidirectional };

/// The options every subcommand shares: planner and weights, validated by CLI11.
struct planner_options {
  planner which = planner::astar;
  double w1 = 1.0;
  double w2 = 1.0;
  double time_limit_s = 10.0; ///< per problem; 0 = none
  std::uint64_t max_expansions = std::numeric_limits<std::uint64_t>::max();
  double max_memory_gib = 4.0; ///< search nodes are counted against this
};
void add_planner_options(CLI::App& cmd, planner_options& o, bool with_bidirectional);
/// The name --planner takes for p.
std::string planner_name(planner p);

/// Writes a whole output file; throws mhs::input_error ("PATH: cannot write output file").
void write_file(const std::string& path, const std::string& text);

/// A number option within [lo, hi] (finite, the whole text a number), handed to `set`: "not a
/// number" and "out of range" are told apart.
CLI::Option* add_number(CLI::App& cmd, const std::string& name, std::function<void(double)> set,
                        double lo, double hi, const std::string& help);
/// The same, stored in `value`.
CLI::Option* add_number(CLI::App& cmd, const std::string& name, double& value, double lo, double hi,
                        const std::string& help);

} // namespace mhs::app
