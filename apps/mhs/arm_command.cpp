// mhs arm ENV.cfg: plans a planar N-link arm (SBPL robarm files) to its end-effector goal cell.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "mhs/arm/arm_planner.hpp"
#include "mhs/arm/report.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/search/planner_choice.hpp"

namespace mhs::app {

namespace {

struct arm_args {
  std::string env_path, json_path, svg_path;
  planner_options planner{.which = planner::smha, .w1 = arm::default_w1, .w2 = arm::default_w2};
  bool telemetry = false;
};

/// Which search gave the plan, when it was not the one asked for: the raced partner
/// (docs/algorithms/race.md) or the trees from both ends.
std::string partner_note(const arm::plan_result& r) {
  if (r.trees && r.trees->found) return "; found by the trees from both ends (no bound)";
  if (!r.race || !r.race->partner_won) return "";
  std::ostringstream s;
  s << "; found by the raced partner (" << to_string(r.race->schedule) << ", w1 " << r.race->w1
    << ", w2 " << r.race->w2 << ")";
  return s.str();
}

int run_arm(const arm_args& a) {
  for (const auto& p : {a.json_path, a.svg_path})
    if (!p.empty() && !std::ofstream(p, std::ios::app))
      throw make_input_error(p, 0, "cannot open output file for writing");
  const arm::arm_environment env = arm::load_robarm(a.env_path);
  const std::string name(planner_name(a.planner.which));
  arm::plan_request req = arm::request_for(a.planner);
  req.record_telemetry = a.telemetry;
  const arm::plan_result r = arm::plan(env, req);
  if (!a.json_path.empty()) write_file(a.json_path, arm::plan_json(r, env, name));
  if (r.status == "invalid_input") {
    std::cerr << "mhs: " << r.error << "\n";
    return 2;
  }
  if (!a.svg_path.empty()) write_file(a.svg_path, arm::plan_svg(r, env, name));
  std::cerr << std::fixed << std::setprecision(2) << "mhs arm: " << a.env_path << ": " << r.status
            << " with " << name << "; " << env.link_lengths.size() << " links, cost "
            << std::setprecision(0) << r.cost << std::setprecision(2) << " steps; "
            << r.expanded_states << " expansions; " << r.time_ms << " ms"
            << (r.stopped_by.empty() ? "" : " (stopped by " + r.stopped_by + ")")
            << (r.proof.empty() ? "" : " (proof: " + r.proof + ")") << partner_note(r) << "\n";
  return r.status == "solved" ? 0 : 1;
}

} // namespace

command add_arm_command(CLI::App& app) {
  auto a = std::make_shared<arm_args>();
  CLI::App* cmd = app.add_subcommand("arm", "plan a planar N-link arm (SBPL robarm .cfg files); SMHA* and IMHA* race a partner search on a second thread");
  cmd->add_option("ENV", a->env_path, "SBPL EnvironmentROBARM .cfg file")->required();
  add_planner_options(*cmd, a->planner, false, true);
  cmd->add_option("--json", a->json_path, "write the plan as JSON");
  cmd->add_option("--svg", a->svg_path, "write a picture of the plan");
  add_telemetry_flag(*cmd, a->telemetry);
  return [a] { return run_arm(*a); };
}

} // namespace mhs::app
