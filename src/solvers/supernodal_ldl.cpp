// SPDX-License-Identifier: BSD-3-Clause
#include "supernodal_ldl.h"

#include <Eigen/Core>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "../common/buckets.h"

extern "C" {
#include <suitesparse/ldl.h>
}

namespace mcdpr::detail {
namespace {

using Panel = Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
using ConstPanel = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

// Columns a panel factors at a time, the earlier ones' update applied as one matrix product.
constexpr int kBlock = 32;
// An update of fewer multiply-adds than this is done by plain loops: a matrix product's set-up
// costs more than the arithmetic of the many small supernodes (each slack is one).
constexpr long kSmallUpdate = 2048;
// A supernode of at least this many columns is solved with dense kernels (a triangular solve and
// a matrix-vector product on gathered rows) instead of column by column.
constexpr int kDenseSolve = 8;

}  // namespace

SupernodalLdl::SupernodalLdl(int n, const int* col_ptr, const int* row_idx, const int* perm)
    : n_(n), super_of_(n), inverse_(n) {
  std::vector<int> l_ptr(n + 1), parent(n), l_count(n), flag(n);
  // LDL's C interface takes no const pointers; it does not write to these three.
  ldl_symbolic(n, const_cast<int*>(col_ptr), const_cast<int*>(row_idx), l_ptr.data(), parent.data(),
               l_count.data(), flag.data(), const_cast<int*>(perm), inverse_.data());
  const std::vector<int>& inverse = inverse_;
  // Fundamental supernodes: column k + 1 continues k's supernode when it is k's parent and k's
  // pattern is k + 1 and k + 1's pattern.
  for (int j = 0; j < n;) {
    int k = j;
    while (k + 1 < n && parent[k] == k + 1 && l_count[k] == l_count[k + 1] + 1) ++k;
    first_.push_back(j);
    std::fill(super_of_.begin() + j, super_of_.begin() + k + 1, supernodes());
    j = k + 1;
  }
  first_.push_back(n);
  const int count = supernodes();
  // The supernodal elimination tree: t is a child of the supernode of its last column's parent
  // (the roots in an extra group, `count`).
  std::vector<int> up(count);
  for (int t = 0; t < count; ++t) {
    const int p = parent[first_[t + 1] - 1];
    up[t] = p >= 0 ? super_of_[p] : count;
  }
  const Buckets children = BucketBy(up, count + 1);
  // A supernode's rows below its columns: those of A's columns and of its children's rows.
  std::vector<int> mark(n, -1), below;
  rows_ptr_.push_back(0);
  panel_ptr_.push_back(0);
  long update_scratch = 1, max_columns = 1;
  for (int s = 0; s < count; ++s) {
    const int f = first_[s], last = first_[s + 1] - 1, ns = last - f + 1;
    below.clear();
    auto add = [&](int r) {
      if (r > last && mark[r] != s) mark[r] = s, below.push_back(r);
    };
    for (int c = f; c <= last; ++c) {
      for (int q = col_ptr[perm[c]]; q < col_ptr[perm[c] + 1]; ++q) add(inverse[row_idx[q]]);
    }
    for (int q = children.start[s]; q < children.start[s + 1]; ++q) {
      const int t = children.order[q], nt = first_[t + 1] - first_[t];
      for (int i = rows_ptr_[t] + nt; i < rows_ptr_[t + 1]; ++i) add(rows_[i]);
    }
    std::sort(below.begin(), below.end());
    if (static_cast<int>(below.size()) != l_count[f] - (ns - 1)) {
      throw std::logic_error("SupernodalLdl: supernode " + std::to_string(s) + " has " +
                             std::to_string(below.size()) + " rows below its columns, LDL counts " +
                             std::to_string(l_count[f] - (ns - 1)));
    }
    for (int c = f; c <= last; ++c) rows_.push_back(c);
    rows_.insert(rows_.end(), below.begin(), below.end());
    rows_ptr_.push_back(static_cast<int>(rows_.size()));
    const long nr = ns + static_cast<long>(below.size());
    panel_ptr_.push_back(panel_ptr_.back() + nr * ns);
    update_scratch = std::max(update_scratch, static_cast<long>(below.size()) * nr);
    max_columns = std::max(max_columns, static_cast<long>(ns));
  }
  scratch_ = std::max({update_scratch, kBlock * max_columns, static_cast<long>(n)});
}

long SupernodalLdl::Slot(int i, int j) const {
  int r = inverse_[i], c = inverse_[j];
  if (r < c) std::swap(r, c);
  const auto [f, ns, nr, rows, start] = Get(super_of_[c]);
  long at = r - f;
  if (r >= f + ns) {
    const int* it = std::lower_bound(rows + ns, rows + nr, r);
    if (it == rows + nr || *it != r)
      throw std::logic_error("SupernodalLdl: an entry of A outside the pattern of L");
    at = it - rows;
  }
  return start + static_cast<long>(c - f) * nr + at;
}

int SupernodalLdl::Factor(double* panels, double* d, double* scratch, int* int_scratch) const {
  const int count = supernodes();
  int* map = int_scratch;        // a row's place in the current panel
  int* head = map + n_;          // per supernode: the first supernode that updates it next
  int* next = head + count;      // the linked lists through head
  int* position = next + count;  // per supernode: its first row not yet used in an update
  std::fill_n(head, count, -1);
  // Supernode u's update goes next to the supernode of its row at `from`.
  const auto link = [&](int u, const int* rows_u, int from) {
    position[u] = from;
    const int to = super_of_[rows_u[from]];
    next[u] = head[to];
    head[to] = u;
  };
  for (int s = 0; s < count; ++s) {
    const auto [f, ns, nr, rows, start] = Get(s);
    double* panel = panels + start;
    for (int i = 0; i < nr; ++i) map[rows[i]] = i;
    // Each earlier supernode whose rows meet these columns: its update
    // L(rows >= f, :) D L(rows in [f, f + ns), :)'.
    for (int u = head[s], after; u != -1; u = after) {
      after = next[u];
      const auto [first_u, nu, nr_u, rows_u, start_u] = Get(u);
      const double* l_u = panels + start_u;
      const double* d_u = d + first_u;
      const int r1 = position[u];
      int r2 = r1;
      while (r2 < nr_u && rows_u[r2] < f + ns) ++r2;
      const int m = nr_u - r1, k = r2 - r1;
      if (static_cast<long>(m) * k * nu < kSmallUpdate) {
        for (int jj = 0; jj < k; ++jj) {
          double* target = panel + static_cast<long>(rows_u[r1 + jj] - f) * nr;
          for (int t = 0; t < nu; ++t) {
            const double* l_t = l_u + static_cast<long>(t) * nr_u;
            const double w = d_u[t] * l_t[r1 + jj];
            if (w == 0) continue;
            for (int ii = jj; ii < m; ++ii) target[map[rows_u[r1 + ii]]] -= l_t[r1 + ii] * w;
          }
        }
      } else {
        // W = D L(rows in [f, f + ns), :)' (nu x k), C = L(rows >= f, :) W (m x k).
        Eigen::Map<Eigen::MatrixXd> w(scratch, nu, k);
        const ConstPanel l_rows(l_u + r1, m, nu, Eigen::OuterStride<>(nr_u));
        w = (l_rows.topRows(k) * Eigen::Map<const Eigen::VectorXd>(d_u, nu).asDiagonal())
                .transpose();
        Eigen::Map<Eigen::MatrixXd> c(scratch + static_cast<long>(nu) * k, m, k);
        c.noalias() = l_rows * w;
        for (int jj = 0; jj < k; ++jj) {
          double* target = panel + static_cast<long>(rows_u[r1 + jj] - f) * nr;
          for (int ii = jj; ii < m; ++ii) target[map[rows_u[r1 + ii]]] -= c(ii, jj);
        }
      }
      if (r2 < nr_u) link(u, rows_u, r2);
    }
    // The panel itself, kBlock columns at a time.
    for (int cb = 0; cb < ns; cb += kBlock) {
      const int bw = std::min(kBlock, ns - cb);
      if (cb > 0) {
        const ConstPanel done(panel + cb, nr - cb, cb, Eigen::OuterStride<>(nr));
        Eigen::Map<Eigen::MatrixXd> w(scratch, cb, bw);
        w = (done.topRows(bw) * Eigen::Map<const Eigen::VectorXd>(d + f, cb).asDiagonal())
                .transpose();
        Panel block(panel + cb + static_cast<long>(cb) * nr, nr - cb, bw, Eigen::OuterStride<>(nr));
        block.noalias() -= done * w;
      }
      for (int c = cb; c < cb + bw; ++c) {
        double* l_c = panel + static_cast<long>(c) * nr;
        const double pivot = l_c[c];
        if (pivot == 0) return f + c;
        d[f + c] = pivot;
        for (int c2 = c + 1; c2 < cb + bw; ++c2) {
          const double a = l_c[c2] / pivot;
          if (a == 0) continue;
          double* l_c2 = panel + static_cast<long>(c2) * nr;
          for (int i = c2; i < nr; ++i) l_c2[i] -= a * l_c[i];
        }
        for (int i = c + 1; i < nr; ++i) l_c[i] /= pivot;
      }
    }
    if (ns < nr) link(s, rows, ns);
  }
  return n_;
}

void SupernodalLdl::Solve(const double* panels, const double* d, double* x, double* work) const {
  const int count = supernodes();
  for (int s = 0; s < count; ++s) {
    const auto [f, ns, nr, rows, start] = Get(s);
    const double* panel = panels + start;
    if (ns >= kDenseSolve) {
      const ConstPanel l(panel, nr, ns, Eigen::OuterStride<>(nr));
      Eigen::Map<Eigen::VectorXd> top(x + f, ns), below(work, nr - ns);
      l.topRows(ns).triangularView<Eigen::UnitLower>().solveInPlace(top);
      below.noalias() = l.bottomRows(nr - ns) * top;
      for (int i = ns; i < nr; ++i) x[rows[i]] -= below[i - ns];
      continue;
    }
    for (int c = 0; c < ns; ++c) {
      const double xc = x[f + c];
      if (xc == 0) continue;
      const double* l_c = panel + static_cast<long>(c) * nr;
      for (int i = c + 1; i < ns; ++i) x[f + i] -= l_c[i] * xc;
      for (int i = ns; i < nr; ++i) x[rows[i]] -= l_c[i] * xc;
    }
  }
  for (int k = 0; k < n_; ++k) x[k] /= d[k];
  for (int s = count - 1; s >= 0; --s) {
    const auto [f, ns, nr, rows, start] = Get(s);
    const double* panel = panels + start;
    if (ns >= kDenseSolve) {
      const ConstPanel l(panel, nr, ns, Eigen::OuterStride<>(nr));
      Eigen::Map<Eigen::VectorXd> top(x + f, ns), below(work, nr - ns);
      for (int i = ns; i < nr; ++i) below[i - ns] = x[rows[i]];
      top.noalias() -= l.bottomRows(nr - ns).transpose() * below;
      l.topRows(ns).transpose().triangularView<Eigen::UnitUpper>().solveInPlace(top);
      continue;
    }
    for (int c = ns - 1; c >= 0; --c) {
      const double* l_c = panel + static_cast<long>(c) * nr;
      double sum = x[f + c];
      for (int i = c + 1; i < ns; ++i) sum -= l_c[i] * x[f + i];
      for (int i = ns; i < nr; ++i) sum -= l_c[i] * x[rows[i]];
      x[f + c] = sum;
    }
  }
}

}  // namespace mcdpr::detail
