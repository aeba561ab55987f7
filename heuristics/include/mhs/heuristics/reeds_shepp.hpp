// Shortest Reeds-Shepp paths (Reeds & Shepp 1990): a car with minimum turning radius r that may
// drive forward and reverse. The optimum is one of 48 words of at most five arcs (L, R) and
// straights (S); the 12 base formulas of the paper (8.1-8.11), with time-flip, reflection and
// backwards symmetry, cover them all. O(1) per query, no allocation, no obstacles.
// Poses are (x, y, theta) with theta counter-clockwise from +x.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "mhs/heuristics/fast_atan2.hpp"

namespace mhs {

struct pose2d {
  double x = 0, y = 0, theta = 0;
};

/// Normalises an angle to (-pi, pi]. Angles within 3 pi of the range, the common case, take one
/// subtraction (exact there, so the result equals the fmod path's).
inline double wrap_angle(double a) {
  constexpr double pi = std::numbers::pi;
  if (a > -3 * pi && a < 3 * pi) [[likely]]
    return a > pi ? a - 2 * pi : a <= -pi ? a + 2 * pi : a;
  a = std::fmod(a, 2 * pi);
  if (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
  if (a > std::numbers::pi) a -= 2 * std::numbers::pi;
  return a;
}

enum class rs_segment : char { left = 'L', straight = 'S', right = 'R', none = 0 };

/// A Reeds-Shepp word. lengths[i] is in units of the turning radius (radians for arcs), negative
/// for reverse motion.
struct reeds_shepp_path {
  std::array<rs_segment, 5> type{rs_segment::none, rs_segment::none, rs_segment::none,
                                 rs_segment::none, rs_segment::none};
  std::array<double, 5> lengths{};
  double radius = 1.0;

  std::size_t size() const {
    std::size_t n = 0;
    while (n < 5 && type[n] != rs_segment::none)
      ++n;
    return n;
  }
  /// Total length in metres.
  double length() const {
    double l = 0;
    for (std::size_t i = 0; i < size(); ++i)
      l += std::abs(lengths[i]);
    return l * radius;
  }
  /// The direction of the last segment that has length (+1 forward, -1 reverse), 0 if none.
  int last_direction() const {
    int dir = 0;
    for (std::size_t i = 0; i < size(); ++i)
      if (std::abs(lengths[i]) > 1e-9) dir = lengths[i] > 0 ? 1 : -1;
    return dir;
  }
  /// The word with directions, e.g. "L+R-S-L-"; zero-length segments are dropped.
  std::string word() const {
    std::string w;
    for (std::size_t i = 0; i < size(); ++i) {
      if (std::abs(lengths[i]) < 1e-10) continue;
      w += static_cast<char>(type[i]);
      w += lengths[i] >= 0 ? '+' : '-';
    }
    return w;
  }

  /// The pose reached after driving `s` metres (0 <= s <= length()) from `start`.
  pose2d at(const pose2d& start, double s) const {
    pose2d p = start;
    double left = s / radius;
    for (std::size_t i = 0; i < size() && left > 0; ++i) {
      const double seg = std::min(left, std::abs(lengths[i]));
      left -= seg;
      p = advance(p, type[i], lengths[i] >= 0 ? seg : -seg, radius);
    }
    return p;
  }

  /// Drives one segment of signed length l (radius units) from pose p.
  static pose2d advance(const pose2d& p, rs_segment t, double l, double r) {
    double c, s;
    return advance(p, std::cos(p.theta), std::sin(p.theta), t, l, r, c, s);
  }
  /// The same, given the cosine c and sine s of p.theta; also gives those of the end's heading.
  static pose2d advance(const pose2d& p, double c, double s, rs_segment t, double l, double r,
                        double& c_end, double& s_end) {
    switch (t) {
    case rs_segment::left: {
      const double th = p.theta + l;
      c_end = std::cos(th), s_end = std::sin(th);
      return {p.x + r * (s_end - s), p.y + r * (c - c_end), th};
    }
    case rs_segment::right: {
      const double th = p.theta - l;
      c_end = std::cos(th), s_end = std::sin(th);
      return {p.x + r * (s - s_end), p.y + r * (c_end - c), th};
    }
    case rs_segment::straight:
      c_end = c, s_end = s;
      return {p.x + r * l * c, p.y + r * l * s, p.theta};
    default: c_end = c, s_end = s; return p;
    }
  }
};

namespace detail::rs {

constexpr double pi = std::numbers::pi;
constexpr double eps = 1e-10;
using seg = rs_segment;
constexpr seg L = seg::left, R = seg::right, S = seg::straight, N = seg::none;

inline void polar(double x, double y, double& r, double& theta) {
  r = std::sqrt(x * x + y * y);
  theta = fast_atan2(y, x);
}

/// The target (x, y, phi) in the start's frame, unit radius, with what several formulas share
/// computed once: phi's sine and cosine, and the points a = (x - sin phi, y - 1 + cos phi) and
/// b = (x + sin phi, y - 1 - cos phi), with a's polar form and b's length.
struct target {
  double x, y, phi, sin_phi, cos_phi;
  double xi_a, eta_a, rho_a, theta_a;
  double xi_b, eta_b, rho_b;

  target(double x_, double y_, double phi_, double sin_, double cos_)
      : x(x_), y(y_), phi(phi_), sin_phi(sin_), cos_phi(cos_), xi_a(x_ - sin_),
        eta_a(y_ - 1 + cos_), xi_b(x_ + sin_), eta_b(y_ - 1 - cos_) {
    polar(xi_a, eta_a, rho_a, theta_a);
    rho_b = std::sqrt(xi_b * xi_b + eta_b * eta_b);
  }
};

/// A target and its time-flip (x -> -x, phi -> -phi), reflection (y -> -y, phi -> -phi) and
/// both, each prepared once for every formula.
struct symmetric_targets {
  target plain, time_flip, reflect, both;
  explicit symmetric_targets(const target& q)
      : plain(q), time_flip(-q.x, q.y, -q.phi, -q.sin_phi, q.cos_phi),
        reflect(q.x, -q.y, -q.phi, -q.sin_phi, q.cos_phi),
        both(-q.x, -q.y, q.phi, q.sin_phi, q.cos_phi) {}
};

/// Total length of a candidate, in units of the radius.
struct word_length {
  double operator()(const std::array<seg, 5>&, const std::array<double, 5>& l) const {
    double sum = 0;
    for (double d : l)
      sum += std::abs(d);
    return sum;
  }
};

/// Keeps the candidate of least cost.
template <class Cost> struct best_path {
  const Cost& cost;
  reeds_shepp_path path;
  double total = std::numeric_limits<double>::infinity();
  void offer(std::array<seg, 5> type, std::array<double, 5> l) {
    const double c = cost(type, l);
    if (c < total - 1e-12) {
      total = c;
      path.type = type;
      path.lengths = l;
    }
  }
};

// Each base formula solves for segment lengths (t, u, v) from the origin to (x, y, phi), unit
// radius.

inline bool lsl(const target& q, double& t, double& u, double& v) { // 8.1
  u = q.rho_a;
  t = q.theta_a;
  if (t < -eps) return false;
  v = wrap_angle(q.phi - t);
  return v >= -eps;
}

inline bool lsr(const target& q, double& t, double& u, double& v) { // 8.2
  const double u1 = q.rho_b * q.rho_b;
  if (u1 < 4) return false;
  u = std::sqrt(u1 - 4);
  t = wrap_angle(fast_atan2(q.eta_b, q.xi_b) + fast_atan2(2, u));
  v = wrap_angle(t - q.phi);
  return t >= -eps && v >= -eps;
}

inline bool lrl(const target& q, double& t, double& u, double& v) { // 8.3 / 8.4
  if (q.rho_a > 4) return false;
  u = -2 * std::asin(q.rho_a / 4);
  t = wrap_angle(q.theta_a + u / 2 + pi);
  v = wrap_angle(q.phi - t + u);
  return t >= -eps && u <= eps;
}

inline void tau_omega(double u, double v, double xi, double eta, double phi, double& tau,
                      double& omega) {
  const double delta = wrap_angle(u - v);
  const double a = std::sin(u) - std::sin(delta), b = std::cos(u) - std::cos(delta) - 1;
  const double t1 = fast_atan2(eta * a - xi * b, xi * a + eta * b);
  const double t2 = 2 * (std::cos(delta) - std::cos(v) - std::cos(u)) + 3;
  tau = t2 < 0 ? wrap_angle(t1 + pi) : wrap_angle(t1);
  omega = wrap_angle(tau - u + v - phi);
}

inline bool lrlr_same(const target& q, double& t, double& u, double& v) { // 8.7
  const double rho = 0.25 * (2 + std::hypot(q.xi_b, q.eta_b));
  if (rho > 1) return false;
  u = std::acos(rho);
  tau_omega(u, -u, q.xi_b, q.eta_b, q.phi, t, v);
  return t >= -eps && v <= eps;
}

inline bool lrlr_opposite(const target& q, double& t, double& u, double& v) { // 8.8
  const double rho = (20 - q.xi_b * q.xi_b - q.eta_b * q.eta_b) / 16;
  if (rho < 0 || rho > 1) return false;
  u = -std::acos(rho);
  if (u < -pi / 2) return false;
  tau_omega(u, u, q.xi_b, q.eta_b, q.phi, t, v);
  return t >= -eps && v >= -eps;
}

inline bool lrsl(const target& q, double& t, double& u, double& v) { // 8.9
  if (q.rho_a < 2) return false;
  const double r = std::sqrt(q.rho_a * q.rho_a - 4);
  u = 2 - r;
  t = wrap_angle(q.theta_a + fast_atan2(r, -2));
  v = wrap_angle(q.phi - pi / 2 - t);
  return t >= -eps && u <= eps && v <= eps;
}

inline bool lrsr(const target& q, double& t, double& u, double& v) { // 8.10
  // The polar form of b turned a quarter left: the length of b, its own angle.
  if (q.rho_b < 2) return false;
  t = fast_atan2(q.xi_b, -q.eta_b);
  u = 2 - q.rho_b;
  v = wrap_angle(t + pi / 2 - q.phi);
  return t >= -eps && u <= eps && v <= eps;
}

inline bool lrslr(const target& q, double& t, double& u, double& v) { // 8.11
  const double xi = q.xi_b, eta = q.eta_b, rho = q.rho_b;
  if (rho < 2) return false;
  u = 4 - std::sqrt(rho * rho - 4);
  if (u > eps) return false;
  t = wrap_angle(fast_atan2((4 - u) * xi - 2 * eta, -2 * xi + (u - 4) * eta));
  v = wrap_angle(t - q.phi);
  return t >= -eps && v >= -eps;
}

constexpr seg flip(seg s) {
  return s == L ? R : s == R ? L : s;
}

/// Tries a base formula with its time-flip, reflection and both.
/// The formula and the lengths' order are template arguments, so that both are inlined.
template <auto formula, class Best, class Lengths>
void with_symmetries(Best& best, const symmetric_targets& q, std::array<seg, 5> type,
                     Lengths lengths) {
  const std::array<seg, 5> reflected{flip(type[0]), flip(type[1]), flip(type[2]), flip(type[3]),
                                     flip(type[4])};
  const auto negated = [](std::array<double, 5> l) {
    for (double& d : l)
      d = -d;
    return l;
  };
  double t, u, v;
  if (formula(q.plain, t, u, v)) best.offer(type, lengths(t, u, v));
  if (formula(q.time_flip, t, u, v)) best.offer(type, negated(lengths(t, u, v)));
  if (formula(q.reflect, t, u, v)) best.offer(reflected, lengths(t, u, v));
  if (formula(q.both, t, u, v)) best.offer(reflected, negated(lengths(t, u, v)));
}

/// Offers each of the 48 candidate words from `from` to `to` (unit radius after scaling by
/// `radius`) to `best.offer(type, lengths)`.
template <class Best>
void offer_every_word(Best& best, const pose2d& from, const pose2d& to, double radius) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  const double x = (c * dx + s * dy) / radius, y = (-s * dx + c * dy) / radius;
  const double phi = wrap_angle(to.theta - from.theta);
  const double sin_phi = std::sin(phi), cos_phi = std::cos(phi);
  const symmetric_targets q(target(x, y, phi, sin_phi, cos_phi));
  // Backwards symmetry: the same words driven from the goal, segment order reversed.
  const symmetric_targets b(
      target(x * cos_phi + y * sin_phi, x * sin_phi - y * cos_phi, phi, sin_phi, cos_phi));

  using lens = std::array<double, 5>;
  with_symmetries<lsl>(best, q, {L, S, L, N, N}, [](double t, double u, double v) {
    return lens{t, u, v, 0, 0};
  });
  with_symmetries<lsr>(best, q, {L, S, R, N, N}, [](double t, double u, double v) {
    return lens{t, u, v, 0, 0};
  });
  with_symmetries<lrl>(best, q, {L, R, L, N, N}, [](double t, double u, double v) {
    return lens{t, u, v, 0, 0};
  });
  with_symmetries<lrl>(best, b, {L, R, L, N, N}, [](double t, double u, double v) {
    return lens{v, u, t, 0, 0};
  });
  with_symmetries<lrlr_same>(best, q, {L, R, L, R, N}, [](double t, double u, double v) {
    return lens{t, u, -u, v, 0};
  });
  with_symmetries<lrlr_opposite>(best, q, {L, R, L, R, N}, [](double t, double u, double v) {
    return lens{t, u, u, v, 0};
  });
  with_symmetries<lrsl>(best, q, {L, R, S, L, N}, [](double t, double u, double v) {
    return lens{t, -pi / 2, u, v, 0};
  });
  with_symmetries<lrsr>(best, q, {L, R, S, R, N}, [](double t, double u, double v) {
    return lens{t, -pi / 2, u, v, 0};
  });
  with_symmetries<lrsl>(best, b, {L, S, R, L, N}, [](double t, double u, double v) {
    return lens{v, u, -pi / 2, t, 0};
  });
  with_symmetries<lrsr>(best, b, {R, S, R, L, N}, [](double t, double u, double v) {
    return lens{v, u, -pi / 2, t, 0};
  });
  with_symmetries<lrslr>(best, q, {L, R, S, L, R}, [](double t, double u, double v) {
    return lens{t, -pi / 2, u, -pi / 2, v};
  });
}
} // namespace detail::rs

/// The Reeds-Shepp path from `from` to `to` with turning radius `radius` > 0 that costs least,
/// by `cost(type, lengths)` (lengths in units of the radius, negative in reverse), over the 48
/// candidate words.
template <class Cost>
reeds_shepp_path reeds_shepp_cheapest(const pose2d& from, const pose2d& to, double radius,
                                      const Cost& cost) {
  detail::rs::best_path<Cost> best{cost, {}};
  detail::rs::offer_every_word(best, from, to, radius);
  best.path.radius = radius;
  return best.path;
}

/// The shortest Reeds-Shepp path and the cheapest by `cost` (as reeds_shepp_cheapest), from one
/// pass over the candidate words.
template <class Cost>
std::pair<reeds_shepp_path, reeds_shepp_path>
reeds_shepp_shortest_and_cheapest(const pose2d& from, const pose2d& to, double radius,
                                  const Cost& cost) {
  struct both {
    detail::rs::best_path<detail::rs::word_length> shortest;
    detail::rs::best_path<Cost> cheapest;
    void offer(std::array<detail::rs::seg, 5> type, std::array<double, 5> l) {
      shortest.offer(type, l);
      cheapest.offer(type, l);
    }
  };
  const detail::rs::word_length length;
  both best{{length, {}}, {cost, {}}};
  detail::rs::offer_every_word(best, from, to, radius);
  best.shortest.path.radius = best.cheapest.path.radius = radius;
  return {best.shortest.path, best.cheapest.path};
}

/// The shortest Reeds-Shepp path from `from` to `to` with turning radius `radius` > 0.
inline reeds_shepp_path reeds_shepp_shortest(const pose2d& from, const pose2d& to, double radius) {
  return reeds_shepp_cheapest(from, to, radius, detail::rs::word_length{});
}

/// Reeds-Shepp length from a state to a fixed goal: the non-holonomic, obstacle-blind heuristic.
struct reeds_shepp_distance {
  pose2d goal;
  double radius;
  double operator()(const pose2d& p) const {
    return reeds_shepp_shortest(p, goal, radius).length();
  }
};

/// Poses along the path from `start`, at most `step` metres apart, both ends included.
inline std::vector<pose2d> sample(const reeds_shepp_path& path, const pose2d& start, double step) {
  const double total = path.length();
  const auto n = static_cast<std::size_t>(std::ceil(total / step));
  std::vector<pose2d> out;
  out.reserve(n + 1);
  for (std::size_t i = 0; i <= n; ++i)
    out.push_back(
        path.at(start, n == 0 ? 0.0 : total * static_cast<double>(i) / static_cast<double>(n)));
  return out;
}

} // namespace mhs
