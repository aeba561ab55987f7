// mhs.puzzle: sliding-tile instances, solved as `mhs puzzle` solves them.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mhs/puzzle/instance_solver.hpp"
#include "mhs/puzzle/instances.hpp"

namespace mhs::python {

namespace {

using mhs::puzzle::puzzle_instance;

py::list solve(const std::vector<puzzle_instance>& instances, const std::string& planner,
               double w1, double w2, const py::object& time_limit, const py::object& max_expansions,
               double max_memory, bool anytime, const std::string& schedule) {
  planner_options o =
      make_planner_options(planner, w1, w2, time_limit, max_expansions, max_memory, {true, true});
  set_anytime(o, anytime, schedule);
  const auto results = run_without_gil([&](run_control& control) {
    o.cancel = &control.cancel();
    std::vector<mhs::puzzle::instance_result> out;
    for (const auto& inst : instances) {
      if (control.failed()) break;
      out.push_back(mhs::puzzle::solve_instance(inst, o));
    }
    return out;
  });
  py::list rows;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& [r, moves, parity] = results[i];
    py::dict row;
    row["id"] = instances[i].id;
    row["status"] = std::string(to_string(r.status));
    row["stopped_by"] = std::string(to_string(r.stats.stopped_by));
    row["cost"] = r.solved() ? py::object(py::int_(r.cost)) : py::none();
    row["optimal"] = instances[i].optimal >= 0 ? py::object(py::int_(instances[i].optimal)) : py::none();
    row["bound"] = r.solved() ? py::object(py::float_(bound_of(o, r))) : py::none();
    row["solutions"] = solutions_list(r.solutions);
    row["expansions"] = r.stats.expansions;
    row["time_ms"] = r.stats.time_ms;
    row["moves"] = moves;
    row["unsolvable_parity"] = parity;
    rows.append(row);
  }
  return rows;
}

} // namespace

void add_puzzle(py::module_& m) {
  py::class_<puzzle_instance>(m, "Instance", "A sliding-tile instance (row-major tiles, 0 the blank).")
      .def(py::init([](const std::vector<int>& tiles, int id) {
             std::string line;
             for (const int t : tiles)
               line += std::to_string(t) + " ";
             auto parsed = mhs::puzzle::parse_instances(line, "Instance");
             parsed.front().id = id;
             return parsed.front();
           }),
           py::arg("tiles"), py::arg("id") = 1, "Checked as a file's line is (3x3, 4x4 or 5x5).")
      .def_readonly("id", &puzzle_instance::id)
      .def_readonly("optimal", &puzzle_instance::optimal, "the published optimum, or -1")
      .def_readonly("ida_nodes", &puzzle_instance::ida_nodes, "Korf's IDA* node count, or -1")
      .def_readonly("n", &puzzle_instance::n)
      .def_readonly("tiles", &puzzle_instance::tiles)
      .def_readonly("line", &puzzle_instance::line);
  m.def("load", &mhs::puzzle::load_instances, py::arg("path"),
        "Reads instances: Korf's layout or one board per line. Raises mhs.InputError.");
  m.def("parse", &mhs::puzzle::parse_instances, py::arg("text"), py::arg("name") = "<text>");
  m.def("solve", &solve, py::arg("instances"), py::kw_only(), py::arg("planner") = "astar",
        py::arg("w1") = 1.0, py::arg("w2") = 1.0, py::arg("time_limit") = 10.0,
        py::arg("max_expansions") = py::none(), py::arg("max_memory") = 4.0,
        py::arg("anytime") = false, py::arg("schedule") = "round-robin",
        R"(Solves instances as `mhs puzzle` does: A* with the Manhattan distance, SMHA*/IMHA* with
linear conflict and Manhattan plus misplaced tiles as inadmissible queues, or bidirectional A*.
planner adds arastar; anytime and schedule as in mhs.grid.solve.
Returns one dict per instance: id, status, stopped_by, cost, optimal, bound, solutions,
expansions, time_ms, moves (of the blank, U/D/L/R), unsolvable_parity.)");
}

} // namespace mhs::python
