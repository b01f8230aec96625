// SPDX-License-Identifier: BSD-3-Clause
// The replay's data: decimation, the executed poses of a planned track, and the scene's JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "examples.h"
#include "mcdpr/io/replay.h"
#include "mcdpr/io/report_html.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/trajectory/replay_track.h"
#include "mcdpr/wrench/wrench_model.h"
#include "test_robots.h"

namespace mcdpr {
namespace {

std::vector<double> Times(double duration, double rate) {
  std::vector<double> t;
  const int n = static_cast<int>(std::lround(duration * rate));
  for (int k = 0; k <= n; ++k) t.push_back(k / rate);
  return t;
}

TEST(ReplayIndices, KeepTheReplayRateWithBothEnds) {
  const std::vector<double> t = Times(10.0, 100.0);
  const std::vector<std::size_t> kept = ReplayIndices(t, 25.0);
  ASSERT_EQ(kept.size(), 251u);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), t.size() - 1);
  for (std::size_t k = 1; k < kept.size(); ++k)
    EXPECT_NEAR(t[kept[k]] - t[kept[k - 1]], 0.04, 1e-9);
  // A duration that is not a multiple of the period still ends on the last sample.
  const std::vector<double> odd = Times(1.03, 100.0);
  const std::vector<std::size_t> odd_kept = ReplayIndices(odd, 25.0);
  EXPECT_EQ(odd_kept.back(), odd.size() - 1);
  EXPECT_NEAR(odd[odd_kept[odd_kept.size() - 2]], 1.0, 1e-9);
  // Slower samples than the rate: every one is kept.
  EXPECT_EQ(ReplayIndices(Times(2.0, 10.0), 25.0).size(), 21u);
  EXPECT_TRUE(ReplayIndices({}, 25.0).empty());
  EXPECT_EQ(ReplayIndices({0.0}, 25.0).size(), 1u);
  EXPECT_THROW(ReplayIndices(t, 0.0), std::invalid_argument);
  EXPECT_THROW(ReplayIndices(t, std::nan("")), std::invalid_argument);
}

class ReplayOfScenarioOne : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(testing::LoadExample("mopick_scenario1.yaml"));
    Scenario& s = *scenario_;
    s.task.steps = 3;
    s.task.waypoints.clear();
    Eigen::VectorXd x0 = StartState(s), x1 = x0, x2 = x0;
    Config::PlatformOf(x1) += Eigen::Vector3d(0.1, 0.05, 0);
    Config::PlatformOf(x2) += Eigen::Vector3d(0.2, 0.1, 0);
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      Config::BaseOf(x1, j) += Eigen::Vector2d(0.1, 0.05);
      Config::BaseOf(x2, j) += Eigen::Vector2d(0.2, 0.1);
    }
    motion_ = new MotionPlan(ProfilePlan(s, MakePlan(s, WrenchModelOf(s), {x0, x1, x2}), 100.0));
  }
  static void TearDownTestSuite() {
    delete motion_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static MotionPlan* motion_;
};
Scenario* ReplayOfScenarioOne::scenario_ = nullptr;
MotionPlan* ReplayOfScenarioOne::motion_ = nullptr;

TEST_F(ReplayOfScenarioOne, APlannedTrackShowsTheCommandedPoses) {
  const MotionPlan& m = *motion_;
  ASSERT_EQ(m.commands.size(), m.samples.size());
  const ReplayTrack track = PlannedTrack("plan", m);
  const std::vector<std::size_t> kept = ReplayIndices(
      [&] {
        std::vector<double> t;
        for (const MotionSample& s : m.samples) t.push_back(s.t);
        return t;
      }(),
      kReplayRate);
  ASSERT_EQ(track.frames.size(), kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const ReplayFrame& f = track.frames[i];
    const MotionSample& s = m.samples[kept[i]];
    const CommandSample& c = m.commands[kept[i]];
    EXPECT_EQ(f.t, s.t);
    EXPECT_EQ(Config::PlatformOf(f.x), Config::PlatformOf(s.x));
    for (int j = 0; j < 4; ++j) {
      EXPECT_EQ(Config::BaseOf(f.x, j), c.bases[j].position);  // what the wheels make, not the plan
      EXPECT_EQ(f.x(Config::Heading(j)), c.bases[j].heading);
    }
    EXPECT_EQ(f.capacity_margin, c.capacity_margin);
    EXPECT_EQ(f.tensions, c.tensions.size() ? c.tensions : c.holding);
  }
  // A motion without its commands (an interrupted profile) has no frames.
  MotionPlan cut = m;
  cut.commands.clear();
  EXPECT_TRUE(PlannedTrack("plan", cut).frames.empty());
}

TEST_F(ReplayOfScenarioOne, TheSceneHoldsTheFurnitureTheRobotAndEveryFrame) {
  Scenario s = *scenario_;
  s.robot.bases[1].name = "</script><b>M2";  // YAML allows it; the page must not end early
  s.environment.moving_obstacles.push_back(
      {"cart", 0.3, 0.6, {{6.0, Eigen::Vector2d(3.3, -0.5)}, {18.0, Eigen::Vector2d(3.3, 5.5)}}});
  ReplayTrack track = PlannedTrack("plan", *motion_);
  track.frames[1].tensions.resize(0);              // no feasible tension: null
  track.frames[2].capacity_margin = std::nan("");  // unknown: null
  const std::string text = io::ReplaySceneJson(s, {track, track});
  EXPECT_EQ(text.find("</"), std::string::npos);
  const nlohmann::json scene = nlohmann::json::parse(text);
  EXPECT_EQ(scene["bases"][1]["name"], "</script><b>M2");
  EXPECT_EQ(scene["tables"].size(), s.environment.tables.size());
  EXPECT_EQ(scene["obstacles"].size(), s.environment.obstacles.size());
  ASSERT_EQ(scene["keep_out"].size(), s.environment.tables.size() + s.environment.obstacles.size());
  EXPECT_EQ(scene["waypoints"].size(), s.task.waypoints.size());
  EXPECT_EQ(scene["bases"][0]["footprint"].size(), 2 * s.robot.bases[0].footprint.size());
  EXPECT_DOUBLE_EQ(scene["tension"]["max"].get<double>(), s.robot.cables.tension_max);
  // Obstacle outlines are circles of the inflated radius (base radius + safety margin).
  const Obstacle& o = s.environment.obstacles[0];
  const double r = o.radius + s.robot.bases[0].radius + s.environment.safety_margin;
  const nlohmann::json& outline = scene["keep_out"][s.environment.tables.size()]["outline"];
  for (std::size_t k = 0; k < outline.size(); k += 2) {
    const double dx = outline[k].get<double>() - o.center.x();
    const double dy = outline[k + 1].get<double>() - o.center.y();
    EXPECT_NEAR(std::hypot(dx, dy), r, 2e-4);
  }
  ASSERT_EQ(scene["moving_obstacles"].size(), 1u);
  EXPECT_EQ(scene["moving_obstacles"][0]["path"],
            nlohmann::json::parse("[6.0, 3.3, -0.5, 18.0, 3.3, 5.5]"));
  EXPECT_DOUBLE_EQ(scene["moving_obstacles"][0]["height"].get<double>(), 0.6);
  ASSERT_EQ(scene["tracks"].size(), 2u);
  const nlohmann::json& t = scene["tracks"][0];
  const std::size_t n = track.frames.size(), p = 4;
  ASSERT_EQ(t["t"].size(), n);
  ASSERT_EQ(t["platform"].size(), 3 * n);
  ASSERT_EQ(t["bases"].size(), 3 * p * n);
  ASSERT_EQ(t["tensions"].size(), p * n);
  ASSERT_EQ(t["mu"].size(), n);
  EXPECT_TRUE(t["tensions"][p].is_null());
  EXPECT_TRUE(t["mu"][2].is_null());
  EXPECT_FALSE(t["mu"][1].is_null());
  // Base 2 of frame 3, to 0.1 mm: x, y, heading frame after frame, base after base.
  const ReplayFrame& f = track.frames[3];
  EXPECT_NEAR(t["bases"][3 * (3 * p + 2)].get<double>(), f.x(Config::Base(2, 0)), 5e-5);
  EXPECT_NEAR(t["bases"][3 * (3 * p + 2) + 1].get<double>(), f.x(Config::Base(2, 1)), 5e-5);
  EXPECT_NEAR(t["bases"][3 * (3 * p + 2) + 2].get<double>(), f.x(Config::Heading(2)), 5e-5);
  EXPECT_NEAR(t["platform"][3 * 3 + 2].get<double>(), f.x(Config::Platform(2)), 5e-5);
}

#ifdef MCDPR_WITH_REPLAY
TEST_F(ReplayOfScenarioOne, TheReportInlinesTheReplayAndItsScripts) {
  io::Report report;
  report.title = "t";
  report.replay_scene = io::ReplaySceneJson(*scenario_, {PlannedTrack("plan", *motion_)});
  const std::string page = io::ReportHtml(report);
  ASSERT_TRUE(io::ReplayAvailable());
  EXPECT_NE(page.find("<div id=\"mcdpr-replay\">"), std::string::npos);
  EXPECT_NE(page.find(report.replay_scene), std::string::npos);
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos);  // three.js itself
  EXPECT_NE(page.find("THREE.OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("window.mcdprReplay"), std::string::npos);
  report.replay_scene.clear();
  EXPECT_EQ(io::ReportHtml(report).find("mcdpr-replay"), std::string::npos);
}
#else
TEST_F(ReplayOfScenarioOne, WithoutTheReplayTheReportHasNoViewer) {
  io::Report report;
  report.title = "t";
  report.replay_scene = io::ReplaySceneJson(*scenario_, {PlannedTrack("plan", *motion_)});
  EXPECT_FALSE(io::ReplayAvailable());
  EXPECT_EQ(io::ReportHtml(report).find("mcdpr-replay"), std::string::npos);
}
#endif

}  // namespace
}  // namespace mcdpr
