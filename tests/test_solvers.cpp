// SPDX-License-Identifier: BSD-3-Clause
// The IPOPT adapter's own parts: the LDL' factorization behind IPOPT's MA27 interface
// (src/solvers/ldl_kkt_solver.h, supernodal_ldl.h) and the silenced getrusage timers
// (src/solvers/ipopt_timers.h).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <Eigen/Dense>
#include <IpUtils.hpp>
#include <algorithm>
#include <any>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <optional>
#include <random>
#include <thread>
#include <vector>

#include "ipopt_memory.h"
#include "ipopt_timers.h"
#include "ldl_kkt_solver.h"
#include "mcdpr/nlp/element_component.h"
#include "mcdpr/solvers/ipopt_solver.h"
#include "supernodal_ldl.h"

// IPOPT's HSL loader forwards these to the functions an LdlAsMa27 registers.
extern "C" {
void ma27id_(int* icntl, double* cntl);
void ma27ad_(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw, int* ikeep,
             int* iw1, int* nsteps, int* iflag, int* icntl, double* cntl, int* info, double* ops);
void ma27bd_(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw,
             int* ikeep, int* nsteps, int* maxfrt, int* iw1, int* icntl, double* cntl, int* info);
void ma27cd_(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt, double* rhs,
             int* iw1, int* nsteps, int* icntl, double* cntl);
}

namespace mcdpr {
namespace {

using detail::KktBlocks;

// An augmented system in IPOPT's block order [x | s | y_c | y_d]: an indefinite Hessian block
// W + Sigma_x, slack diagonals Sigma_s, random Jacobians of the equality and inequality rows,
// -1 between each slack and its row, and -delta_c on the diagonal of every row.
struct Kkt {
  KktBlocks blocks;
  Eigen::MatrixXd dense;
  std::vector<int> irn, icn;  // 1-based triplets, lower triangle, with one split duplicate
  std::vector<double> values;
};

Kkt MakeKkt(const KktBlocks& b, double delta_c, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const int nx = b.free_variables, md = b.inequalities, mc = b.equalities;
  const int n = nx + 2 * md + mc, s0 = nx, c0 = nx + md, d0 = nx + md + mc;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < nx; ++i) {
    const double d = u(rng);
    k(i, i) = (d < 0 ? -1 : 1) * (0.5 + std::abs(d));  // either sign: W is indefinite
    if (i + 1 < nx) k(i + 1, i) = k(i, i + 1) = u(rng);
  }
  for (int t = 0; t < md; ++t) {
    k(s0 + t, s0 + t) = 0.1 + std::abs(u(rng));
    k(d0 + t, s0 + t) = k(s0 + t, d0 + t) = -1;
  }
  for (int r = 0; r < mc + md; ++r) {
    const int row = r < mc ? c0 + r : d0 + r - mc;
    for (int i = 0; i < nx; ++i) {
      if ((i + r) % 3 == 0) k(row, i) = k(i, row) = u(rng);
    }
    k(row, row) = -delta_c;
  }
  Kkt kkt{b, k, {}, {}, {}};
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      if (k(i, j) == 0 && i != j) continue;
      const bool split = i == 1 && j == 0;  // IPOPT may pass an entry in two parts
      kkt.irn.push_back(i + 1), kkt.icn.push_back(j + 1);
      kkt.values.push_back(split ? 0.25 * k(i, j) : k(i, j));
      if (split) {
        kkt.irn.push_back(j + 1), kkt.icn.push_back(i + 1);
        kkt.values.push_back(0.75 * k(i, j));
      }
    }
  }
  return kkt;
}

// The triplets of `kkt.dense` again, after a test changed it.
void RebuildTriplets(Kkt& kkt) {
  kkt.irn.clear(), kkt.icn.clear(), kkt.values.clear();
  for (int j = 0; j < kkt.dense.cols(); ++j) {
    for (int i = j; i < kkt.dense.rows(); ++i) {
      if (kkt.dense(i, j) == 0 && i != j) continue;
      kkt.irn.push_back(i + 1), kkt.icn.push_back(j + 1), kkt.values.push_back(kkt.dense(i, j));
    }
  }
}

// The MA27 calling sequence of IPOPT's Ma27TSolverInterface, with its workspace handling.
struct Ma27Run {
  int iflag = 0, negative = -1, rank = -1;
  std::vector<double> solution;
  std::optional<std::string> trouble;  // the scope's, after the factorization
};

enum class Scope { kOwn, kNone };

// MA27's analysis of `kkt`: its ordering (IKEEP) and INFO.
struct Ma27Analysis {
  std::vector<int> ikeep;
  std::array<int, 20> info{};
};

Ma27Analysis Analyse(const Kkt& kkt) {
  int n = static_cast<int>(kkt.dense.rows()), nz = static_cast<int>(kkt.values.size());
  std::array<int, 30> icntl{};
  std::array<double, 5> cntl{};
  ma27id_(icntl.data(), cntl.data());
  int liw = 2 * (2 * nz + 3 * n + 1), nsteps = 0, iflag = 0;
  std::vector<int> iw(liw), iw1(2 * n);
  Ma27Analysis analysis;
  analysis.ikeep.resize(3 * n);
  double ops = 0;
  ma27ad_(&n, &nz, kkt.irn.data(), kkt.icn.data(), iw.data(), &liw, analysis.ikeep.data(),
          iw1.data(), &nsteps, &iflag, icntl.data(), cntl.data(), analysis.info.data(), &ops);
  return analysis;
}

// Factors `kkt` with the analysis' ordering and solves for `rhs`, growing the workspaces as IPOPT
// does, in the current scope (`scope` to read its trouble from).
Ma27Run FactorAndSolve(const Kkt& kkt, const Ma27Analysis& analysis, const Eigen::VectorXd& rhs,
                       detail::LdlSolveScope* scope, double pivot_tolerance) {
  int n = static_cast<int>(kkt.dense.rows()), nz = static_cast<int>(kkt.values.size());
  std::array<int, 30> icntl{};
  std::array<double, 5> cntl{};
  ma27id_(icntl.data(), cntl.data());
  cntl[0] = pivot_tolerance;
  std::vector<int> ikeep = analysis.ikeep, iw1(2 * n);
  std::array<int, 20> info{};
  int nsteps = 1, maxfrt = 0;
  int liw = analysis.info[5];
  int la =
      std::max(nz, analysis.info[4]) / 2;  // too small on purpose: the factorization asks for more
  Ma27Run run;
  for (int attempt = 0; attempt < 4; ++attempt) {
    std::vector<int> iw(liw, 0);
    std::vector<double> a(la);
    std::copy(kkt.values.begin(), kkt.values.end(), a.begin());
    ma27bd_(&n, &nz, kkt.irn.data(), kkt.icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(),
            &nsteps, &maxfrt, iw1.data(), icntl.data(), cntl.data(), info.data());
    if (info[0] == -3 || info[0] == -4) {
      EXPECT_GT(info[1], info[0] == -3 ? liw : la);
      (info[0] == -3 ? liw : la) = info[1];
      continue;
    }
    run.iflag = info[0], run.negative = info[14], run.rank = info[1];
    if (scope != nullptr) run.trouble = scope->trouble();
    if (info[0] != 0) return run;
    std::vector<double> w(maxfrt);
    run.solution.assign(rhs.data(), rhs.data() + n);
    ma27cd_(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, run.solution.data(), iw1.data(),
            &nsteps, icntl.data(), cntl.data());
    return run;
  }
  ADD_FAILURE() << "the workspace never became large enough";
  return run;
}

// Analyses and factors in its own solve scope, in none (the entry points installed alone), or in
// `outer`, with IPOPT's pivot tolerance `pivot_tolerance`.
Ma27Run Factor(const Kkt& kkt, const Eigen::VectorXd& rhs, Scope mode = Scope::kOwn,
               detail::LdlSolveScope* outer = nullptr, double pivot_tolerance = 1e-8) {
  const detail::LdlAsMa27 hook;
  std::optional<detail::LdlSolveScope> own;
  if (mode == Scope::kOwn && outer == nullptr) own.emplace(kkt.blocks);
  detail::LdlSolveScope* scope = outer != nullptr ? outer : own ? &*own : nullptr;
  const Ma27Analysis analysis = Analyse(kkt);
  Ma27Run run;
  run.iflag = analysis.info[0];
  if (analysis.info[0] != 0) return run;
  return FactorAndSolve(kkt, analysis, rhs, scope, pivot_tolerance);
}

double Residual(const Kkt& kkt, const Ma27Run& run, const Eigen::VectorXd& rhs) {
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(
      run.solution.data(), static_cast<Eigen::Index>(run.solution.size()));
  return (kkt.dense * x - rhs).norm() / (1 + x.norm());
}

int NegativeEigenvalues(const Eigen::MatrixXd& m) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues();
  return static_cast<int>((ev.array() < 0).count());
}

// The supernodal factorization alone, on matrices with a dense part large enough for supernodes
// wider than a panel block and for updates done as matrix products: L D L' = P A P' for random
// orderings.
struct Factored {
  detail::SupernodalLdl structure;
  std::vector<double> panels, d;
  int rank;
};

Factored FactorDense(const Eigen::MatrixXd& a, const std::vector<int>& perm) {
  const int n = static_cast<int>(a.rows());
  std::vector<int> col_ptr{0}, row_idx;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (a(i, j) != 0 || i == j) row_idx.push_back(i);
    }
    col_ptr.push_back(static_cast<int>(row_idx.size()));
  }
  detail::SupernodalLdl structure(n, col_ptr.data(), row_idx.data(), perm.data());
  std::vector<double> panels(structure.factor_size(), 0.0), d(n);
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      if (a(i, j) == 0 && i != j) continue;
      // An entry in two parts, as IPOPT may pass it.
      panels[structure.Slot(i, j)] += 0.25 * a(i, j);
      panels[structure.Slot(j, i)] += 0.75 * a(i, j);
    }
  }
  std::vector<double> scratch(structure.scratch_size());
  std::vector<int> int_scratch(structure.int_scratch_size());
  const int rank = structure.Factor(panels.data(), d.data(), scratch.data(), int_scratch.data());
  return {std::move(structure), std::move(panels), std::move(d), rank};
}

Eigen::MatrixXd UnitLower(const Factored& f, int columns) {
  Eigen::MatrixXd l = Eigen::MatrixXd::Identity(f.structure.n(), f.structure.n());
  f.structure.ForEachBelowDiagonal(f.panels.data(), columns,
                                   [&](int row, int column, double v) { l(row, column) = v; });
  return l;
}

TEST(SupernodalLdl, FactorsAndSolvesWithWideSupernodesInAnyOrder) {
  constexpr int n = 160, dense = 90;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < n; ++j) {
      for (int i = j + 1; i < n; ++i) {
        if ((i >= n - dense && j >= n - dense) || u(rng) > 0.94) a(i, j) = a(j, i) = u(rng);
      }
    }
    // Diagonally dominant rows of either sign: every order has nonzero pivots.
    for (int i = 0; i < n; ++i) a(i, i) = (u(rng) < 0 ? -1 : 1) * (1 + a.row(i).cwiseAbs().sum());
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    if (seed > 1) std::shuffle(perm.begin(), perm.end(), rng);
    const Factored f = FactorDense(a, perm);
    ASSERT_EQ(f.rank, n);
    int widest = 0;
    for (int s = 0; s < f.structure.supernodes(); ++s)
      widest = std::max(widest, f.structure.columns(s));
    EXPECT_GT(widest, 32) << "seed " << seed;  // wider than a panel block
    Eigen::MatrixXd pap(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) pap(i, j) = a(perm[i], perm[j]);
    }
    const Eigen::MatrixXd l = UnitLower(f, n);
    const Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(f.d.data(), n);
    EXPECT_LT((l * d.asDiagonal() * l.transpose() - pap).norm(), 1e-12 * pap.norm());
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 2), x(n), permuted(n);
    for (int k = 0; k < n; ++k) permuted[k] = b[perm[k]];
    std::vector<double> work(n);
    f.structure.Solve(f.panels.data(), f.d.data(), permuted.data(), work.data());
    for (int k = 0; k < n; ++k) x[perm[k]] = permuted[k];
    EXPECT_LT((a * x - b).norm(), 1e-12 * (1 + x.norm()));
  }
}

// A = L0 D0 L0' in small integers, so that elimination is exact: the factorization stops at the
// zero pivot D0[k] inside a wide supernode, with the columns before it those of L0.
TEST(SupernodalLdl, StopsAtAZeroPivotWithTheColumnsBeforeItComplete) {
  constexpr int n = 80, k = 40;
  std::mt19937 rng(7);
  Eigen::MatrixXd l0 = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd d0(n);
  for (int j = 0; j < n; ++j) {
    d0[j] = j == k ? 0.0 : (rng() % 2 ? 1.0 : -1.0);
    for (int i = j + 1; i < n; ++i) l0(i, j) = static_cast<double>(static_cast<int>(rng() % 3) - 1);
  }
  const Eigen::MatrixXd a = l0 * d0.asDiagonal() * l0.transpose();
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  const Factored f = FactorDense(a, perm);
  EXPECT_EQ(f.rank, k);
  EXPECT_EQ(UnitLower(f, k).leftCols(k), l0.leftCols(k));
  for (int j = 0; j < k; ++j) EXPECT_EQ(f.d[j], d0[j]);
}

TEST(LdlKkt, SolvesIpoptsAugmentedSystemsAndCountsTheirNegativeEigenvalues) {
  for (const KktBlocks& b : {KktBlocks{12, 3, 5}, KktBlocks{30, 0, 9}, KktBlocks{8, 4, 0}}) {
    for (double delta_c : {0.0, 1e-8}) {
      for (unsigned seed = 1; seed <= 5; ++seed) {
        const Kkt kkt = MakeKkt(b, delta_c, seed);
        const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(kkt.dense.rows(), -1, 2);
        const Ma27Run run = Factor(kkt, rhs);
        ASSERT_EQ(run.iflag, 0);
        EXPECT_EQ(run.negative, NegativeEigenvalues(kkt.dense));
        const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(
            run.solution.data(), static_cast<Eigen::Index>(run.solution.size()));
        EXPECT_LT((kkt.dense * x - rhs).norm(), 1e-9 * (1 + x.norm()));
      }
    }
  }
}

// A solve's factorizations share the analysis of its pattern; one of another pattern (or
// ordering) must not use it.
TEST(LdlKkt, AScopeKeepsItsAnalysisForItsPatternAlone) {
  const KktBlocks b{12, 3, 5};
  const Kkt first = MakeKkt(b, 0.0, 1), same_pattern = MakeKkt(b, 0.0, 2);
  const Kkt other = [&] {
    Kkt k = MakeKkt(b, 0.0, 3);
    k.dense(12 + 3 + 5, 0) = k.dense(0, 12 + 3 + 5) = 0.5;  // an entry `first` lacks
    k.dense(12 + 3 + 6, 1) = k.dense(1, 12 + 3 + 6) = 0;
    RebuildTriplets(k);
    return k;
  }();
  ASSERT_NE(other.irn, first.irn);
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(first.dense.rows(), -1, 2);
  const detail::LdlAsMa27 hook;
  detail::LdlSolveScope scope(b);
  const Ma27Analysis of_first = Analyse(first);
  ASSERT_EQ(of_first.info[0], 0);
  for (const Kkt* kkt : {&first, &same_pattern}) {
    const Ma27Run run = FactorAndSolve(*kkt, of_first, rhs, &scope, 1e-8);
    ASSERT_EQ(run.iflag, 0);
    EXPECT_EQ(run.negative, NegativeEigenvalues(kkt->dense));
    EXPECT_LT(Residual(*kkt, run, rhs), 1e-9);
  }
  // The scope now holds the analysis of `other`; `first` is factored again with its own.
  const Ma27Analysis of_other = Analyse(other);
  ASSERT_EQ(of_other.info[0], 0);
  for (const auto& [kkt, analysis] :
       {std::pair{&other, &of_other}, std::pair{&first, &of_first}, std::pair{&other, &of_other}}) {
    const Ma27Run run = FactorAndSolve(*kkt, *analysis, rhs, &scope, 1e-8);
    ASSERT_EQ(run.iflag, 0);
    EXPECT_EQ(run.negative, NegativeEigenvalues(kkt->dense));
    EXPECT_LT(Residual(*kkt, run, rhs), 1e-9);
  }
}

TEST(LdlKkt, ReportsTheRankOfASingularSystem) {
  // An equality row with a zero gradient (and delta_c = 0): a zero pivot, whatever the order.
  Kkt kkt = MakeKkt({6, 2, 0}, 0.0, 3);
  const int c0 = 6;
  kkt.dense.row(c0).setZero();
  kkt.dense.col(c0).setZero();
  RebuildTriplets(kkt);
  const Ma27Run run = Factor(kkt, Eigen::VectorXd::Ones(kkt.dense.rows()));
  EXPECT_EQ(run.iflag, 3);
  EXPECT_LT(run.rank, kkt.dense.rows());
  EXPECT_FALSE(run.trouble);  // nothing cancelled: IPOPT regularizes, no hand-over
}

// A system whose second equality row is the first plus `difference` times a random row.
Kkt TwinRows(double difference) {
  Kkt kkt = MakeKkt({8, 3, 2}, 0.0, 4);
  const int nx = 8, c0 = 8 + 2;  // [x | s | y_c | y_d]
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < nx; ++i) {
    const double v = kkt.dense(c0, i) + difference * u(rng);
    kkt.dense(c0 + 1, i) = kkt.dense(i, c0 + 1) = v;
  }
  RebuildTriplets(kkt);
  return kkt;
}

TEST(LdlKkt, RefusesAMatrixWithoutTheBlocksOfTheNlp) {
  const Kkt kkt = MakeKkt({6, 2, 2}, 0.0, 1);
  EXPECT_EQ(Factor(kkt, Eigen::VectorXd::Ones(kkt.dense.rows()), Scope::kNone).iflag, -1);
  Kkt wrong = kkt;
  wrong.blocks.free_variables += 1;  // not the size of the system
  EXPECT_EQ(Factor(wrong, Eigen::VectorXd::Ones(kkt.dense.rows())).iflag, -1);
}

// Hock-Schittkowski 71: min x1 x4 (x1 + x2 + x3) + x3, x1 x2 x3 x4 >= 25,
// x1^2 + x2^2 + x3^2 + x4^2 = 40, 1 <= x <= 5 (an inequality and an equality row).
struct Hs71Objective {
  static constexpr int kVars = 4;
  int num_elements() const { return 1; }
  int rows_per_element() const { return 1; }
  void Variables(int, int* index) const {
    for (int i = 0; i < 4; ++i) index[i] = i;
  }
  void RowBounds(int, int, double*, double*) const {}
  template <class T>
  void Evaluate(int, const T* x, T* out) const {
    out[0] = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  }
  std::string Label(int, int) const { return "hs71 objective"; }
};

struct Hs71Constraints {
  static constexpr int kVars = 4;
  static constexpr int kMaxRows = 2;
  double product_bound = 25;
  int num_elements() const { return 1; }
  int rows_per_element() const { return 2; }
  void Variables(int, int* index) const {
    for (int i = 0; i < 4; ++i) index[i] = i;
  }
  void RowBounds(int, int r, double* lo, double* hi) const {
    if (r == 0) *lo = product_bound, *hi = nlp::kInfinity;
    if (r == 1) *lo = *hi = 40;
  }
  template <class T>
  void Evaluate(int, const T* x, T* out) const {
    out[0] = x[0] * x[1] * x[2] * x[3];
    out[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  }
  std::string Label(int, int r) const { return r == 0 ? "product" : "sphere"; }
};

nlp::Problem Hs71(double product_bound) {
  nlp::Problem p;
  p.AddVariables("x", 4);
  p.AddCost(std::make_unique<nlp::ElementComponent<Hs71Objective>>("objective", Hs71Objective{},
                                                                   nlp::Sum::kYes));
  p.AddConstraint(std::make_unique<nlp::ElementComponent<Hs71Constraints>>(
      "constraints", Hs71Constraints{product_bound}));
  for (int i = 0; i < 4; ++i) p.SetBounds(i, 1, 5);
  const std::vector<double> start = {1, 5, 5, 1};
  std::copy(start.begin(), start.end(), p.initial_point().begin());
  return p;
}

TEST(LdlKkt, IpoptReachesTheSameOptimumAsWithMumps) {
  const nlp::Problem p = Hs71(25);
  SolverOptions mumps;
  mumps.extra = {{"linear_solver", "mumps"}};
  const SolverResult with_ldl = SolveWithIpopt(p, {});
  const SolverResult with_mumps = SolveWithIpopt(p, mumps);
  ASSERT_EQ(with_ldl.status, SolverStatus::kSolved) << with_ldl.message;
  ASSERT_EQ(with_mumps.status, SolverStatus::kSolved) << with_mumps.message;
  EXPECT_NEAR(with_ldl.objective, 17.0140173, 1e-6);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(with_ldl.x[i], with_mumps.x[i], 1e-7);
}

// With limited_memory_aug_solver=extended IPOPT puts L-BFGS's low-rank update into the system
// as 2 x history extra rows between the slacks and the constraint rows; LDL orders them last.
TEST(LdlKkt, TakesIpoptsExtendedLimitedMemorySystem) {
  const nlp::Problem p = Hs71(25);
  SolverOptions extended;
  extended.hessian = Hessian::kLimitedMemory;
  extended.extra = {{"limited_memory_aug_solver", "extended"}};
  SolverOptions mumps = extended;
  mumps.extra.push_back({"linear_solver", "mumps"});
  const SolverResult with_ldl = SolveWithIpopt(p, extended);
  const SolverResult with_mumps = SolveWithIpopt(p, mumps);
  ASSERT_EQ(with_ldl.status, SolverStatus::kSolved) << with_ldl.message;
  EXPECT_EQ(with_ldl.linear_solver, "ldl");
  EXPECT_EQ(with_ldl.hand_over, "");
  ASSERT_EQ(with_mumps.status, SolverStatus::kSolved) << with_mumps.message;
  EXPECT_GT(with_ldl.iterations, 3);  // enough for the update to have rows
  EXPECT_NEAR(with_ldl.objective, 17.0140173, 1e-6);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(with_ldl.x[i], with_mumps.x[i], 1e-6);
}

// With LDL, an L-BFGS solve uses the extended system unless the user asks otherwise: the same
// iterates, bit for bit, as when it is asked for, and not those of IPOPT's own default.
TEST(LdlKkt, LimitedMemorySolvesUseTheExtendedSystemByDefault) {
  const nlp::Problem p = Hs71(25);
  // Every iterate's coordinates, in order.
  const auto iterates = [&p](std::vector<std::pair<std::string, std::string>> extra) {
    SolverOptions options;
    options.hessian = Hessian::kLimitedMemory;
    options.extra = std::move(extra);
    std::vector<double> seen;
    options.on_iteration = [&seen](const IterationInfo& it) {
      seen.insert(seen.end(), it.x.begin(), it.x.end());
      return true;
    };
    EXPECT_EQ(SolveWithIpopt(p, options).status, SolverStatus::kSolved);
    return seen;
  };
  const std::vector<double> by_default = iterates({});
  EXPECT_GT(by_default.size(), 4u * 4);
  EXPECT_EQ(by_default, iterates({{"limited_memory_aug_solver", "extended"}}));
  // The two systems round differently, so this test can tell them apart.
  EXPECT_NE(by_default, iterates({{"limited_memory_aug_solver", "sherman-morrison"}}));
}

TEST(LdlKkt, IpoptsRestorationPhaseFactorsToo) {
  // On the sphere x'x = 40 the product x1 x2 x3 x4 is at most 100 (every x = sqrt(10)), so
  // >= 700 is out of reach: IPOPT enters its restoration phase and declares the problem locally
  // infeasible, with either linear solver.
  const nlp::Problem p = Hs71(700);
  SolverOptions mumps;
  mumps.extra = {{"linear_solver", "mumps"}};
  EXPECT_EQ(SolveWithIpopt(p, {}).status, SolverStatus::kInfeasible);
  EXPECT_EQ(SolveWithIpopt(p, mumps).status, SolverStatus::kInfeasible);
}

TEST(LdlKkt, CallsARankDeficientOrNearlyRankDeficientSystemSingular) {
  // Two equal equality rows (delta_c = 0): singular, and whatever the order a pivot is the
  // cancellation of the terms of the first row; 1e-12 apart, nonsingular but as bad. Both are
  // singular as MA27 would find them, with the rank before the cancelled pivot, and no hand-over:
  // IPOPT regularizes and factors again.
  for (double difference : {0.0, 1e-12}) {
    const Kkt kkt = TwinRows(difference);
    const Ma27Run run = Factor(kkt, Eigen::VectorXd::Ones(kkt.dense.rows()));
    EXPECT_EQ(run.iflag, 3) << difference;
    EXPECT_LT(run.rank, kkt.dense.rows()) << difference;
    EXPECT_FALSE(run.trouble) << difference;
  }
  // With the rows regularized (delta_c = 1e-8, as IPOPT's jacobian_regularization_value at
  // mu = 1), the system is quasi-definite: it factors soundly and solves.
  for (double difference : {0.0, 1e-12}) {
    Kkt kkt = TwinRows(difference);
    const int c0 = 8 + 2, rows = kkt.dense.rows();
    for (int r = c0; r < rows; ++r) kkt.dense(r, r) -= 1e-8;
    RebuildTriplets(kkt);
    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(rows, -1, 2);
    const Ma27Run run = Factor(kkt, rhs);
    ASSERT_EQ(run.iflag, 0) << difference;
    EXPECT_EQ(run.negative, NegativeEigenvalues(kkt.dense)) << difference;
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(
        run.solution.data(), static_cast<Eigen::Index>(run.solution.size()));
    EXPECT_LT((kkt.dense * x - rhs).norm(), 1e-6 * (1 + x.norm())) << difference;
  }
  // 1e-3 apart: ill-conditioned but sound; LDL keeps it and solves it.
  const Kkt kkt = TwinRows(1e-3);
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(kkt.dense.rows(), -1, 2);
  const Ma27Run run = Factor(kkt, rhs);
  ASSERT_EQ(run.iflag, 0);
  EXPECT_FALSE(run.trouble);
  EXPECT_EQ(run.negative, NegativeEigenvalues(kkt.dense));
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(
      run.solution.data(), static_cast<Eigen::Index>(run.solution.size()));
  EXPECT_LT((kkt.dense * x - rhs).norm(), 1e-8 * (1 + x.norm()));
}

TEST(LdlKkt, HandsOverWhenIpoptAsksForAMoreAccurateFactorization) {
  const Kkt kkt = MakeKkt({12, 3, 5}, 1e-8, 2);
  const Eigen::VectorXd rhs = Eigen::VectorXd::Ones(kkt.dense.rows());
  detail::LdlSolveScope scope(kkt.blocks);
  EXPECT_EQ(Factor(kkt, rhs, Scope::kOwn, &scope, 1e-8).iflag, 0);
  EXPECT_EQ(Factor(kkt, rhs, Scope::kOwn, &scope, 1e-8).iflag, 0);
  // IPOPT raises MA27's pivot tolerance when iterative refinement fails.
  const Ma27Run raised = Factor(kkt, rhs, Scope::kOwn, &scope, 1e-6);
  EXPECT_EQ(raised.iflag, -7);
  ASSERT_TRUE(raised.trouble);
  EXPECT_NE(raised.trouble->find("iterative refinement"), std::string::npos) << *raised.trouble;
  // Once refused, the solve stays refused: IPOPT stops and the solver starts again with MUMPS.
  EXPECT_EQ(Factor(kkt, rhs, Scope::kOwn, &scope, 1e-8).iflag, -7);
}

// Equality rows a * x = b over free variables (no bounds), and the cost sum_i w_i x_i^2.
struct LinearRows {
  static constexpr int kVars = 3;
  static constexpr int kMaxRows = 8;
  std::vector<std::array<double, 3>> a;
  std::vector<double> b;
  int num_elements() const { return 1; }
  int rows_per_element() const { return static_cast<int>(a.size()); }
  void Variables(int, int* index) const {
    for (int i = 0; i < 3; ++i) index[i] = i;
  }
  void RowBounds(int, int r, double* lo, double* hi) const { *lo = *hi = b[r]; }
  template <class T>
  void Evaluate(int, const T* x, T* out) const {
    for (std::size_t r = 0; r < a.size(); ++r)
      out[r] = a[r][0] * x[0] + a[r][1] * x[1] + a[r][2] * x[2];
  }
  std::string Label(int, int r) const { return "row " + std::to_string(r); }
};

struct WeightedSquares {
  static constexpr int kVars = 3;
  std::array<double, 3> w;
  int num_elements() const { return 1; }
  int rows_per_element() const { return 1; }
  void Variables(int, int* index) const {
    for (int i = 0; i < 3; ++i) index[i] = i;
  }
  void RowBounds(int, int, double*, double*) const {}
  template <class T>
  void Evaluate(int, const T* x, T* out) const {
    out[0] = w[0] * x[0] * x[0] + w[1] * x[1] * x[1] + w[2] * (x[2] - 2) * (x[2] - 2);
  }
  std::string Label(int, int) const { return "cost"; }
};

nlp::Problem Linear(const LinearRows& rows, const std::array<double, 3>& weights) {
  nlp::Problem p;
  p.AddVariables("x", 3);
  p.AddCost(std::make_unique<nlp::ElementComponent<WeightedSquares>>(
      "cost", WeightedSquares{weights}, nlp::Sum::kYes));
  p.AddConstraint(std::make_unique<nlp::ElementComponent<LinearRows>>("rows", rows));
  return p;
}

TEST(LdlKkt, AVariableOnlyAnEqualityRowTouchesIsRegularizedNotHandedOver) {
  // min x2^2 + (x3 - 2)^2 s.t. x1 + x2 = 1: x1 has no curvature and no bound, and its equality
  // row is its only tie (the key-pose NLP has such variables). LDL meets a zero pivot with
  // nothing cancelled; IPOPT regularizes and reaches MUMPS's optimum.
  const nlp::Problem p = Linear({{{1, 1, 0}}, {1}}, {0, 1, 1});
  SolverOptions mumps;
  mumps.extra = {{"linear_solver", "mumps"}};
  const SolverResult ldl = SolveWithIpopt(p, {});
  const SolverResult reference = SolveWithIpopt(p, mumps);
  ASSERT_EQ(ldl.status, SolverStatus::kSolved) << ldl.message;
  ASSERT_EQ(reference.status, SolverStatus::kSolved) << reference.message;
  EXPECT_EQ(ldl.linear_solver, "ldl");
  EXPECT_EQ(ldl.hand_over, "");
  EXPECT_EQ(reference.linear_solver, "mumps");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ldl.x[i], reference.x[i], 1e-8);
  EXPECT_NEAR(ldl.x[0], 1, 1e-8);
}

TEST(LdlKkt, DependentEqualityRowsAreRegularizedNotHandedOver) {
  // x1 + x2 = 1 twice (once doubled): rank-deficient rows. LDL calls the system singular, IPOPT
  // regularizes it, and the solve stays LDL's and reaches MUMPS's optimum.
  const nlp::Problem p = Linear({{{1, 1, 0}, {2, 2, 0}, {0, 1, 1}}, {1, 2, 3}}, {1, 1, 1});
  SolverOptions mumps;
  mumps.extra = {{"linear_solver", "mumps"}};
  const SolverResult ldl = SolveWithIpopt(p, {});
  const SolverResult reference = SolveWithIpopt(p, mumps);
  ASSERT_EQ(reference.status, SolverStatus::kSolved) << reference.message;
  ASSERT_EQ(ldl.status, SolverStatus::kSolved) << ldl.message;
  EXPECT_EQ(ldl.linear_solver, "ldl");
  EXPECT_EQ(ldl.hand_over, "");
  ASSERT_EQ(ldl.x.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ldl.x[i], reference.x[i], 1e-7);
}

// IPOPT asks for a more accurate factorization when iterative refinement cannot bring the
// residual ratio below residual_ratio_max: with a bound no solve meets, every LDL solve hands over.
SolverOptions UnreachableResidual() {
  SolverOptions o;
  o.extra = {{"residual_ratio_max", "1e-300"}};
  return o;
}

TEST(LdlKkt, ASolveHandedOverIsMumpsOwnFromTheStart) {
  const nlp::Problem p = Hs71(25);
  SolverOptions mumps = UnreachableResidual();
  mumps.extra.emplace_back("linear_solver", "mumps");
  const SolverResult ldl = SolveWithIpopt(p, UnreachableResidual());
  const SolverResult reference = SolveWithIpopt(p, mumps);
  EXPECT_EQ(ldl.linear_solver, "mumps");
  EXPECT_NE(ldl.hand_over.find("iterative refinement"), std::string::npos) << ldl.hand_over;
  EXPECT_EQ(reference.hand_over, "");
  EXPECT_EQ(ldl.status, reference.status) << ldl.message;
  EXPECT_EQ(ldl.x, reference.x);
  EXPECT_EQ(ldl.iterations, reference.iterations);
}

// Debian's sequential MUMPS is one instance per process: solves on many threads at once, some
// MUMPS's from the start and some handed over from LDL, each give the result of the same solve
// alone, bit for bit (they crashed, or aborted in MUMPS's MPI stand-in, before the solves took
// turns with it).
TEST(LdlKkt, ConcurrentSolvesAndHandOversToMumpsGiveTheirSerialResults) {
  const nlp::Problem hs71 = Hs71(25);
  SolverOptions mumps;
  mumps.extra = {{"linear_solver", "mumps"}};
  const SolverResult handed_over = SolveWithIpopt(hs71, UnreachableResidual());
  const SolverResult direct = SolveWithIpopt(hs71, mumps);
  ASSERT_NE(handed_over.hand_over, "");
  ASSERT_EQ(direct.status, SolverStatus::kSolved) << direct.message;
  constexpr int kThreads = 8, kRepeats = 6;
  std::vector<std::vector<SolverResult>> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    // A problem of its own in every thread: an nlp::Problem's evaluations share scratch space.
    threads.emplace_back([&, t] {
      const nlp::Problem own = Hs71(25);
      for (int r = 0; r < kRepeats; ++r) {
        results[t].push_back(SolveWithIpopt(own, t % 2 ? UnreachableResidual() : mumps));
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < kThreads; ++t) {
    const SolverResult& serial = t % 2 ? handed_over : direct;
    for (const SolverResult& r : results[t]) {
      EXPECT_EQ(r.status, serial.status) << r.message;
      EXPECT_EQ(r.linear_solver, "mumps");
      EXPECT_EQ(r.hand_over, serial.hand_over);
      EXPECT_EQ(r.iterations, serial.iterations);
      EXPECT_EQ(r.x, serial.x);
    }
  }
}

// Solves that share a SolverMemory analyse a pattern once (and reuse one IPOPT application) and
// give the solves without it, bit for bit; a problem of another pattern forms its own analysis.
TEST(LdlKkt, SolvesSharingAMemoryAnalyseAPatternOnceAndGiveTheSameResults) {
  const nlp::Problem hs71 = Hs71(25);
  const nlp::Problem linear = Linear({{{1, 1, 0}, {0, 1, 1}}, {1, 3}}, {1, 1, 1});
  const SolverResult hs71_alone = SolveWithIpopt(hs71, {}),
                     linear_alone = SolveWithIpopt(linear, {});
  ASSERT_EQ(hs71_alone.status, SolverStatus::kSolved) << hs71_alone.message;
  ASSERT_EQ(linear_alone.status, SolverStatus::kSolved) << linear_alone.message;
  SolverOptions shared;
  shared.memory = std::make_shared<SolverMemory>();
  using Kept = std::shared_ptr<detail::LdlAnalysis>;
  auto kept = [&] {
    const auto& analyses = detail::IpoptMemoryOf(shared.memory.get())->analyses;
    return analyses.empty() ? nullptr : analyses.front();
  };
  auto same = [](const SolverResult& a, const SolverResult& b) {
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.multipliers.constraints, b.multipliers.constraints);
  };
  same(SolveWithIpopt(hs71, shared), hs71_alone);
  const Kept of_hs71 = kept();  // held, so that no later analysis takes its address
  ASSERT_NE(of_hs71, nullptr);
  same(SolveWithIpopt(hs71, shared), hs71_alone);
  EXPECT_EQ(kept(), of_hs71);  // analysed once
  same(SolveWithIpopt(linear, shared), linear_alone);
  EXPECT_NE(kept(), of_hs71);
  // Back to the first pattern: its analysis is remembered beside the other one.
  same(SolveWithIpopt(hs71, shared), hs71_alone);
  EXPECT_EQ(kept(), of_hs71);
  EXPECT_EQ(detail::IpoptMemoryOf(shared.memory.get())->analyses.size(), 2u);
}

TEST(LdlKkt, NoEntryPointIsLeftBehindAfterASolve) {
  // After mcdpr's own solve, IPOPT's ma27 is what it is without mcdpr: not available in Debian.
  const nlp::Problem p = Hs71(25);
  ASSERT_EQ(SolveWithIpopt(p, {}).status, SolverStatus::kSolved);
  SolverOptions ma27;
  ma27.extra = {{"linear_solver", "ma27"}};
  const SolverResult r = SolveWithIpopt(p, ma27);
  EXPECT_EQ(r.status, SolverStatus::kFailed);
  EXPECT_EQ(r.message, "Invalid_Option");
  EXPECT_EQ(r.hand_over, "");  // a user's choice of linear solver is never replaced
}

double CpuSeconds(int who) {
  rusage usage{};
  EXPECT_EQ(getrusage(who, &usage), 0);
  return usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec + usage.ru_stime.tv_sec +
         1e-6 * usage.ru_stime.tv_usec;
}

TEST(SilencedTimers, IpoptReadsZerosInsideAScopeAndTheProgramNeverDoes) {
  volatile double sink = 0;
  for (int i = 0; i < 20'000'000; ++i) sink = sink + std::sqrt(static_cast<double>(i));
  const double before = CpuSeconds(RUSAGE_SELF);
  EXPECT_GT(before, 0);
  const double ipopt_before = Ipopt::CpuTime();  // user time, by getrusage through IPOPT's entry
  EXPECT_GT(ipopt_before, 0);
  EXPECT_FALSE(detail::TimersRedirected());
  {
    const detail::SilencedTimersScope silenced;
    EXPECT_TRUE(detail::TimersRedirected());
    EXPECT_EQ(Ipopt::CpuTime(), 0);
    EXPECT_GE(CpuSeconds(RUSAGE_SELF), before);  // the program's own getrusage is untouched
    {
      const detail::SilencedTimersScope nested;
      EXPECT_EQ(Ipopt::CpuTime(), 0);
    }
    EXPECT_TRUE(detail::TimersRedirected());  // the outer scope still lives
    EXPECT_EQ(Ipopt::CpuTime(), 0);
  }
  EXPECT_FALSE(detail::TimersRedirected());  // given back
  EXPECT_GE(Ipopt::CpuTime(), ipopt_before);
  rusage usage{};
  EXPECT_EQ(getrusage(12345, &usage), -1);  // the system call's own error
}

TEST(SilencedTimers, AnotherThreadInsideNoScopeReadsTheSystem) {
  volatile double sink = 0;
  for (int i = 0; i < 20'000'000; ++i) sink = sink + std::sqrt(static_cast<double>(i));
  const detail::SilencedTimersScope silenced;
  double other = -1;
  std::thread([&] { other = Ipopt::CpuTime(); }).join();
  EXPECT_GT(other, 0);
  EXPECT_EQ(Ipopt::CpuTime(), 0);
}

}  // namespace
}  // namespace mcdpr

namespace mcdpr {
namespace {

// IPOPT's own options file, ipopt.opt in the working directory, does not reach mcdpr's solves:
// the same scenario gives the same plan wherever it is run.
TEST(IpoptOptions, AnOptionsFileInTheWorkingDirectoryIsNotRead) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "ipopt_opt_cwd";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 1\n";
  const nlp::Problem p = Hs71(25);
  const SolverResult elsewhere = SolveWithIpopt(p, {});
  const std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const SolverResult here = SolveWithIpopt(p, {});
  std::filesystem::current_path(cwd);
  ASSERT_EQ(elsewhere.status, SolverStatus::kSolved) << elsewhere.message;
  EXPECT_EQ(here.status, SolverStatus::kSolved) << here.message;
  EXPECT_EQ(here.iterations, elsewhere.iterations);
}

// Each value is read as the type IPOPT registered for its option.
TEST(IpoptOptions, ValuesAreReadAsTheOptionsOwnType) {
  const auto check = [](const char* key, const char* value) {
    SolverOptions o;
    o.extra = {{key, value}};
    const ValidationIssues issues = ValidateIpoptOptions(o);
    return issues.empty() ? std::string() : issues[0].message;
  };
  EXPECT_EQ(check("max_cpu_time", "60"), "");  // a number written as an integer
  EXPECT_EQ(check("max_cpu_time", "60.5"), "");
  EXPECT_EQ(check("max_iter", "5"), "");
  EXPECT_EQ(check("mu_strategy", "monotone"), "");
  EXPECT_EQ(check("max_iter", "5.5"), "IPOPT rejected the option max_iter=5.5");
  EXPECT_EQ(check("max_cpu_time", "soon"), "IPOPT rejected the option max_cpu_time=soon");
  EXPECT_EQ(check("no_such_option", "1"), "IPOPT rejected the option no_such_option=1");
}

// Options IPOPT takes when they are set but refuses when it solves are found by a probe solve,
// with IPOPT's own reason; options it solves with pass.
TEST(IpoptOptions, OptionsRefusedOnlyWhenSolvingAreFoundBeforeAnySolve) {
  const auto check = [](const char* key, const char* value) {
    SolverOptions o;
    o.extra = {{key, value}};
    const ValidationIssues issues = ValidateIpoptOptions(o);
    return issues.empty() ? std::string() : issues[0].message;
  };
  const std::vector<std::array<const char*, 3>> refused = {
      {"linear_solver", "ma27", "Selected linear solver MA27 not available"},
      {"output_file", "/nonexistent-folder/ipopt.out", "Error opening output file"},
      {"nlp_scaling_method", "user-scaling", "no user-scaling available"}};
  for (const auto& [key, value, reason] : refused) {
    const std::string why = check(key, value);
    EXPECT_EQ(why.rfind("IPOPT refused the options when solving (", 0), 0u) << why;
    EXPECT_NE(why.find(reason), std::string::npos) << why;
  }
  EXPECT_EQ(check("linear_solver", "mumps"), "");
  EXPECT_EQ(check("derivative_test", "first-order"), "");
  EXPECT_EQ(check("max_iter", "0"), "");
}

}  // namespace
}  // namespace mcdpr
