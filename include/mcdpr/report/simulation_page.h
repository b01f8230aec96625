// SPDX-License-Identifier: BSD-3-Clause
// The page of a simulated plan (`mcdpr simulate`'s report.html): the plan as read, the
// simulation's figures of merit and failed checks, the replans that fell back, the plan's figures,
// the tracking figure (Fig. 6) and the replay of the simulated robot beside the planned one.
// Built with the simulation only (MCDPR_BUILD_SIMULATION).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mcdpr/io/plan_file.h"
#include "mcdpr/io/report_html.h"
#include "mcdpr/orchestration/replanner.h"
#include "mcdpr/simulation/simulator.h"
#include "mcdpr/trajectory/motion_plan.h"

namespace mcdpr::report {

// dir: where the figures are drawn (when `plots`); world: the scenario as simulated (the
// obstacles as they really moved); motion: as executed; replans: a closed loop's, or null.
// keep_going false stops between the figures.
io::Report SimulationPage(const std::string& dir, const Scenario& world, const io::PlanFile& file,
                          const MotionPlan& motion, const sim::SimulationResult& r,
                          const std::vector<std::string>& failures,
                          const sim::SimulationOptions& options, bool plots,
                          const std::vector<ReplanRecord>* replans,
                          const std::function<bool()>& keep_going = {});

}  // namespace mcdpr::report
