// SPDX-License-Identifier: BSD-3-Clause
// mcdpr: trajectory planning for mobile cable-driven parallel robots.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "interrupt.h"
#include "mcdpr/io/file_error.h"
#include "mcdpr/io/scenario_loader.h"

int main(int argc, char** argv) {
  mcdpr::cli::InstallInterruptHandlers();
  CLI::App app{"mcdpr: trajectory planning for mobile cable-driven parallel robots"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("mcdpr ") + MCDPR_VERSION);
  std::function<int()> run;
  mcdpr::cli::AddEvaluateCommand(app, run);
  mcdpr::cli::AddPlanCommand(app, run);
  mcdpr::cli::AddCompareCommand(app, run);
  mcdpr::cli::AddWorkspaceCommand(app, run);
#ifdef MCDPR_WITH_SIMULATION
  mcdpr::cli::AddSimulateCommand(app, run);
#endif
  // A first word that is no command and no flag: CLI11 would only say that a command is needed.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "error: '" << argv[1] << "' is no mcdpr command; the commands are " << names
                << " (mcdpr --help)\n";
      return mcdpr::cli::kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : mcdpr::cli::kExitBadInput;
  }
  // Bad input of every kind exits 2 with its message; anything else escaping a command is a bug
  // and says so, with its own code, rather than passing for a task that could not be planned.
  try {
    // Fault injection for the exit-code tests: a bug's path cannot be reached by input.
    if (const char* fault = std::getenv("MCDPR_INJECT_FAULT");
        fault != nullptr && std::string(fault) == "internal") {
      throw std::logic_error("injected fault (MCDPR_INJECT_FAULT=internal)");
    }
    return run();
  } catch (const mcdpr::io::Stopped&) {
    std::cerr << "interrupted: nothing written\n";
    return mcdpr::cli::kExitInterrupted;
  } catch (const mcdpr::io::ScenarioError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return mcdpr::cli::kExitBadInput;
  } catch (const mcdpr::UnsupportedRobot& e) {
    std::cerr << "error: " << e.what() << "\n";
    return mcdpr::cli::kExitBadInput;
  } catch (const mcdpr::cli::UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return mcdpr::cli::kExitBadInput;
  } catch (const mcdpr::io::FileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return mcdpr::cli::kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return mcdpr::cli::kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "internal error: out of memory\n";
    return mcdpr::cli::kExitInternalError;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what()
              << " (a bug in mcdpr: please report it with the command and its input)\n";
    return mcdpr::cli::kExitInternalError;
  } catch (...) {
    std::cerr << "internal error: an unknown exception (a bug in mcdpr)\n";
    return mcdpr::cli::kExitInternalError;
  }
}
