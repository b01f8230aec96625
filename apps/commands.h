// SPDX-License-Identifier: BSD-3-Clause
// The subcommands of the mcdpr program; each registers its options and returns the exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>

namespace mcdpr::cli {

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNotPlanned = 3;
inline constexpr int kExitInternalError = 4;  // a bug (or no memory left): never bad input
inline constexpr int kExitInterrupted = 130;

// A command-line mistake that CLI11's own checks cannot see (a malformed NAME=VALUE, a plan step
// out of range): named by its flag, exit kExitBadInput.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Adds the subcommand to app; `run` is set to the function that executes it once parsed.
void AddEvaluateCommand(CLI::App& app, std::function<int()>& run);
void AddPlanCommand(CLI::App& app, std::function<int()>& run);
void AddCompareCommand(CLI::App& app, std::function<int()>& run);
void AddWorkspaceCommand(CLI::App& app, std::function<int()>& run);
#ifdef MCDPR_WITH_SIMULATION
void AddSimulateCommand(CLI::App& app, std::function<int()>& run);
#endif

}  // namespace mcdpr::cli
