// Sliding tiles: Korf's 100 against their published optimal lengths, the MHA* bound, replayed
// move strings, heuristics checked against exact 8-puzzle distances from a breadth-first search
// written here, parity, and loader errors.
#include <gtest/gtest.h>

#include <queue>
#include <unordered_map>

#include "../expect_input_error.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/puzzle/instances.hpp"
#include "mhs/puzzle/puzzle_heuristics.hpp"
#include "mhs/puzzle/sliding_puzzle.hpp"
#include "mhs/search/astar.hpp"
#include "mhs/search/bidirectional.hpp"
#include "mhs/search/mha_star.hpp"

namespace {

using namespace mhs::puzzle;
using state15 = puzzle_state<4>;

const std::vector<puzzle_instance>& korf() {
  static const auto k = load_instances(std::string(MHS_DATA_DIR) + "/korf100/korf100.txt");
  return k;
}

TEST(Korf, LoaderReadsAllHundred) {
  ASSERT_EQ(korf().size(), 100u);
  EXPECT_EQ(korf()[0].id, 1);
  EXPECT_EQ(korf()[0].optimal, 57);
  EXPECT_EQ(korf()[99].id, 100);
  for (const auto& k : korf())
    EXPECT_TRUE(solvable(state15::from(k.tiles))) << k.id;
}

TEST(Korf, AStarManhattanFindsPublishedOptimum) {
  const sliding_puzzle<4> p;
  const auto goal = state15::goal();
  int checked = 0;
  for (const auto& k : korf()) {
    if (k.ida_nodes >= 2'000'000) continue;
    const auto start = state15::from(k.tiles);
    const auto r = mhs::astar(
        p, start, [&](const state15& s) { return s == goal; }, manhattan{});
    ASSERT_TRUE(r.solved()) << k.id;
    EXPECT_EQ(r.cost, k.optimal) << "instance " << k.id;
    auto s = start;
    ASSERT_TRUE(replay(s, moves_of<4>(r.path)));
    EXPECT_EQ(s, goal);
    ++checked;
  }
  EXPECT_EQ(checked, 12);
}

void check_mha_all_hundred(bool shared) {
  const sliding_puzzle<4> p;
  const auto goal = state15::goal();
  const auto is_goal = [&](const state15& s) { return s == goal; };
  const auto inad = std::tuple{linear_conflict{}, manhattan_plus_misplaced{}};
  for (const auto& k : korf()) {
    const auto start = state15::from(k.tiles);
    const auto r = shared
                       ? mhs::smha_star(p, start, is_goal, manhattan{}, inad, {.w1 = 2, .w2 = 2})
                       : mhs::imha_star(p, start, is_goal, manhattan{}, inad, {.w1 = 2, .w2 = 2});
    ASSERT_TRUE(r.solved()) << k.id;
    EXPECT_GE(r.cost, k.optimal) << k.id;
    EXPECT_LE(r.cost, 4 * k.optimal) << k.id;
    const std::string moves = moves_of<4>(r.path);
    EXPECT_EQ(static_cast<int>(moves.size()), r.cost);
    auto s = start;
    ASSERT_TRUE(replay(s, moves)) << k.id;
    EXPECT_EQ(s, goal) << k.id;
  }
}
TEST(Korf, SmhaSolvesAllHundredWithinBound) {
  check_mha_all_hundred(true);
}
TEST(Korf, ImhaSolvesAllHundredWithinBound) {
  check_mha_all_hundred(false);
}

/// Exact distances to the goal for every solvable 8-puzzle board (181440), by BFS.
std::unordered_map<puzzle_state<3>, int, puzzle_state_hash<3>> exact_8puzzle() {
  std::unordered_map<puzzle_state<3>, int, puzzle_state_hash<3>> d;
  std::queue<puzzle_state<3>> q;
  const sliding_puzzle<3> p;
  d[puzzle_state<3>::goal()] = 0;
  q.push(puzzle_state<3>::goal());
  while (!q.empty()) {
    const auto s = q.front();
    q.pop();
    p.successors(s, [&](const puzzle_state<3>& t, int) {
      if (d.emplace(t, d[s] + 1).second) q.push(t);
    });
  }
  return d;
}

TEST(EightPuzzle, HeuristicsAdmissibleConsistentAndAStarExact) {
  const auto exact = exact_8puzzle();
  ASSERT_EQ(exact.size(), 181440u);
  const sliding_puzzle<3> p;
  std::size_t n = 0;
  for (const auto& [s, d] : exact) {
    const int md = manhattan{}(s), lc = linear_conflict{}(s), mt = misplaced_tiles{}(s);
    ASSERT_LE(md, d);
    ASSERT_LE(lc, d);
    ASSERT_LE(mt, d);
    ASSERT_GE(lc, md);
    p.successors(s, [&](const puzzle_state<3>& t, int) {
      ASSERT_LE(std::abs(manhattan{}(s)-manhattan{}(t)), 1);
      ASSERT_LE(std::abs(linear_conflict{}(s)-linear_conflict{}(t)), 1);
    });
    if (++n % 997 == 0) {
      const auto goal = puzzle_state<3>::goal();
      const auto r = mhs::astar(
          p, s, [&](const puzzle_state<3>& x) { return x == goal; }, linear_conflict{});
      ASSERT_TRUE(r.solved());
      EXPECT_EQ(r.cost, d);
      const auto b = mhs::bidirectional_search(
          p, p, s, goal, manhattan{},
          [&s](const puzzle_state<3>& x) {
            int h = 0; // Manhattan distance toward the start board
            for (int i = 0; i < 9; ++i) {
              if (x.tiles[i] == 0) continue;
              int j = 0;
              while (s.tiles[j] != x.tiles[i])
                ++j;
              h += std::abs(i / 3 - j / 3) + std::abs(i % 3 - j % 3);
            }
            return h;
          },
          mhs::same_key_connector<sliding_puzzle<3>>{&p});
      ASSERT_TRUE(b.solved());
      EXPECT_EQ(b.cost, d);
    }
  }
}

TEST(EightPuzzle, UnsolvableParityIsDetected) {
  auto s = puzzle_state<3>::from({0, 2, 1, 3, 4, 5, 6, 7, 8}); // one swap away from the goal
  EXPECT_FALSE(solvable(s));
  EXPECT_TRUE(solvable(puzzle_state<3>::from({1, 0, 2, 3, 4, 5, 6, 7, 8})));
  EXPECT_TRUE(solvable(puzzle_state<5>::goal()));
}

TEST(Instances, BadLinesGiveOneLineErrors) {
  const auto expect = [](const std::string& text, const std::string& fragment) {
    expect_input_error([&] { parse_instances(text, "bad.txt"); }, {fragment});
  };
  expect("1 2 3\n0 1 2 3 4 5 6 7\n", "expected 9, 16 or 25 tiles, found 8");
  expect("0 1 2 3 4 5 6 7 7\n", "duplicate tile 7");
  expect("0 1 2 3 4 5 6 7 9\n", "tile 9 out of range");
  expect("0 1 2 3 4 5 6 x 8\n", "'x' is not a non-negative integer");
  expect("", "no puzzle instances");
  expect("1 50 100\n", "instance header without a tile line");
  const auto ok = parse_instances("1 0 2 3 4 5 6 7 8\n", "ok.txt");
  EXPECT_EQ(ok.front().n, 3);
}

TEST(TwentyFourPuzzle, SmhaSolvesAScrambledBoard) {
  const sliding_puzzle<5> p;
  auto s = puzzle_state<5>::goal();
  ASSERT_TRUE(replay(s, "DDRRDRURDDLLURRULDLURRDDLLULDRRUURDLUL"));
  const auto goal = puzzle_state<5>::goal();
  const auto r = mhs::smha_star(p, s, [&](const puzzle_state<5>& x) { return x == goal; },
                                manhattan{}, std::tuple{linear_conflict{}}, {.w1 = 2, .w2 = 2});
  ASSERT_TRUE(r.solved());
  EXPECT_LE(r.cost, 38);
  auto t = s;
  ASSERT_TRUE(replay(t, moves_of<5>(r.path)));
  EXPECT_EQ(t, goal);
}

} // namespace
