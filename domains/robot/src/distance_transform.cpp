#include "mhs/robot/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mhs::robot {

namespace {

/// The lower envelope of the parabolas (x - v)^2 + f(v) of one row (Felzenszwalb & Huttenlocher
/// 2012), in integers: with integer sites and heights, the point where two parabolas meet is a
/// fraction, kept as numerator and (positive) denominator, so every comparison is exact and no
/// division is done.
class row_envelope {
public:
  explicit row_envelope(std::size_t n) : v_(n), height_(n), num_(n), den_(n) {}

  /// Sites are added left to right: a parabola of height f at x.
  void clear() { k_ = -1; }
  void add(std::int64_t x, std::int64_t f) {
    const std::int64_t h = f + x * x; // f(x) + x^2: the meeting points need only these
    while (k_ >= 0) {
      const std::int64_t num = h - height_[k_], den = 2 * (x - v_[k_]);
      // The new parabola is below the top one from num / den on; the top one is hidden when
      // that is left of where the top one itself began.
      if (k_ > 0 && num * den_[k_] <= num_[k_] * den) {
        --k_;
        continue;
      }
      push(x, h, num, den);
      return;
    }
    push(x, h, 0, 0);
  }
  bool empty() const { return k_ < 0; }
  /// The envelope's squared distances at 0 .. n-1, in order: call once per x, increasing.
  template <class Out> void scan(std::size_t n, Out&& out) const {
    std::ptrdiff_t j = 0;
    for (std::size_t q = 0; q < n; ++q) {
      const auto x = static_cast<std::int64_t>(q);
      while (j < k_ && num_[j + 1] < x * den_[j + 1]) // the next parabola begins left of x
        ++j;
      const std::int64_t d = x - v_[j];
      out(q, d * d + height_[j] - v_[j] * v_[j]);
    }
  }

private:
  void push(std::int64_t x, std::int64_t h, std::int64_t num, std::int64_t den) {
    ++k_;
    v_[k_] = x, height_[k_] = h, num_[k_] = num, den_[k_] = den;
  }
  std::vector<std::int64_t> v_, height_, num_, den_;
  std::ptrdiff_t k_ = -1;
};

} // namespace

page_buffer<float> euclidean_distance_transform(std::span<const std::uint8_t> occupied, int width,
                                                int height, double scale) {
  // Columns first, by two linear scans (the input is binary, so the 1D distance is a count), both
  // row by row so memory is read in order; then the exact 1D transform along each row, in place.
  // One buffer, never zero-filled: every cell is written before it is read (fresh memory is
  // what a plan's set-up spends most on, hence page_buffer).
  const std::size_t w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  constexpr float none = 1e9f; // no occupied cell in the column (counts stay exact in float)
  page_buffer<float> out(w * h);
  float* g = out.data();
  for (std::size_t x = 0; x < w; ++x)
    g[x] = occupied[x] ? 0.0f : none;
  for (std::size_t y = 1; y < h; ++y)
    for (std::size_t x = 0, i = y * w; x < w; ++x, ++i)
      g[i] = occupied[i] ? 0.0f : std::min(none, g[i - w] + 1.0f);
  for (std::size_t y = h - 1; y-- > 0;)
    for (std::size_t x = 0, i = y * w; x < w; ++x, ++i)
      g[i] = std::min(g[i], g[i + w] + 1.0f);
  row_envelope envelope(w);
  const auto far = static_cast<float>(scale * static_cast<double>(w + h) * (1.0 - 1e-7));
  for (std::size_t y = 0; y < h; ++y) {
    float* row = g + y * w;
    envelope.clear();
    for (std::size_t x = 0; x < w; ++x)
      if (row[x] < none) {
        const auto c = static_cast<std::int64_t>(row[x]);
        envelope.add(static_cast<std::int64_t>(x), c * c);
      }
    if (envelope.empty()) { // no occupied cell in any column: none at all
      std::fill(row, row + w, far);
      continue;
    }
    envelope.scan(w, [&](std::size_t x, std::int64_t d2) {
      // Stored as float, rounded down so the clearance bounds stay conservative: 1e-7 below the
      // distance is more than the half float ulp (6e-8 relative) that rounding to nearest adds.
      row[x] = static_cast<float>(std::sqrt(static_cast<double>(d2)) * scale * (1.0 - 1e-7));
    });
  }
  return out;
}

} // namespace mhs::robot
