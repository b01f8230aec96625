// One named block of a nonlinear program: a set of constraint rows, or one cost term.
//
// As in ifopt, every block fills its own part of the sparse Jacobian and of the Hessian of the
// Lagrangian, with a sparsity pattern fixed at construction. Columns are global variable indices;
// rows are local to the block (the Problem adds the block's row offset).
#pragma once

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
  virtual void Bounds(double* lower, double* upper) const = 0;
  // Row values at the variables x (the whole decision vector).
  virtual void Values(const double* x, double* out) const = 0;

  virtual int JacobianNonzeros() const = 0;
  // Row (local) and column (global) of every Jacobian entry; duplicates are summed by the solver.
  virtual void JacobianStructure(int* rows, int* cols) const = 0;
  virtual void JacobianValues(const double* x, double* values) const = 0;

  virtual int HessianNonzeros() const = 0;
  // Lower-triangle entries (row >= col, global indices) of sum_r weights[r] * Hess(row r).
  virtual void HessianStructure(int* rows, int* cols) const = 0;
  virtual void HessianValues(const double* x, const double* weights, double* values) const = 0;

  // What row r means, for reports ("cable 3 length at node 32").
  virtual std::string RowLabel(int row) const { return name_ + "[" + std::to_string(row) + "]"; }

 private:
  std::string name_;
  int rows_;
};

}  // namespace mcdpr::nlp
