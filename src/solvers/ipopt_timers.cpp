#include "ipopt_timers.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstring>

namespace mcdpr::detail {
namespace {
thread_local bool t_silenced = false;
}  // namespace

SilencedTimersScope::SilencedTimersScope() : previous_(t_silenced) { t_silenced = true; }

SilencedTimersScope::~SilencedTimersScope() { t_silenced = previous_; }

}  // namespace mcdpr::detail

// Interposes the C library's getrusage for the whole program (see ipopt_timers.h); in this
// translation unit so that linking SilencedTimersScope links it too.
extern "C" int getrusage(int who, struct rusage* usage) noexcept {
  if (mcdpr::detail::t_silenced && (who == RUSAGE_SELF || who == RUSAGE_THREAD)) {
    std::memset(usage, 0, sizeof *usage);
    return 0;
  }
  return static_cast<int>(syscall(SYS_getrusage, who, usage));
}
