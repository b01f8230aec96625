// SPDX-License-Identifier: BSD-3-Clause
// The differential-drive formulation: its kinematics against a fine integration, the Bezier
// bounds, every block's exact derivatives against finite differences, and the plans it makes.
#include <gtest/gtest.h>

#include <ostream>
#include <random>

#include "examples.h"
#include "mcdpr/kinematics/drive_kinematics.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/model/resample.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/planning/drive_transcription.h"
#include "mcdpr/planning/initial_guess.h"
#include "mcdpr/planning/plan_check.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "mcdpr/trajectory/drive_profile.h"
#include "nlp_check.h"
#include "test_robots.h"

namespace mcdpr {
namespace {

using testing::LoadExample;

drive::BaseInterval<double> RandomInterval(std::mt19937& rng) {
  std::uniform_real_distribution<double> speed(-20, 20), accel(-25, 25), where(-2, 2);
  return {where(rng),
          where(rng),
          where(rng),
          {speed(rng), accel(rng), speed(rng), accel(rng)},
          {speed(rng), accel(rng), speed(rng), accel(rng)}};
}

// The quadrature of the pose against RK4 with 20 000 steps of the unicycle driven by the same
// wheel splines, at wheel speeds up to 20 rad/s (turn rates up to 6 rad/s): within 10 um per
// interval (the worst case is recorded), a thousandth of the 1 cm the commands may drift from the
// written paths.
TEST(DriveKinematics, PoseAtMatchesAFineIntegration) {
  std::mt19937 rng(3);
  const drive::WheelGeometry g{0.035, 0.23};
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const drive::BaseInterval<double> b = RandomInterval(rng);
    const double h = trial % 2 ? 0.75 : 0.1875;
    const auto v = b.Speed(g), w = b.TurnRate(g);
    auto rate = [&](double t, const Eigen::Vector3d& q) {
      const double speed = drive::HermiteValue(v, h, t / h);
      return Eigen::Vector3d(speed * std::cos(q.z()), speed * std::sin(q.z()),
                             drive::HermiteValue(w, h, t / h));
    };
    for (double s : {0.3, 0.5, 1.0}) {
      Eigen::Vector3d q(b.x, b.y, b.theta);
      const int steps = 20000;
      const double dt = s * h / steps;
      for (int k = 0; k < steps; ++k) {
        const double t = k * dt;
        const Eigen::Vector3d k1 = rate(t, q), k2 = rate(t + dt / 2, q + dt / 2 * k1),
                              k3 = rate(t + dt / 2, q + dt / 2 * k2),
                              k4 = rate(t + dt, q + dt * k3);
        q += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      const drive::Pose2<double> p = drive::PoseAt(b, g, h, s);
      EXPECT_NEAR(p.theta, q.z(), 1e-10) << trial;
      const double error = std::hypot(p.x - q.x(), p.y - q.y());
      worst = std::max(worst, error);
      EXPECT_LT(error, 1e-5) << trial << " s " << s;
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", worst);
  RecordProperty("worst_error_m", text);
}

// Convex hull: a cubic whose control points lie within a bound stays within it, and so does its
// derivative with its Bernstein coefficients (randomised, 1000 samples per cubic).
// The closed-form weighted Hessian of the pose (what the base_path block hands IPOPT) against
// second-order automatic differentiation through the quadrature, on random intervals, for
// fractions inside the interval and at its end, with both weights at once.
TEST(DriveKinematics, PoseHessianEqualsSecondOrderAutomaticDifferentiation) {
  constexpr int K = 11;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> weight(-3, 3);
  const drive::WheelGeometry g{0.035, 0.23};
  for (int trial = 0; trial < 10; ++trial) {
    const drive::BaseInterval<double> b = RandomInterval(rng);
    const double v[K] = {b.x,        b.y,       b.theta,    b.left.p0, b.right.p0, b.left.v0,
                         b.right.v0, b.left.p1, b.right.p1, b.left.v1, b.right.v1};
    auto seeded = [&]<class J>(J*) {
      std::array<J, K> x;
      for (int k = 0; k < K; ++k) x[k] = J::Variable(v[k], k);
      return drive::BaseInterval<J>{
          x[0], x[1], x[2], {x[3], x[5], x[7], x[9]}, {x[4], x[6], x[8], x[10]}};
    };
    const double h = trial % 2 ? 0.75 : 0.3;
    for (double s : {0.0, 0.5, 1.0}) {
      const double wx = weight(rng), wy = weight(rng);
      // The members' Hessian in the variables' order: x and y (0, 1) have none.
      const drive::PoseHessian::Mat members = drive::PoseHessian(b, g, h, s).Weighted(wx, wy);
      constexpr int kAt[drive::PoseHessian::kMembers] = {2, 3, 5, 7, 9, 4, 6, 8, 10};
      Eigen::Matrix<double, K, K> hessian = Eigen::Matrix<double, K, K>::Zero();
      for (int a = 0; a < drive::PoseHessian::kMembers; ++a) {
        for (int c = 0; c < drive::PoseHessian::kMembers; ++c)
          hessian(kAt[a], kAt[c]) = members(a, c);
      }
      const drive::Pose2<ad::Jet2<K>> pose =
          drive::PoseAt(seeded(static_cast<ad::Jet2<K>*>(nullptr)), g, h, s);
      const Eigen::Matrix<double, K, K> automatic =
          wx * pose.x.HessianMatrix() + wy * pose.y.HessianMatrix();
      EXPECT_LE((hessian - automatic).cwiseAbs().maxCoeff(),
                1e-12 * std::max(1.0, automatic.cwiseAbs().maxCoeff()))
          << "trial " << trial << " s " << s;
      EXPECT_EQ(pose.theta.HessianMatrix().cwiseAbs().maxCoeff(), 0.0);  // theta is affine
    }
  }
}

TEST(DriveKinematics, BezierControlPointsBoundTheCubicAndItsRate) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> d(-3, 3);
  for (int trial = 0; trial < 200; ++trial) {
    const drive::HermiteEnds<double> e{d(rng), d(rng), d(rng), d(rng)};
    const double h = 0.2 + std::abs(d(rng));
    const double value_bound =
        std::max({std::abs(e.p0), std::abs(e.p1), std::abs(drive::BezierInner(e, h, 0)),
                  std::abs(drive::BezierInner(e, h, 1))});
    const double rate_bound =
        std::max({std::abs(e.v0), std::abs(e.v1), std::abs(drive::BezierRateMiddle(e, h))});
    double value = 0, rate = 0;
    for (int k = 0; k <= 1000; ++k) {
      value = std::max(value, std::abs(drive::HermiteValue(e, h, k / 1000.0)));
      rate = std::max(rate, std::abs(drive::HermiteRate(e, h, k / 1000.0)));
    }
    EXPECT_LE(value, value_bound + 1e-12);
    EXPECT_LE(rate, rate_bound + 1e-12);
  }
}

// The Hermite pieces: the ends, the derivatives of the value, the integral.
TEST(DriveKinematics, HermiteEndsDerivativesAndIntegral) {
  const drive::HermiteEnds<double> e{0.3, -1.2, 1.1, 0.7};
  const double h = 0.6;
  EXPECT_DOUBLE_EQ(drive::HermiteValue(e, h, 0), 0.3);
  EXPECT_NEAR(drive::HermiteValue(e, h, 1), 1.1, 1e-15);
  EXPECT_NEAR(drive::HermiteRate(e, h, 0), -1.2, 1e-15);
  EXPECT_NEAR(drive::HermiteRate(e, h, 1), 0.7, 1e-15);
  const double step = 1e-5;
  double integral = 0;
  for (int k = 0; k < 100000; ++k)
    integral += drive::HermiteValue(e, h, (k + 0.5) / 100000) * h / 100000;
  EXPECT_NEAR(drive::HermiteIntegral(e, h, 1.0), integral, 1e-10);
  for (double s : {0.2, 0.7}) {
    const double fd = (drive::HermiteValue(e, h, s + step) - drive::HermiteValue(e, h, s - step)) /
                      (2 * step * h);
    EXPECT_NEAR(drive::HermiteRate(e, h, s), fd, 1e-8);
    const double fd2 =
        (drive::HermiteRate(e, h, s + step) - drive::HermiteRate(e, h, s - step)) / (2 * step * h);
    EXPECT_NEAR(drive::HermiteAcceleration(e, h, s), fd2, 1e-6);
  }
}

// Every block of the drive NLP (the paper's pose blocks at its points included, with a person
// and a cart crossing the bases): the exact
// Jacobian and Hessian against central differences, inside the declared pattern.
struct DriveBlocksCase {
  const char* file;
  bool crossing;  // with WithCrossingObstacles: the moving_clearance block, moving cable volumes
  // A replan's NLP (replanner.h): given start and end motions, a start time, a shorter first
  // interval, the tracking cost.
  bool replan = false;
  // With check points added by the repairs (motion_planning.h), one of them in the first interval.
  bool checks = false;
};
void PrintTo(const DriveBlocksCase& c, std::ostream* os) {
  *os << c.file << (c.crossing ? " with crossing obstacles" : "") << (c.replan ? ", a replan" : "")
      << (c.checks ? ", with check points" : "");
}

// A motion state off rest: every rate and the platform's acceleration nonzero.
DriveState MovingState(const Eigen::VectorXd& config, int p, double sign) {
  DriveState m;
  m.config = config;
  m.rates.platform_velocity = sign * Eigen::Vector3d(0.1, -0.05, 0.02);
  m.platform_acceleration = sign * Eigen::Vector3d(0.03, 0.02, -0.01);
  for (int j = 0; j < p; ++j) m.rates.wheels.push_back({2.0 + j, 1.5 - j, 0.5 * sign, -0.3});
  return m;
}

class EveryDriveBlock : public ::testing::TestWithParam<DriveBlocksCase> {};

TEST_P(EveryDriveBlock, DerivativesMatchFiniteDifferencesAndPattern) {
  for (const Eigen::Vector3d& disturbance :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 0.3, 1)}) {
    Scenario s = Resampled(LoadExample(GetParam().file), 5);
    if (GetParam().crossing) s = testing::WithCrossingObstacles(s);
    s.task.disturbance = disturbance;
    const WrenchModel model = WrenchModelOf(s);
    DriveLayout layout;
    TranscriptionSpec spec = TaskSpec(s);
    const std::vector<Eigen::VectorXd> guess = StraightFormationGuess(s).nodes;
    if (GetParam().replan) {
      const int p = s.robot.num_bases();
      spec.start_motion = MovingState(guess.front(), p, 1);
      spec.end_motion = MovingState(guess.back(), p, -1);
      spec.start_time = 10;
      spec.first_dt = 0.4 * spec.dt;  // a replan's first interval, from its time to a plan node
      for (const Eigen::VectorXd& g : guess) spec.reference.push_back(g.array() + 0.1);
      spec.weight_tracking = 10;
    }
    if (GetParam().checks) spec.tightening.check_times = {0.3 * s.task.dt, 2.71 * s.task.dt};
    const auto problem = BuildDriveTranscription(s, model, spec, &layout);
    if (GetParam().checks) EXPECT_EQ(layout.checks.size(), 2u);
    std::vector<double> x(problem->initial_point().begin(), problem->initial_point().end());
    FillDriveInitialPoint(s, model, layout, guess, {}, x);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05), weight(-1.0, 1.0);
    for (double& v : x) v += jitter(rng);
    int checked = 0;
    for (const auto* list : {&problem->constraints(), &problem->costs()}) {
      for (const auto& c : *list) {
        std::vector<double> w(c->rows());
        for (double& v : w) v = weight(rng);
        const testing::DerivativeReport r = testing::CheckDerivatives(*c, x, w);
        EXPECT_LT(r.jacobian_error, 1e-6) << c->name();
        EXPECT_LT(r.hessian_error, 1e-5) << c->name();
        EXPECT_EQ(r.outside_pattern, 0) << c->name();
        ++checked;
      }
    }
    // platform_c2, platform_end_acceleration, platform_speed, platform_interior, base_path,
    // wheel_bounds, the 5 pose blocks, moving_clearance (when crossing), cable_clearance;
    // margin, base_motion and wheel_effort (a replan: tracking and wheel_effort).
    EXPECT_EQ(checked, (GetParam().crossing ? 16 : 15) - (GetParam().replan ? 1 : 0));
  }
}

// The moving obstacles on one scenario: each case takes about 2 minutes under the sanitizers.
// Scenario two's cases take about a minute each sanitized (label slow, tests/CMakeLists.txt).
INSTANTIATE_TEST_SUITE_P(ScenarioOne, EveryDriveBlock,
                         ::testing::Values(DriveBlocksCase{"mopick_scenario1.yaml", true},
                                           DriveBlocksCase{"mopick_scenario1.yaml", false, false,
                                                           true}));
INSTANTIATE_TEST_SUITE_P(ScenarioTwo, EveryDriveBlock,
                         ::testing::Values(DriveBlocksCase{"mopick_scenario2.yaml", false},
                                           DriveBlocksCase{"mopick_scenario2.yaml", false, true}));

// No row couples more than one interval: the sparsity stays local (no global spline solve).
TEST(DriveTranscription, EveryRowTouchesOneIntervalAtMost) {
  const Scenario s = Resampled(LoadExample("mopick_scenario1.yaml"), 9);
  const WrenchModel model = WrenchModelOf(s);
  DriveLayout l;
  TranscriptionSpec spec = TaskSpec(s);
  // Check points too: each belongs to its interval alone.
  spec.tightening.check_times = {0.2 * s.task.dt, 3.9 * s.task.dt, 4.1 * s.task.dt};
  const auto problem = BuildDriveTranscription(s, model, spec, &l);
  ASSERT_EQ(l.checks.size(), 3u);
  // The nodes a variable belongs to (interior points: their interval's two ends).
  std::vector<std::pair<int, int>> span(problem->num_variables(), {-1, -1});
  for (int i = 0; i < l.num_nodes; ++i) {
    for (int a = 0; a < 6; ++a) span[l.platform + i * 6 + a] = {i, i};
    for (int j = 0; j < l.num_bases; ++j) {
      for (int c = 0; c < DriveLayout::kBasePerNode; ++c)
        span[l.base_sets[j] + i * DriveLayout::kBasePerNode + c] = {i, i};
    }
  }
  for (int q = 0; q < l.num_points(); ++q) {
    const int k = l.IsNode(q) ? q + 1 : l.IntervalOf(q);
    const std::pair<int, int> at = l.IsNode(q) ? std::make_pair(k, k) : std::make_pair(k, k + 1);
    if (!l.IsNode(q)) {
      for (int c = 0; c < Config::Size(l.num_bases); ++c) span[l.InteriorConfig(q, c)] = at;
    }
    for (int j = 0; j < l.num_bases; ++j) span[l.CapacityVar(q, j)] = at;
    span[l.MarginVar(q)] = at;
  }
  for (const auto& c : problem->constraints()) {
    const int nnz = c->JacobianNonzeros();
    std::vector<int> rows(nnz), cols(nnz);
    c->JacobianStructure(rows, cols);
    std::vector<std::pair<int, int>> row_span(c->rows(), {1 << 20, -1});
    for (int k = 0; k < nnz; ++k) {
      row_span[rows[k]].first = std::min(row_span[rows[k]].first, span[cols[k]].first);
      row_span[rows[k]].second = std::max(row_span[rows[k]].second, span[cols[k]].second);
    }
    for (int r = 0; r < c->rows(); ++r) {
      // The platform's continuity joins the two intervals around a node: three nodes.
      const int allowed = c->name() == "platform_c2" ? 2 : 1;
      EXPECT_LE(row_span[r].second - row_span[r].first, allowed) << c->name() << " row " << r;
    }
  }
}

// The plan's motion is its NLP's: at every node the profile is the node, and the wheel speeds
// and accelerations of the profile stay within their bounds at 1 kHz.
TEST(DriveProfile, PassesThroughItsNodesWithinItsWheelBounds) {
  const Scenario s = LoadExample("mopick_scenario1.yaml");
  const Plan plan = TranscriptionPlanner(SolveWithIpopt).Solve(s, {});
  ASSERT_EQ(plan.status, PlanStatus::kOptimal) << plan.solver.message;
  ASSERT_EQ(plan.drive.size(), plan.nodes.size());
  const DriveProfile profile(s.robot, plan.nodes, plan.drive, s.task.dt);
  for (std::size_t i = 0; i < plan.nodes.size(); ++i) {
    EXPECT_LT((profile.At(i * s.task.dt).x - plan.nodes[i]).norm(), 1e-6) << i;
  }
  for (double t = 0; t <= profile.duration(); t += 1e-3) {
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      const BaseSpec& b = s.robot.bases[j];
      const WheelState w = profile.Wheels(t, j);
      EXPECT_LE(std::max(std::abs(w.left), std::abs(w.right)), b.max_wheel_speed + 1e-6) << t;
      EXPECT_LE(std::max(std::abs(w.left_acceleration), std::abs(w.right_acceleration)),
                b.max_wheel_acceleration + 1e-6)
          << t;
      const MotionSample m = profile.At(t);
      EXPECT_LE(Config::BaseOf(m.v, j).norm(), s.planner.max_speed_base + 1e-6) << t;
    }
  }
}

}  // namespace
}  // namespace mcdpr

namespace mcdpr {
namespace {

// The smallest clearance of the bases' planned positions to the inflated moving obstacles over
// the motion's samples (m; negative: inside one).
double LeastMovingClearance(const MotionPlan& m, const Scenario& with_obstacles) {
  double least = std::numeric_limits<double>::infinity();
  for (const MotionSample& x : m.samples) {
    for (int j = 0; j < with_obstacles.robot.num_bases(); ++j) {
      least = std::min(least, MovingClearance(Config::BaseOf(x.x, j), x.t,
                                              Inflation(with_obstacles.robot.bases[j],
                                                        with_obstacles.environment),
                                              with_obstacles.environment));
    }
  }
  return least;
}

// The cart of WithCrossingCart crosses scenario 1's floor while the bases pass. Unaware of it, the
// plan drives a base into it; knowing its motion, the plan lets it through, at every sample of the
// motion.
TEST(MovingObstacles, APlanThatKnowsTheCrossingAvoidsIt) {
  const Scenario still = LoadExample("mopick_scenario1.yaml");
  const Scenario crossing = testing::WithCrossingCart(still);
  const TranscriptionPlanner planner(SolveWithIpopt);
  PlannerOptions options;
  const MotionPlan unaware = PlanMotion(planner, still, options);
  ASSERT_TRUE(Planned(unaware.plan.status));
  EXPECT_LT(LeastMovingClearance(unaware, crossing), -0.1);
  const MotionPlan aware = PlanMotion(planner, crossing, options);
  ASSERT_TRUE(Planned(aware.plan.status)) << ToString(aware.plan.status);
  EXPECT_TRUE(aware.plan.motion_violations.empty());
  EXPECT_GE(LeastMovingClearance(aware, crossing), -kCheckTolerance);
  // The independent check of every node knows the obstacle too.
  const std::vector<Violation> at_nodes =
      CheckNodes(crossing, WrenchModelOf(crossing), aware.plan.nodes);
  EXPECT_TRUE(at_nodes.empty()) << at_nodes.front().message;
  // and finds the unaware plan's collision.
  bool found = false;
  for (const Violation& v : CheckNodes(crossing, WrenchModelOf(crossing), unaware.plan.nodes))
    found = found || v.message.find("moving obstacle cart") != std::string::npos;
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace mcdpr
