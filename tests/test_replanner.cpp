// SPDX-License-Identifier: BSD-3-Clause
// The receding-horizon replanner (orchestration/replanner.h) and its closed loop in MuJoCo
// (simulation/closed_loop.h), on scenario 1's drive plan and the person of
// examples/crossing_actual.yaml, who crosses M3's way at t = 16-28 s.
#include <gtest/gtest.h>

#include "examples.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/orchestration/replanner.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/simulation/closed_loop.h"
#include "mcdpr/solvers/ipopt_solver.h"

namespace mcdpr {
namespace {

using testing::LoadExample;

// Scenario 1's default plan, made once for the whole suite.
const MotionPlan& ScenarioOnePlan() {
  static const MotionPlan plan = PlanMotion(TranscriptionPlanner(SolveWithIpopt),
                                            LoadExample("mopick_scenario1.yaml"), PlannerOptions{});
  return plan;
}

std::vector<MovingObstacle> Person() {
  return LoadExample("crossing_actual.yaml").environment.moving_obstacles;
}

ReplannerOptions Deterministic() {
  ReplannerOptions o;
  o.deadline_s = 0;
  return o;
}

TEST(Replanner, ReplansFromTheMeasuredStateContinuously) {
  const MotionPlan& plan = ScenarioOnePlan();
  ASSERT_TRUE(Planned(plan.plan.status));
  Replanner replanner(plan.scenario, plan.plan, SolveWithIpopt, Deterministic());
  EXPECT_DOUBLE_EQ(replanner.grid_step(), 0.75);  // the plan's
  // A measured state 2 cm and 0.02 rad off the plan.
  DriveState measured = replanner.motion().StateAt(2.0);
  const DriveState planned = measured;
  measured.config[Config::Base(1, 0)] += 0.02;
  measured.config[Config::Heading(2)] += 0.02;
  const ReplanRecord r = replanner.Replan(2.0, measured, {});
  ASSERT_EQ(r.outcome, ReplanOutcome::kReplanned) << r.reason;
  // 2 s, then the plan's nodes at 2.25 .. 5.25 s: at least 3 s.
  EXPECT_EQ(r.horizon_nodes, 6);
  // It starts where the robot is, with its rates, and ends on the plan with the plan's rates.
  const DriveState start = replanner.motion().StateAt(2.0);
  EXPECT_NEAR((start.config - measured.config).norm(), 0, 1e-9);
  EXPECT_NEAR(start.rates.wheels[1].left, measured.rates.wheels[1].left, 1e-9);
  EXPECT_NEAR((start.platform_acceleration - planned.platform_acceleration).norm(), 0, 1e-6);
  const DriveProfile original(plan.scenario.robot, plan.plan.nodes, plan.plan.drive, plan.plan.dt);
  const DriveState end = replanner.motion().StateAt(5.25), reference = original.StateAt(5.25);
  EXPECT_NEAR((end.config - reference.config).norm(), 0, 1e-6);
  EXPECT_NEAR(end.rates.wheels[2].right, reference.rates.wheels[2].right, 1e-6);
  EXPECT_NEAR((end.platform_acceleration - reference.platform_acceleration).norm(), 0, 1e-5);
  // The next replan starts from the previous one, multipliers included.
  const ReplanRecord next = replanner.Replan(2.5, replanner.motion().StateAt(2.5), {});
  EXPECT_EQ(next.outcome, ReplanOutcome::kReplanned) << next.reason;
  EXPECT_TRUE(next.warm_start);
}

TEST(Replanner, RefusesBadOptionsAndAPlanWithoutRates) {
  const MotionPlan& plan = ScenarioOnePlan();
  ReplannerOptions o;
  o.period_s = 0;
  EXPECT_THROW(Replanner(plan.scenario, plan.plan, SolveWithIpopt, o), std::invalid_argument);
  Plan points = plan.plan;
  points.drive.clear();
  EXPECT_THROW(Replanner(plan.scenario, points, SolveWithIpopt, {}), std::invalid_argument);
}

// The same replans bit for bit, run again and on any number of threads.
TEST(Replanner, IsDeterministic) {
  const MotionPlan& plan = ScenarioOnePlan();
  const auto run = [&](int threads) {
    ReplannerOptions options = Deterministic();
    options.threads = threads;
    Replanner replanner(plan.scenario, plan.plan, SolveWithIpopt, options);
    std::vector<int> iterations;
    for (double t : {16.5, 17.0, 17.5}) {
      std::vector<MovingObstacle> seen;
      for (const MovingObstacle& o : Person()) seen.push_back(ConstantVelocityPrediction(o, t, 4));
      iterations.push_back(replanner.Replan(t, replanner.motion().StateAt(t), seen).iterations);
    }
    return std::make_pair(iterations, replanner.motion().Sample(100, 16.5));
  };
  // Again, and on one, two and three threads (the blocks of each evaluation spread over them).
  const auto a = run(1);
  for (int threads : {1, 2, 3}) {
    const auto b = run(threads);
    EXPECT_EQ(a.first, b.first) << threads;
    ASSERT_EQ(a.second.size(), b.second.size());
    for (std::size_t k = 0; k < a.second.size(); ++k)
      ASSERT_EQ(a.second[k].x, b.second[k].x) << threads << " threads, sample " << k;
  }
}

// Within the task's last two intervals the platform's spline has more conditions than unknowns
// (the acceleration at the start, rest at the end): the replanner keeps the motion
// without a solve, and still revises it with three intervals to go.
TEST(Replanner, KeepsTheMotionOfTheTasksLastTwoIntervalsWithoutASolve) {
  const MotionPlan& plan = ScenarioOnePlan();
  Replanner replanner(plan.scenario, plan.plan, SolveWithIpopt, Deterministic());
  const double two_left = replanner.motion().duration() - 2 * plan.scenario.task.dt;
  const double three_left = two_left - 0.5;
  const ReplanRecord three =
      replanner.Replan(three_left, replanner.motion().StateAt(three_left), {});
  EXPECT_EQ(three.horizon_nodes, 4);
  EXPECT_GT(three.iterations, 0);
  const ReplanRecord two = replanner.Replan(two_left, replanner.motion().StateAt(two_left), {});
  EXPECT_EQ(two.outcome, ReplanOutcome::kKeptPrevious) << two.reason;
  EXPECT_EQ(two.iterations, 0);
  EXPECT_NE(two.reason.find("too few"), std::string::npos) << two.reason;
}

// A replan that cannot meet its deadline takes the fallback: the current motion while it keeps
// clear of the predicted obstacles until a later replan could still stop the robot, else a stop
// that keeps the wrench constraints.
TEST(Replanner, ADeadlineThatCannotBeMetFallsBack) {
  const MotionPlan& plan = ScenarioOnePlan();
  ReplannerOptions o;
  o.deadline_s = 1e-4;
  Replanner replanner(plan.scenario, plan.plan, SolveWithIpopt, o);
  const ReplanRecord clear = replanner.Replan(2.0, replanner.motion().StateAt(2.0), {});
  EXPECT_EQ(clear.outcome, ReplanOutcome::kKeptPrevious);
  EXPECT_FALSE(clear.reason.empty());
  const auto seen_at = [](double t) {
    std::vector<MovingObstacle> seen;
    for (const MovingObstacle& p : Person()) seen.push_back(ConstantVelocityPrediction(p, t, 4));
    return seen;
  };
  // Seen at 17 s, the person reaches M3's path about 3 s later: there is time to try again.
  const ReplanRecord early = replanner.Replan(17.0, replanner.motion().StateAt(17.0), seen_at(17));
  EXPECT_EQ(early.outcome, ReplanOutcome::kKeptPrevious) << early.reason;
  // At 19.5 s the person is a second away: the robot stops.
  const ReplanRecord blocked =
      replanner.Replan(19.5, replanner.motion().StateAt(19.5), seen_at(19.5));
  EXPECT_EQ(blocked.outcome, ReplanOutcome::kStopping) << blocked.reason;
  EXPECT_TRUE(blocked.stop_keeps_wrench);
  EXPECT_TRUE(replanner.motion().stopped());
  const DriveState rest = replanner.motion().StateAt(30.0);
  EXPECT_EQ(rest.rates.platform_velocity.norm(), 0.0);
  EXPECT_EQ(rest.rates.wheels[0].left, 0.0);
}

TEST(Replanner, AStopKeepsTheWheelAndSpeedBounds) {
  const MotionPlan& plan = ScenarioOnePlan();
  const Scenario& s = plan.scenario;
  const DriveProfile profile(s.robot, plan.plan.nodes, plan.plan.drive, plan.plan.dt);
  for (double t : {2.0, 6.0, 10.0, 20.0}) {
    const DriveState from = profile.StateAt(t);
    const DriveProfile stop = ControlledStop(s, from, 0.25);
    EXPECT_LE(stop.duration(), 8.0);
    const DriveState end = stop.StateAt(stop.duration());
    EXPECT_NEAR(end.rates.platform_velocity.norm(), 0, 1e-12);
    EXPECT_NEAR(end.platform_acceleration.norm(), 0, 1e-9);
    const DriveState begin = stop.StateAt(0);
    EXPECT_NEAR((begin.platform_acceleration - from.platform_acceleration).norm(), 0, 1e-9);
    for (int k = 0; k <= 200; ++k) {
      const double u = stop.duration() * k / 200;
      for (int j = 0; j < s.robot.num_bases(); ++j) {
        const BaseSpec& b = s.robot.bases[j];
        const WheelState w = stop.Wheels(u, j);
        EXPECT_LE(std::abs(w.left), b.max_wheel_speed + 1e-9);
        EXPECT_LE(std::abs(w.right_acceleration), b.max_wheel_acceleration + 1e-6) << t << " " << u;
        EXPECT_LE(std::abs(w.left_acceleration), b.max_wheel_acceleration + 1e-6) << t << " " << u;
      }
      EXPECT_LE(stop.At(u).v.head<3>().cwiseAbs().maxCoeff(), s.planner.max_speed_platform + 1e-6);
    }
  }
}

// The bundled example: the open-loop plan touches the person; replanned every 0.5 s from the
// simulated state, the run validates.
TEST(ClosedLoop, TheReplannedRunLetsThePersonThroughAndTheOpenLoopDoesNot) {
  const MotionPlan& plan = ScenarioOnePlan();
  Scenario world = plan.scenario;
  world.environment.moving_obstacles = Person();
  sim::SimulationOptions open_options;
  open_options.base_motion = BaseMotion::kDrive;
  const sim::SimulationResult open =
      sim::Simulate(world, plan.samples, plan.commands, open_options);
  bool touched = false;
  for (const sim::Contact& c : open.summary.contacts)
    touched = touched || c.what.find("moving obstacle person") != std::string::npos;
  EXPECT_TRUE(touched);
  const sim::ClosedLoopResult loop = sim::SimulateClosedLoop(plan.scenario, plan.plan, Person(),
                                                             SolveWithIpopt, Deterministic(), 100);
  const std::vector<std::string> failures = sim::Failures(world, loop.simulation.summary);
  EXPECT_TRUE(failures.empty()) << failures.front();
  EXPECT_FALSE(loop.stopped);
  EXPECT_LE(loop.simulation.summary.max_error, 0.01);
  EXPECT_NEAR(loop.simulation.summary.duration, 34.5, 0.02);
  ASSERT_FALSE(loop.replans.empty());
  int replanned = 0;
  for (const ReplanRecord& r : loop.replans) replanned += r.outcome == ReplanOutcome::kReplanned;
  EXPECT_GT(replanned, static_cast<int>(loop.replans.size()) / 2);
  // Most replans are taken at their first check (after one round of iterations); the one where
  // the person first stands in the motion's way (t = 17 s) takes more rounds and is still taken.
  const int round = ReplannerOptions{}.round_iterations;
  int one_round = 0;
  bool more_rounds_taken = false;
  for (const ReplanRecord& r : loop.replans) {
    one_round += r.iterations <= round;
    more_rounds_taken =
        more_rounds_taken || (r.iterations > round && r.outcome == ReplanOutcome::kReplanned);
  }
  EXPECT_GT(one_round, 3 * static_cast<int>(loop.replans.size()) / 4);
  EXPECT_TRUE(more_rounds_taken);
}

// Four stationary moving obstacles 15 m outside the floor, the robot's plan made with them and its
// closed loop replanned against them: they can touch no base and no cable, so the plan is scenario
// 1's own, bit for bit, and the closed loop validates (their slack rows once changed the horizon
// NLPs until a base ended 3.3 cm off its path).
TEST(ClosedLoop, MovingObstaclesFarOutsideTheFloorChangeNothing) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  const Eigen::Vector2d far[] = {{-15, 1}, {22, 4}, {2, -15}, {5, 20}};
  for (int k = 0; k < 4; ++k) {
    MovingObstacle o;
    o.name = "far" + std::to_string(k);
    o.radius = 0.3;
    o.height = 1.7;
    o.path = {{0.0, far[k]}};
    s.environment.moving_obstacles.push_back(o);
    EXPECT_FALSE(CanReachTheRobot(o, s.robot, s.environment));
  }
  const MotionPlan plan = PlanMotion(TranscriptionPlanner(SolveWithIpopt), s, PlannerOptions{});
  ASSERT_TRUE(Planned(plan.plan.status));
  EXPECT_EQ(plan.plan.nodes, ScenarioOnePlan().plan.nodes);
  const sim::ClosedLoopResult loop =
      sim::SimulateClosedLoop(plan.scenario, plan.plan, s.environment.moving_obstacles,
                              SolveWithIpopt, ReplannerOptions{}, 100);
  const std::vector<std::string> failures = sim::Failures(s, loop.simulation.summary);
  EXPECT_TRUE(failures.empty()) << failures.front();
  EXPECT_FALSE(loop.stopped);
}

}  // namespace
}  // namespace mcdpr
