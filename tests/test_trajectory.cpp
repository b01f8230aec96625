// SPDX-License-Identifier: BSD-3-Clause
// Motion profiles and robot commands: the splines' boundary and continuity conditions, the
// commands reproducing the planned paths, the command files agreeing with the motion, and the
// check between the nodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <sstream>

#include "examples.h"
#include "mcdpr/io/motion_csv.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/planning/plan_check.h"
#include "mcdpr/planning/transcription.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "mcdpr/trajectory/motion_check.h"
#include "test_robots.h"

namespace mcdpr {
namespace {

TEST(CubicSpline, InterpolatesWithZeroEndVelocityAndAccelerationAndIsC2) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> value(-2.0, 2.0), gap(0.2, 1.5);
  std::uniform_int_distribution<int> count(2, 40);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = count(rng);
    std::vector<double> t = {0.0}, q = {value(rng)};
    for (int i = 1; i < n; ++i) {
      t.push_back(t.back() + gap(rng));
      q.push_back(value(rng));
    }
    const CubicSpline s(t, q);
    for (int i = 0; i < n; ++i) ASSERT_NEAR(s.Value(t[i]), q[i], 1e-9) << trial;
    EXPECT_NEAR(s.Derivative(t.front()), 0, 1e-9);
    EXPECT_NEAR(s.SecondDerivative(t.front()), 0, 1e-9);
    EXPECT_NEAR(s.Derivative(t.back()), 0, 1e-9);
    EXPECT_NEAR(s.SecondDerivative(t.back()), 0, 1e-9);
    // Continuity of s, s', s'' across every knot (the two extra ones included): the jump over
    // a width of 2 delta vanishes like delta (it would stay finite across a discontinuity).
    const double delta = 1e-7;
    for (std::size_t k = 1; k + 1 < s.knots().size(); ++k) {
      const double a = s.knots()[k] - delta, b = s.knots()[k] + delta;
      EXPECT_LT(std::abs(s.Value(a) - s.Value(b)), 1e-5);
      EXPECT_LT(std::abs(s.Derivative(a) - s.Derivative(b)), 1e-4);
      EXPECT_LT(std::abs(s.SecondDerivative(a) - s.SecondDerivative(b)), 1e-3);
    }
  }
}

TEST(CubicSpline, RejectsBadInput) {
  EXPECT_THROW(CubicSpline({0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 1.0}, {1.0}), std::invalid_argument);
}

const MotionPlan& Scenario1Motion() {
  static const MotionPlan motion = [] {
    const Scenario s = testing::LoadExample("mopick_scenario1.yaml");
    return PlanMotion(TranscriptionPlanner(SolveWithIpopt), s, {});
  }();
  return motion;
}

// Back from wheel speeds to (v, omega), each held until the next sample as the command files
// specify, then the unicycle x' = v cos th, y' = v sin th, th' = omega, integrated with 20
// midpoint sub-steps per sample period: the positions it drives through, one per sample.
std::vector<Eigen::Vector2d> DriveWheels(const MotionPlan& m, int j) {
  const BaseSpec& base = m.scenario.robot.bases[j];
  Eigen::Vector2d pos = Config::BaseOf(m.samples[0].x, j);
  double th = m.commands[0].bases[j].heading;
  std::vector<Eigen::Vector2d> out = {pos};
  for (std::size_t k = 0; k + 1 < m.samples.size(); ++k) {
    const BaseCommand& c = m.commands[k].bases[j];
    const double v = base.wheel_radius * (c.wheel_right + c.wheel_left) / 2;
    const double w = base.wheel_radius * (c.wheel_right - c.wheel_left) / base.wheel_separation;
    constexpr int kSub = 20;
    const double h = (m.samples[k + 1].t - m.samples[k].t) / kSub;
    for (int i = 0; i < kSub; ++i) {
      const double mid = th + 0.5 * h * w;
      pos += h * v * Eigen::Vector2d(std::cos(mid), std::sin(mid));
      th += h * w;
    }
    out.push_back(pos);
  }
  return out;
}

TEST(RobotCommands, WheelSpeedsStayWithinTheirLimitAndDriveTheReportedPoses) {
  const MotionPlan& m = Scenario1Motion();
  ASSERT_EQ(m.plan.status, PlanStatus::kOptimal);
  for (int j = 0; j < m.scenario.robot.num_bases(); ++j) {
    const BaseSpec& base = m.scenario.robot.bases[j];
    const std::vector<Eigen::Vector2d> driven = DriveWheels(m, j);
    double worst = 0;
    for (std::size_t k = 0; k < m.samples.size(); ++k) {
      const BaseCommand& c = m.commands[k].bases[j];
      EXPECT_LE(std::max(std::abs(c.wheel_left), std::abs(c.wheel_right)),
                base.max_wheel_speed + 1e-9);
      worst = std::max(worst, (driven[k] - c.position).norm());
    }
    EXPECT_LT(worst, 1e-3) << "base " << base.name;
  }
}

// Where a pose's tipping conditions fail (the bundled start raised to 1 m, held at the worst
// heading), no feasible tension vector exists, but the winches still get one that holds the
// platform within their limits.
TEST(RobotCommands, TheWinchesHoldThePlatformWhereNoFeasibleTensionExists) {
  Scenario s = testing::LoadExample("mopick_scenario1.yaml");
  s.robot.tipping_heading = TippingHeading::kWorstCase;
  const WrenchModel model = WrenchModelOf(s);
  const int size = Config::Size(4);
  MotionSample start{0, StartState(s), Eigen::VectorXd::Zero(size), Eigen::VectorXd::Zero(size)};
  start.x[2] = 1.0;  // shallow cables: the worst heading tips
  MotionSample inside = start;
  inside.t = 0.01;
  inside.x.head<2>() = Eigen::Vector2d(1.2, 2.0);
  inside.x[2] = 0.7;  // lower: steeper cables, feasible for every heading
  const std::vector<CommandSample> c = MakeCommands(s, model, {start, inside});
  ASSERT_LT(model.Evaluate(start.x).margin.value, 0);
  EXPECT_EQ(c[0].tensions.size(), 0);
  ASSERT_EQ(c[0].holding.size(), 4);
  Eigen::Matrix3Xd w(3, 4);
  const PoseEvaluation e = model.Evaluate(start.x);
  for (int j = 0; j < 4; ++j) w.col(j) = e.cables[j].direction;
  EXPECT_LT((w * c[0].holding - model.rws().center).norm(), 1e-8);
  EXPECT_GE(c[0].holding.minCoeff(), s.robot.cables.tension_min - 1e-9);
  EXPECT_LE(c[0].holding.maxCoeff(), s.robot.cables.tension_max + 1e-9);
  // A feasible pose's feedforward is its feasible tension vector.
  ASSERT_GT(model.Evaluate(inside.x).margin.value, 0);
  ASSERT_EQ(c[1].tensions.size(), 4);
  EXPECT_EQ(c[1].holding, c[1].tensions);
}

// The motion check reports the tracking error that the wheel speeds really produce: a base without
// a tracking violation is within 1 cm of its plan, and a reported error is the driven one.
TEST(RobotCommands, DrivenPathsAreWithinOneCentimetreWhereNoTrackingErrorIsReported) {
  const MotionPlan& m = Scenario1Motion();
  for (int j = 0; j < m.scenario.robot.num_bases(); ++j) {
    const BaseSpec& base = m.scenario.robot.bases[j];
    const std::vector<Eigen::Vector2d> driven = DriveWheels(m, j);
    double worst = 0;
    for (std::size_t k = 0; k < m.samples.size(); ++k)
      worst = std::max(worst, (driven[k] - Config::BaseOf(m.samples[k].x, j)).norm());
    double reported = 0;
    for (const Violation& v : m.plan.motion_violations) {
      if (v.kind == ViolationKind::kTracking && v.component == Config::Base(j))
        reported = std::max(reported, v.amount + kTrackingTolerance);
    }
    std::printf("base %s: driven path at most %.3g m from the plan, reported %.3g m\n",
                base.name.c_str(), worst, reported);
    if (reported == 0) {
      EXPECT_LT(worst, kTrackingTolerance) << "base " << base.name;
    } else {
      EXPECT_NEAR(worst, reported, 1e-3) << "base " << base.name;
    }
  }
}

// Issue 4: on both bundled scenarios the sampled motion passes every check, the wheel speeds
// reproducing every base's path within 1 cm among them.
TEST(MotionPlanning, BundledScenariosMoveFeasiblyBetweenTheNodes) {
  const Scenario s2 = testing::LoadExample("mopick_scenario2.yaml");
  const MotionPlan m2 = PlanMotion(TranscriptionPlanner(SolveWithIpopt), s2, {});
  for (const MotionPlan* m : {&Scenario1Motion(), &m2}) {
    EXPECT_EQ(m->plan.status, PlanStatus::kOptimal) << m->scenario.name;
    EXPECT_TRUE(m->plan.motion_checked);
    // The margin the motion holds is the least over its samples, the nodes among them.
    double least = std::numeric_limits<double>::infinity();
    for (const CommandSample& c : m->commands)
      if (c.t > 0) least = std::min(least, c.capacity_margin);
    EXPECT_EQ(m->plan.motion_min_margin, least);
    EXPECT_LE(m->plan.motion_min_margin,
              *std::min_element(m->plan.margins.begin() + 1, m->plan.margins.end()) + 1e-9);
    for (const Violation& v : m->plan.motion_violations)
      ADD_FAILURE() << m->scenario.name << ": " << v.message;
    std::printf("%s: %d repairs\n", m->scenario.name.c_str(), m->plan.repairs);
  }
}

std::vector<std::vector<double>> ParseCsv(const std::string& text,
                                          std::vector<std::string>* header) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header->push_back(cell);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string cell; std::getline(ss, cell, ',');)
      row.push_back(cell.empty() ? NAN : std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(CommandFiles, CableLengthsAreTheDistancesOfTheSampledStates) {
  const MotionPlan& m = Scenario1Motion();
  std::vector<std::string> th, ch;
  const auto traj = ParseCsv(io::TrajectoryCsv(m), &th);
  const auto cables = ParseCsv(io::CablesCsv(m), &ch);
  ASSERT_EQ(traj.size(), m.samples.size());
  ASSERT_EQ(cables.size(), m.samples.size());
  EXPECT_EQ(th[1], "px_m");
  EXPECT_EQ(ch[1], "cable1_length_m");
  const int p = m.scenario.robot.num_bases();
  for (std::size_t k = 0; k < traj.size(); k += 7) {
    for (int j = 0; j < p; ++j) {
      const Eigen::Vector3d platform(traj[k][1], traj[k][2], traj[k][3]);
      const std::string name = m.scenario.robot.bases[j].name;
      const auto column = [&](const std::string& c) {
        return std::find(th.begin(), th.end(), name + c) - th.begin();
      };
      ASSERT_LT(column("_y_m"), static_cast<long>(th.size()));
      const Eigen::Vector3d exit(traj[k][column("_x_m")], traj[k][column("_y_m")],
                                 m.scenario.robot.bases[j].exit_height);
      EXPECT_NEAR(cables[k][1 + 5 * j], (exit - platform).norm(), 1e-8) << "row " << k;
    }
  }
  // 100 Hz by default, the end included.
  EXPECT_NEAR(traj[1][0] - traj[0][0], 0.01, 1e-12);
  EXPECT_NEAR(traj.back()[0], (m.scenario.task.steps - 1) * m.scenario.task.dt, 1e-9);
}

TEST(MotionCheck, FindsACornerCutBetweenFeasibleNodes) {
  // Base M1 of scenario 2 steps from one side of box_a (centre (2.6, 2.7), inflated radius
  // 0.6 m) to the other in one long step: both nodes are clear, the motion between is not.
  Scenario s = testing::LoadExample("mopick_scenario2.yaml");
  s.task.steps = 3;
  s.task.dt = 5.0;
  s.task.waypoints.clear();
  const WrenchModel model = WrenchModelOf(s);
  Eigen::VectorXd x0 =
      testing::StateOf({1.1, 1.5, 1.0}, {{0.3, 0.7}, {1.9, 0.7}, {1.9, 2.3}, {0.3, 2.3}});
  Eigen::VectorXd x1 = x0, x2 = x0;
  Config::BaseOf(x1, 0) << 1.9, 2.0;  // M1 south-west of box_a
  Config::BaseOf(x2, 0) << 3.3, 3.4;  // M1 north-east of box_a
  for (const Eigen::VectorXd* x : {&x1, &x2}) {
    for (const Violation& v : CheckPose(s, model, *x, "node", 0, -1)) {
      EXPECT_NE(v.kind, ViolationKind::kClearance) << v.message;
    }
  }
  Plan plan;
  plan.nodes = {x0, x1, x2};
  plan.dt = s.task.dt;
  plan.margins.assign(3, 0.0);
  plan.tensions.assign(3, Eigen::VectorXd());
  const MotionPlan m = ProfilePlan(s, plan, 50.0);
  bool found = false;
  for (const Violation& v : m.plan.motion_violations) {
    if (v.kind == ViolationKind::kClearance && v.message.find("base M1") != std::string::npos &&
        v.message.find("box_a") != std::string::npos) {
      found = true;
      EXPECT_GT(v.time, 5.0);
      EXPECT_LT(v.time, 10.0);
    }
  }
  EXPECT_TRUE(found);

  // The repair tightens the clearance of M1 alone, at the nodes around the cut.
  Tightening t;
  ASSERT_TRUE(TightenAround(s, m.sample_violations, t));
  ASSERT_EQ(t.clearance_margin.size(), 3u);
  EXPECT_EQ(t.clearance_margin[0][0], 0.0);  // the start is given
  for (int node = 1; node < 3; ++node) {
    EXPECT_GT(t.clearance_margin[node][0], 0.0) << node;
    for (int j = 1; j < 4; ++j) EXPECT_EQ(t.clearance_margin[node][j], 0.0);
  }
  // The long step also breaks M1's speed bound: its max_speed shrinks, the others' do not.
  EXPECT_LT(t.speed_scale[2].segment<2>(3).minCoeff(), 1.0);
  EXPECT_EQ(t.speed_scale[2].head<3>().minCoeff(), 1.0);
  EXPECT_EQ(t.speed_scale[2].tail<6>().minCoeff(), 1.0);
}

// The cable check is exact: a thin pillar and a thin table between the points a 5-point sample
// of the cable would test are found, their depth is the closed form's, and it falls continuously
// to 0 as the cable leaves them.
TEST(CableCrossing, ExactDepthFindsWhatFivePointsAlongTheCableMiss) {
  const Eigen::Vector3d platform(0, 0, 1), exit(2, 0, 0);  // samples at x = 0, 0.5, ..., 2
  const Obstacle pillar{"pillar", {0.25, 0.02}, 0.05, 2.5};
  const Table shelf{"shelf", {1.25, 0}, {0.04, 1.0}, 1.0};
  for (int k = 0; k <= 4; ++k) {
    const Eigen::Vector3d q = platform + 0.25 * k * (exit - platform);
    EXPECT_GT((q.head<2>() - pillar.center).norm(), pillar.radius) << k;
    EXPECT_GT(std::abs(q.x() - shelf.center.x()), 0.5 * shelf.size.x()) << k;
  }
  // The cable's plan view is the x axis: 2 cm from the pillar's axis, 5 cm radius.
  EXPECT_NEAR(SegmentDepthInObstacle(platform, exit, pillar), 0.03, 1e-12);
  // Through the shelf's 4 cm along x, from z = 0.385 down to 0.365: 4 cm of x and 2 cm of z.
  EXPECT_NEAR(SegmentDepthInTable(platform, exit, shelf), 0.04 * std::sqrt(1.25), 1e-12);
  double before = SegmentDepthInObstacle(platform, exit, pillar);
  for (int k = 1; k <= 40; ++k) {
    const Eigen::Vector3d away = exit - Eigen::Vector3d(0, 0.005 * k, 0);
    const Eigen::Vector3d moved = platform - Eigen::Vector3d(0, 0.005 * k, 0);
    const double depth = SegmentDepthInObstacle(moved, away, pillar);
    EXPECT_LE(depth, before + 1e-12) << k;
    EXPECT_LE(before - depth, 0.005 + 1e-12) << k;  // no jump
    before = depth;
  }
  EXPECT_EQ(before, 0.0);
  // Above the shelf's top, or only touching a face: clear.
  EXPECT_EQ(SegmentDepthInTable({0, 0, 1.2}, {2, 0, 1.1}, shelf), 0.0);
  EXPECT_EQ(SegmentDepthInTable({1.23, -2, 0.5}, {1.23, 2, 0.5}, shelf), 0.0);
}

// One verdict for every planner: a cable through a table and wheel commands faster than
// max_wheel_acceleration are violations of the motion, not warnings.
TEST(MotionCheck, CableCrossingsAndWheelAccelerationsAreViolations) {
  Scenario s = testing::LoadExample("mopick_scenario1.yaml");
  const WrenchModel model = WrenchModelOf(s);
  const Eigen::VectorXd x = StartState(s);
  std::vector<MotionSample> samples(3);
  std::vector<CommandSample> commands(3);
  for (int k = 0; k < 3; ++k) {
    samples[k].t = 0.01 * k;
    samples[k].x = x;
    samples[k].v = Eigen::VectorXd::Zero(x.size());
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      BaseCommand c;
      c.position = Config::BaseOf(x, j);
      commands[k].bases.push_back(c);
    }
  }
  // Base M1's left wheel from rest to 1 rad/s in one 10 ms period: 100 rad/s^2 > 25.
  commands[2].bases[0].wheel_left = 1.0;
  // A table under the platform, between it and base M2's exit point.
  const Eigen::Vector3d p = x.head<3>(), a = ExitPoint(s.robot, x, 1);
  const Eigen::Vector3d mid = 0.5 * (p + a);
  s.environment.tables.push_back(Table{"T9", mid.head<2>(), {0.1, 0.1}, mid.z() + 0.05});
  const MotionCheck check = CheckMotion(s, model, samples, commands);
  bool crossing = false, acceleration = false;
  for (const Violation& v : check.violations) {
    if (v.kind == ViolationKind::kCableCrossing) {
      crossing = true;
      EXPECT_NE(v.message.find("cable 2 passes through table T9"), std::string::npos) << v.message;
      EXPECT_GT(v.amount, 0.0);
    }
    if (v.kind == ViolationKind::kWheelAcceleration) {
      acceleration = true;
      EXPECT_NE(v.message.find("base M1"), std::string::npos) << v.message;
      EXPECT_NEAR(v.amount, 100.0 - s.robot.bases[0].max_wheel_acceleration, 1e-9);
      EXPECT_NEAR(v.time, 0.02, 1e-12);
    }
  }
  EXPECT_TRUE(crossing);
  EXPECT_TRUE(acceleration);
}

TEST(MotionCheck, TightenedBoundsReachTheNlp) {
  const Scenario s = testing::LoadExample("mopick_scenario1.yaml");
  const WrenchModel model = WrenchModelOf(s);
  TranscriptionSpec spec = TaskSpec(s);
  const int n = s.task.steps, size = Config::Size(4);
  spec.tightening.speed_scale.assign(n, Eigen::VectorXd::Ones(size));
  spec.tightening.bound_margin.assign(n, Eigen::VectorXd::Zero(size));
  spec.tightening.speed_scale[5][Config::Base(0, 1)] = 0.5;     // base M1 y at node 5
  spec.tightening.bound_margin[6][Config::Platform(2)] = 0.01;  // platform z at node 6
  TranscriptionLayout layout;
  const auto tight = BuildTranscription(s, model, spec, &layout);
  const auto plain = BuildTranscription(s, model, TaskSpec(s), nullptr);
  const int v = layout.Velocity(5, 4), z = layout.State(6, 2);
  EXPECT_DOUBLE_EQ(tight->upper(v), 0.5 * plain->upper(v));
  EXPECT_DOUBLE_EQ(tight->lower(z), plain->lower(z) + 0.01);
  EXPECT_DOUBLE_EQ(tight->upper(z), plain->upper(z) - 0.01);
  spec.tightening.speed_scale.resize(3);
  EXPECT_THROW(BuildTranscription(s, model, spec, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace mcdpr

namespace mcdpr {
namespace {

// A duration or rate that would make more than kMaxSamples samples (or none that can be counted)
// is refused with its values instead of overflowing the count.
TEST(SampleTimes, RefusesCountsAboveTheLimitAndNonFiniteDurations) {
  EXPECT_EQ(SampleTimes(1.0, 10).size(), 11u);
  EXPECT_THROW(SampleTimes(1e6, 100), std::invalid_argument);
  EXPECT_THROW(SampleTimes(1e300, 100), std::invalid_argument);
  EXPECT_THROW(SampleTimes(std::numeric_limits<double>::quiet_NaN(), 100), std::invalid_argument);
  EXPECT_THROW(SampleTimes(1.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace mcdpr
