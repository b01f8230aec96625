// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/geometry.h"

namespace mcdpr::io {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string& Scenario1Text() {
  static const std::string text =
      ReadFile(std::string(MCDPR_EXAMPLES_DIR) + "/mopick_scenario1.yaml");
  return text;
}

// Scenario 1 with the first occurrence of `from` replaced by `to`.
std::string Mutated(const std::string& from, const std::string& to) {
  std::string text = Scenario1Text();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Loads text and returns the error message (empty when it loads).
std::string ErrorOf(const std::string& text) {
  try {
    LoadScenarioText(text, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLoader, LoadsBothReferenceScenarios) {
  const Scenario s1 = LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/mopick_scenario1.yaml");
  EXPECT_EQ(s1.name, "mopick_scenario1");
  ASSERT_EQ(s1.robot.num_bases(), 4);
  EXPECT_EQ(s1.robot.bases[2].name, "M3");
  EXPECT_EQ(s1.robot.bases[2].start, Eigen::Vector2d(2.0, 2.8));
  EXPECT_DOUBLE_EQ(s1.robot.bases[2].exit_height, 1.2);  // merged from base_defaults
  EXPECT_EQ(s1.robot.bases[2].footprint.size(), 4u);
  EXPECT_DOUBLE_EQ(s1.robot.bases[2].drum_radius, 0.1);  // default
  EXPECT_EQ(s1.task.steps, 47);
  ASSERT_EQ(s1.task.waypoints.size(), 3u);
  EXPECT_EQ(s1.task.waypoints[1].step, 32);
  EXPECT_EQ(s1.environment.tables.size(), 2u);
  EXPECT_EQ(s1.environment.obstacles.size(), 3u);
  EXPECT_DOUBLE_EQ(s1.planner.weight_base_motion, 0.6);
  const Scenario s2 = LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/mopick_scenario2.yaml");
  EXPECT_EQ(s2.task.steps, 81);
  EXPECT_EQ(s2.robot.bases[0].footprint.size(), 4u);
}

// FORMAT.md's "General robots": the two reference files load with every key they use, and the
// paper's robots stay what they were.
TEST(ScenarioLoader, ReadsTheGeneralRobotsOfTheReferenceFiles) {
  const Scenario f = LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/fastkit_like.yaml");
  EXPECT_TRUE(f.robot.RigidPlatform());
  EXPECT_TRUE(f.robot.General());
  EXPECT_EQ(GeneralKey(f.robot), "robot.platform.inertia");
  EXPECT_EQ(f.robot.platform_inertia, Eigen::Vector3d(0.1667, 0.1667, 0.2667));
  EXPECT_EQ(f.robot.platform_size, Eigen::Vector3d(0.4, 0.4, 0.2));
  ASSERT_EQ(f.robot.num_bases(), 2);
  const BaseSpec& m2 = f.robot.bases[1];
  ASSERT_EQ(m2.cables.size(), 4u);
  EXPECT_EQ(m2.cables[3].name, "M2.RR");
  EXPECT_EQ(m2.cables[3].exit, Eigen::Vector3d(-0.4, -0.35, 2.0));
  EXPECT_EQ(m2.cables[3].attachment, Eigen::Vector3d(0.2, -0.2, 0.1));
  EXPECT_DOUBLE_EQ(m2.start_heading, 3.141592653589793);
  EXPECT_FALSE(m2.fixed);
  EXPECT_DOUBLE_EQ(m2.mass, 200.0);  // from base_defaults
  EXPECT_EQ(f.task.start_orientation, Eigen::Vector3d::Zero());
  ASSERT_EQ(f.task.waypoints.size(), 3u);
  EXPECT_EQ(f.task.waypoints[0].orientation, Eigen::Vector3d::Zero());  // the default
  EXPECT_EQ(f.task.waypoints[1].orientation, Eigen::Vector3d(0, 0, 0.3));
  EXPECT_EQ(f.task.disturbance, Eigen::Vector3d(5, 5, 5));
  ASSERT_TRUE(f.task.moment_disturbance.has_value());
  EXPECT_EQ(*f.task.moment_disturbance, Eigen::Vector3d(0.5, 0.5, 0.5));
  EXPECT_EQ(f.planner.max_tilt, 0.35);
  EXPECT_EQ(f.planner.max_angular_speed, 0.3);

  const Scenario c = LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/fixed_cdpr8.yaml");
  ASSERT_EQ(c.robot.num_bases(), 4);
  int cables = 0;
  for (const BaseSpec& b : c.robot.bases) {
    EXPECT_TRUE(b.fixed) << b.name;
    cables += static_cast<int>(CablesOf(b).size());
  }
  EXPECT_EQ(cables, 8);
  EXPECT_EQ(c.robot.bases[0].cables[1].name, "P1.2");  // unnamed: the base's name and its index
  EXPECT_EQ(c.robot.bases[0].cables[1].exit, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(c.task.waypoints[1].orientation, Eigen::Vector3d(0.15, -0.1, 0.4));

  const Scenario s1 = LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/mopick_scenario1.yaml");
  EXPECT_FALSE(s1.robot.General());
  EXPECT_EQ(GeneralKey(s1.robot), "");
  ASSERT_EQ(CablesOf(s1.robot.bases[0]).size(), 1u);
  EXPECT_EQ(CablesOf(s1.robot.bases[0])[0].exit, Eigen::Vector3d(0, 0, 1.2));
  EXPECT_FALSE(s1.task.moment_disturbance.has_value());
}

// What the general keys may not be, each named by its key.
TEST(ScenarioLoader, TheGeneralKeysAreValidatedWithTheirPaths) {
  const std::string fastkit = ReadFile(std::string(MCDPR_EXAMPLES_DIR) + "/fastkit_like.yaml");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = fastkit;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return ErrorOf(text);
  };
  EXPECT_NE(with("inertia: [0.1667, 0.1667, 0.2667]", "inertia: [0.1, 0.1, 0.5]")
                .find("robot.platform.inertia: each moment must be > 0 and at most the sum"),
            std::string::npos);
  EXPECT_NE(with("name: M1.FR", "name: M1.FL").find("duplicate cable name 'M1.FL'"),
            std::string::npos);
  EXPECT_NE(with("max_tilt: 0.35", "max_tilt: 2.0").find("planner.max_tilt: must be in (0, pi/2)"),
            std::string::npos);
  EXPECT_NE(with("orientation: [0.0, 0.0, 0.3]}", "orientation: [0.5, 0.0, 0.3]}")
                .find("task.waypoints[1].orientation: roll and pitch must be within"),
            std::string::npos);
  std::string fixed = ReadFile(std::string(MCDPR_EXAMPLES_DIR) + "/fixed_cdpr8.yaml");
  fixed.replace(fixed.find("fixed: true"), 11, "fixed: yes");
  EXPECT_NE(ErrorOf(fixed).find("robot.base_defaults.fixed: must be true or false"),
            std::string::npos)
      << ErrorOf(fixed);
  EXPECT_NE(with("disturbance: [5.0, 5.0, 5.0, 0.5, 0.5, 0.5]", "disturbance: [5.0, 5.0, 5.0, 0.5]")
                .find("must be a list of 3 numbers (forces) or 6"),
            std::string::npos);
  // A point mass (scenario 1) has no orientation, no moment disturbance, no orientation bounds.
  EXPECT_NE(ErrorOf(Mutated("platform_z: [0.5, 1.15]", "platform_z: [0.5, 1.15]\n  max_tilt: 0.3"))
                .find("planner.max_tilt: needs a rigid platform"),
            std::string::npos);
}

TEST(ScenarioLoader, ReadsMovingObstaclesAndTheirPaths) {
  const Scenario s = LoadScenarioText(
      Mutated(
          "\ntask:",
          "\n  moving_obstacles:\n    - {name: cart, radius: 0.3, height: 0.6, path: [[6, 3.3, "
          "-0.5], [18, 3.3, 5.5]]}\n    - {radius: 0.2, height: 1.7, path: [[0, 1, 1]]}\ntask:"),
      "x");
  ASSERT_EQ(s.environment.moving_obstacles.size(), 2u);
  const MovingObstacle& cart = s.environment.moving_obstacles[0];
  EXPECT_EQ(cart.name, "cart");
  EXPECT_DOUBLE_EQ(cart.radius, 0.3);
  ASSERT_EQ(cart.path.size(), 2u);
  EXPECT_DOUBLE_EQ(cart.path[1].t, 18.0);
  EXPECT_EQ(cart.path[1].position, Eigen::Vector2d(3.3, 5.5));
  EXPECT_EQ(s.environment.moving_obstacles[1].name, "MO2");
  // Held at the first point before it, linear between, held at the last after.
  EXPECT_EQ(CenterAt(cart, 0.0), Eigen::Vector2d(3.3, -0.5));
  EXPECT_TRUE(CenterAt(cart, 12.0).isApprox(Eigen::Vector2d(3.3, 2.5)));
  EXPECT_EQ(CenterAt(cart, 30.0), Eigen::Vector2d(3.3, 5.5));
  EXPECT_DOUBLE_EQ(MaxSpeed(cart), 0.5);
  EXPECT_EQ(MaxSpeed(s.environment.moving_obstacles[1]), 0.0);
  int nearest = -1;
  EXPECT_NEAR(MovingClearance({3.3, 2.5}, 12.0, 0.3, s.environment, &nearest), -0.6, 1e-12);
  EXPECT_EQ(nearest, 0);
}

// The validation's largest scenario loads: 16 moving obstacles (kMaxMovingObstacles) of 10 000
// points each (kMaxObstaclePathPoints), within the file-size and node limits.
TEST(ScenarioLoader, ReadsTheMostMovingObstaclesOfTheMostPoints) {
  std::string obstacles = "\n  moving_obstacles:";
  for (int k = 0; k < 16; ++k) {
    obstacles += "\n    - {radius: 0.2, height: 1, path: [";
    for (int i = 0; i < 10000; ++i) {
      obstacles += (i ? ",[" : "[") + std::to_string(i) + ",6.9," + std::to_string(k % 5) + "]";
    }
    obstacles += "]}";
  }
  const Scenario s = LoadScenarioText(Mutated("\ntask:", obstacles + "\ntask:"), "x");
  ASSERT_EQ(s.environment.moving_obstacles.size(), 16u);
  EXPECT_EQ(s.environment.moving_obstacles.back().path.size(), 10000u);
}

// A bad value in robot.base_defaults is one error where it is written, not one per base that
// takes it; a base that overrides it has its own.
TEST(ScenarioLoader, ABadDefaultIsReportedOnceWhereItIsWritten) {
  EXPECT_EQ(ErrorOf(Mutated("    mass: 9.0  ", "    mass: -9.0  ")),
            "bad.yaml:24:11: robot.base_defaults.mass: must be in 0.001 .. 1e+06 (got -9)");
  std::string text = Mutated("    mass: 9.0  ", "    mass: -9.0  ");
  text.replace(text.find("{name: M2,"), 10, "{name: M2, mass: -2,");
  const std::string both = ErrorOf(text);
  EXPECT_NE(both.find("robot.base_defaults.mass: must be"), std::string::npos) << both;
  EXPECT_NE(both.find("robot.bases[1].mass: must be in 0.001 .. 1e+06 (got -2)"), std::string::npos)
      << both;
  EXPECT_EQ(std::count(both.begin(), both.end(), '\n'), 1) << both;
}

TEST(ScenarioLoader, BaseEntryOverridesDefaults) {
  const Scenario s = LoadScenarioText(
      Mutated("{name: M2, start: [2.0, 1.2]}", "{name: M2, start: [2.0, 1.2], mass: 12.5}"), "x");
  EXPECT_DOUBLE_EQ(s.robot.bases[1].mass, 12.5);
  EXPECT_DOUBLE_EQ(s.robot.bases[0].mass, 9.0);
}

struct BadCase {
  const char* label;
  const char* from;
  const char* to;
  const char* key;      // the key path the message must name
  const char* message;  // a fragment of the message
};

class ScenarioValidation : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioValidation, NamesFileLineAndKey) {
  const BadCase& c = GetParam();
  const std::string error = ErrorOf(Mutated(c.from, c.to));
  ASSERT_FALSE(error.empty()) << c.label;
  EXPECT_NE(error.find(std::string(c.key) + ": "), std::string::npos) << error;
  EXPECT_NE(error.find(c.message), std::string::npos) << error;
  EXPECT_TRUE(std::regex_search(error, std::regex("^bad\\.yaml:[0-9]+:[0-9]+: "))) << error;
}

INSTANTIATE_TEST_SUITE_P(
    Classes, ScenarioValidation,
    ::testing::Values(
        BadCase{"missing_key", "    tension_max: 15.0", "    # gone", "robot.cables.tension_max",
                "missing required key"},
        BadCase{"not_a_map", "    mass: 1.0                 # kg", "    # gone", "robot.platform",
                "must be a mapping"},
        BadCase{"wrong_type", "  dt: 0.75", "  dt: fast", "task.dt", "must be a number"},
        BadCase{"wrong_shape", "start: [1.2, 2.0, 0.8]", "start: [1.2, 2.0]", "task.start",
                "list of 3 numbers"},
        BadCase{"negative_mass", "    mass: 9.0 ", "    mass: -9.0 ", "robot.base_defaults.mass",
                "must be in 0.001 .. 1e+06 (got -9)"},
        BadCase{"tension_bounds", "tension_max: 15.0", "tension_max: -1.0",
                "robot.cables.tension_max", "must be > tension_min"},
        BadCase{"length_bounds", "length_max: 2.5", "length_max: 0.2", "robot.cables.length_max",
                "must be > length_min"},
        BadCase{"bow_tie_footprint",
                "      - [0.15, -0.15]         # counter-clockwise, z = 0\n      - [0.15, 0.15]",
                "      - [0.15, 0.15]\n      - [0.15, -0.15]", "robot.base_defaults.footprint",
                "edges 2 and 4 cross"},
        BadCase{"clockwise_footprint",
                "      - [0.15, -0.15]         # counter-clockwise, z = 0\n      - [0.15, 0.15]\n"
                "      - [-0.15, 0.15]\n      - [-0.15, -0.15]",
                "      - [-0.15, -0.15]\n      - [-0.15, 0.15]\n      - [0.15, 0.15]\n"
                "      - [0.15, -0.15]",
                "robot.base_defaults.footprint", "counter-clockwise"},
        BadCase{"nonconvex_footprint", "      - [-0.15, 0.15]",
                "      - [0.0, 0.0]\n      - [-0.15, 0.15]", "robot.base_defaults.footprint",
                "convex"},
        BadCase{"waypoint_beyond_n", "step: 32", "step: 60", "task.waypoints[1].step",
                "must be in 2..N"},
        BadCase{"waypoint_order", "step: 32", "step: 5", "task.waypoints[1].step",
                "after the previous waypoint"},
        BadCase{"start_in_obstacle", "{name: M2, start: [2.0, 1.2]}",
                "{name: M2, start: [2.8, 1.9]}", "robot.bases[1].start",
                "inside the inflated table T1"},
        BadCase{"nan", "gravity: 9.81", "gravity: .nan", "robot.gravity", "finite"},
        BadCase{"inf", "safety_margin: 0.05", "safety_margin: .inf", "environment.safety_margin",
                "finite"},
        BadCase{"unknown_key", "  safety_margin: 0.05", "  safety_margn: 0.05",
                "environment.safety_margn", "did you mean 'safety_margin'"},
        BadCase{
            "moving_times_decrease", "\ntask:",
            "\n  moving_obstacles:\n    - {name: cart, radius: 0.3, height: 0.6, path: [[6, 3.3, "
            "0], [4, 3.3, 5]]}\ntask:",
            "environment.moving_obstacles[0].path[1].t", "times must increase"},
        BadCase{
            "moving_empty_path", "\ntask:",
            "\n  moving_obstacles:\n    - {name: cart, radius: 0.3, height: 0.6, path: []}\ntask:",
            "environment.moving_obstacles[0].path", "needs 1..10000 points (got 0)"},
        BadCase{"moving_nan", "\ntask:",
                "\n  moving_obstacles:\n    - {name: cart, radius: 0.3, height: 0.6, path: [[.nan, "
                "3.3, 0]]}\ntask:",
                "environment.moving_obstacles[0].path[0][0]", "finite"},
        BadCase{"moving_point_shape", "\ntask:",
                "\n  moving_obstacles:\n    - {name: cart, radius: 0.3, height: 0.6, path: [[1, "
                "3.3]]}\ntask:",
                "environment.moving_obstacles[0].path[0]", "list of 3 numbers"},
        BadCase{"moving_radius", "\ntask:",
                "\n  moving_obstacles:\n    - {name: cart, radius: 0, height: 0.6, path: [[1, 3.3, "
                "0]]}\ntask:",
                "environment.moving_obstacles[0].radius", "must be > 0"},
        BadCase{"moving_name_clash", "\ntask:",
                "\n  moving_obstacles:\n    - {name: T1, radius: 0.3, height: 0.6, path: [[1, 3.3, "
                "0]]}\ntask:",
                "environment.moving_obstacles[0].name", "duplicate table or obstacle name 'T1'"},
        BadCase{"unknown_top_key", "planner:", "planer:", "planer", "did you mean 'planner'"},
        BadCase{"bad_format", "format: mcdpr-scenario/1", "format: mcdpr-scenario/9", "format",
                "must be 'mcdpr-scenario/1'"},
        BadCase{"duplicate_base", "{name: M2,", "{name: M1,", "robot.bases[1].name", "duplicate"},
        BadCase{"too_few_bases",
                "    - {name: M3, start: [2.0, 2.8]}\n    - {name: M4, start: [0.4, 2.8]}\n", "",
                "robot.bases", "at least 3"},
        BadCase{"bases_too_close", "{name: M2, start: [2.0, 1.2]}", "{name: M2, start: [0.6, 1.2]}",
                "robot.bases[1].start", "below min_base_distance"},
        BadCase{"steps_integer", "steps: 47", "steps: 47.5", "task.steps", "integer"},
        BadCase{"huge_n", "steps: 47", "steps: 100000000", "task.steps", "must be in 2.."}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.label); });

TEST(ScenarioLoader, SyntaxErrorHasPosition) {
  const std::string error = ErrorOf("format: mcdpr-scenario/1\nrobot: [1, 2\n");
  EXPECT_TRUE(std::regex_search(error, std::regex("^bad\\.yaml:[0-9]+:[0-9]+: YAML syntax error")))
      << error;
}

// One document per file: its start and end markers are fine, anything after them is not.
TEST(ScenarioLoader, ASecondDocumentIsRefusedWithItsLine) {
  const std::string one = Scenario1Text();
  EXPECT_EQ(ErrorOf("%YAML 1.2\n--- # the scenario\n" + one + "...\n# the end\n"), "");
  const int lines = static_cast<int>(std::count(one.begin(), one.end(), '\n'));
  EXPECT_EQ(ErrorOf(one + "---\nname: other\n"), "bad.yaml:" + std::to_string(lines + 1) +
                                                     ":1: a second YAML document: a scenario "
                                                     "file holds one");
  EXPECT_EQ(ErrorOf("---\n" + one + "...\nname: other\n"),
            "bad.yaml:" + std::to_string(lines + 3) +
                ":1: a second YAML document: a scenario "
                "file holds one");
  // A `---` inside a value's text is no marker.
  EXPECT_EQ(ErrorOf(Mutated("name: mopick_scenario1", "name: \"mopick---1\"")), "");
}

TEST(ScenarioLoader, MissingFileIsReported) {
  try {
    LoadScenarioFile("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scenario.yaml: cannot read"),
              std::string::npos);
  }
}

TEST(ScenarioLoader, EveryProblemIsListed) {
  std::string text = Mutated("mass: 1.0 ", "mass: -1.0 ");
  text.replace(text.find("length_max: 2.5"), 15, "length_max: 0.1");
  const std::string error = ErrorOf(text);
  EXPECT_NE(error.find("robot.platform.mass"), std::string::npos);
  EXPECT_NE(error.find("robot.cables.length_max"), std::string::npos);
}

}  // namespace
}  // namespace mcdpr::io
