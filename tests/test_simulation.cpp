// SPDX-License-Identifier: BSD-3-Clause
// The MuJoCo model and simulation: the generated model is the scenario's, cables only pull, the
// tipping model agrees with the physics, a broken plan shows in the summary, and the bundled
// plans run with the platform where it was planned.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <memory>

#include "examples.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/simulation/simulator.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "mcdpr/wrench/wrench_model.h"
#include "test_robots.h"

namespace mcdpr {
namespace {

using testing::LoadExample;

// A scenario with the bundled robot and no furniture.
Scenario OpenFloor() {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  s.environment.tables.clear();
  s.environment.obstacles.clear();
  return s;
}

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

std::unique_ptr<mjModel, MjModelDeleter> Compile(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), "m.xml", static_cast<int>(xml.size())), 0);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "m.xml")], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("m.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  EXPECT_NE(m, nullptr) << error;
  return std::unique_ptr<mjModel, MjModelDeleter>(m);
}

// The tension vector of least norm balancing the platform weight at x (N): the physical
// distribution of a symmetric configuration, and defined where the model has none.
Eigen::VectorXd LeastNormTensions(const Scenario& s, const Eigen::VectorXd& x) {
  const int p = s.robot.num_bases();
  Eigen::Matrix3Xd w(3, p);
  for (int j = 0; j < p; ++j) {
    w.col(j) = Eigen::Vector3d(x[Config::Base(j)] - x[0], x[Config::Base(j, 1)] - x[1],
                               s.robot.bases[j].exit_height - x[2])
                   .normalized();
  }
  const Eigen::Vector3d weight(0, 0, s.robot.platform_mass * s.robot.gravity);
  return w.transpose() * (w * w.transpose()).ldlt().solve(weight);
}

TEST(MjcfModel, LoadsWithTheScenariosMassesExitPointsCablesAndWinchLimits) {
  const Scenario s = LoadExample("mopick_scenario1.yaml");
  Eigen::VectorXd x = StartState(s);
  x[Config::Heading(0)] = 0.3;
  x[Config::Heading(3)] = -1;
  const auto m = Compile(sim::BuildMjcf(s, x));
  ASSERT_NE(m, nullptr);
  mjData* d = mj_makeData(m.get());
  mj_forward(m.get(), d);
  for (int j = 0; j < s.robot.num_bases(); ++j) {
    const BaseSpec& b = s.robot.bases[j];
    const int body = mj_name2id(m.get(), mjOBJ_BODY, sim::MjcfNames::Base(b).c_str());
    ASSERT_GE(body, 0);
    EXPECT_NEAR(m->body_subtreemass[body], b.mass, 1e-9) << b.name;
    // The whole base's centre of gravity is the scenario's (wheels included).
    const Eigen::Vector3d com = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * body);
    EXPECT_NEAR(com.z(), b.cog.z(), 1e-9) << b.name;
    EXPECT_NEAR((com.head<2>() - Config::BaseOf(x, j)).norm(), 0, 1e-9) << b.name;
    const int site = mj_name2id(m.get(), mjOBJ_SITE, sim::MjcfNames::Exit(j).c_str());
    const Eigen::Vector3d exit = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
    const Eigen::Vector3d planned(x[Config::Base(j)], x[Config::Base(j, 1)], b.exit_height);
    EXPECT_NEAR((exit - planned).norm(), 0, 1e-9) << b.name;
    const int tendon = mj_name2id(m.get(), mjOBJ_TENDON, sim::MjcfNames::Cable(j).c_str());
    EXPECT_NEAR(d->ten_length[tendon], (planned - x.head<3>()).norm(), 1e-9) << b.name;
    const int winch = mj_name2id(m.get(), mjOBJ_ACTUATOR, sim::MjcfNames::Winch(j).c_str());
    EXPECT_EQ(m->actuator_forcelimited[winch], 1);
    EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * winch], -s.robot.cables.tension_max);
    EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * winch + 1], 0.0);
    for (std::size_t k = 0; k < b.footprint.size(); ++k) {
      const int caster =
          mj_name2id(m.get(), mjOBJ_GEOM, sim::MjcfNames::Caster(b, static_cast<int>(k)).c_str());
      EXPECT_NEAR(m->geom_pos[3 * caster], b.footprint[k].x(), 1e-12);
      EXPECT_NEAR(m->geom_pos[3 * caster + 1], b.footprint[k].y(), 1e-12);
      EXPECT_EQ(m->geom_condim[caster], 1) << "casters are frictionless";
    }
    // The base stands at its heading: its exit site is on its axis, its first caster turned.
    const int caster = mj_name2id(m.get(), mjOBJ_GEOM, sim::MjcfNames::Caster(b, 0).c_str());
    const Eigen::Vector2d turned =
        Eigen::Rotation2Dd(x[Config::Heading(j)]) * b.footprint[0] + Config::BaseOf(x, j);
    EXPECT_NEAR(
        (Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * caster).head<2>() - turned).norm(), 0,
        1e-9)
        << b.name;
    for (const bool left : {true, false}) {
      const int wheel = mj_name2id(m.get(), mjOBJ_BODY, sim::MjcfNames::Wheel(b, left).c_str());
      EXPECT_NEAR(m->body_pos[3 * wheel + 1], (left ? 0.5 : -0.5) * b.wheel_separation, 1e-12);
      EXPECT_NEAR(m->body_pos[3 * wheel + 2], b.wheel_radius, 1e-12);
      const int geom = mj_name2id(m.get(), mjOBJ_GEOM, sim::MjcfNames::Wheel(b, left).c_str());
      EXPECT_DOUBLE_EQ(m->geom_friction[3 * geom], b.wheel_friction);
      // The floor meets the wheel at one point under its axle.
      EXPECT_EQ(m->geom_type[geom], mjGEOM_SPHERE);
      EXPECT_NEAR(m->geom_size[3 * geom], b.wheel_radius, 1e-12);
    }
  }
  const int platform = mj_name2id(m.get(), mjOBJ_BODY, "platform");
  EXPECT_NEAR(m->body_mass[platform], s.robot.platform_mass, 1e-12);
  // floor, furniture, bases (chassis, mast, casters, wheels and their drawn rims), platform
  EXPECT_EQ(m->ngeom, 1 + 2 + 3 + 4 * (1 + 1 + 4 + 2 * 2) + 1);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  mj_deleteData(d);
}

TEST(Simulation, CablesNeverPush) {
  const Scenario s = OpenFloor();
  const Eigen::VectorXd x = StartState(s);
  // A feedforward asking every winch to push (a negative tension): the clamped winches leave the
  // cables slack until the platform has fallen far enough for the length servo to pull again.
  sim::SimulationOptions options;
  options.settle_time = 0;
  const sim::SimulationResult r =
      sim::SimulateStatic(s, x, Eigen::VectorXd::Constant(4, -20.0), 1.0, options);
  double least = 1e9;
  int slack = 0;
  for (const sim::SimulationSample& q : r.samples) {
    least = std::min(least, q.tensions.minCoeff());
    slack += q.tensions.maxCoeff() == 0.0;
  }
  EXPECT_GE(least, 0.0);
  EXPECT_GT(slack, 1);
  EXPECT_LT(r.samples.back().platform.z(), x[2] - 0.01);
}

// The plus formation: every cable pulls its base straight toward the platform, along a base axis,
// so each base tips about one footprint edge, as the tipping model assumes.
TEST(Simulation, TippingModelAgreesWithThePhysicsWithinTenPercent) {
  Scenario s = OpenFloor();
  s.robot.cables.tension_max = 1000;  // tipping, not the winches, binds
  // Each base faces its cable: the pull is along its x axis.
  Eigen::VectorXd x = testing::StateOf({2, 2, 0.8}, {{3, 2}, {2, 3}, {1, 2}, {2, 1}});
  const double headings[] = {0, M_PI / 2, M_PI, -M_PI / 2};
  for (int j = 0; j < 4; ++j) x[Config::Heading(j)] = headings[j];
  double lo = 0.01, hi = 100;  // platform mass, kg: feasible at lo, a base tips at hi
  for (int i = 0; i < 50; ++i) {
    s.robot.platform_mass = 0.5 * (lo + hi);
    (WrenchModelOf(s).Evaluate(x).wrench_feasible() ? lo : hi) = s.robot.platform_mass;
  }
  const double predicted = lo;
  RecordProperty("predicted_tipping_mass_kg", std::to_string(predicted));
  s.robot.platform_mass = 0.9 * predicted;
  const sim::SimulationResult below = sim::SimulateStatic(s, x, LeastNormTensions(s, x), 3.0);
  EXPECT_TRUE(below.summary.tipped.empty()) << "tipped below the predicted mass";
  s.robot.platform_mass = 1.1 * predicted;
  const sim::SimulationResult above = sim::SimulateStatic(s, x, LeastNormTensions(s, x), 3.0);
  EXPECT_FALSE(above.summary.tipped.empty()) << "stayed down above the predicted mass";
}

TEST(Simulation, APlatformOutsideTheBasesHullShowsAsAFailureNotACrash) {
  const Scenario s = OpenFloor();
  // Every base on the left of the platform.
  const Eigen::VectorXd x = testing::StateOf({3, 2, 0.9}, {{1, 1}, {1.7, 1.5}, {1.7, 2.5}, {1, 3}});
  const sim::SimulationResult r = sim::SimulateStatic(s, x, LeastNormTensions(s, x), 2.0);
  const std::vector<std::string> failures = sim::Failures(s, r.summary);
  ASSERT_FALSE(failures.empty());
  EXPECT_GT(r.summary.max_error, sim::kMaxPlatformError);
  bool names_the_error = false;
  for (const std::string& f : failures) names_the_error |= f.rfind("platform error", 0) == 0;
  EXPECT_TRUE(names_the_error);
}

// The statics of the start (traction.h) in the summary: the bundled start with its bases parallel
// to F0 needs a wheel friction of 0.135 at every base (test_traction).
TEST(Simulation, ReportsTheWheelFrictionEachBaseNeedsAtTheStart) {
  const Scenario s = LoadExample("mopick_scenario1.yaml");
  const Eigen::VectorXd x = StartState(s);
  sim::SimulationOptions options;
  options.settle_time = 0;
  const sim::SimulationResult r = sim::SimulateStatic(s, x, LeastNormTensions(s, x), 0.05, options);
  ASSERT_EQ(r.summary.start_wheel_friction.size(), 4u);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(r.summary.start_headings[j], 0.0);
    EXPECT_NEAR(r.summary.start_wheel_friction[j], 0.134687, 1e-4) << j;
  }
}

// A start whose winches have no tension vector to hold it (CommandSample::holding empty) runs,
// with no start traction to report.
TEST(Simulation, AStartWithoutHoldingTensionsReportsNoTraction) {
  const Scenario s = OpenFloor();
  const Eigen::VectorXd x = StartState(s);
  std::vector<MotionSample> samples(2);
  std::vector<CommandSample> commands(2);
  for (int k = 0; k < 2; ++k) {
    samples[k] = {0.01 * k, x, Eigen::VectorXd::Zero(x.size()), Eigen::VectorXd::Zero(x.size())};
    commands[k].t = 0.01 * k;
    for (int j = 0; j < 4; ++j) {
      commands[k].cables.push_back({(ExitPoint(s.robot, x, j) - x.head<3>()).norm(), 0, 0, 0});
    }
  }
  sim::SimulationOptions options;
  options.settle_time = 0;
  const sim::SimulationResult r = sim::Simulate(s, samples, commands, options);
  EXPECT_TRUE(r.summary.start_wheel_friction.empty());
  EXPECT_EQ(r.summary.start_headings.size(), 4u);
}

// What the bundled plans of the differential-drive formulation do in the physics
// (docs/simulation.md): no base tips, slides or touches anything, the winches stay within their
// limit, the platform follows its plan within 1 cm and every base its path within 3 cm.
class BundledSimulation : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledSimulation, ValidatesThePlan) {
  const Scenario s = LoadExample(GetParam());
  const MotionPlan motion = PlanMotion(TranscriptionPlanner(SolveWithIpopt), s, {});
  ASSERT_EQ(motion.plan.status, PlanStatus::kOptimal);
  ASSERT_EQ(motion.base_motion, BaseMotion::kDrive);
  const sim::SimulationResult r = sim::Simulate(motion);
  for (const std::string& f : sim::Failures(s, r.summary)) ADD_FAILURE() << f;
  const sim::SimulationSummary& sum = r.summary;
  RecordProperty("max_error_m", std::to_string(sum.max_error));
  RecordProperty("rms_error_m", std::to_string(sum.rms_error));
  RecordProperty("max_tension_N", std::to_string(sum.max_tension));
  RecordProperty("tipped_bases", std::to_string(sum.tipped.size()));
  EXPECT_TRUE(sum.tipped.empty());
  EXPECT_TRUE(sum.contacts.empty());
  for (double e : sum.max_tracking_error) EXPECT_LE(e, 0.03);
  EXPECT_LE(sum.max_error, 0.01);
  EXPECT_LE(sum.max_tension, (1 + sim::kTensionSlack) * s.robot.cables.tension_max);
  EXPECT_FALSE(sum.unstable);
  EXPECT_EQ(r.samples.size(), motion.samples.size());
  // Facing their first motion, every base of the start is held by its wheels.
  for (std::size_t j = 0; j < sum.start_wheel_friction.size(); ++j) {
    EXPECT_LT(sum.start_wheel_friction[j], s.robot.bases[j].wheel_friction) << j;
  }
  EXPECT_EQ(sum.start_wheel_friction.size(), s.robot.bases.size());
}

INSTANTIATE_TEST_SUITE_P(Examples, BundledSimulation,
                         ::testing::Values("mopick_scenario1.yaml", "mopick_scenario2.yaml"));

// MuJoCo moves the cart of WithCrossingCart as a mocap body: the plan made without it drives a
// base into it; the plan that knows its motion lets it pass and validates.
TEST(MovingObstacleSimulation, TheCartHitsTheUnawarePlanAndPassesTheAwareOne) {
  const Scenario still = LoadExample("mopick_scenario1.yaml");
  const Scenario crossing = testing::WithCrossingCart(still);
  const TranscriptionPlanner planner(SolveWithIpopt);
  MotionPlan unaware = PlanMotion(planner, still, {});
  ASSERT_TRUE(Planned(unaware.plan.status));
  unaware.scenario = crossing;  // the same robot and grid in the world as it is
  const sim::SimulationResult hit = sim::Simulate(unaware);
  EXPECT_NE(hit.mjcf.find("<body name=\"moving_cart\" mocap=\"true\""), std::string::npos);
  bool touched = false;
  for (const sim::Contact& c : hit.summary.contacts) {
    touched = touched ||
              (c.what.find("moving obstacle cart") != std::string::npos && c.t > 6.0 && c.t < 18.0);
  }
  EXPECT_TRUE(touched);
  const MotionPlan aware = PlanMotion(planner, crossing, {});
  ASSERT_TRUE(Planned(aware.plan.status));
  const sim::SimulationResult passed = sim::Simulate(aware);
  for (const std::string& f : sim::Failures(crossing, passed.summary)) ADD_FAILURE() << f;
  EXPECT_TRUE(passed.summary.contacts.empty());
}

}  // namespace
}  // namespace mcdpr
