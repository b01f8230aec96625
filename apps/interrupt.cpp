// SPDX-License-Identifier: BSD-3-Clause
#include "interrupt.h"

#include <atomic>
#include <csignal>

namespace mcdpr::cli {
namespace {

std::atomic<bool> g_interrupted{false};
void OnSignal(int) { g_interrupted = true; }

}  // namespace

void InstallInterruptHandlers() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

bool Interrupted() { return g_interrupted.load(); }

}  // namespace mcdpr::cli
