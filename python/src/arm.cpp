// mhs.arm: a planar N-link arm (SBPL robarm files), planned as `mhs arm` plans it.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "mhs/arm/arm_planner.hpp"
#include "mhs/arm/report.hpp"

namespace mhs::python {

namespace {

using namespace mhs::arm;

struct arm_plan {
  arm::plan_result result;
  std::shared_ptr<arm_environment> env;
  std::string planner;
};

arm_plan plan_arm(const std::string& env_path, const std::string& planner, double w1, double w2,
                  const py::object& time_limit, const py::object& max_expansions,
                  double max_memory, bool anytime, const std::string& schedule, bool telemetry) {
  planner_options o = make_planner_options(planner, w1, w2, time_limit, max_expansions, max_memory,
                                           {.anytime = true});
  set_anytime(o, anytime, schedule);
  arm_plan out;
  out.env = std::make_shared<arm_environment>(load_robarm(env_path));
  out.planner = std::string(planner_name(o.which));
  out.result = run_without_gil([&](run_control& control) {
    o.cancel = &control.cancel();
    plan_request req = request_for(o);
    req.record_telemetry = telemetry;
    return arm::plan(*out.env, req);
  });
  return out;
}

/// An optional part of the plan as its JSON object in Python, or None.
template <class Part, class Json> py::object part_dict(const std::optional<Part>& part, Json (*to_json)(const Part&)) {
  return part ? to_python(to_json(*part)) : py::none();
}

} // namespace

void add_arm(py::module_& m) {
  py::class_<arm_plan>(m, "Plan", "An arm plan, with the fields of `mhs arm --json`.")
      .def_property_readonly("status", [](const arm_plan& p) { return p.result.status; })
      .def_property_readonly("error", [](const arm_plan& p) { return p.result.error; })
      .def_property_readonly("stopped_by", [](const arm_plan& p) { return p.result.stopped_by; })
      .def_property_readonly("proof", [](const arm_plan& p) { return p.result.proof; })
      .def_property_readonly(
          "cost", [](const arm_plan& p) { return p.result.cost; }, "joint steps")
      .def_property_readonly("bound", [](const arm_plan& p) { return p.result.bound; })
      .def_property_readonly(
          "solutions", [](const arm_plan& p) { return solutions_list(p.result.solutions); },
          "anytime plans: each solution's time_ms, cost, bound and expanded_states")
      .def_property_readonly(
          "race",
          [](const arm_plan& p) { return part_dict(p.result.race, &race_json<nlohmann::ordered_json>); },
          "SMHA* and IMHA* without anytime: the search raced beside the one asked for, and "
          "which won (the JSON's race); None otherwise")
      .def_property_readonly(
          "trees",
          [](const arm_plan& p) { return part_dict(p.result.trees, &trees_json<nlohmann::ordered_json>); },
          "when the race ran out of its share of the time: what the trees from both ends did "
          "(samples, nodes, found; the JSON's trees); None otherwise")
      .def_property_readonly(
          "telemetry", [](const arm_plan& p) { return telemetry_dict(p.result.telemetry); },
          "with telemetry=True, the JSON's telemetry; None otherwise")
      .def_property_readonly(
          "path",
          [](const arm_plan& p) {
            const auto& path = p.result.path;
            const std::size_t links = p.env->link_lengths.size();
            py::array_t<double> a(
                {static_cast<py::ssize_t>(path.size()), static_cast<py::ssize_t>(links)});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < path.size(); ++i)
              for (std::size_t j = 0; j < links; ++j)
                v(i, j) = path[i][j];
            return a;
          },
          "(N, links) absolute joint angles, radians, start first")
      .def_property_readonly("links", [](const arm_plan& p) { return p.env->link_lengths; })
      .def_property_readonly("expanded_states",
                             [](const arm_plan& p) { return p.result.expanded_states; })
      .def_property_readonly("time_ms", [](const arm_plan& p) { return p.result.time_ms; })
      .def_property_readonly(
          "kpis", [](const arm_plan& p) { return outcome_kpis(p.result); },
          "the JSON's kpis: expanded_states, generated_states, time_ms, expansions_per_queue, "
          "nodes, peak_memory_bytes")
      .def(
          "to_json", [](const arm_plan& p) { return plan_json(p.result, *p.env, p.planner); },
          "The JSON text `mhs arm --json` writes.")
      .def("to_svg", [](const arm_plan& p) { return plan_svg(p.result, *p.env, p.planner); });
  m.def("plan", &plan_arm, py::arg("env"), py::kw_only(), py::arg("planner") = "smha",
        py::arg("w1") = default_w1, py::arg("w2") = default_w2, py::arg("time_limit") = 10.0,
        py::arg("max_expansions") = py::none(), py::arg("max_memory") = 4.0,
        py::arg("anytime") = false, py::arg("schedule") = "round-robin",
        py::arg("telemetry") = false,
        "Plans an arm to its end-effector goal cell, as `mhs arm` does (SBPL robarm .cfg). "
        "planner: astar | wastar | smha | imha | arastar. anytime, schedule and telemetry as in "
        "mhs.lattice.plan.");
}

} // namespace mhs::python
