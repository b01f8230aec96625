// SPDX-License-Identifier: BSD-3-Clause
// What `mcdpr simulate` writes, as text (no file access here):
//   sim.csv   one row per sample: t, simulated and planned platform position, error, every cable
//             tension, every base's position, heading, tilt, caster lift and tracking error
//   sim.json  the summary (errors, tensions, tilts, contacts, tipped bases, speed, a closed
//             loop's replans) and the failed acceptance checks
//   replans.csv  one row per replan of a closed loop
// and the simulated robot's track for the replay of report.html.
#pragma once

#include <string>
#include <vector>

#include "mcdpr/simulation/closed_loop.h"
#include "mcdpr/simulation/simulator.h"
#include "mcdpr/trajectory/replay_track.h"

namespace mcdpr::sim {

std::string SimulationCsv(const Scenario& scenario, const SimulationResult& result);
// `failures`: the failed acceptance checks of the run, Failures(scenario, summary, ...). With a
// closed loop (`loop` and the replanner's options): its replans' summary too.
std::string SummaryJson(const Scenario& scenario, const SimulationSummary& summary,
                        const SimulationOptions& options, const std::vector<std::string>& failures,
                        const ClosedLoopResult* loop = nullptr,
                        const ReplannerOptions& replanner = {});

// replans.csv: one row per replan of a closed loop (time, outcome, solver status, iterations,
// wall time, horizon nodes, warm start, whether a stop keeps mu >= 0, reason).
std::string ReplansCsv(const std::vector<ReplanRecord>& replans);

// The simulated robot at the replay's rate: platform, bases (their simulated poses), cable
// tensions as MuJoCo measured them, and mu of the simulated configuration.
ReplayTrack SimulatedTrack(const Scenario& scenario, const SimulationResult& result,
                           double rate = kReplayRate);

}  // namespace mcdpr::sim
