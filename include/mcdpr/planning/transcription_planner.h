// The direct-transcription planner of Section III.A: builds the NLP of transcription.h, starts it
// from the routed guess (or a warm start) and solves it with the given NLP solver.
#pragma once

#include "mcdpr/planning/planner.h"

namespace mcdpr {

class TranscriptionPlanner : public Planner {
 public:
  explicit TranscriptionPlanner(NlpSolver solver) : solver_(std::move(solver)) {}
  std::string name() const override { return "transcription"; }
  Plan Solve(const Scenario& scenario, const PlannerOptions& options) const override;

 private:
  NlpSolver solver_;
};

// Violations that no plan can avoid, found before solving (e.g. a waypoint below the cables'
// reach): "waypoint P2 (step 32): cable 3 length >= 0.7 m > length_max 0.6 m".
std::vector<Violation> UnreachableWaypoints(const Scenario& scenario);

}  // namespace mcdpr
