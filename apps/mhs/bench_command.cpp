// mhs bench sweep DIR|CASE...: plans every case with every planner (in parallel threads) and
// writes per-run KPIs, the paper's tables, mean improvements, a bar chart and chosen pictures.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/parking/report.hpp"
#include "mhs/parking/sweep.hpp"

namespace mhs::app {

namespace {

namespace fs = std::filesystem;

struct sweep_args {
  std::vector<std::string> inputs, planners{"hybrid-astar", "smha", "imha"}, pictures;
  std::string vehicle = "tpcap", out_dir = "sweep";
  int jobs = 1;
  parking::plan_options options;
  parking::map_options maps;
};

int run_sweep_command(const sweep_args& a) {
  const auto v = parking::load_vehicle(a.vehicle);
  std::vector<parking::sweep_planner> planners;
  for (const auto& name : a.planners) {
    try {
      planners.push_back(parking::make_sweep_planner(name, a.options));
    } catch (const std::invalid_argument& e) {
      throw input_error(std::string("--planners: ") + e.what());
    }
  }
  parking::sweep_table table;
  std::vector<parking::scenario> cases;
  for (const auto& f : parking::sweep_case_files(a.inputs)) {
    cases.push_back(parking::load_tpcap(f));
    table.cases.push_back(fs::path(f).stem().string());
  }
  for (const auto& p : planners)
    table.planners.push_back(p.name);
  std::error_code ec;
  for (const char* sub : {"", "plans", "pictures"}) {
    fs::create_directories(fs::path(a.out_dir) / sub, ec);
    if (ec)
      throw make_input_error(a.out_dir, 0,
                             "cannot create the output directory (" + ec.message() + ")");
  }

  const bool tty = isatty(fileno(stderr)) != 0;
  const auto progress = [&](std::size_t done, std::size_t total, std::size_t c, std::size_t p,
                            const parking::plan_result& r) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "sweep " << done << '/' << total << ": "
         << table.cases[c] << ' ' << table.planners[p] << ' ' << r.status << ' ' << r.kpis.time_ms
         << " ms";
    if (tty) {
      const int width = 30, filled = static_cast<int>(width * done / total);
      std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
                << line.str() << "\033[K" << (done == total ? "\n" : "") << std::flush;
    } else {
      std::cerr << line.str() << '\n';
    }
  };
  table.results = parking::run_sweep(cases, v, a.maps, planners, a.jobs, progress);

  const fs::path out(a.out_dir);
  for (std::size_t c = 0; c < cases.size(); ++c)
    for (std::size_t p = 0; p < planners.size(); ++p)
      write_file((out / "plans" / (table.cases[c] + "." + table.planners[p] + ".json")).string(),
                 parking::plan_json(table.at(c, p), table.planners[p], table.cases[c], v));
  write_file((out / "kpis.csv").string(), parking::sweep_csv(table));
  const auto improvements = parking::sweep_improvements(table);
  const fs::path sweep_name =
      out.filename().empty() ? out.parent_path().filename() : out.filename();
  const std::string title = sweep_name.string() + ", " + std::to_string(cases.size()) +
                            " cases: mean improvement per KPI";
  write_file((out / "improvements.svg").string(), parking::improvements_svg(improvements, title));
  write_file((out / "table.md").string(),
             "## Mean improvements\n\n" + parking::improvements_markdown(improvements) +
                 "\n## Per-case KPIs\n\n" + parking::sweep_markdown(table));

  // Pictures, with the expanded states: the chosen cases, or slot 27, or the first case. They
  // are planned again with expansion recording on, so the sweep's timings stay clean.
  std::vector<std::size_t> chosen;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& n = table.cases[c];
    const bool named = std::find(a.pictures.begin(), a.pictures.end(), n) != a.pictures.end();
    if (a.pictures.empty() ? n.ends_with("_27") : named) chosen.push_back(c);
  }
  if (chosen.empty() && a.pictures.empty()) chosen.push_back(0);
  for (const std::size_t c : chosen)
    for (const auto& p : planners) {
      auto o = p.options;
      o.record_expansions = true;
      parking::scenario titled = cases[c]; // titled by the case's name, not its path
      titled.name = table.cases[c] + " (" + p.name + ")";
      write_file((out / "pictures" / (table.cases[c] + "." + p.name + ".svg")).string(),
                 parking::plan_svg(parking::plan(cases[c], v, o, a.maps), titled, v, true));
    }
  std::size_t solved = 0;
  for (const auto& r : table.results)
    solved += r.status == "solved";
  std::cerr << "mhs bench sweep: " << solved << '/' << table.results.size()
            << " runs solved; wrote " << (out / "table.md").string()
            << ", kpis.csv, improvements.svg, plans/ and pictures/\n";
  return solved == table.results.size() ? 0 : 1;
}

} // namespace

command add_bench_command(CLI::App& app) {
  auto a = std::make_shared<sweep_args>();
  CLI::App* bench = app.add_subcommand("bench", "benchmark runs over many cases");
  bench->require_subcommand(1);
  CLI::App* cmd =
      bench->add_subcommand("sweep", "plan every case with every planner; KPI tables and charts");
  cmd->add_option("INPUTS", a->inputs, "case files, or directories of them (as `mhs lot` writes)")
      ->required();
  cmd->add_option("--planners", a->planners,
                  "comma-separated: hybrid-astar, weighted-hybrid-astar (weight w1*w2), smha, imha")
      ->delimiter(',');
  cmd->add_option("--jobs", a->jobs, "parallel runs (default 1)")->check(CLI::Range(1, 256));
  cmd->add_option("--out", a->out_dir, "output directory (default sweep)");
  cmd->add_option("--vehicle", a->vehicle, "tpcap | leon | FILE.json");
  add_plan_options(*cmd, a->options, a->maps);
  cmd->add_option("--pictures", a->pictures,
                  "comma-separated case names to draw (default: slot 27, else the first case)")
      ->delimiter(',');
  return [a] { return run_sweep_command(*a); };
}

} // namespace mhs::app
