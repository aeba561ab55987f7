// The car: a bicycle model with its reference point at the rear-axle centre, and its footprint
// rectangle. Presets: `tpcap` (the TPCAP competition car) and `leon` (SEAT Leon ST); or a JSON
// file with the same five fields. R_min = wheelbase / tan(max_steer).
#pragma once

#include <cmath>
#include <string>

namespace mhs::parking {

struct vehicle {
  double wheelbase = 2.8;
  double front_overhang = 0.96;
  double rear_overhang = 0.929;
  double width = 1.942;
  double max_steer = 0.75; ///< radians

  double length() const { return wheelbase + front_overhang + rear_overhang; }
  double min_turning_radius() const { return wheelbase / std::tan(max_steer); }
  /// Footprint in the vehicle frame: x in [-rear_overhang, wheelbase + front_overhang].
  double front() const { return wheelbase + front_overhang; }
  double rear() const { return -rear_overhang; }
  double half_width() const { return width / 2; }
};

/// The TPCAP organiser's car (0.75 rad max steer, R_min = 3.006 m).
vehicle tpcap_vehicle();

/// SEAT Leon ST: wheelbase 2.630, length 4.551, width 1.816, overhangs 0.861 / 1.060, and a
/// 10.9 m turning circle. The circle is the kerb-to-kerb diameter traced by the outer front
/// wheel; taking the track as the body width, the rear-axle centre then turns on
/// R = sqrt(5.45^2 - L^2) - width/2 = 3.865 m, so max_steer = atan(L / R) = 0.5974 rad.
vehicle leon_vehicle();

/// "tpcap", "leon", or the path of a JSON file {"wheelbase":…, "front_overhang":…,
/// "rear_overhang":…, "width":…, "max_steer":…}. Throws mhs::input_error on bad input.
vehicle load_vehicle(const std::string& name_or_path);
/// Parses the JSON text of a vehicle file; `name` is used in error messages.
vehicle parse_vehicle_json(const std::string& text, const std::string& name);

} // namespace mhs::parking
