// IPOPT 3.11 times every one of its tasks with two getrusage system calls at its start and two at
// its end, always (3.12 and later have the option timing_statistics=no; 3.11 does not). On this
// project's plans that is about 160 000 system calls per plan, a third of the planning time on a
// virtual machine (docs/benchmarks.md). Private to mcdpr::ipopt.
//
// mcdpr therefore defines getrusage itself: outside a SilencedTimersScope it is the system call,
// exactly; inside one, on the scope's thread, RUSAGE_SELF and RUSAGE_THREAD read all zeros, which
// is what IPOPT's timers see. mcdpr reports wall time, measured by itself; IPOPT's CPU-time
// statistics and its max_cpu_time limit are what is lost, so the solver does not silence the
// timers when the caller sets max_cpu_time.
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

}  // namespace mcdpr::detail
