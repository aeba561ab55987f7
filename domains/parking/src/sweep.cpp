#include "mhs/parking/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include <nlohmann/json.hpp>

#include "mhs/common/input_error.hpp"
#include "mhs/parking/plan_settings.hpp"

namespace mhs::parking {

sweep_planner make_sweep_planner(const std::string& name, const plan_options& base) {
  sweep_planner p{name, base};
  if (name == "hybrid-astar") {
    p.options.planner = planner_kind::hybrid_astar; // at --hybrid-weight (default 1)
  } else if (name == "weighted-hybrid-astar") {
    p.options.planner = planner_kind::hybrid_astar;
    p.options.hybrid_weight = base.w1 * base.w2;
  } else if (name == "smha") {
    p.options.planner = planner_kind::smha;
  } else if (name == "imha") {
    p.options.planner = planner_kind::imha;
  } else {
    throw std::invalid_argument("unknown planner '" + name +
                                "' (hybrid-astar, weighted-hybrid-astar, smha, imha)");
  }
  if (plans_both_ways(p.options)) p.name += "-bidirectional";
  return p;
}

sweep_axis parse_sweep_axis(const std::string& text) {
  const auto bad = [&](const std::string& what) {
    return make_input_error("--grid", 0, "'" + text + "': " + what);
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw bad("not NAME=V1,V2,...");
  sweep_axis axis{text.substr(0, eq), {}};
  std::replace(axis.setting.begin(), axis.setting.end(), '-', '_');
  std::istringstream values(text.substr(eq + 1));
  for (std::string v; std::getline(values, v, ',');) {
    const auto number = parse_double(v);
    if (!number) throw bad("'" + v + "' is not a number");
    axis.values.push_back(*number);
  }
  if (axis.values.empty()) throw bad("no values");
  return axis;
}

std::vector<sweep_planner> make_sweep_planners(const std::vector<std::string>& names,
                                               const plan_options& base, const map_options& maps,
                                               const std::vector<sweep_axis>& axes) {
  std::vector<sweep_planner> out;
  std::vector<std::size_t> at(axes.size(), 0); // the grid point, an odometer over the axes
  for (;;) {
    plan_options o = base;
    map_options m = maps;
    std::ostringstream point;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const double v = axes[a].values[at[a]];
      try {
        apply_plan_setting(o, m, axes[a].setting, v);
      } catch (const input_error& e) {
        throw input_error(std::string("--grid: ") + e.what());
      }
      // A sweep plans every run on one set of map options, so an axis may not move them.
      if (m.margin != maps.margin)
        throw input_error("--grid: " + axes[a].setting + " sets the map, not the planner; give it once, as --margin");
      point << '_' << axes[a].setting << '=' << v;
    }
    for (const auto& name : names) {
      try {
        out.push_back(make_sweep_planner(name, o));
      } catch (const std::invalid_argument& e) {
        throw input_error(std::string("--planners: ") + e.what());
      }
      out.back().name += point.str();
    }
    std::size_t a = axes.size();
    while (a > 0 && ++at[a - 1] == axes[a - 1].values.size())
      at[--a] = 0;
    if (a == 0) return out;
  }
}

std::vector<plan_result> run_sweep(const std::vector<scenario>& cases, const vehicle& v,
                                   const map_options& maps,
                                   const std::vector<sweep_planner>& planners, int jobs,
                                   const sweep_progress& progress, const std::vector<bool>& held) {
  std::vector<plan_result> results(cases.size() * planners.size());
  std::vector<std::size_t> runs;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (held.empty() || held[i]) runs.push_back(i);
  const std::size_t total = runs.size();
  std::atomic<std::size_t> next{0};
  std::mutex report;
  std::size_t done = 0;
  const auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < total;) {
      const std::size_t i = runs[k], c = i / planners.size(), p = i % planners.size();
      results[i] = plan(cases[c], v, planners[p].options, maps);
      const std::lock_guard lock(report);
      ++done;
      if (progress) progress(done, total, c, p, results[i]);
    }
  };
  const int threads = static_cast<int>(std::clamp<std::size_t>(
      static_cast<std::size_t>(std::max(1, jobs)), 1, std::max<std::size_t>(1, total)));
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(worker);
  worker();
  return results;
}

namespace {

struct kpi {
  const char* name;
  double (*get)(const plan_result&);
  int decimals;
};
const kpi kpis[] = {
    {"expanded_states",
     [](const plan_result& r) { return static_cast<double>(r.kpis.expanded_states); }, 0},
    {"iterations", [](const plan_result& r) { return static_cast<double>(r.kpis.iterations); }, 0},
    {"time_ms", [](const plan_result& r) { return r.kpis.time_ms; }, 2},
    {"path_length_m", [](const plan_result& r) { return r.kpis.path_length_m; }, 2},
    {"reverse_length_m", [](const plan_result& r) { return r.kpis.reverse_length_m; }, 2},
    {"direction_changes",
     [](const plan_result& r) { return static_cast<double>(r.kpis.direction_changes); }, 0},
};

bool is_baseline(const std::string& planner) {
  return planner.substr(0, planner.find('_')).find("hybrid-astar") != std::string::npos;
}

/// A planner's option set: its name from the first '_' (make_sweep_planners).
std::string option_set_of(const std::string& planner) {
  const auto cut = planner.find('_');
  return cut == std::string::npos ? std::string() : planner.substr(cut);
}

std::string fixed(double v, int decimals) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << v;
  return o.str();
}

/// A run's status, with what proves it when it is a proven no_solution.
std::string status_of(const plan_result& r) {
  return r.proof.empty() ? r.status : r.status + " (" + r.proof + ")";
}

/// Cases solved by every planner in `which`.
std::vector<std::size_t> solved_by_all(const sweep_table& t,
                                       const std::vector<std::size_t>& which) {
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < t.cases.size(); ++c)
    if (std::all_of(which.begin(), which.end(),
                    [&](std::size_t p) { return t.at(c, p).status == "solved"; }))
      out.push_back(c);
  return out;
}

double mean_of(const sweep_table& t, const kpi& k, std::size_t p,
               const std::vector<std::size_t>& cases) {
  double sum = 0;
  for (const std::size_t c : cases)
    sum += k.get(t.at(c, p));
  return cases.empty() ? 0.0 : sum / static_cast<double>(cases.size());
}

} // namespace

std::string sweep_csv(const sweep_table& t) {
  std::ostringstream o;
  o << "case,planner,status,stopped_by";
  for (const auto& k : kpis)
    o << ',' << k.name;
  o << ",proof\n";
  for (std::size_t c = 0; c < t.cases.size(); ++c)
    for (std::size_t p = 0; p < t.planners.size(); ++p) {
      const auto& r = t.at(c, p);
      o << t.cases[c] << ',' << t.planners[p] << ',' << r.status << ',' << r.stopped_by;
      for (const auto& k : kpis)
        o << ',' << fixed(k.get(r), k.decimals == 0 ? 0 : 3);
      o << ',' << r.proof << '\n';
    }
  return o.str();
}

std::string sweep_markdown(const sweep_table& t) {
  std::vector<std::size_t> all(t.planners.size());
  for (std::size_t p = 0; p < all.size(); ++p)
    all[p] = p;
  const auto common = solved_by_all(t, all);
  std::ostringstream o;
  o << "Solved:";
  for (std::size_t p = 0; p < t.planners.size(); ++p) {
    std::size_t n = 0;
    for (std::size_t c = 0; c < t.cases.size(); ++c)
      n += t.at(c, p).status == "solved";
    o << (p ? ", " : " ") << t.planners[p] << ' ' << n << '/' << t.cases.size();
  }
  o << ". Means are over the " << common.size()
    << " cases every planner solved; a run that did not solve shows its status.\n";
  for (const auto& k : kpis) {
    o << "\n#### " << k.name << "\n\n| case |";
    for (const auto& p : t.planners)
      o << ' ' << p << " |";
    o << "\n|---|";
    for (std::size_t p = 0; p < t.planners.size(); ++p)
      o << "---:|";
    o << '\n';
    for (std::size_t c = 0; c < t.cases.size(); ++c) {
      o << "| " << t.cases[c] << " |";
      for (std::size_t p = 0; p < t.planners.size(); ++p) {
        const auto& r = t.at(c, p);
        o << ' ' << (r.status == "solved" ? fixed(k.get(r), k.decimals) : status_of(r)) << " |";
      }
      o << '\n';
    }
    o << "| **mean** |";
    for (std::size_t p = 0; p < t.planners.size(); ++p)
      o << " **" << fixed(mean_of(t, k, p, common), 2) << "** |";
    o << '\n';
  }
  return o.str();
}

std::vector<improvement> sweep_improvements(const sweep_table& t) {
  std::vector<improvement> out;
  for (std::size_t b = 0; b < t.planners.size(); ++b) {
    if (!is_baseline(t.planners[b])) continue;
    for (std::size_t p = 0; p < t.planners.size(); ++p) {
      if (is_baseline(t.planners[p]) || option_set_of(t.planners[p]) != option_set_of(t.planners[b]))
        continue;
      const auto common = solved_by_all(t, {b, p});
      improvement imp{t.planners[p], t.planners[b], common.size(), {}};
      for (const auto& k : kpis) {
        const double mb = mean_of(t, k, b, common), mp = mean_of(t, k, p, common);
        imp.by_kpi.emplace_back(k.name, mb > 0 ? 1.0 - mp / mb : mp > 0 ? -INFINITY : 0.0);
      }
      out.push_back(std::move(imp));
    }
  }
  return out;
}

std::string improvements_markdown(const std::vector<improvement>& imp) {
  std::ostringstream o;
  o << "| planner | against | cases |";
  for (const auto& k : kpis)
    o << ' ' << k.name << " |";
  o << "\n|---|---|---:|";
  for (std::size_t i = 0; i < std::size(kpis); ++i)
    o << "---:|";
  o << '\n';
  for (const auto& m : imp) {
    o << "| " << m.planner << " | " << m.baseline << " | " << m.cases << " |";
    for (const auto& [name, value] : m.by_kpi)
      o << ' ' << (std::isfinite(value) ? fixed(100 * value, 1) + "%" : "n/a") << " |";
    o << '\n';
  }
  o << "\nImprovement = 1 - mean(planner) / mean(baseline) over the cases both solved; positive "
       "means lower.\n";
  return o.str();
}

std::string improvements_svg(const std::vector<improvement>& imp, const std::string& title) {
  // Grouped bars: one group per KPI, one bar per (planner, baseline) pair; values clamped to
  // [-100%, 100%] with the number printed on each bar.
  const double group_w = 150, bar_w = std::min(40.0, 120.0 / std::max<std::size_t>(1, imp.size()));
  const double left = 60, top = 50, plot_h = 300, width = left + group_w * std::size(kpis) + 20;
  const double zero_y = top + plot_h / 2;
  static constexpr const char* colours[] = {"#2b6cb0", "#dd6b20", "#38a169",
                                            "#805ad5", "#c53030", "#718096"};
  std::ostringstream o;
  o << std::fixed << std::setprecision(1);
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='"
    << top + plot_h + 60 + 18 * imp.size()
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n";
  o << "<text x='" << left << "' y='25' font-size='15'>" << title << "</text>\n";
  for (int pct = -100; pct <= 100; pct += 50) {
    const double y = zero_y - pct / 100.0 * plot_h / 2;
    o << "<line x1='" << left << "' x2='" << width - 20 << "' y1='" << y << "' y2='" << y
      << "' stroke='" << (pct == 0 ? "#000" : "#ddd") << "'/>\n<text x='" << left - 8 << "' y='"
      << y + 4 << "' text-anchor='end'>" << pct << "%</text>\n";
  }
  for (std::size_t k = 0; k < std::size(kpis); ++k) {
    const double gx = left + group_w * static_cast<double>(k);
    for (std::size_t i = 0; i < imp.size(); ++i) {
      const double v = imp[i].by_kpi[k].second,
                   shown = std::isfinite(v) ? std::clamp(v, -1.0, 1.0) : 0.0;
      const double x = gx + 15 + bar_w * static_cast<double>(i), h = std::abs(shown) * plot_h / 2;
      o << "<rect x='" << x << "' y='" << (shown >= 0 ? zero_y - h : zero_y) << "' width='"
        << bar_w - 4 << "' height='" << h << "' fill='" << colours[i % std::size(colours)]
        << "'/>\n<text x='" << x + (bar_w - 4) / 2 << "' y='"
        << (shown >= 0 ? zero_y - h - 4 : zero_y + h + 12)
        << "' text-anchor='middle' font-size='10'>"
        << (std::isfinite(v) ? fixed(100 * v, 0) + "%" : "n/a") << "</text>\n";
    }
    o << "<text x='" << gx + group_w / 2 << "' y='" << top + plot_h + 20
      << "' text-anchor='middle'>" << kpis[k].name << "</text>\n";
  }
  for (std::size_t i = 0; i < imp.size(); ++i) {
    const double y = top + plot_h + 40 + 18 * static_cast<double>(i);
    o << "<rect x='" << left << "' y='" << y - 10 << "' width='12' height='12' fill='"
      << colours[i % std::size(colours)] << "'/>\n<text x='" << left + 18 << "' y='" << y << "'>"
      << imp[i].planner << " against " << imp[i].baseline << " (" << imp[i].cases
      << " cases)</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

namespace {

/// Natural order: "enter_9" before "enter_10".
namespace fs = std::filesystem;

bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie])))
        ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je])))
        ++je;
      const auto na = std::stoull(a.substr(i, std::min<std::size_t>(ie - i, 18)));
      const auto nb = std::stoull(b.substr(j, std::min<std::size_t>(je - j, 18)));
      if (na != nb) return na < nb;
      i = ie, j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

} // namespace

std::vector<std::string> sweep_case_files(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const auto& in : inputs) {
    if (!fs::is_directory(in)) {
      files.push_back(in);
      continue;
    }
    const fs::path manifest = fs::path(in) / "manifest.csv";
    std::vector<std::string> found;
    if (fs::exists(manifest)) {
      const std::string text = read_text_file(manifest.string());
      const auto lines = split_lines(text);
      for (std::size_t i = 1; i < lines.size(); ++i) {
        const auto comma = lines[i].find(',');
        if (lines[i].empty()) continue;
        if (comma == 0 || comma == std::string_view::npos)
          throw make_input_error(manifest.string(), i + 1, "expected 'file,...'");
        found.push_back((fs::path(in) / std::string(lines[i].substr(0, comma))).string());
      }
    } else {
      for (const auto& e : fs::directory_iterator(in))
        if (e.is_regular_file() && e.path().extension() == ".csv")
          found.push_back(e.path().string());
      std::sort(found.begin(), found.end(), natural_less);
    }
    if (found.empty()) throw make_input_error(in, 0, "no case files (*.csv) in this directory");
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}


std::vector<bool> shard_runs(const sweep_table& t, shard_spec s) {
  const std::size_t np = t.planners.size(), total = t.cases.size() * np;
  std::vector<std::size_t> order(total);
  for (std::size_t i = 0; i < total; ++i)
    order[i] = i;
  // Ranked by a hash of the names, ties by the names: sorted by name alone, N dividing the
  // planner count would give every run of one planner (all the slow ones) to one shard.
  std::vector<std::uint64_t> hash(total);
  for (std::size_t i = 0; i < total; ++i)
    hash[i] = fnv1a(t.cases[i / np] + '\n' + t.planners[i % np]);
  const auto rank_key = [&](std::size_t i) {
    return std::tie(hash[i], t.cases[i / np], t.planners[i % np]);
  };
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return rank_key(a) < rank_key(b); });
  std::vector<bool> held(total, false);
  for (std::size_t rank = 0; rank < total; ++rank)
    held[order[rank]] = s.holds(rank);
  return held;
}

namespace {

constexpr const char* shard_format = "mhs-sweep-shard/1";

nlohmann::ordered_json origin_json(const sweep_table& t, const sweep_origin& o) {
  nlohmann::ordered_json j;
  j["cases"] = t.cases;
  j["case_digests"] = o.case_digests;
  j["planners"] = t.planners;
  j["planner_settings"] = o.planner_settings;
  j["vehicle"] = o.vehicle;
  return j;
}

} // namespace

std::string shard_json(const sweep_table& t, const std::vector<bool>& held, shard_spec s,
                       const sweep_origin& origin) {
  nlohmann::ordered_json j;
  j["format"] = shard_format;
  j["shard"] = {s.index, s.count};
  j["origin"] = origin_json(t, origin);
  auto runs = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < t.results.size(); ++i) {
    if (!held[i]) continue;
    const plan_result& r = t.results[i];
    nlohmann::ordered_json run;
    run["run"] = i;
    run["status"] = r.status;
    run["stopped_by"] = r.stopped_by;
    run["proof"] = r.proof;
    for (const auto& k : kpis)
      run[k.name] = k.get(r);
    runs.push_back(run);
  }
  j["runs"] = runs;
  return j.dump(1) + "\n";
}

namespace {

/// One shard's record, parsed and checked on its own.
struct parsed_shard {
  std::string file;
  shard_spec spec;
  nlohmann::ordered_json origin, runs;
};

parsed_shard parse_shard_record(const shard_record& rec) {
  const auto bad = [&](const std::string& what) {
    return make_input_error(rec.file, 0, "not a shard record of mhs bench sweep --shard (" + what + ")");
  };
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(rec.text);
  } catch (const nlohmann::json::exception& e) {
    throw bad(e.what());
  }
  try {
    if (!j.is_object() || !j.contains("format") || j.at("format") != shard_format)
      throw bad("no format " + std::string(shard_format));
    parsed_shard p{rec.file, {j.at("shard").at(0).get<std::size_t>(), j.at("shard").at(1).get<std::size_t>()},
                   j.at("origin"), j.at("runs")};
    if (p.spec.index < 1 || p.spec.index > p.spec.count || p.spec.count > 100000)
      throw bad("shard " + p.spec.text());
    const auto& o = p.origin;
    const std::size_t runs = o.at("cases").size() * o.at("planners").size();
    if (!p.runs.is_array() || o.at("case_digests").size() != o.at("cases").size() ||
        o.at("planner_settings").size() != o.at("planners").size() || !o.at("vehicle").is_string())
      throw bad("inconsistent origin");
    for (const auto& r : p.runs)
      if (r.at("run").get<std::size_t>() >= runs) throw bad("a run index past the table");
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw bad(e.what());
  }
}

/// What two origins differ in, for the error; empty when they agree.
std::string origin_difference(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b) {
  for (const char* key : {"cases", "case_digests", "planners", "planner_settings", "vehicle"})
    if (a.at(key) != b.at(key)) {
      if (std::string(key) == "case_digests") return "the case files' contents differ";
      if (std::string(key) == "planner_settings") return "the planners' options differ";
      return std::string("the ") + (std::string(key) == "vehicle" ? "vehicle differs" : std::string(key) + " differ");
    }
  return {};
}

plan_result result_of(const nlohmann::ordered_json& run) {
  plan_result r;
  r.status = run.at("status").get<std::string>();
  r.stopped_by = run.at("stopped_by").get<std::string>();
  r.proof = run.at("proof").get<std::string>();
  r.kpis.expanded_states = run.at("expanded_states").get<std::uint64_t>();
  r.kpis.iterations = run.at("iterations").get<std::uint64_t>();
  r.kpis.time_ms = run.at("time_ms").get<double>();
  r.kpis.path_length_m = run.at("path_length_m").get<double>();
  r.kpis.reverse_length_m = run.at("reverse_length_m").get<double>();
  r.kpis.direction_changes = run.at("direction_changes").get<int>();
  return r;
}

} // namespace

sweep_table merge_shards(const std::vector<shard_record>& records) {
  if (records.empty()) throw input_error("mhs bench merge: no shards given");
  std::vector<parsed_shard> shards;
  for (const auto& rec : records)
    shards.push_back(parse_shard_record(rec));
  const parsed_shard& first = shards.front();
  const std::size_t n = first.spec.count;
  std::vector<const parsed_shard*> by_index(n + 1, nullptr);
  for (const auto& s : shards) {
    if (s.spec.count != n)
      throw make_input_error(s.file, 0, "shard " + s.spec.text() + " is cut " + std::to_string(s.spec.count) +
                                            " ways, " + first.file + " " + std::to_string(n) + " ways");
    if (const std::string d = origin_difference(first.origin, s.origin); !d.empty())
      throw make_input_error(s.file, 0, "cut from another sweep than " + first.file + ": " + d);
    if (by_index[s.spec.index])
      throw make_input_error(s.file, 0, "shard " + s.spec.text() + " is given twice (also " +
                                            by_index[s.spec.index]->file + ")");
    by_index[s.spec.index] = &s;
  }
  std::string missing;
  for (std::size_t k = 1; k <= n; ++k)
    if (!by_index[k]) missing += (missing.empty() ? "" : ", ") + shard_spec{k, n}.text();
  if (!missing.empty()) throw input_error("mhs bench merge: shard " + missing + " missing");
  sweep_table t;
  try {
    t.cases = first.origin.at("cases").get<std::vector<std::string>>();
    t.planners = first.origin.at("planners").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw make_input_error(first.file, 0, std::string("bad origin (") + e.what() + ")");
  }
  t.results.resize(t.cases.size() * t.planners.size());
  std::vector<const parsed_shard*> owner(t.results.size(), nullptr);
  for (const auto& s : shards) {
    const auto held = shard_runs(t, s.spec);
    for (const auto& run : s.runs) {
      const std::size_t i = run.at("run").get<std::size_t>();
      if (!held[i] || owner[i])
        throw make_input_error(s.file, 0, "run " + std::to_string(i) + " does not belong to shard " + s.spec.text());
      owner[i] = &s;
      try {
        t.results[i] = result_of(run);
      } catch (const nlohmann::json::exception& e) {
        throw make_input_error(s.file, 0, std::string("bad run (") + e.what() + ")");
      }
    }
    for (std::size_t i = 0; i < held.size(); ++i)
      if (held[i] && !owner[i])
        throw make_input_error(s.file, 0, "run " + std::to_string(i) + " of shard " + s.spec.text() + " is missing");
  }
  return t;
}

} // namespace mhs::parking
