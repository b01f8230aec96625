// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/simulation/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mcdpr/model/configuration.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr::sim {

std::string SimulationCsv(const Scenario& s, const SimulationResult& r) {
  std::ostringstream out;
  out << std::setprecision(10);
  out << "t_s,px_m,py_m,pz_m,px_plan_m,py_plan_m,pz_plan_m,error_m";
  for (int j = 0; j < s.robot.num_bases(); ++j) out << ",cable" << j + 1 << "_tension_N";
  for (const BaseSpec& b : s.robot.bases) {
    out << "," << b.name << "_x_m," << b.name << "_y_m," << b.name << "_heading_rad," << b.name
        << "_tilt_rad," << b.name << "_lift_m," << b.name << "_tracking_error_m";
  }
  out << "\n";
  for (const SimulationSample& q : r.samples) {
    out << q.t;
    for (int a = 0; a < 3; ++a) out << "," << q.platform[a];
    for (int a = 0; a < 3; ++a) out << "," << q.planned[a];
    out << "," << q.error;
    for (int j = 0; j < q.tensions.size(); ++j) out << "," << q.tensions[j];
    for (const SimulatedBase& b : q.bases) {
      out << "," << b.position.x() << "," << b.position.y() << "," << b.heading << "," << b.tilt
          << "," << b.lift << "," << b.tracking_error;
    }
    out << "\n";
  }
  return out.str();
}

std::string SummaryJson(const Scenario& s, const SimulationSummary& sum, const SimulationOptions& o,
                        const std::vector<std::string>& failures, const ClosedLoopResult* loop,
                        const ReplannerOptions& replanner) {
  nlohmann::json j;
  if (loop) {
    const ReplanSummary rs = Summarize(loop->replans);
    j["replans"] = {{"count", rs.count},
                    {"replanned", rs.replanned},
                    {"kept_previous", rs.kept},
                    {"stopping", rs.stopping},
                    {"median_time_s", rs.median_s},
                    {"worst_time_s", rs.worst_s},
                    {"median_iterations", rs.median_iterations},
                    {"worst_iterations", rs.worst_iterations},
                    {"period_s", replanner.period_s},
                    {"horizon_s", replanner.horizon_s},
                    {"deadline_s", replanner.deadline_s},
                    {"stopped", loop->stopped}};
  }
  j["scenario"] = s.name;
  j["passed"] = failures.empty();
  j["failures"] = failures;
  j["platform_error"] = {{"max_m", sum.max_error},
                         {"rms_m", sum.rms_error},
                         {"max_at_s", sum.max_error_time},
                         {"limit_m", kMaxPlatformError}};
  j["tension"] = {{"max_N", sum.max_tension},
                  {"cable", sum.max_tension_cable + 1},
                  {"tension_max_N", s.robot.cables.tension_max}};
  j["tilt"] = {{"max_rad", sum.max_tilt},
               {"base", sum.max_tilt_base >= 0 ? s.robot.bases[sum.max_tilt_base].name : ""},
               {"threshold_rad", o.tilt_threshold},
               {"lift_threshold_m", o.lift_threshold}};
  nlohmann::json tracking = nlohmann::json::object();
  for (std::size_t b = 0; b < sum.max_tracking_error.size(); ++b) {
    tracking[s.robot.bases[b].name] = sum.max_tracking_error[b];
  }
  j["base_tracking_error_max_m"] = tracking;
  nlohmann::json traction = nlohmann::json::array();
  for (std::size_t b = 0; b < sum.start_wheel_friction.size(); ++b) {
    const double need = sum.start_wheel_friction[b];
    traction.push_back(
        {{"base", s.robot.bases[b].name},
         {"heading_rad", sum.start_headings[b]},
         {"wheel_friction_needed", std::isfinite(need) ? nlohmann::json(need) : nlohmann::json()},
         {"wheel_friction", s.robot.bases[b].wheel_friction}});
  }
  j["start_traction"] = {{"bases", traction}};
  nlohmann::json tipped = nlohmann::json::array();
  for (std::size_t i = 0; i < sum.tipped.size(); ++i) {
    tipped.push_back({{"base", s.robot.bases[sum.tipped[i]].name}, {"t_s", sum.tip_time[i]}});
  }
  j["tipped"] = tipped;
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact& c : sum.contacts) contacts.push_back({{"t_s", c.t}, {"what", c.what}});
  j["contacts"] = contacts;
  j["unstable"] = sum.unstable;
  j["interrupted"] = sum.interrupted;
  j["timestep_s"] = o.model.timestep;
  j["settle_time_s"] = o.settle_time;
  j["duration_s"] = sum.duration;
  j["wall_time_s"] = sum.wall_time_s;
  j["real_time_factor"] = sum.real_time_factor;
  return j.dump(1) + "\n";
}

ReplayTrack SimulatedTrack(const Scenario& scenario, const SimulationResult& result, double rate) {
  const WrenchModel model = WrenchModelOf(scenario);
  WrenchWorkspace ws = model.MakeWorkspace();
  const int p = scenario.robot.num_bases();
  std::vector<double> times;
  times.reserve(result.samples.size());
  for (const SimulationSample& s : result.samples) times.push_back(s.t);
  ReplayTrack track{"simulated", {}};
  for (const std::size_t k : ReplayIndices(times, rate)) {
    const SimulationSample& s = result.samples[k];
    ReplayFrame f;
    f.t = s.t;
    f.x.resize(Config::Size(p));
    Config::PlatformOf(f.x) = s.platform;
    for (int j = 0; j < p; ++j) {
      Config::BaseOf(f.x, j) = s.bases[j].position;
      f.x(Config::Heading(j)) = s.bases[j].heading;
    }
    f.tensions = s.tensions;
    f.capacity_margin = f.x.allFinite() ? model.CapacityMarginValue(f.x, ws) : std::nan("");
    track.frames.push_back(std::move(f));
  }
  return track;
}

std::string ReplansCsv(const std::vector<ReplanRecord>& replans) {
  std::string out =
      "t_s,outcome,solver_status,iterations,solve_time_s,horizon_nodes,warm_start,"
      "stop_keeps_wrench,reason\n";
  const auto fixed = [](double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6f", v);
    return std::string(buffer);
  };
  for (const ReplanRecord& r : replans) {
    std::string reason = r.reason;
    std::replace(reason.begin(), reason.end(), '"', '\'');
    out += fixed(r.time) + "," + ToString(r.outcome) + "," + ToString(r.status) + "," +
           std::to_string(r.iterations) + "," + fixed(r.solve_time_s) + "," +
           std::to_string(r.horizon_nodes) + "," + (r.warm_start ? "1" : "0") + "," +
           (r.stop_keeps_wrench ? "1" : "0") + ",\"" + reason + "\"\n";
  }
  return out;
}

}  // namespace mcdpr::sim
