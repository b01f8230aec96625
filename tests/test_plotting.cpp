// SPDX-License-Identifier: BSD-3-Clause
// The figures of mcdpr::plot: every figure is a valid PNG and SVG of its page size with its
// curves on it, written whole, the same for the same inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "canvas.h"
#include "examples.h"
#include "image_check.h"
#include "mcdpr/orchestration/motion_planning.h"
#include "mcdpr/planning/greedy_planner.h"
#include "mcdpr/planning/plan_metrics.h"
#include "mcdpr/plotting/figures.h"

namespace mcdpr {
namespace {

using test::ReadFileBytes;

class Figures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(testing::LoadExample("mopick_scenario2.yaml"));
    const Plan plan = GreedyPlanner().Solve(*scenario_, {});
    motion_ = new MotionPlan(ProfilePlan(*scenario_, plan, 50.0));
    dir_ = ::testing::TempDir() + "/figures";
    std::filesystem::create_directories(dir_);
  }
  static void TearDownTestSuite() {
    delete motion_;
    delete scenario_;
  }

  // Both files of a figure: valid, of the page size, and above the empty page's size.
  static void ExpectFigure(const std::vector<std::string>& files, const std::string& stem,
                           std::uint32_t width = 1200, std::uint32_t height = 800) {
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[0], stem + ".png");
    EXPECT_EQ(files[1], stem + ".svg");
    const std::string png = ReadFileBytes(files[0]);
    const test::PngInfo info = test::ReadPngInfo(png);
    EXPECT_TRUE(info.valid) << files[0];
    EXPECT_EQ(info.width, width) << files[0];
    EXPECT_EQ(info.height, height) << files[0];
    EXPECT_GT(png.size(), test::kMinFigurePngBytes) << files[0];
    const std::string svg = ReadFileBytes(files[1]);
    EXPECT_TRUE(test::LooksLikeSvg(svg)) << files[1];
    EXPECT_NE(svg.find("viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height)),
              std::string::npos)
        << files[1];
    EXPECT_GT(svg.size(), test::kMinFigureSvgBytes) << files[1];
    EXPECT_FALSE(std::filesystem::exists(files[0] + ".partial"));
    EXPECT_FALSE(std::filesystem::exists(files[1] + ".partial"));
  }

  static std::string Stem(const std::string& name) { return dir_ + "/" + name; }

  static Scenario* scenario_;
  static MotionPlan* motion_;
  static std::string dir_;
};

Scenario* Figures::scenario_ = nullptr;
MotionPlan* Figures::motion_ = nullptr;
std::string Figures::dir_;

// The size thresholds of ExpectFigure mean something: a page with a frame, ticks and labels and
// no curves stays below them.
TEST_F(Figures, AnEmptyFrameStaysBelowTheSizeThresholds) {
  const std::vector<std::string> files = plot::RenderFigure(Stem("empty"), {}, [](plot::Canvas& c) {
    c.pl().vpor(0.1, 0.74, 0.1, 0.9);
    c.pl().wind(0, 40, -1, 1);
    c.pl().box("bcnstg", 0, 0, "bcnstvg", 0, 0);
    c.pl().mtex("b", 2.6, 0.5, 0.5, "t (s)");
    c.pl().mtex("t", 2.0, 0.5, 0.5, "an empty frame");
  });
  ASSERT_EQ(files.size(), 2u);
  EXPECT_TRUE(test::ReadPngInfo(ReadFileBytes(files[0])).valid);
  EXPECT_LT(ReadFileBytes(files[0]).size(), test::kMinFigurePngBytes);
  EXPECT_LT(ReadFileBytes(files[1]).size(), test::kMinFigureSvgBytes);
}

TEST_F(Figures, PathsVelocitiesAndMarginOfAPlan) {
  ExpectFigure(plot::PlotPaths(*scenario_, motion_->plan, motion_->samples, Stem("paths")),
               Stem("paths"));
  ExpectFigure(plot::PlotVelocities(*scenario_, motion_->samples, Stem("velocities")),
               Stem("velocities"));
  ExpectFigure(plot::PlotMargin(*scenario_, motion_->plan, motion_->commands, Stem("margin")),
               Stem("margin"));
}

TEST_F(Figures, PathsAndMarginOfNodesWithoutAMotion) {
  ExpectFigure(plot::PlotPaths(*scenario_, motion_->plan, {}, Stem("paths_nodes")),
               Stem("paths_nodes"));
  ExpectFigure(plot::PlotMargin(*scenario_, motion_->plan, {}, Stem("margin_nodes")),
               Stem("margin_nodes"));
}

TEST_F(Figures, ComparisonOfTwoPlanners) {
  const PlanMetrics m = MeasurePlan(motion_->plan, scenario_->robot.num_bases());
  PlanMetrics half = m;
  for (auto& row : half.base_distance) {
    for (double& d : row) d *= 0.5;
  }
  ExpectFigure(
      plot::PlotComparison(*scenario_, {{"greedy", m}, {"halved", half}}, Stem("comparison")),
      Stem("comparison"));
}

TEST_F(Figures, TrackingOfASimulatedRun) {
  plot::TrackingSeries series;
  const int p = scenario_->robot.num_bases();
  series.tension.resize(p);
  series.tilt.resize(p);
  series.lift.resize(p);
  for (const MotionSample& m : motion_->samples) {
    series.t.push_back(m.t);
    series.error.push_back(0.01 * (1 + std::sin(m.t)));
    for (int j = 0; j < p; ++j) {
      series.tension[j].push_back(8 + j + std::cos(m.t));
      series.tilt[j].push_back(0.01 * j * std::abs(std::sin(m.t)));
      series.lift[j].push_back(0.001 * j * std::abs(std::cos(m.t)));
    }
  }
  ExpectFigure(plot::PlotTracking(*scenario_, series, Stem("tracking")), Stem("tracking"), 1200,
               1000);
}

TEST_F(Figures, WorkspaceHeatMap) {
  const Eigen::VectorXd bases = StartState(*scenario_);
  const WorkspaceGrid grid =
      MapWorkspace(WrenchModelOf(*scenario_), bases, 0.8, scenario_->environment.floor_min,
                   scenario_->environment.floor_max, 0.05);
  ExpectFigure(plot::PlotWorkspace(*scenario_, grid, Stem("workspace")), Stem("workspace"));
}

TEST_F(Figures, TheSameInputsGiveTheSameFiles) {
  const auto a = plot::PlotPaths(*scenario_, motion_->plan, motion_->samples, Stem("same_a"));
  const auto b = plot::PlotPaths(*scenario_, motion_->plan, motion_->samples, Stem("same_b"));
  for (int k = 0; k < 2; ++k) {
    const std::string fa = ReadFileBytes(a[k]), fb = ReadFileBytes(b[k]);
    EXPECT_FALSE(fa.empty());
    EXPECT_TRUE(fa == fb) << a[k] << " and " << b[k] << " differ";
  }
}

TEST_F(Figures, AnUnwritableFolderThrowsNamingTheFileAndLeavesNothing) {
  const std::string stem = dir_ + "/no/such/folder/paths";
  try {
    plot::PlotPaths(*scenario_, motion_->plan, motion_->samples, stem);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(stem + ".png"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/no"));
}

// A figure whose drawing fails leaves neither the figure nor its temporary file.
TEST_F(Figures, ADrawingThatThrowsLeavesNoFile) {
  const std::string stem = Stem("throws");
  EXPECT_THROW(
      plot::RenderFigure(stem, {}, [](plot::Canvas&) { throw std::runtime_error("drawing"); }),
      std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(stem + ".png"));
  EXPECT_FALSE(std::filesystem::exists(stem + ".png.partial"));
}

}  // namespace
}  // namespace mcdpr
