// Plans a planar arm to put its end effector in the goal cell. The anchor is the larger of two
// bounds that hold because every step moves the end effector by exactly one cell at cost 1:
// the distance from the end effector to the goal cell's square, and the king-move distance (8
// neighbours, each 1) from its cell to the goal cell over free cells. The end effector's cell is
// always free (it lies on a link that touches no blocked cell) and one step moves it to a
// neighbouring cell at most, so both are consistent and so is their max. SMHA* and IMHA* add
// SBPL's heuristic, the 2D Dijkstra distance with diagonal steps of sqrt 2, the king-move
// distance, the joint steps to the nearest goal configuration (goal_configurations.hpp), twice,
// and the body routes to the goal configurations (body_routes.hpp), as inadmissible queues; the
// three that aim at goal configurations follow the reach slack (reach_slack.hpp) when none is
// found.
// Every planner shoots at those configurations (arm_domain::aim_at): a shot is an edge that
// costs the steps of its walk, as the walk's single steps do, so distances, the anchor's
// consistency and every bound are unchanged.
// SMHA* and IMHA* without anytime race the setting asked for against a partner, the other queue
// schedule at w1 = w2 = min(2, sqrt(w1 w2)), on a second thread (race.hpp): the one that
// finishes in fewer expansions gives the plan, so plans stay the same from run to run.
// Under a time limit the race has half of it. When it stops by that, trees from both ends
// (connect_trees.hpp) look for any path in the rest of the time: such a path is collision-free
// and ends in the goal cell, as the search's are, but carries no bound (the JSON's bound is
// null), and finding none proves nothing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mhs/arm/arm_domain.hpp"
#include "mhs/arm/robarm.hpp"
#include "mhs/robot/plan_outcome.hpp"
#include "mhs/search/planner_choice.hpp"
#include "mhs/search/queue_schedule.hpp"
#include "mhs/search/result.hpp"

namespace mhs::arm {

enum class planner_kind { astar, wastar, smha, imha };

/// The weights `mhs arm` and mhs.arm.plan use unless told otherwise (bound w1 * w2 = 7.5). The
/// anchor, the end effector's distance, is a small share of an arm's joint steps, so at w1 = 2
/// the queues' keys are mostly g and the search runs nearly breadth first; at w1 = 5 they follow
/// their heuristics. On 80 arms generated after the choice, SMHA* at 5 and 1.5 solved the same
/// 79 as at 2 and 2, in 0.74 s summed against 12.6 s, at +0.6% summed cost (docs/robots.md).
inline constexpr double default_w1 = 5.0, default_w2 = 1.5;

struct plan_request {
  planner_kind planner = planner_kind::smha;
  double w1 = 1.0, w2 = 1.0;
  stop_condition stop{};
  /// As lattice::plan_request's: ARA* for wastar, anytime SMHA* for smha.
  bool anytime = false;
  queue_schedule schedule = queue_schedule::round_robin;
  bool record_telemetry = false; ///< record what each queue did (plan_outcome::telemetry)
};

/// The search that SMHA* or IMHA* raced beside the one asked for, and whether it won.
struct race_report {
  double w1 = 2, w2 = 2;
  queue_schedule schedule = queue_schedule::dts;
  bool partner_won = false;
};

/// The share of a time limit that SMHA* and IMHA* without anytime race in before the trees
/// from both ends take over.
inline constexpr double search_share = 0.5;

/// What the trees from both ends did, when they took over from the search.
struct trees_report {
  std::uint64_t samples = 0; ///< random states drawn
  std::size_t nodes = 0;     ///< states in both trees
  bool found = false;        ///< they gave the plan's path
};

/// cost counts joint steps.
struct plan_result : robot::plan_outcome {
  std::vector<std::vector<double>> path; ///< joint angles (radians), start first
  std::optional<race_report> race;       ///< SMHA* and IMHA* without anytime
  std::optional<trees_report> trees;     ///< when the race ran out of its share of the time
};

plan_result plan(const arm_environment& env, const plan_request& req);

/// The request for a choice by name (the command line's and the Python package's): arastar is
/// wastar made anytime. The arm has no bidirectional planner: callers refuse it first.
plan_request request_for(const planner_options& o);

} // namespace mhs::arm
