// Which inadmissible queue SMHA* and IMHA* consult next. The anchor's rule is the same for every
// schedule: the chosen queue q is expanded from only while its least key is at most w2 times the
// anchor's, and the anchor is expanded from otherwise. The w1 * w2 bound rests on that rule and
// on the termination test alone, never on which q was chosen, so it holds for every schedule
// (docs/algorithms/smha_star.md).
//  - round_robin: 1, 2, ..., n, 1, 2, ... (the paper's).
//  - dts: Dynamic Thompson Sampling (Phillips, Narayanan, Aine, Likhachev, IJCAI 2015). Each
//    queue keeps a Beta(alpha, beta) belief that expanding from it makes progress; the queue
//    whose sample is largest is chosen. An expansion from q that reaches a state with a lower
//    h_q than q has seen before is a success (alpha += 1), any other a failure (beta += 1), and
//    once alpha + beta exceeds `memory` both are scaled down to it, so old evidence fades and
//    the choice follows the heuristic that makes progress now.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <string_view>
#include <vector>

namespace mhs {

enum class queue_schedule { round_robin, dts };

constexpr std::string_view to_string(queue_schedule s) {
  return s == queue_schedule::dts ? "dts" : "round-robin";
}

namespace detail {

class queue_chooser {
public:
  queue_chooser(queue_schedule s, std::size_t inadmissible, std::uint64_t seed, double memory)
      : schedule_(s), n_(inadmissible), alpha_(inadmissible + 1, 1.0),
        beta_(inadmissible + 1, 1.0), best_h_(inadmissible + 1, std::numeric_limits<double>::infinity()),
        rng_(seed), memory_(memory) {}

  bool adaptive() const { return schedule_ == queue_schedule::dts; }

  /// The next inadmissible queue, 1..n.
  std::size_t next() {
    if (schedule_ == queue_schedule::round_robin) {
      last_ = last_ % n_ + 1;
      return last_;
    }
    std::size_t best = 1;
    double best_sample = -1;
    for (std::size_t q = 1; q <= n_; ++q) {
      const double s = sample_beta(alpha_[q], beta_[q]);
      if (s > best_sample) best_sample = s, best = q;
    }
    return best;
  }

  /// An expansion from q whose successors' least h_q was `least_h`.
  void expanded(std::size_t q, double least_h) {
    const bool progress = least_h < best_h_[q];
    if (progress) best_h_[q] = least_h;
    (progress ? alpha_[q] : beta_[q]) += 1;
    const double total = alpha_[q] + beta_[q];
    if (total > memory_) {
      alpha_[q] *= memory_ / total;
      beta_[q] *= memory_ / total;
    }
  }

  /// Seeds queue q's best h with the start's.
  void start_at(std::size_t q, double h) { best_h_[q] = h; }

private:
  double sample_beta(double a, double b) {
    const double x = std::gamma_distribution<double>(a, 1.0)(rng_);
    const double y = std::gamma_distribution<double>(b, 1.0)(rng_);
    return x + y > 0 ? x / (x + y) : 0.5;
  }

  queue_schedule schedule_;
  std::size_t n_, last_ = 0;
  std::vector<double> alpha_, beta_, best_h_;
  std::mt19937_64 rng_;
  double memory_;
};

} // namespace detail

} // namespace mhs
