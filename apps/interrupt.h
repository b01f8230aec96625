// SPDX-License-Identifier: BSD-3-Clause
// Ctrl-C and SIGTERM for every subcommand: installed first thing in main, so that a signal that
// comes while a file is still being read stops the run at its first check instead of killing it.
//
// Every phase of the program asks Interrupted() often; a single call into a library cannot (the
// first ordering of a large KKT system by CAMD takes seconds). So a watchdog ends the process
// with exit 130 when a signal has not been obeyed within kGraceSeconds, unless a WritingPhase is
// open: nothing of a run is on disk before its writing phase, and the writing phases themselves
// ask between files and take back what they wrote.
#pragma once

namespace mcdpr::cli {

inline constexpr double kGraceSeconds = 0.7;

void InstallInterruptHandlers();
// A SIGINT or SIGTERM arrived.
bool Interrupted();

// While one exists, the watchdog leaves the stopping to the code that writes.
class WritingPhase {
 public:
  WritingPhase();
  ~WritingPhase();
  WritingPhase(const WritingPhase&) = delete;
  WritingPhase& operator=(const WritingPhase&) = delete;
};

}  // namespace mcdpr::cli
