// SPDX-License-Identifier: BSD-3-Clause
// One named block of a nonlinear program: a set of constraint rows, or one cost term.
//
// As in ifopt, every block fills its own part of the sparse Jacobian and of the Hessian of the
// Lagrangian, with a sparsity pattern fixed at construction. Columns are global variable indices;
// rows are local to the block (the Problem adds the block's row offset).
//
// Every span has the size the block states: x the whole decision vector, a row span rows(), a
// Jacobian span JacobianNonzeros(), a Hessian span HessianNonzeros(), the weights rows().
//
// Thread safety: the evaluations are const and keep no state, so one block may be evaluated
// from several threads at once; building a Problem is not thread-safe.
#pragma once

#include <span>
#include <string>

namespace mcdpr::nlp {

// IPOPT's default "infinite" bound.
inline constexpr double kInfinity = 1e19;

class Component {
 public:
  Component(std::string name, int rows) : name_(std::move(name)), rows_(rows) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  int rows() const { return rows_; }

  // Bounds of every row (ignored for cost terms).
  virtual void Bounds(std::span<double> lower, std::span<double> upper) const = 0;
  // Row values at the variables x (the whole decision vector).
  virtual void Values(std::span<const double> x, std::span<double> out) const = 0;

  virtual int JacobianNonzeros() const = 0;
  // Row (local) and column (global) of every Jacobian entry; duplicates are summed by the solver.
  virtual void JacobianStructure(std::span<int> rows, std::span<int> cols) const = 0;
  virtual void JacobianValues(std::span<const double> x, std::span<double> values) const = 0;

  virtual int HessianNonzeros() const = 0;
  // Lower-triangle entries (row >= col, global indices) of sum_r weights[r] * Hess(row r).
  virtual void HessianStructure(std::span<int> rows, std::span<int> cols) const = 0;
  virtual void HessianValues(std::span<const double> x, std::span<const double> weights,
                             std::span<double> values) const = 0;

  // What row r means, for reports ("cable 3 length at node 32").
  virtual std::string RowLabel(int row) const { return name_ + "[" + std::to_string(row) + "]"; }

 private:
  std::string name_;
  int rows_;
};

}  // namespace mcdpr::nlp
