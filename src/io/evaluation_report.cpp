// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/evaluation_report.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "mcdpr/model/configuration.h"

namespace mcdpr::io {
namespace {

// JSON has no infinities: an interval with an infinite end (a base no tension can hold about
// an edge) is written as null.
nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json Vec(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json TractionJson(const TractionRequirement& r) {
  return {{"wheel_friction", Finite(r.friction)},
          {"heading", r.heading},
          {"wheel_loads", {r.wheel_load.x(), r.wheel_load.y()}}};
}

bool LengthOk(const Scenario& s, double length) {
  return length >= s.robot.cables.length_min && length <= s.robot.cables.length_max;
}

}  // namespace

nlohmann::json EvaluationsToJson(const Scenario& scenario,
                                 const std::vector<EvaluatedConfiguration>& items) {
  nlohmann::json out = nlohmann::json::array();
  for (const EvaluatedConfiguration& item : items) {
    const PoseEvaluation& e = item.evaluation;
    nlohmann::json j;
    j["platform"] = Vec(item.state.head<3>());
    nlohmann::json bases = nlohmann::json::array(), headings = nlohmann::json::array();
    nlohmann::json cables = nlohmann::json::array();
    for (int b = 0; b < scenario.robot.num_bases(); ++b) {
      bases.push_back({item.state[Config::Base(b, 0)], item.state[Config::Base(b, 1)]});
      headings.push_back(item.state[Config::Heading(b)]);
      const CableReport& c = e.cables[b];
      cables.push_back({{"base", scenario.robot.bases[b].name},
                        {"length", c.length},
                        {"length_ok", LengthOk(scenario, c.length)},
                        {"direction", Vec(c.direction)},
                        {"interval", {Finite(c.interval.lo), Finite(c.interval.hi)}},
                        {"interval_empty", c.interval.empty()},
                        {"worst_tipping_moment", c.worst_tipping_moment},
                        {"worst_tipping_edge", c.worst_edge}});
      if (static_cast<int>(item.traction.size()) > b) {
        cables.back()["traction"] = {{"at_heading", TractionJson(item.traction[b].at_heading)},
                                     {"best_heading", TractionJson(item.traction[b].best)}};
      } else {
        cables.back()["traction"] = nullptr;
      }
    }
    j["bases"] = bases;
    j["headings"] = headings;
    j["cables"] = cables;
    j["capacity_margin"] = Finite(e.margin.value);
    if (e.margin.facet >= 0) {
      const Facet& f = e.aws.facets[e.margin.facet];
      j["limiting_facet"] = {
          {"cables", {f.cable_a, f.cable_b}}, {"normal", Vec(f.normal)}, {"offset", f.offset}};
    }
    j["limiting_vertex"] = Vec(e.margin.vertex);
    j["aws_rank"] = e.aws.rank;
    j["aws_empty"] = e.interval_empty;
    j["tensions"] = e.tension.feasible ? Vec(e.tension.tensions) : nlohmann::json();
    j["wrench_feasible"] = e.wrench_feasible();
    out.push_back(j);
  }
  return out;
}

std::string EvaluationsToCsv(const Scenario& scenario,
                             const std::vector<EvaluatedConfiguration>& items) {
  std::ostringstream s;
  s << std::setprecision(10);
  const int p = scenario.robot.num_bases();
  s << "px_m,py_m,pz_m";
  for (int b = 1; b <= p; ++b) s << ",b" << b << "x_m,b" << b << "y_m,b" << b << "heading_rad";
  s << ",mu_N,wrench_feasible,facet_cable_a,facet_cable_b,vertex_x_N,vertex_y_N,vertex_z_N";
  for (int b = 1; b <= p; ++b) {
    s << ",length" << b << "_m,length" << b << "_ok,t" << b << "_N,lo" << b << "_N,hi" << b
      << "_N,tip_moment" << b << "_Nm";
  }
  s << "\n";
  for (const EvaluatedConfiguration& item : items) {
    const PoseEvaluation& e = item.evaluation;
    for (int i = 0; i < item.state.size(); ++i) s << (i ? "," : "") << item.state[i];
    int fa = -1, fb = -1;
    if (e.margin.facet >= 0) {
      fa = e.aws.facets[e.margin.facet].cable_a;
      fb = e.aws.facets[e.margin.facet].cable_b;
    }
    s << "," << e.margin.value << "," << (e.wrench_feasible() ? 1 : 0) << "," << fa << "," << fb
      << "," << e.margin.vertex.x() << "," << e.margin.vertex.y() << "," << e.margin.vertex.z();
    for (int b = 0; b < p; ++b) {
      const CableReport& c = e.cables[b];
      s << "," << c.length << "," << (LengthOk(scenario, c.length) ? 1 : 0) << ",";
      if (e.tension.feasible) s << e.tension.tensions[b];
      s << "," << c.interval.lo << "," << c.interval.hi << "," << c.worst_tipping_moment;
    }
    s << "\n";
  }
  return s.str();
}

namespace {

std::vector<std::string> CableNames(const Scenario& s) {
  std::vector<std::string> names;
  for (const BaseSpec& b : s.robot.bases) {
    for (const CableSpec& c : CablesOf(b)) names.push_back(c.name);
  }
  return names;
}

}  // namespace

nlohmann::json GeneralEvaluationsToJson(const Scenario& s, const std::vector<NamedPose>& poses) {
  const std::vector<std::string> names = CableNames(s);
  nlohmann::json out = nlohmann::json::array();
  for (const NamedPose& p : poses) {
    const GeneralEvaluation& e = p.evaluation;
    nlohmann::json j;
    j["pose"] = p.name;
    j["position"] = {p.pose.position.x(), p.pose.position.y(), p.pose.position.z()};
    j["orientation"] = {p.pose.rpy.x(), p.pose.rpy.y(), p.pose.rpy.z()};
    j["capacity_margin"] = Finite(e.margin);
    j["wrench_feasible"] = e.margin >= 0;
    nlohmann::json facet = nlohmann::json::array();
    for (int k : e.facet) facet.push_back(names[k]);
    j["limiting_facet"] = facet;
    j["rws_vertex"] = std::vector<double>(e.vertex.data(), e.vertex.data() + e.vertex.size());
    nlohmann::json cables = nlohmann::json::array();
    for (std::size_t k = 0; k < names.size(); ++k) {
      cables.push_back({{"name", names[k]},
                        {"length", e.lengths[k]},
                        {"length_ok", e.lengths[k] >= s.robot.cables.length_min &&
                                          e.lengths[k] <= s.robot.cables.length_max},
                        {"tension_interval", {e.lo[k], e.hi[k]}}});
    }
    j["cables"] = cables;
    out.push_back(j);
  }
  return out;
}

std::string GeneralEvaluationsToCsv(const Scenario& s, const std::vector<NamedPose>& poses) {
  const std::vector<std::string> names = CableNames(s);
  std::ostringstream out;
  out << std::setprecision(10);
  out << "pose,px_m,py_m,pz_m,roll_rad,pitch_rad,yaw_rad,mu_N,wrench_feasible,limiting_facet";
  for (const std::string& n : names) out << "," << n << "_length_m";
  out << "\n";
  for (const NamedPose& p : poses) {
    const GeneralEvaluation& e = p.evaluation;
    out << p.name;
    for (int a = 0; a < 3; ++a) out << "," << p.pose.position[a];
    for (int a = 0; a < 3; ++a) out << "," << p.pose.rpy[a];
    out << "," << e.margin << "," << (e.margin >= 0 ? 1 : 0) << ",";
    for (std::size_t k = 0; k < e.facet.size(); ++k) out << (k ? " " : "") << names[e.facet[k]];
    for (double l : e.lengths) out << "," << l;
    out << "\n";
  }
  return out.str();
}

}  // namespace mcdpr::io
