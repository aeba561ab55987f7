// atan2 for the Reeds-Shepp formulas, which call it about forty times per query: one table
// step and a short series, about a third of libm's instructions (which keep nearly every result
// correctly rounded, a precision the formulas do not need).
// Within 2 ulp of std::atan2. Inputs whose larger magnitude lies outside [1e-290, 1e290] (zeros,
// infinities and NaNs among them), where the sums below could overflow or lose bits, are passed
// to std::atan2, so their results are its own.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace mhs {

inline double fast_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double lo = std::min(ax, ay), hi = std::max(ax, ay);
  if (!(hi >= 1e-290 && ax <= 1e290 && ay <= 1e290)) [[unlikely]] // NaN fails each test
    return std::atan2(y, x);
  // atan(z) for z = lo / hi in [0, 1] is atan(c) + atan(w) with c = k/8 the nearest eighth and
  // w = (z - c) / (1 + z c), so |w| <= 1/16; w is worked out from lo and hi, not z, so that
  // its error is a few roundings, below 2^-52 absolute.
  // atan(k/8) for k = 0..8, rounded to nearest.
  static constexpr std::array<double, 9> atan_of_eighths{0.0,
                                                         0.12435499454676144,
                                                         0.24497866312686414,
                                                         0.35877067027057225,
                                                         0.4636476090008061,
                                                         0.5585993153435624,
                                                         0.6435011087932844,
                                                         0.7188299996216245,
                                                         0.7853981633974483};
  const int k = static_cast<int>(lo / hi * 8 + 0.5);
  const double c = k * 0.125;
  const double w = (lo - c * hi) / (hi + c * lo);
  // atan(w) = w - w^3/3 + w^5/5 - ...; the first term left out, w^15/15, is below 2^-60 |w|.
  const double s = w * w;
  double p = 1.0 / 13;
  p = p * s - 1.0 / 11;
  p = p * s + 1.0 / 9;
  p = p * s - 1.0 / 7;
  p = p * s + 1.0 / 5;
  p = p * s - 1.0 / 3;
  const double first_octant = atan_of_eighths[static_cast<std::size_t>(k)] + (w + w * s * p);
  // Back to the quadrant: pi/2 - r when |y| > |x|, then pi - r when x < 0, y's sign.
  const double first_quadrant = ay > ax ? std::numbers::pi / 2 - first_octant : first_octant;
  const double upper_half = std::signbit(x) ? std::numbers::pi - first_quadrant : first_quadrant;
  return std::copysign(upper_half, y);
}

} // namespace mhs
