// One slice of a batch for a cluster's scheduler (a Slurm job array, a Kubernetes Indexed Job,
// GNU parallel): shard K of N takes the runs whose rank in a fixed order is K - 1 modulo N.
// The rank comes from the runs themselves (a sweep's sorted case and planner names, a scenario's
// line), never from the order files were listed in or from the number of threads, so every
// machine cuts the same slices, and N shards together hold each run exactly once. docs/scale.md.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "mhs/common/input_error.hpp"

namespace mhs {

struct shard_spec {
  std::size_t index = 1; ///< K, from 1
  std::size_t count = 1; ///< N
  /// Whether the run of this rank belongs to the shard.
  bool holds(std::size_t rank) const { return rank % count == index - 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// FNV-1a, 64 bits: a stable hash of text, the same on every machine (a run's rank, a case file's
/// digest).
inline std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text)
    h = (h ^ c) * 1099511628211ull;
  return h;
}

/// Parses "K/N" with 1 <= K <= N <= 100000; throws input_error naming `option` otherwise.
inline shard_spec parse_shard(std::string_view text, std::string_view option = "--shard") {
  const auto bad = [&] {
    return make_input_error(option, 0,
                            "'" + std::string(text) + "' is not K/N with 1 <= K <= N <= 100000");
  };
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) throw bad();
  const auto number = [&](std::string_view part) {
    std::size_t v = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc{} || end != part.data() + part.size()) throw bad();
    return v;
  };
  const shard_spec s{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (s.index < 1 || s.index > s.count || s.count > 100000) throw bad();
  return s;
}

} // namespace mhs
