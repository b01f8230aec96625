// SPDX-License-Identifier: BSD-3-Clause
// Solver failures map to a status and a message, never to an abort or a silent success.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "examples.h"
#include "mcdpr/nlp/element_component.h"
#include "mcdpr/planning/plan_check.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"

namespace mcdpr {
namespace {

using testing::LoadExample;

// A plan that says it holds must hold, whatever stopped the solver.
void ExpectHonest(const Scenario& s, const Plan& plan) {
  const std::vector<Violation> check = CheckNodes(s, WrenchModelOf(s), plan.nodes);
  if (Planned(plan.status)) {
    for (const Violation& v : check) ADD_FAILURE() << ToString(plan.status) << ": " << v.message;
  } else {
    EXPECT_FALSE(plan.violations.empty()) << ToString(plan.status) << " without a reason";
  }
}

// Plans `file` with a solve that `options` stop early: the plan is not optimal, its solver
// message names `stop`, and it is honest about its constraints.
Plan StoppedPlan(const std::string& file, const PlannerOptions& options, const std::string& stop,
                 Formulation formulation = Formulation::kDrive) {
  const Scenario s = LoadExample(file);
  const Plan plan = TranscriptionPlanner(SolveWithIpopt, formulation).Solve(s, options);
  EXPECT_NE(plan.status, PlanStatus::kOptimal);
  EXPECT_NE(plan.solver.message.find(stop), std::string::npos) << plan.solver.message;
  ExpectHonest(s, plan);
  return plan;
}

TEST(SolverFailures, AnIterationLimitEndsFeasibleOrNamesTheViolations) {
  PlannerOptions options;
  options.solver.max_iterations = 3;
  StoppedPlan("mopick_scenario1.yaml", options, "Maximum_Iterations_Exceeded");
}

// The limit is checked between iterations: the paper's formulation, whose iterations take
// milliseconds (the drive formulation's take a second under the sanitizers), shows that the solve
// ends within one of them.
TEST(SolverFailures, ATimeLimitEndsFeasibleOrNamesTheViolations) {
  PlannerOptions options;
  options.solver.time_limit_s = 0.02;
  const Plan plan =
      StoppedPlan("mopick_scenario2.yaml", options, "time limit reached", Formulation::kPaper);
  EXPECT_LT(plan.solver.wall_time_s, 0.5);
  // The drive formulation stops on its limit too.
  StoppedPlan("mopick_scenario2.yaml", options, "time limit reached");
}

TEST(SolverFailures, AnInterruptionEndsTheSolveAtOnce) {
  PlannerOptions options;
  options.keep_going = [] { return false; };
  const Plan plan = StoppedPlan("mopick_scenario1.yaml", options, "interrupted");
  EXPECT_LE(plan.solver.iterations, 1);
}

// One constraint row whose value is NaN wherever it is evaluated (as a model bug would make it).
class NanRow : public nlp::Component {
 public:
  NanRow() : Component("nan_row", 1) {}
  void Bounds(std::span<double> lower, std::span<double> upper) const override {
    lower[0] = upper[0] = 0;
  }
  void Values(std::span<const double> x, std::span<double> out) const override {
    out[0] = std::numeric_limits<double>::quiet_NaN() * x[0];
  }
  int JacobianNonzeros() const override { return 1; }
  void JacobianStructure(std::span<int> rows, std::span<int> cols) const override {
    rows[0] = cols[0] = 0;
  }
  void JacobianValues(std::span<const double>, std::span<double> values) const override {
    values[0] = 1;
  }
  int HessianNonzeros() const override { return 0; }
  void HessianStructure(std::span<int>, std::span<int>) const override {}
  void HessianValues(std::span<const double>, std::span<const double>,
                     std::span<double>) const override {}
};

TEST(SolverFailures, ANanInAnEvaluationIsAFailureWithItsName) {
  nlp::Problem problem;
  problem.AddVariables("x", 1);
  problem.AddConstraint(std::make_unique<NanRow>());
  problem.initial_point()[0] = 0;
  const SolverResult r = SolveWithIpopt(problem, {});
  EXPECT_FALSE(Converged(r.status)) << r.message;
  EXPECT_EQ(r.status, SolverStatus::kFailed) << r.message;
  EXPECT_NE(r.message.find("Invalid_Number_Detected"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace mcdpr
