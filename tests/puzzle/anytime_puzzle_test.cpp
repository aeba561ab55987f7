// Anytime engines and the DTS schedule on Korf's 100 against the published optima: every
// solution that ARA*, anytime SMHA* and anytime IMHA* report within their budget satisfies
// opt <= cost <= bound * opt, with costs and bounds never rising; DTS keeps SMHA* within w1 * w2.
// The first 12 instances run by default, all 100 under the "slow" label.
#include <gtest/gtest.h>

#include "mhs/puzzle/instances.hpp"
#include "mhs/puzzle/puzzle_heuristics.hpp"
#include "mhs/puzzle/sliding_puzzle.hpp"
#include "mhs/search/arastar.hpp"
#include "mhs/search/mha_star.hpp"

namespace {

using namespace mhs::puzzle;
using state15 = puzzle_state<4>;

const std::vector<puzzle_instance>& korf() {
  static const auto k = load_instances(std::string(MHS_DATA_DIR) + "/korf100/korf100.txt");
  return k;
}

template <class R> void expect_solutions_within(const R& r, int opt, int id) {
  ASSERT_TRUE(r.solved()) << id;
  ASSERT_FALSE(r.solutions.empty()) << id;
  for (std::size_t i = 0; i < r.solutions.size(); ++i) {
    const auto& s = r.solutions[i];
    EXPECT_GE(s.cost, opt) << id << " solution " << i;
    EXPECT_LE(s.cost, s.bound * opt + 1e-9) << id << " solution " << i;
    if (i > 0) {
      EXPECT_LE(s.cost, r.solutions[i - 1].cost) << id;
      EXPECT_LE(s.bound, r.solutions[i - 1].bound) << id;
    }
  }
  EXPECT_EQ(r.cost, r.solutions.back().cost) << id;
  EXPECT_EQ(static_cast<int>(moves_of<4>(r.path).size()), r.cost) << id;
}

void check_anytime(std::size_t count) {
  const sliding_puzzle<4> p;
  const auto goal = state15::goal();
  const auto is_goal = [&](const state15& s) { return s == goal; };
  mhs::stop_condition stop;
  stop.max_expansions = 150'000;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& k = korf()[i];
    const auto start = state15::from(k.tiles);
    expect_solutions_within(
        mhs::arastar(p, start, is_goal, manhattan{}, {.initial_weight = 3, .stop = stop}),
        k.optimal, k.id);
    const auto inad = std::tuple{linear_conflict{}, manhattan_plus_misplaced{}};
    const mhs::mha_options o{.w1 = 3, .w2 = 2, .stop = stop, .anytime = true};
    expect_solutions_within(mhs::smha_star(p, start, is_goal, manhattan{}, inad, o), k.optimal, k.id);
    expect_solutions_within(mhs::imha_star(p, start, is_goal, manhattan{}, inad, o), k.optimal, k.id);
    const auto dts = mhs::smha_star(p, start, is_goal, manhattan{},
                                    std::tuple{linear_conflict{}, manhattan_plus_misplaced{}},
                                    {.w1 = 2, .w2 = 2, .schedule = mhs::queue_schedule::dts});
    ASSERT_TRUE(dts.solved()) << k.id;
    EXPECT_GE(dts.cost, k.optimal) << k.id;
    EXPECT_LE(dts.cost, 4 * k.optimal) << k.id;
  }
}

TEST(KorfAnytime, SolutionsKeepTheirBoundsOnTheFirstTwelve) {
  check_anytime(12);
}
TEST(SlowKorfAnytime, SolutionsKeepTheirBoundsOnAllHundred) {
  check_anytime(100);
}

} // namespace
