// A nonlinear program assembled from named variable sets, constraint blocks and cost terms:
//     minimise  sum_c cost_c(x)   s.t.  g_lower <= g(x) <= g_upper,  x_lower <= x <= x_upper.
// The decision vector is the concatenation of the variable sets in the order they were added.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mcdpr/nlp/component.h"

namespace mcdpr::nlp {

struct VariableSet {
  std::string name;
  int offset = 0;
  int size = 0;
};

class Problem {
 public:
  // Appends a variable set; returns its offset in the decision vector.
  int AddVariables(const std::string& name, int size);
  void AddConstraint(std::unique_ptr<Component> constraint);
  void AddCost(std::unique_ptr<Component> cost);

  int num_variables() const { return static_cast<int>(lower_.size()); }
  int num_constraints() const { return num_rows_; }
  const std::vector<VariableSet>& variable_sets() const { return sets_; }
  const std::vector<std::unique_ptr<Component>>& constraints() const { return constraints_; }
  const std::vector<std::unique_ptr<Component>>& costs() const { return costs_; }

  // Variable bounds and the initial point, set by the problem builder.
  std::vector<double>& variable_lower() { return lower_; }
  std::vector<double>& variable_upper() { return upper_; }
  std::vector<double>& initial_point() { return initial_; }
  const std::vector<double>& variable_lower() const { return lower_; }
  const std::vector<double>& variable_upper() const { return upper_; }
  const std::vector<double>& initial_point() const { return initial_; }

  // ---- evaluation, in the solver's terms ----
  void ConstraintBounds(double* lower, double* upper) const;
  double Objective(const double* x) const;
  void ObjectiveGradient(const double* x, double* gradient) const;
  void Constraints(const double* x, double* g) const;
  int JacobianNonzeros() const;
  void JacobianStructure(int* rows, int* cols) const;
  void JacobianValues(const double* x, double* values) const;
  // The Hessian is reported with duplicate entries of the blocks merged, which keeps the KKT
  // matrix of the solver small.
  int HessianNonzeros() const;
  void HessianStructure(int* rows, int* cols) const;
  void HessianValues(const double* x, double objective_factor, const double* multipliers,
                     double* values) const;

  // The constraint block holding global row `row`, and the row inside it.
  const Component& ConstraintOfRow(int row, int* local_row) const;

 private:
  std::vector<VariableSet> sets_;
  std::vector<double> lower_, upper_, initial_;
  std::vector<std::unique_ptr<Component>> constraints_;
  std::vector<std::unique_ptr<Component>> costs_;
  // Merging of the blocks' Hessian entries, built on first use (evaluation is single-threaded).
  void BuildHessianMap() const;
  mutable bool hessian_ready_ = false;
  mutable std::vector<int> hessian_slot_;  // block entry k -> merged entry
  mutable std::vector<int> hessian_rows_, hessian_cols_;
  mutable std::vector<double> hessian_scratch_;

  // Columns of every cost term's gradient entries (fixed pattern), and scratch for their values.
  std::vector<std::vector<int>> cost_cols_;
  mutable std::vector<double> cost_scratch_;

  std::vector<int> row_offset_;
  int num_rows_ = 0;
};

}  // namespace mcdpr::nlp
