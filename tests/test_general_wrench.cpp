// SPDX-License-Identifier: BSD-3-Clause
// The capacity margin of general robots (examples/FORMAT.md, "General robots") against an
// independent computation: the convex hull (qhull) of the tension box's corners mapped by W, and
// the distance of every RWS vertex to each of its facets. And the paper's robots: the same margin
// as the point-mass wrench model, tipping rows included.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "examples.h"
#include "mcdpr/wrench/general_wrench.h"
#include "mcdpr/wrench/wrench_model.h"
#include "qhull_facets.h"

namespace mcdpr {
namespace {

using testing::LoadExample;

// mu by the hull of W's image of the box's corners (2^m of them).
double HullMargin(const GeneralEvaluation& e, const Eigen::VectorXd& center,
                  const Eigen::VectorXd& half_width) {
  const int n = static_cast<int>(e.wrench_matrix.rows()),
            m = static_cast<int>(e.wrench_matrix.cols());
  std::vector<double> points;
  for (int corner = 0; corner < (1 << m); ++corner) {
    Eigen::VectorXd t(m);
    for (int k = 0; k < m; ++k) t[k] = (corner >> k) & 1 ? e.hi[k] : e.lo[k];
    const Eigen::VectorXd w = e.wrench_matrix * t;
    points.insert(points.end(), w.data(), w.data() + n);
  }
  double mu = std::numeric_limits<double>::infinity();
  for (const testing::HullFacetN& f : testing::ConvexHullFacets(n, points)) {
    const Eigen::Map<const Eigen::VectorXd> normal(f.normal.data(), n);
    // The RWS vertex farthest along the normal is the nearest to the facet.
    const double reach = normal.dot(center) + normal.cwiseAbs().dot(half_width);
    mu = std::min(mu, -(reach + f.offset));
  }
  return mu;
}

Eigen::VectorXd Center(const Scenario& s, int n) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  c[2] = s.robot.platform_mass * s.robot.gravity;
  return c;
}

Eigen::VectorXd HalfWidth(const Scenario& s, int n) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  d.head<3>() = s.task.disturbance;
  if (n == 6 && s.task.moment_disturbance) d.tail<3>() = *s.task.moment_disturbance;
  return d;
}

TEST(GeneralWrench, TheFixedEightCableRobotsMarginIsTheHullsAtTheTaskAndAThousandPoses) {
  const Scenario s = LoadExample("fixed_cdpr8.yaml");
  const GeneralWrenchModel model(s);
  ASSERT_EQ(model.dof(), 6);
  ASSERT_EQ(model.num_cables(), 8);
  const Eigen::VectorXd c = Center(s, 6), d = HalfWidth(s, 6);
  std::vector<GeneralPose> poses = {StartPose(s)};
  for (int w = 0; w < static_cast<int>(s.task.waypoints.size()); ++w)
    poses.push_back(WaypointPose(s, w));
  std::mt19937 random(20261224);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 1000; ++k) {
    GeneralPose p = StartPose(s);
    p.position = {0.6 + 2.8 * unit(random), 0.5 + 2.0 * unit(random), 0.6 + 1.3 * unit(random)};
    p.rpy = {0.6 * unit(random) - 0.3, 0.6 * unit(random) - 0.3, 1.2 * unit(random) - 0.6};
    poses.push_back(p);
  }
  int positive = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const GeneralEvaluation e = model.Evaluate(poses[k]);
    const double reference = HullMargin(e, c, d);
    EXPECT_NEAR(e.margin, reference, 1e-6 * std::max(1.0, std::abs(reference))) << "pose " << k;
    ASSERT_EQ(e.facet.size(), 5u) << "pose " << k;
    for (int cable : e.facet) EXPECT_TRUE(cable >= 0 && cable < 8);
    positive += e.margin > 0;
  }
  // The task's poses are inside the workspace; most random ones too.
  for (std::size_t k = 0; k <= s.task.waypoints.size(); ++k)
    EXPECT_GT(model.Evaluate(poses[k]).margin, 0) << "task pose " << k;
  EXPECT_GT(positive, 500);
}

// On the paper's robot the general model is the point-mass one: its tipping rows narrow each
// cable's interval as the wrench model's do, and the margin agrees.
TEST(GeneralWrench, OnThePapersRobotTheMarginIsTheWrenchModels) {
  for (const char* file : {"mopick_scenario1.yaml", "mopick_scenario2.yaml"}) {
    const Scenario s = LoadExample(file);
    const GeneralWrenchModel general(s);
    ASSERT_EQ(general.dof(), 3);
    const WrenchModel model = WrenchModelOf(s);
    std::mt19937 random(7);
    std::normal_distribution<double> shift(0, 0.3);
    for (int k = 0; k < 200; ++k) {
      GeneralPose p = StartPose(s);
      Eigen::VectorXd x = StartState(s);
      for (int a = 0; a < 3; ++a) p.position[a] += shift(random);
      x.head<3>() = p.position;
      const double expected = model.Evaluate(x).margin.value;
      EXPECT_NEAR(general.Evaluate(p).margin, expected, 1e-9 * std::max(1.0, std::abs(expected)))
          << file << " pose " << k;
    }
  }
}

TEST(GeneralWrench, SeveralCablesOnAMobileBaseAreNotBuiltYet) {
  EXPECT_THROW(GeneralWrenchModel(LoadExample("fastkit_like.yaml")), UnsupportedRobot);
}

TEST(GeneralWrench, RollPitchYawComposeAsRzRyRx) {
  const Eigen::Matrix3d r = RotationOf({0.1, -0.2, 0.3});
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(r.isApprox(expected, 1e-15));
  // A small roll alone turns y towards z.
  EXPECT_GT((RotationOf({0.1, 0, 0}) * Eigen::Vector3d::UnitY()).z(), 0);
}

}  // namespace
}  // namespace mcdpr
