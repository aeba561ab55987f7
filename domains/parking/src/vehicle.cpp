#include "mhs/parking/vehicle.hpp"

#include <nlohmann/json.hpp>

#include "mhs/common/input_error.hpp"

namespace mhs::parking {

vehicle tpcap_vehicle() {
  return {};
}

vehicle leon_vehicle() {
  vehicle v;
  v.wheelbase = 2.630;
  v.front_overhang = 0.861;
  v.rear_overhang = 1.060;
  v.width = 1.816;
  const double outer_front_radius = 10.9 / 2;
  const double rear_axle_radius =
      std::sqrt(outer_front_radius * outer_front_radius - v.wheelbase * v.wheelbase) - v.width / 2;
  v.max_steer = std::atan(v.wheelbase / rear_axle_radius);
  return v;
}

vehicle load_vehicle(const std::string& name) {
  if (name == "tpcap") return tpcap_vehicle();
  if (name == "leon") return leon_vehicle();
  return parse_vehicle_json(read_text_file(name), name);
}

vehicle parse_vehicle_json(const std::string& text, const std::string& name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) { // parse errors, and number overflow (out_of_range)
    throw make_input_error(name, 0, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw make_input_error(name, 0, "expected a JSON object");
  vehicle v;
  const auto field = [&](const char* key, double& out, double lo, double hi) {
    if (!j.contains(key))
      throw make_input_error(name, 0, std::string("missing field '") + key + "'");
    if (!j[key].is_number())
      throw make_input_error(name, 0, std::string("field '") + key + "' is not a number");
    out = j[key].get<double>();
    if (!std::isfinite(out) || out < lo || out > hi)
      throw make_input_error(name, 0,
                             std::string("field '") + key + "' out of range [" +
                                 std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  field("wheelbase", v.wheelbase, 0.1, 20);
  field("front_overhang", v.front_overhang, 0, 10);
  field("rear_overhang", v.rear_overhang, 0, 10);
  field("width", v.width, 0.1, 10);
  field("max_steer", v.max_steer, 0.01, 1.5);
  return v;
}

} // namespace mhs::parking
