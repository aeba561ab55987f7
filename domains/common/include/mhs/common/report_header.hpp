// The fields every plan's JSON opens with, for every domain: status, then error, stopped_by and
// proof where set, then the planner; the list of an anytime search's solutions; and the
// telemetry. Json is nlohmann's ordered_json, left a parameter so that this header needs no JSON
// library of its own.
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

/// An anytime search's solutions (search/result.hpp's solution_record), as the plans' JSON lists
/// them; nothing for a search that is not anytime.
template <class Json, class Solutions> void write_solutions(Json& j, const Solutions& solutions) {
  if (solutions.empty()) return;
  auto list = Json::array();
  for (const auto& s : solutions)
    list.push_back({{"time_ms", s.time_ms},
                    {"cost", s.cost},
                    {"bound", s.bound},
                    {"expanded_states", s.expansions}});
  j["solutions"] = std::move(list);
}

/// A search's telemetry (search/telemetry.hpp's search_telemetry), as the plans' JSON writes it;
/// nothing when it was not recorded.
template <class Json, class Telemetry> void write_telemetry(Json& j, const Telemetry& t) {
  if (t.queues.empty()) return;
  auto samples = Json::array();
  for (const auto& s : t.expansions_over_time)
    samples.push_back({{"time_ms", s.time_ms}, {"expansions", s.expansions}, {"h", s.h}});
  j["telemetry"] = {{"queues", t.queues},
                    {"sample_every", Telemetry::sample_every},
                    {"expansions_over_time", std::move(samples)},
                    {"path_queues", t.path_queues}};
}

} // namespace mhs
