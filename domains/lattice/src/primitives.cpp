#include "mhs/lattice/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string_view>

#include "mhs/common/input_error.hpp"

namespace mhs::lattice {

namespace {
// SBPL's constant, so angle arithmetic (and so costs) agree to the last bit.
constexpr double pi = 3.141592653589793238462643383279502884;
} // namespace

double normalize_angle(double a) {
  // SBPL's int cast of a / 2 pi, as trunc: the same value, and no overflow for huge angles.
  if (std::fabs(a) > 2 * pi) a = a - std::trunc(a / (2 * pi)) * 2 * pi;
  if (a < 0) a += 2 * pi;
  return a;
}

double min_unsigned_angle_diff(double a, double b) {
  a = normalize_angle(a);
  b = normalize_angle(b);
  double d = std::fabs(a - b);
  if (d > pi) d = std::fabs(d - 2 * pi);
  return d;
}

int primitive_set::heading_of(double theta) const {
  if (uniform_headings) {
    const double step = 2 * pi / num_headings;
    return static_cast<int>(normalize_angle(theta + step / 2.0) / (2 * pi) * num_headings) %
           num_headings;
  }
  const double t = normalize_angle(theta);
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < num_headings; ++k) {
    const double d = min_unsigned_angle_diff(t, heading_angles[k]);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

bool primitive_set::reversible() const {
  return std::all_of(primitives.begin(), primitives.end(), [&](const primitive& p) {
    return std::any_of(primitives.begin(), primitives.end(), [&](const primitive& q) {
      return q.start_heading == p.end_heading && q.dx == -p.dx && q.dy == -p.dy &&
             q.end_heading == p.start_heading;
    });
  });
}

void add_reverse_primitives(primitive_set& s) {
  std::vector<primitive> added;
  for (const auto& p : s.primitives) {
    if (p.reverse) continue;
    const int from = s.heading_of(s.heading_angles[static_cast<std::size_t>(p.start_heading)] + pi);
    const int to = s.heading_of(s.heading_angles[static_cast<std::size_t>(p.end_heading)] + pi);
    if (min_unsigned_angle_diff(s.heading_angles[static_cast<std::size_t>(from)],
                                s.heading_angles[static_cast<std::size_t>(p.start_heading)] + pi) > 1e-6)
      continue;
    primitive r = p;
    r.start_heading = from;
    r.end_heading = to;
    r.reverse = true;
    for (auto& q : r.poses)
      q.theta = normalize_angle(q.theta + pi);
    added.push_back(std::move(r));
  }
  s.primitives.insert(s.primitives.end(), added.begin(), added.end());
}

namespace {

/// Whether a primitive's first move goes against its start heading.
bool moves_backwards(const primitive& p) {
  for (std::size_t k = 1; k < p.poses.size(); ++k) {
    const double dx = p.poses[k].x - p.poses[0].x, dy = p.poses[k].y - p.poses[0].y;
    if (std::hypot(dx, dy) < 1e-9) continue;
    return dx * std::cos(p.poses[0].theta) + dy * std::sin(p.poses[0].theta) < 0;
  }
  return false;
}

/// SBPL's CONTXY2DISC.
int cont_to_disc(double x, double cell) {
  return x >= 0 ? static_cast<int>(x / cell) : static_cast<int>(x / cell) - 1;
}

void check_coverage(const primitive_set& s) {
  std::vector<int> per_heading(static_cast<std::size_t>(s.num_headings), 0);
  for (const auto& p : s.primitives)
    ++per_heading[static_cast<std::size_t>(p.start_heading)];
  for (int k = 0; k < s.num_headings; ++k)
    if (per_heading[static_cast<std::size_t>(k)] == 0)
      throw make_input_error(s.source, 0,
                             "no primitive starts at heading " + std::to_string(k) + " of " +
                                 std::to_string(s.num_headings) + ": the set must cover every heading");
}

/// Reads an SBPL .mprim file line by line.
class mprim_reader {
public:
  mprim_reader(const std::string& text, const std::string& name)
      : name_(name), lines_(split_lines(text)) {}

  primitive_set read() {
    primitive_set s;
    s.source = name_;
    s.resolution = positive(number(field("resolution_m")), "resolution_m");
    if (peek_key() == "min_turning_radius_m") s.min_turning_radius = number(field("min_turning_radius_m"));
    s.num_headings = static_cast<int>(count(field("numberofangles"), 1, 1024));
    if (peek_key().starts_with("angle")) {
      s.uniform_headings = false;
      for (int k = 0; k < s.num_headings; ++k) {
        const auto f = split_fields(next("angle:" + std::to_string(k)), ":");
        if (f.size() != 3 || f[0] != "angle" || f[1] != std::to_string(k))
          fail("expected 'angle:" + std::to_string(k) + " RADIANS'");
        s.heading_angles.push_back(number(f[2]));
      }
    } else {
      for (int k = 0; k < s.num_headings; ++k)
        s.heading_angles.push_back(k * (2.0 * pi / s.num_headings));
    }
    const long long total = count(field("totalnumberofprimitives"), 1, 1 << 20);
    for (long long i = 0; i < total; ++i)
      s.primitives.push_back(read_primitive(s, i));
    while (line_ < lines_.size() && split_fields(lines_[line_]).empty())
      ++line_;
    if (line_ < lines_.size()) fail("text after the last primitive");
    check_coverage(s);
    for (auto& p : s.primitives)
      p.reverse = moves_backwards(p);
    return s;
  }

private:
  primitive read_primitive(const primitive_set& s, long long id) {
    primitive p;
    p.line = line_ + 1;
    if (count(field("primID"), 0, 1 << 20) < 0) fail("bad primID");
    p.start_heading = static_cast<int>(count(field("startangle_c"), 0, s.num_headings - 1));
    const auto end = fields("endpose_c", 3);
    p.dx = integer(end[0]);
    p.dy = integer(end[1]);
    const int n = s.num_headings;
    p.end_heading = ((integer(end[2]) % n) + n) % n;
    p.cost_mult = static_cast<int>(count(field("additionalactioncostmult"), 1, 1000000));
    if (peek_key() == "turning_radius") number(field("turning_radius"));
    const long long poses = count(field("intermediateposes"), 1, 100000);
    for (long long k = 0; k < poses; ++k) {
      const auto f = split_fields(next("an intermediate pose"));
      if (f.size() != 3) fail("an intermediate pose needs x y theta");
      p.poses.push_back({number(f[0]), number(f[1]), number(f[2])});
    }
    // SBPL's own check: the last pose, placed at the start cell's centre, lies in the end cell
    // with the end heading.
    const double half = s.resolution / 2.0;
    const pose2& last = p.poses.back();
    if (cont_to_disc(half + last.x, s.resolution) != p.dx ||
        cont_to_disc(half + last.y, s.resolution) != p.dy ||
        s.heading_of(last.theta) != p.end_heading)
      throw make_input_error(name_, line_, "primitive " + std::to_string(id) +
                                               ": its last pose does not match endpose_c");
    return p;
  }

  [[noreturn]] void fail(const std::string& msg) const {
    throw make_input_error(name_, std::min(line_, lines_.size()), msg);
  }
  std::string_view next(const std::string& what) {
    while (line_ < lines_.size() && split_fields(lines_[line_]).empty())
      ++line_;
    if (line_ >= lines_.size()) {
      line_ = lines_.size();
      fail("truncated file: expected " + what);
    }
    return lines_[line_++];
  }
  std::string_view peek_key() const {
    std::size_t i = line_;
    while (i < lines_.size() && split_fields(lines_[i]).empty())
      ++i;
    if (i >= lines_.size()) return {};
    const auto f = split_fields(lines_[i], ":");
    return f.empty() ? std::string_view{} : f[0];
  }
  std::vector<std::string_view> fields(const std::string& key, std::size_t n) {
    const std::string_view line = next("'" + key + ":'");
    const auto colon = line.find(':');
    const auto k = split_fields(line.substr(0, colon));
    if (colon == std::string_view::npos || k.size() != 1 || k[0] != key)
      fail("expected '" + key + ":'");
    auto f = split_fields(line.substr(colon + 1));
    if (f.size() != n) fail("'" + key + ":' needs " + std::to_string(n) + " value(s)");
    return f;
  }
  std::string_view field(const std::string& key) { return fields(key, 1)[0]; }
  double number(std::string_view t) {
    const auto v = parse_double(t);
    if (!v) fail("'" + std::string(t) + "' is not a finite number");
    return *v;
  }
  double positive(double v, const char* what) {
    if (!(v > 0)) fail(std::string(what) + " must be positive");
    return v;
  }
  int integer(std::string_view t) {
    long long v = 0;
    const bool neg = !t.empty() && t[0] == '-';
    const auto c = parse_count(neg ? t.substr(1) : t);
    if (!c || *c > 1000000) fail("'" + std::string(t) + "' is not an integer");
    v = neg ? -*c : *c;
    return static_cast<int>(v);
  }
  long long count(std::string_view t, long long lo, long long hi) {
    const auto c = parse_count(t);
    if (!c || *c < lo || *c > hi)
      fail("'" + std::string(t) + "' must be a whole number in [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
    return *c;
  }

  std::string name_;
  std::vector<std::string_view> lines_;
  std::size_t line_ = 0;
};

std::size_t line_of_offset(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

} // namespace

primitive_set parse_mprim(const std::string& text, const std::string& name) {
  return mprim_reader(text, name).read();
}

primitive_set parse_nav2_lattice(const std::string& text, const std::string& name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw make_input_error(name, line_of_offset(text, e.byte > 0 ? e.byte - 1 : 0),
                           "not valid JSON");
  } catch (const nlohmann::json::exception&) { // a number too large for a double
    throw make_input_error(name, 0, "not valid JSON: a number out of range");
  }
  primitive_set s;
  s.source = name;
  try {
    const auto& meta = j.at("lattice_metadata");
    s.motion_model = meta.at("motion_model").get<std::string>();
    if (s.motion_model != "diff" && s.motion_model != "omni" && s.motion_model != "ackermann")
      throw make_input_error(name, 0, "motion_model must be diff, omni or ackermann");
    s.resolution = meta.at("grid_resolution").get<double>();
    if (!(s.resolution > 0) || !std::isfinite(s.resolution))
      throw make_input_error(name, 0, "grid_resolution must be positive");
    s.min_turning_radius = meta.at("turning_radius").get<double>();
    s.num_headings = meta.at("num_of_headings").get<int>();
    if (s.num_headings < 1 || s.num_headings > 1024)
      throw make_input_error(name, 0, "num_of_headings must be in [1, 1024]");
    s.heading_angles = meta.at("heading_angles").get<std::vector<double>>();
    if (static_cast<int>(s.heading_angles.size()) != s.num_headings)
      throw make_input_error(name, 0, "heading_angles has " + std::to_string(s.heading_angles.size()) +
                                          " angles, num_of_headings says " + std::to_string(s.num_headings));
    s.uniform_headings = false;
    for (double& a : s.heading_angles) {
      if (!std::isfinite(a)) throw make_input_error(name, 0, "heading_angles must be finite");
      a = normalize_angle(a);
    }
    std::size_t id = 0;
    for (const auto& jp : j.at("primitives")) {
      primitive p;
      p.start_heading = jp.at("start_angle_index").get<int>();
      p.end_heading = jp.at("end_angle_index").get<int>();
      const std::string which = "primitive " + std::to_string(id++);
      if (p.start_heading < 0 || p.start_heading >= s.num_headings || p.end_heading < 0 ||
          p.end_heading >= s.num_headings)
        throw make_input_error(name, 0, which + ": angle index out of range");
      p.poses.push_back({0.0, 0.0, s.heading_angles[static_cast<std::size_t>(p.start_heading)]});
      for (const auto& q : jp.at("poses")) {
        const auto v = q.get<std::vector<double>>();
        if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
          throw make_input_error(name, 0, which + ": a pose must be [x, y, yaw], finite");
        p.poses.push_back({v[0], v[1], v[2]});
      }
      if (p.poses.size() < 2) throw make_input_error(name, 0, which + ": no poses");
      const pose2& last = p.poses.back();
      p.dx = static_cast<int>(std::lround(last.x / s.resolution));
      p.dy = static_cast<int>(std::lround(last.y / s.resolution));
      // Nav2's primitives end on the lattice: within a small fraction of a cell of a centre.
      if (std::fabs(last.x - p.dx * s.resolution) > 0.05 * s.resolution ||
          std::fabs(last.y - p.dy * s.resolution) > 0.05 * s.resolution ||
          min_unsigned_angle_diff(last.theta, s.heading_angles[static_cast<std::size_t>(p.end_heading)]) > 1e-3)
        throw make_input_error(name, 0, which + ": its last pose is not on the lattice at its end angle");
      s.primitives.push_back(std::move(p));
    }
  } catch (const nlohmann::json::exception& e) {
    throw make_input_error(name, 0, std::string("bad lattice file: ") + e.what());
  }
  if (s.primitives.empty()) throw make_input_error(name, 0, "no primitives");
  check_coverage(s);
  return s;
}

primitive_set load_primitives(const std::string& path) {
  const std::string text = read_text_file(path);
  if (path.size() >= 5 && path.substr(path.size() - 5) == ".json") return parse_nav2_lattice(text, path);
  return parse_mprim(text, path);
}

} // namespace mhs::lattice
