// SPDX-License-Identifier: BSD-3-Clause
// A supernodal LDL' factorization without pivoting, P A P' = L D L' with L unit lower triangular,
// for the KKT systems of ldl_kkt_solver.h. Private to mcdpr::ipopt.
//
// Why not SuiteSparse's LDL alone: it updates one row of L at a time through indirect indices,
// about one flop a cycle. Most of the flops of the planner's factors are in supernodes, runs of
// columns of L with one row pattern (80 % in runs of 16 or more columns for a replan's KKT
// system), where dense kernels (Eigen's) do the same arithmetic several times faster. CHOLMOD's
// supernodal factorization is LL' only, which needs a positive definite matrix; these are
// indefinite. LDL's symbolic factorization (elimination tree and column counts) still gives the
// structure here.
//
// Left-looking: supernode s gathers A's columns into a dense panel (its diagonal block and the
// rows below it), subtracts the update of every earlier supernode whose rows meet its columns,
// and factors the panel in blocks. The pivots are A's (no pivoting), in the given order; the
// factorization stops at the first pivot that is exactly zero, as LDL's does (a pivot that is not
// finite is left to the caller's checks).
#pragma once

#include <vector>

namespace mcdpr::detail {

class SupernodalLdl {
 public:
  // The structure of L for the pattern of A (order n, both triangles in compressed columns,
  // duplicates allowed) and the ordering perm (perm[k]: the row eliminated k-th).
  SupernodalLdl(int n, const int* col_ptr, const int* row_idx, const int* perm);

  int n() const { return n_; }
  // inverse()[i]: when row i is eliminated.
  const std::vector<int>& inverse() const { return inverse_; }
  int supernodes() const { return static_cast<int>(first_.size()) - 1; }
  int columns(int s) const { return first_[s + 1] - first_[s]; }
  // The panels' length (doubles): L with each diagonal block stored square.
  long factor_size() const { return panel_ptr_.back(); }
  // The work arrays a factorization needs: doubles and ints.
  long scratch_size() const { return scratch_; }  // at least n
  long int_scratch_size() const { return n_ + 3L * supernodes(); }

  // Where A(i, j) (0-based, original order) adds into the panels: its place in the lower
  // triangle of P A P'. Both (i, j) and (j, i) give the same place.
  long Slot(int i, int j) const;

  // Factors in place: `panels` holds P A P' as scattered through Slot (zero elsewhere) and
  // becomes L (unit diagonal implied; the diagonal places hold D); `d` receives D. Returns the
  // number of pivots computed before the first zero one (n when there is none); the columns of L
  // before it are complete.
  int Factor(double* panels, double* d, double* scratch, int* int_scratch) const;

  // x := (L D L')^-1 x, x in the permuted order; `work` holds n doubles.
  void Solve(const double* panels, const double* d, double* x, double* work) const;

  // f(row, column, l) for every entry of L below the diagonal in the columns before `columns`
  // (permuted indices).
  template <class F>
  void ForEachBelowDiagonal(const double* panels, int columns, F f) const {
    for (int s = 0; s < supernodes() && first_[s] < columns; ++s) {
      const Supernode at = Get(s);
      const double* panel = panels + at.panel;
      for (int c = 0; c < at.ns && at.first + c < columns; ++c) {
        for (int i = c + 1; i < at.nr; ++i)
          f(at.rows[i], at.first + c, panel[i + static_cast<long>(c) * at.nr]);
      }
    }
  }

 private:
  struct Supernode {
    int first, ns, nr;  // its first column, its columns, its rows (columns included)
    const int* rows;
    long panel;  // where its panel starts
  };
  Supernode Get(int s) const {
    return {first_[s], first_[s + 1] - first_[s], rows_ptr_[s + 1] - rows_ptr_[s],
            rows_.data() + rows_ptr_[s], panel_ptr_[s]};
  }

  int n_;
  std::vector<int> first_;       // supernode s holds the columns [first_[s], first_[s + 1])
  std::vector<int> super_of_;    // the supernode of each column
  std::vector<int> rows_ptr_;    // supernode s's rows: rows_[rows_ptr_[s], rows_ptr_[s + 1])
  std::vector<int> rows_;        // its columns first, then the rows below them, ascending
  std::vector<long> panel_ptr_;  // its panel (column-major, one row per row of s) from here
  std::vector<int> inverse_;     // inverse of the ordering
  long scratch_ = 0;
};

}  // namespace mcdpr::detail
