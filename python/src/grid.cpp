// mhs.grid: MovingAI maps and scenarios, solved as `mhs grid` solves them.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/grid/scenario_solver.hpp"

namespace mhs::python {

namespace {

using mhs::grid::grid_map;
using mhs::grid::scenario;

py::list solve(const grid_map& map, const std::vector<scenario>& scenarios,
               const std::string& planner, double w1, double w2, const py::object& time_limit,
               const py::object& max_expansions, double max_memory, int pivots, bool anytime,
               const std::string& schedule) {
  planner_options o =
      make_planner_options(planner, w1, w2, time_limit, max_expansions, max_memory, {true, true});
  set_anytime(o, anytime, schedule);
  check_range("pivots", pivots, 1, 64);
  for (const auto& s : scenarios)
    if (!map.free(s.start_x, s.start_y) || !map.free(s.goal_x, s.goal_y))
      throw input_error("scenario line " + std::to_string(s.line) +
                        ": the start or goal is not a free cell of this map");
  struct solved {
    search_result<std::uint32_t, double> r;
    std::vector<std::pair<int, int>> path;
    bool within = false;
  };
  const auto results = run_without_gil([&](run_control& control) {
    o.cancel = &control.cancel();
    const mhs::grid::scenario_solver solver(map, o, pivots);
    std::vector<solved> out;
    for (const auto& s : scenarios) {
      if (control.failed()) break;
      solved one{solver.solve(s), {}, false};
      for (const auto c : one.r.path)
        one.path.push_back(solver.xy(c));
      one.within = one.r.solved() && solver.within_bound(one.r.cost, s.optimal, bound_of(o, one.r));
      out.push_back(std::move(one));
    }
    return out;
  });
  py::list rows;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& [r, path, within] = results[i];
    py::dict row;
    row["index"] = i;
    row["status"] = std::string(to_string(r.status));
    row["cost"] = r.solved() ? py::object(py::float_(r.cost)) : py::none();
    row["optimal"] = scenarios[i].optimal;
    row["within_bound"] = within;
    row["bound"] = r.solved() ? py::object(py::float_(bound_of(o, r))) : py::none();
    row["solutions"] = solutions_list(r.solutions);
    row["expansions"] = r.stats.expansions;
    row["time_us"] = r.stats.time_ms * 1000.0;
    row["path"] = path;
    rows.append(row);
  }
  return rows;
}

} // namespace

void add_grid(py::module_& m) {
  py::class_<grid_map>(m, "GridMap", "An octile map; (0, 0) is the upper-left cell, x the column.")
      .def_readonly("width", &grid_map::width)
      .def_readonly("height", &grid_map::height)
      .def_property_readonly(
          "passable",
          [](const grid_map& g) {
            py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(g.height),
                                         static_cast<py::ssize_t>(g.width)});
            std::copy(g.passable.begin(), g.passable.end(), a.mutable_data());
            return a;
          },
          "(height, width) array, 1 where free")
      .def("free", &grid_map::free, py::arg("x"), py::arg("y"))
      .def("__repr__", [](const grid_map& g) {
        return "GridMap(" + std::to_string(g.width) + " x " + std::to_string(g.height) + ")";
      });
  py::class_<scenario>(m, "GridScenario", "One line of a MovingAI .scen file.")
      .def_readonly("bucket", &scenario::bucket)
      .def_readonly("map", &scenario::map)
      .def_property_readonly("start", [](const scenario& s) { return py::make_tuple(s.start_x, s.start_y); })
      .def_property_readonly("goal", [](const scenario& s) { return py::make_tuple(s.goal_x, s.goal_y); })
      .def_readonly("optimal", &scenario::optimal)
      .def_readonly("line", &scenario::line);
  m.def("load_map", &mhs::grid::load_movingai_map, py::arg("path"),
        "Reads a MovingAI .map file. Raises mhs.InputError naming the file and line.");
  m.def("parse_map", &mhs::grid::parse_movingai_map, py::arg("text"), py::arg("name") = "<text>");
  m.def(
      "load_scen",
      [](const std::string& path, const grid_map* map) {
        return mhs::grid::load_movingai_scen(path, map);
      },
      py::arg("path"), py::arg("map") = nullptr,
      "Reads a MovingAI .scen file; with `map`, checks every line against it.");
  m.def("solve", &solve, py::arg("map"), py::arg("scenarios"), py::kw_only(),
        py::arg("planner") = "astar", py::arg("w1") = 1.0, py::arg("w2") = 1.0,
        py::arg("time_limit") = 10.0, py::arg("max_expansions") = py::none(),
        py::arg("max_memory") = 4.0, py::arg("pivots") = 4, py::arg("anytime") = false,
        py::arg("schedule") = "round-robin",
        R"(Solves scenarios on the 8-connected map (no corner cutting), as `mhs grid` does.

planner: astar | wastar (weight w1*w2) | smha | imha | bidirectional (weight w1) | arastar
(ARA* from w1*w2). anytime: wastar runs as ARA*, smha as anytime SMHA*, improving until the time
limit. schedule: "round-robin" | "dts", SMHA*/IMHA*'s choice of queue.
Returns one dict per scenario: index, status, cost (None unless solved), optimal, bound (proven
for the cost), within_bound (the cost lies within [optimal, bound * optimal]), solutions (an
anytime search's, each with time_ms, cost, bound, expanded_states), expansions, time_us,
path [(x, y), ...].)");
}

} // namespace mhs::python
