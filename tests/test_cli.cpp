// End-to-end checks of the mcdpr program: exit codes and what it prints.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace {

struct Result {
  int code;
  std::string out;
};

Result RunCli(const std::string& args) {
  const std::string cmd = std::string(MCDPR_CLI) + " " + args + " 2>&1";
  Result r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kExamples = MCDPR_EXAMPLES_DIR;

TEST(CliEvaluate, StartOfScenarioOneIsFeasible) {
  const Result r = RunCli("evaluate " + kExamples + "/mopick_scenario1.yaml");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\"wrench_feasible\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"capacity_margin\""), std::string::npos);
}

TEST(CliEvaluate, CsvConfigurations) {
  const std::string csv = ::testing::TempDir() + "/configs.csv";
  FILE* f = fopen(csv.c_str(), "w");
  ASSERT_NE(f, nullptr);
  fputs("px,py,pz,b1x,b1y,b2x,b2y,b3x,b3y,b4x,b4y\n", f);
  fputs("1.2,2.0,1.0,0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8\n", f);
  fputs("5.0,2.0,1.0,0.4,1.2,2.0,1.2,2.0,2.8,0.4,2.8\n", f);
  fclose(f);
  const Result r =
      RunCli("evaluate " + kExamples + "/mopick_scenario1.yaml --configs " + csv + " --format csv");
  EXPECT_EQ(r.code, 0) << r.out;
  // Header plus two rows; the second pose (platform outside the bases) is infeasible.
  int lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 3) << r.out;
  EXPECT_NE(r.out.find("mu_N,wrench_feasible"), std::string::npos);
}

TEST(CliEvaluate, BadInputExitsTwoWithPosition) {
  const Result r = RunCli("evaluate /nonexistent.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("/nonexistent.yaml: cannot read"), std::string::npos) << r.out;
}

}  // namespace
