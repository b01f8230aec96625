#include "mcdpr/nlp/problem.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace mcdpr::nlp {

int Problem::AddVariables(const std::string& name, int size) {
  const int offset = num_variables();
  sets_.push_back({name, offset, size});
  lower_.resize(offset + size, -kInfinity);
  upper_.resize(offset + size, kInfinity);
  initial_.resize(offset + size, 0.0);
  return offset;
}

void Problem::AddConstraint(std::unique_ptr<Component> constraint) {
  row_offset_.push_back(num_rows_);
  num_rows_ += constraint->rows();
  constraints_.push_back(std::move(constraint));
}

void Problem::AddCost(std::unique_ptr<Component> cost) {
  if (cost->rows() != 1) throw std::logic_error("cost term '" + cost->name() + "' must have 1 row");
  const int nnz = cost->JacobianNonzeros();
  std::vector<int> rows(nnz), cols(nnz);
  cost->JacobianStructure(rows.data(), cols.data());
  cost_cols_.push_back(std::move(cols));
  cost_scratch_.resize(std::max<std::size_t>(cost_scratch_.size(), nnz));
  costs_.push_back(std::move(cost));
}

void Problem::ConstraintBounds(double* lower, double* upper) const {
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    constraints_[c]->Bounds(lower + row_offset_[c], upper + row_offset_[c]);
  }
}

double Problem::Objective(const double* x) const {
  double total = 0;
  for (const auto& cost : costs_) {
    double value = 0;
    cost->Values(x, &value);
    total += value;
  }
  return total;
}

void Problem::ObjectiveGradient(const double* x, double* gradient) const {
  std::fill(gradient, gradient + num_variables(), 0.0);
  for (std::size_t c = 0; c < costs_.size(); ++c) {
    costs_[c]->JacobianValues(x, cost_scratch_.data());
    const std::vector<int>& cols = cost_cols_[c];
    for (std::size_t k = 0; k < cols.size(); ++k) gradient[cols[k]] += cost_scratch_[k];
  }
}

void Problem::Constraints(const double* x, double* g) const {
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    constraints_[c]->Values(x, g + row_offset_[c]);
  }
}

int Problem::JacobianNonzeros() const {
  int n = 0;
  for (const auto& c : constraints_) n += c->JacobianNonzeros();
  return n;
}

void Problem::JacobianStructure(int* rows, int* cols) const {
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    const int nnz = constraints_[c]->JacobianNonzeros();
    constraints_[c]->JacobianStructure(rows, cols);
    for (int k = 0; k < nnz; ++k) rows[k] += row_offset_[c];
    rows += nnz;
    cols += nnz;
  }
}

void Problem::JacobianValues(const double* x, double* values) const {
  for (const auto& c : constraints_) {
    c->JacobianValues(x, values);
    values += c->JacobianNonzeros();
  }
}

void Problem::BuildHessianMap() const {
  if (hessian_ready_) return;
  int total = 0;
  for (const auto* list : {&costs_, &constraints_}) {
    for (const auto& c : *list) total += c->HessianNonzeros();
  }
  std::vector<int> rows(total), cols(total);
  int at = 0;
  for (const auto* list : {&costs_, &constraints_}) {
    for (const auto& c : *list) {
      c->HessianStructure(rows.data() + at, cols.data() + at);
      at += c->HessianNonzeros();
    }
  }
  std::map<std::pair<int, int>, int> merged;
  hessian_slot_.resize(total);
  for (int k = 0; k < total; ++k) {
    const auto [it, inserted] =
        merged.try_emplace({rows[k], cols[k]}, static_cast<int>(merged.size()));
    if (inserted) {
      hessian_rows_.push_back(rows[k]);
      hessian_cols_.push_back(cols[k]);
    }
    hessian_slot_[k] = it->second;
  }
  hessian_scratch_.resize(total);
  hessian_ready_ = true;
}

int Problem::HessianNonzeros() const {
  BuildHessianMap();
  return static_cast<int>(hessian_rows_.size());
}

void Problem::HessianStructure(int* rows, int* cols) const {
  BuildHessianMap();
  std::copy(hessian_rows_.begin(), hessian_rows_.end(), rows);
  std::copy(hessian_cols_.begin(), hessian_cols_.end(), cols);
}

void Problem::HessianValues(const double* x, double objective_factor, const double* multipliers,
                            double* values) const {
  BuildHessianMap();
  double* block = hessian_scratch_.data();
  for (const auto& c : costs_) {
    c->HessianValues(x, &objective_factor, block);
    block += c->HessianNonzeros();
  }
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    constraints_[c]->HessianValues(x, multipliers + row_offset_[c], block);
    block += constraints_[c]->HessianNonzeros();
  }
  std::fill(values, values + hessian_rows_.size(), 0.0);
  for (std::size_t k = 0; k < hessian_slot_.size(); ++k)
    values[hessian_slot_[k]] += hessian_scratch_[k];
}

const Component& Problem::ConstraintOfRow(int row, int* local_row) const {
  const auto it = std::upper_bound(row_offset_.begin(), row_offset_.end(), row);
  const std::size_t c = static_cast<std::size_t>(it - row_offset_.begin()) - 1;
  *local_row = row - row_offset_[c];
  return *constraints_[c];
}

}  // namespace mcdpr::nlp
