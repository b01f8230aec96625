// SPDX-License-Identifier: BSD-3-Clause
// The Python module `mcdpr` (pybind11): scenarios, wrench feasibility of many configurations at
// once on numpy arrays, planning with the command line's options, and the planned motion. A thin
// layer: every computation is the C++ library's; arrays are in SI units and F0, as everywhere.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mcdpr/io/file_error.h"
#include "mcdpr/io/motion_csv.h"
#include "mcdpr/io/plan_file.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/validation.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/orchestration/planning_request.h"
#include "mcdpr/planning/greedy_planner.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/report/plan_folder.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "mcdpr/wrench/wrench_model.h"
#if MCDPR_WITH_SIMULATION
#include "mcdpr/simulation/simulator.h"
#endif

namespace py = pybind11;

namespace mcdpr::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A validated scenario with the text it was read from (a file's, or a dict's JSON), which a plan
// folder keeps as its scenario.yaml.
struct PyScenario {
  Scenario scenario;
  std::string text;
};

PyScenario LoadScenario(const std::string& path) {
  std::string text = io::ReadScenarioFile(path);
  Scenario s = io::LoadScenarioText(text, path);
  return {std::move(s), std::move(text)};
}

// The dict's values as JSON can hold them, numpy's arrays and numbers as lists and numbers; any
// other value (bytes, a set, an object) raises ScenarioError naming its key path.
py::object PlainValue(const py::handle& v, const std::string& path) {
  if (py::isinstance<py::dict>(v)) {
    py::dict out;
    for (const auto& [key, value] : v.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) {
        throw io::ScenarioError("<dict>: " + (path.empty() ? std::string("a key") : path) + ": " +
                                py::repr(key).cast<std::string>() + " is not a string key");
      }
      const std::string name = key.cast<std::string>();
      out[key] = PlainValue(value, path.empty() ? name : path + "." + name);
    }
    return out;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    py::list out;
    std::size_t i = 0;
    for (const py::handle& item : v)
      out.append(PlainValue(item, path + "[" + std::to_string(i++) + "]"));
    return out;
  }
  if (v.is_none() || py::isinstance<py::str>(v) || py::isinstance<py::bool_>(v) ||
      py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v))
    return py::reinterpret_borrow<py::object>(v);
  if (py::hasattr(v, "tolist") && py::hasattr(v, "dtype"))
    return PlainValue(v.attr("tolist")(), path);
  const std::string type = py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>();
  throw io::ScenarioError("<dict>: " + path + ": a value of type " + type +
                          " is no scenario value (numbers, strings, lists and dicts are)");
}

PyScenario ScenarioFromDict(const py::dict& d) {
  // JSON is YAML: the dict goes through the loader and its validation as a file's text would.
  std::string text =
      py::module_::import("json").attr("dumps")(PlainValue(d, "")).cast<std::string>();
  Scenario s = io::LoadScenarioText(text, "<dict>");
  return {std::move(s), std::move(text)};
}

std::string Shape(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// n configurations given as platform (n, 3), bases (n, p, 2) and headings (n, p) (zeros when
// None), read one at a time into a state vector (no copy of them all).
class Configurations {
 public:
  Configurations(const Scenario& s, const Array& platform, const Array& bases,
                 const std::optional<Array>& headings)
      : p_(s.robot.num_bases()), platform_(platform), bases_(bases), headings_(headings) {
    if (platform.ndim() != 2 || platform.shape(1) != 3)
      throw py::value_error("platform: expected shape (n, 3), got " + Shape(platform));
    n_ = platform.shape(0);
    const std::string n = std::to_string(n_), p = std::to_string(p_);
    if (bases.ndim() != 3 || bases.shape(0) != n_ || bases.shape(1) != p_ || bases.shape(2) != 2)
      throw py::value_error("bases: expected shape (" + n + ", " + p + ", 2), got " + Shape(bases));
    if (headings && (headings->ndim() != 2 || headings->shape(0) != n_ || headings->shape(1) != p_))
      throw py::value_error("headings: expected shape (" + n + ", " + p + "), got " +
                            Shape(*headings));
    // Checked up front, with the GIL held, so that the loops after it cannot fail.
    Eigen::VectorXd x(Config::Size(p_));
    for (py::ssize_t i = 0; i < n_; ++i) {
      Read(i, x);
      if (const std::string problem = ConfigurationProblem(x); !problem.empty())
        throw py::value_error("configuration " + std::to_string(i) + ": " + problem);
    }
  }
  py::ssize_t size() const { return n_; }
  void Read(py::ssize_t i, Eigen::VectorXd& x) const {
    const double* pl = platform_.data() + 3 * i;
    const double* b = bases_.data() + 2 * p_ * i;
    for (int a = 0; a < 3; ++a) x[Config::Platform(a)] = pl[a];
    for (int j = 0; j < p_; ++j) {
      x[Config::Base(j, 0)] = b[2 * j];
      x[Config::Base(j, 1)] = b[2 * j + 1];
      x[Config::Heading(j)] = headings_ ? headings_->data()[p_ * i + j] : 0.0;
    }
  }

 private:
  int p_;
  py::ssize_t n_ = 0;
  const Array& platform_;
  const Array& bases_;
  const std::optional<Array>& headings_;
};

py::array_t<double> CapacityMargins(const PyScenario& ps, const Array& platform, const Array& bases,
                                    const std::optional<Array>& headings) {
  const Scenario& s = ps.scenario;
  const Configurations configurations(s, platform, bases, headings);
  py::array_t<double> mu(configurations.size());
  double* out = mu.mutable_data();
  {
    const py::gil_scoped_release release;
    const WrenchModel model = WrenchModelOf(s);
    WrenchWorkspace ws = model.MakeWorkspace();
    Eigen::VectorXd x(model.state_size());
    for (py::ssize_t i = 0; i < configurations.size(); ++i) {
      configurations.Read(i, x);
      out[i] = model.CapacityMarginValue(x, ws);
    }
  }
  return mu;
}

py::dict Evaluate(const PyScenario& ps, const Array& platform, const Array& bases,
                  const std::optional<Array>& headings) {
  const Scenario& s = ps.scenario;
  const Configurations configurations(s, platform, bases, headings);
  const py::ssize_t n = configurations.size();
  const py::ssize_t p = s.robot.num_bases();
  py::array_t<double> mu(n), tensions({n, p}), intervals({n, p, py::ssize_t{2}}), moments({n, p});
  py::array_t<int> facet(n);
  py::array_t<bool> feasible(n);
  auto m = mu.mutable_unchecked<1>();
  auto t = tensions.mutable_unchecked<2>();
  auto iv = intervals.mutable_unchecked<3>();
  auto mo = moments.mutable_unchecked<2>();
  auto f = facet.mutable_unchecked<1>();
  auto ok = feasible.mutable_unchecked<1>();
  {
    const py::gil_scoped_release release;
    const WrenchModel model = WrenchModelOf(s);
    Eigen::VectorXd x(model.state_size());
    for (py::ssize_t i = 0; i < n; ++i) {
      configurations.Read(i, x);
      const PoseEvaluation e = model.Evaluate(x);
      m(i) = e.margin.value;
      f(i) = e.margin.facet;
      ok(i) = e.wrench_feasible();
      for (py::ssize_t j = 0; j < p; ++j) {
        t(i, j) = e.tension.feasible ? e.tension.tensions[j] : kNaN;
        iv(i, j, 0) = e.cables[j].interval.lo;
        iv(i, j, 1) = e.cables[j].interval.hi;
        mo(i, j) = e.cables[j].worst_tipping_moment;
      }
    }
  }
  py::dict out;
  out["mu"] = mu;
  out["facet"] = facet;
  out["feasible"] = feasible;
  out["tensions"] = tensions;
  out["tension_intervals"] = intervals;
  out["tipping_moments"] = moments;
  return out;
}

// Stops a long C++ call on Ctrl-C or on an error of a Python callback, and raises that error
// once the call has returned. Python's signal handlers run on its main thread only, which is the
// thread that makes the call (and one of the threads of the starts).
class Stop {
 public:
  // For keep_going: false once Ctrl-C was pressed (takes the GIL).
  bool KeepGoing() {
    const py::gil_scoped_acquire gil;
    if (!error_ && PyErr_CheckSignals() != 0) error_.emplace();
    return !stopped();
  }
  // A callback's error (the GIL held) or its request to stop.
  void Raise(py::error_already_set e) { error_.emplace(std::move(e)); }
  void Request() { requested_ = true; }
  bool stopped() const { return error_.has_value() || requested_; }
  // With the GIL held, after the call.
  void RaiseIfAny() {
    if (error_) throw std::move(*error_);
  }

 private:
  std::optional<py::error_already_set> error_;
  bool requested_ = false;
};

// A plan and its motion, as `mcdpr plan` makes them, with the scenario's text for its folder.
struct PyPlan {
  MotionPlan motion;
  std::string scenario_text;
  double wall_time_s = 0;  // the whole planning run
};

// Node or sample states as arrays: platform (n, 3), bases (n, p, 2), headings (n, p).
py::dict States(const std::vector<Eigen::VectorXd>& x, int p) {
  const auto n = static_cast<py::ssize_t>(x.size());
  py::array_t<double> platform({n, py::ssize_t{3}}), bases({n, py::ssize_t{p}, py::ssize_t{2}}),
      headings({n, py::ssize_t{p}});
  auto pl = platform.mutable_unchecked<2>();
  auto b = bases.mutable_unchecked<3>();
  auto h = headings.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) pl(i, a) = x[i][Config::Platform(a)];
    for (int j = 0; j < p; ++j) {
      b(i, j, 0) = x[i][Config::Base(j, 0)];
      b(i, j, 1) = x[i][Config::Base(j, 1)];
      h(i, j) = x[i][Config::Heading(j)];
    }
  }
  py::dict out;
  out["platform"] = platform;
  out["bases"] = bases;
  out["headings"] = headings;
  return out;
}

std::vector<std::string> Messages(const std::vector<Violation>& violations) {
  std::vector<std::string> out;
  for (const Violation& v : violations) out.push_back(v.message);
  return out;
}

py::dict SolverRecord(const Plan& plan) {
  py::dict d;
  d["name"] = plan.solver.name;
  d["iterations"] = plan.solver.iterations;
  d["wall_time_s"] = plan.solver.wall_time_s;
  d["message"] = plan.solver.message;
  d["linear_solver"] = plan.solver.linear_solver;
  d["hand_overs"] = plan.solver.hand_overs;
  py::list starts;
  for (const StartSummary& s : plan.starts) {
    py::dict start;
    start["initial_guess"] = s.initial_guess;
    start["status"] = ToString(s.status);
    start["objective"] = s.objective;
    start["iterations"] = s.iterations;
    start["wall_time_s"] = s.wall_time_s;
    starts.append(start);
  }
  d["starts"] = starts;
  return d;
}

py::dict Motion(const MotionPlan& m) {
  const int p = m.scenario.robot.num_bases();
  std::vector<Eigen::VectorXd> x;
  for (const MotionSample& s : m.samples) x.push_back(s.x);
  py::dict out = States(x, p);
  const auto n = static_cast<py::ssize_t>(m.samples.size());
  py::array_t<double> t(n), mu(n), wheels({n, py::ssize_t{p}, py::ssize_t{2}}),
      lengths({n, py::ssize_t{p}}), rates({n, py::ssize_t{p}});
  auto tt = t.mutable_unchecked<1>();
  auto mm = mu.mutable_unchecked<1>();
  auto w = wheels.mutable_unchecked<3>();
  auto l = lengths.mutable_unchecked<2>();
  auto r = rates.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    tt(i) = m.samples[i].t;
    const bool commanded = static_cast<std::size_t>(i) < m.commands.size();
    mm(i) = commanded ? m.commands[i].capacity_margin : kNaN;
    for (int j = 0; j < p; ++j) {
      w(i, j, 0) = commanded ? m.commands[i].bases[j].wheel_left : kNaN;
      w(i, j, 1) = commanded ? m.commands[i].bases[j].wheel_right : kNaN;
      l(i, j) = commanded ? m.commands[i].cables[j].length : kNaN;
      r(i, j) = commanded ? m.commands[i].cables[j].rate : kNaN;
    }
  }
  out["t"] = t;
  out["mu"] = mu;
  out["wheel_speeds"] = wheels;
  out["cable_lengths"] = lengths;
  out["cable_rates"] = rates;
  return out;
}

PyPlan PlanScenario(const PyScenario& ps, const std::string& planner,
                    const std::string& formulation, int starts, int threads, double time_limit,
                    int max_iterations, double tolerance, int repairs, int refinements, double rate,
                    const std::optional<py::function>& progress) {
  const Scenario& s = ps.scenario;
  PlanningRequest request;
  if (const std::optional<PlannerKind> kind = PlannerKindOf(planner))
    request.planner = *kind;
  else
    throw py::value_error("planner: '" + planner + "' is not 'transcription' or 'greedy'");
  if (const std::optional<Formulation> f = FormulationOf(formulation))
    request.formulation = *f;
  else
    throw py::value_error("formulation: '" + formulation + "' is not 'drive' or 'paper'");
  request.options.starts = starts;
  request.options.threads = threads;
  request.options.solver.time_limit_s = time_limit;
  request.options.solver.max_iterations = max_iterations;
  request.options.solver.tolerance = tolerance;
  request.max_repairs = repairs;
  request.max_refinements = refinements;
  request.sample_rate = rate;
  // The request's issues, named by this function's arguments.
  const std::vector<std::pair<std::string, std::string>> arguments = {
      {"sample_rate", "rate"},
      {"max_repairs", "repairs"},
      {"max_refinements", "refinements"},
      {"solver.tolerance", "tolerance"},
      {"solver.max_iterations", "max_iterations"},
      {"solver.time_limit_s", "time_limit"}};
  if (const ValidationIssues bad = request.Validate(); !bad.empty()) {
    std::string name = bad[0].path;
    for (const auto& [path, argument] : arguments) name = path == bad[0].path ? argument : name;
    throw py::value_error(name + ": " + bad[0].message);
  }
  const std::unique_ptr<Planner> p = MakePlanner(request, SolveWithIpopt);
  const RobotModel model = MakeRobotModel(s);
  if (const std::optional<Refusal> refusal = p->RefusalOf(model))
    throw py::value_error(refusal->message);
  PlannerOptions& options = request.options;
  Stop stop;
  options.keep_going = [&stop] { return stop.KeepGoing(); };
  if (progress) {
    options.on_iteration = [&](const IterationInfo& it) {
      const py::gil_scoped_acquire gil;
      if (stop.stopped()) return false;
      try {
        const py::object go_on =
            (*progress)(it.iteration, it.objective, it.primal_infeasibility, it.elapsed_s);
        if (!go_on.is_none() && !go_on.cast<bool>()) stop.Request();
      } catch (py::error_already_set& e) {
        stop.Raise(std::move(e));
      }
      return !stop.stopped();
    };
  }
  PyPlan out;
  out.scenario_text = ps.text;
  {
    const py::gil_scoped_release release;
    const auto begin = std::chrono::steady_clock::now();
    out.motion = PlanMotion(*p, request, model);
    out.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  stop.RaiseIfAny();
  return out;
}

// The plan folder `mcdpr plan` writes; Ctrl-C while it draws takes back what it wrote.
void WritePlan(const PyPlan& plan, const std::string& dir, bool plots) {
  Stop stop;
  {
    const py::gil_scoped_release release;
    report::WritePlanFolder(dir, plan.motion, plan.scenario_text,
                            {plots, plan.wall_time_s, [&stop] { return stop.KeepGoing(); }});
  }
  stop.RaiseIfAny();
}

#if MCDPR_WITH_SIMULATION
// The plan's motion run in MuJoCo as `mcdpr simulate` runs it; Ctrl-C stops it.
py::dict SimulatePlan(const PyPlan& plan) {
  Stop stop;
  sim::SimulationOptions options;
  options.keep_going = [&stop] { return stop.KeepGoing(); };
  sim::SimulationResult r;
  {
    const py::gil_scoped_release release;
    r = sim::Simulate(plan.motion, options);
  }
  stop.RaiseIfAny();
  const int p = plan.motion.scenario.robot.num_bases();
  const auto n = static_cast<py::ssize_t>(r.samples.size());
  py::array_t<double> t(n), platform({n, py::ssize_t{3}}), planned({n, py::ssize_t{3}}),
      tensions({n, py::ssize_t{p}}), tracking({n, py::ssize_t{p}});
  auto tt = t.mutable_unchecked<1>();
  auto pl = platform.mutable_unchecked<2>();
  auto pp = planned.mutable_unchecked<2>();
  auto te = tensions.mutable_unchecked<2>();
  auto tr = tracking.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const sim::SimulationSample& s = r.samples[i];
    tt(i) = s.t;
    for (int a = 0; a < 3; ++a) pl(i, a) = s.platform[a], pp(i, a) = s.planned[a];
    for (int j = 0; j < p; ++j) {
      te(i, j) = j < s.tensions.size() ? s.tensions[j] : kNaN;
      tr(i, j) = j < static_cast<int>(s.bases.size()) ? s.bases[j].tracking_error : kNaN;
    }
  }
  const std::vector<std::string> failures = sim::Failures(plan.motion.scenario, r.summary);
  py::dict out;
  out["valid"] = failures.empty();
  out["failures"] = failures;
  out["max_error"] = r.summary.max_error;
  out["rms_error"] = r.summary.rms_error;
  out["max_tension"] = r.summary.max_tension;
  out["max_tracking_error"] = r.summary.max_tracking_error;
  std::vector<std::string> contacts;
  for (const sim::Contact& c : r.summary.contacts) contacts.push_back(c.what);
  out["contacts"] = contacts;
  out["tipped"] = r.summary.tipped;
  out["duration"] = r.summary.duration;
  out["wall_time_s"] = r.summary.wall_time_s;
  out["t"] = t;
  out["platform"] = platform;
  out["planned_platform"] = planned;
  out["tensions"] = tensions;
  out["tracking_errors"] = tracking;
  return out;
}
#endif

}  // namespace
}  // namespace mcdpr::python

PYBIND11_MODULE(mcdpr, m) {
  using namespace mcdpr;
  using namespace mcdpr::python;
  m.doc() =
      "Trajectory planning of mobile cable-driven parallel robots (MoPICK), after Rasheed et "
      "al., IROS 2019. SI units; frames and symbols of the paper.";
  py::register_exception<io::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  py::register_exception<io::FileError>(m, "FileError", PyExc_OSError);

  py::class_<PyScenario>(m, "Scenario", "A validated scenario (mcdpr-scenario/1).")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario.name; })
      .def_property_readonly("num_bases",
                             [](const PyScenario& s) { return s.scenario.robot.num_bases(); })
      .def_property_readonly(
          "steps", [](const PyScenario& s) { return s.scenario.task.steps; },
          "N, the number of nodes")
      .def_property_readonly(
          "dt", [](const PyScenario& s) { return s.scenario.task.dt; }, "s between nodes")
      .def_property_readonly(
          "start",
          [](const PyScenario& ps) {
            const Scenario& s = ps.scenario;
            py::dict d = States({StartState(s)}, s.robot.num_bases());
            for (const char* key : {"platform", "bases", "headings"})
              d[key] = d[key].attr("__getitem__")(0);
            return d;
          },
          "the start configuration: platform (3,) m, bases (p, 2) m, headings (p,) rad")
      .def("__repr__", [](const PyScenario& ps) {
        const Scenario& s = ps.scenario;
        return "<mcdpr.Scenario '" + s.name + "': " + std::to_string(s.robot.num_bases()) +
               " bases, N = " + std::to_string(s.task.steps) + ">";
      });

  m.def("load_scenario", &LoadScenario, py::arg("path"),
        "Loads and validates a scenario file; raises ScenarioError (a ValueError) naming the "
        "file and the key path.");
  m.def("scenario_from_dict", &ScenarioFromDict, py::arg("scenario"),
        "A scenario from a dict shaped like the YAML file, with the same validation; raises "
        "ScenarioError (a ValueError) naming the key path.");
  m.def("capacity_margin", &CapacityMargins, py::arg("scenario"), py::arg("platform"),
        py::arg("bases"), py::arg("headings") = py::none(),
        "mu (N) of n configurations: platform (n, 3) m, bases (n, p, 2) m, headings (n, p) rad "
        "(zeros when None); returns (n,).");
  m.def("evaluate", &Evaluate, py::arg("scenario"), py::arg("platform"), py::arg("bases"),
        py::arg("headings") = py::none(),
        "Wrench feasibility of n configurations (arguments as capacity_margin): a dict of mu (n,) "
        "N, facet (n,) the limiting facet, feasible (n,), tensions (n, p) N (NaN where none), "
        "tension_intervals (n, p, 2) N, tipping_moments (n, p) N m.");

  py::class_<PyPlan>(m, "Plan", "A plan and its motion, as `mcdpr plan` makes them.")
      .def_property_readonly(
          "status", [](const PyPlan& p) { return ToString(p.motion.plan.status); },
          "optimal, feasible, infeasible or failed (the plan file's status)")
      .def_property_readonly("objective", [](const PyPlan& p) { return p.motion.plan.objective; })
      .def_property_readonly("planner", [](const PyPlan& p) { return p.motion.plan.planner; })
      .def_property_readonly("initial_guess",
                             [](const PyPlan& p) { return p.motion.plan.initial_guess; })
      .def_property_readonly("dt", [](const PyPlan& p) { return p.motion.scenario.task.dt; })
      .def_property_readonly(
          "nodes",
          [](const PyPlan& p) {
            return States(p.motion.plan.nodes, p.motion.scenario.robot.num_bases());
          },
          "dict of platform (N, 3) m, bases (N, p, 2) m, headings (N, p) rad")
      .def_property_readonly(
          "mu",
          [](const PyPlan& p) {
            const std::vector<double>& v = p.motion.plan.margins;
            return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
          },
          "exact capacity margin at each node (N,), N")
      .def_property_readonly(
          "tensions",
          [](const PyPlan& p) {
            const int n = static_cast<int>(p.motion.plan.nodes.size());
            const int b = p.motion.scenario.robot.num_bases();
            py::array_t<double> t({n, b});
            auto a = t.mutable_unchecked<2>();
            for (int i = 0; i < n; ++i) {
              for (int j = 0; j < b; ++j) {
                const bool has = i < static_cast<int>(p.motion.plan.tensions.size()) &&
                                 p.motion.plan.tensions[i].size() == b;
                a(i, j) = has ? p.motion.plan.tensions[i][j] : kNaN;
              }
            }
            return t;
          },
          "a feasible tension vector at each node (N, p), N (NaN where none)")
      .def_property_readonly(
          "solver", [](const PyPlan& p) { return SolverRecord(p.motion.plan); },
          "the solver record: name, iterations, wall_time_s, message, "
          "linear_solver, hand_overs, starts")
      .def_property_readonly("violations",
                             [](const PyPlan& p) { return Messages(p.motion.plan.violations); })
      .def_property_readonly(
          "motion_violations",
          [](const PyPlan& p) { return Messages(p.motion.plan.motion_violations); })
      .def_property_readonly(
          "motion", [](const PyPlan& p) { return Motion(p.motion); },
          "the sampled motion: t (S,) s, platform (S, 3), bases (S, p, 2), headings (S, p), mu "
          "(S,) N, wheel_speeds (S, p, 2) rad/s (left, right), cable_lengths (S, p) m, "
          "cable_rates (S, p) m/s")
      .def("write", &WritePlan, py::arg("dir"), py::arg("plots") = true,
           "Writes the plan folder `mcdpr plan` writes into dir (created): trajectory.csv, "
           "wheels.csv, cables.csv, scenario.yaml (the text the scenario was read from), the "
           "figures and report.html with its 3D replay (when plots), and plan.json last; "
           "`mcdpr simulate dir` runs it. Ctrl-C leaves nothing of it.");

#if MCDPR_WITH_SIMULATION
  m.def("simulate", &SimulatePlan, py::arg("plan"),
        "Runs the plan's motion in MuJoCo as `mcdpr simulate` does: a dict of valid, failures "
        "(the acceptance checks that failed), max_error and rms_error (platform, m), max_tension "
        "(N), max_tracking_error (per base, m), contacts, tipped, duration and wall_time_s (s), "
        "and per sample t (S,), platform and planned_platform (S, 3), tensions and "
        "tracking_errors (S, p). Ctrl-C stops it and raises KeyboardInterrupt.");
#endif
  m.def("plan", &PlanScenario, py::arg("scenario"), py::kw_only(),
        py::arg("planner") = "transcription", py::arg("formulation") = "drive",
        py::arg("starts") = 0, py::arg("threads") = 0, py::arg("time_limit") = 0.0,
        py::arg("max_iterations") = 3000, py::arg("tolerance") = 1e-8,
        py::arg("repairs") = kDefaultRepairs, py::arg("refinements") = kDefaultRefinements,
        py::arg("rate") = kDefaultSampleRate, py::arg("progress") = py::none(),
        "Plans the scenario's task as `mcdpr plan` does (the same options and defaults; starts "
        "0: the formulation's, threads 0: the cores). progress(iteration, objective, violation, "
        "elapsed_s) is called after each iteration of the main solve; returning False stops it. "
        "Ctrl-C stops the planner and raises KeyboardInterrupt.");
}
