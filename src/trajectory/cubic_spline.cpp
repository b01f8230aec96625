// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/trajectory/cubic_spline.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <stdexcept>

namespace mcdpr {

CubicSpline::CubicSpline(const std::vector<double>& times, const std::vector<double>& values) {
  const int n = static_cast<int>(times.size());
  if (n < 2 || values.size() != times.size()) {
    throw std::invalid_argument("CubicSpline: needs at least 2 points and one value per time");
  }
  for (int i = 1; i < n; ++i) {
    if (!(times[i] > times[i - 1])) throw std::invalid_argument("CubicSpline: times must increase");
  }
  // Knots: t0, (t0+t1)/2, t1, ..., t_{n-2}, (t_{n-2}+t_{n-1})/2, t_{n-1}. With n == 2 the
  // two extra knots split the single interval in three.
  knots_.push_back(times[0]);
  if (n == 2) {
    knots_.push_back(times[0] + (times[1] - times[0]) / 3);
    knots_.push_back(times[0] + 2 * (times[1] - times[0]) / 3);
  } else {
    knots_.push_back(0.5 * (times[0] + times[1]));
    for (int i = 1; i < n - 1; ++i) knots_.push_back(times[i]);
    knots_.push_back(0.5 * (times[n - 2] + times[n - 1]));
  }
  knots_.push_back(times[n - 1]);
  const int k = static_cast<int>(knots_.size());  // n + 2

  // Unknowns: M_0..M_{k-1} (second derivatives), then q_1 and q_{k-2} (the extra knots' values).
  const int unknowns = k + 2;
  const int qa = k, qb = k + 1;
  std::vector<double> known(k, 0.0);  // knot values, 0 at the extra knots (they are unknowns)
  known[0] = values[0];
  for (int i = 2; i < k - 2; ++i) known[i] = values[i - 1];
  known[k - 1] = values[n - 1];
  auto is_extra = [&](int i) { return i == 1 || i == k - 2; };
  auto extra_col = [&](int i) { return i == 1 ? qa : qb; };

  std::vector<Eigen::Triplet<double>> a;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(unknowns);
  int row = 0;
  // Adds coef * q_i to the left side (unknown) or moves it to the right side (known).
  auto add_value = [&](int r, int i, double coef) {
    if (is_extra(i)) {
      a.emplace_back(r, extra_col(i), coef);
    } else {
      b[r] -= coef * known[i];
    }
  };
  auto h = [&](int i) { return knots_[i + 1] - knots_[i]; };
  // C2 continuity at interior knots:
  // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (q_{i+1}-q_i)/h_i - 6
  // (q_i-q_{i-1})/h_{i-1}
  for (int i = 1; i < k - 1; ++i, ++row) {
    a.emplace_back(row, i - 1, h(i - 1));
    a.emplace_back(row, i, 2 * (h(i - 1) + h(i)));
    a.emplace_back(row, i + 1, h(i));
    add_value(row, i + 1, -6 / h(i));
    add_value(row, i, 6 / h(i) + 6 / h(i - 1));
    add_value(row, i - 1, -6 / h(i - 1));
  }
  // Zero acceleration at both ends.
  a.emplace_back(row++, 0, 1.0);
  a.emplace_back(row++, k - 1, 1.0);
  // Zero velocity at the start: (q_1 - q_0)/h_0 - h_0 (2 M_0 + M_1)/6 = 0.
  a.emplace_back(row, 0, -h(0) / 3);
  a.emplace_back(row, 1, -h(0) / 6);
  add_value(row, 1, 1 / h(0));
  add_value(row, 0, -1 / h(0));
  ++row;
  // Zero velocity at the end: (q_{k-1} - q_{k-2})/h + h (M_{k-2} + 2 M_{k-1})/6 = 0.
  const double he = h(k - 2);
  a.emplace_back(row, k - 2, he / 6);
  a.emplace_back(row, k - 1, he / 3);
  add_value(row, k - 1, 1 / he);
  add_value(row, k - 2, -1 / he);
  ++row;

  Eigen::SparseMatrix<double> m(unknowns, unknowns);
  m.setFromTriplets(a.begin(), a.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(m);
  if (lu.info() != Eigen::Success) throw std::runtime_error("CubicSpline: singular system");
  const Eigen::VectorXd x = lu.solve(b);
  second_.assign(x.data(), x.data() + k);
  values_ = known;
  values_[1] = x[qa];
  values_[k - 2] = x[qb];
}

double CubicSpline::Eval(double t, int order) const {
  t = std::clamp(t, knots_.front(), knots_.back());
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t);
  const int i =
      std::clamp(static_cast<int>(it - knots_.begin()) - 1, 0, static_cast<int>(knots_.size()) - 2);
  const double h = knots_[i + 1] - knots_[i];
  const double a = knots_[i + 1] - t, b = t - knots_[i];
  const double m0 = second_[i], m1 = second_[i + 1], q0 = values_[i], q1 = values_[i + 1];
  switch (order) {
    case 0:
      return m0 * a * a * a / (6 * h) + m1 * b * b * b / (6 * h) + (q0 / h - m0 * h / 6) * a +
             (q1 / h - m1 * h / 6) * b;
    case 1:
      return -m0 * a * a / (2 * h) + m1 * b * b / (2 * h) - (q0 / h - m0 * h / 6) +
             (q1 / h - m1 * h / 6);
    default:
      return m0 * a / h + m1 * b / h;
  }
}

}  // namespace mcdpr
