// SPDX-License-Identifier: BSD-3-Clause
// A sparse LDL^T factorization of IPOPT's KKT systems (a CAMD ordering, SuiteSparse LDL's
// symbolic factorization, and the supernodal numerical factorization of supernodal_ldl.h),
// offered to IPOPT through the MA27 entry points of its HSL loader. Private to mcdpr::ipopt.
//
// Why: Debian's IPOPT 3.11 ships MUMPS as its only linear solver, and MUMPS spends about 4 ms of
// bookkeeping per factorization of the planner's 5600-row KKT systems, whose factor holds fewer
// than 40 000 numbers; they are factored here in under 0.4 ms (docs/benchmarks.md).
//
// How it stays stable without pivoting: IPOPT's augmented system has the blocks
// [x | s | y_c | y_d] (free variables, slacks of the inequality rows, equality rows, inequality
// rows). The ordering eliminates every slack first (pivot Sigma_s + delta_w > 0), which leaves
// each inequality row with the negative pivot -delta_c - 1 / (Sigma_s + delta_w); the free
// variables and inequality rows follow in fill-reducing order, and each equality row comes right
// after a variable it ties (its own diagonal is -delta_c, often zero). With
// limited_memory_aug_solver=extended, IPOPT adds after the slacks 2 x history rows for L-BFGS's
// low-rank update, dense over the variables; they come last. The signs of D give the inertia
// IPOPT asks for (Sylvester's law).
//
// How it cannot fail silently: a pivot that is zero, or within a few roundings of the terms it
// is the sum of (|d_k| < 4 eps (|a_kk| + sum_j L_kj^2 |d_j|): its value and sign are noise, as in
// a rank-deficient or nearly rank-deficient system), makes the factorization singular, as MA27's
// would be: IPOPT then regularizes the system (delta_c > 0 on the constraint rows makes it
// quasi-definite, which factors stably in any order; delta_w on the variables) and factors it
// again, within the same iteration. A factorization is refused, and the solve must be done again
// with MUMPS (which pivots), when a pivot is not finite, or when IPOPT asks for a more accurate
// factorization (it raises MA27's pivot tolerance when iterative refinement does not bring the
// residual down); the solve is also done again with MUMPS when IPOPT could not compute a step
// with LDL's factors (its regularization reached its limit).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mcdpr::detail {

struct LdlAnalysis;  // the symbolic part of the factorizations of one solve (ldl_kkt_solver.cpp)

// Sizes of the NLP as IPOPT sees it (fixed variables removed): its augmented systems have
// free_variables + 2 inequalities + equalities rows. IPOPT's restoration phase eliminates its
// elastic variables before factoring, so its systems have the same blocks (tested).
struct KktBlocks {
  int free_variables = 0;
  int equalities = 0;
  int inequalities = 0;
};

// While one lives (on any thread), IPOPT's MA27 entry points are the LDL factorization; when the
// last one ends they are unset again, so that a later `linear_solver=ma27` meets IPOPT's own
// "not available" instead of a factorization without its blocks. Thread-safe.
class LdlAsMa27 {
 public:
  LdlAsMa27();
  ~LdlAsMa27();
  LdlAsMa27(const LdlAsMa27&) = delete;
  LdlAsMa27& operator=(const LdlAsMa27&) = delete;
};

// One IPOPT solve with LDL on this thread: the MA27 interface carries no user data, so the
// factorizations read the blocks of the NLP from the innermost scope of their thread, and report
// there why they refused a system. Scopes nest.
class LdlSolveScope {
 public:
  explicit LdlSolveScope(const KktBlocks& blocks);
  ~LdlSolveScope();
  LdlSolveScope(const LdlSolveScope&) = delete;
  LdlSolveScope& operator=(const LdlSolveScope&) = delete;

  const KktBlocks& blocks() const { return blocks_; }
  // Why a factorization was refused (the first reason); empty while LDL was sound. Once set,
  // every later factorization of the scope is refused too, so IPOPT stops.
  const std::optional<std::string>& trouble() const { return trouble_; }
  void Refuse(std::string reason);
  // IPOPT raises the pivot tolerance it passes when it wants a more accurate factorization.
  // Returns whether `tolerance` is larger than the first one the scope saw.
  bool AsksForMoreAccuracy(double tolerance);
  // The analysis of the solve's KKT pattern, kept for its factorizations (IPOPT's pattern and
  // ordering do not change within a solve).
  const std::shared_ptr<LdlAnalysis>& analysis() const { return analysis_; }
  LdlAnalysis& Keep(std::shared_ptr<LdlAnalysis> analysis);
  // Analyses of earlier solves (most recent first): the solve's analysis is one of them when its
  // pattern is one of theirs, and then only checks that the pattern is the same.
  void Remember(std::vector<std::shared_ptr<LdlAnalysis>> earlier) {
    earlier_ = std::move(earlier);
  }
  // The current analysis, or the remembered one for this pattern (and, given, this ordering),
  // made current; null when there is none.
  LdlAnalysis* Find(int n, int nz, const int* irn, const int* icn, const int* perm = nullptr);
  // The current analysis and the remembered ones, most recent first, at most `count`.
  std::vector<std::shared_ptr<LdlAnalysis>> Recent(std::size_t count) const;

 private:
  LdlAsMa27 hook_;
  KktBlocks blocks_;
  LdlSolveScope* previous_;
  std::optional<std::string> trouble_;
  double first_tolerance_ = -1;
  std::shared_ptr<LdlAnalysis> analysis_;
  std::vector<std::shared_ptr<LdlAnalysis>> earlier_;
};

}  // namespace mcdpr::detail
