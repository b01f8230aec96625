// SPDX-License-Identifier: BSD-3-Clause
// Ctrl-C and SIGTERM for every subcommand: installed first thing in main, so that a signal that
// comes while a file is still being read stops the run at its first check instead of killing it.
#pragma once

namespace mcdpr::cli {

void InstallInterruptHandlers();
// A SIGINT or SIGTERM arrived.
bool Interrupted();

}  // namespace mcdpr::cli
