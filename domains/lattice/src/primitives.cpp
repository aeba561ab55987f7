#include "mhs/lattice/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string_view>

#include "mhs/common/input_error.hpp"
#include "mhs/common/line_reader.hpp"

namespace mhs::lattice {

namespace {
// SBPL's PI_CONST is this double to the last bit, so angle arithmetic (and costs) agree.
constexpr double pi = std::numbers::pi;
static_assert(pi == 3.141592653589793238462643383279502884);
} // namespace

int sbpl_cell_index(double x, double cell) {
  return x >= 0 ? static_cast<int>(x / cell) : static_cast<int>(x / cell) - 1;
}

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

/// Reads an SBPL .mprim file: the header, then each primitive.
class mprim_reader {
public:
  mprim_reader(const std::string& text, const std::string& name) : name_(name), in_(text, name) {}

  primitive_set read() {
    primitive_set s;
    s.source = name_;
    s.resolution = in_.number(in_.value("resolution_m"));
    if (!(s.resolution > 0)) in_.fail("resolution_m must be positive");
    if (in_.peek_key() == "min_turning_radius_m") s.min_turning_radius = in_.number(in_.value("min_turning_radius_m"));
    s.num_headings = static_cast<int>(in_.whole(in_.value("numberofangles"), 1, 1024));
    s.uniform_headings = in_.peek_key() != "angle";
    for (int k = 0; k < s.num_headings; ++k) {
      if (s.uniform_headings) {
        s.heading_angles.push_back(k * (2.0 * pi / s.num_headings));
        continue;
      }
      const auto v = in_.values("angle", 2); // "angle:K RADIANS"
      if (in_.whole(v[0], 0, s.num_headings - 1) != k) in_.fail("expected 'angle:" + std::to_string(k) + "'");
      s.heading_angles.push_back(in_.number(v[1]));
    }
    const long long total = in_.whole(in_.value("totalnumberofprimitives"), 1, 1 << 20);
    for (long long i = 0; i < total; ++i)
      s.primitives.push_back(read_primitive(s, i));
    if (!in_.at_end()) {
      in_.fields("");
      in_.fail("text after the last primitive");
    }
    check_coverage(s);
    for (auto& p : s.primitives)
      p.reverse = moves_backwards(p);
    return s;
  }

private:
  primitive read_primitive(const primitive_set& s, long long id) {
    primitive p;
    in_.whole(in_.value("primID"), 0, 1 << 20);
    p.line = in_.line();
    p.start_heading = static_cast<int>(in_.whole(in_.value("startangle_c"), 0, s.num_headings - 1));
    const auto end = in_.values("endpose_c", 3);
    p.dx = static_cast<int>(in_.integer(end[0], 1 << 20));
    p.dy = static_cast<int>(in_.integer(end[1], 1 << 20));
    const int n = s.num_headings;
    p.end_heading = static_cast<int>(((in_.integer(end[2], 1 << 20) % n) + n) % n);
    p.cost_mult = static_cast<int>(in_.whole(in_.value("additionalactioncostmult"), 1, 1000000));
    if (in_.peek_key() == "turning_radius") in_.number(in_.value("turning_radius"));
    const long long poses = in_.whole(in_.value("intermediateposes"), 1, 100000);
    for (long long k = 0; k < poses; ++k) {
      const auto f = in_.fields("an intermediate pose");
      if (f.size() != 3) in_.fail("an intermediate pose needs x y theta");
      p.poses.push_back({in_.number(f[0]), in_.number(f[1]), in_.number(f[2])});
    }
    // SBPL's own check: the last pose, placed at the start cell's centre, lies in the end cell
    // with the end heading.
    const double half = s.resolution / 2.0;
    const pose2& last = p.poses.back();
    if (sbpl_cell_index(half + last.x, s.resolution) != p.dx ||
        sbpl_cell_index(half + last.y, s.resolution) != p.dy || s.heading_of(last.theta) != p.end_heading)
      in_.fail("primitive " + std::to_string(id) + ": its last pose does not match endpose_c");
    return p;
  }

  std::string name_;
  line_reader in_;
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
