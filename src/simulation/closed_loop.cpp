// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/simulation/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr::sim {

DriveState MeasuredState(const SimulationSample& m, const DriveState& commanded) {
  DriveState out = commanded;
  out.config.head<3>() = m.platform;
  out.rates.platform_velocity = m.velocity;
  for (std::size_t j = 0; j < m.bases.size(); ++j) {
    const int b = Config::Base(static_cast<int>(j));
    const double planned = commanded.config[Config::Heading(static_cast<int>(j))];
    out.config.segment<2>(b) = m.bases[j].position;
    out.config[Config::Heading(static_cast<int>(j))] =
        planned + std::remainder(m.bases[j].heading - planned, 2 * M_PI);
    out.rates.wheels[j].left = m.bases[j].wheel_left;
    out.rates.wheels[j].right = m.bases[j].wheel_right;
  }
  return out;
}

ValidationIssues ValidateClosedLoop(const ReplannerOptions& replanner, double rate) {
  ValidationIssues out = replanner.Validate();
  const double every = replanner.period_s * rate;
  if (!(rate > 0) || std::abs(every - std::round(every)) > 1e-6 || std::round(every) < 1)
    out.push_back({"period_s", "must be a whole number of samples"});
  return out;
}

std::vector<std::string> Failures(const Scenario& world, const ClosedLoopResult& loop) {
  std::vector<std::string> out = Failures(world, loop.simulation.summary);
  if (loop.stopped) out.push_back("a replan stopped the robot: the task was not completed");
  return out;
}

ReplanSummary Summarize(const std::vector<ReplanRecord>& replans) {
  ReplanSummary s;
  std::vector<double> times;
  std::vector<int> iterations;
  for (const ReplanRecord& r : replans) {
    ++s.count;
    s.replanned += r.outcome == ReplanOutcome::kReplanned;
    s.kept += r.outcome == ReplanOutcome::kKeptPrevious;
    s.stopping += r.outcome == ReplanOutcome::kStopping;
    times.push_back(r.solve_time_s);
    iterations.push_back(r.iterations);
  }
  if (times.empty()) return s;
  std::sort(times.begin(), times.end());
  std::sort(iterations.begin(), iterations.end());
  s.median_s = times[times.size() / 2];
  s.worst_s = times.back();
  s.median_iterations = iterations[iterations.size() / 2];
  s.worst_iterations = iterations.back();
  return s;
}

ClosedLoopResult SimulateClosedLoop(const Scenario& scenario, const Plan& plan,
                                    const std::vector<MovingObstacle>& actual, NlpSolver solver,
                                    const ReplannerOptions& replanner_options, double rate,
                                    const SimulationOptions& options) {
  if (const ValidationIssues bad = ValidateClosedLoop(replanner_options, rate); !bad.empty())
    throw std::invalid_argument("closed loop: " + FirstIssue(bad));
  const long period = std::lround(replanner_options.period_s * rate);
  Replanner replanner(scenario, plan, std::move(solver), replanner_options);
  Scenario world = scenario;
  world.environment.moving_obstacles = actual;
  const WrenchModel model = WrenchModelOf(scenario);
  ClosedLoopResult out;
  std::vector<MotionSample> samples = replanner.motion().Sample(rate);
  std::vector<CommandSample> commands = MakeCommands(scenario, model, samples, BaseMotion::kDrive);
  SimulationOptions o = options;
  o.base_motion = BaseMotion::kDrive;
  o.revise = [&](std::size_t k,
                 const SimulationSample& measured) -> std::optional<SimulationOptions::Revision> {
    if (k % period != 0 || replanner.motion().stopped()) return std::nullopt;
    const double t = static_cast<double>(k) / rate;
    if (t >= replanner.motion().duration() - 1e-9) return std::nullopt;
    std::vector<MovingObstacle> seen;
    const double span = replanner_options.horizon_s + replanner_options.period_s;
    for (const MovingObstacle& o : actual) seen.push_back(ConstantVelocityPrediction(o, t, span));
    out.replans.push_back(
        replanner.Replan(t, MeasuredState(measured, replanner.motion().StateAt(t)), seen));
    if (out.replans.back().outcome == ReplanOutcome::kKeptPrevious) return std::nullopt;
    SimulationOptions::Revision r;
    r.samples = replanner.motion().Sample(rate, t);
    r.commands = MakeCommands(scenario, model, r.samples, BaseMotion::kDrive);
    return r;
  };
  out.simulation = Simulate(world, samples, commands, o);
  out.samples = replanner.motion().Sample(rate);
  out.commands = MakeCommands(scenario, model, out.samples, BaseMotion::kDrive);
  out.stopped = replanner.motion().stopped();
  return out;
}

}  // namespace mcdpr::sim
