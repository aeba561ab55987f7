// The parking domain against external truth: the TPCAP files and their quirks, the collision
// checker against the independent exact verifier (exact_verifier.hpp) on random poses and on the
// published reference trajectories (two of which are known to collide), and the planners on the
// TPCAP cases with every path verified.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "../expect_input_error.hpp"
#include "../telemetry_check.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/parking/collision.hpp"
#include "mhs/parking/hybrid_domain.hpp"
#include "mhs/parking/occupancy.hpp"
#include "mhs/parking/planner.hpp"
#include "mhs/parking/report.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/vehicle.hpp"
#include "plan_verifier.hpp"
#include "same_plan.hpp"
#include "tight_spaces.hpp"

namespace {

using namespace mhs::parking;
const std::string tpcap = std::string(MHS_DATA_DIR) + "/tpcap/";

std::string case_path(int i) {
  return tpcap + "Case" + std::to_string(i) + ".csv";
}

using verify::as_car;
using verify::obstacles_in_file_frame;

/// Raw TPCAP numbers, parsed here independently of the loader.
std::vector<double> raw_values(int i) {
  std::ifstream in(case_path(i));
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), tok;
  std::vector<double> v;
  std::stringstream ss(all);
  while (std::getline(ss, tok, ','))
    if (tok.find_first_not_of(" \r\n") != std::string::npos) v.push_back(std::stod(tok));
  return v;
}

TEST(Tpcap, LoadsAllTwentyCasesWithOriginAtStart) {
  for (int i = 1; i <= 20; ++i) {
    const auto s = load_tpcap(case_path(i));
    const auto v = raw_values(i);
    EXPECT_EQ(s.obstacles.size(), static_cast<std::size_t>(v[6])) << i;
    EXPECT_DOUBLE_EQ(s.origin.x, v[0]);
    EXPECT_DOUBLE_EQ(s.start.x, 0.0);
    EXPECT_NEAR(s.to_file(s.goal).x, v[3], 1e-6 * std::max(1.0, std::abs(v[3])));
    EXPECT_NEAR(s.to_file(s.goal).y, v[4], 1e-6 * std::max(1.0, std::abs(v[4])));
    EXPECT_LE(std::abs(s.start.theta), M_PI);
    EXPECT_LE(std::abs(s.goal.theta), M_PI);
    EXPECT_NEAR(std::remainder(s.goal.theta - v[5], 2 * M_PI), 0.0, 1e-12);
  }
}

TEST(Tpcap, FarCoordinatesKeepLocalPrecision) {
  const auto s = load_tpcap(case_path(14)); // near 4.5e9, -5.5e9
  EXPECT_GT(std::abs(s.origin.x), 1e9);
  EXPECT_LT(std::hypot(s.goal.x, s.goal.y), 100.0);
  for (const auto& p : s.obstacles)
    for (const auto& q : p)
      EXPECT_LT(std::hypot(q.x, q.y), 200.0);
}

TEST(Tpcap, RepeatedVerticesAreDropped) {
  const auto s = load_tpcap(case_path(19));
  for (const auto& p : s.obstacles)
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto& a = p[i];
      const auto& b = p[(i + 1) % p.size()];
      EXPECT_GT(std::hypot(a.x - b.x, a.y - b.y), 1e-9);
    }
}

TEST(Tpcap, BadFilesGiveOneLineErrors) {
  const auto expect = [](const std::string& text, const std::string& fragment) {
    expect_input_error([&] { parse_tpcap(text, "bad.csv"); }, {"bad.csv", fragment});
  };
  expect("", "empty file");
  expect("1,2,3,4,5,6", "at least 7 values");
  expect("1,2,3,4,5,6,1,3,0,0,1,0", "call for 14 values, the file has 12");
  expect("1,2,3,4,5,6,-1", "not a non-negative integer");
  expect("1,2,3,4,5,6,1.5,3,0,0,1,0,0,1", "not a non-negative integer");
  expect("1,2,3,4,5,6,1,2,0,0,1,0", "needs an integer >= 3");
  expect("1,2,nan,4,5,6,0", "not a finite number");
  expect("1,2,inf,4,5,6,0", "not a finite number");
  expect("1,2,3,4,5,1e300,0", "beyond 1e12");
  expect("1,2,3,4,5,6,1,3,0,0,0,0,0,0", "fewer than 3 distinct vertices");
  expect("\x01\x02garbage", "not a finite number");
  expect("1,2,3,4,5,6,100000000", "exceeds the values");
}

TEST(Vehicle, PresetsAndJson) {
  EXPECT_NEAR(tpcap_vehicle().min_turning_radius(), 3.006, 1e-3);
  const auto leon = leon_vehicle();
  EXPECT_NEAR(leon.length(), 4.551, 1e-9);
  // The outer front wheel (track = width) traces the 10.9 m turning circle.
  const double r = leon.min_turning_radius();
  EXPECT_NEAR(2 * std::hypot(r + leon.width / 2, leon.wheelbase), 10.9, 1e-9);
  EXPECT_THROW(load_vehicle("/nonexistent.json"), mhs::input_error);
  EXPECT_THROW(parse_vehicle_json("2234337E3268", "overflow.json"),
               mhs::input_error); // found by fuzzing
  EXPECT_THROW(parse_vehicle_json("{\"wheelbase\": 1e999}", "big.json"), mhs::input_error);
  EXPECT_THROW(parse_vehicle_json("[1, 2]", "array.json"), mhs::input_error);
  const auto v =
      parse_vehicle_json(R"({"wheelbase": 2.63, "front_overhang": 0.861, "rear_overhang": 1.06,
                                        "width": 1.816, "max_steer": 0.5974})",
                         "leon.json");
  EXPECT_NEAR(v.max_steer, leon_vehicle().max_steer, 1e-4);
}

/// One TPCAP case with the planner's collision checker and the verifier's polygons (both in the
/// local frame), and uniform random poses at least 3 m inside the planning region. Built in place:
/// the checker points at the scenario and grid members.
struct collision_fixture {
  scenario s;
  occupancy_grid grid;
  collision_checker checker;
  std::vector<std::vector<verify::xy>> obs;

  collision_fixture(int i, const vehicle& v)
      : s(load_tpcap(case_path(i))), grid(s, 0.1, 5.0, 10'000'000), checker(v, s, grid) {
    for (const auto& p : s.obstacles) {
      obs.emplace_back();
      for (const auto& q : p)
        obs.back().push_back({q.x, q.y});
    }
  }
  mhs::pose2d random_pose(std::mt19937& rng) const {
    std::uniform_real_distribution<double> ux(grid.origin().x + 3,
                                              grid.origin().x + grid.width() * 0.1 - 3);
    std::uniform_real_distribution<double> uy(grid.origin().y + 3,
                                              grid.origin().y + grid.height() * 0.1 - 3);
    std::uniform_real_distribution<double> ut(-M_PI, M_PI);
    return {ux(rng), uy(rng), ut(rng)};
  }
};

TEST(Collision, NeverCallsAnOverlappingPoseFree) {
  const vehicle v = tpcap_vehicle();
  const auto car = as_car(v);
  std::mt19937 rng(42);
  int free_poses = 0, hits = 0, checked = 0;
  for (int i : {1, 7, 13, 19, 20}) {
    const collision_fixture f(i, v);
    const auto& [s, grid, checker, obs] = f;
    for (int k = 0; k < 4000; ++k) {
      const mhs::pose2d p = f.random_pose(rng);
      const bool truth = verify::collides(car, obs, p.x, p.y, p.theta);
      const bool said_free = checker.free(p);
      ++checked;
      if (truth) {
        ++hits;
        ASSERT_FALSE(said_free) << "case " << i << " pose " << p.x << "," << p.y << "," << p.theta;
      }
      free_poses += said_free;
      // first_hit without inflation agrees with the verifier exactly (touching aside).
      EXPECT_EQ(checker.first_hit(p) >= 0, truth) << "case " << i;
    }
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(free_poses, 1000);
  EXPECT_EQ(checked, 20000);
}

// The shot at a state's expansion takes the cheapest word from what its heuristic solved at the
// state's generation (words_to_goal). Memory must never change an answer: with more states than
// the memory has slots (so many are overwritten), every shot is the word solved afresh, exactly,
// and words_to_goal's words are the shortest and the cheapest solved apart.
TEST(Domain, RememberedShotWordsAreTheWordsSolvedAfresh) {
  const vehicle v = tpcap_vehicle();
  const collision_fixture f(1, v);
  const hybrid_domain d(v, f.checker, f.s.start, f.s.goal, 0.1, {});
  std::mt19937 rng(7);
  std::vector<car_state> states;
  for (int k = 0; k < 6000; ++k) {
    const mhs::pose2d p = f.random_pose(rng);
    states.push_back({p.x, p.y, p.theta, static_cast<std::int8_t>(k % 3 - 1), 0, false, 0});
  }
  const auto same = [](const mhs::reeds_shepp_path& a, const mhs::reeds_shepp_path& b) {
    return a.type == b.type && a.lengths == b.lengths && a.radius == b.radius;
  };
  for (const car_state& c : states) {
    const auto [shortest, cheapest] = d.words_to_goal(c);
    ASSERT_TRUE(same(shortest, mhs::reeds_shepp_shortest(c.pose(), d.goal(), d.turning_radius())));
    ASSERT_TRUE(same(cheapest, d.cheapest_between(c.pose(), d.goal(), c.dir)));
  }
  int reversing = 0;
  for (auto c = states.rbegin(); c != states.rend(); ++c) {
    const auto shot = d.cheapest_shot(*c);
    ASSERT_TRUE(same(shot, d.cheapest_between(c->pose(), d.goal(), c->dir)));
    reversing += shot.word().find('-') != std::string::npos;
  }
  // The case's goal lies among the states' headings both ways: many shots reverse, many do not.
  EXPECT_GT(reversing, 1000);
  EXPECT_LT(reversing, 5000);
}

// free_room's promise: when the disks prove a pose free with room r, any pose whose disk centres
// move by less than r (here: a shift of r / 2 and a turn that moves the farthest centre by under
// r / 2) is free too, by the checker and, with the footprint grown by the 1 cm margin, by the
// independent verifier.
TEST(Collision, RoomProvesNearbyPosesFree) {
  const vehicle v = tpcap_vehicle();
  auto grown = as_car(v);
  grown.front_overhang += 0.01, grown.rear_overhang += 0.01, grown.width += 0.02;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), sign(-1, 1);
  int with_room = 0;
  for (int i : {1, 9, 13, 20}) {
    const collision_fixture f(i, v);
    for (int k = 0; k < 3000; ++k) {
      const mhs::pose2d p = f.random_pose(rng);
      const double room = f.checker.free_room(p, std::cos(p.theta), std::sin(p.theta));
      EXPECT_EQ(room >= 0, f.checker.free(p)) << "case " << i;
      if (room <= 0) continue;
      ++with_room;
      const double a = angle(rng);
      const mhs::pose2d q{p.x + 0.5 * room * std::cos(a), p.y + 0.5 * room * std::sin(a),
                          p.theta + sign(rng) * 0.499 * room / f.checker.farthest_disk()};
      EXPECT_TRUE(f.checker.free(q)) << "case " << i;
      EXPECT_FALSE(verify::collides(grown, f.obs, q.x, q.y, q.theta)) << "case " << i;
    }
  }
  EXPECT_GT(with_room, 2000);
}

// The distance transform against brute force: every cell's distance to the nearest occupied
// cell centre, by looking at every occupied cell. Stored distances are floats rounded down.
// Case 19's grid is large enough for its own huge-page mapping (mhs/search/page_buffer.hpp).
TEST(DistanceTransform, MatchesBruteForceOnEveryCell) {
  int compared = 0;
  for (const auto& [i, resolution] : {std::pair{1, 0.4}, {7, 0.4}, {14, 0.4}, {19, 0.2}}) {
    const scenario s = load_tpcap(case_path(i));
    const occupancy_grid grid(s, resolution, 5.0, 10'000'000);
    const int w = grid.width(), h = grid.height();
    if (i == 19) {
      ASSERT_GE(sizeof(float) * w * h, mhs::huge_page_from);
    }
    std::vector<std::pair<int, int>> occupied;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (grid.occupied()[static_cast<std::size_t>(y) * w + x]) occupied.emplace_back(x, y);
    ASSERT_GT(occupied.size(), 100u) << "case " << i;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        long best = std::numeric_limits<long>::max();
        for (const auto& [ox, oy] : occupied)
          best = std::min(best, static_cast<long>(ox - x) * (ox - x) +
                                    static_cast<long>(oy - y) * (oy - y));
        const double truth = std::sqrt(static_cast<double>(best)) * grid.resolution();
        const double d = grid.distance(x, y);
        ASSERT_LE(d, truth) << "case " << i << " cell " << x << "," << y;
        ASSERT_GE(d, truth * (1 - 3e-7)) << "case " << i << " cell " << x << "," << y;
        ++compared;
      }
  }
  EXPECT_GT(compared, 10'000);
}

TEST(DistanceTransform, NoObstacleIsFarEverywhere) {
  scenario s;
  s.name = "empty";
  s.goal = {12, 3, 0};
  const occupancy_grid grid(s, 0.1, 5.0, 10'000'000);
  const double across = std::hypot(grid.width(), grid.height()) * grid.resolution();
  for (int y = 0; y < grid.height(); y += 7)
    for (int x = 0; x < grid.width(); x += 7)
      ASSERT_GE(grid.distance(x, y), across * (1 - 1e-6));
}

// Poses that barely touch an obstacle are where a distance-map bound that is off by a fraction of
// a cell shows: bisect between a colliding and a free pose down to the contact, and check the
// colliding side of it.
TEST(Collision, PosesAtTheContactAreNeverFree) {
  const vehicle v = tpcap_vehicle();
  const auto car = as_car(v);
  std::mt19937 rng(7);
  int contacts = 0;
  std::uniform_real_distribution<double> near(-1.0, 1.0);
  for (int i : {1, 7, 13, 20}) {
    const collision_fixture f(i, v);
    const auto hits = [&](const mhs::pose2d& p) {
      return verify::collides(car, f.obs, p.x, p.y, p.theta);
    };
    for (int k = 0; k < 6000; ++k) {
      const mhs::pose2d in = f.random_pose(rng);
      const mhs::pose2d out{in.x + near(rng), in.y + near(rng), in.theta + 0.3 * near(rng)};
      if (!hits(in) || hits(out)) continue;
      double a = 0, b = 1; // a collides, b is free
      const auto at = [&](double t) {
        return mhs::pose2d{in.x + t * (out.x - in.x), in.y + t * (out.y - in.y),
                           in.theta + t * (out.theta - in.theta)};
      };
      while (b - a > 1e-5)
        (hits(at((a + b) / 2)) ? a : b) = (a + b) / 2;
      ASSERT_FALSE(f.checker.free(at(a)))
          << "case " << i << " pose " << at(a).x << "," << at(a).y << "," << at(a).theta;
      ++contacts;
    }
  }
  EXPECT_GT(contacts, 500);
}

std::vector<verify::sample> reference_solution(int i) {
  std::ifstream in(tpcap + "reference_solutions/Solution_Case" + std::to_string(i) + ".csv");
  std::string line;
  std::getline(in, line);
  std::vector<verify::sample> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    double idx, x, y, th, vel;
    ss >> idx >> x >> y >> th >> vel;
    out.push_back({x, y, th, vel >= 0 ? 1 : -1});
  }
  return out;
}

TEST(Collision, ReferenceTrajectoriesKnownToCollideAreCaught) {
  const vehicle v = tpcap_vehicle();
  for (int i : {1, 2, 3, 4, 5, 6, 9}) {
    const auto s = load_tpcap(case_path(i));
    const auto obs = obstacles_in_file_frame(s);
    // Case 9's trajectory leaves the default region (bounding box + 5 m): use a wider one.
    const occupancy_grid grid(s, 0.1, 10.0, 10'000'000);
    const collision_checker checker(v, s, grid, 0, 0.0);
    int verifier_hits = 0, checker_hits = 0;
    for (const auto& p : reference_solution(i)) {
      verifier_hits += verify::collides(as_car(v), obs, p.x, p.y, p.theta);
      checker_hits += !checker.free({p.x - s.origin.x, p.y - s.origin.y, p.theta});
    }
    if (i == 4 || i == 5) {
      EXPECT_GT(verifier_hits, 20) << "case " << i << " is documented to collide";
      EXPECT_GE(checker_hits, verifier_hits) << "case " << i;
    } else {
      EXPECT_EQ(verifier_hits, 0) << "case " << i << " is documented collision-free";
      EXPECT_EQ(checker_hits, 0) << "case " << i;
    }
  }
}

// Plans that the planner returned before it certified motions between checked poses: every
// sample and midpoint is free, yet one step clips an obstacle (tests/data/plans/SOURCE.md).
TEST(Verifier, CatchesAStepThatCollidesOnlyBetweenSamples) {
  const vehicle v = tpcap_vehicle();
  for (const auto& [i, step] : {std::pair{4, 24}, std::pair{7, 60}}) {
    const auto s = load_tpcap(case_path(i));
    std::ifstream in(std::string(MHS_DATA_DIR) + "/plans/case" + std::to_string(i) +
                     "_clips_between_samples.txt");
    std::string hash, name;
    double length = 0, reverse = 0;
    int changes = 0;
    in >> hash >> name >> length >> name >> reverse >> name >> changes;
    std::vector<verify::sample> path;
    for (verify::sample p; in >> p.x >> p.y >> p.theta >> p.dir;)
      path.push_back(p);
    ASSERT_GT(path.size(), 100u) << "case " << i;
    const auto start = s.to_file(s.start), goal = s.to_file(s.goal);
    const auto check = [&](double dense) {
      return verify::check_path(as_car(v), obstacles_in_file_frame(s), path,
                                {start.x, start.y, start.theta, 0}, {goal.x, goal.y, goal.theta, 0},
                                0.1, length, reverse, changes, dense);
    };
    const auto errors = check(0.002);
    ASSERT_EQ(errors.size(), 1u) << "case " << i;
    EXPECT_EQ(errors[0], "step " + std::to_string(step) + " collides between its samples");
    // Checked at its samples alone, the plan passes.
    EXPECT_TRUE(check(1e9).empty()) << "case " << i;
  }
}

// Telemetry: the samples add up to the KPIs' expansions per queue, time and counts never fall,
// every state on a leg's path but its last was expanded by a queue, and recording changes
// nothing of the plan.
TEST(Telemetry, SamplesAddUpAndEveryPathStateHasItsQueue) {
  const vehicle v = tpcap_vehicle();
  for (int i : {1, 7}) {
    const auto s = load_tpcap(case_path(i));
    for (const auto kind : {planner_kind::smha, planner_kind::imha, planner_kind::hybrid_astar})
      for (const bool both_ways : {false, true}) {
        plan_options o;
        o.planner = kind;
        o.direction = both_ways ? search_direction::both_ways : search_direction::one_way;
        const auto plain = plan(s, v, o);
        o.record_telemetry = true;
        const auto r = plan(s, v, o);
        const std::string what = "case " + std::to_string(i) + " " + to_string(kind) +
                                 (both_ways ? " bidirectional" : "");
        ASSERT_EQ(r.status, "solved") << what;
        EXPECT_EQ(r.kpis.expanded_states, plain.kpis.expanded_states) << what;
        EXPECT_EQ(r.kpis.path_length_m, plain.kpis.path_length_m) << what;
        expect_consistent_telemetry(r.telemetry, r.kpis.expansions_per_queue, what);
        EXPECT_TRUE(plain.telemetry.queues.empty() && plain.telemetry.path_queues.empty());
      }
  }
}

struct planner_case {
  planner_kind kind;
  bool bidirectional;
};

class TpcapPlanning : public ::testing::TestWithParam<planner_case> {};

TEST_P(TpcapPlanning, EveryPathPassesTheExactVerifier) {
  const vehicle v = tpcap_vehicle();
  int solved = 0;
  for (int i = 1; i <= 20; ++i) {
    const auto s = load_tpcap(case_path(i));
    plan_options o;
    o.planner = GetParam().kind;
    o.direction = GetParam().bidirectional ? search_direction::both_ways : search_direction::one_way;
    const auto r = plan(s, v, o);
    ASSERT_EQ(r.status, "solved") << "case " << i;
    const auto errors = verify::check_plan(s, v, r);
    EXPECT_TRUE(errors.empty()) << "case " << i << ": " << errors.size()
                                << " errors, first: " << errors.front();
    EXPECT_GT(r.kpis.expanded_states, 0u);
    ++solved;
  }
  EXPECT_EQ(solved, 20);
}

INSTANTIATE_TEST_SUITE_P(Planners, TpcapPlanning,
                         ::testing::Values(planner_case{planner_kind::smha, false},
                                           planner_case{planner_kind::smha, true},
                                           planner_case{planner_kind::hybrid_astar, false},
                                           planner_case{planner_kind::imha, false},
                                           planner_case{planner_kind::imha, true},
                                           planner_case{planner_kind::hybrid_astar, true}),
                         [](const ::testing::TestParamInfo<planner_case>& info) {
                           std::string n = to_string(info.param.kind) +
                                           (info.param.bidirectional ? "_bidirectional" : "");
                           for (char& c : n)
                             c = c == '-' ? '_' : c;
                           return n;
                         });

TEST(Planning, WalledOffGoalIsNoSolutionAtOnce) {
  // Case 11 (start and goal 30 m apart) with the goal boxed in by four walls 0.5 m clear of its
  // footprint.
  auto s = load_tpcap(case_path(11));
  const vehicle v = tpcap_vehicle();
  const auto fp = footprint(v, s.goal, 0.5);
  const auto fp_out = footprint(v, s.goal, 0.8);
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t j = (i + 1) % 4;
    s.obstacles.push_back({{fp[i].x, fp[i].y},
                           {fp[j].x, fp[j].y},
                           {fp_out[j].x, fp_out[j].y},
                           {fp_out[i].x, fp_out[i].y}});
  }
  plan_options o;
  o.time_limit_s = 10;
  const auto r = plan(s, v, o);
  EXPECT_EQ(r.status, "no_solution") << r.error;
  EXPECT_EQ(r.kpis.expanded_states, 0u); // decided by the 2D reachability table alone
  EXPECT_EQ(r.proof, "2d_table");
}

// Turning round in a box 2.3 m wide: impossible for a 4.69 m car (half way round it would need
// its length across the box). The 2D table cannot tell, as the goal is in the same room. The
// coarse lattice runs dry within a few expansions, and the footprint reachability proof then
// says no before the finer lattices search (they took about 4,800 expansions to run dry).
TEST(Planning, TurningRoundInABoxNarrowerThanTheCarIsNoSolution) {
  const vehicle v = tpcap_vehicle();
  // Facing the other way, 2 cm clear of the box's end.
  const scenario s =
      tight::boxed_car(0.18, {v.length() - 2 * v.rear_overhang - 0.02, 0, std::numbers::pi});
  for (const bool bidirectional : {false, true}) {
    plan_options o;
    o.direction = bidirectional ? search_direction::both_ways : search_direction::one_way;
    const auto r = plan(s, v, o);
    EXPECT_EQ(r.status, "no_solution") << r.error;
    EXPECT_EQ(r.proof, "footprint");
    EXPECT_LT(r.kpis.expanded_states, 1'000u);
  }
}

/// Plans s by SMHA* and Hybrid A*, one- and bidirectionally: each must say no_solution, proven by
/// the footprint reachability proof, within max_expansions.
void expect_no_solution_within(const scenario& s, std::uint64_t max_expansions) {
  for (const auto planner : {planner_kind::smha, planner_kind::hybrid_astar}) {
    for (const bool bidirectional : {false, true}) {
      plan_options o;
      o.planner = planner;
      o.direction = bidirectional ? search_direction::both_ways : search_direction::one_way;
      const auto r = plan(s, tpcap_vehicle(), o);
      EXPECT_EQ(r.status, "no_solution") << r.error;
      EXPECT_EQ(r.proof, "footprint");
      EXPECT_TRUE(r.stopped_by.empty()) << r.stopped_by;
      EXPECT_LT(r.kpis.expanded_states, max_expansions);
    }
  }
}

// A corridor 2.4 m wide with a right-angled corner: the car fits along it (the 2D table sees a
// way) but cannot turn the corner, however it steers. Each lattice would run dry only after
// hundreds of thousands of expansions (the corridor is all tight spots for the fine one); the
// footprint reachability proof, asked when the coarse lattice runs dry, says no at once. (Before
// it, the plan stopped at the finer lattices' shares after 400,000 expansions.)
TEST(Planning, ACorridorCornerTooTightToTurnIsNoSolutionAtOnce) {
  const vehicle v = tpcap_vehicle();
  const scenario s = tight::corridor_corner(2.4);
  expect_no_solution_within(s, 5'000);
  // 4 m wide, the corner is turned without a manoeuvre, and the exact verifier passes the path.
  const scenario wide = tight::corridor_corner(4.0);
  const auto r = plan(wide, v, {});
  ASSERT_EQ(r.status, "solved");
  const auto errors = verify::check_plan(wide, v, r);
  EXPECT_TRUE(errors.empty()) << errors.front();
}

// TPCAP Case 11's goal walled into a room whose door (1.5 m) is narrower than the car (1.94 m).
// The 2D table sees a way through the door, and the coarse lattice would search the open lot
// for longer than the time limit before it ran dry. A search that has made
// reachability_after_expansions expansions asks the proof, whose search from the goal runs out
// of cells in the room: no_solution, a few hundred milliseconds in.
TEST(Planning, AGoalBehindADoorNarrowerThanTheCarIsNoSolutionSoon) {
  const scenario s = tight::room_round_goal(load_tpcap(case_path(11)), 1.5);
  expect_no_solution_within(s, 2 * plan_options{}.reachability_after_expansions);
}

// The same box, the goal 5 cm to the left: the fine lattice wiggles there, and the exact
// verifier passes the path.
TEST(Planning, SidewaysShiftInATightBoxIsSolvedAndVerified) {
  const vehicle v = tpcap_vehicle();
  const scenario s = tight::boxed_car(0.18, {0, 0.05, 0});
  for (const bool bidirectional : {false, true}) {
    plan_options o;
    o.direction = bidirectional ? search_direction::both_ways : search_direction::one_way;
    const auto r = plan(s, v, o);
    ASSERT_EQ(r.status, "solved");
    EXPECT_GE(r.kpis.direction_changes, 2);
    const auto errors = verify::check_plan(s, v, r);
    EXPECT_TRUE(errors.empty()) << errors.front();
  }
}

// TPCAP Case 7's slot with the parked cars moved by a few centimetres: a pocket that the tight
// lattice (4 cm, 0.5 degrees) runs dry in, so only the fine one (2 cm, 0.1 degrees) after it
// gets out. Both ways and one way, the plan must climb the whole ladder and pass the verifier.
TEST(Planning, APocketThatOnlyTheFinestLatticeLeavesIsSolvedAndVerified) {
  const vehicle v = tpcap_vehicle();
  const scenario s =
      tight::moved_obstacles(load_tpcap(case_path(7)), {{0.0704, 0.0386}, {-0.0036, -0.0286}, {-0.1199, 0.0195}});
  for (const bool bidirectional : {false, true}) {
    plan_options o;
    o.direction = bidirectional ? search_direction::both_ways : search_direction::one_way;
    const auto r = plan(s, v, o);
    ASSERT_EQ(r.status, "solved") << "bidirectional " << bidirectional;
    EXPECT_GE(r.kpis.direction_changes, 2);
    const auto errors = verify::check_plan(s, v, r);
    EXPECT_TRUE(errors.empty()) << errors.front();
  }
}

// A Case 7 variant whose slot is 4.996 m long: the backward leg runs dry on every lattice. Both
// ways, the plan then ends as one way does, at once: the forward finish from the coarse lattice
// cannot enter the pocket and searched the whole lot until the time limit (380,000 expansions
// in 3 s). Whether a steered way out exists is not known, so there is no proof.
TEST(Planning, APocketThatNoLatticeLeavesEndsBothWaysAsOneWay) {
  const vehicle v = tpcap_vehicle();
  const scenario s =
      tight::moved_obstacles(load_tpcap(case_path(7)), {{0.0789, -0.0406}, {-0.1145, 0.0541}, {0.0068, -0.0424}});
  for (const bool bidirectional : {false, true}) {
    plan_options o;
    o.direction = bidirectional ? search_direction::both_ways : search_direction::one_way;
    const auto r = plan(s, v, o);
    EXPECT_EQ(r.status, "no_solution") << "bidirectional " << bidirectional;
    EXPECT_EQ(r.proof, "") << "bidirectional " << bidirectional;
    EXPECT_LT(r.kpis.expanded_states, 50'000u) << "bidirectional " << bidirectional;
  }
}

// TPCAP Case 9 with the start moved by a few centimetres and a fraction of a degree: the forward
// leg stops elsewhere near the goal, and from some of those poses the backward leg needed
// 24,000-33,000 expansions to join the forward end (the nominal case: 1,806). Aimed at the start
// as well, it joins in under 10,000, and the plan passes the verifier.
TEST(Planning, TheBackwardLegJoinsSoonWhereverTheForwardLegStops) {
  const vehicle v = tpcap_vehicle();
  const scenario nominal = load_tpcap(case_path(9));
  const double moves[][3] = {{0.0367, -0.0494, 0.006}, {0.0203, -0.0048, 0.450},
                             {-0.0343, -0.0262, -0.778}, {0.0006, 0.0424, 0.181}};
  for (const auto& m : moves) {
    scenario s = nominal;
    s.start = {s.start.x + m[0], s.start.y + m[1], s.start.theta + m[2] * std::numbers::pi / 180};
    plan_options o;
    o.direction = search_direction::both_ways;
    const auto r = plan(s, v, o);
    const std::string what = "start moved by " + std::to_string(m[0]) + ", " + std::to_string(m[1]);
    ASSERT_EQ(r.status, "solved") << what;
    EXPECT_LT(r.kpis.expanded_states, 10'000u) << what;
    const auto errors = verify::check_plan(s, v, r);
    EXPECT_TRUE(errors.empty()) << what << ": " << errors.front();
  }
}

TEST(Planning, StartInCollisionIsInvalidInput) {
  auto s = load_tpcap(case_path(1));
  s.obstacles.push_back({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  const auto r = plan(s, tpcap_vehicle(), {});
  EXPECT_EQ(r.status, "invalid_input");
  EXPECT_NE(r.error.find("start pose collides with obstacle " + std::to_string(s.obstacles.size())),
            std::string::npos)
      << r.error;
}

} // namespace

namespace {

TEST(Limits, HundredThousandObstaclesFinishWithinTheLimit) {
  auto s = load_tpcap(case_path(1));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-150, 150);
  while (s.obstacles.size() < 100'000) {
    const double x = u(rng), y = u(rng);
    if (std::hypot(x - s.start.x, y - s.start.y) < 10 ||
        std::hypot(x - s.goal.x, y - s.goal.y) < 10)
      continue;
    s.obstacles.push_back({{x, y}, {x + 0.2, y}, {x + 0.2, y + 0.2}, {x, y + 0.2}});
  }
  plan_options o;
  o.time_limit_s = 10;
  const auto r = plan(s, tpcap_vehicle(), o);
  EXPECT_TRUE(r.status == "solved" || r.status == "stopped") << r.status;
  EXPECT_LT(r.kpis.time_ms, 11'000.0);
}

TEST(Limits, TenKilometreLotIsACleanError) {
  auto s = load_tpcap(case_path(1));
  s.obstacles.push_back({{5000, 5000}, {5001, 5000}, {5001, 5001}});
  try {
    (void)plan(s, tpcap_vehicle(), {});
    ADD_FAILURE() << "no error";
  } catch (const mhs::input_error& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos) << e.what();
  }
}

TEST(Determinism, SamePlanTwice) {
  const auto s = load_tpcap(case_path(3));
  for (const bool bidirectional : {false, true}) {
    plan_options o;
    o.direction = bidirectional ? search_direction::both_ways : search_direction::one_way;
    expect_same_plan(plan(s, tpcap_vehicle(), o), plan(s, tpcap_vehicle(), o),
                     bidirectional ? "bidirectional" : "unidirectional");
  }
}

} // namespace

// The picture reads at a glance: its title fits the picture and rounds to a tenth, and a legend
// names the start, the goal, both directions of travel and each queue's expanded states.
TEST(Picture, TitleFitsAndRoundsAndTheLegendNamesWhatIsDrawn) {
  const vehicle v = tpcap_vehicle();
  const auto s = load_tpcap(case_path(1));
  plan_options o;
  o.record_expansions = true;
  const auto r = plan(s, v, o);
  ASSERT_EQ(r.status, "solved");
  const std::string svg = plan_svg(r, s, v, true);
  const auto title_at = svg.find("<text");
  const std::string title = svg.substr(svg.find('>', title_at) + 1,
                                       svg.find("</text>", title_at) - svg.find('>', title_at) - 1);
  EXPECT_NE(title.find("solved"), std::string::npos) << title;
  // No number in it carries more than one decimal.
  const auto digit = [&](std::size_t i) {
    return i < title.size() && std::isdigit(static_cast<unsigned char>(title[i]));
  };
  for (std::size_t i = title.find('.'); i != std::string::npos; i = title.find('.', i + 1)) {
    EXPECT_FALSE(digit(i + 1) && digit(i + 2)) << title;
  }
  const double width = std::stod(svg.substr(svg.find("width=\"") + 7));
  EXPECT_LE(6.5 * static_cast<double>(title.size()), width) << title;
  for (const char* label : {">start<", ">goal<", ">forward<", ">reverse<", ">obstacle<",
                            ">expanded by the anchor<", ">expanded by queue 2<", " m</text>"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
}
