// The fields every plan's JSON opens with, for every domain: status, then error, stopped_by and
// proof where set, then the planner. Json is nlohmann's ordered_json, left a parameter so that
// this header needs no JSON library of its own.
#pragma once

#include <string>

namespace mhs {

template <class Json, class Result>
void write_plan_header(Json& j, const Result& r, const std::string& planner) {
  j["status"] = r.status;
  if (!r.error.empty()) j["error"] = r.error;
  if (!r.stopped_by.empty()) j["stopped_by"] = r.stopped_by;
  if (!r.proof.empty()) j["proof"] = r.proof;
  j["planner"] = planner;
}

} // namespace mhs
