// SPDX-License-Identifier: BSD-3-Clause
#include "interrupt.h"

#include <semaphore.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <thread>

namespace mcdpr::cli {
namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_writing{0};
sem_t g_signalled;  // posted by the handler (sem_post is async-signal-safe)

void OnSignal(int) {
  g_interrupted = true;
  sem_post(&g_signalled);
}

// Sleeps until the first signal, then gives the program its grace to stop by itself.
void Watchdog() {
  while (sem_wait(&g_signalled) != 0 && errno == EINTR) {
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(kGraceSeconds));
  if (g_writing.load() > 0) return;
  constexpr char kMessage[] = "interrupted: nothing written\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  ::_exit(130);
}

}  // namespace

void InstallInterruptHandlers() {
  sem_init(&g_signalled, 0, 0);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::thread(Watchdog).detach();
}

bool Interrupted() { return g_interrupted.load(); }

WritingPhase::WritingPhase() { ++g_writing; }
WritingPhase::~WritingPhase() { --g_writing; }

}  // namespace mcdpr::cli
