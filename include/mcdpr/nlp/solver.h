// SPDX-License-Identifier: BSD-3-Clause
// What a solver of an nlp::Problem is asked and what it answers, independent of which solver
// (IPOPT lives in the separate mcdpr::ipopt target).
#pragma once

#include <any>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mcdpr/common/validation_issue.h"
#include "mcdpr/nlp/problem.h"

namespace mcdpr {

struct IterationInfo {
  int iteration = 0;
  double objective = 0;
  double primal_infeasibility = 0;  // max constraint violation of the iterate
  double dual_infeasibility = 0;
  double elapsed_s = 0;
  // The iterate (IPOPT's accepted point of this iteration; empty where the solver has none).
  std::span<const double> x;
};

// How the solver obtains the Lagrangian's Hessian.
enum class Hessian {
  kExact,          // the problem's own second derivatives
  kLimitedMemory,  // IPOPT's L-BFGS approximation from the gradients
};

std::string ToString(Hessian hessian);  // "exact", "limited-memory"

// The multipliers of a solve: of the variables' lower and upper bounds (num_variables() each) and
// of the constraints (num_constraints()).
struct Multipliers {
  std::vector<double> lower, upper, constraints;
  nlp::ProblemShape shape;  // of the problem solved
  std::vector<double> x;    // the point they belong to (empty: not kept)
  bool empty() const { return lower.empty(); }
  // Whether they fit a problem of these sizes.
  bool Fit(int variables, int constraints_count) const {
    return static_cast<int>(lower.size()) == variables &&
           static_cast<int>(upper.size()) == variables &&
           static_cast<int>(constraints.size()) == constraints_count;
  }
};

// The multipliers laid onto `problem` when its variable sets and constraint blocks are those of
// m.shape, in the same order and of the same sizes, except the parts `may_grow` names, which may
// be longer (an NLP refined with points added at the end of those parts): the added multipliers
// get zero, and the added entries of x (when m has one) the problem's initial point. Empty when
// the shapes differ otherwise.
Multipliers ExtendedTo(const Multipliers& m, const nlp::Problem& problem,
                       const std::function<bool(const std::string& part)>& may_grow);

// What a solver keeps from one solve for later solves of problems of the same sparsity (with
// IPOPT and LDL: the ordering and symbolic factorization of the KKT systems of the last few
// structures, and IPOPT's application object), so that a sequence of solves over a few problem
// structures (a replanner's) analyses each once. Hand the same object to those solves, one solve
// at a time. The results are those of solves without it, bit for bit.
struct SolverMemory {
  std::any kept;  // the solver's own, opaque to the caller
};

struct SolverOptions {
  double tolerance = 1e-8;             // IPOPT tol
  double constraint_tolerance = 1e-8;  // IPOPT constr_viol_tol
  int max_iterations = 3000;
  double time_limit_s = 0;  // wall-clock limit, 0: none
  int print_level = 0;      // IPOPT's own output, 0: silent
  // Empty: the caller's choice for its problem (a planner picks per formulation); a bare solve
  // takes the exact Hessian.
  std::optional<Hessian> hessian;
  // Further solver options by name (for IPOPT: any of its options, e.g. mumps_pivot_order=6).
  std::vector<std::pair<std::string, std::string>> extra;
  // Called after every iteration; returning false stops the solve (status kInterrupted).
  std::function<bool(const IterationInfo&)> on_iteration;
  // Asked before every evaluation of the problem, inside the iterations and outside them (IPOPT's
  // derivative checker, its first evaluations); returning false stops the solve there (status
  // kInterrupted), so that a Ctrl-C waits for one evaluation, not one iteration. Called from the
  // solving thread only.
  std::function<bool()> keep_going;
  // A warm start's multipliers (of an earlier solve of a problem of the same sizes): the solver
  // starts from them and the problem's initial point instead of estimating them. Ignored when
  // they do not fit the problem.
  Multipliers warm_multipliers;
  // How far IPOPT pushes such a warm start into the interior of its bounds, relative and
  // absolute (its warm_start_*_push and _frac options). Measured on the paper formulation's
  // motion repairs (docs/benchmarks.md): 1e-2 keeps the repairs of scenario 1 at 6 and its final
  // solve at 13 iterations (16 without the multipliers); 1e-3 and below let a repair end
  // elsewhere, and scenario 1 then needs all 12 and stays infeasible.
  double warm_start_push = 1e-2;
  // Null: each solve analyses its problem afresh.
  std::shared_ptr<SolverMemory> memory;

  // Each option out of its range, named by its field (`tolerance`, `max_iterations`, ...).
  ValidationIssues Validate() const;
};

enum class SolverStatus {
  kSolved,      // converged to tolerance
  kAcceptable,  // converged to IPOPT's acceptable level
  kInfeasible,  // IPOPT found the problem locally infeasible
  kIterationLimit,
  kTimeLimit,
  kInterrupted,  // on_iteration returned false
  kFailed,       // any other IPOPT failure (including NaN in an evaluation)
};

std::string ToString(SolverStatus status);

// The solver converged (to its tolerance or to its acceptable level).
inline bool Converged(SolverStatus status) {
  return status == SolverStatus::kSolved || status == SolverStatus::kAcceptable;
}

struct SolverResult {
  std::string solver;  // which solver answered
  SolverStatus status = SolverStatus::kFailed;
  std::string message;  // IPOPT's return status name
  // The linear solver of the KKT systems ("ldl", or IPOPT's name, e.g. "mumps"), and why the
  // solve left LDL for MUMPS when it did (empty otherwise): the result is then MUMPS's solve.
  std::string linear_solver;
  std::string hand_over;
  int iterations = 0;
  double wall_time_s = 0;
  double objective = 0;
  std::vector<double> x;    // the last iterate (empty if IPOPT returned none)
  Multipliers multipliers;  // at x (empty with x)
};

// A solver: the planner receives one, so the core library does not depend on IPOPT.
using NlpSolver = std::function<SolverResult(const nlp::Problem&, const SolverOptions&)>;

}  // namespace mcdpr
