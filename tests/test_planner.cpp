// SPDX-License-Identifier: BSD-3-Clause
// The direct-transcription planner end to end on the bundled scenarios and on constructed ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <random>
#include <span>
#include <thread>
#include <vector>

#include "examples.h"
#include "mcdpr/io/plan_file.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/resample.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/planning/drive_transcription.h"
#include "mcdpr/planning/greedy_planner.h"
#include "mcdpr/planning/initial_guess.h"
#include "mcdpr/planning/plan_check.h"
#include "mcdpr/planning/task_precheck.h"
#include "mcdpr/planning/transcription_planner.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "test_robots.h"

namespace mcdpr {
namespace {

using testing::LoadExample;

WrenchModel ModelOf(const Scenario& s) { return WrenchModelOf(s); }

// Plans are cached: several tests look at the same plan.
const Plan& PlanOf(const std::string& file) {
  static std::map<std::string, Plan> cache;
  auto it = cache.find(file);
  if (it == cache.end()) {
    it = cache.emplace(file, TranscriptionPlanner(SolveWithIpopt).Solve(LoadExample(file), {}))
             .first;
  }
  return it->second;
}

class BundledScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledScenario, PlansToOptimalAndPassesTheIndependentCheck) {
  const Scenario s = LoadExample(GetParam());
  const Plan& plan = PlanOf(GetParam());
  ASSERT_EQ(plan.status, PlanStatus::kOptimal) << plan.solver.message;
  // Re-read the nodes from the written plan file and check them from the scenario alone.
  const nlohmann::json j = io::PlanToJson(s, plan);
  ASSERT_EQ(j["nodes"].size(), static_cast<std::size_t>(s.task.steps));
  std::vector<Eigen::VectorXd> nodes;
  for (const auto& n : j["nodes"]) {
    Eigen::VectorXd x(Config::Size(s.robot.num_bases()));
    for (int a = 0; a < 3; ++a) x[a] = n["platform"][a];
    for (int b = 0; b < s.robot.num_bases(); ++b) {
      x[Config::Base(b, 0)] = n["bases"][b][0];
      x[Config::Base(b, 1)] = n["bases"][b][1];
      x[Config::Heading(b)] = n["headings"][b];
    }
    nodes.push_back(x);
  }
  const WrenchModel model = ModelOf(s);
  const std::vector<Violation> violations = CheckNodes(s, model, nodes);
  for (const Violation& v : violations) ADD_FAILURE() << v.message;
  // The written mu is the exact one, and every tension vector balances the weight in bounds.
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const PoseEvaluation e = model.Evaluate(nodes[i]);
    EXPECT_NEAR(j["nodes"][i]["capacity_margin"].get<double>(), e.margin.value, 1e-9);
    EXPECT_GT(e.margin.value, 0);
    const std::vector<double> t = j["nodes"][i]["tensions"];
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int c = 0; c < s.robot.num_bases(); ++c) {
      f += e.cables[c].direction * t[c];
      EXPECT_GE(t[c], e.cables[c].interval.lo - 1e-12);
      EXPECT_LE(t[c], e.cables[c].interval.hi + 1e-12);
    }
    EXPECT_LT((f - model.rws().center).norm(), 1e-9);
  }
  EXPECT_NEAR(j["objective"].get<double>(), Objective(s, nodes, plan.margins), 1e-9);
}

// Better than where it started, and the same plan when planned again (one test: each test runs
// in its own process, and a plan of the drive formulation takes seconds).
TEST_P(BundledScenario, BeatsItsInitialGuessAndIsDeterministic) {
  const Scenario s = LoadExample(GetParam());
  const WrenchModel model = ModelOf(s);
  const InitialGuess guess = RoutedGuess(MakeRobotModel(s), SolveWithIpopt, SolverOptions{});
  const Plan at_guess = MakePlan(s, model, guess.nodes);
  EXPECT_LT(PlanOf(GetParam()).objective, at_guess.objective);
  const Plan again = TranscriptionPlanner(SolveWithIpopt).Solve(s, {});
  const Plan& first = PlanOf(GetParam());
  ASSERT_EQ(again.nodes.size(), first.nodes.size());
  for (std::size_t i = 0; i < first.nodes.size(); ++i) {
    EXPECT_EQ(again.nodes[i], first.nodes[i]) << "node " << i;
  }
  EXPECT_EQ(again.objective, first.objective);
}

INSTANTIATE_TEST_SUITE_P(Examples, BundledScenario,
                         ::testing::Values("mopick_scenario1.yaml", "mopick_scenario2.yaml"));

TEST(Planner, StraightFormationIsBlockedInScenarioOneYetThePlanIsFeasible) {
  const Scenario s = LoadExample("mopick_scenario1.yaml");
  const std::vector<Violation> straight =
      CheckNodes(s, ModelOf(s), StraightFormationGuess(s).nodes);
  int clearance = 0;
  for (const Violation& v : straight) clearance += v.kind == ViolationKind::kClearance;
  EXPECT_GT(clearance, 0) << "the straight formation should run into the inflated obstacles";
  EXPECT_TRUE(PlanOf("mopick_scenario1.yaml").violations.empty());
}

TEST(Planner, WaypointOutOfReachIsInfeasibleWithTheReason) {
  const Scenario s = testing::WithUnreachableWaypoint(LoadExample("mopick_scenario1.yaml"));
  const Plan plan = TranscriptionPlanner(SolveWithIpopt).Solve(s, {});
  EXPECT_EQ(plan.status, PlanStatus::kInfeasible);
  // Its 0.6 m cables break the start's cable lengths and keep the bases from P1 in time too;
  // P2 is out of reach whatever they do.
  EXPECT_TRUE(testing::Names(plan.violations,
                             "waypoint P2 (step 32): cable 1 length >= 0.7 m > length_max 0.6 m"));
}

// Wheels that accelerate at 0.05 rad/s^2 (0.4 cm/s^2 at the rim) cannot bring the bases within
// their cables' reach of the waypoints in time: the planner says so at once, with the base and
// the distances, instead of spending IPOPT's 3000 iterations (36 s) to end `failed`.
TEST(Planner, WaypointTheBasesCannotDriveToInTimeIsInfeasibleAtOnce) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  for (BaseSpec& b : s.robot.bases) b.max_wheel_acceleration = 0.05;
  const Plan plan = TranscriptionPlanner(SolveWithIpopt).Solve(s, {});
  EXPECT_EQ(plan.status, PlanStatus::kInfeasible);
  EXPECT_EQ(plan.solver.iterations, 0);
  ASSERT_FALSE(plan.violations.empty());
  EXPECT_EQ(plan.violations[0].message,
            "waypoint P1 (step 8): base M1 must travel >= 0.0544 m from its start for cable 1 to "
            "reach it, > 0.0241 m within its speed and wheel acceleration bounds in 5.25 s");
  EXPECT_EQ(plan.violations[0].kind, ViolationKind::kSpeed);
  EXPECT_EQ(plan.violations[0].component, Config::Base(0, 0));
  // The paper's point bases have no acceleration bound: the same task is not refused for them.
  EXPECT_TRUE(PrecheckTask(MakeRobotModel(s), Formulation::kPaper).empty());
}

// Both formulations refuse the task before solving, `first` the first violation they name.
void ExpectInfeasibleBeforeSolving(const Scenario& s, const std::string& first) {
  for (const Formulation f : {Formulation::kDrive, Formulation::kPaper}) {
    const Plan plan = TranscriptionPlanner(SolveWithIpopt, f).Solve(s, {});
    EXPECT_EQ(plan.status, PlanStatus::kInfeasible) << ToString(f);
    EXPECT_EQ(plan.solver.iterations, 0) << ToString(f);
    ASSERT_FALSE(plan.violations.empty()) << ToString(f);
    EXPECT_EQ(plan.violations[0].message, first) << ToString(f);
  }
}

// Four cables of at most 2 N cannot hold a 9.81 N platform anywhere: no solve (it took IPOPT
// 3000 iterations and 4 min to end `failed`).
TEST(Planner, CablesTooWeakForThePlatformAreInfeasibleAtOnce) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  s.robot.cables.tension_max = 2.0;
  ExpectInfeasibleBeforeSolving(
      s,
      "step 2: capacity margin < 0 wherever the platform is: 4 cables x tension_max 2 N = 8 N < "
      "the platform's weight 9.81 N + the vertical disturbance 0 N");
  EXPECT_EQ(PrecheckTask(MakeRobotModel(s))[0].kind, ViolationKind::kCapacityMargin);
  EXPECT_EQ(GreedyPlanner().Solve(s, {}).status, PlanStatus::kInfeasible);
  // 10 N lift it somewhere, though not at the start.
  s.robot.cables.tension_max = 2.5;
  const std::vector<Violation> v = PrecheckTask(MakeRobotModel(s));
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v[0].message, "step 1 (the start): capacity margin -5.79 N < zero 0 N");
}

// A 4 kg platform is within the cables' lift (4 x tension_max) but not where it starts: the
// start's capacity margin is negative, which no plan can change (IPOPT took 3000 iterations and
// 3.5 min to end `failed`).
TEST(Planner, StartTheCablesCannotHoldIsInfeasibleAtOnce) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  s.robot.platform_mass = 4.0;
  ExpectInfeasibleBeforeSolving(s, "step 1 (the start): capacity margin -17.2 N < zero 0 N");
  EXPECT_EQ(PrecheckTask(MakeRobotModel(s))[0].kind, ViolationKind::kCapacityMargin);
  EXPECT_EQ(GreedyPlanner().Solve(s, {}).status, PlanStatus::kInfeasible);
  s.robot.platform_mass = 1.0;
  EXPECT_TRUE(PrecheckTask(MakeRobotModel(s)).empty());
}

TEST(Planner, WaypointThePlatformCannotReachInTimeIsInfeasibleAtOnce) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  s.planner.max_speed_platform = 0.005;
  ExpectInfeasibleBeforeSolving(
      s,
      "waypoint P1 (step 8): platform travel along x 1.6 m since the start > 0.0262 m at "
      "max_speed 0.005 m/s in 5.25 s");
}

// A base held back from one waypoint to the next by its speed alone. With 1 m cables the bases,
// all starting on the edge of P1's reach nearest P2 (so that they reach P1 where they stand),
// must cover the 1.08 m between the reaches of P1 and P2 in the 18 s between them, while the
// paper's point bases do 0.967 m at sqrt(2) x 0.038 m/s. From the start, in 23.25 s, they could.
TEST(Planner, WaypointABaseCannotReachFromThePreviousOneIsNamed) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  s.robot.cables.length_max = 1.0;
  s.planner.max_speed_base = 0.038;
  const Eigen::Vector2d p1 = s.task.waypoints[0].position.head<2>();
  const Eigen::Vector2d p2 = s.task.waypoints[1].position.head<2>();
  const double dz = s.robot.bases[0].exit_height - s.task.waypoints[0].position.z();
  for (BaseSpec& b : s.robot.bases) b.start = p1 + std::sqrt(1 - dz * dz) * (p2 - p1).normalized();
  // The stacked bases break the start's base distances too; the waypoint rule is what is tested.
  const auto at_p2 = [&] {
    std::vector<Violation> v = PrecheckTask(MakeRobotModel(s), Formulation::kPaper);
    v.erase(std::remove_if(v.begin(), v.end(), [](const Violation& x) { return x.step != 32; }),
            v.end());
    return v;
  };
  const std::vector<Violation> v = at_p2();
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].message,
            "waypoint P2 (step 32): base M1 must travel >= 1.08 m from the reach of waypoint P1 "
            "for cable 1 to reach it, > 0.967 m within max_speed in 18 s");
  // 0.047 m/s covers it.
  s.planner.max_speed_base = 0.047;
  EXPECT_TRUE(at_p2().empty());
}

// The vertical-pull bound at a waypoint holds for every formation: random formations of four
// bases at least min_base_distance apart around a waypoint just below their exit points, the
// platform given the weight their cables could just hold there (each at tension_max along it):
// the precheck never says no formation holds it. Made heavier than the most any formation
// could hold by the bound's own terms, it says so.
TEST(Planner, NoFormationHoldsAWaypointJustBelowTheExitPointsIsNamedAndNeverWrongly) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  const Waypoint& w = s.task.waypoints.back();
  const double dz = 0.07;
  s.task.waypoints.back().position.z() = s.robot.bases[0].exit_height - dz;
  const auto refused = [&](const Scenario& task) {
    for (const Violation& v : PrecheckTask(MakeRobotModel(task), Formulation::kDrive)) {
      if (v.message.find("in every formation") != std::string::npos) return true;
    }
    return false;
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> radius(0.0, 1.5), angle(0.0, 2 * M_PI);
  const double d = s.robot.min_base_distance;
  int formations = 0;
  while (formations < 300) {
    std::vector<Eigen::Vector2d> at;
    for (int j = 0; j < 4; ++j) {
      const double r = radius(rng), a = angle(rng);
      at.push_back(w.position.head<2>() + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    bool apart = true;
    for (int h = 0; h < 4; ++h)
      for (int j = h + 1; j < 4; ++j) apart = apart && (at[h] - at[j]).norm() >= d;
    double pull = 0;
    for (const Eigen::Vector2d& q : at) {
      const double length = std::hypot(dz, (q - w.position.head<2>()).norm());
      if (length < s.robot.cables.length_min) apart = false;
      pull += s.robot.cables.tension_max * dz / length;
    }
    if (!apart) continue;
    ++formations;
    Scenario held = s;
    held.robot.platform_mass = 0.999 * pull / held.robot.gravity;
    EXPECT_FALSE(refused(held)) << "a formation holds " << pull << " N";
  }
  // The bound: the k-th nearest of four bases at least 0, 1/2, 1/sqrt(3), 1/sqrt(2) times d away
  // (the smallest discs holding 1-4 points d apart). Just below it the precheck passes the task,
  // just above it names the waypoint.
  double bound = 0;
  for (const double rho : {0.0, 0.5, 1 / std::sqrt(3.0), 1 / std::sqrt(2.0)})
    bound += s.robot.cables.tension_max * dz /
             std::max(s.robot.cables.length_min, std::hypot(dz, rho * d));
  Scenario light = s, heavy = s;
  light.robot.platform_mass = 0.999 * bound / s.robot.gravity;
  heavy.robot.platform_mass = 1.001 * bound / s.robot.gravity;
  EXPECT_FALSE(refused(light));
  EXPECT_TRUE(refused(heavy));
}

TEST(Planner, BundledTasksPassThePrecheck) {
  for (const char* file :
       {"mopick_scenario1.yaml", "mopick_scenario2.yaml", "crossing_actual.yaml"}) {
    for (const Formulation f : {Formulation::kDrive, Formulation::kPaper}) {
      for (const Violation& v : PrecheckTask(MakeRobotModel(LoadExample(file)), f))
        ADD_FAILURE() << file << " " << ToString(f) << ": " << v.message;
    }
  }
  const Scenario six = testing::WithRingOfBases(LoadExample("mopick_scenario2.yaml"), 6, 0.9);
  EXPECT_TRUE(PrecheckTask(MakeRobotModel(six), Formulation::kDrive).empty());
}

// The bound is the distance of full acceleration then full speed: no speed profile with |a| <= A
// and |v| <= V from rest goes farther (random bang profiles, clamped), and it is reached.
TEST(Planner, FarthestFromRestBoundsEveryBoundedProfile) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double v = 0.05 + unit(rng), a = 0.01 + 2 * unit(rng), t = 0.1 + 20 * unit(rng);
    const int steps = 2000;
    const double h = t / steps;
    double speed = 0, distance = 0, full = 0, full_speed = 0;
    for (int k = 0; k < steps; ++k) {
      const double accel = a * (2 * unit(rng) - 1);
      const double next = std::clamp(speed + accel * h, -v, v);
      distance += 0.5 * (speed + next) * h;
      speed = next;
      const double full_next = std::min(full_speed + a * h, v);
      full += 0.5 * (full_speed + full_next) * h;
      full_speed = full_next;
    }
    const double bound = FarthestFromRest(t, v, a);
    EXPECT_LE(std::abs(distance), bound * (1 + 1e-9)) << trial;
    // The full profile's distance, up to the trapezoid's error at the step where it stops
    // accelerating.
    EXPECT_NEAR(full, bound, a * h * h) << trial;
  }
  EXPECT_DOUBLE_EQ(FarthestFromRest(2, 1, 0.25), 0.5);  // still accelerating: a t^2 / 2
  EXPECT_DOUBLE_EQ(FarthestFromRest(6, 1, 0.5), 5);     // at full speed from 2 s: v t - v^2 / 2a
}

// Scenario 1's room on a floor of 300 m x 300 m (routed on 0.6 m cells, the grid's cell budget):
// planned as in its own room, where it once took 3000 iterations and ended `failed`.
TEST(Planner, AFloorOfThreeHundredMetresPlansAsTheRoomItHolds) {
  Scenario s = LoadExample("mopick_scenario1.yaml");
  s.environment.floor_min = Eigen::Vector2d(0, 0);
  s.environment.floor_max = Eigen::Vector2d(300, 300);
  const MotionPlan m = PlanMotion(TranscriptionPlanner(SolveWithIpopt), s, PlannerOptions{});
  EXPECT_EQ(m.plan.status, PlanStatus::kOptimal) << m.plan.solver.message;
  EXPECT_TRUE(m.plan.motion_violations.empty());
  EXPECT_LT(m.plan.solver.iterations, 1000);
}

TEST(Planner, SixBases) {
  const Scenario s = testing::WithRingOfBases(LoadExample("mopick_scenario2.yaml"), 6, 0.9);
  // The differential-drive motion of six bases keeps every constraint between the nodes at
  // 100 Hz once the repairs have held it at the points where it broke.
  const MotionPlan motion = PlanMotion(TranscriptionPlanner(SolveWithIpopt), s, {});
  const Plan& plan = motion.plan;
  for (const Violation& v : plan.violations) ADD_FAILURE() << v.message;
  EXPECT_TRUE(plan.status == PlanStatus::kOptimal || plan.status == PlanStatus::kFeasible)
      << ToString(plan.status) << " " << plan.solver.message;
  EXPECT_EQ(plan.nodes.front().size(), Config::Size(6));
  ASSERT_EQ(plan.drive.size(), plan.nodes.size());
  for (const Violation& v : plan.motion_violations) ADD_FAILURE() << v.message;
}

TEST(Planner, WarmStartFromItsOwnPlanConvergesQuickly) {
  const Scenario s = LoadExample("mopick_scenario1.yaml");
  PlannerOptions options;
  options.warm_start = PlanOf("mopick_scenario1.yaml").nodes;
  options.warm_start_drive = PlanOf("mopick_scenario1.yaml").drive;
  const Plan plan = TranscriptionPlanner(SolveWithIpopt).Solve(s, options);
  EXPECT_EQ(plan.status, PlanStatus::kOptimal);
  EXPECT_EQ(plan.initial_guess, "warm start");
  // The same optimum, to the solver's relative tolerance, in fewer iterations.
  const Plan& cold = PlanOf("mopick_scenario1.yaml");
  EXPECT_LE(plan.objective, cold.objective + SolverOptions{}.tolerance * std::abs(cold.objective));
  EXPECT_LT(plan.solver.iterations, cold.solver.iterations);
}

}  // namespace
}  // namespace mcdpr

namespace mcdpr {
namespace {

// What the parallel starts rely on (problem.h, component.h): one Problem and one solve per
// thread give the same plans, to the bit, as the same solves one after the other; one block is
// evaluated from two threads at once. Run under ThreadSanitizer too (docs/reliability.md).
TEST(Threads, ConcurrentSolvesGiveTheSerialPlans) {
  // Few nodes keep the test short (the drive solve of 13 nodes: 2.7 s).
  const Scenario s = Resampled(LoadExample("mopick_scenario2.yaml"), 13);
  const TranscriptionPlanner paper(SolveWithIpopt, Formulation::kPaper);
  const TranscriptionPlanner drive(SolveWithIpopt, Formulation::kDrive);
  const Plan serial_paper = paper.Solve(s, {}), serial_drive = drive.Solve(s, {});
  ASSERT_TRUE(Planned(serial_paper.status)) << serial_paper.solver.message;
  ASSERT_TRUE(Planned(serial_drive.status)) << serial_drive.solver.message;
  Plan concurrent_paper, concurrent_drive;
  std::thread a([&] { concurrent_paper = paper.Solve(s, {}); });
  std::thread b([&] { concurrent_drive = drive.Solve(s, {}); });
  a.join();
  b.join();
  EXPECT_EQ(concurrent_paper.objective, serial_paper.objective);
  EXPECT_EQ(concurrent_drive.objective, serial_drive.objective);
  EXPECT_EQ(concurrent_paper.solver.iterations, serial_paper.solver.iterations);
  EXPECT_EQ(concurrent_drive.solver.iterations, serial_drive.solver.iterations);
  for (std::size_t i = 0; i < serial_drive.nodes.size(); ++i) {
    EXPECT_EQ(concurrent_drive.nodes[i], serial_drive.nodes[i]) << "node " << i;
  }
}

TEST(Threads, OneBlockEvaluatedFromTwoThreadsAtOnce) {
  const Scenario s = Resampled(LoadExample("mopick_scenario1.yaml"), 6);
  const WrenchModel model = WrenchModelOf(s);
  DriveLayout layout;
  const auto problem = BuildDriveTranscription(s, model, TaskSpec(s), &layout);
  std::vector<double> x(problem->initial_point().begin(), problem->initial_point().end());
  FillDriveInitialPoint(s, model, layout, StraightFormationGuess(s).nodes, {}, x);
  for (const auto& c : problem->constraints()) {
    std::vector<double> weights(c->rows(), 0.5);
    auto evaluate = [&] {
      std::vector<double> out(c->JacobianNonzeros() + c->HessianNonzeros());
      for (int repeat = 0; repeat < 3; ++repeat) {
        c->JacobianValues(x, std::span(out).first(c->JacobianNonzeros()));
        c->HessianValues(x, weights, std::span(out).last(c->HessianNonzeros()));
      }
      return out;
    };
    std::vector<double> first, second;
    std::thread t([&] { first = evaluate(); });
    second = evaluate();
    t.join();
    EXPECT_EQ(first, second) << c->name();
    EXPECT_EQ(first, evaluate()) << c->name();
  }
}

}  // namespace
}  // namespace mcdpr

namespace mcdpr {
namespace {

// Several starts (initial_guess.h's variants), the best kept.
// `nodes` > 0: the task resampled to that many nodes (the waypoints at their times), which keeps
// a test short under the sanitizers.
Plan PaperPlan(const std::string& file, int starts, int threads, int nodes = 0) {
  PlannerOptions options;
  options.starts = starts;
  options.threads = threads;
  const Scenario s = nodes > 0 ? Resampled(LoadExample(file), nodes) : LoadExample(file);
  return TranscriptionPlanner(SolveWithIpopt, Formulation::kPaper).Solve(s, options);
}

TEST(MultiStart, KeepsTheBestStartAndRecordsEach) {
  const Plan single = PaperPlan("mopick_scenario1.yaml", 1, 1, 13);
  const Plan best = PaperPlan("mopick_scenario1.yaml", 3, 2, 13);
  ASSERT_TRUE(Planned(best.status)) << best.solver.message;
  ASSERT_EQ(best.starts.size(), 3u);
  EXPECT_TRUE(single.starts.empty());
  // Start 1 is the single start's guess; the plan is the lowest objective of those that hold
  // every constraint.
  EXPECT_EQ(best.starts[0].initial_guess, single.initial_guess);
  EXPECT_EQ(best.starts[0].objective, single.objective);
  double lowest = std::numeric_limits<double>::infinity();
  for (const StartSummary& start : best.starts) {
    EXPECT_EQ(start.status, PlanStatus::kOptimal) << start.initial_guess;
    lowest = std::min(lowest, start.objective);
  }
  EXPECT_EQ(best.objective, lowest);
  EXPECT_LE(best.objective, single.objective);
  EXPECT_TRUE(best.violations.empty());
}

TEST(MultiStart, ThePlanDoesNotDependOnTheThreadCount) {
  const Plan one = PaperPlan("mopick_scenario1.yaml", 3, 1, 13);
  const Plan two = PaperPlan("mopick_scenario1.yaml", 3, 2, 13);
  const Plan many = PaperPlan("mopick_scenario1.yaml", 3, 8, 13);
  ASSERT_EQ(one.nodes.size(), two.nodes.size());
  for (std::size_t i = 0; i < one.nodes.size(); ++i) {
    EXPECT_EQ(one.nodes[i], two.nodes[i]) << "node " << i;
    EXPECT_EQ(one.nodes[i], many.nodes[i]) << "node " << i;
  }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(one.starts[k].objective, two.starts[k].objective);
}

// The paper's formulation without repairs: the best of the default starts reaches at least the
// objectives of a scipy SLSQP transcription of Eqs. 9-19 (-157.856 on scenario 1) and of the
// single start on scenario 2 (-281.08).
TEST(MultiStart, ThePaperFormulationReachesThePeersObjectives) {
  for (const auto& [file, peer] : {std::pair{"mopick_scenario1.yaml", -157.856},
                                   std::pair{"mopick_scenario2.yaml", -281.08}}) {
    const Plan plan = PaperPlan(file, 3, 2);
    ASSERT_TRUE(Planned(plan.status)) << file << " " << plan.solver.message;
    EXPECT_LE(plan.objective, peer) << file;
  }
}

}  // namespace
}  // namespace mcdpr

namespace mcdpr {
namespace {

// A warm start hands IPOPT the multipliers of the solve it continues, not only its nodes.
TEST(WarmStart, TheMultipliersOfTheEarlierSolveSaveIterations) {
  const Scenario s = LoadExample("mopick_scenario2.yaml");
  const TranscriptionPlanner paper(SolveWithIpopt, Formulation::kPaper);
  PlannerOptions cold;
  cold.starts = 1;
  const Plan first = paper.Solve(s, cold);
  ASSERT_EQ(first.status, PlanStatus::kOptimal) << first.solver.message;
  ASSERT_FALSE(first.multipliers.empty());
  PlannerOptions nodes_only = cold;
  nodes_only.warm_start = first.nodes;
  PlannerOptions with_multipliers = nodes_only;
  with_multipliers.warm_start_multipliers = first.multipliers;
  const Plan a = paper.Solve(s, nodes_only), b = paper.Solve(s, with_multipliers);
  ASSERT_EQ(a.status, PlanStatus::kOptimal) << a.solver.message;
  ASSERT_EQ(b.status, PlanStatus::kOptimal) << b.solver.message;
  EXPECT_LT(b.solver.iterations, a.solver.iterations);
  EXPECT_NEAR(b.objective, first.objective, 1e-6 * std::abs(first.objective));
  // Multipliers of another NLP (another N) are not used.
  PlannerOptions wrong = with_multipliers;
  wrong.warm_start_multipliers.constraints.pop_back();
  EXPECT_EQ(paper.Solve(s, wrong).solver.iterations, a.solver.iterations);
}

}  // namespace
}  // namespace mcdpr
