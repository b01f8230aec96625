// SPDX-License-Identifier: BSD-3-Clause
#include "ldl_kkt_solver.h"

#include <HSLLoader.h>

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "../common/buckets.h"
#include "supernodal_ldl.h"

extern "C" {
#include <suitesparse/camd.h>
}

namespace mcdpr::detail {
namespace {

thread_local LdlSolveScope* t_scope = nullptr;

// MA27's error codes as IPOPT reads them (INFO(1)).
constexpr int kBadOrder = -1;    // N < 1, or the matrix is not one of IPOPT's augmented systems
constexpr int kBadEntries = -2;  // NZ < 0, or an index out of range
constexpr int kIntsTooSmall = -3;
constexpr int kRealsTooSmall = -4;
// INFO(2) then holds the number of pivots before the first zero or non-finite one (MA27's rank;
// IPOPT only prints it).
constexpr int kSingular = 3;
// Not one of MA27's codes: IPOPT treats it as a fatal error of the factorization and stops; the
// solve is then done again with MUMPS (LdlSolveScope::trouble).
constexpr int kHandOver = -7;

// A pivot below this fraction of the terms it is the sum of is within a few roundings of them:
// its value and its sign are noise. (The planner's factorizations on the bundled scenarios keep
// at least 2.7e-15, 12 roundings; docs/formulation.md.)
constexpr double kCancellation = 4 * DBL_EPSILON;

// Where the factorization keeps the arrays its solves read (and its work arrays) inside the two
// workspaces IPOPT owns (IW: integers, A: reals). A[0, nz) holds IPOPT's values.
struct Workspace {
  long n, nz, factor, scratch, int_scratch;
  explicit Workspace(const SupernodalLdl& l, long nz_in)
      : n(l.n()),
        nz(nz_in),
        factor(l.factor_size()),
        scratch(l.scratch_size()),
        int_scratch(l.int_scratch_size()) {}
  // integers
  static constexpr long kHeader = 1;
  long ints() const { return kHeader + int_scratch; }
  // reals
  long panels() const { return nz; }
  long diagonal() const { return panels() + factor; }
  long work() const { return diagonal() + n; }
  long reals() const { return work() + scratch; }
};

// Membership of each row in the constrained ordering: 0 slacks, 1 free variables and inequality
// rows, 2 equality rows, 3 the rows IPOPT adds after the slacks for L-BFGS's low-rank update
// (limited_memory_aug_solver=extended: dense, so last). Empty when n is smaller than the NLP's
// augmented system, or when a slack is not tied to its inequality row alone (a layout this code
// does not know).
std::vector<int> OrderingSets(int n, const std::vector<int>& col_ptr,
                              const std::vector<int>& row_idx) {
  if (t_scope == nullptr) return {};
  const long primal = t_scope->blocks().free_variables, mc = t_scope->blocks().equalities,
             md = t_scope->blocks().inequalities;
  const long extra = n - (primal + 2 * md + mc);
  if (extra < 0) return {};
  std::vector<int> sets(n, 1);
  for (long t = 0; t < md; ++t) {
    const long slack = primal + t, row = primal + md + extra + mc + t;
    sets[slack] = 0;
    for (int q = col_ptr[slack]; q < col_ptr[slack + 1]; ++q) {
      if (row_idx[q] != slack && row_idx[q] != row) return {};
    }
  }
  std::fill(sets.begin() + primal + md, sets.begin() + primal + md + extra, 3);
  std::fill(sets.begin() + primal + md + extra, sets.begin() + primal + md + extra + mc, 2);
  return sets;
}

// The elimination order (ikeep[k]: the row eliminated k-th). LDL does not pivot, so the order
// must give every row a nonzero pivot: slacks first (positive), which gives each inequality row
// a negative one; each equality row right after a variable it couples to (its partner, from a
// greedy matching: the variable's positive pivot gives the row a negative one). Minimum degree
// (CAMD) orders the slacks, then the variables, inequality rows and (variable, equality row)
// pairs as single nodes, then the equality rows left without a partner. Ordering every equality
// row after every variable instead fills the factor of a transcription whose rows are mostly
// equalities (each node linked to the next): 0.9 s a factorization for 15 000 rows.
bool ConstrainedOrder(int n, const std::vector<int>& col_ptr, const std::vector<int>& row_idx,
                      const std::vector<int>& sets, int* ikeep) {
  const long primal = t_scope->blocks().free_variables;
  constexpr int kNone = -1;
  std::vector<int> equalities_of(primal, 0);  // equality rows touching each variable
  std::vector<int> rows, candidates(n, 0);    // the equality rows, and how many variables each
  for (int r = 0; r < n; ++r) {
    if (sets[r] != 2) continue;
    rows.push_back(r);
    for (int q = col_ptr[r]; q < col_ptr[r + 1]; ++q) {
      if (row_idx[q] < primal) ++equalities_of[row_idx[q]], ++candidates[r];
    }
  }
  // Rows with the fewest variables choose first; each takes its free variable that touches the
  // fewest equality rows (ties: the lowest index), so that the matching is deterministic.
  std::stable_sort(rows.begin(), rows.end(),
                   [&](int a, int b) { return candidates[a] < candidates[b]; });
  std::vector<int> partner(n, kNone);
  for (int r : rows) {
    int best = kNone;
    for (int q = col_ptr[r]; q < col_ptr[r + 1]; ++q) {
      const int v = row_idx[q];
      if (v >= primal || partner[v] != kNone) continue;
      if (best == kNone || equalities_of[v] < equalities_of[best] ||
          (equalities_of[v] == equalities_of[best] && v < best))
        best = v;
    }
    if (best != kNone) partner[best] = r, partner[r] = best;
  }
  // The quotient graph: a matched row joins its variable's node.
  std::vector<int> node(n), first(n, kNone);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    if (sets[i] == 2 && partner[i] != kNone) continue;
    node[i] = count;
    first[count++] = i;
    if (i < primal && partner[i] != kNone) node[partner[i]] = node[i];
  }
  // Its adjacency in compressed columns, each column sorted and without repeats.
  std::vector<int> from, to;  // the graph's edges, before grouping
  for (int i = 0; i < n; ++i) {
    for (int q = col_ptr[i]; q < col_ptr[i + 1]; ++q) {
      if (node[row_idx[q]] != node[i]) from.push_back(node[i]), to.push_back(node[row_idx[q]]);
    }
  }
  const Buckets by_node = BucketBy(from, count);
  std::vector<int> ptr = by_node.start, idx(to.size()), node_sets(count);
  for (std::size_t p = 0; p < idx.size(); ++p) idx[p] = to[by_node.order[p]];
  int kept = 0;
  for (int c = 0; c < count; ++c) {
    const auto begin = idx.begin() + ptr[c], end = idx.begin() + ptr[c + 1];
    std::sort(begin, end);
    const auto last = std::unique(begin, end);
    ptr[c] = kept;
    kept = static_cast<int>(std::copy(begin, last, idx.begin() + kept) - idx.begin());
    node_sets[c] = sets[first[c]];
  }
  ptr[count] = kept;
  idx.resize(kept);
  if (idx.empty()) idx.push_back(0);  // CAMD reads Ai even when there are no entries
  double control[CAMD_CONTROL], camd_info[CAMD_INFO];
  camd_defaults(control);
  control[CAMD_DENSE] = -1;  // a "dense" node would be moved past the unmatched equality rows
  std::vector<int> order(count);
  const int status =
      camd_order(count, ptr.data(), idx.data(), order.data(), control, camd_info, node_sets.data());
  if (status != CAMD_OK && status != CAMD_OK_BUT_JUMBLED) return false;
  int k = 0;
  for (int c : order) {
    const int i = first[c];
    ikeep[k++] = i;
    if (i < primal && partner[i] != kNone) ikeep[k++] = partner[i];
  }
  return k == n;
}

// Both triangles of the symmetric pattern given by its (1-based) triplets, in compressed columns.
// Duplicates stay.
struct Columns {
  std::vector<int> col_ptr, row_idx;
};

Columns FullColumns(int n, int nz, const ipfint* irn, const ipfint* icn) {
  Columns c;
  c.col_ptr.assign(n + 1, 0);
  for (int k = 0; k < nz; ++k) {
    ++c.col_ptr[icn[k]];
    if (irn[k] != icn[k]) ++c.col_ptr[irn[k]];
  }
  for (int j = 0; j < n; ++j) c.col_ptr[j + 1] += c.col_ptr[j];
  std::vector<int> cursor(c.col_ptr.begin(), c.col_ptr.end() - 1);
  c.row_idx.resize(c.col_ptr[n]);
  for (int k = 0; k < nz; ++k) {
    const int i = irn[k] - 1, j = icn[k] - 1;
    c.row_idx[cursor[j]++] = i;
    if (i != j) c.row_idx[cursor[i]++] = j;
  }
  return c;
}

bool IndicesValid(int n, int nz, const ipfint* irn, const ipfint* icn) {
  for (int k = 0; k < nz; ++k) {
    if (irn[k] < 1 || irn[k] > n || icn[k] < 1 || icn[k] > n) return false;
  }
  return true;
}

}  // namespace

// What a factorization needs of the pattern alone, the same for every system of one solve
// (IPOPT's pattern and the analysis' ordering do not change): the supernodal structure of L and
// where each of IPOPT's triplets goes in it. Formed by the analysis; a factorization forms it
// again only when IPOPT hands it another pattern or ordering.
struct LdlAnalysis {
  KktBlocks blocks;                 // the NLP's blocks, which the ordering depends on too
  std::vector<int> irn, icn, perm;  // the pattern and ordering it is for
  SupernodalLdl factor;
  std::vector<long> slot;  // triplet k adds into the panels at slot[k]

  // `full`: FullColumns of the triplets.
  LdlAnalysis(const KktBlocks& blocks_in, int n, int nz, const ipfint* irn_in, const ipfint* icn_in,
              const int* perm_in, const Columns& full)
      : blocks(blocks_in),
        irn(irn_in, irn_in + nz),
        icn(icn_in, icn_in + nz),
        perm(perm_in, perm_in + n),
        factor(n, full.col_ptr.data(), full.row_idx.data(), perm.data()),
        slot(nz) {
    for (int k = 0; k < nz; ++k) slot[k] = factor.Slot(irn[k] - 1, icn[k] - 1);
  }
  // Whether it is the analysis of this pattern (and, given, this ordering).
  bool For(const KktBlocks& blocks_in, int n, int nz, const ipfint* irn_in, const ipfint* icn_in,
           const int* perm_in = nullptr) const {
    return blocks.free_variables == blocks_in.free_variables &&
           blocks.equalities == blocks_in.equalities &&
           blocks.inequalities == blocks_in.inequalities && static_cast<int>(perm.size()) == n &&
           static_cast<int>(irn.size()) == nz && std::equal(irn.begin(), irn.end(), irn_in) &&
           std::equal(icn.begin(), icn.end(), icn_in) &&
           (perm_in == nullptr || std::equal(perm.begin(), perm.end(), perm_in));
  }
};

namespace {

void Ma27id(ipfint* icntl, double* cntl) {
  std::fill_n(icntl, 30, 0);
  std::fill_n(cntl, 5, 0.0);
}

// Analysis: the constrained ordering (kept in IKEEP, which IPOPT keeps until the next analysis),
// the symbolic factorization (kept in the solve's scope) and the sizes the factorization will
// need; the scope's analysis when it is one of this pattern (an earlier solve's).
void Ma27ad(ipfint* N, ipfint* NZ, const ipfint* irn, const ipfint* icn, ipfint*, ipfint*,
            ipfint* ikeep, ipfint*, ipfint* nsteps, ipfint* iflag, ipfint*, double*, ipfint* info,
            double* ops) {
  std::fill_n(info, 20, 0);
  *nsteps = 1;
  *ops = 0;
  const int n = *N, nz = *NZ;
  auto fail = [&](int code) { *iflag = info[0] = code; };
  if (n < 1) return fail(kBadOrder);
  if (nz < 0 || !IndicesValid(n, nz, irn, icn)) return fail(kBadEntries);
  if (t_scope == nullptr) return fail(kBadOrder);
  const LdlAnalysis* analysis = t_scope->Find(n, nz, irn, icn);
  if (analysis != nullptr) {
    std::copy(analysis->perm.begin(), analysis->perm.end(), ikeep);
  } else {
    Columns full = FullColumns(n, nz, irn, icn);
    const std::vector<int> sets = OrderingSets(n, full.col_ptr, full.row_idx);
    if (sets.empty()) return fail(kBadOrder);
    if (!ConstrainedOrder(n, full.col_ptr, full.row_idx, sets, ikeep)) return fail(kBadOrder);
    analysis = &t_scope->Keep(
        std::make_shared<LdlAnalysis>(t_scope->blocks(), n, nz, irn, icn, ikeep, full));
  }
  const Workspace w(analysis->factor, nz);
  if (w.ints() > INT_MAX || w.reals() > INT_MAX) return fail(kBadEntries);
  info[4] = static_cast<int>(w.reals());
  info[5] = static_cast<int>(w.ints());
  *iflag = 0;
}

// The first pivot of P A P' = L D L' that cannot be trusted: not finite, or within a few
// roundings of the terms it is the sum of. `magnitude` holds |a_kk| of P A P' and becomes the
// size of the terms each pivot is the sum of: d_k = a_kk - sum_j L_kj^2 d_j. The columns of L
// before `rank` are complete.
struct UnsoundPivot {
  int index;  // 0-based
  bool finite;
};
std::optional<UnsoundPivot> Unsound(const SupernodalLdl& factor, const double* panels, int rank,
                                    const double* d, double* magnitude) {
  const int n = factor.n();
  factor.ForEachBelowDiagonal(panels, rank, [&](int row, int column, double l) {
    magnitude[row] += l * l * std::abs(d[column]);
  });
  for (int k = 0; k < std::min(rank + 1, n); ++k) {
    const double pivot = k < rank ? d[k] : 0.0;
    if (!std::isfinite(pivot) || !std::isfinite(magnitude[k])) return UnsoundPivot{k, false};
    if (std::abs(pivot) < kCancellation * magnitude[k]) return UnsoundPivot{k, true};
  }
  return std::nullopt;
}

// Numerical factorization: P A P' = L D L' with the analysis' ordering; INFO(15) the number of
// negative pivots; INFO(1) = 3 (singular) at a zero pivot or one that cancels to rounding noise,
// as MA27's pivoting would find a rank-deficient system, so that IPOPT regularizes it (delta_c on
// the constraint rows, delta_w on the variables) and factors again; kHandOver when a pivot is not
// finite or IPOPT asked for more accuracy (see the header).
void Ma27bd(ipfint* N, ipfint* NZ, const ipfint* irn, const ipfint* icn, double* a, ipfint* la,
            ipfint* iw, ipfint* liw, ipfint* ikeep, ipfint*, ipfint* maxfrt, ipfint*, ipfint*,
            double* cntl, ipfint* info) {
  std::fill_n(info, 20, 0);
  const int n = *N, nz = *NZ;
  if (t_scope == nullptr) {
    info[0] = kBadOrder;
    return;
  }
  if (t_scope->AsksForMoreAccuracy(cntl[0]))
    t_scope->Refuse("IPOPT's iterative refinement did not bring the residual down");
  if (t_scope->trouble()) {
    info[0] = kHandOver;
    return;
  }
  LdlAnalysis* found = t_scope->Find(n, nz, irn, icn, ikeep);
  LdlAnalysis& analysis =
      found != nullptr
          ? *found
          : t_scope->Keep(std::make_shared<LdlAnalysis>(t_scope->blocks(), n, nz, irn, icn, ikeep,
                                                        FullColumns(n, nz, irn, icn)));
  const SupernodalLdl& factor = analysis.factor;
  const Workspace w(factor, nz);
  // Whether the workspaces hold it; else MA27's request for more (IPOPT grows them and calls
  // again).
  if (*liw < w.ints()) info[0] = kIntsTooSmall, info[1] = static_cast<int>(w.ints());
  if (*la < w.reals()) info[0] = kRealsTooSmall, info[1] = static_cast<int>(w.reals());
  if (info[0] != 0) return;
  iw[0] = nz;
  double* panels = a + w.panels();
  std::fill_n(panels, w.factor, 0.0);
  for (int k = 0; k < nz; ++k) panels[analysis.slot[k]] += a[k];
  double* d = a + w.diagonal();
  const int rank = factor.Factor(panels, d, a + w.work(), iw + Workspace::kHeader);
  double* magnitude = a + w.work();  // the factorization's work array, free again
  std::fill_n(magnitude, n, 0.0);
  for (int k = 0; k < nz; ++k) {
    if (irn[k] == icn[k]) magnitude[factor.inverse()[irn[k] - 1]] += a[k];
  }
  for (int k = 0; k < n; ++k) magnitude[k] = std::abs(magnitude[k]);
  int trusted = rank;
  if (std::optional<UnsoundPivot> unsound = Unsound(factor, panels, rank, d, magnitude)) {
    if (!unsound->finite) {
      t_scope->Refuse("pivot " + std::to_string(unsound->index + 1) + " of " + std::to_string(n) +
                      " is not finite");
      info[0] = kHandOver;
      return;
    }
    trusted = unsound->index;
  }
  int negative = 0;
  for (int k = 0; k < trusted; ++k) negative += d[k] < 0;
  info[14] = negative;
  info[8] = static_cast<int>(std::min<long>(w.factor, INT_MAX));
  info[9] = static_cast<int>(w.ints());
  if (trusted < n) info[0] = kSingular, info[1] = trusted;
  *maxfrt = n;  // IPOPT hands the solve a work array of this length
}

// Solve with the factors in place of the right-hand side. The factors are those of the last
// factorization, whose analysis the solve's scope holds.
void Ma27cd(ipfint* N, double* a, ipfint*, ipfint* iw, ipfint*, double* work, ipfint*, double* rhs,
            ipfint*, ipfint*, ipfint*, double*) {
  const int n = *N;
  const LdlAnalysis* analysis = t_scope != nullptr ? t_scope->analysis().get() : nullptr;
  if (analysis == nullptr || analysis->factor.n() != n) return;  // no factorization to use
  const Workspace w(analysis->factor, iw[0]);
  const std::vector<int>& perm = analysis->perm;
  for (int k = 0; k < n; ++k) work[k] = rhs[perm[k]];
  analysis->factor.Solve(a + w.panels(), a + w.diagonal(), work, a + w.work());
  for (int k = 0; k < n; ++k) rhs[perm[k]] = work[k];
}

}  // namespace

namespace {
std::mutex g_hook_mutex;
int g_hooks = 0;  // LdlAsMa27 objects alive
}  // namespace

LdlAsMa27::LdlAsMa27() {
  const std::lock_guard lock(g_hook_mutex);
  if (g_hooks++ == 0) LSL_setMA27(&Ma27ad, &Ma27bd, &Ma27cd, &Ma27id);
}

LdlAsMa27::~LdlAsMa27() {
  const std::lock_guard lock(g_hook_mutex);
  if (--g_hooks == 0) LSL_setMA27(nullptr, nullptr, nullptr, nullptr);
}

LdlSolveScope::LdlSolveScope(const KktBlocks& blocks) : blocks_(blocks), previous_(t_scope) {
  t_scope = this;
}

LdlSolveScope::~LdlSolveScope() { t_scope = previous_; }

LdlAnalysis& LdlSolveScope::Keep(std::shared_ptr<LdlAnalysis> analysis) {
  analysis_ = std::move(analysis);
  return *analysis_;
}

LdlAnalysis* LdlSolveScope::Find(int n, int nz, const int* irn, const int* icn, const int* perm) {
  if (analysis_ && analysis_->For(blocks_, n, nz, irn, icn, perm)) return analysis_.get();
  for (const std::shared_ptr<LdlAnalysis>& earlier : earlier_) {
    if (earlier && earlier->For(blocks_, n, nz, irn, icn, perm)) return &Keep(earlier);
  }
  return nullptr;
}

std::vector<std::shared_ptr<LdlAnalysis>> LdlSolveScope::Recent(std::size_t count) const {
  std::vector<std::shared_ptr<LdlAnalysis>> recent;
  if (analysis_) recent.push_back(analysis_);
  for (const std::shared_ptr<LdlAnalysis>& earlier : earlier_) {
    if (recent.size() >= count) break;
    if (earlier && earlier != analysis_) recent.push_back(earlier);
  }
  return recent;
}

void LdlSolveScope::Refuse(std::string reason) {
  if (!trouble_) trouble_ = std::move(reason);
}

bool LdlSolveScope::AsksForMoreAccuracy(double tolerance) {
  if (first_tolerance_ < 0) first_tolerance_ = tolerance;
  return tolerance > first_tolerance_;
}

}  // namespace mcdpr::detail
