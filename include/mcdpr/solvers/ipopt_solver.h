// SPDX-License-Identifier: BSD-3-Clause
// Solves an nlp::Problem with IPOPT (exact Hessian by default). IPOPT is a private dependency of
// the mcdpr::ipopt target: the core library builds without it.
#pragma once

#include "mcdpr/nlp/solver.h"

namespace mcdpr {

SolverResult SolveWithIpopt(const nlp::Problem& problem, const SolverOptions& options);

// The options' own issues (SolverOptions::Validate), else what IPOPT rejects of them (path
// `ipopt_option`; found by setting them and, for options beyond mcdpr's own, a probe solve).
ValidationIssues ValidateIpoptOptions(const SolverOptions& options);

}  // namespace mcdpr
