// SPDX-License-Identifier: BSD-3-Clause
// Renders pose evaluations (mcdpr evaluate) as JSON or CSV text.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"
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

}  // namespace mcdpr::io
