// SPDX-License-Identifier: BSD-3-Clause
// The static traction of a base (traction.h): a closed form, the bundled start, and agreement
// with the tipping model on when a base tips whatever the friction.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "examples.h"
#include "mcdpr/wrench/tipping.h"
#include "mcdpr/wrench/traction.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {
namespace {

Scenario Bundled() { return testing::LoadExample("mopick_scenario1.yaml"); }

// A pull along the base x axis: the wheels (on the y axis) carry H/2 each, and the moment
// balance leaves them at most (W - h H / 0.15) / 2 each, so mu = H / (W - h H / 0.15).
TEST(Traction, APullAlongTheBaseAxisHasItsClosedForm) {
  const BaseSpec base = Bundled().robot.bases[0];  // 9 kg, exit at 1.2 m, corners at +-0.15 m
  const double g = 9.81, weight = base.mass * g;
  for (double pull : {2.0, 5.0, 9.0}) {
    const TractionRequirement r = LeastWheelFriction(base, g, 0.0, {pull, 0, 0});
    EXPECT_NEAR(r.friction, pull / (weight - 1.2 * pull / 0.15), 1e-9) << pull;
    EXPECT_NEAR(r.wheel_load.x(), r.wheel_load.y(), 1e-9);
    // Turned by 180 degrees the base meets the same pull from behind: the same need.
    EXPECT_NEAR(LeastWheelFriction(base, g, M_PI, {pull, 0, 0}).friction, r.friction, 1e-9);
  }
  EXPECT_EQ(LeastWheelFriction(base, g, 0.3, {0, 0, -5}).friction, 0.0);  // nothing sideways
  // Past the tipping limit about the front edge (h H > 0.15 W): no share holds it.
  EXPECT_TRUE(std::isinf(LeastWheelFriction(base, g, 0.0, {12.0, 0, 0}).friction));
}

// Every base of the bundled start under its tensions. Parallel to F0 the pull points at a
// corner; the corner casters must then carry at least M / 0.15 of the load (M the moment about
// the base y axis), which bounds the wheels' share, and equal wheel loads meet the yaw balance, so
// the bound H / (W - M / 0.15) is the answer: 0.135, well inside the bundled wheel_friction 0.8.
TEST(Traction, TheBundledStartIsHeldByItsWheels) {
  const Scenario s = Bundled();
  const WrenchModel model = WrenchModelOf(s);
  const Eigen::VectorXd x = StartState(s);
  const PoseEvaluation e = model.Evaluate(x);
  ASSERT_TRUE(e.tension.feasible);
  for (int j = 0; j < s.robot.num_bases(); ++j) {
    const Eigen::Vector3d force = -e.tension.tensions[j] * e.cables[j].direction;
    const TractionRequirement fixed = LeastWheelFriction(s.robot.bases[j], 9.81, 0.0, force);
    const double pull = force.head<2>().norm(), load = 9 * 9.81 - force.z();
    const double moment = 1.2 * std::abs(force.x());  // = 1.2 |force.y()|: 45 degrees
    EXPECT_NEAR(fixed.friction, pull / (load - moment / 0.15), 1e-6) << j;
    EXPECT_NEAR(fixed.friction, 0.134687, 1e-6) << j;
    EXPECT_LT(fixed.friction, s.robot.bases[j].wheel_friction) << j;
    const TractionRequirement best = LeastWheelFrictionOverHeadings(s.robot.bases[j], 9.81, force);
    EXPECT_GT(best.friction, 0.0) << j;
    EXPECT_LE(best.friction, fixed.friction) << j;
    EXPECT_EQ(LeastWheelFriction(s.robot.bases[j], 9.81, best.heading, force).friction,
              best.friction);
  }
}

// The base tips whatever the friction exactly where the tipping conditions (Eq. 5-6) say it
// tips: the heading turns the cable direction in the base frame of the fixed-heading model.
TEST(Traction, InfiniteExactlyWhereTheTippingModelTips) {
  const Scenario s = Bundled();
  const BaseSpec& base = s.robot.bases[0];
  const TippingModel tipping = MakeTippingModel(base, 9.81, TippingHeading::kFixed);
  const Eigen::Vector3d u = Eigen::Vector3d(-0.8, -0.8, 0.2).normalized();  // P -> A_j
  int tips = 0, holds = 0;
  for (int k = 0; k < 360; ++k) {
    const double heading = k * M_PI / 180;
    const Eigen::Vector3d force = -14.0 * u;
    const Eigen::Vector3d u_base = Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()) * u;
    const double moment = WorstTippingMoment(tipping, u_base, 0.0, 14.0);
    if (std::abs(moment) < 1e-6) continue;  // on the limit itself
    const bool infinite = std::isinf(LeastWheelFriction(base, 9.81, heading, force).friction);
    EXPECT_EQ(infinite, moment > 0) << k << " degrees, tipping moment " << moment;
    (moment > 0 ? tips : holds)++;
  }
  EXPECT_GT(tips, 100);
  EXPECT_GT(holds, 10);
}

}  // namespace
}  // namespace mcdpr
