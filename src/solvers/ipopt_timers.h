// SPDX-License-Identifier: BSD-3-Clause
// IPOPT 3.11 times every one of its tasks with two getrusage system calls at its start and two at
// its end, always (3.12 and later have the option timing_statistics=no; 3.11 does not). On this
// project's plans that is about 160 000 system calls per plan, a third of the planning time on a
// virtual machine (docs/benchmarks.md). Private to mcdpr::ipopt.
//
// While a SilencedTimersScope lives, IPOPT's own calls to getrusage (its library's entry in its
// procedure linkage table) go to a function that, on a thread inside a scope, answers zeros for
// RUSAGE_SELF and RUSAGE_THREAD, which is what IPOPT's timers then see, and otherwise is the C
// library's getrusage. The entry is given back when the last scope of the process ends. Nothing
// else in the program sees any change: its getrusage stays the C library's. mcdpr reports wall
// time, measured by itself; IPOPT's CPU-time statistics and its max_cpu_time limit are what is
// lost, so the solver does not silence the timers when the caller sets max_cpu_time.
#pragma once

namespace mcdpr::detail {

class SilencedTimersScope {
 public:
  SilencedTimersScope();
  ~SilencedTimersScope();
  SilencedTimersScope(const SilencedTimersScope&) = delete;
  SilencedTimersScope& operator=(const SilencedTimersScope&) = delete;

 private:
  bool previous_;
};

// Whether IPOPT's getrusage entry is redirected now (a scope lives somewhere in the process).
bool TimersRedirected();

}  // namespace mcdpr::detail
