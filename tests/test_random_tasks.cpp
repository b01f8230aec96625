// SPDX-License-Identifier: BSD-3-Clause
// The random-task suite's generator (model/random_task.h), the repairs that hold the motion
// between the nodes at added points (motion_planning.h), and the first tasks of the suite.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "examples.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/model/random_task.h"
#include "mcdpr/model/resample.h"
#include "mcdpr/model/validation.h"
#include "mcdpr/nlp/solver.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/planning/drive_transcription.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"

namespace mcdpr {
namespace {

using testing::LoadExample;

std::vector<Scenario> Bundled() {
  return {LoadExample("mopick_scenario1.yaml"), LoadExample("mopick_scenario2.yaml")};
}

TEST(RandomTasks, EveryTaskOfTheSuiteIsAValidScenarioWithItsBasesStartingClear) {
  const std::vector<Scenario> bundled = Bundled();
  int rooms = 0, bases_seen[9] = {};
  for (int i = 0; i < 200; ++i) {
    const Scenario s = SuiteTask(bundled, i);
    const std::vector<ValidationIssue> issues = ValidateScenario(s);
    EXPECT_TRUE(issues.empty()) << s.name << ": " << issues[0].path << ": " << issues[0].message;
    for (const BaseSpec& b : s.robot.bases) {
      EXPECT_GE(InflatedClearance(b.start, Inflation(b, s.environment), s.environment), 0.0)
          << s.name << " " << b.name;
    }
    rooms += s.name.rfind("room_", 0) == 0;
    ++bases_seen[s.robot.num_bases()];
  }
  EXPECT_EQ(rooms, 100);
  for (int p = 3; p <= 8; ++p) EXPECT_GT(bases_seen[p], 0) << p << " bases";
}

TEST(RandomTasks, TheSameSeedGivesTheSameTaskAndAnotherSeedAnother) {
  const Scenario a = RandomRoom(7), b = RandomRoom(7), c = RandomRoom(8);
  ASSERT_EQ(a.robot.num_bases(), b.robot.num_bases());
  for (int j = 0; j < a.robot.num_bases(); ++j) {
    EXPECT_EQ(a.robot.bases[j].start, b.robot.bases[j].start);
    EXPECT_EQ(a.robot.bases[j].start_heading, b.robot.bases[j].start_heading);
  }
  ASSERT_EQ(a.task.waypoints.size(), b.task.waypoints.size());
  for (std::size_t w = 0; w < a.task.waypoints.size(); ++w)
    EXPECT_EQ(a.task.waypoints[w].position, b.task.waypoints[w].position);
  EXPECT_NE(a.task.waypoints[0].position, c.task.waypoints[0].position);
  const Scenario s1 = LoadExample("mopick_scenario1.yaml");
  const Scenario v = VariantOf(s1, 3), w = VariantOf(s1, 3);
  EXPECT_EQ(v.task.steps, w.task.steps);
  EXPECT_EQ(v.task.dt, w.task.dt);
  EXPECT_EQ(v.robot.platform_mass, w.robot.platform_mass);
  // The waypoints keep their times to within half a step.
  for (std::size_t k = 0; k < s1.task.waypoints.size(); ++k) {
    EXPECT_NEAR((v.task.waypoints[k].step - 1) * v.task.dt,
                (s1.task.waypoints[k].step - 1) * s1.task.dt, 0.5 * v.task.dt + 1e-9);
  }
}

// A constraint broken over a run of samples is held at the peak of the parabola through its
// worst sample and their neighbours, not at the worst sample.
TEST(MotionRepairs, ACheckPointGoesWhereTheViolationPeaksBetweenTheSamples) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  std::vector<Violation> samples;
  const double peak = 10.0037;
  for (int k = -3; k <= 3; ++k) {
    const double t = 10.0 + 0.01 * k;
    Violation v{15,
                ViolationKind::kCableLength,
                2e-3 - 5.0 * (t - peak) * (t - peak),
                "t = " + std::to_string(t) + " s: cable 2 length 2.5 m > length_max 2.5 m",
                t,
                -1};
    samples.push_back(v);
  }
  Tightening t;
  EXPECT_EQ(AddCheckTimes(s, samples, t), 1);
  ASSERT_EQ(t.check_times.size(), 1u);
  EXPECT_NEAR(t.check_times[0], peak, 1e-9);
  // Known already: nothing new, so the repairs stop and say why.
  EXPECT_EQ(AddCheckTimes(s, samples, t), 0);
}

// The multipliers of an NLP laid onto the same NLP with points added at the ends of its sets
// and blocks: the old entries where they were, zero (or the new initial point) for the new.
TEST(MotionRepairs, MultipliersAndPointExtendOntoTheNlpWithAddedPoints) {
  const Scenario s = Resampled(LoadExample("mopick_scenario1.yaml"), 5);
  const WrenchModel model = WrenchModelOf(s);
  TranscriptionSpec spec = TaskSpec(s);
  const auto small = BuildDriveTranscription(s, model, spec, nullptr);
  spec.tightening.check_times = {1.1, 2.4};
  auto large = BuildDriveTranscription(s, model, spec, nullptr);
  ASSERT_GT(large->num_variables(), small->num_variables());
  ASSERT_GT(large->num_constraints(), small->num_constraints());
  Multipliers m;
  for (int v = 0; v < small->num_variables(); ++v) {
    m.lower.push_back(v + 0.5);
    m.upper.push_back(-v);
    m.x.push_back(1000 + v);
  }
  for (int r = 0; r < small->num_constraints(); ++r) m.constraints.push_back(r + 0.25);
  m.shape = small->Shape();
  for (double& v : large->initial_point()) v = -7;
  const Multipliers e = ExtendedTo(m, *large, GrowsWithCheckPoints);
  ASSERT_TRUE(e.Fit(large->num_variables(), large->num_constraints()));
  ASSERT_EQ(e.x.size(), e.lower.size());
  // Variable by variable: a set's old entries keep their values, its new ones are new.
  int old_at = 0, new_at = 0;
  for (std::size_t k = 0; k < m.shape.variable_sets.size(); ++k) {
    const int old_size = m.shape.variable_sets[k].second;
    const int new_size = e.shape.variable_sets[k].second;
    for (int a = 0; a < new_size; ++a) {
      if (a < old_size) {
        EXPECT_EQ(e.lower[new_at + a], m.lower[old_at + a]);
        EXPECT_EQ(e.x[new_at + a], m.x[old_at + a]);
      } else {
        EXPECT_EQ(e.lower[new_at + a], 0.0);
        EXPECT_EQ(e.x[new_at + a], -7.0);
      }
    }
    old_at += old_size;
    new_at += new_size;
  }
  // The rows of each block likewise.
  old_at = new_at = 0;
  for (std::size_t k = 0; k < m.shape.constraint_blocks.size(); ++k) {
    const int old_size = m.shape.constraint_blocks[k].second;
    const int new_size = e.shape.constraint_blocks[k].second;
    for (int a = 0; a < new_size; ++a)
      EXPECT_EQ(e.constraints[new_at + a], a < old_size ? m.constraints[old_at + a] : 0.0);
    old_at += old_size;
    new_at += new_size;
  }
  // Another NLP (N doubled) is not an extension of it.
  const Scenario finer = Resampled(s, 9);
  EXPECT_TRUE(ExtendedTo(m, *BuildDriveTranscription(finer, model, TaskSpec(finer), nullptr),
                         GrowsWithCheckPoints)
                  .empty());
}

// The first tasks of the suite, planned as `mcdpr plan` plans them (each solve limited to 20 s, the
// whole to 60 s):
// one verdict for each. A plan that counts as planned breaks no constraint at its nodes nor at
// 100 Hz between them; any other names what blocks it, and when the motion still breaks a
// constraint, why the repairs stopped. (How many of them plan is the benchmark's figure,
// docs/benchmarks.md.)
class SuiteTasks : public ::testing::TestWithParam<int> {};

TEST_P(SuiteTasks, EndPlannedWithAFeasibleMotionOrNameWhatBlocksThem) {
  const Scenario task = SuiteTask(Bundled(), GetParam());
  const TranscriptionPlanner planner(SolveWithIpopt);
  PlannerOptions options;
  options.threads = 1;
  options.solver.time_limit_s = 20;
  // And 60 s for the whole: a plan stopped there is `failed`, and says so.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  options.keep_going = [deadline] { return std::chrono::steady_clock::now() < deadline; };
  const MotionPlan motion = PlanMotion(planner, task, options);
  const Plan& plan = motion.plan;
  if (Planned(plan.status)) {
    EXPECT_TRUE(plan.motion_checked) << task.name;
    for (const Violation& v : plan.violations) ADD_FAILURE() << task.name << ": " << v.message;
    for (const Violation& v : plan.motion_violations)
      ADD_FAILURE() << task.name << ": between the nodes: " << v.message;
    return;
  }
  const bool named =
      !plan.violations.empty() || !plan.motion_violations.empty() || !plan.solver.message.empty();
  EXPECT_TRUE(named) << task.name << ": " << ToString(plan.status) << " without a reason";
  if (plan.refused) EXPECT_FALSE(plan.violations.empty()) << task.name;
  if (!plan.refused && !plan.motion_violations.empty() && plan.violations.empty())
    EXPECT_FALSE(plan.repair_note.empty())
        << task.name << ": " << plan.motion_violations[0].message;
}

INSTANTIATE_TEST_SUITE_P(First, SuiteTasks, ::testing::Range(0, 12));

}  // namespace
}  // namespace mcdpr
