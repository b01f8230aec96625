#include "mcdpr/planning/initial_guess.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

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

// The key pose at a waypoint: best of the two-node solves from several turned formations.
Eigen::VectorXd KeyPose(const Scenario& s, const WrenchModel& model, const NlpSolver& solver,
                        const SolverOptions& options, const Eigen::VectorXd& previous,
                        const Eigen::Vector3d& platform, int steps) {
  TranscriptionSpec spec;
  spec.num_nodes = 2;
  spec.dt = 1.0;
  spec.start = previous;
  spec.platform_fixed = {{1, platform}};
  spec.max_speed_platform = spec.max_speed_base = nlp::kInfinity;
  spec.weight_margin = s.planner.weight_capacity_margin;
  spec.weight_base_motion = s.planner.weight_base_motion / std::max(1, steps);
  TranscriptionLayout layout;
  const auto problem = BuildTranscription(s, model, spec, &layout);
  Eigen::VectorXd best = CarriedFormation(previous, platform, 0.0);
  double best_objective = std::numeric_limits<double>::infinity();
  for (double degrees : {0.0, 45.0, -45.0, 90.0, -90.0, 180.0}) {
    const Eigen::VectorXd guess = CarriedFormation(previous, platform, degrees * M_PI / 180);
    FillInitialPoint(s, model, layout, {previous, guess}, spec.dt, problem->initial_point());
    const SolverResult r = solver(*problem, options);
    if (Converged(r.status) && r.objective < best_objective) {
      best_objective = r.objective;
      best = NodesOf(layout, r.x.data(), previous)[1];
    }
  }
  return best;
}

}  // namespace

InitialGuess StraightFormationGuess(const Scenario& s) {
  const std::vector<Eigen::Vector3d> platform = PlatformPath(s);
  const Eigen::VectorXd start = StartState(s);
  InitialGuess guess{{}, "straight formation"};
  for (const Eigen::Vector3d& p : platform) guess.nodes.push_back(CarriedFormation(start, p, 0.0));
  return guess;
}

InitialGuess RoutedGuess(const Scenario& s, const WrenchModel& model, const NlpSolver& solver,
                         const SolverOptions& options) {
  InitialGuess guess = StraightFormationGuess(s);
  guess.method = "routed: key poses at the waypoints, bases on shortest grid paths";
  const int p = s.robot.num_bases();
  std::vector<OccupancyGrid> grids;
  for (int j = 0; j < p; ++j) {
    grids.emplace_back(
        s.environment.floor_min, s.environment.floor_max,
        MakeKeepOutRegions(s.environment, Inflation(s.robot.bases[j], s.environment)),
        RouteResolution(s.environment));
  }
  const auto keys = KeyNodes(s);
  Eigen::VectorXd previous = StartState(s);
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const int n0 = keys[k - 1].first, n1 = keys[k].first;
    const Eigen::VectorXd key =
        KeyPose(s, model, solver, options, previous, keys[k].second, n1 - n0);
    for (int j = 0; j < p; ++j) {
      const Eigen::Vector2d a = Config::BaseOf(previous, j), b = Config::BaseOf(key, j);
      const auto route = grids[j].ShortestPath(a, b);
      const std::vector<Eigen::Vector2d> points =
          ResampleByArcLength(route ? *route : std::vector<Eigen::Vector2d>{a, b}, n1 - n0 + 1);
      for (int i = n0; i <= n1; ++i) Config::BaseOf(guess.nodes[i], j) = points[i - n0];
    }
    previous = key;
  }
  for (int i = keys.back().first + 1; i < s.task.steps; ++i) {
    guess.nodes[i].tail(Config::Size(p) - Config::kPlatformSize) =
        previous.tail(Config::Size(p) - Config::kPlatformSize);
  }
  return guess;
}

}  // namespace mcdpr
