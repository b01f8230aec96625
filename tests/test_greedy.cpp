// SPDX-License-Identifier: BSD-3-Clause
// The greedy baseline planner, the platform path it walks, and its comparison with the direct
// transcription (Fig. 5 of the paper).
#include <gtest/gtest.h>

#include <map>

#include "examples.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/planning/greedy_planner.h"
#include "mcdpr/planning/plan_check.h"
#include "mcdpr/planning/plan_metrics.h"
#include "mcdpr/planning/platform_path.h"
#include "mcdpr/planning/task_precheck.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "test_robots.h"

namespace mcdpr {
namespace {

using testing::LoadExample;

double MaxStep(const std::vector<Eigen::Vector3d>& path, int from, int to, int axis) {
  double out = 0;
  for (int i = from + 1; i <= to; ++i)
    out = std::max(out, std::abs(path[i][axis] - path[i - 1][axis]));
  return out;
}

TEST(PlatformPath, EqualStepsThroughTheWaypointsWithoutCaps) {
  const Scenario s = LoadExample("mopick_scenario1.yaml");
  const std::vector<Eigen::Vector3d> path = PlatformPath(s);
  ASSERT_EQ(static_cast<int>(path.size()), s.task.steps);
  EXPECT_EQ(path[0], s.task.start);
  for (const Waypoint& w : s.task.waypoints) EXPECT_EQ(path[w.step - 1], w.position) << w.name;
  // Start to P1 (node 0 to 7): seven equal steps.
  const Eigen::Vector3d step = (s.task.waypoints[0].position - s.task.start) / 7;
  for (int i = 1; i <= 7; ++i) EXPECT_LT((path[i] - path[i - 1] - step).norm(), 1e-12) << i;
}

TEST(PlatformPath, CappedStepsStayWithinTheirCapsAndShareTheRestEvenly) {
  const Scenario s = LoadExample("mopick_scenario1.yaml");
  std::vector<Eigen::VectorXd> scale(s.task.steps, Eigen::VectorXd::Ones(11));
  scale[1].setConstant(0.5);
  scale[2].setConstant(0.8);
  std::vector<Violation> blocked;
  const std::vector<Eigen::Vector3d> path = PlatformPath(s, scale, &blocked);
  EXPECT_TRUE(blocked.empty());
  const double reach = s.planner.max_speed_platform * s.task.dt;
  EXPECT_LE(std::abs(path[1].x() - path[0].x()), 0.5 * reach + 1e-12);
  EXPECT_LE(std::abs(path[2].x() - path[1].x()), 0.8 * reach + 1e-12);
  // The five uncapped steps to P1 are equal and cover the rest.
  for (int i = 4; i <= 7; ++i) {
    EXPECT_NEAR((path[i] - path[i - 1]).norm(), (path[3] - path[2]).norm(), 1e-12) << i;
  }
  EXPECT_EQ(path[7], s.task.waypoints[0].position);
  EXPECT_LE(MaxStep(path, 0, 7, 0), reach + 1e-12);
}

TEST(PlatformPath, ReportsAWaypointTheCapsCannotReachInTime) {
  const Scenario s = LoadExample("mopick_scenario1.yaml");
  std::vector<Eigen::VectorXd> scale(s.task.steps, Eigen::VectorXd::Constant(Config::Size(4), 0.5));
  std::vector<Violation> blocked;
  const std::vector<Eigen::Vector3d> path = PlatformPath(s, scale, &blocked);
  ASSERT_EQ(blocked.size(), 1u);  // start to P1 needs 0.30 m/s along x, the caps allow 0.2
  EXPECT_EQ(blocked[0].step, 8);
  EXPECT_NE(blocked[0].message.find("step 8"), std::string::npos) << blocked[0].message;
  EXPECT_EQ(path[7], s.task.waypoints[0].position);  // still covered, too fast
}

// Greedy plans are cached: several tests look at the same plan.
const Plan& GreedyPlanOf(const std::string& file) {
  static std::map<std::string, Plan> cache;
  auto it = cache.find(file);
  if (it == cache.end())
    it = cache.emplace(file, GreedyPlanner().Solve(LoadExample(file), {})).first;
  return it->second;
}

class BundledGreedy : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledGreedy, WalksToAFeasiblePlanThatPassesTheIndependentCheck) {
  const Scenario s = LoadExample(GetParam());
  const Plan& plan = GreedyPlanOf(GetParam());
  EXPECT_EQ(plan.status, PlanStatus::kFeasible) << plan.solver.message;
  EXPECT_EQ(plan.planner, "greedy");
  ASSERT_EQ(static_cast<int>(plan.nodes.size()), s.task.steps);
  const WrenchModel model = WrenchModelOf(s);
  for (const Violation& v : CheckNodes(s, model, plan.nodes)) ADD_FAILURE() << v.message;
  for (std::size_t i = 1; i < plan.nodes.size(); ++i) EXPECT_GE(plan.margins[i], 0) << i;
}

TEST_P(BundledGreedy, IsDeterministic) {
  const Plan again = GreedyPlanner().Solve(LoadExample(GetParam()), {});
  ASSERT_EQ(again.nodes.size(), GreedyPlanOf(GetParam()).nodes.size());
  for (std::size_t i = 0; i < again.nodes.size(); ++i) {
    EXPECT_EQ(again.nodes[i], GreedyPlanOf(GetParam()).nodes[i]) << i;
  }
}

// The paper's comparison (Section IV.A, Fig. 5) on the nodes as each planner returns them.
TEST_P(BundledGreedy, DirectTranscriptionHasTheBetterObjectiveAndMargins) {
  const Scenario s = LoadExample(GetParam());
  const Plan dt = TranscriptionPlanner(SolveWithIpopt, Formulation::kPaper).Solve(s, {});
  const Plan& greedy = GreedyPlanOf(GetParam());
  ASSERT_EQ(dt.status, PlanStatus::kOptimal);
  const PlanMetrics a = MeasurePlan(dt, s.robot.num_bases());
  const PlanMetrics b = MeasurePlan(greedy, s.robot.num_bases());
  RecordProperty("transcription_sum_mu", std::to_string(a.sum_margin));
  RecordProperty("greedy_sum_mu", std::to_string(b.sum_margin));
  RecordProperty("transcription_base_path_m", std::to_string(a.base_total));
  RecordProperty("greedy_base_path_m", std::to_string(b.base_total));
  std::printf(
      "%s: sum mu %.3f N (transcription) vs %.3f N (greedy); min mu %.3f vs %.3f N; "
      "bases' path %.3f m vs %.3f m\n",
      GetParam(), a.sum_margin, b.sum_margin, a.min_margin, b.min_margin, a.base_total,
      b.base_total);
  EXPECT_LT(dt.objective, greedy.objective);
  EXPECT_GT(a.sum_margin, b.sum_margin);
  EXPECT_GT(a.min_margin, b.min_margin);
}

INSTANTIATE_TEST_SUITE_P(Examples, BundledGreedy,
                         ::testing::Values("mopick_scenario1.yaml", "mopick_scenario2.yaml"));

// The paper's claim holds on scenario 2; on scenario 1 it does not (see docs/planners.md).
// The paper's comparison (Fig. 5), with its transcription started once as in the paper. (The
// best of the default three starts has a lower objective, -281.144 against -281.080, from more
// capacity margin, and its bases travel 20.3 m: more than the greedy planner's; docs/planners.md.)
TEST(Comparison, DirectTranscriptionBasesTravelLessOnScenarioTwo) {
  const Scenario s = LoadExample("mopick_scenario2.yaml");
  PlannerOptions single;
  single.starts = 1;
  const Plan dt = TranscriptionPlanner(SolveWithIpopt, Formulation::kPaper).Solve(s, single);
  const double dt_total = MeasurePlan(dt, 4).base_total;
  const double greedy_total = MeasurePlan(GreedyPlanOf("mopick_scenario2.yaml"), 4).base_total;
  EXPECT_LT(dt_total, greedy_total);
}

TEST(Greedy, SixBases) {
  const Scenario s = testing::WithRingOfBases(LoadExample("mopick_scenario2.yaml"), 6, 0.9);
  const Plan plan = GreedyPlanner().Solve(s, {});
  EXPECT_EQ(plan.status, PlanStatus::kFeasible) << plan.solver.message;
  for (const Violation& v : plan.violations) ADD_FAILURE() << v.message;
}

TEST(Greedy, BasesTooSlowToFollowAreInfeasibleAtTheStepTheyFallBehind) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  s.planner.max_speed_base = 0.01;
  const Plan plan = GreedyPlanner().Solve(s, {});
  EXPECT_EQ(plan.status, PlanStatus::kInfeasible);
  // The reach test finds before the walk the waypoints they cannot get to in time...
  const std::vector<Violation> reach = PrecheckTask(MakeRobotModel(s));
  ASSERT_FALSE(reach.empty());
  EXPECT_EQ(plan.violations.front().message, reach.front().message);
  // ...and the walk stops where they fall behind: its first violation is at that step.
  ASSERT_GT(plan.violations.size(), reach.size());
  const int step = plan.violations[reach.size()].step;
  EXPECT_GT(step, 1);
  EXPECT_NE(plan.solver.message.find("no admissible base move at step " + std::to_string(step)),
            std::string::npos)
      << plan.solver.message;
}

TEST(Greedy, WaypointOutOfReachIsInfeasibleWithTheReason) {
  const Scenario s = testing::WithUnreachableWaypoint(LoadExample("mopick_scenario1.yaml"));
  const Plan plan = GreedyPlanner().Solve(s, {});
  EXPECT_EQ(plan.status, PlanStatus::kInfeasible);
  ASSERT_FALSE(plan.violations.empty());
  // The 0.6 m cables break the start's lengths too.
  EXPECT_EQ(plan.violations[0].message,
            "step 1 (the start): cable 1 length 1.2 m > length_max 0.6 m");
  EXPECT_TRUE(testing::Names(plan.violations,
                             "waypoint P2 (step 32): cable 1 length >= 0.7 m > length_max 0.6 m"));
}

TEST(Greedy, HonoursTheTightenedSpeedAndClearanceBounds) {
  const Scenario s = LoadExample("mopick_scenario2.yaml");
  const int n = s.task.steps, p = s.robot.num_bases();
  PlannerOptions options;
  options.tightening.speed_scale.assign(n, Eigen::VectorXd::Constant(Config::Size(p), 0.6));
  options.tightening.clearance_margin.assign(n, Eigen::VectorXd::Constant(p, 0.05));
  const Plan plan = GreedyPlanner().Solve(s, options);
  ASSERT_TRUE(Planned(plan.status)) << plan.solver.message;
  const double reach = 0.6 * s.planner.max_speed_base * s.task.dt;
  for (int i = 1; i < n; ++i) {
    const Eigen::VectorXd d = plan.nodes[i] - plan.nodes[i - 1];
    for (int j = 0; j < p; ++j) {
      EXPECT_LE(Config::BaseOf(d, j).cwiseAbs().maxCoeff(), reach + 1e-12) << i;
      const double c = InflatedClearance(Config::BaseOf(plan.nodes[i], j),
                                         Inflation(s.robot.bases[j], s.environment), s.environment);
      EXPECT_GE(c, 0.05) << "node " << i << " base " << j;
    }
  }
}

TEST(PlanMetrics, PathLengthsAndMarginsOfAKnownPlan) {
  Plan plan;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(Config::Size(2));  // two bases
  plan.nodes = {x, x, x};
  plan.nodes[1] << 0.3, 0.4, 0, 1, 0, 0, 0, 0, 0;  // per base: x, y, heading
  plan.nodes[2] << 0.3, 0.4, 1, 1, 2, 0, 0, 0, 0;
  plan.margins = {-5, 2, 4};
  const PlanMetrics m = MeasurePlan(plan, 2);
  EXPECT_DOUBLE_EQ(m.platform_length, 1.5);
  EXPECT_DOUBLE_EQ(m.base_length[0], 3.0);
  EXPECT_DOUBLE_EQ(m.base_length[1], 0.0);
  EXPECT_DOUBLE_EQ(m.base_total, 3.0);
  EXPECT_DOUBLE_EQ(m.base_distance[1][0], 1.0);
  EXPECT_DOUBLE_EQ(m.min_margin, 2);  // node 1 is not part of Eq. (13)
  EXPECT_DOUBLE_EQ(m.mean_margin, 3);
  EXPECT_DOUBLE_EQ(m.sum_margin, 6);
  plan.nodes.resize(1);
  EXPECT_THROW(MeasurePlan(plan, 2), std::invalid_argument);
}

}  // namespace
}  // namespace mcdpr
