// mhs bench sweep DIR|CASE...: plans every case with every planner (in parallel threads) and
// writes per-run KPIs, the paper's tables, mean improvements, a bar chart and chosen pictures.
// With --shard K/N it plans one slice and records it; mhs bench merge joins the slices.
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
#include "mhs/common/shard.hpp"
#include "mhs/parking/plan_settings.hpp"
#include "mhs/parking/report.hpp"
#include "mhs/parking/sweep.hpp"

namespace mhs::app {

namespace {

namespace fs = std::filesystem;

struct sweep_args {
  std::vector<std::string> inputs, planners{"hybrid-astar", "smha", "imha"}, pictures, grid;
  std::string vehicle = "tpcap", out_dir = "sweep", shard; ///< empty: not sharded
  int jobs = 1;
  parking::plan_options options;
  parking::map_options maps;
};

struct merge_args {
  std::string out_dir;
  std::vector<std::string> shard_dirs;
};

/// What a shard records of each case file: a hash of its bytes, in hex.
std::string digest(const std::string& bytes) {
  std::ostringstream o;
  o << std::hex << std::setw(16) << std::setfill('0') << fnv1a(bytes);
  return o.str();
}

void make_output_dirs(const fs::path& out) {
  std::error_code ec;
  for (const char* sub : {"", "plans", "pictures"}) {
    fs::create_directories(out / sub, ec);
    if (ec)
      throw make_input_error(out.string(), 0,
                             "cannot create the output directory (" + ec.message() + ")");
  }
}

/// The tables of a whole sweep, from its results: kpis.csv, table.md and improvements.svg.
/// The unsharded sweep and the merge of its shards both write them here.
void write_reports(const fs::path& out, const parking::sweep_table& table) {
  write_file((out / "kpis.csv").string(), parking::sweep_csv(table));
  const auto improvements = parking::sweep_improvements(table);
  const fs::path sweep_name =
      out.filename().empty() ? out.parent_path().filename() : out.filename();
  const std::string title = sweep_name.string() + ", " + std::to_string(table.cases.size()) +
                            " cases: mean improvement per KPI";
  write_file((out / "improvements.svg").string(), parking::improvements_svg(improvements, title));
  write_file((out / "table.md").string(),
             "## Mean improvements\n\n" + parking::improvements_markdown(improvements) +
                 "\n## Per-case KPIs\n\n" + parking::sweep_markdown(table));
}

/// The summary line and exit status of a sweep or merge.
int summarise(const char* what, const parking::sweep_table& table, const std::vector<bool>& held,
              const std::string& wrote) {
  std::size_t solved = 0, runs = 0;
  for (std::size_t i = 0; i < table.results.size(); ++i) {
    if (!held.empty() && !held[i]) continue;
    ++runs;
    solved += table.results[i].status == "solved";
  }
  std::cerr << what << ": " << solved << '/' << runs << " runs solved; wrote " << wrote << '\n';
  return solved == runs ? 0 : 1;
}

/// The progress line of each finished run: a bar on a terminal, one line per run otherwise.
parking::sweep_progress progress_printer(const parking::sweep_table& table) {
  const bool tty = isatty(fileno(stderr)) != 0;
  return [&table, tty](std::size_t done, std::size_t total, std::size_t c, std::size_t p,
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
}

/// Pictures, with the expanded states, of the chosen cases (or slot 27, or the first case) by
/// the runs this shard holds. They are planned again with expansion recording on, so the
/// sweep's timings stay clean.
void draw_pictures(const sweep_args& a, const fs::path& out, const parking::sweep_table& table,
                   const std::vector<parking::scenario>& cases,
                   const std::vector<parking::sweep_planner>& planners, const parking::vehicle& v,
                   const std::vector<bool>& held) {
  std::vector<std::size_t> chosen;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& n = table.cases[c];
    const bool named = std::find(a.pictures.begin(), a.pictures.end(), n) != a.pictures.end();
    if (a.pictures.empty() ? n.ends_with("_27") : named) chosen.push_back(c);
  }
  if (chosen.empty() && a.pictures.empty()) chosen.push_back(0);
  for (const std::size_t c : chosen)
    for (std::size_t p = 0; p < planners.size(); ++p) {
      if (!held[c * planners.size() + p]) continue;
      auto o = planners[p].options;
      o.record_expansions = true;
      parking::scenario titled = cases[c]; // titled by the case's name, not its path
      titled.name = table.cases[c] + " (" + planners[p].name + ")";
      write_file((out / "pictures" / (table.cases[c] + "." + planners[p].name + ".svg")).string(),
                 parking::plan_svg(parking::plan(cases[c], v, o, a.maps), titled, v, true));
    }
}

/// A shard's own kpis.csv (its runs' lines) and its record, shard.json; the tables wait for the
/// merge.
void write_shard(const fs::path& out, const parking::sweep_table& table,
                 const std::vector<bool>& held, shard_spec shard,
                 const parking::sweep_origin& origin) {
  std::ostringstream csv;
  std::istringstream all(parking::sweep_csv(table));
  std::string line;
  std::getline(all, line);
  csv << line << '\n';
  for (std::size_t i = 0; std::getline(all, line); ++i)
    if (held[i]) csv << line << '\n';
  write_file((out / "kpis.csv").string(), csv.str());
  write_file((out / "shard.json").string(), parking::shard_json(table, held, shard, origin));
}

int run_sweep_command(const sweep_args& a) {
  const bool sharded = !a.shard.empty();
  const shard_spec shard = sharded ? parse_shard(a.shard) : shard_spec{};
  const auto v = parking::load_vehicle(a.vehicle);
  std::vector<parking::sweep_axis> axes;
  for (const auto& g : a.grid)
    axes.push_back(parking::parse_sweep_axis(g));
  const auto planners = parking::make_sweep_planners(a.planners, a.options, a.maps, axes);
  parking::sweep_table table;
  parking::sweep_origin origin;
  for (const auto& p : planners) {
    table.planners.push_back(p.name);
    origin.planner_settings.push_back(parking::describe_plan_settings(p.options, a.maps));
  }
  std::vector<parking::scenario> cases;
  for (const auto& f : parking::sweep_case_files(a.inputs)) {
    cases.push_back(parking::load_tpcap(f));
    table.cases.push_back(fs::path(f).stem().string());
    origin.case_digests.push_back(digest(read_text_file(f)));
  }
  std::ostringstream vehicle;
  vehicle.precision(17);
  vehicle << v.wheelbase << ' ' << v.front_overhang << ' ' << v.rear_overhang << ' ' << v.width
          << ' ' << v.max_steer;
  origin.vehicle = vehicle.str();
  const fs::path out(a.out_dir);
  make_output_dirs(out);

  const auto held = parking::shard_runs(table, shard);
  table.results = parking::run_sweep(cases, v, a.maps, planners, a.jobs, progress_printer(table), held);
  for (std::size_t c = 0; c < cases.size(); ++c)
    for (std::size_t p = 0; p < planners.size(); ++p)
      if (held[c * planners.size() + p])
        write_file((out / "plans" / (table.cases[c] + "." + table.planners[p] + ".json")).string(),
                   parking::plan_json(table.at(c, p), table.planners[p], table.cases[c], v));
  draw_pictures(a, out, table, cases, planners, v, held);
  if (!sharded) {
    write_reports(out, table);
    return summarise("mhs bench sweep", table, held,
                     (out / "table.md").string() + ", kpis.csv, improvements.svg, plans/ and pictures/");
  }
  write_shard(out, table, held, shard, origin);
  return summarise("mhs bench sweep", table, held,
                   (out / "shard.json").string() + " (shard " + shard.text() +
                       "), kpis.csv, plans/ and pictures/");
}

/// Copies the files of every shard's plans/ and pictures/ into out.
void copy_shard_files(const std::vector<std::string>& dirs, const fs::path& out) {
  for (const auto& d : dirs)
    for (const char* sub : {"plans", "pictures"}) {
      const fs::path from = fs::path(d) / sub;
      if (!fs::is_directory(from)) continue;
      for (const auto& e : fs::directory_iterator(from))
        if (e.is_regular_file()) write_file((out / sub / e.path().filename()).string(), read_text_file(e.path().string()));
    }
}

int run_merge_command(const merge_args& a) {
  std::vector<parking::shard_record> records;
  for (const auto& d : a.shard_dirs) {
    const std::string file = (fs::path(d) / "shard.json").string();
    if (!fs::is_regular_file(file))
      throw make_input_error(d, 0, "no shard.json here (is it the --out of mhs bench sweep --shard?)");
    records.push_back({file, read_text_file(file)});
  }
  const parking::sweep_table table = parking::merge_shards(records); // checks all before writing
  const fs::path out(a.out_dir);
  make_output_dirs(out);
  copy_shard_files(a.shard_dirs, out);
  write_reports(out, table);
  return summarise("mhs bench merge", table, {},
                   (out / "table.md").string() + ", kpis.csv, improvements.svg, plans/ and pictures/");
}

} // namespace

command add_bench_command(CLI::App& app) {
  auto a = std::make_shared<sweep_args>();
  auto m = std::make_shared<merge_args>();
  auto which = std::make_shared<int>(0);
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
  add_shard_option(*cmd, a->shard, "runs (case x planner, by name), for `mhs bench merge`");
  add_plan_options(*cmd, a->options, a->maps);
  cmd->add_option("--grid", a->grid,
                  "NAME=V1,V2,...: plan with each value of a numeric setting (a plan option's "
                  "name, e.g. w1=1.5,2,3); several cross, and the tables group by option set");
  cmd->add_option("--pictures", a->pictures,
                  "comma-separated case names to draw (default: slot 27, else the first case)")
      ->delimiter(',');
  cmd->callback([which] { *which = 0; });
  CLI::App* merge = bench->add_subcommand(
      "merge", "join the shards of one sweep into its tables, as the unsharded sweep writes them");
  merge->add_option("OUT", m->out_dir, "output directory")->required();
  merge->add_option("SHARD_DIRS", m->shard_dirs, "the --out directories of shards 1..N")->required();
  merge->callback([which] { *which = 1; });
  return [a, m, which] { return *which == 0 ? run_sweep_command(*a) : run_merge_command(*m); };
}

} // namespace mhs::app
