// SPDX-License-Identifier: BSD-3-Clause
// Cost of the wrench-feasibility primitives per configuration (4 and 6 cables).
#include <benchmark/benchmark.h>

#include <random>

#include "../tests/test_robots.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/wrench/differentiable.h"
#include "mcdpr/wrench/general_wrench.h"
#include "mcdpr/wrench/traction.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {
namespace {

std::vector<Eigen::VectorXd> Sample(int m, int count) {
  std::mt19937 rng(42);
  std::vector<Eigen::VectorXd> xs;
  for (int i = 0; i < count; ++i) xs.push_back(testing::RandomState(m, rng));
  return xs;
}

WrenchModel Model(int m) {
  const Robot r = testing::RingRobot(m);
  return WrenchModel(r, MakeRequiredWrenchSet(r.platform_mass, r.gravity, Eigen::Vector3d::Zero()));
}

void BM_CapacityMargin(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const WrenchModel model = Model(m);
  const auto xs = Sample(m, 256);
  WrenchWorkspace ws = model.MakeWorkspace();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.CapacityMarginValue(xs[i++ % xs.size()], ws));
  }
}
BENCHMARK(BM_CapacityMargin)->Arg(4)->Arg(6);

// mu of 100 000 configurations of scenario 1's robot in one pass, drawn as
// benchmarks/bench_python.py draws them for the Python module (platform x, y in [1, 2] m, z in
// [0.5, 1.2] m, bases within 1.5 m of it on each axis, any heading); the time per configuration
// is the counter.
void BM_CapacityMarginScenario1Batch(benchmark::State& state) {
  const Scenario s =
      io::LoadScenarioFile(std::string(MCDPR_EXAMPLES_DIR) + "/mopick_scenario1.yaml");
  const WrenchModel model = WrenchModelOf(s);
  constexpr int kCount = 100'000;
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> unit(0, 1);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  std::vector<Eigen::VectorXd> xs(kCount, Eigen::VectorXd::Zero(model.state_size()));
  for (Eigen::VectorXd& x : xs) {
    Config::PlatformOf(x) = Eigen::Vector3d(uniform(1, 2), uniform(1, 2), uniform(0.5, 1.2));
    for (int j = 0; j < s.robot.num_bases(); ++j) {
      Config::BaseOf(x, j) = x.head<2>() + Eigen::Vector2d(uniform(-1.5, 1.5), uniform(-1.5, 1.5));
      x[Config::Heading(j)] = uniform(-M_PI, M_PI);
    }
  }
  WrenchWorkspace ws = model.MakeWorkspace();
  for (auto _ : state) {
    for (const Eigen::VectorXd& x : xs) benchmark::DoNotOptimize(model.CapacityMarginValue(x, ws));
  }
  state.counters["ns_per_configuration"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kCount,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CapacityMarginScenario1Batch)->Unit(benchmark::kMillisecond);

void BM_FullEvaluation(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const WrenchModel model = Model(m);
  const auto xs = Sample(m, 256);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.Evaluate(xs[i++ % xs.size()]));
}
BENCHMARK(BM_FullEvaluation)->Arg(4)->Arg(6);

// The traction of every base of random configurations: at its heading, and over every heading.
// The 6-D margin of the fixed 8-cable robot (examples/fixed_cdpr8.yaml) with its box of
// tensions, at 256 random poses in turn: every 5 of the 8 columns and both sides of their facet.
void BM_GeneralMarginFixedCdpr8(benchmark::State& state) {
  const Scenario s = io::LoadScenarioFile(MCDPR_EXAMPLES_DIR "/fixed_cdpr8.yaml");
  const GeneralWrenchModel model(s);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<GeneralPose> poses;
  for (int k = 0; k < 256; ++k) {
    GeneralPose p = StartPose(s);
    p.position = {0.6 + 2.8 * unit(random), 0.5 + 2.0 * unit(random), 0.6 + 1.3 * unit(random)};
    p.rpy = {0.6 * unit(random) - 0.3, 0.6 * unit(random) - 0.3, 1.2 * unit(random) - 0.6};
    poses.push_back(p);
  }
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.Evaluate(poses[k++ % poses.size()]).margin);
}
BENCHMARK(BM_GeneralMarginFixedCdpr8);

void BM_Traction(benchmark::State& state) {
  const Robot robot = testing::RingRobot(4);
  const WrenchModel model = Model(4);
  std::vector<std::pair<Eigen::VectorXd, PoseEvaluation>> poses;
  for (const Eigen::VectorXd& x : Sample(4, 256)) {
    if (PoseEvaluation e = model.Evaluate(x); e.tension.feasible) poses.emplace_back(x, e);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [x, e] = poses[i++ % poses.size()];
    benchmark::DoNotOptimize(TractionOf(robot, x, e));
  }
  state.counters["feasible_poses"] = static_cast<double>(poses.size());
}
BENCHMARK(BM_Traction)->Unit(benchmark::kMillisecond);

// mu and its gradient: every facet's signed distance with exact first derivatives (forward AD).
template <int M>
void BM_CapacityMarginWithGradient(benchmark::State& state) {
  constexpr int K = Config::Size(M);
  using J = ad::Jet1<K>;
  const WrenchModel model = Model(M);
  const auto xs = Sample(M, 256);
  const Eigen::Vector3d f = model.rws().center;
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& x = xs[i++ % xs.size()];
    J xj[K];
    for (int k = 0; k < K; ++k) xj[k] = J::Variable(x[k], k);
    ad::V3<J> u[M];
    J lo[M], hi[M];
    for (int j = 0; j < M; ++j) {
      u[j] = CableOf(model, xj, j).u;
      lo[j] = J(model.tension_min());
      hi[j] = TensionUpperBound(model, j, u[j], HeadingOf(xj, j));
    }
    auto pos = [](const J& c) { return c.a > 0 ? c : J(0.0); };
    J mu(1e300);
    for (int a = 0; a < M; ++a) {
      for (int b = a + 1; b < M; ++b) {
        for (double sign : {1.0, -1.0}) {
          const J s = FacetSignedDistance(u, lo, hi, M, a, b, sign, f, pos);
          if (s.a < mu.a) mu = s;
        }
      }
    }
    benchmark::DoNotOptimize(mu);
  }
}
BENCHMARK(BM_CapacityMarginWithGradient<4>);
BENCHMARK(BM_CapacityMarginWithGradient<6>);

}  // namespace
}  // namespace mcdpr
