// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/nlp/solver.h"

namespace mcdpr {

std::string SolverOptions::Validate() const {
  if (!(tolerance > 0)) return "tolerance must be > 0";
  if (!(constraint_tolerance > 0)) return "constraint tolerance must be > 0";
  if (max_iterations < 0) return "max_iterations must be >= 0";
  if (!(time_limit_s >= 0)) return "time limit must be >= 0";
  if (print_level < 0 || print_level > 12) return "print level must be in 0..12";
  return "";
}

std::string ToString(Hessian hessian) {
  return hessian == Hessian::kExact ? "exact" : "limited-memory";
}

std::string ToString(SolverStatus status) {
  switch (status) {
    case SolverStatus::kSolved:
      return "solved";
    case SolverStatus::kAcceptable:
      return "acceptable";
    case SolverStatus::kInfeasible:
      return "infeasible";
    case SolverStatus::kIterationLimit:
      return "iteration_limit";
    case SolverStatus::kTimeLimit:
      return "time_limit";
    case SolverStatus::kInterrupted:
      return "interrupted";
    case SolverStatus::kFailed:
      return "failed";
  }
  return "failed";
}

}  // namespace mcdpr
