// mcdpr: trajectory planning for mobile cable-driven parallel robots.
#include <iostream>

#include "commands.h"
#include "interrupt.h"
#include "mcdpr/io/scenario_loader.h"

int main(int argc, char** argv) {
  mcdpr::cli::InstallInterruptHandlers();
  CLI::App app{"mcdpr: trajectory planning for mobile cable-driven parallel robots"};
  app.require_subcommand(1);
  std::function<int()> run;
  mcdpr::cli::AddEvaluateCommand(app, run);
  mcdpr::cli::AddPlanCommand(app, run);
  mcdpr::cli::AddCompareCommand(app, run);
  mcdpr::cli::AddWorkspaceCommand(app, run);
#ifdef MCDPR_WITH_SIMULATION
  mcdpr::cli::AddSimulateCommand(app, run);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : mcdpr::cli::kExitBadInput;
  }
  try {
    return run();
  } catch (const mcdpr::io::ScenarioError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return mcdpr::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return mcdpr::cli::kExitNotPlanned;
  }
}
