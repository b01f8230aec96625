// SPDX-License-Identifier: BSD-3-Clause
// The transcription NLP: every block's exact derivatives against finite differences, and the
// sparsity patterns they declare.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "examples.h"
#include "mcdpr/model/resample.h"
#include "mcdpr/model/validation.h"
#include "mcdpr/planning/drive_transcription.h"
#include "mcdpr/planning/initial_guess.h"
#include "mcdpr/planning/transcription.h"
#include "mcdpr/planning/transcription_planner.h"
#include "nlp_check.h"
#include "test_robots.h"

namespace mcdpr {
namespace {

Scenario Small(const std::string& file, const Eigen::Vector3d& disturbance) {
  Scenario s = testing::LoadExample(file);
  s = Resampled(s, 6);
  s.task.disturbance = disturbance;
  return s;
}

struct Built {
  Scenario scenario;
  WrenchModel model;
  TranscriptionLayout layout;
  std::unique_ptr<nlp::Problem> problem;
  std::vector<double> x;
};

Built Build(const Scenario& s) {
  Built b{s,
          WrenchModel(s.robot, MakeRequiredWrenchSet(s.robot.platform_mass, s.robot.gravity,
                                                     s.task.disturbance)),
          {},
          nullptr,
          {}};
  b.problem = BuildTranscription(s, b.model, TaskSpec(s), &b.layout);
  b.x.assign(b.problem->initial_point().begin(), b.problem->initial_point().end());
  FillInitialPoint(s, b.model, b.layout, StraightFormationGuess(s).nodes, s.task.dt, b.x);
  // Move off the guess so no derivative is checked at a special point.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (double& v : b.x) v += jitter(rng);
  return b;
}

class EveryBlock : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryBlock, DerivativesMatchFiniteDifferencesAndPattern) {
  for (const Eigen::Vector3d& disturbance :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 0.3, 1)}) {
    const Built b = Build(testing::WithCrossingObstacles(Small(GetParam(), disturbance)));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> weight(-1.0, 1.0);
    int checked = 0;
    for (const auto* list : {&b.problem->constraints(), &b.problem->costs()}) {
      for (const auto& c : *list) {
        std::vector<double> w(c->rows());
        for (double& v : w) v = weight(rng);
        const testing::DerivativeReport r = testing::CheckDerivatives(*c, b.x, w);
        EXPECT_LT(r.jacobian_error, 1e-6) << c->name();
        EXPECT_LT(r.hessian_error, 1e-5) << c->name();
        EXPECT_EQ(r.outside_pattern, 0) << c->name();
        ++checked;
      }
    }
    EXPECT_EQ(checked, 9);  // 7 constraint blocks (moving_clearance included) and 2 cost terms
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, EveryBlock,
                         ::testing::Values("mopick_scenario1.yaml", "mopick_scenario2.yaml"));

// g = x0 x1 with a deliberately broken derivative: twice the true d/dx0, or the x1 entry left
// out of the pattern. The checker must catch both.
class BrokenBlock : public nlp::Component {
 public:
  explicit BrokenBlock(bool drop_entry) : Component("broken", 1), drop_(drop_entry) {}
  void Bounds(std::span<double> lo, std::span<double> hi) const override { lo[0] = -1, hi[0] = 1; }
  void Values(std::span<const double> x, std::span<double> out) const override {
    out[0] = x[0] * x[1];
  }
  int JacobianNonzeros() const override { return drop_ ? 1 : 2; }
  void JacobianStructure(std::span<int> rows, std::span<int> cols) const override {
    rows[0] = 0, cols[0] = 0;
    if (!drop_) rows[1] = 0, cols[1] = 1;
  }
  void JacobianValues(std::span<const double> x, std::span<double> v) const override {
    v[0] = drop_ ? x[1] : 2 * x[1];
    if (!drop_) v[1] = x[0];
  }
  int HessianNonzeros() const override { return 1; }
  void HessianStructure(std::span<int> rows, std::span<int> cols) const override {
    rows[0] = 1, cols[0] = 0;
  }
  void HessianValues(std::span<const double>, std::span<const double> w,
                     std::span<double> v) const override {
    v[0] = w[0];
  }

 private:
  bool drop_;
};

TEST(DerivativeChecker, CatchesAWrongJacobian) {
  const testing::DerivativeReport r =
      testing::CheckDerivatives(BrokenBlock(false), {0.7, 1.3, 2.0}, {1.0});
  EXPECT_GT(r.jacobian_error, 0.1);
}

TEST(DerivativeChecker, CatchesAnEntryOutsideThePattern) {
  const testing::DerivativeReport r =
      testing::CheckDerivatives(BrokenBlock(true), {0.7, 1.3, 2.0}, {1.0});
  EXPECT_GT(r.outside_pattern, 0);
}

TEST(Transcription, HessianEntriesAreMergedAndLowerTriangular) {
  const Built b = Build(Small("mopick_scenario1.yaml", Eigen::Vector3d::Zero()));
  const int nnz = b.problem->HessianNonzeros();
  std::vector<int> rows(nnz), cols(nnz);
  b.problem->HessianStructure(rows, cols);
  std::set<std::pair<int, int>> unique;
  for (int k = 0; k < nnz; ++k) {
    EXPECT_GE(rows[k], cols[k]);
    unique.insert({rows[k], cols[k]});
  }
  EXPECT_EQ(static_cast<int>(unique.size()), nnz);
}

}  // namespace
TEST(Transcription, SizeIsMeasuredExactlyAndAnOversizedTaskIsRefused) {
  for (const char* file : {"mopick_scenario1.yaml", "mopick_scenario2.yaml"}) {
    const Scenario s = testing::LoadExample(file);
    const WrenchModel model = WrenchModelOf(s);
    TranscriptionLayout layout;
    const auto nlp = BuildTranscription(s, model, TaskSpec(s), &layout);
    const TranscriptionSize size = MeasureTranscription(MakeRobotModel(s), Formulation::kPaper);
    EXPECT_EQ(size.variables, nlp->num_variables()) << file;
    EXPECT_EQ(size.constraints, nlp->num_constraints()) << file;
    EXPECT_EQ(size.jacobian_nonzeros, nlp->JacobianNonzeros()) << file;
    EXPECT_EQ(size.hessian_nonzeros, nlp->HessianNonzeros()) << file;
    EXPECT_FALSE(TranscriptionRefusal(MakeRobotModel(s)).has_value()) << file;
    // The drive formulation's NLP, measured the same way.
    DriveLayout drive;
    const auto driven = BuildDriveTranscription(s, model, TaskSpec(s), &drive);
    const TranscriptionSize drive_size =
        MeasureTranscription(MakeRobotModel(s), Formulation::kDrive);
    EXPECT_EQ(drive_size.variables, driven->num_variables()) << file;
    EXPECT_EQ(drive_size.constraints, driven->num_constraints()) << file;
    EXPECT_EQ(drive_size.jacobian_nonzeros, driven->JacobianNonzeros()) << file;
    EXPECT_EQ(drive_size.hessian_nonzeros, driven->HessianNonzeros()) << file;
  }
  const Scenario s1 = testing::LoadExample("mopick_scenario1.yaml");
  const Scenario eight = Resampled(testing::WithRingOfBases(s1, 8, 1.0), kMaxSteps, 0);
  const std::optional<Refusal> large = TranscriptionRefusal(MakeRobotModel(eight));
  ASSERT_TRUE(large.has_value());
  EXPECT_EQ(large->reason, RefusalReason::kTooLarge);
  EXPECT_NE(large->message.find("Jacobian nonzeros, above the limit of 5000000"), std::string::npos)
      << large->message;
  const std::optional<Refusal> many =
      TranscriptionRefusal(MakeRobotModel(testing::WithRingOfBases(s1, 9, 1.0)));
  ASSERT_TRUE(many.has_value());
  EXPECT_EQ(many->reason, RefusalReason::kTooManyBases);
  EXPECT_NE(many->message.find("at most 8"), std::string::npos) << many->message;
}

}  // namespace mcdpr
