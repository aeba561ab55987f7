// The extension module mhs._mhs: InputError, the generic search, and one submodule per domain.
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "bindings.hpp"

namespace mhs::python {

void check_range(const char* name, double value, double lo, double hi) {
  std::ostringstream m;
  if (std::isnan(value)) {
    m << name << ": nan is not a number";
  } else if (value < lo || value > hi) {
    m << name << ": " << value << " is out of range [" << lo << ", " << hi << "]";
  } else {
    return;
  }
  throw input_error(m.str());
}

mhs::planner_options make_planner_options(const std::string& planner, double w1, double w2,
                                          const py::object& time_limit,
                                          const py::object& max_expansions, double max_memory_gib,
                                          planner_offer offer) {
  mhs::planner_options o;
  const auto which = parse_planner(planner);
  if (!which || (*which == planner::bidirectional && !offer.bidirectional) ||
      (*which == planner::arastar && !offer.anytime))
    throw input_error("planner: '" + planner + "' is not one of astar, wastar, smha, imha" +
                      (offer.bidirectional ? ", bidirectional" : "") +
                      (offer.anytime ? ", arastar" : ""));
  o.which = *which;
  check_range("w1", w1, 1.0, 1e6);
  check_range("w2", w2, 1.0, 1e6);
  o.w1 = w1;
  o.w2 = w2;
  o.time_limit_s = 0;
  if (!time_limit.is_none()) {
    o.time_limit_s = time_limit.cast<double>();
    check_range("time_limit", o.time_limit_s, 0.0, 1e7);
  }
  if (!max_expansions.is_none()) {
    const auto n = max_expansions.cast<long long>();
    if (n < 1) throw input_error("max_expansions: " + std::to_string(n) + " is not positive");
    o.max_expansions = static_cast<std::uint64_t>(n);
  }
  check_range("max_memory", max_memory_gib, 1e-4, 1024);
  o.max_memory_gib = max_memory_gib;
  return o;
}

void set_anytime(mhs::planner_options& o, bool anytime, const std::string& schedule) {
  if (schedule != "round-robin" && schedule != "dts")
    throw input_error("schedule: '" + schedule + "' is not round-robin or dts");
  o.anytime = anytime;
  o.schedule = schedule == "dts" ? queue_schedule::dts : queue_schedule::round_robin;
}

py::list solutions_list(const std::vector<solution_record>& solutions) {
  py::list out;
  for (const auto& s : solutions) {
    py::dict d;
    d["time_ms"] = s.time_ms;
    d["cost"] = s.cost;
    d["bound"] = s.bound;
    d["expanded_states"] = s.expansions;
    out.append(d);
  }
  return out;
}

py::object telemetry_dict(const search_telemetry& t) {
  if (t.queues.empty()) return py::none();
  py::list samples;
  for (const auto& s : t.expansions_over_time) {
    py::dict d;
    d["time_ms"] = s.time_ms;
    d["expansions"] = s.expansions;
    d["h"] = s.h;
    samples.append(d);
  }
  py::dict d;
  d["queues"] = t.queues;
  d["sample_every"] = search_telemetry::sample_every;
  d["expansions_over_time"] = samples;
  d["path_queues"] = t.path_queues;
  return d;
}

} // namespace mhs::python

PYBIND11_MODULE(_mhs, m) {
  namespace py = pybind11;
  using namespace mhs::python;
  m.doc() = "The C++ engine of the mhs package (import mhs, not this).";
  py::register_exception<mhs::input_error>(m, "InputError", PyExc_ValueError);
  m.attr("InputError").attr("__doc__") =
      "Bad input: a malformed file or a bad argument. A subclass of ValueError; the message is "
      "the CLI's one-line error, naming the file (and line) and what is wrong.";
  add_search(m);
  auto parking = m.def_submodule("parking", "Automated parking: TPCAP cases, lots and sweeps.");
  add_parking(parking);
  auto grid = m.def_submodule("grid", "MovingAI grid maps and scenarios.");
  add_grid(grid);
  auto puzzle = m.def_submodule("puzzle", "Sliding-tile puzzles (Korf's instances).");
  add_puzzle(puzzle);
  auto lattice = m.def_submodule("lattice", "Mobile robots on a state lattice of motion primitives.");
  add_lattice(lattice);
  auto arm = m.def_submodule("arm", "Planar arms with any number of links (SBPL robarm files).");
  add_arm(arm);
}
