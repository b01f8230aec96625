// SPDX-License-Identifier: BSD-3-Clause
// A nonlinear program assembled from named variable sets, constraint blocks and cost terms:
//     minimise  sum_c cost_c(x)   s.t.  g_lower <= g(x) <= g_upper,  x_lower <= x <= x_upper.
// The decision vector is the concatenation of the variable sets in the order they were added.
//
// Thread safety: building (AddVariables, AddConstraint, AddCost, SetBounds, initial_point) is
// not thread-safe. Once built, a Problem is not safe to evaluate from several threads at once:
// the evaluations share scratch buffers. Build one Problem per thread instead (the blocks
// themselves are stateless). One evaluation may itself spread its blocks over threads (see
// BlockRunner); its results are the same bit for bit, whatever the threads.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mcdpr/nlp/component.h"

namespace mcdpr::nlp {

// A named block of decision variables that owns its bounds and initial values (as ifopt's
// VariableSet). Unbounded and zero until the problem builder sets them.
class VariableSet {
 public:
  VariableSet(std::string name, int offset, int size);

  const std::string& name() const { return name_; }
  int offset() const { return offset_; }
  int size() const { return size_; }
  bool Contains(int v) const { return v >= offset_ && v < offset_ + size_; }

  std::span<const double> lower() const { return lower_; }
  std::span<const double> upper() const { return upper_; }

 private:
  friend class Problem;
  std::string name_;
  int offset_, size_;
  std::vector<double> lower_, upper_;
};

// Runs body(0) .. body(count - 1), each once, on any threads, and returns when all have
// returned: how a Problem may evaluate its blocks concurrently (nlp/parallel.h has one on
// threads). Each block writes its own part of the output, and the parts are summed afterwards in
// a fixed order, so the threads change no result.
using BlockRunner = std::function<void(int count, const std::function<void(int)>& body)>;

// The names and sizes of a problem's variable sets and constraint blocks, in order: what the
// entries of a vector over its variables or its constraints belong to.
struct ProblemShape {
  std::vector<std::pair<std::string, int>> variable_sets, constraint_blocks;
  bool empty() const { return variable_sets.empty(); }
};

class Problem {
 public:
  // Appends a variable set of `size` >= 0 variables; returns its offset in the decision vector.
  int AddVariables(const std::string& name, int size);
  // Adds a block after checking its pattern against the variables added so far: every Jacobian
  // entry in the block's rows and the variables' columns, every Hessian entry in the lower
  // triangle. Throws std::invalid_argument naming the block and the entry otherwise.
  void AddConstraint(std::unique_ptr<Component> constraint);
  // A cost term: a block of one row, checked as above.
  void AddCost(std::unique_ptr<Component> cost);

  int num_variables() const { return static_cast<int>(initial_.size()); }
  int num_constraints() const { return num_rows_; }
  const std::vector<VariableSet>& variable_sets() const { return sets_; }
  const std::vector<std::unique_ptr<Component>>& constraints() const { return constraints_; }
  const std::vector<std::unique_ptr<Component>>& costs() const { return costs_; }

  // Bounds of variable v (a global index), kept by its set. Throws std::invalid_argument for an
  // index out of range, a NaN bound or lower > upper.
  void SetBounds(int v, double lower, double upper);
  void Fix(int v, double value) { SetBounds(v, value, value); }
  double lower(int v) const;
  double upper(int v) const;
  // Every variable's bounds, in decision-vector order (n entries each).
  void VariableBounds(std::span<double> lower, std::span<double> upper) const;

  // The initial point: a view of fixed size num_variables().
  std::span<double> initial_point() { return initial_; }
  std::span<const double> initial_point() const { return initial_; }

  // ---- evaluation, in the solver's terms (x: num_variables(), g and multipliers:
  // num_constraints(), Jacobian and Hessian spans: their nonzero counts). Each call checks its
  // spans' sizes first and throws std::invalid_argument with them on a mismatch. ----
  void ConstraintBounds(std::span<double> lower, std::span<double> upper) const;
  double Objective(std::span<const double> x) const;
  void ObjectiveGradient(std::span<const double> x, std::span<double> gradient) const;
  void Constraints(std::span<const double> x, std::span<double> g) const;
  int JacobianNonzeros() const;
  void JacobianStructure(std::span<int> rows, std::span<int> cols) const;
  void JacobianValues(std::span<const double> x, std::span<double> values) const;
  // The Hessian is reported with duplicate entries of the blocks merged, which keeps the KKT
  // matrix of the solver small.
  int HessianNonzeros() const;
  void HessianStructure(std::span<int> rows, std::span<int> cols) const;
  void HessianValues(std::span<const double> x, double objective_factor,
                     std::span<const double> multipliers, std::span<double> values) const;

  // How the evaluations of the constraints, their Jacobian and the Hessian run their blocks
  // (empty, the default: one after the other on the calling thread). The runner must outlive
  // the evaluations.
  void set_block_runner(BlockRunner runner) { runner_ = std::move(runner); }

  ProblemShape Shape() const;

  // The constraint block holding global row `row`, and the row inside it.
  const Component& ConstraintOfRow(int row, int* local_row) const;

 private:
  std::size_t SetIndexOf(int v) const;  // the set holding variable v
  // Throws unless the block's pattern fits (see AddConstraint).
  void CheckPattern(const Component& block, const char* kind) const;

  std::vector<VariableSet> sets_;
  std::vector<double> initial_;
  std::vector<std::unique_ptr<Component>> constraints_;
  std::vector<std::unique_ptr<Component>> costs_;
  // Merging of the blocks' Hessian entries, built on first use.
  void BuildHessianMap() const;
  mutable bool hessian_ready_ = false;
  mutable std::vector<int> hessian_slot_;    // block entry k -> merged entry
  mutable std::vector<int> hessian_offset_;  // per cost term, then constraint: its first entry
  mutable std::vector<int> hessian_order_;   // CostliestFirst(true)
  mutable std::vector<int> hessian_rows_, hessian_cols_;
  mutable std::vector<double> hessian_scratch_;

  // Columns of every cost term's gradient entries (fixed pattern), and scratch for their values.
  std::vector<std::vector<int>> cost_cols_;
  mutable std::vector<double> cost_scratch_;

  // Runs body over the blocks with runner_ in `order`, or in their own order without one.
  void ForEachBlock(const std::vector<int>& order, const std::function<void(int)>& body) const;
  // The blocks (the cost terms first when with_costs, then the constraints), costliest first.
  std::vector<int> CostliestFirst(bool with_costs) const;
  BlockRunner runner_;
  std::vector<int> constraint_order_;

  std::vector<int> row_offset_;
  std::vector<int> jacobian_offset_;  // per constraint block: its first Jacobian entry
  int num_rows_ = 0;
  int jacobian_nonzeros_ = 0;
};

}  // namespace mcdpr::nlp
