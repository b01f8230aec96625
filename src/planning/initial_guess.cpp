// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/initial_guess.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "mcdpr/model/geometry.h"
#include "mcdpr/planning/grid_path.h"
#include "mcdpr/planning/platform_path.h"
#include "mcdpr/planning/transcription.h"

namespace mcdpr {
namespace {

// Grid resolution of the routing, m: fine enough for the gaps between inflated obstacles.
constexpr double kRouteResolution = 0.05;
// At most this many cells a grid (one per base): a floor above 25 m x 25 m is routed on coarser
// cells, so that the grid's size and the time to build it stay bounded (a 10 km floor included).
constexpr double kMaxRouteCells = 250'000;

constexpr double kGuessClearance = 0.05;  // m beyond a moving obstacle's inflated edge

double RouteResolution(const Environment& env) {
  const Eigen::Vector2d extent = env.floor_max - env.floor_min;
  return std::max(kRouteResolution, std::sqrt(extent.x() * extent.y() / kMaxRouteCells));
}

// Bases of `from` turned by `angle` about its platform and carried to `platform`.
Eigen::VectorXd CarriedFormation(const Eigen::VectorXd& from, const Eigen::Vector3d& platform,
                                 double angle) {
  Eigen::VectorXd x = from;
  Config::PlatformOf(x) = platform;
  const Eigen::Rotation2Dd turn(angle);
  for (int j = 0; j < Config::NumBases(from.size()); ++j) {
    Config::BaseOf(x, j) = platform.head<2>() + turn * (Config::BaseOf(from, j) - from.head<2>());
  }
  return x;
}

// The key pose at a waypoint: the rank-th best of the two-node solves from several turned
// formations (the carried formation when none converged).
Eigen::VectorXd KeyPose(const RobotModel& m, const NlpSolver& solver, const SolverOptions& options,
                        const Eigen::VectorXd& previous, const Eigen::Vector3d& platform, int steps,
                        int rank) {
  const Scenario& s = m.scenario;
  const WrenchModel& model = *m.wrench;
  TranscriptionSpec spec;
  spec.keep_out = m.keep_out;
  spec.num_nodes = 2;
  spec.dt = 1.0;
  spec.start = previous;
  spec.platform_fixed = {{1, platform}};
  spec.max_speed_platform = spec.max_speed_base = nlp::kInfinity;
  spec.weight_margin = s.planner.weight_capacity_margin;
  spec.weight_base_motion = s.planner.weight_base_motion / std::max(1, steps);
  TranscriptionLayout layout;
  const auto problem = BuildTranscription(s, model, spec, &layout);
  std::vector<std::pair<double, Eigen::VectorXd>> converged;  // (objective, key pose)
  for (double degrees : {0.0, 45.0, -45.0, 90.0, -90.0, 180.0}) {
    const Eigen::VectorXd guess = CarriedFormation(previous, platform, degrees * M_PI / 180);
    FillInitialPoint(s, model, layout, {previous, guess}, spec.dt, problem->initial_point());
    const SolverResult r = solver(*problem, options);
    if (Converged(r.status))
      converged.emplace_back(r.objective, NodesOf(layout, r.x.data(), previous)[1]);
  }
  if (converged.empty()) return CarriedFormation(previous, platform, 0.0);
  // Equal objectives keep the order of the turns, so that the ranking is deterministic.
  std::stable_sort(converged.begin(), converged.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return converged[std::min<std::size_t>(rank, converged.size() - 1)].second;
}

// A base's route from a to b on its grid, passing `side` of the straight line a-b (through a via
// point beside its middle, half the leg's length away); the straight line when no path exists.
std::vector<Eigen::Vector2d> Route(const OccupancyGrid& grid, const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b, RouteSide side) {
  const double length = (b - a).norm();
  constexpr double kShortLeg = 0.1;  // m: a base that hardly moves has no side to choose
  if (side != RouteSide::kShortest && length > kShortLeg) {
    const Eigen::Vector2d left(-(b - a).y() / length, (b - a).x() / length);
    const Eigen::Vector2d via =
        0.5 * (a + b) + (side == RouteSide::kLeft ? 0.5 : -0.5) * length * left;
    auto first = grid.ShortestPath(a, via);
    const auto second = grid.ShortestPath(via, b);
    if (first && second) {
      first->insert(first->end(), second->begin() + 1, second->end());
      return *first;
    }
  }
  if (auto path = grid.ShortestPath(a, b)) return *path;
  return {a, b};
}

}  // namespace

InitialGuess StraightFormationGuess(const Scenario& s) {
  const std::vector<Eigen::Vector3d> platform = PlatformPath(s);
  const Eigen::VectorXd start = StartState(s);
  InitialGuess guess{{}, "straight formation"};
  for (const Eigen::Vector3d& p : platform) guess.nodes.push_back(CarriedFormation(start, p, 0.0));
  return guess;
}

std::string ToString(RouteSide side) {
  switch (side) {
    case RouteSide::kShortest:
      return "shortest";
    case RouteSide::kLeft:
      return "left";
    case RouteSide::kRight:
      return "right";
  }
  return "?";
}

GuessVariant VariantOfStart(int start) {
  constexpr RouteSide kSides[] = {RouteSide::kShortest, RouteSide::kLeft, RouteSide::kRight};
  return {start / 3, kSides[start % 3]};
}

InitialGuess RoutedGuess(const RobotModel& m, const NlpSolver& solver, const SolverOptions& options,
                         const GuessVariant& variant) {
  const Scenario& s = m.scenario;
  InitialGuess guess = StraightFormationGuess(s);
  guess.method =
      variant.formation_rank == 0 && variant.side == RouteSide::kShortest
          ? "routed: key poses at the waypoints, bases on shortest grid paths"
          : "routed: key poses of formation rank " + std::to_string(variant.formation_rank) +
                ", grid paths " +
                (variant.side == RouteSide::kShortest ? std::string("shortest")
                                                      : "passing " + ToString(variant.side));
  const int p = s.robot.num_bases();
  std::vector<OccupancyGrid> grids;
  for (int j = 0; j < p; ++j) {
    grids.emplace_back(s.environment.floor_min, s.environment.floor_max, m.keep_out->bases[j],
                       RouteResolution(s.environment));
  }
  const auto keys = KeyNodes(s);
  Eigen::VectorXd previous = StartState(s);
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const int n0 = keys[k - 1].first, n1 = keys[k].first;
    const Eigen::VectorXd key =
        KeyPose(m, solver, options, previous, keys[k].second, n1 - n0, variant.formation_rank);
    for (int j = 0; j < p; ++j) {
      const Eigen::Vector2d a = Config::BaseOf(previous, j), b = Config::BaseOf(key, j);
      const std::vector<Eigen::Vector2d> points =
          ResampleByArcLength(Route(grids[j], a, b, variant.side), n1 - n0 + 1);
      for (int i = n0; i <= n1; ++i) Config::BaseOf(guess.nodes[i], j) = points[i - n0];
    }
    previous = key;
  }
  for (int i = keys.back().first + 1; i < s.task.steps; ++i) {
    guess.nodes[i].tail(Config::Size(p) - Config::kPlatformSize) =
        previous.tail(Config::Size(p) - Config::kPlatformSize);
  }
  // The routes know the furniture, not who crosses the floor: a base that the guess puts inside a
  // moving obstacle at the node's time is pushed out past its inflated edge, so that the solve
  // starts where the clearance has a gradient (at the obstacle's centre it has none).
  for (int i = 1; i < s.task.steps; ++i) {
    for (const MovingObstacle& o : s.environment.moving_obstacles) {
      const Eigen::Vector2d c = CenterAt(o, i * s.task.dt);
      for (int j = 0; j < p; ++j) {
        const double reach =
            o.radius + Inflation(s.robot.bases[j], s.environment) + kGuessClearance;
        Eigen::Vector2d d = Config::BaseOf(guess.nodes[i], j) - c;
        if (d.norm() >= reach) continue;
        if (d.norm() < 1e-9) d = Eigen::Vector2d::UnitY();
        Config::BaseOf(guess.nodes[i], j) = c + reach * d.normalized();
      }
    }
  }
  return guess;
}

}  // namespace mcdpr
