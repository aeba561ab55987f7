// mhs: multi-heuristic search from the command line. `mhs --help` lists the subcommands.
#include <exception>
#include <iostream>
#include <map>
#include <vector>

#include "commands.hpp"
#include "mhs/common/input_error.hpp"

namespace mhs::app {

void add_planner_options(CLI::App& cmd, planner_options& o, bool with_bidirectional) {
  static const std::map<std::string, planner> names{{"astar", planner::astar},
                                                    {"wastar", planner::wastar},
                                                    {"smha", planner::smha},
                                                    {"imha", planner::imha},
                                                    {"bidirectional", planner::bidirectional}};
  std::vector<std::string> allowed{"astar", "wastar", "smha", "imha"};
  if (with_bidirectional) allowed.push_back("bidirectional");
  cmd.add_option_function<std::string>(
         "--planner", [&o](const std::string& name) { o.which = names.at(name); },
         "astar | wastar (weight w1*w2) | smha | imha" +
             std::string(with_bidirectional ? " | bidirectional (A* from both ends, weight w1)" : ""))
      ->check(CLI::IsMember(allowed));
  cmd.add_option("--w1", o.w1, "heuristic inflation, >= 1")->check(CLI::Range(1.0, 1e6));
  cmd.add_option("--w2", o.w2, "anchor factor for SMHA*/IMHA*, >= 1")->check(CLI::Range(1.0, 1e6));
  cmd.add_option("--time-limit", o.time_limit_s, "seconds per problem (0 = no limit)")
      ->check(CLI::Range(0.0, 1e7));
}

}  // namespace mhs::app

int main(int argc, char** argv) {
  CLI::App app{"mhs: multi-heuristic search (A*, weighted A*, SMHA*, IMHA*, bidirectional) and parking"};
  app.require_subcommand(1);
  const auto grid = mhs::app::add_grid_command(app);
  const auto puzzle = mhs::app::add_puzzle_command(app);
  const auto plan = mhs::app::add_plan_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "mhs: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    if (app.got_subcommand("grid")) return grid();
    if (app.got_subcommand("puzzle")) return puzzle();
    if (app.got_subcommand("plan")) return plan();
  } catch (const mhs::input_error& e) {
    std::cerr << "mhs: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mhs: error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
