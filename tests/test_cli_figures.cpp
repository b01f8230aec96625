// SPDX-License-Identifier: BSD-3-Clause
// End-to-end checks of The figures and the page of `mcdpr plan`, with and without `--no-plots`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_text.h"
#include "mcdpr/model/configuration.h"

namespace {

#ifdef MCDPR_WITH_PLOTS
TEST(CliFigures, PlanDrawsItsFiguresAndAReportWithThemInside) {
  const std::string out = ::testing::TempDir() + "/figures_plan";
  const Result r = PlanGreedyScenarioTwo(out);
  EXPECT_EQ(r.code, kGreedyExit) << r.out;
  ExpectFigures(out, {"paths", "velocities", "margin"});
  const std::string page = Slurp(out + "/report.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("mopick_scenario2: plan (greedy)"), std::string::npos);
  EXPECT_NE(page.find("<th>min mu over the motion (N)</th>"), std::string::npos);
  EXPECT_NE(page.find("<th>min mu at the nodes (N)</th>"), std::string::npos);
  EXPECT_EQ(Count(page, "src=\"data:image/png;base64,"), 3u);
  // Self-contained: nothing fetched from the network (three.js's comments name web sites: the
  // markup outside the inlined scripts is what a browser would fetch from).
  std::string markup;
  for (std::size_t at = 0; at < page.size();) {
    const std::size_t open = page.find("<script", at);
    markup += page.substr(at, open == std::string::npos ? open : open - at);
    if (open == std::string::npos) break;
    const std::size_t close = page.find("</script>", open);
    ASSERT_NE(close, std::string::npos);
    at = close + 9;
  }
  EXPECT_EQ(markup.find("http://"), std::string::npos);
  EXPECT_EQ(markup.find("https://"), std::string::npos);
#ifdef MCDPR_WITH_REPLAY
  EXPECT_NE(page.find("<div id=\"mcdpr-replay\">"), std::string::npos);
  EXPECT_EQ(Count(page, "<script"), 4u);  // the scene, three.js, its orbit controls, the viewer
#else
  EXPECT_EQ(Count(page, "<script"), 0u);
#endif
}

TEST(CliFigures, NoPlotsWritesTheReportWithoutFiguresAndRemovesEarlierOnes) {
  const std::string out = ::testing::TempDir() + "/figures_none";
  std::filesystem::create_directories(out);
  WriteText(out + "/paths.png", "from an earlier run");
  WriteText(out + "/tracking.svg", "from an earlier run");
  const Result r = PlanGreedyScenarioTwo(out, " --no-plots");
  EXPECT_EQ(r.code, kGreedyExit) << r.out;
  for (const char* f : {"paths.png", "paths.svg", "velocities.png", "margin.svg", "tracking.svg"}) {
    EXPECT_FALSE(std::filesystem::exists(out + "/" + f)) << f;
  }
  const std::string page = Slurp(out + "/report.html");
  EXPECT_NE(page.find("<th>status</th>"), std::string::npos);
  EXPECT_EQ(page.find("<img"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);  // no replay either
}

#endif
}  // namespace
