// The subcommands of the mhs tool. Each registers its options on the CLI11 app and returns the
// callback that runs it; the callback returns the process exit status
// (0 done, 1 some problem not solved, 2 bad input or usage).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include "mhs/search/planner_choice.hpp"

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

/// The planners by name, shared with the Python package (mhs/search/planner_choice.hpp).
using mhs::planner;
using mhs::planner_options;
/// --planner, the weights and the limits; with_anytime adds arastar, --anytime and --schedule.
void add_planner_options(CLI::App& cmd, planner_options& o, bool with_bidirectional,
                         bool with_anytime = false);

/// --shard K/N: only the K-th of N fixed slices of `what`, by their order in the input
/// (mhs/common/shard.hpp, docs/scale.md). Parsed by the command, with parse_shard.
void add_shard_option(CLI::App& cmd, std::string& text, const std::string& what);

/// --telemetry: what each queue did, into the plan's JSON (search/telemetry.hpp).
void add_telemetry_flag(CLI::App& cmd, bool& telemetry);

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
