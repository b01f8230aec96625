// SPDX-License-Identifier: BSD-3-Clause
// The io writers on inputs whose every value is known: the comparison and Fig. 5 tables, the
// workspace map, the evaluations and the plan file, each read back field by field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "examples.h"
#include "mcdpr/io/compare_csv.h"
#include "mcdpr/io/evaluation_report.h"
#include "mcdpr/io/plan_file.h"
#include "mcdpr/io/workspace_csv.h"
#include "mcdpr/model/configuration.h"
#include "mcdpr/model/resample.h"
#include "mcdpr/planning/plan_metrics.h"

namespace mcdpr {
namespace {

using testing::LoadExample;

std::vector<std::vector<std::string>> Rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    std::string f;
    while (std::getline(l, f, ',')) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

// Scenario 1's start, then the same with base 1 moved 0.3 m along x and the platform 0.4 m along
// y: every path length is known.
struct TwoNodes {
  Scenario s = Resampled(LoadExample("mopick_scenario1.yaml"), 2);
  Plan plan;
  PlanMetrics metrics;
  TwoNodes() {
    s.task.waypoints.clear();
    Eigen::VectorXd end = StartState(s);
    end[Config::Base(0, 0)] += 0.3;
    end[Config::Platform(1)] += 0.4;
    plan = MakePlan(s, WrenchModelOf(s), {StartState(s), end});
    plan.solver.iterations = 17;
    metrics = MeasurePlan(plan, s.robot.num_bases());
  }
};

TEST(CompareCsv, OneRowPerPlannerWithItsPathLengths) {
  const TwoNodes t;
  const std::vector<io::ComparedPlan> plans = {{"drive", &t.plan, t.metrics, 1.5, 12.0},
                                               {"greedy", &t.plan, t.metrics, 0.25, 3.0}};
  const auto rows = Rows(io::CompareCsv(t.s.robot, plans));
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string>& h = rows[0];
  ASSERT_EQ(h.size(), 8 + 4 + 4u);
  EXPECT_EQ(h[0], "planner");
  EXPECT_EQ(h[8], t.s.robot.bases[0].name + "_path_m");
  EXPECT_EQ(h.back(), "wall_time_s");
  for (int r = 1; r <= 2; ++r) ASSERT_EQ(rows[r].size(), h.size()) << r;
  EXPECT_EQ(rows[1][0], "drive");
  EXPECT_EQ(rows[2][0], "greedy");
  EXPECT_NEAR(std::stod(rows[1][6]), 0.4, 1e-12);  // platform_path_m
  EXPECT_NEAR(std::stod(rows[1][7]), 0.3, 1e-12);  // base_path_total_m
  EXPECT_NEAR(std::stod(rows[1][8]), 0.3, 1e-12);  // base 1
  EXPECT_EQ(rows[1][9], "0");                      // base 2 stays
  EXPECT_EQ(rows[1][12], "12");                    // max_wheel_acceleration
  EXPECT_EQ(rows[1][13], "17");                    // iterations
  EXPECT_EQ(rows[2][15], "0.25");                  // wall_time_s
}

TEST(PathLengthCsv, CumulativeDistancesPerStepPaddedToTheLongestPlan) {
  const TwoNodes t;
  const auto rows = Rows(io::PathLengthCsv(t.s.robot, 0.75, {{"a", &t.plan, t.metrics, 0, 0}}));
  ASSERT_EQ(rows.size(), 3u);  // header and one row a node
  EXPECT_EQ(rows[0][0], "step");
  EXPECT_EQ(rows[0][2], "a_bases_m");
  EXPECT_EQ(rows[1][0], "1");
  EXPECT_EQ(rows[2][1], "0.75");
  EXPECT_EQ(rows[1][2], "0");
  EXPECT_NEAR(std::stod(rows[2][2]), 0.3, 1e-12);
  EXPECT_NEAR(std::stod(rows[2][3]), 0.4, 1e-12);
}

TEST(WorkspaceCsv, EveryGridPointXOuterWithMinusInfinityWhereNoTensionHolds) {
  WorkspaceGrid g;
  g.z = 1.25;
  g.xs = Eigen::Vector2d(0.0, 0.5);
  g.ys = Eigen::Vector3d(-1.0, 0.0, 1.0);
  g.margin = Eigen::MatrixXd::Constant(2, 3, 2.5);
  g.margin(1, 2) = -std::numeric_limits<double>::infinity();
  const auto rows = Rows(io::WorkspaceCsv(g));
  ASSERT_EQ(rows.size(), 1 + 6u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"x_m", "y_m", "z_m", "mu_N"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"0", "-1", "1.25", "2.5"}));
  EXPECT_EQ(rows[4], (std::vector<std::string>{"0.5", "-1", "1.25", "2.5"}));
  EXPECT_EQ(rows[6], (std::vector<std::string>{"0.5", "1", "1.25", "-inf"}));
  // A stop asked before the first row leaves the header only.
  EXPECT_EQ(Rows(io::WorkspaceCsv(g, [] { return false; })).size(), 1u);
}

TEST(Evaluations, TheCsvAndTheJsonCarryTheSameMargin) {
  const Scenario s = LoadExample("mopick_scenario1.yaml");
  const WrenchModel model = WrenchModelOf(s);
  const Eigen::VectorXd x = StartState(s);
  const std::vector<io::EvaluatedConfiguration> items = {{x, model.Evaluate(x), {}}};
  const auto rows = Rows(io::EvaluationsToCsv(s, items));
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[1].size(), rows[0].size());
  std::size_t mu = 0;
  while (mu < rows[0].size() && rows[0][mu] != "mu_N") ++mu;
  ASSERT_LT(mu, rows[0].size());
  const nlohmann::json j = io::EvaluationsToJson(s, items);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_NEAR(std::stod(rows[1][mu]), items[0].evaluation.margin.value, 1e-9);
  EXPECT_NEAR(j[0]["capacity_margin"].get<double>(), items[0].evaluation.margin.value, 1e-12);
}

TEST(PlanFile, WhatIsWrittenReadsBackNodeForNode) {
  const TwoNodes t;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mcdpr_writers_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "plan.json").string();
  io::WritePlanJson(path, t.s, t.plan);
  const io::PlanFile back = io::ReadPlanFile(path, t.s.robot.num_bases());
  std::filesystem::remove_all(dir);
  ASSERT_EQ(back.nodes.size(), t.plan.nodes.size());
  for (std::size_t i = 0; i < back.nodes.size(); ++i)
    EXPECT_TRUE(back.nodes[i].isApprox(t.plan.nodes[i], 1e-12)) << "node " << i;
  EXPECT_DOUBLE_EQ(back.dt, t.s.task.dt);
  EXPECT_EQ(back.status, ToString(t.plan.status));
  EXPECT_EQ(back.iterations, 17);
  EXPECT_EQ(back.scenario, t.s.name);
}

}  // namespace
}  // namespace mcdpr
