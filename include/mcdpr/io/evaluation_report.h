// SPDX-License-Identifier: BSD-3-Clause
// Renders pose evaluations (mcdpr evaluate) as JSON or CSV text.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/wrench/general_wrench.h"
#include "mcdpr/wrench/traction.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr::io {

struct EvaluatedConfiguration {
  Eigen::VectorXd state;
  PoseEvaluation evaluation;
  std::vector<BaseTraction> traction;  // TractionOf the evaluation, or empty (JSON: null)
};

nlohmann::json EvaluationsToJson(const Scenario& scenario,
                                 const std::vector<EvaluatedConfiguration>& items);
std::string EvaluationsToCsv(const Scenario& scenario,
                             const std::vector<EvaluatedConfiguration>& items);

// A general robot's poses (named: "start", a waypoint's name) and their evaluations
// (wrench/general_wrench.h): mu, the cables of the limiting facet, the RWS vertex, and each
// cable's length and tension interval.
struct NamedPose {
  std::string name;
  GeneralPose pose;
  GeneralEvaluation evaluation;
};
nlohmann::json GeneralEvaluationsToJson(const Scenario& scenario,
                                        const std::vector<NamedPose>& poses);
std::string GeneralEvaluationsToCsv(const Scenario& scenario, const std::vector<NamedPose>& poses);

}  // namespace mcdpr::io
