// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/nlp/problem.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "../common/buckets.h"
#include "mcdpr/common/throw.h"

namespace mcdpr::nlp {

VariableSet::VariableSet(std::string name, int offset, int size)
    : name_(std::move(name)),
      offset_(offset),
      size_(size),
      lower_(size, -kInfinity),
      upper_(size, kInfinity) {}

int Problem::AddVariables(const std::string& name, int size) {
  MCDPR_THROW_UNLESS(size >= 0, name, size);
  const int offset = num_variables();
  sets_.emplace_back(name, offset, size);
  initial_.resize(offset + size, 0.0);
  return offset;
}

void Problem::CheckPattern(const Component& block, const char* kind) const {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(std::string(kind) + " '" + block.name() + "': " + what);
  };
  const int n = num_variables(), rows = block.rows();
  if (rows < 0) fail("has " + std::to_string(rows) + " rows");
  const int jnz = block.JacobianNonzeros(), hnz = block.HessianNonzeros();
  if (jnz < 0 || hnz < 0) {
    fail("declares " + std::to_string(jnz) + " Jacobian and " + std::to_string(hnz) +
         " Hessian nonzeros");
  }
  std::vector<int> r(std::max(jnz, hnz)), c(std::max(jnz, hnz));
  block.JacobianStructure(std::span(r).first(jnz), std::span(c).first(jnz));
  for (int k = 0; k < jnz; ++k) {
    if (r[k] < 0 || r[k] >= rows) {
      fail("Jacobian entry " + std::to_string(k) + " is in row " + std::to_string(r[k]) +
           ", outside its " + std::to_string(rows) + " rows");
    }
    if (c[k] < 0 || c[k] >= n) {
      fail("Jacobian entry " + std::to_string(k) + " is in column " + std::to_string(c[k]) +
           ", outside the " + std::to_string(n) + " variables");
    }
  }
  block.HessianStructure(std::span(r).first(hnz), std::span(c).first(hnz));
  for (int k = 0; k < hnz; ++k) {
    if (r[k] < 0 || r[k] >= n || c[k] < 0 || c[k] >= n) {
      fail("Hessian entry " + std::to_string(k) + " at (" + std::to_string(r[k]) + ", " +
           std::to_string(c[k]) + ") is outside the " + std::to_string(n) + " variables");
    }
    if (r[k] < c[k]) {
      fail("Hessian entry " + std::to_string(k) + " at (" + std::to_string(r[k]) + ", " +
           std::to_string(c[k]) + ") is above the diagonal (the lower triangle is expected)");
    }
  }
}

void Problem::AddConstraint(std::unique_ptr<Component> constraint) {
  CheckPattern(*constraint, "constraint block");
  row_offset_.push_back(num_rows_);
  num_rows_ += constraint->rows();
  jacobian_offset_.push_back(jacobian_nonzeros_);
  jacobian_nonzeros_ += constraint->JacobianNonzeros();
  constraints_.push_back(std::move(constraint));
  constraint_order_ = CostliestFirst(false);
  hessian_ready_ = false;
}

void Problem::AddCost(std::unique_ptr<Component> cost) {
  if (cost->rows() != 1) {
    throw std::invalid_argument("cost term '" + cost->name() + "': has " +
                                std::to_string(cost->rows()) + " rows, not 1");
  }
  CheckPattern(*cost, "cost term");
  const int nnz = cost->JacobianNonzeros();
  std::vector<int> rows(nnz), cols(nnz);
  cost->JacobianStructure(rows, cols);
  cost_cols_.push_back(std::move(cols));
  cost_scratch_.resize(std::max<std::size_t>(cost_scratch_.size(), nnz));
  costs_.push_back(std::move(cost));
  hessian_ready_ = false;
}

std::size_t Problem::SetIndexOf(int v) const {
  MCDPR_THROW_UNLESS(v >= 0 && v < num_variables(), v, num_variables());
  const auto it = std::upper_bound(sets_.begin(), sets_.end(), v,
                                   [](int i, const VariableSet& s) { return i < s.offset(); });
  return static_cast<std::size_t>(it - sets_.begin()) - 1;
}

void Problem::SetBounds(int v, double lower, double upper) {
  MCDPR_THROW_UNLESS(!std::isnan(lower) && !std::isnan(upper) && lower <= upper, v, lower, upper);
  VariableSet& set = sets_[SetIndexOf(v)];
  set.lower_[v - set.offset()] = lower;
  set.upper_[v - set.offset()] = upper;
}

double Problem::lower(int v) const {
  const VariableSet& set = sets_[SetIndexOf(v)];
  return set.lower_[v - set.offset()];
}

double Problem::upper(int v) const {
  const VariableSet& set = sets_[SetIndexOf(v)];
  return set.upper_[v - set.offset()];
}

void Problem::VariableBounds(std::span<double> lower, std::span<double> upper) const {
  MCDPR_THROW_UNLESS(std::ssize(lower) == num_variables() && std::ssize(upper) == num_variables(),
                     lower.size(), upper.size(), num_variables());
  for (const VariableSet& set : sets_) {
    std::copy(set.lower_.begin(), set.lower_.end(), lower.begin() + set.offset());
    std::copy(set.upper_.begin(), set.upper_.end(), upper.begin() + set.offset());
  }
}

void Problem::ConstraintBounds(std::span<double> lower, std::span<double> upper) const {
  MCDPR_THROW_UNLESS(std::ssize(lower) == num_rows_ && std::ssize(upper) == num_rows_, lower.size(),
                     upper.size(), num_rows_);
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    const int rows = constraints_[c]->rows();
    constraints_[c]->Bounds(lower.subspan(row_offset_[c], rows),
                            upper.subspan(row_offset_[c], rows));
  }
}

double Problem::Objective(std::span<const double> x) const {
  MCDPR_THROW_UNLESS(std::ssize(x) == num_variables(), x.size(), num_variables());
  double total = 0;
  for (const auto& cost : costs_) {
    double value = 0;
    cost->Values(x, std::span(&value, 1));
    total += value;
  }
  return total;
}

void Problem::ObjectiveGradient(std::span<const double> x, std::span<double> gradient) const {
  MCDPR_THROW_UNLESS(std::ssize(x) == num_variables() && std::ssize(gradient) == num_variables(),
                     x.size(), gradient.size(), num_variables());
  std::fill(gradient.begin(), gradient.end(), 0.0);
  for (std::size_t c = 0; c < costs_.size(); ++c) {
    const std::vector<int>& cols = cost_cols_[c];
    costs_[c]->JacobianValues(x, std::span(cost_scratch_).first(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k) gradient[cols[k]] += cost_scratch_[k];
  }
}

std::vector<int> Problem::CostliestFirst(bool with_costs) const {
  std::vector<const Component*> blocks;
  if (with_costs) {
    for (const auto& c : costs_) blocks.push_back(c.get());
  }
  for (const auto& c : constraints_) blocks.push_back(c.get());
  std::vector<int> order(blocks.size());
  for (std::size_t b = 0; b < order.size(); ++b) order[b] = static_cast<int>(b);
  // Nonzeros stand for the cost; ties keep the blocks' order.
  const auto size = [&](int b) {
    return static_cast<long>(blocks[b]->JacobianNonzeros()) + blocks[b]->HessianNonzeros();
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size(a) > size(b); });
  return order;
}

void Problem::ForEachBlock(const std::vector<int>& order,
                           const std::function<void(int)>& body) const {
  if (runner_ && order.size() > 1) {
    // The costliest blocks first, so that the last ones to start are short: the threads then
    // finish close together.
    runner_(static_cast<int>(order.size()), [&](int k) { body(order[k]); });
    return;
  }
  for (std::size_t b = 0; b < order.size(); ++b) body(static_cast<int>(b));
}

void Problem::Constraints(std::span<const double> x, std::span<double> g) const {
  MCDPR_THROW_UNLESS(std::ssize(x) == num_variables() && std::ssize(g) == num_rows_, x.size(),
                     g.size(), num_variables(), num_rows_);
  ForEachBlock(constraint_order_, [&](int c) {
    constraints_[c]->Values(x, g.subspan(row_offset_[c], constraints_[c]->rows()));
  });
}

int Problem::JacobianNonzeros() const { return jacobian_nonzeros_; }

void Problem::JacobianStructure(std::span<int> rows, std::span<int> cols) const {
  MCDPR_THROW_UNLESS(
      std::ssize(rows) == jacobian_nonzeros_ && std::ssize(cols) == jacobian_nonzeros_, rows.size(),
      cols.size(), jacobian_nonzeros_);
  int at = 0;
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    const int nnz = constraints_[c]->JacobianNonzeros();
    const std::span<int> r = rows.subspan(at, nnz);
    constraints_[c]->JacobianStructure(r, cols.subspan(at, nnz));
    for (int& row : r) row += row_offset_[c];
    at += nnz;
  }
}

void Problem::JacobianValues(std::span<const double> x, std::span<double> values) const {
  MCDPR_THROW_UNLESS(std::ssize(x) == num_variables() && std::ssize(values) == jacobian_nonzeros_,
                     x.size(), values.size(), num_variables(), jacobian_nonzeros_);
  ForEachBlock(constraint_order_, [&](int c) {
    constraints_[c]->JacobianValues(
        x, values.subspan(jacobian_offset_[c], constraints_[c]->JacobianNonzeros()));
  });
}

void Problem::BuildHessianMap() const {
  if (hessian_ready_) return;
  int total = 0;
  for (const auto* list : {&costs_, &constraints_}) {
    for (const auto& c : *list) total += c->HessianNonzeros();
  }
  std::vector<int> rows(total), cols(total);
  hessian_offset_.clear();
  int at = 0;
  for (const auto* list : {&costs_, &constraints_}) {
    for (const auto& c : *list) {
      const int nnz = c->HessianNonzeros();
      c->HessianStructure(std::span(rows).subspan(at, nnz), std::span(cols).subspan(at, nnz));
      hessian_offset_.push_back(at);
      at += nnz;
    }
  }
  // Entries at the same (row, col) share a slot; slots come in the order of their first entry
  // (the triplet order IPOPT receives, which its results depend on bit for bit). The entries are
  // bucketed by row, then sorted by column within a row (a map of every entry costs more than
  // the rest of building a replan's NLP).
  const int n = num_variables();
  detail::Buckets by_row = detail::BucketBy(rows, n);
  std::vector<int> first(total);  // the first entry at the same (row, col)
  for (int r = 0; r < n; ++r) {
    const auto begin = by_row.order.begin() + by_row.start[r];
    const auto end = by_row.order.begin() + by_row.start[r + 1];
    std::sort(begin, end,
              [&](int a, int b) { return std::pair(cols[a], a) < std::pair(cols[b], b); });
    for (auto it = begin; it != end; ++it)
      first[*it] = it != begin && cols[*(it - 1)] == cols[*it] ? first[*(it - 1)] : *it;
  }
  hessian_slot_.resize(total);
  hessian_rows_.clear();
  hessian_cols_.clear();
  for (int k = 0; k < total; ++k) {
    if (first[k] == k) {
      hessian_slot_[k] = static_cast<int>(hessian_rows_.size());
      hessian_rows_.push_back(rows[k]);
      hessian_cols_.push_back(cols[k]);
    } else {
      hessian_slot_[k] = hessian_slot_[first[k]];
    }
  }
  hessian_scratch_.resize(total);
  hessian_order_ = CostliestFirst(true);
  hessian_ready_ = true;
}

int Problem::HessianNonzeros() const {
  BuildHessianMap();
  return static_cast<int>(hessian_rows_.size());
}

void Problem::HessianStructure(std::span<int> rows, std::span<int> cols) const {
  BuildHessianMap();
  MCDPR_THROW_UNLESS(rows.size() == hessian_rows_.size() && cols.size() == hessian_rows_.size(),
                     rows.size(), cols.size(), hessian_rows_.size());
  std::copy(hessian_rows_.begin(), hessian_rows_.end(), rows.begin());
  std::copy(hessian_cols_.begin(), hessian_cols_.end(), cols.begin());
}

void Problem::HessianValues(std::span<const double> x, double objective_factor,
                            std::span<const double> multipliers, std::span<double> values) const {
  BuildHessianMap();
  MCDPR_THROW_UNLESS(std::ssize(x) == num_variables() && std::ssize(multipliers) == num_rows_ &&
                         values.size() == hessian_rows_.size(),
                     x.size(), multipliers.size(), values.size(), num_variables(), num_rows_,
                     hessian_rows_.size());
  const std::span<double> scratch(hessian_scratch_);
  const int costs = static_cast<int>(costs_.size());
  ForEachBlock(hessian_order_, [&](int b) {
    const Component& block = b < costs ? *costs_[b] : *constraints_[b - costs];
    const std::span<double> out = scratch.subspan(hessian_offset_[b], block.HessianNonzeros());
    if (b < costs) {
      block.HessianValues(x, std::span(&objective_factor, 1), out);
    } else {
      block.HessianValues(x, multipliers.subspan(row_offset_[b - costs], block.rows()), out);
    }
  });
  std::fill(values.begin(), values.end(), 0.0);
  for (std::size_t k = 0; k < hessian_slot_.size(); ++k) values[hessian_slot_[k]] += scratch[k];
}

const Component& Problem::ConstraintOfRow(int row, int* local_row) const {
  const auto it = std::upper_bound(row_offset_.begin(), row_offset_.end(), row);
  const std::size_t c = static_cast<std::size_t>(it - row_offset_.begin()) - 1;
  *local_row = row - row_offset_[c];
  return *constraints_[c];
}

ProblemShape Problem::Shape() const {
  ProblemShape shape;
  for (const VariableSet& set : sets_) shape.variable_sets.emplace_back(set.name(), set.size());
  for (const auto& c : constraints_) shape.constraint_blocks.emplace_back(c->name(), c->rows());
  return shape;
}

}  // namespace mcdpr::nlp
