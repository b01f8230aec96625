// SPDX-License-Identifier: BSD-3-Clause
// What the commands leave on disk: a run that fails while writing (a full disk) or an output
// folder that cannot be made leaves nothing of the run, and an earlier run stays whole.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"

namespace {
namespace fs = std::filesystem;

const std::string kExamples = MCDPR_EXAMPLES_DIR;

// A disk that fills up after 100 kB of a file: RLIMIT_FSIZE, with SIGXFSZ ignored, makes every
// write past it fail with EFBIG, as ENOSPC would. Every command's output has a larger file.
const std::string kFullDisk = "trap '' XFSZ; prlimit --fsize=100000";

fs::path Scratch(const std::string& name) { return ScratchDir("files-" + name); }

// Every file and folder under dir (relative paths, sorted) with its contents.
std::vector<std::pair<std::string, std::string>> Tree(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> tree;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    std::string content;
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      content = text.str();
    }
    tree.emplace_back(fs::relative(e.path(), dir).string(), std::move(content));
  }
  std::sort(tree.begin(), tree.end());
  return tree;
}

// The greedy plan of scenario 2 (0.2 s, infeasible between the nodes: exit 3, written).
std::string GreedyPlan(const fs::path& out) {
  return "plan " + kExamples + "/mopick_scenario2.yaml -o " + out.string() +
         " --planner greedy --repairs 0 -q";
}

// Each command, into a folder that does not exist yet and into one that holds an earlier run of
// the same command, on a disk that fills up: exit 2 naming the file in the output folder (not a
// staging name), and the tree exactly as it was.
TEST(CliFiles, AFullDiskLeavesTheOutputFolderAsItWas) {
  const fs::path dir = Scratch("full-disk");
  ASSERT_EQ(RunCli(GreedyPlan(dir / "plan")).code, 3);
  const std::vector<std::string> commands = {
      GreedyPlan(dir / "out"),
      "workspace " + kExamples + "/mopick_scenario1.yaml -o " + (dir / "out").string(),
      "compare " + kExamples + "/mopick_scenario1.yaml -o " + (dir / "out").string() + " -q",
      "simulate " + (dir / "plan").string() + " -o " + (dir / "out").string() + " -q",
      "simulate " + (dir / "plan").string() + " -q",  // into the plan folder itself
  };
  for (const std::string& command : commands) {
    for (bool earlier : {false, true}) {
      fs::remove_all(dir / "out");
      if (earlier) {
        ASSERT_LE(RunCli(command).code, 3) << command;
      }
      const auto before = Tree(dir);
      const Result r = RunCli(command, "", kFullDisk);
      EXPECT_EQ(r.code, 2) << command << "\n" << r.out;
      EXPECT_NE(r.out.find("cannot write: File too large"), std::string::npos) << r.out;
      EXPECT_NE(r.out.find(dir.string()), std::string::npos) << r.out;
      EXPECT_EQ(r.out.find(".mcdpr-staging"), std::string::npos) << r.out;
      EXPECT_TRUE(Tree(dir) == before) << command << (earlier ? " over an earlier run" : "");
    }
  }
  fs::remove_all(dir);
}

// Stopped by nothing, the staged run replaces the earlier one's files and keeps the user's own.
TEST(CliFiles, ARunReplacesTheEarlierRunsFilesAndKeepsOthers) {
  const fs::path dir = Scratch("replace");
  const fs::path out = dir / "out";
  ASSERT_EQ(RunCli(GreedyPlan(out) + " --no-plots").code, 3);
  { std::ofstream(out / "notes.txt") << "mine"; }
  { std::ofstream(out / "paths.png") << "an earlier run's figure"; }
  ASSERT_EQ(RunCli(GreedyPlan(out) + " --no-plots").code, 3);
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  EXPECT_FALSE(fs::exists(out / "paths.png"));  // not drawn this time: not left from before
  EXPECT_TRUE(fs::exists(out / "plan.json"));
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".mcdpr-staging"), std::string::npos);
  }
  fs::remove_all(dir);
}

// Output paths the system cannot make are refused before any work, naming -o: a dangling
// symbolic link, a path past PATH_MAX, a name past NAME_MAX.
TEST(CliFiles, AnOutputFolderTheSystemCannotMakeIsRefusedUpFront) {
  const fs::path dir = Scratch("refused");
  fs::create_symlink(dir / "missing" / "target", dir / "dangling");
  std::string deep = dir.string();
  while (deep.size() < 4200) deep += "/abcdefgh";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(dir / "dangling").string(), "is a symbolic link to"},
      {(dir / "dangling" / "sub").string(), "is a symbolic link to"},
      {deep, "more than the system takes (PATH_MAX"},
      {(dir / std::string(300, 'n')).string(), "more than the system takes (NAME_MAX"},
  };
  const auto before = Tree(dir);
  for (const auto& [out, reason] : cases) {
    const Result r = RunCli(GreedyPlan(out));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("error: -o"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(reason), std::string::npos) << r.out;
    EXPECT_TRUE(Tree(dir) == before) << out.substr(0, 80);
  }
  fs::remove_all(dir);
}

}  // namespace
