// What `mcdpr simulate` writes, as text (no file access here):
//   sim.csv   one row per sample: t, simulated and planned platform position, error, every cable
//             tension, every base's position, heading, tilt, caster lift and tracking error
//   sim.json  the summary (errors, tensions, tilts, contacts, tipped bases, speed) and the
//             failed acceptance checks
#pragma once

#include <string>
#include <vector>

#include "mcdpr/simulation/simulator.h"

namespace mcdpr::sim {

std::string SimulationCsv(const Scenario& scenario, const SimulationResult& result);
// `failures`: the failed acceptance checks of the run, Failures(scenario, summary, ...).
std::string SummaryJson(const Scenario& scenario, const SimulationSummary& summary,
                        const SimulationOptions& options, const std::vector<std::string>& failures);

}  // namespace mcdpr::sim
