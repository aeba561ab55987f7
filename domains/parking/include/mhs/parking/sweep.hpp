// A sweep: every case planned with every planner, on a pool of threads. Each run reads only its
// own inputs and writes only its own result slot, so the results do not depend on the number of
// threads (only the time fields vary). Reports: per-run CSV, the paper's per-KPI tables with the
// planners side by side, mean improvements against each baseline, and an SVG bar chart of them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mhs/common/shard.hpp"
#include "mhs/parking/planner.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/vehicle.hpp"

namespace mhs::parking {

struct sweep_planner {
  std::string name; ///< as reported, e.g. "smha" or "weighted-hybrid-astar"
  plan_options options;
};

/// The planner names a sweep accepts: hybrid-astar (at base.hybrid_weight), weighted-hybrid-astar
/// (weight w1*w2, the equal-bound baseline), smha, imha; named with "-bidirectional" when it plans
/// both ways. Throws std::invalid_argument for any other name.
sweep_planner make_sweep_planner(const std::string& name, const plan_options& base);

/// One axis of a parameter grid: a numeric setting (plan_settings.hpp) and its values.
struct sweep_axis {
  std::string setting;
  std::vector<double> values;
};
/// Parses "NAME=V1,V2,..." (NAME as in plan_settings, dashes allowed); throws mhs::input_error.
sweep_axis parse_sweep_axis(const std::string& text);

/// Every planner at every point of the grid that `axes` span (the first axis slowest), points
/// outer and planners inner, so that the tables group the planners by option set. Each name is
/// the planner's, followed by the point as "_NAME=VALUE" per axis (none without axes). Throws
/// mhs::input_error for an unknown planner or a value out of its setting's range.
std::vector<sweep_planner> make_sweep_planners(const std::vector<std::string>& names,
                                               const plan_options& base, const map_options& maps,
                                               const std::vector<sweep_axis>& axes);

/// The case files of a sweep's inputs: each file as given; for a directory, the files its
/// manifest.csv lists (as `mhs lot` writes it), or else every *.csv in it in natural order
/// ("enter_9" before "enter_10"). Throws mhs::input_error for a bad manifest or an empty directory.
std::vector<std::string> sweep_case_files(const std::vector<std::string>& inputs);

/// Called once per finished run, serialised: runs done so far, total, case index, planner index.
using sweep_progress =
    std::function<void(std::size_t, std::size_t, std::size_t, std::size_t, const plan_result&)>;

/// results[c * planners.size() + p] is case c planned by planner p. With `held` (one flag per
/// run, in that order), only the runs it marks are planned; the others stay empty.
std::vector<plan_result> run_sweep(const std::vector<scenario>& cases, const vehicle& v,
                                   const map_options& maps,
                                   const std::vector<sweep_planner>& planners, int jobs,
                                   const sweep_progress& progress = {},
                                   const std::vector<bool>& held = {});

struct sweep_table {
  std::vector<std::string> cases, planners;
  std::vector<plan_result> results; ///< as run_sweep returns them
  const plan_result& at(std::size_t c, std::size_t p) const {
    return results[c * planners.size() + p];
  }
};

/// One row per run: case,planner,status,stopped_by,expanded_states,iterations,time_ms,
/// path_length_m,reverse_length_m,direction_changes,proof (what proves a no_solution:
/// plan_result::proof, empty otherwise).
std::string sweep_csv(const sweep_table& t);

/// Per KPI, a Markdown table with the planners side by side, and its mean over the cases every
/// planner solved.
std::string sweep_markdown(const sweep_table& t);

/// Mean improvement of `planner` over `baseline` per KPI, over the cases both solved:
/// 1 - mean(planner) / mean(baseline) (positive: the planner's value is lower).
struct improvement {
  std::string planner, baseline;
  std::size_t cases = 0; ///< solved by both
  std::vector<std::pair<std::string, double>> by_kpi;
};
/// Every non-Hybrid-A* planner against every Hybrid A* variant of the same option set (the
/// part of the name from its first '_', see make_sweep_planners).
std::vector<improvement> sweep_improvements(const sweep_table& t);
std::string improvements_markdown(const std::vector<improvement>& imp);
std::string improvements_svg(const std::vector<improvement>& imp, const std::string& title);

/// The runs of t (its case and planner names) that shard s holds, one flag per run in
/// results' order: a run's rank is its place among all runs sorted by a hash (FNV-1a) of its
/// case and planner names, so that each shard gets a mix of cases and planners.
std::vector<bool> shard_runs(const sweep_table& t, shard_spec s);

/// What a shard was cut from. A merge takes only shards that agree on all of it.
struct sweep_origin {
  std::vector<std::string> case_digests;     ///< per case, a hash of its file's bytes
  std::vector<std::string> planner_settings; ///< per planner, describe_plan_settings
  std::string vehicle;                       ///< the vehicle's parameters
};

/// A shard's record (its shard.json): the slice, the origin, the table's names and the results
/// of the runs it holds, at full precision.
std::string shard_json(const sweep_table& t, const std::vector<bool>& held, shard_spec s,
                       const sweep_origin& origin);

/// One shard's record as read back: `file` names it in errors.
struct shard_record {
  std::string file, text;
};
/// The whole table from the records of shards 1..N of one sweep, as the unsharded sweep would
/// have made it (the results carry status, stopped_by, proof and the KPIs of sweep_csv). Throws
/// mhs::input_error, naming the file, for a record that does not parse, shards cut from
/// different inputs, options or N, a shard given twice, or a shard missing.
sweep_table merge_shards(const std::vector<shard_record>& records);

} // namespace mhs::parking
