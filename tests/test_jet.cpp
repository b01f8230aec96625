// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "finite_difference.h"
#include "mcdpr/autodiff/jet.h"

namespace mcdpr {
namespace {

template <class T>
T Sample(const T& x, const T& y, const T& z) {
  using std::sqrt;
  return sqrt(x * x + y * z + 3.0) / (1.0 + y * y) - 2.0 * z * x + 1.5 / (x + 4.0) +
         ad::SmoothPositivePart(y - z, 1e-2);
}

TEST(Jet, GradientAndHessianMatchFiniteDifferences) {
  const Eigen::Vector3d x0(0.7, -0.3, 1.1);
  auto f = [](const Eigen::VectorXd& v) { return Sample(v[0], v[1], v[2]); };
  using J1 = ad::Jet1<3>;
  using J2 = ad::Jet2<3>;
  const J1 r1 = Sample(J1::Variable(x0[0], 0), J1::Variable(x0[1], 1), J1::Variable(x0[2], 2));
  const J2 r2 = Sample(J2::Variable(x0[0], 0), J2::Variable(x0[1], 1), J2::Variable(x0[2], 2));
  const Eigen::VectorXd g = testing::CentralGradient(f, x0);
  EXPECT_NEAR(r1.a, f(x0), 1e-15);
  EXPECT_NEAR(r2.a, f(x0), 1e-15);
  EXPECT_LT((r1.g - g).norm(), 1e-7);
  EXPECT_LT((r2.g - r1.g).norm(), 1e-14);
  for (int i = 0; i < 3; ++i) {
    auto gi = [&](const Eigen::VectorXd& v) {
      return Sample(J1::Variable(v[0], 0), J1::Variable(v[1], 1), J1::Variable(v[2], 2)).g[i];
    };
    EXPECT_LT((r2.HessianMatrix().row(i).transpose() - testing::CentralGradient(gi, x0)).norm(),
              1e-7);
  }
}

TEST(Jet, SmoothPositivePartIsConservative) {
  for (double c = -2; c <= 2; c += 0.01) {
    const double v = ad::SmoothPositivePart(c, 1e-3);
    EXPECT_LE(v, std::max(c, 0.0) + 1e-15);
    EXPECT_GE(v, std::max(c, 0.0) - 0.5e-3);
  }
}

}  // namespace
}  // namespace mcdpr
