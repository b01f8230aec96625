// What `mcdpr simulate` writes, as text (no file access here):
//   sim.csv   one row per sample: t, simulated and planned platform position, error, every cable
//             tension, every base's position, heading, tilt, caster lift and tracking error
//   sim.json  the summary (errors, tensions, tilts, contacts, tipped bases, speed) and the
//             failed acceptance checks
// and the simulated robot's track for the replay of report.html.
#pragma once

#include <string>
#include <vector>

#include "mcdpr/simulation/simulator.h"
#include "mcdpr/trajectory/replay_track.h"

namespace mcdpr::sim {

std::string SimulationCsv(const Scenario& scenario, const SimulationResult& result);
// `failures`: the failed acceptance checks of the run, Failures(scenario, summary, ...).
std::string SummaryJson(const Scenario& scenario, const SimulationSummary& summary,
                        const SimulationOptions& options, const std::vector<std::string>& failures);

// The simulated robot at the replay's rate: platform, bases (their simulated poses), cable
// tensions as MuJoCo measured them, and mu of the simulated configuration.
ReplayTrack SimulatedTrack(const Scenario& scenario, const SimulationResult& result,
                           double rate = kReplayRate);

}  // namespace mcdpr::sim
