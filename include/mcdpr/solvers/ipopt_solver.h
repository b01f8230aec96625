// SPDX-License-Identifier: BSD-3-Clause
// Solves an nlp::Problem with IPOPT (exact Hessian by default). IPOPT is a private dependency of
// the mcdpr::ipopt target: the core library builds without it.
#pragma once

#include "mcdpr/nlp/solver.h"

namespace mcdpr {

SolverResult SolveWithIpopt(const nlp::Problem& problem, const SolverOptions& options);

// "" when IPOPT accepts every option, else what it rejected (checked without solving).
std::string ValidateIpoptOptions(const SolverOptions& options);

}  // namespace mcdpr
