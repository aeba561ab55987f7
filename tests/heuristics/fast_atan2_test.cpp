// fast_atan2 against libm's std::atan2: within 2 ulp over every quadrant, near the axes and the
// diagonals, at tiny and huge scales; the same results for zeros, infinities and NaN.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "mhs/heuristics/fast_atan2.hpp"

namespace {

/// |a - b| in units in the last place of b (libm's result).
double ulps(double a, double b) {
  const double ulp =
      std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / ulp;
}

void expect_close(double y, double x) {
  const double want = std::atan2(y, x), got = mhs::fast_atan2(y, x);
  ASSERT_LE(ulps(got, want), 2.0) << "atan2(" << y << ", " << x << ") = " << want << ", got "
                                  << got;
  ASSERT_EQ(std::signbit(got), std::signbit(want)) << "atan2(" << y << ", " << x << ")";
}

TEST(FastAtan2, WithinTwoUlpOfLibmInEveryQuadrant) {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> coord(-10.0, 10.0), tiny(-1e-9, 1e-9),
      exponent(-300.0, 300.0);
  for (int i = 0; i < 200000; ++i) {
    const double y = coord(rng), x = coord(rng);
    expect_close(y, x);
    expect_close(tiny(rng), x);           // near the x axis
    expect_close(y, tiny(rng));           // near the y axis
    expect_close(x * (1 + tiny(rng)), x); // near the diagonals
    expect_close(-x * (1 + tiny(rng)), x);
    const double scale = std::pow(10.0, exponent(rng)); // the ratio decides, not the scale
    expect_close(y * scale, x * scale);
  }
}

TEST(FastAtan2, AtTheTableStepsAndBetween) {
  // lo/hi on and around every eighth, where the table's step and rounding of k meet.
  for (int k = 0; k <= 8; ++k)
    for (const double d : {-1e-12, -1e-16, 0.0, 1e-16, 1e-12, 1.0 / 16, -1.0 / 16})
      for (const double sx : {1.0, -1.0})
        for (const double sy : {1.0, -1.0}) {
          const double z = std::clamp(k / 8.0 + d, 0.0, 1.0);
          expect_close(sy * z, sx * 1.0);
          expect_close(sy * 1.0, sx * z);
        }
}

TEST(FastAtan2, SpecialValuesAreLibmsOwn) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> v{0.0,    -0.0,    1.0,    -1.0,  inf,   -inf,
                              5e-324, -5e-324, 1e-300, 1e308, 9e307, -1.7e308};
  for (const double y : v)
    for (const double x : v) {
      const double want = std::atan2(y, x), got = mhs::fast_atan2(y, x);
      if (want == 0 || std::isinf(x) || std::isinf(y) ||
          std::max(std::abs(x), std::abs(y)) > 1e290) {
        EXPECT_EQ(got, want) << "atan2(" << y << ", " << x << ")";
        EXPECT_EQ(std::signbit(got), std::signbit(want)) << "atan2(" << y << ", " << x << ")";
      } else {
        EXPECT_LE(ulps(got, want), 2.0) << "atan2(" << y << ", " << x << ")";
      }
    }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(mhs::fast_atan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(mhs::fast_atan2(1.0, nan)));
}

} // namespace
