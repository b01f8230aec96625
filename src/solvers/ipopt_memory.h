// SPDX-License-Identifier: BSD-3-Clause
// What SolveWithIpopt keeps in a SolverMemory (mcdpr/nlp/solver.h) from one solve for the next.
// Private to mcdpr::ipopt.
#pragma once

#include <IpIpoptApplication.hpp>
#include <memory>
#include <vector>

#include "ldl_kkt_solver.h"
#include "mcdpr/nlp/solver.h"

namespace mcdpr::detail {

struct IpoptMemory {
  // The LDL analyses of the last solves' KKT patterns, most recent first: a replanner's horizons
  // alternate between a few shapes.
  static constexpr std::size_t kAnalyses = 4;
  std::vector<std::shared_ptr<LdlAnalysis>> analyses;
  // The last quiet solve's application (print_level 0: it has no journal), reused with its
  // options cleared: building one registers every IPOPT option, about 0.2 ms a solve.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

// The IpoptMemory of `memory`, made when it holds none; null without a memory.
inline IpoptMemory* IpoptMemoryOf(SolverMemory* memory) {
  if (memory == nullptr) return nullptr;
  using Kept = std::shared_ptr<IpoptMemory>;
  auto* kept = std::any_cast<Kept>(&memory->kept);
  if (kept == nullptr || !*kept)
    kept = &memory->kept.emplace<Kept>(std::make_shared<IpoptMemory>());
  return kept->get();
}

}  // namespace mcdpr::detail
