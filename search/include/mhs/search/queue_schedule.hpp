// Which inadmissible queue SMHA* and IMHA* consult next. The anchor's rule is the same for every
// schedule: the chosen queue q is expanded from only while its least key is at most w2 times the
// anchor's, and the anchor is expanded from otherwise. The w1 * w2 bound rests on that rule and
// on the termination test alone, never on which q was chosen, so it holds for every schedule
// (docs/algorithms/smha_star.md).
//  - round_robin: 1, 2, ..., n, 1, 2, ... (the paper's).
//  - dts: Dynamic Thompson Sampling (Phillips, Narayanan, Aine, Likhachev, IJCAI 2015). Each
//    queue keeps a Beta(alpha, beta) belief that expanding from it makes progress; the queue
//    whose sample is largest is chosen. An expansion from q that reaches a state with a lower
//    anchor h than the search has seen before is a success (alpha += 1), any other a failure
//    (beta += 1), as is
//    a choice of q that the w2 test refuses (the anchor expands instead), and
//    once alpha + beta exceeds `memory` both are scaled down to it, so old evidence fades and
//    the choice follows the heuristic that makes progress now. Samples are drawn afresh every
//    16 steps and for a queue after each of its updates (a draw costs more than an expansion).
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
        beta_(inadmissible + 1, 1.0), sample_(inadmissible + 1, 0.5),
        rng_(seed), memory_(memory) {}

  bool adaptive() const { return schedule_ == queue_schedule::dts; }

  /// The next inadmissible queue, 1..n.
  std::size_t next() {
    if (schedule_ == queue_schedule::round_robin) {
      last_ = last_ == n_ ? 1 : last_ + 1; // no division on the hot path
      return last_;
    }
    if (steps_++ % resample_every == 0)
      for (std::size_t q = 1; q <= n_; ++q)
        sample_[q] = sample_beta(alpha_[q], beta_[q]);
    std::size_t best = 1;
    for (std::size_t q = 2; q <= n_; ++q)
      if (sample_[q] > sample_[best]) best = q;
    return best;
  }

  /// An expansion from q whose successors' least anchor h was `least_h`.
  void expanded(std::size_t q, double least_h) {
    const bool progress = least_h < best_h_;
    if (progress) best_h_ = least_h;
    reward(q, progress);
  }

  /// q was chosen but its least key failed the w2 test, so the anchor expanded instead: for q,
  /// no progress (else a queue that cannot run would keep being chosen).
  void refused(std::size_t q) { reward(q, false); }

  /// Seeds the best anchor h with the start's.
  void start_at(double h) { best_h_ = h; }

private:
  void reward(std::size_t q, bool progress) {
    (progress ? alpha_[q] : beta_[q]) += 1;
    const double total = alpha_[q] + beta_[q];
    if (total > memory_) {
      alpha_[q] *= memory_ / total;
      beta_[q] *= memory_ / total;
    }
    sample_[q] = sample_beta(alpha_[q], beta_[q]);
  }

  /// A Beta sample costs two gamma draws (about 0.1 us each), several times a tile expansion:
  /// every queue is sampled afresh every `resample_every` steps, and a queue after each of its
  /// own updates.
  static constexpr std::uint64_t resample_every = 16;

  double sample_beta(double a, double b) {
    const double x = std::gamma_distribution<double>(a, 1.0)(rng_);
    const double y = std::gamma_distribution<double>(b, 1.0)(rng_);
    return x + y > 0 ? x / (x + y) : 0.5;
  }

  queue_schedule schedule_;
  std::size_t n_, last_ = 0;
  std::uint64_t steps_ = 0;
  std::vector<double> alpha_, beta_, sample_;
  double best_h_ = std::numeric_limits<double>::infinity(); ///< the least anchor h reached
  std::mt19937_64 rng_;
  double memory_;
};

} // namespace detail

} // namespace mhs
