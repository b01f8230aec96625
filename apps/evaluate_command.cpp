// SPDX-License-Identifier: BSD-3-Clause
// mcdpr evaluate: wrench feasibility of the start configuration or of CSV rows.
#include <iostream>
#include <memory>

#include "commands.h"
#include "interrupt.h"
#include "mcdpr/io/configurations_csv.h"
#include "mcdpr/io/evaluation_report.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/wrench/general_wrench.h"

namespace mcdpr::cli {
namespace {

struct EvaluateOptions {
  std::string scenario;
  std::string configs;
  std::string format = "json";
};

// A general robot (FORMAT.md, "General robots"): its task's poses, the start and each waypoint
// with the bases at their starts.
int EvaluateGeneral(const Scenario& scenario, const EvaluateOptions& o) {
  if (!o.configs.empty()) {
    throw UsageError(
        "--configs: rows of a general robot's poses are not read yet; without it "
        "the start and every waypoint pose are evaluated");
  }
  const GeneralWrenchModel model(scenario);
  std::vector<io::NamedPose> poses = {{"start", StartPose(scenario), {}}};
  for (int w = 0; w < static_cast<int>(scenario.task.waypoints.size()); ++w)
    poses.push_back({scenario.task.waypoints[w].name, WaypointPose(scenario, w), {}});
  for (io::NamedPose& p : poses) p.evaluation = model.Evaluate(p.pose);
  if (o.format == "csv") {
    std::cout << io::GeneralEvaluationsToCsv(scenario, poses);
  } else {
    std::cout << io::GeneralEvaluationsToJson(scenario, poses).dump(2) << "\n";
  }
  return kExitOk;
}

int RunEvaluate(const EvaluateOptions& o) {
  const Scenario scenario = io::LoadScenarioFile(o.scenario);
  if (scenario.robot.General()) return EvaluateGeneral(scenario, o);
  std::vector<Eigen::VectorXd> states = {StartState(scenario)};
  if (!o.configs.empty()) states = io::ReadConfigurationsCsv(o.configs, scenario.robot.num_bases());
  const WrenchModel model = WrenchModelOf(scenario);
  std::vector<io::EvaluatedConfiguration> items;
  for (const Eigen::VectorXd& x : states) {
    if (Interrupted()) {
      std::cerr << "interrupted: nothing written\n";
      return kExitInterrupted;
    }
    PoseEvaluation e = model.Evaluate(x);
    // The traction search costs about 1 ms per base: only the JSON report carries it.
    std::vector<BaseTraction> traction;
    if (o.format == "json") traction = TractionOf(scenario.robot, x, e);
    items.push_back({x, std::move(e), std::move(traction)});
  }
  if (o.format == "csv") {
    std::cout << io::EvaluationsToCsv(scenario, items);
  } else {
    std::cout << io::EvaluationsToJson(scenario, items).dump(2) << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Wrench feasibility (mu, tensions, tipping) of the start or of CSV configurations");
  cmd->add_option("scenario", options->scenario, "Scenario YAML file")->required();
  cmd->add_option("--configs", options->configs,
                  "CSV of configurations: px,py,pz,b1x,b1y,...,bpx,bpy (header row allowed)");
  cmd->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"json", "csv"}));
  cmd->callback([options, &run] { run = [options] { return RunEvaluate(*options); }; });
}

}  // namespace mcdpr::cli
