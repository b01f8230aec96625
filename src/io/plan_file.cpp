// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/plan_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "../common/format.h"
#include "mcdpr/io/atomic_file.h"
#include "mcdpr/io/file_error.h"
#include "mcdpr/io/input_file.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/configuration.h"
#include "mcdpr/model/validation.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr::io {
namespace {

// A plan of kMaxSteps nodes of 64 bases with their rates is below 64 MiB.
constexpr std::size_t kMaxPlanFileBytes = 64u << 20;
// A plan file is five levels deep (nodes, a node, its bases, a base); deeper nesting is no plan,
// and refusing it at once keeps a hostile file from holding the parse, and a Ctrl-C, for seconds.
constexpr int kMaxPlanDepth = 16;
// Within a plan file's printed digits of the scenario's start positions (m).
constexpr double kSameStart = 1e-6;

// NaN and infinity as null (strict JSON).
nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json FiniteList(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(Finite(v));
  return out;
}

}  // namespace

nlohmann::json PlanToJson(const Scenario& s, const Plan& plan) {
  nlohmann::json j;
  j["format"] = "mcdpr-plan/1";
  j["scenario"] = s.name;
  j["planner"] = plan.planner;
  j["base_model"] = plan.drive.empty() ? "points" : "differential_drive";
  j["status"] = ToString(plan.status);
  j["objective"] = Finite(plan.objective);
  j["dt"] = plan.dt;
  nlohmann::json nodes = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.nodes.size(); ++i) {
    const Eigen::VectorXd& x = plan.nodes[i];
    nlohmann::json bases = nlohmann::json::array(), headings = nlohmann::json::array();
    for (int b = 0; b < s.robot.num_bases(); ++b) {
      bases.push_back({x[Config::Base(b, 0)], x[Config::Base(b, 1)]});
      headings.push_back(x[Config::Heading(b)]);
    }
    const Eigen::VectorXd& t = plan.tensions[i];
    nodes.push_back(
        {{"step", i + 1},
         {"t", static_cast<double>(i) * plan.dt},
         {"platform", {x[0], x[1], x[2]}},
         {"bases", bases},
         {"headings", headings},
         {"wheel_friction_needed", FiniteList(plan.traction[i])},
         {"capacity_margin", Finite(plan.margins[i])},
         {"tensions", t.size() ? nlohmann::json(std::vector<double>(t.data(), t.data() + t.size()))
                               : nlohmann::json()}});
  }
  if (!plan.drive.empty()) {
    for (std::size_t i = 0; i < plan.drive.size(); ++i) {
      const DriveNode& d = plan.drive[i];
      nlohmann::json wheels = nlohmann::json::array();
      for (const WheelState& w : d.wheels)
        wheels.push_back({w.left, w.right, w.left_acceleration, w.right_acceleration});
      nodes[i]["platform_velocity"] = {d.platform_velocity.x(), d.platform_velocity.y(),
                                       d.platform_velocity.z()};
      nodes[i]["wheels"] = wheels;
    }
  }
  j["nodes"] = nodes;
  j["solver"] = {{"name", plan.solver.name},
                 {"iterations", plan.solver.iterations},
                 {"wall_time_s", plan.solver.wall_time_s},
                 {"message", plan.solver.message},
                 {"linear_solver", plan.solver.linear_solver},
                 {"hand_overs", plan.solver.hand_overs}};
  j["initial_guess"] = plan.initial_guess;
  if (!plan.starts.empty()) {
    nlohmann::json starts = nlohmann::json::array();
    for (const StartSummary& start : plan.starts) {
      starts.push_back({{"initial_guess", start.initial_guess},
                        {"status", ToString(start.status)},
                        {"objective", Finite(start.objective)},
                        {"iterations", start.iterations},
                        {"wall_time_s", start.wall_time_s}});
    }
    j["starts"] = starts;
  }
  auto list = [](const std::vector<Violation>& vs) {
    nlohmann::json out = nlohmann::json::array();
    for (const Violation& v : vs) {
      nlohmann::json item = {{"step", v.step},
                             {"kind", ToString(v.kind)},
                             {"amount", v.amount},
                             {"message", v.message}};
      if (v.time >= 0) item["t"] = v.time;
      out.push_back(item);
    }
    return out;
  };
  j["violations"] = list(plan.violations);
  if (plan.motion_checked) {
    j["motion"] = {{"feasible", plan.motion_violations.empty()},
                   {"min_margin", plan.motion_min_margin},
                   {"violations", list(plan.motion_violations)},
                   {"warnings", list(plan.warnings)},
                   {"refinements", plan.refinements},
                   {"repairs", plan.repairs}};
  }
  return j;
}

PlanFile ReadPlanFile(const std::string& path, int num_bases,
                      const std::function<bool()>& keep_going) {
  const std::string text = ReadInputFile(path, "plan", kMaxPlanFileBytes);
  nlohmann::json j;
  long events = 0;
  // The top-level keys read below: the values of the others (a plan's motion, its starts, or
  // anything else) are skipped as they are parsed, never built, so that a large unknown value
  // costs neither memory nor the time to free it.
  constexpr std::array<std::string_view, 8> kRead = {"format",   "nodes",   "dt",        "status",
                                                     "scenario", "planner", "objective", "solver"};
  const auto watch = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    if (depth > kMaxPlanDepth) {
      throw ScenarioError(path + ": nested more than " + std::to_string(kMaxPlanDepth) +
                          " levels deep: not a plan file");
    }
    if (++events % 4096 == 0 && keep_going && !keep_going())
      throw Stopped(path + ": reading stopped");
    if (event == nlohmann::json::parse_event_t::key && depth == 1)
      return std::find(kRead.begin(), kRead.end(), parsed.get<std::string>()) != kRead.end();
    return true;
  };
  try {
    j = nlohmann::json::parse(text, watch);
  } catch (const nlohmann::json::exception& e) {
    throw ScenarioError(path + ": not a JSON plan file: " + e.what());
  }
  auto fail = [&](const std::string& key, const std::string& what) {
    throw ScenarioError(path + ": " + key + ": " + what);
  };
  if (!j.is_object() || j.value("format", "") != "mcdpr-plan/1")
    fail("format", "must be 'mcdpr-plan/1'");
  if (!j.contains("nodes") || !j["nodes"].is_array()) fail("nodes", "missing or not a list");
  std::vector<Eigen::VectorXd> nodes;
  std::vector<DriveNode> drive;
  for (std::size_t i = 0; i < j["nodes"].size(); ++i) {
    const nlohmann::json& n = j["nodes"][i];
    const std::string key = "nodes[" + std::to_string(i) + "]";
    // Without headings the bases are parallel to F0 (examples/FORMAT.md).
    Eigen::VectorXd x = Eigen::VectorXd::Zero(Config::Size(num_bases));
    try {
      for (int a = 0; a < 3; ++a) x[a] = n.at("platform").at(a).get<double>();
      if (n.at("bases").size() != static_cast<std::size_t>(num_bases)) {
        fail(key + ".bases", "has " + std::to_string(n.at("bases").size()) +
                                 " bases, the scenario " + std::to_string(num_bases));
      }
      for (int b = 0; b < num_bases; ++b) {
        for (int a = 0; a < 2; ++a) x[Config::Base(b, a)] = n.at("bases").at(b).at(a).get<double>();
      }
      if (n.contains("headings")) {
        if (n.at("headings").size() != static_cast<std::size_t>(num_bases)) {
          fail(key + ".headings", "has " + std::to_string(n.at("headings").size()) +
                                      " headings, the scenario " + std::to_string(num_bases) +
                                      " bases");
        }
        for (int b = 0; b < num_bases; ++b)
          x[Config::Heading(b)] = n.at("headings").at(b).get<double>();
      }
    } catch (const nlohmann::json::exception& e) {
      fail(key, std::string("malformed node: ") + e.what());
    }
    if (const std::string problem = ConfigurationProblem(x); !problem.empty()) fail(key, problem);
    // The nodes are the steps 1..N in order: none missing, renumbered or repeated.
    if (n.contains("step") && (!n["step"].is_number_integer() ||
                               n["step"].get<long long>() != static_cast<long long>(i + 1))) {
      fail(key + ".step",
           "must be " + std::to_string(i + 1) + " (the nodes are steps 1..N in order)");
    }
    nodes.push_back(x);
    // A differential-drive plan's rates: at every node or at none.
    if (n.contains("wheels") != j["nodes"][0].contains("wheels")) {
      fail(key + ".wheels", "present at some nodes only");
    }
    if (!n.contains("wheels")) continue;
    DriveNode d;
    try {
      for (int a = 0; a < 3; ++a) d.platform_velocity[a] = n.at("platform_velocity").at(a);
      if (n.at("wheels").size() != static_cast<std::size_t>(num_bases)) {
        fail(key + ".wheels", "has " + std::to_string(n.at("wheels").size()) +
                                  " entries, the scenario " + std::to_string(num_bases) + " bases");
      }
      for (int b = 0; b < num_bases; ++b) {
        const nlohmann::json& w = n.at("wheels").at(b);
        if (w.size() != 4) fail(key + ".wheels", "every entry needs 4 numbers");
        d.wheels.push_back({w.at(0), w.at(1), w.at(2), w.at(3)});
      }
    } catch (const nlohmann::json::exception& e) {
      fail(key, std::string("malformed rates: ") + e.what());
    }
    bool finite = d.platform_velocity.allFinite();
    for (const WheelState& w : d.wheels) {
      finite = finite && std::isfinite(w.left) && std::isfinite(w.right) &&
               std::isfinite(w.left_acceleration) && std::isfinite(w.right_acceleration);
    }
    if (!finite) fail(key, "non-finite rate");
    drive.push_back(std::move(d));
  }
  PlanFile out;
  out.nodes = std::move(nodes);
  out.drive = std::move(drive);
  out.status = j.value("status", "");
  out.scenario = j.value("scenario", "");
  if (!j.contains("dt") || !j["dt"].is_number() || !(j["dt"].get<double>() >= kMinStep) ||
      !(j["dt"].get<double>() <= kMaxDuration)) {
    fail("dt", "missing or not a number in " + std::to_string(kMinStep) + " .. " +
                   std::to_string(kMaxDuration) + " s");
  }
  out.dt = j["dt"].get<double>();
  const auto number = [](const nlohmann::json& o, const char* key) {
    return o.is_object() && o.contains(key) && o[key].is_number()
               ? o[key].get<double>()
               : std::numeric_limits<double>::quiet_NaN();
  };
  if (j.contains("planner") && j["planner"].is_string()) out.planner = j["planner"];
  out.objective = number(j, "objective");
  const nlohmann::json solver = j.contains("solver") ? j["solver"] : nlohmann::json();
  const double iterations = number(solver, "iterations");
  out.iterations = std::isfinite(iterations) ? static_cast<int>(iterations) : -1;
  out.solve_time_s = number(solver, "wall_time_s");
  return out;
}

void WritePlanJson(const std::string& path, const Scenario& scenario, const Plan& plan) {
  WriteFileAtomically(path, PlanToJson(scenario, plan).dump(1) + "\n");
}

void CheckPlanIsOf(const PlanFile& file, const std::string& plan_path, const Scenario& scenario,
                   const std::string& scenario_path) {
  if (!file.scenario.empty() && file.scenario != scenario.name) {
    throw ScenarioError(plan_path + ": scenario: the plan is of '" + file.scenario + "', " +
                        scenario_path + " is '" + scenario.name + "'");
  }
  // Every plan starts where its task does (node 1 is the start): a plan that starts elsewhere is
  // of another task, say one whose base was moved since.
  if (file.nodes.empty()) return;
  const Eigen::VectorXd start = StartState(scenario);
  const Eigen::VectorXd& first = file.nodes.front();
  if (first.size() != start.size()) return;  // ReadPlanFile checks the count of bases
  for (Eigen::Index c = 0; c < start.size(); ++c) {
    // Positions only: a base's heading at node 1 is the planner's where the scenario leaves it.
    if (Config::IsHeading(static_cast<int>(c))) continue;
    if (std::abs(first[c] - start[c]) <= kSameStart) continue;
    const int base = Config::BaseOfComponent(static_cast<int>(c));
    const std::string what =
        base < 0 ? "the platform's start" : "base " + scenario.robot.bases[base].name + "'s start";
    throw ScenarioError(
        plan_path + ": nodes[0]: " + detail::FormatNumber(std::abs(first[c] - start[c]), 4) +
        " m from " + what + " in " + scenario_path + ": the plan is of another task");
  }
}

}  // namespace mcdpr::io
