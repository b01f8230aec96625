// SPDX-License-Identifier: BSD-3-Clause
// The NLP assembly refuses malformed blocks and bounds with a message naming them; the Element
// concept rejects a type that lacks a member; MCDPR_THROW_UNLESS shows the offending values; an
// evaluation spread over threads gives the same numbers bit for bit.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mcdpr/common/throw.h"
#include "mcdpr/nlp/element_component.h"
#include "mcdpr/nlp/parallel.h"
#include "mcdpr/nlp/problem.h"

namespace mcdpr {
namespace {

// One row whose Jacobian and Hessian patterns are given, to break them one way at a time.
using Pattern = std::vector<std::pair<int, int>>;

// Writes a pattern's (row, column) pairs into the two spans.
void Write(const Pattern& pattern, std::span<int> rows, std::span<int> cols) {
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    rows[k] = pattern[k].first;
    cols[k] = pattern[k].second;
  }
}

// Rows whose Jacobian and Hessian patterns are given, to break them one way at a time; every
// value is zero.
class PatternBlock : public nlp::Component {
 public:
  PatternBlock(int rows, Pattern jacobian, Pattern hessian)
      : Component("pattern", rows), jacobian_(std::move(jacobian)), hessian_(std::move(hessian)) {}
  void Bounds(std::span<double> lo, std::span<double> hi) const override {
    std::fill(lo.begin(), lo.end(), 0.0);
    std::fill(hi.begin(), hi.end(), 0.0);
  }
  void Values(std::span<const double>, std::span<double> out) const override {
    std::fill(out.begin(), out.end(), 0.0);
  }
  int JacobianNonzeros() const override { return static_cast<int>(jacobian_.size()); }
  void JacobianStructure(std::span<int> rows, std::span<int> cols) const override {
    Write(jacobian_, rows, cols);
  }
  void JacobianValues(std::span<const double> x, std::span<double> values) const override {
    Values(x, values);
  }
  int HessianNonzeros() const override { return static_cast<int>(hessian_.size()); }
  void HessianStructure(std::span<int> rows, std::span<int> cols) const override {
    Write(hessian_, rows, cols);
  }
  void HessianValues(std::span<const double> x, std::span<const double>,
                     std::span<double> values) const override {
    Values(x, values);
  }

 private:
  Pattern jacobian_, hessian_;
};

std::string RefusalOf(int rows, Pattern jacobian, Pattern hessian, bool as_cost = false) {
  nlp::Problem problem;
  problem.AddVariables("x", 3);
  auto block = std::make_unique<PatternBlock>(rows, std::move(jacobian), std::move(hessian));
  try {
    if (as_cost) {
      problem.AddCost(std::move(block));
    } else {
      problem.AddConstraint(std::move(block));
    }
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Problem, AcceptsAWellFormedBlock) {
  EXPECT_EQ(RefusalOf(2, {{0, 0}, {1, 2}}, {{2, 0}, {1, 1}}), "");
}

TEST(Problem, RefusesAJacobianColumnOutOfRangeNamingTheBlock) {
  EXPECT_EQ(RefusalOf(1, {{0, 0}, {0, 3}}, {}),
            "constraint block 'pattern': Jacobian entry 1 is in column 3, outside the 3 "
            "variables");
  EXPECT_NE(RefusalOf(1, {{0, -1}}, {}).find("column -1"), std::string::npos);
}

TEST(Problem, RefusesAnUpperTriangleHessianEntry) {
  EXPECT_EQ(RefusalOf(1, {{0, 0}}, {{0, 2}}),
            "constraint block 'pattern': Hessian entry 0 at (0, 2) is above the diagonal (the "
            "lower triangle is expected)");
  EXPECT_NE(RefusalOf(1, {{0, 0}}, {{5, 0}}).find("outside the 3 variables"), std::string::npos);
}

TEST(Problem, RefusesASizeMismatch) {
  // A block of one row that fills a second one.
  EXPECT_EQ(RefusalOf(1, {{1, 0}}, {}),
            "constraint block 'pattern': Jacobian entry 0 is in row 1, outside its 1 rows");
  // A cost term is one row.
  EXPECT_EQ(RefusalOf(2, {{0, 0}}, {}, true), "cost term 'pattern': has 2 rows, not 1");
  nlp::Problem problem;
  EXPECT_THROW(problem.AddVariables("negative", -1), std::invalid_argument);
}

TEST(Problem, VariableSetsOwnTheirBounds) {
  nlp::Problem problem;
  const int a = problem.AddVariables("a", 2), b = problem.AddVariables("b", 3);
  problem.SetBounds(b + 1, -1, 2);
  problem.Fix(a, 0.5);
  EXPECT_EQ(problem.variable_sets()[1].lower()[1], -1);
  EXPECT_EQ(problem.variable_sets()[1].upper()[1], 2);
  EXPECT_EQ(problem.lower(a), 0.5);
  EXPECT_EQ(problem.upper(a + 1), nlp::kInfinity);
  std::vector<double> lo(5), hi(5);
  problem.VariableBounds(lo, hi);
  EXPECT_EQ(lo, (std::vector<double>{0.5, -nlp::kInfinity, -nlp::kInfinity, -1, -nlp::kInfinity}));
  EXPECT_EQ(problem.initial_point().size(), 5u);
  // Out of range, NaN, inverted: refused with the values.
  try {
    problem.SetBounds(5, 0, 1);
    ADD_FAILURE() << "index 5 of 5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("v = 5, num_variables() = 5"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(problem.SetBounds(0, std::numeric_limits<double>::quiet_NaN(), 1),
               std::invalid_argument);
  EXPECT_THROW(problem.SetBounds(0, 2, 1), std::invalid_argument);
}

int Checked(int size, int limit) {
  MCDPR_THROW_UNLESS(size <= limit, size, limit);
  return size;
}

TEST(ThrowUnless, NamesTheFunctionTheConditionAndTheValues) {
  EXPECT_EQ(Checked(3, 4), 3);
  try {
    Checked(7, 4);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "Checked: size <= limit failed (size = 7, limit = 4)");
  }
}

// What every element below shares: one variable, one row.
struct OneVariable {
  static constexpr int kVars = 1;
  int num_elements() const { return 1; }
  int rows_per_element() const { return 1; }
  void Variables(int, int* index) const { index[0] = 0; }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = *hi = 0; }
};

struct GoodElement : OneVariable {
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    out[0] = v[0] * v[0];
  }
  std::string Label(int, int) const { return "good"; }
};

struct NoLabel : OneVariable {
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    out[0] = v[0];
  }
};

struct DoubleOnly : OneVariable {  // evaluates in double only: no derivatives could follow
  void Evaluate(int, const double* v, double* out) const { out[0] = v[0]; }
  std::string Label(int, int) const { return "double"; }
};

TEST(ElementConcept, AcceptsAnElementAndRejectsIncompleteOnes) {
  static_assert(nlp::ComponentElement<GoodElement>);
  static_assert(!nlp::ComponentElement<NoLabel>);
  static_assert(!nlp::ComponentElement<DoubleOnly>);
  static_assert(!nlp::ComponentElement<int>);
  nlp::ElementComponent<GoodElement> block("good", GoodElement{});
  EXPECT_EQ(block.HessianNonzeros(), 1);
}

// Two smooth rows over three neighbouring variables, shifted by `shift` so that blocks differ and
// their Hessian entries overlap (summed into shared places).
struct Wave {
  static constexpr int kVars = 3;
  static constexpr int kMaxRows = 2;
  int elements = 0, shift = 0, variables = 1;
  int num_elements() const { return elements; }
  int rows_per_element() const { return 2; }
  void Variables(int e, int* index) const {
    for (int k = 0; k < 3; ++k) index[k] = (e + shift + k) % variables;
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = -1, *hi = 1; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    using std::cos, std::sin;
    out[0] = sin(v[0] * v[1] + 0.1 * e) + v[2] * v[2] * v[0];
    out[1] = cos(v[2] - v[0]) * v[1] + 0.3 * v[0] * v[0] * v[0];
  }
  std::string Label(int, int) const { return "wave"; }
};

nlp::Problem WaveProblem(int elements, int blocks) {
  nlp::Problem problem;
  problem.AddVariables("x", elements + 2);
  for (int b = 0; b < blocks; ++b) {
    problem.AddConstraint(std::make_unique<nlp::ElementComponent<Wave>>(
        "wave" + std::to_string(b), Wave{elements + 5 * b, b, elements + 2}));
  }
  problem.AddCost(std::make_unique<nlp::ElementComponent<Wave>>(
      "cost", Wave{elements, 1, elements + 2}, nlp::Sum::kYes));
  return problem;
}

// An element with more rows than its kMaxRows (its evaluations' fixed buffers) is refused when the
// block is made, naming the block and both counts.
struct TooManyRows : Wave {
  int rows_per_element() const { return 3; }
};

TEST(ElementComponent, AnElementWithMoreRowsThanItsBuffersIsRefused) {
  try {
    nlp::ElementComponent<TooManyRows> block("too_many", TooManyRows{});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("too_many"), std::string::npos) << message;
    EXPECT_NE(message.find("rows_per_element_ = 3"), std::string::npos) << message;
    EXPECT_NE(message.find("kMaxRows = 2"), std::string::npos) << message;
  }
}

// Every evaluation entry point checks its spans against the problem's sizes before it writes.
TEST(ProblemEvaluation, SpansOfTheWrongSizeAreRefusedWithTheirSizes) {
  const nlp::Problem problem = WaveProblem(4, 2);
  const int n = problem.num_variables(), m = problem.num_constraints();
  std::vector<double> x(n, 0.3), short_x(n - 1, 0.3), g(m), long_g(m + 1);
  std::vector<double> jacobian(problem.JacobianNonzeros()), hessian(problem.HessianNonzeros());
  std::vector<double> multipliers(m, 1.0), gradient(n);
  EXPECT_NO_THROW(problem.Constraints(x, g));
  const auto refused = [](const std::function<void()>& call, const std::string& shown) {
    try {
      call();
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(shown), std::string::npos) << e.what();
    }
  };
  refused([&] { problem.Constraints(short_x, g); }, "x.size() = " + std::to_string(n - 1));
  refused([&] { problem.Constraints(x, long_g); }, "g.size() = " + std::to_string(m + 1));
  refused([&] { problem.Objective(short_x); }, "x.size()");
  refused([&] { problem.ObjectiveGradient(x, std::span(gradient).first(n - 1)); },
          "gradient.size()");
  refused([&] { problem.JacobianValues(x, std::span(jacobian).first(jacobian.size() - 1)); },
          "values.size()");
  refused([&] { problem.HessianValues(x, 1.0, std::span(multipliers).first(m - 1), hessian); },
          "multipliers.size()");
  std::vector<int> rows(problem.JacobianNonzeros() + 1), cols(rows.size());
  refused([&] { problem.JacobianStructure(rows, cols); }, "rows.size()");
}

struct Evaluation {
  std::vector<double> g, jacobian, hessian;
};

Evaluation Evaluate(const nlp::Problem& problem, std::span<const double> x, double weight) {
  Evaluation r;
  r.g.resize(problem.num_constraints());
  r.jacobian.resize(problem.JacobianNonzeros());
  r.hessian.resize(problem.HessianNonzeros());
  std::vector<double> multipliers(problem.num_constraints());
  for (std::size_t k = 0; k < multipliers.size(); ++k)
    multipliers[k] = std::sin(1.7 * static_cast<double>(k) + weight);
  problem.Constraints(x, r.g);
  problem.JacobianValues(x, r.jacobian);
  problem.HessianValues(x, weight, multipliers, r.hessian);
  return r;
}

TEST(ParallelEvaluation, GivesTheSameNumbersBitForBitOnAnyThreads) {
  const int elements = 40;
  nlp::Problem problem = WaveProblem(elements, 9);
  std::vector<double> x(problem.num_variables());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = 0.3 * std::cos(static_cast<double>(k));
  const Evaluation serial = Evaluate(problem, x, 0.7);
  // Overlapping blocks make the Hessian's summation order matter: one at a time and with
  // partial sums differ at rounding level, so equality here is the order's.
  for (int threads : {2, 3, 8}) {
    problem.set_block_runner(nlp::ThreadedBlockRunner(threads));
    for (int repeat = 0; repeat < 20; ++repeat) {
      const Evaluation parallel = Evaluate(problem, x, 0.7);
      ASSERT_EQ(parallel.g, serial.g) << threads;
      ASSERT_EQ(parallel.jacobian, serial.jacobian) << threads;
      ASSERT_EQ(parallel.hessian, serial.hessian) << threads;
    }
  }
  EXPECT_FALSE(nlp::ThreadedBlockRunner(1));  // one thread: the blocks in order, no arena
}

TEST(ParallelEvaluation, RunsEveryBlockOnceAndPassesABlocksExceptionOn) {
  const nlp::BlockRunner runner = nlp::ThreadedBlockRunner(2);
  std::vector<std::atomic<int>> calls(50);
  runner(50, [&](int b) { ++calls[b]; });
  for (int b = 0; b < 50; ++b) EXPECT_EQ(calls[b].load(), 1) << b;
  EXPECT_THROW(runner(10,
                      [](int b) {
                        if (b == 7) throw std::invalid_argument("block 7");
                      }),
               std::invalid_argument);
}

// Under an address-space limit most of 200 workers cannot be started. The runner then works with
// those that could (it deadlocked in the condition variable's destructor before), and with none at
// all it is the caller alone. Run in a child process, so that the limit stays there; an alarm
// turns a deadlock into a failure instead of a hung test. Returns the child's exit code.
[[noreturn]] void RunBlocksUnderAnAddressSpaceLimit() {
  alarm(30);
  std::ifstream statm("/proc/self/statm");
  long pages = 0;
  statm >> pages;
  // Room for a few 8 MiB thread stacks, not for 200.
  const rlim_t limit = static_cast<rlim_t>(pages) * sysconf(_SC_PAGESIZE) + (64L << 20);
  const rlimit as{limit, limit};
  if (setrlimit(RLIMIT_AS, &as) != 0) std::_Exit(3);
  for (int repeat = 0; repeat < 3; ++repeat) {
    const nlp::BlockRunner runner = nlp::ThreadedBlockRunner(200);
    std::vector<std::atomic<int>> calls(500);
    runner(500, [&](int b) { ++calls[b]; });
    for (int b = 0; b < 500; ++b) {
      if (calls[b].load() != 1) std::_Exit(4);
    }
  }
  std::_Exit(0);
}

TEST(ParallelEvaluation, WorksWithTheWorkersTheSystemLetsItStart) {
  EXPECT_EXIT(RunBlocksUnderAnAddressSpaceLimit(), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace mcdpr
