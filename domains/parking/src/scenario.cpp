#include "mhs/parking/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "mhs/common/input_error.hpp"

namespace mhs::parking {

bounding_box scenario::bounds() const {
  bounding_box b{std::min(start.x, goal.x), std::min(start.y, goal.y), std::max(start.x, goal.x),
                 std::max(start.y, goal.y)};
  for (const auto& p : obstacles)
    for (const auto& q : p)
      b = {std::min(b.x0, q.x), std::min(b.y0, q.y), std::max(b.x1, q.x), std::max(b.y1, q.y)};
  return b;
}

scenario parse_tpcap(const std::string& text, const std::string& name) {
  const auto fields = split_fields(text, ",");
  if (fields.empty()) throw make_input_error(name, 0, "empty file");
  std::vector<double> v;
  v.reserve(fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const auto d = parse_double(fields[i]);
    if (!d)
      throw make_input_error(name, 0,
                             "value " + std::to_string(i + 1) + " ('" +
                                 std::string(fields[i].substr(0, 20)) +
                                 "') is not a finite number");
    if (std::abs(*d) > 1e12)
      throw make_input_error(name, 0, "value " + std::to_string(i + 1) + " is beyond 1e12");
    v.push_back(*d);
  }
  if (v.size() < 7)
    throw make_input_error(name, 0,
                           "needs at least 7 values (start, goal, obstacle count), found " +
                               std::to_string(v.size()));
  const double m = v[6];
  if (m < 0 || m != std::floor(m))
    throw make_input_error(
        name, 0, "obstacle count " + std::to_string(m) + " is not a non-negative integer");
  if (m > 1e6 || 7 + m > static_cast<double>(v.size()))
    throw make_input_error(name, 0,
                           "obstacle count " + std::to_string(static_cast<long long>(m)) +
                               " exceeds the values in the file");
  const auto n_obs = static_cast<std::size_t>(m);
  std::size_t expected = 7 + n_obs;
  for (std::size_t i = 0; i < n_obs; ++i) {
    const double c = v[7 + i];
    if (c < 3 || c != std::floor(c) || c > 1e6)
      throw make_input_error(name, 0,
                             "obstacle " + std::to_string(i + 1) + " has vertex count " +
                                 std::to_string(c) + " (needs an integer >= 3)");
    expected += 2 * static_cast<std::size_t>(c);
  }
  if (expected != v.size())
    throw make_input_error(name, 0,
                           "the counts call for " + std::to_string(expected) +
                               " values, the file has " + std::to_string(v.size()));

  scenario s;
  s.name = name;
  s.origin = {v[0], v[1]};
  s.start = {0.0, 0.0, wrap_angle(v[2])};
  s.goal = {v[3] - v[0], v[4] - v[1], wrap_angle(v[5])};
  std::size_t k = 7 + n_obs;
  for (std::size_t i = 0; i < n_obs; ++i) {
    const auto c = static_cast<std::size_t>(v[7 + i]);
    polygon p;
    for (std::size_t j = 0; j < c; ++j, k += 2) {
      const point q{v[k] - s.origin.x, v[k + 1] - s.origin.y};
      if (!p.empty() && std::abs(p.back().x - q.x) < 1e-9 && std::abs(p.back().y - q.y) < 1e-9)
        continue;
      p.push_back(q);
    }
    while (p.size() > 1 && std::abs(p.back().x - p.front().x) < 1e-9 &&
           std::abs(p.back().y - p.front().y) < 1e-9)
      p.pop_back();
    if (p.size() < 3)
      throw make_input_error(
          name, 0, "obstacle " + std::to_string(i + 1) + " has fewer than 3 distinct vertices");
    s.obstacles.push_back(std::move(p));
  }
  return s;
}

scenario load_tpcap(const std::string& path) {
  return parse_tpcap(read_text_file(path), path);
}

} // namespace mhs::parking
