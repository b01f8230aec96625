// SPDX-License-Identifier: BSD-3-Clause
// The direct-transcription planner: builds the NLP of its formulation, starts it from the routed
// guess (or a warm start) and solves it with the given NLP solver.
#pragma once

#include <optional>
#include <string>

#include "mcdpr/planning/planner.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

enum class Formulation {
  kDrive,  // differential-drive bases, the motion between the nodes constrained (default)
  kPaper,  // the paper's Eqs. 9-19: bases as points, constraints at the nodes (transcription.h)
};
std::string ToString(Formulation formulation);  // "drive", "paper"

// The starts a formulation is solved from by default (PlannerOptions::starts), as measured on
// the bundled scenarios (docs/benchmarks.md): the paper's NLP lands in a better basin from the
// routes passing left (scenario 1) or right (scenario 2) at half a second a start; the drive
// NLP's best plan on both came from the first start, and each start costs seconds.
inline int DefaultStarts(Formulation formulation) {
  return formulation == Formulation::kPaper ? 3 : 1;
}

class TranscriptionPlanner : public Planner {
 public:
  explicit TranscriptionPlanner(NlpSolver solver, Formulation formulation = Formulation::kDrive)
      : solver_(std::move(solver)), formulation_(formulation) {}
  std::string name() const override { return "transcription"; }
  Formulation formulation() const { return formulation_; }
  bool PlansTheMotion() const override { return formulation_ == Formulation::kDrive; }
  using Planner::RefusalOf;
  using Planner::Solve;
  // TranscriptionRefusal of its formulation.
  std::optional<Refusal> RefusalOf(const RobotModel& model) const override;
  Plan Solve(const RobotModel& model, const PlannerOptions& options) const override;

 private:
  // The plan from one start: the warm start, or the routed guess's variant `start`; the main
  // solve evaluates its NLP's blocks on `evaluation_threads` threads.
  Plan SolveStart(const RobotModel& model, const PlannerOptions& options, int start,
                  bool report_iterations, int evaluation_threads) const;

  NlpSolver solver_;
  Formulation formulation_;
};

// Size of the NLP of a task: every block is per node, so it is extrapolated exactly from the
// transcriptions of 2 and 3 nodes (built without waypoints, in milliseconds).
struct TranscriptionSize {
  long long variables = 0, constraints = 0, jacobian_nonzeros = 0, hessian_nonzeros = 0;
};
TranscriptionSize MeasureTranscription(const RobotModel& model,
                                       Formulation formulation = Formulation::kDrive);

// The largest NLP mcdpr plans: with IPOPT's sparse factorisation this is several GiB and minutes
// per iteration already, so a bigger task is refused up front instead of running out of memory.
inline constexpr long long kMaxJacobianNonzeros = 5'000'000;

// The refusal of the scenario's transcription, or none when it can be planned.
std::optional<Refusal> TranscriptionRefusal(const RobotModel& model,
                                            Formulation formulation = Formulation::kDrive);

}  // namespace mcdpr
