// SPDX-License-Identifier: BSD-3-Clause
// Independent check of a trajectory's nodes against every constraint of the task, computed from
// the scenario alone (exact geometry, exact mu), never from the NLP's own blocks.
#pragma once

#include <vector>

#include "mcdpr/planning/plan.h"

namespace mcdpr {

// Slack allowed on every bound, in the constraint's unit (m, m/s or N): the solver's tolerance.
inline constexpr double kCheckTolerance = 1e-6;

// All violations at the nodes (node 0 must be the scenario's start), in step order.
std::vector<Violation> CheckNodes(const Scenario& scenario, const WrenchModel& model,
                                  const std::vector<Eigen::VectorXd>& nodes,
                                  double tolerance = kCheckTolerance);

// Checks of one configuration x (F0) against the per-pose constraints: floor, platform_z, cable
// lengths, base distances, clearances (to the moving obstacles at `time`, or at the node's time
// (step - 1) dt when time < 0), tipping, capacity margin, tensions. `where` prefixes the
// messages ("step 17", "t = 12.34 s"); violations get `step` and `time` as given.
std::vector<Violation> CheckPose(const Scenario& scenario, const WrenchModel& model,
                                 const Eigen::VectorXd& x, const std::string& where, int step,
                                 double time, double tolerance = kCheckTolerance);

// The per-axis speed bounds (Eq. 19) on a velocity v in the configuration layout (m/s).
std::vector<Violation> CheckSpeeds(const Scenario& scenario, const Eigen::VectorXd& v,
                                   const std::string& where, int step, double time,
                                   double tolerance = kCheckTolerance);

}  // namespace mcdpr
