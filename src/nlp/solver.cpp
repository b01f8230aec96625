// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/nlp/solver.h"

#include <numeric>

namespace mcdpr {

ValidationIssues SolverOptions::Validate() const {
  ValidationIssues out;
  const auto require = [&](bool ok, const char* path, const char* message) {
    if (!ok) out.push_back({path, message});
  };
  require(tolerance > 0, "tolerance", "must be > 0");
  require(constraint_tolerance > 0, "constraint_tolerance", "must be > 0");
  require(max_iterations >= 0, "max_iterations", "must be >= 0");
  require(time_limit_s >= 0, "time_limit_s", "must be >= 0");
  require(print_level >= 0 && print_level <= 12, "print_level", "must be in 0..12");
  require(warm_start_push > 0 && warm_start_push < 0.5, "warm_start_push", "must be in (0, 0.5)");
  return out;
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

Multipliers ExtendedTo(const Multipliers& m, const nlp::Problem& problem,
                       const std::function<bool(const std::string& part)>& may_grow) {
  const nlp::ProblemShape to = problem.Shape();
  const auto fits = [&](const auto& from, const auto& into) {
    if (from.size() != into.size()) return false;
    for (std::size_t k = 0; k < from.size(); ++k) {
      const auto& [name, size] = from[k];
      if (name != into[k].first || size > into[k].second) return false;
      if (size < into[k].second && !may_grow(name)) return false;
    }
    return true;
  };
  const auto total = [](const auto& parts) {
    return std::accumulate(parts.begin(), parts.end(), 0,
                           [](int sum, const auto& part) { return sum + part.second; });
  };
  if (m.empty() || !fits(m.shape.variable_sets, to.variable_sets) ||
      !fits(m.shape.constraint_blocks, to.constraint_blocks) ||
      !m.Fit(total(m.shape.variable_sets), total(m.shape.constraint_blocks)))
    return {};
  // Each part's old entries, then the added ones from `fill` (zero without it).
  const auto extend = [](const std::vector<double>& from, const auto& old_parts,
                         const auto& new_parts, std::span<const double> fill = {}) {
    std::vector<double> out;
    std::size_t at = 0;
    for (std::size_t k = 0; k < old_parts.size(); ++k) {
      const int old_size = old_parts[k].second;
      out.insert(out.end(), from.begin() + at, from.begin() + at + old_size);
      for (int a = old_size; a < new_parts[k].second; ++a)
        out.push_back(fill.empty() ? 0.0 : fill[out.size()]);
      at += old_size;
    }
    return out;
  };
  Multipliers out;
  out.lower = extend(m.lower, m.shape.variable_sets, to.variable_sets);
  out.upper = extend(m.upper, m.shape.variable_sets, to.variable_sets);
  out.constraints = extend(m.constraints, m.shape.constraint_blocks, to.constraint_blocks);
  if (m.x.size() == m.lower.size())
    out.x = extend(m.x, m.shape.variable_sets, to.variable_sets, problem.initial_point());
  out.shape = to;
  return out;
}

}  // namespace mcdpr
