// mhs.search: the C++ engines over a problem written in Python. Python states are given dense ids
// when first seen; at that moment the goal test and every heuristic are asked once, and the
// answers cached, so the engine works on integers and the GIL is taken once per expansion, around
// the successors callback (the lookups of the cached values need no Python).
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"

namespace mhs::python {

namespace {

class python_problem {
public:
  using state_type = std::uint32_t;
  using key_type = std::uint32_t;
  using cost_type = double;

  python_problem(py::object successors, py::object is_goal, std::vector<py::object> heuristics,
                 run_control& control)
      : successors_(std::move(successors)), is_goal_(std::move(is_goal)),
        heuristics_(std::move(heuristics)), control_(&control) {}

  key_type key(state_type s) const { return s; }

  template <class Sink> void successors(state_type s, Sink&& sink) const {
    edges_.clear();
    call_python(*control_, 0, [&] {
      expand(s);
      return 0;
    });
    if (control_->failed()) return; // the search stops at its next check
    for (const auto& [next, cost] : edges_)
      sink(next, cost);
  }

  /// The id of a state, asking the goal test and the heuristics about it when it is new. GIL held.
  state_type intern(const py::handle& state) const {
    PyObject* found = PyDict_GetItemWithError(ids_.ptr(), state.ptr());
    if (found) return static_cast<state_type>(PyLong_AsUnsignedLong(found));
    if (PyErr_Occurred()) throw py::error_already_set(); // an unhashable state
    const auto id = static_cast<state_type>(states_.size());
    ids_[state] = id;
    states_.push_back(py::reinterpret_borrow<py::object>(state));
    goal_.push_back(is_goal_(state).cast<bool>() ? 1 : 0);
    for (std::size_t i = 0; i < heuristics_.size(); ++i) {
      const double v = heuristics_[i](state).cast<double>();
      if (std::isnan(v))
        throw input_error((i == 0 ? std::string("anchor") : "heuristics[" + std::to_string(i - 1) + "]") +
                          ": returned nan for state " + std::string(py::repr(state)));
      h_.push_back(v);
    }
    return id;
  }

  double h(state_type s, std::size_t i) const { return h_[s * heuristics_.size() + i]; }
  bool goal(state_type s) const { return goal_[s] != 0; }
  const py::object& state(state_type s) const { return states_[s]; }

private:
  void expand(state_type s) const {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    const py::object items = successors_(states_[s]);
    for (const py::handle item : py::iter(items)) {
      if (!PySequence_Check(item.ptr()) || PySequence_Size(item.ptr()) != 2)
        throw input_error("successors: expected (next_state, cost) pairs, got " +
                          std::string(py::repr(item)));
      const py::sequence pair = py::reinterpret_borrow<py::sequence>(item);
      const double cost = pair[1].cast<double>();
      if (!(cost >= 0) || !std::isfinite(cost))
        throw input_error("successors: the cost " + std::string(py::repr(pair[1])) + " from " +
                          std::string(py::repr(states_[s])) + " is not finite and >= 0");
      edges_.emplace_back(intern(pair[0]), cost);
    }
  }

  py::object successors_, is_goal_;
  std::vector<py::object> heuristics_; ///< the anchor first
  run_control* control_;
  mutable py::dict ids_;
  mutable std::vector<py::object> states_;
  mutable std::vector<std::uint8_t> goal_;
  mutable std::vector<double> h_;
  mutable std::vector<std::pair<state_type, double>> edges_;
};

/// Heuristic i (0 the anchor) of a python_problem, read from its cache.
struct cached_heuristic {
  const python_problem* problem;
  std::size_t index;
  double operator()(std::uint32_t s) const { return problem->h(s, index); }
};

struct search_run {
  search_result<std::uint32_t, double> result;
  double bound = 1;
};

template <std::size_t... I>
search_result<std::uint32_t, double> run_with(const mhs::planner_options& o, const python_problem& p,
                                              std::uint32_t start, std::index_sequence<I...>) {
  const auto is_goal = [&p](std::uint32_t s) { return p.goal(s); };
  return run_planner(o, p, start, is_goal, cached_heuristic{&p, 0},
                     std::tuple{cached_heuristic{&p, I + 1}...});
}

constexpr std::size_t max_heuristics = 8;

search_result<std::uint32_t, double> dispatch(const mhs::planner_options& o, const python_problem& p,
                                              std::uint32_t start, std::size_t n) {
  switch (n) {
  case 0: return run_with(o, p, start, std::make_index_sequence<0>{});
  case 1: return run_with(o, p, start, std::make_index_sequence<1>{});
  case 2: return run_with(o, p, start, std::make_index_sequence<2>{});
  case 3: return run_with(o, p, start, std::make_index_sequence<3>{});
  case 4: return run_with(o, p, start, std::make_index_sequence<4>{});
  case 5: return run_with(o, p, start, std::make_index_sequence<5>{});
  case 6: return run_with(o, p, start, std::make_index_sequence<6>{});
  case 7: return run_with(o, p, start, std::make_index_sequence<7>{});
  default: return run_with(o, p, start, std::make_index_sequence<8>{});
  }
}

/// What mhs.search returns.
struct python_result {
  std::string status, stopped_by;
  py::list path;
  double cost = 0, bound = 1, time_ms = 0;
  std::uint64_t expansions = 0, generated = 0, iterations = 0;
  std::vector<std::uint64_t> expansions_per_queue;
  std::size_t nodes = 0;
  py::list solutions;
};

python_result search(const py::object& start, const py::object& successors,
                     const py::object& is_goal, const py::object& anchor,
                     const std::vector<py::object>& heuristics, const std::string& planner,
                     double w1, double w2, const py::object& time_limit,
                     const py::object& max_expansions, double max_memory, bool anytime,
                     const std::string& schedule) {
  for (const auto& [name, f] : {std::pair{"successors", successors}, std::pair{"is_goal", is_goal},
                                std::pair{"anchor", anchor}})
    if (!PyCallable_Check(f.ptr())) throw input_error(std::string(name) + ": not callable");
  for (std::size_t i = 0; i < heuristics.size(); ++i)
    if (!PyCallable_Check(heuristics[i].ptr()))
      throw input_error("heuristics[" + std::to_string(i) + "]: not callable");
  mhs::planner_options o =
      make_planner_options(planner, w1, w2, time_limit, max_expansions, max_memory, {false, true});
  set_anytime(o, anytime, schedule);
  if ((o.which == planner::smha || o.which == planner::imha) && heuristics.empty())
    throw input_error("heuristics: " + planner + " needs at least one inadmissible heuristic");
  if (heuristics.size() > max_heuristics)
    throw input_error("heuristics: at most " + std::to_string(max_heuristics) + ", got " +
                      std::to_string(heuristics.size()));
  const bool multi = o.which == planner::smha || o.which == planner::imha;
  std::vector<py::object> all{anchor};
  if (multi) all.insert(all.end(), heuristics.begin(), heuristics.end());

  run_control control;
  o.cancel = &control.cancel();
  const python_problem problem(successors, is_goal, std::move(all), control);
  const std::uint32_t first = problem.intern(start);
  search_result<std::uint32_t, double> r;
  {
    py::gil_scoped_release no_gil;
    r = dispatch(o, problem, first, multi ? heuristics.size() : 0);
  }
  control.rethrow_failure();
  python_result out;
  out.status = std::string(to_string(r.status));
  out.stopped_by = std::string(to_string(r.stats.stopped_by));
  for (const auto s : r.path)
    out.path.append(problem.state(s));
  out.cost = r.cost;
  out.bound = bound_of(o, r);
  out.solutions = solutions_list(r.solutions);
  out.time_ms = r.stats.time_ms;
  out.expansions = r.stats.expansions;
  out.generated = r.stats.generated;
  out.iterations = r.stats.iterations;
  out.expansions_per_queue = r.stats.expansions_per_queue;
  out.nodes = r.stats.nodes;
  return out;
}

} // namespace

void add_search(py::module_& m) {
  py::class_<python_result>(m, "SearchResult", "What mhs.search returns.")
      .def_readonly("status", &python_result::status, "solved | no_solution | stopped")
      .def_readonly("stopped_by", &python_result::stopped_by,
                    "for stopped: time_limit | expansion_limit | memory_limit | cancelled")
      .def_readonly("path", &python_result::path, "the states, start first (empty unless solved)")
      .def_readonly("cost", &python_result::cost, "the sum of the path's edge costs")
      .def_readonly("bound", &python_result::bound,
                    "the planner's guarantee: cost <= bound * optimal (with a consistent anchor)")
      .def_readonly("expansions", &python_result::expansions, "states expanded")
      .def_readonly("expansions_per_queue", &python_result::expansions_per_queue,
                    "expansions by each queue, the anchor's first")
      .def_readonly("generated", &python_result::generated, "successors produced")
      .def_readonly("iterations", &python_result::iterations, "queue pops, discarded ones too")
      .def_readonly("nodes", &python_result::nodes, "search nodes allocated")
      .def_readonly("solutions", &python_result::solutions,
                    "an anytime search's solutions: dicts of time_ms, cost, bound, expanded_states")
      .def_readonly("time_ms", &python_result::time_ms, "the search's time, milliseconds")
      .def_property_readonly("solved", [](const python_result& r) { return r.status == "solved"; })
      .def("__repr__", [](const python_result& r) {
        return "SearchResult(status='" + r.status + "', cost=" + std::to_string(r.cost) +
               ", expansions=" + std::to_string(r.expansions) + ")";
      });
  m.def("search", &search, py::arg("start"), py::arg("successors"), py::arg("is_goal"),
        py::arg("anchor"), py::arg("heuristics") = std::vector<py::object>{},
        py::arg("planner") = "astar", py::arg("w1") = 1.0, py::arg("w2") = 1.0,
        py::arg("time_limit") = py::none(), py::arg("max_expansions") = py::none(),
        py::arg("max_memory") = 4.0, py::arg("anytime") = false,
        py::arg("schedule") = "round-robin",
        R"(Searches a problem written in Python with the C++ engines.

start: the start state, any hashable object (states that compare equal are one node).
successors(state) -> iterable of (next_state, cost): costs finite and >= 0.
is_goal(state) -> bool.
anchor(state) -> float: the anchor heuristic. A* returns the optimum when it is consistent.
heuristics: inadmissible heuristics state -> float, one SMHA*/IMHA* queue each (1 to 8).
planner: "astar" | "wastar" (weight w1*w2) | "smha" | "imha" | "arastar" (ARA* from w1*w2);
    both MHA*s return a cost within w1*w2 of the optimum with a consistent anchor.
anytime: wastar runs as ARA*, smha as anytime SMHA*: the solution improves until the time limit
    and each one is listed in `solutions` with its proven bound. schedule: "round-robin" | "dts".
time_limit: seconds, or None for no limit; max_expansions: a count, or None; max_memory: GiB of
    search nodes.
Each callback is asked once per state: the answers are cached. An exception raised in a callback
stops the search and is raised here; Ctrl-C stops it too. Raises mhs.InputError on bad arguments,
a bad (state, cost) pair or a heuristic that returns nan.)");
}

} // namespace mhs::python
