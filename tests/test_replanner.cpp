// The receding-horizon replanner (planning/replanner.h) and its closed loop in MuJoCo
// (simulation/closed_loop.h).
#include <gtest/gtest.h>

#include <cstdio>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/planning/replanner.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/simulation/closed_loop.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "mcdpr/trajectory/motion_planning.h"
#include "test_robots.h"

namespace mcdpr {
namespace {

Scenario Load(const std::string& file) {
  return io::LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/" + file);
}

TEST(ReplannerExperiment, Scenario1Cart) {
  const Scenario still = Load("mopick_scenario1.yaml");
  const TranscriptionPlanner planner(SolveWithIpopt);
  const MotionPlan motion = PlanMotion(planner, still, PlannerOptions{});
  ASSERT_TRUE(Planned(motion.plan.status));
  Scenario actual = still;
  actual.environment.moving_obstacles.push_back(
      {"person", 0.25, 1.8, {{16.0, Eigen::Vector2d(6.7, 5.5)}, {28.0, Eigen::Vector2d(6.7, -0.5)}}});
  ReplannerOptions o;
  o.deadline_s = 0;
  o.max_iterations = 100;
  const sim::SimulationResult open = sim::Simulate(actual, motion.samples, motion.commands, [] { sim::SimulationOptions so; so.base_motion = BaseMotion::kDrive; return so; }());
  for (const std::string& f : sim::Failures(actual, open.summary))
    std::printf("open-loop failure: %s\n", f.c_str());
  const sim::ClosedLoopResult r = sim::SimulateClosedLoop(
      still, motion.plan, actual.environment.moving_obstacles, SolveWithIpopt, o, 100);
  for (const ReplanRecord& rec : r.replans) {
    std::printf("t %.2f %s %s it %d %.1f ms warm %d nodes %d %s\n", rec.time,
                ToString(rec.outcome).c_str(), ToString(rec.status).c_str(), rec.iterations,
                rec.solve_time_s * 1e3, rec.warm_start, rec.horizon_nodes, rec.reason.c_str());
  }
  for (const std::string& f : sim::Failures(actual, r.simulation.summary))
    std::printf("failure: %s\n", f.c_str());
}

}  // namespace
}  // namespace mcdpr
namespace mcdpr {
namespace {
TEST(ReplannerExperiment, Stop) {
  const Scenario s = Load("mopick_scenario1.yaml");
  const TranscriptionPlanner planner(SolveWithIpopt);
  const MotionPlan motion = PlanMotion(planner, s, PlannerOptions{});
  const DriveProfile profile(s.robot, motion.plan.nodes, motion.plan.drive, motion.plan.dt);
  for (double t : {2.0, 6.0, 10.0}) {
    const DriveState st = profile.StateAt(t);
    std::printf("t %.1f v %.3f %.3f a %.3f %.3f w %.2f %.2f a %.2f %.2f\n", t, st.rates.platform_velocity.x(), st.rates.platform_velocity.y(), st.platform_acceleration.x(), st.platform_acceleration.y(), st.rates.wheels[0].left, st.rates.wheels[0].right, st.rates.wheels[0].left_acceleration, st.rates.wheels[0].right_acceleration);
    const DriveProfile stop = ControlledStop(s, st, 0.25);
    std::printf("  duration %.2f\n", stop.duration());
  }
}
}  // namespace
}  // namespace mcdpr
namespace mcdpr {
namespace {
TEST(ReplannerExperiment, Latency) {
  const Scenario s = Load("mopick_scenario1.yaml");
  const TranscriptionPlanner planner(SolveWithIpopt);
  const MotionPlan motion = PlanMotion(planner, s, PlannerOptions{});
  const char* h = std::getenv("HESS");
  const char* hz = std::getenv("HORIZON");
  ReplannerOptions o;
  o.deadline_s = 0;
  if (h && std::string(h) == "lbfgs") o.hessian = Hessian::kLimitedMemory;
  if (hz) o.horizon_s = std::atof(hz);
  if (std::getenv("TOL")) o.tolerance = std::atof(std::getenv("TOL"));
  if (std::getenv("PERIOD")) o.period_s = std::atof(std::getenv("PERIOD"));
  Replanner r(s, motion.plan, SolveWithIpopt, o);
  for (int k = 1; k <= 12; ++k) {
    const double t = o.period_s * k;
    const ReplanRecord rec = r.Replan(t, r.motion().StateAt(t), {});
    std::printf("t %.2f %s %s it %d %.1f ms warm %d nodes %d obj %.4f %s\n", rec.time,
                ToString(rec.outcome).c_str(), ToString(rec.status).c_str(), rec.iterations,
                rec.solve_time_s * 1e3, rec.warm_start, rec.horizon_nodes, rec.objective, rec.reason.c_str());
  }
}
}  // namespace
}  // namespace mcdpr
