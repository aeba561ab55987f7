// mhs_ompl_peers CASE.csv...: SMHA* (bidirectional) against OMPL on the same cases and the same
// collision geometry (mhs's collision_checker decides every state OMPL asks about, at a 5 cm
// motion resolution, on the same Reeds-Shepp space with the car's turning radius):
//   - RRTConnect: time to its first solution, the median over 5 runs;
//   - RRTConnect with path simplification, 5 runs, and BIT* for 10 s: the shortest path found.
// SMHA* runs as often, at its defaults (reversing costs 1.5x, a change of direction 2 m) and with
// OMPL's objective (length alone); its time is the median too, both from scratch (the collision
// map built inside the plan) and on the case's prepared environment (RRTConnect's footing: its
// collision map is built before its clock starts). RRTConnect's first solution is timed before
// its simplification, so SMHA*'s first solution (prepared, at its defaults) is timed before its
// shortcutting too, beside the whole plan. Prints one CSV row per case, then the medians over the
// cases both solved. Built only with OMPL.
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <vector>

#include "mhs/common/input_error.hpp"
#include "mhs/parking/environment.hpp"
#include "mhs/parking/planner.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/vehicle.hpp"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace mhs::parking;

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

struct peer_result {
  double rrtc_first_ms = NAN, best_length = NAN, bitstar_length = NAN, rrtc_length = NAN;
  int rrtc_solved = 0;
};

peer_result run_ompl(const environment& env, double bitstar_s, int runs) {
  const scenario& s = env.lot();
  const vehicle& v = env.car();
  const occupancy_grid& grid = env.grid();
  const collision_checker& checker = env.checker();
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(v.min_turning_radius());
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, grid.origin().x),
      bounds.setHigh(0, grid.origin().x + grid.width() * grid.resolution());
  bounds.setLow(1, grid.origin().y),
      bounds.setHigh(1, grid.origin().y + grid.height() * grid.resolution());
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&](const ob::State* st) {
    const auto* se = st->as<ob::SE2StateSpace::StateType>();
    return checker.free({se->getX(), se->getY(), se->getYaw()});
  });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.05 / space->getMaximumExtent());
  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(s.start.x, s.start.y), start->setYaw(s.start.theta);
  goal->setXY(s.goal.x, s.goal.y), goal->setYaw(s.goal.theta);
  ss.setStartAndGoalStates(start, goal, 1e-3);
  ss.setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation()));

  peer_result out;
  std::vector<double> first_ms;
  double best = std::numeric_limits<double>::infinity(), rrtc_best = best;
  for (int run = 0; run < runs; ++run) {
    ss.clear();
    ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
    if (ss.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION) {
      first_ms.push_back(ss.getLastPlanComputationTime() * 1000);
      ss.simplifySolution();
      rrtc_best = std::min(rrtc_best, ss.getSolutionPath().length());
      ++out.rrtc_solved;
    }
  }
  out.rrtc_first_ms = median(first_ms);
  out.rrtc_length = std::isfinite(rrtc_best) ? rrtc_best : NAN;
  ss.clear();
  ss.setPlanner(std::make_shared<og::BITstar>(ss.getSpaceInformation()));
  if (ss.solve(bitstar_s) == ob::PlannerStatus::EXACT_SOLUTION)
    out.bitstar_length = ss.getSolutionPath().length();
  best = std::min(rrtc_best, std::isnan(out.bitstar_length) ? best : out.bitstar_length);
  out.best_length = std::isfinite(best) ? best : NAN;
  return out;
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: mhs_ompl_peers [--bitstar-seconds S] [--runs N] CASE.csv...\n";
    return 2;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);
  double bitstar_s = 10.0;
  int runs = 5;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--bitstar-seconds" && i + 1 < argc)
      bitstar_s = std::stod(argv[++i]);
    else if (a == "--runs" && i + 1 < argc)
      runs = std::stoi(argv[++i]);
    else
      files.push_back(a);
  }
  const vehicle v = tpcap_vehicle();
  std::printf("case,smha_ms,smha_ready_ms,smha_length_m,smha_len_obj_ms,smha_len_obj_ready_ms,"
              "smha_len_obj_m,smha_first_ready_ms,rrtc_first_ms,rrtc_solved,rrtc_simplified_m,"
              "bitstar_m,ompl_best_m,time_ratio,ready_time_ratio,length_ratio,"
              "len_obj_length_ratio\n");
  std::vector<double> smha_ms, ready_ms, first_ready_ms, len_obj_ms, len_obj_ready_ms, rrtc_ms,
      ratios, len_obj_ratios;
  // SMHA* `runs` times: the median time and the (deterministic) result.
  const auto smha = [&](const auto& plan_once) {
    std::vector<double> ms;
    plan_result r;
    for (int run = 0; run < runs; ++run) {
      r = plan_once();
      ms.push_back(r.kpis.time_ms);
    }
    r.kpis.time_ms = median(ms);
    return r;
  };
  try {
    for (const auto& f : files) {
      const scenario s = load_tpcap(f);
      const environment env(s, v);
      const mhs::pose2d start = s.to_file(s.start), goal = s.to_file(s.goal);
      plan_options o;
      o.direction = search_direction::both_ways;
      const plan_result r = smha([&] { return plan(s, v, o); });
      const plan_result rr = smha([&] { return plan(env, start, goal, o); });
      o.shortcut = false;
      const plan_result rf = smha([&] { return plan(env, start, goal, o); });
      o.shortcut = true;
      o.domain.reverse_factor = 1.0, o.domain.switch_penalty = 0.0;
      const plan_result l = smha([&] { return plan(s, v, o); });
      const plan_result lr = smha([&] { return plan(env, start, goal, o); });
      const peer_result p = run_ompl(env, bitstar_s, runs);
      const bool both = r.status == "solved" && l.status == "solved" && p.rrtc_solved > 0;
      const auto value = [](const plan_result& x, double y) {
        return x.status == "solved" ? y : NAN;
      };
      const double t_ratio = value(r, r.kpis.time_ms / p.rrtc_first_ms);
      const double rt_ratio = value(rr, rr.kpis.time_ms / p.rrtc_first_ms);
      const double l_ratio = value(r, r.kpis.path_length_m / p.best_length);
      const double lo_ratio = value(l, l.kpis.path_length_m / p.best_length);
      std::printf("%s,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%d,%.2f,%.2f,%.2f,%.3f,%.3f,%.3f,"
                  "%.3f\n",
                  std::filesystem::path(f).stem().c_str(), value(r, r.kpis.time_ms),
                  value(rr, rr.kpis.time_ms), value(r, r.kpis.path_length_m),
                  value(l, l.kpis.time_ms), value(lr, lr.kpis.time_ms),
                  value(l, l.kpis.path_length_m), value(rf, rf.kpis.time_ms), p.rrtc_first_ms,
                  p.rrtc_solved, p.rrtc_length, p.bitstar_length, p.best_length, t_ratio, rt_ratio,
                  l_ratio, lo_ratio);
      std::fflush(stdout);
      if (!both) continue;
      smha_ms.push_back(r.kpis.time_ms), len_obj_ms.push_back(l.kpis.time_ms);
      ready_ms.push_back(rr.kpis.time_ms), len_obj_ready_ms.push_back(lr.kpis.time_ms);
      first_ready_ms.push_back(rf.kpis.time_ms);
      rrtc_ms.push_back(p.rrtc_first_ms);
      ratios.push_back(l_ratio), len_obj_ratios.push_back(lo_ratio);
    }
  } catch (const mhs::input_error& e) {
    std::cerr << "mhs_ompl_peers: " << e.what() << "\n";
    return 2;
  }
  const auto worst = [](const std::vector<double>& x) {
    return x.empty() ? NAN : *std::max_element(x.begin(), x.end());
  };
  std::printf("# over the %zu cases both solved: median time SMHA* %.2f ms from scratch, %.2f ms "
              "on the prepared environment (length objective %.2f and %.2f ms), its first "
              "solution %.2f ms (prepared, before shortcutting), RRTConnect first solution %.2f "
              "ms; worst length ratio %.3f (length objective %.3f)\n",
              smha_ms.size(), median(smha_ms), median(ready_ms), median(len_obj_ms),
              median(len_obj_ready_ms), median(first_ready_ms), median(rrtc_ms), worst(ratios),
              worst(len_obj_ratios));
  return 0;
}
