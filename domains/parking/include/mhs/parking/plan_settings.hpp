// The numeric settings of a parking plan, in one table: the name, the range a value must lie in,
// what it sets, and its help. `mhs plan` and `mhs bench sweep` make their flags from it (--NAME,
// with dashes) and the Python package its keyword arguments (NAME), so both accept the same
// values and reject the same ones.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "mhs/parking/environment.hpp"
#include "mhs/parking/planner.hpp"

namespace mhs::parking {

struct plan_setting {
  std::string_view name; ///< snake_case
  std::string_view help;
  double lo, hi;         ///< the accepted range, inclusive
  bool integral;         ///< a count: the value must be a whole number
  void (*set)(plan_options&, map_options&, double);
  double (*get)(const plan_options&, const map_options&);
};

/// Every numeric setting, in the order the CLI's help lists them.
const std::vector<plan_setting>& plan_settings();

/// Sets `name` to `value` after checking it against its range; throws mhs::input_error
/// "NAME: VALUE is out of range [LO, HI]" (or "is not a whole number", or "unknown setting").
void apply_plan_setting(plan_options& o, map_options& m, std::string_view name, double value);

/// Every option a plan is made with, as "planner=smha direction=automatic ... w1=2 w2=5 ...":
/// the numeric settings at full precision, then the switches. Equal texts, equal plans.
std::string describe_plan_settings(const plan_options& o, const map_options& m);

} // namespace mhs::parking
