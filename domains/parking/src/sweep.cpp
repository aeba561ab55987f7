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

#include "mhs/common/input_error.hpp"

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

std::vector<plan_result> run_sweep(const std::vector<scenario>& cases, const vehicle& v,
                                   const map_options& maps,
                                   const std::vector<sweep_planner>& planners, int jobs,
                                   const sweep_progress& progress) {
  const std::size_t total = cases.size() * planners.size();
  std::vector<plan_result> results(total);
  std::atomic<std::size_t> next{0};
  std::mutex report;
  std::size_t done = 0;
  const auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < total;) {
      const std::size_t c = i / planners.size(), p = i % planners.size();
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
  return planner.find("hybrid-astar") != std::string::npos;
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
      if (is_baseline(t.planners[p])) continue;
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


} // namespace mhs::parking
