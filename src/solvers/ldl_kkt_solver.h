// A sparse LDL^T factorization of IPOPT's KKT systems (SuiteSparse's LDL with a CAMD ordering),
// offered to IPOPT through the MA27 entry points of its HSL loader. Private to mcdpr::ipopt.
//
// Why: Debian's IPOPT 3.11 ships MUMPS as its only linear solver, and MUMPS spends about 4 ms of
// bookkeeping per factorization of the planner's 5600-row KKT systems, whose factor holds fewer
// than 40 000 numbers; LDL factors them in about 0.4 ms (docs/benchmarks.md).
//
// How it stays stable without pivoting: IPOPT's augmented system has the blocks
// [x | s | y_c | y_d] (free variables, slacks of the inequality rows, equality rows, inequality
// rows). The ordering eliminates every slack first (pivot Sigma_s + delta_w > 0), which leaves
// each inequality row with the negative pivot -delta_c - 1 / (Sigma_s + delta_w); the free
// variables and inequality rows follow in fill-reducing order, and the equality rows come last,
// once the variables they tie are gone (their own diagonal is -delta_c, often zero). The signs of
// D give the inertia IPOPT asks for (Sylvester's law); IPOPT's iterative refinement corrects the
// rounding of small pivots late in a solve.
#pragma once

namespace mcdpr::detail {

// Sizes of the NLP as IPOPT sees it (fixed variables removed): its augmented systems have
// free_variables + 2 inequalities + equalities rows. IPOPT's restoration phase eliminates its
// elastic variables before factoring, so its systems have the same blocks (tested).
struct KktBlocks {
  int free_variables = 0;
  int equalities = 0;
  int inequalities = 0;
};

// Points IPOPT's MA27 entry points (`linear_solver=ma27`) at the LDL factorization. Idempotent
// and thread-safe; call before IpoptApplication::Initialize.
void InstallLdlAsMa27();

// The MA27 interface carries no user data: while a scope lives, factorizations on its thread
// read the blocks of the NLP being solved from it. Scopes nest.
class KktBlocksScope {
 public:
  explicit KktBlocksScope(const KktBlocks& blocks);
  ~KktBlocksScope();
  KktBlocksScope(const KktBlocksScope&) = delete;
  KktBlocksScope& operator=(const KktBlocksScope&) = delete;

 private:
  KktBlocks blocks_;
  const KktBlocks* previous_;
};

}  // namespace mcdpr::detail
