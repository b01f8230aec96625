// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/planning/drive_transcription.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "../common/format.h"
#include "elements/drive_elements.h"
#include "elements/pose_constraints.h"
#include "mcdpr/common/throw.h"

namespace mcdpr {
namespace {

using detail::Block;

// The node whose tightening applies at point q: its own, or for an interior point the nearer
// end of its interval.
int NodeOfPoint(const DriveLayout& l, int q) {
  if (l.IsNode(q)) return q + 1;
  return l.IntervalOf(q) + (l.FractionOf(q) > 0.5 ? 1 : 0);
}

// The check points at the given task times: each inside an interval, apart from the nodes and
// the uniform interior points and from each other, in time order.
std::vector<DriveLayout::CheckPoint> CheckPointsAt(const DriveLayout& l,
                                                   const std::vector<double>& times) {
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  std::vector<DriveLayout::CheckPoint> out;
  constexpr double kApart = 1e-6;  // fraction of an interval: closer points are the same point
  for (const double t : sorted) {
    MCDPR_THROW_UNLESS(std::isfinite(t), t);
    int k = 0;
    while (k + 2 < l.num_nodes && t >= l.NodeTime(k + 1)) ++k;
    const double f = (t - l.NodeTime(k)) / l.Length(k);
    if (f <= kApart || f >= 1 - kApart) continue;
    bool taken = false;
    for (int m = 0; m < l.interior; ++m) taken = taken || std::abs(f - l.Fraction(m)) < kApart;
    if (!out.empty() && out.back().interval == k) taken = taken || f - out.back().fraction < kApart;
    if (!taken) out.push_back({k, f});
  }
  return out;
}

}  // namespace

std::string DriveLayout::PointName(int q) const {
  if (IsNode(q)) return "step " + std::to_string(q + 2);
  const int k = IntervalOf(q);
  return "t = " + detail::FormatNumber(PointTime(q), 4) + " s (steps " + std::to_string(k + 1) +
         "-" + std::to_string(k + 2) + ")";
}

bool GrowsWithCheckPoints(const std::string& part) {
  for (const char* fixed :
       {"platform", "platform_c2", "platform_end_acceleration", "platform_speed", "wheel_bounds"}) {
    if (part == fixed) return false;
  }
  return part.rfind("base ", 0) != 0;  // the base sets are per node
}

namespace {

// Each step below builds one part of the NLP (towr's one Make...Constraint per set).

void CheckDriveInput(const Scenario& s, const TranscriptionSpec& spec) {
  const int p = s.robot.num_bases();
  detail::CheckTranscriptionInput(p, spec);
  for (const std::optional<DriveState>* m : {&spec.start_motion, &spec.end_motion}) {
    if (!*m) continue;
    MCDPR_THROW_UNLESS(
        (*m)->config.size() == Config::Size(p) && static_cast<int>((*m)->rates.wheels.size()) == p,
        (*m)->config.size(), (*m)->rates.wheels.size(), p);
  }
  MCDPR_THROW_UNLESS(
      spec.reference.empty() || static_cast<int>(spec.reference.size()) == spec.num_nodes,
      spec.reference.size(), spec.num_nodes);
  MCDPR_THROW_UNLESS(spec.first_dt >= 0 && std::isfinite(spec.first_dt), spec.first_dt);
}

// The variable sets, and the layout that indexes them.
DriveLayout AddDriveVariables(nlp::Problem& problem, const Scenario& s,
                              const TranscriptionSpec& spec) {
  const int p = s.robot.num_bases(), n = spec.num_nodes;
  DriveLayout l;
  l.num_nodes = n;
  l.num_bases = p;
  l.dt = spec.dt;
  l.start_time = spec.start_time;
  l.first_dt = spec.first_dt;
  l.checks = CheckPointsAt(l, spec.tightening.check_times);
  l.platform = problem.AddVariables("platform", n * DriveLayout::kPlatformPerNode);
  for (const BaseSpec& b : s.robot.bases)
    l.base_sets.push_back(problem.AddVariables("base " + b.name, n * DriveLayout::kBasePerNode));
  const int interior_points = l.num_points() - (n - 1);
  l.interior_configs = problem.AddVariables("interior", interior_points * Config::Size(p));
  l.capacities = problem.AddVariables("capacities", l.num_points() * p);
  l.margins = problem.AddVariables("margins", l.num_points());
  return l;
}

// Configuration component k at point q within the floor (kFloorMargin inside it for a base) and
// platform_z.
void BoundPosition(nlp::Problem& problem, const Scenario& s, const TranscriptionSpec& spec,
                   const DriveLayout& l, int q, int k, int v) {
  const double inside = Config::BaseOfComponent(k) >= 0 ? kFloorMargin : 0.0;
  const auto [low, high] =
      detail::ComponentBounds(s, spec.tightening, NodeOfPoint(l, q), k, inside);
  problem.SetBounds(v, low, high);
}

// The nodes' bounds: a given motion at an end fixes that node's configuration and rates; without
// one, the paper's zero velocity and acceleration at both ends are the platform's and the wheels'
// rest; the start and the waypoints are fixed.
void BoundDriveNodes(nlp::Problem& problem, const Scenario& s, const TranscriptionSpec& spec,
                     const DriveLayout& l) {
  const int p = s.robot.num_bases(), n = spec.num_nodes;
  const Tightening& tight = spec.tightening;
  const auto motion_at = [&](int i) -> const DriveState* {
    if (i == 0 && spec.start_motion) return &*spec.start_motion;
    if (i == n - 1 && spec.end_motion) return &*spec.end_motion;
    return nullptr;
  };
  // A given value, rest at an end, or the symmetric bound.
  const auto rate = [&](int v, const DriveState* given, double value, bool end, double limit) {
    if (given)
      problem.Fix(v, value);
    else if (end)
      problem.Fix(v, 0.0);
    else
      problem.SetBounds(v, -limit, limit);
  };
  for (int i = 0; i < n; ++i) {
    const bool end = i == 0 || i == n - 1;
    const DriveState* given = motion_at(i);
    for (int a = 0; a < 3; ++a) {
      const double vmax =
          spec.max_speed_platform * (tight.speed_scale.empty() ? 1.0 : tight.speed_scale[i][a]);
      rate(l.Velocity(i, a), given, given ? given->rates.platform_velocity[a] : 0.0, end, vmax);
      if (given) {
        problem.Fix(l.Position(i, a), given->config[Config::Platform(a)]);
      } else if (i == 0) {
        problem.Fix(l.Position(i, a), spec.start[Config::Platform(a)]);
      } else {
        BoundPosition(problem, s, spec, l, i - 1, Config::Platform(a), l.Position(i, a));
      }
    }
    for (int j = 0; j < p; ++j) {
      const BaseSpec& b = s.robot.bases[j];
      for (int c = 0; c < 3; ++c) {
        const int k = c < 2 ? Config::Base(j, c) : Config::Heading(j);
        if (given) {
          problem.Fix(l.Pose(i, j, c), given->config[k]);
        } else if (i == 0) {
          problem.Fix(l.Pose(i, j, c), spec.start[k]);
        } else if (c < 2) {
          BoundPosition(problem, s, spec, l, i - 1, k, l.Pose(i, j, c));
        }
      }
      for (int w = 0; w < 4; ++w) {
        double value = 0;
        if (given) {
          const WheelState& ws = given->rates.wheels[j];
          value = std::array{ws.left, ws.right, ws.left_acceleration, ws.right_acceleration}[w];
        }
        rate(l.WheelVar(i, j, DriveLayout::Wheel(w)), given, value, end,
             w < 2 ? b.max_wheel_speed : b.max_wheel_acceleration);
      }
    }
  }
  for (const auto& [node, position] : spec.platform_fixed) {
    for (int a = 0; a < 3; ++a) problem.Fix(l.Position(node, a), position[a]);
  }
}

// The interior and check points' positions and every point's wrench variables.
void BoundDrivePoints(nlp::Problem& problem, const Scenario& s, const TranscriptionSpec& spec,
                      const DriveLayout& l) {
  for (int q = spec.num_nodes - 1; q < l.num_points(); ++q) {
    for (int a = 0; a < 3; ++a)
      BoundPosition(problem, s, spec, l, q, Config::Platform(a), l.PlatformVar(q, a));
    for (int j = 0; j < l.num_bases; ++j) {
      for (int a = 0; a < 2; ++a)
        BoundPosition(problem, s, spec, l, q, Config::Base(j, a), l.BaseVar(q, j, a));
    }
  }
  detail::BoundWrenchVariables(problem, s, l);
}

// The platform's node spline: C2 inside, the ends' accelerations, its speed, its interior points.
void AddPlatformConstraints(nlp::Problem& problem, const TranscriptionSpec& spec,
                            const DriveLayout& l) {
  const Tightening& tight = spec.tightening;
  problem.AddConstraint(Block("platform_c2", detail::PlatformC2Element{l}));
  detail::PlatformEndAccelerationElement ends{l};
  if (spec.start_motion) ends.start = spec.start_motion->platform_acceleration;
  if (spec.end_motion) ends.end = spec.end_motion->platform_acceleration;
  problem.AddConstraint(Block("platform_end_acceleration", std::move(ends)));
  detail::PlatformSpeedElement speed{l, {}};
  for (int k = 0; k + 1 < spec.num_nodes; ++k) {
    for (int a = 0; a < 3; ++a) {
      // The tighter of the interval's two nodes.
      const double scale = tight.speed_scale.empty()
                               ? 1.0
                               : std::min(tight.speed_scale[k][a], tight.speed_scale[k + 1][a]);
      speed.bound.push_back(scale * spec.max_speed_platform);
    }
  }
  problem.AddConstraint(Block("platform_speed", std::move(speed)));
  if (l.num_points() > spec.num_nodes - 1)
    problem.AddConstraint(Block("platform_interior", detail::PlatformInteriorElement{l}));
}

// The bases' paths integrated from their wheels, and the wheels' and bases' speed bounds.
void AddBaseConstraints(nlp::Problem& problem, const Scenario& s, const TranscriptionSpec& spec,
                        const DriveLayout& l) {
  const Tightening& tight = spec.tightening;
  detail::BasePathElement path{l, {}};
  detail::WheelBoundsElement wheels{l, s.robot.bases, {}};
  for (const BaseSpec& b : s.robot.bases) path.geometry.push_back(WheelGeometryOf(b));
  for (int e = 0; e < wheels.num_elements(); ++e) {
    const int j = wheels.Base(e), k = wheels.Interval(e);
    double scale = 1.0;
    if (!tight.speed_scale.empty()) {
      scale = std::min({tight.speed_scale[k][Config::Base(j, 0)],
                        tight.speed_scale[k][Config::Base(j, 1)],
                        tight.speed_scale[k + 1][Config::Base(j, 0)],
                        tight.speed_scale[k + 1][Config::Base(j, 1)]});
    }
    wheels.speed_bound.push_back(scale * spec.max_speed_base);
  }
  problem.AddConstraint(Block("base_path", std::move(path)));
  problem.AddConstraint(Block("wheel_bounds", std::move(wheels)));
}

double Sagitta(double chord, double radius) { return chord * chord / (8 * radius); }

// The paper's pose constraints and the moving obstacles' clearance at every point, each with
// the margin that holds it between two neighbouring points.
void AddDrivePoseConstraints(nlp::Problem& problem, const Scenario& s, const WrenchModel& model,
                             const TranscriptionSpec& spec, const DriveLayout& l,
                             const StaticKeepOut& keep_out) {
  const Environment& env = s.environment;
  const Tightening& tight = spec.tightening;
  const auto tightened = [&](int q, int j) {
    return tight.clearance_margin.empty() ? 0.0 : tight.clearance_margin[NodeOfPoint(l, q)][j];
  };
  // Between two neighbouring points a base travels at most max_speed dt / (K + 1); a straight
  // chord of that length dips into a round keep-out region of radius R by at most its sagitta
  // chord^2 / (8 R), R at least the base's inflation. Every point keeps that much more clearance.
  const double chord = spec.max_speed_base * spec.dt / (l.interior + 1);
  std::vector<double> sagitta;
  for (const BaseSpec& b : s.robot.bases)
    sagitta.push_back(Sagitta(chord, std::max(Inflation(b, env), 1e-3)));
  // Two bases close in by at most twice that chord between two points: seen from one, the other
  // moves along a chord of 2 c outside the disc of radius min_base_distance D, which it enters by
  // at most (2 c)^2 / (8 D).
  const double base_distance_margin = Sagitta(2 * chord, std::max(s.robot.min_base_distance, 1e-3));
  detail::AddPoseConstraints(problem, s, model, l, keep_out, {},
                             {kCableLengthMargin, base_distance_margin},
                             [&](int q, int j) { return sagitta[j] + tightened(q, j); });
  // A moving obstacle closes in too: the chord between two points is the base's travel plus the
  // obstacle's, relative to each other.
  detail::AddMovingClearance(problem, s, l, [&](int q, int j, int m) {
    const double relative = chord + MaxSpeed(env.moving_obstacles[m]) * spec.dt / (l.interior + 1);
    return Sagitta(relative, env.moving_obstacles[m].radius + Inflation(s.robot.bases[j], env)) +
           tightened(q, j);
  });
}

// Every cable clear of the furniture and of the moving obstacles where they are at each point.
void AddCableClearance(nlp::Problem& problem, const Scenario& s, const DriveLayout& l,
                       const StaticKeepOut& keep_out) {
  const Environment& env = s.environment;
  detail::CableClearanceElement<DriveLayout> cables;
  cables.layout = l;
  for (const BaseSpec& b : s.robot.bases) cables.exit_height.push_back(b.exit_height);
  // The furniture's footprints inflated by the safety margin alone (a cable is thin), with their
  // heights, in the order of MakeKeepOutRegions: tables, then obstacles.
  const std::vector<KeepOutRegion>& footprints = keep_out.footprints;
  for (std::size_t f = 0; f < footprints.size(); ++f) {
    const bool table = f < env.tables.size();
    cables.volumes.push_back({footprints[f], table ? env.tables[f].height
                                                   : env.obstacles[f - env.tables.size()].height});
  }
  cables.moving_per_point = static_cast<int>(env.moving_obstacles.size());
  for (int q = 0; q < l.num_points(); ++q) {
    for (const MovingObstacle& o : env.moving_obstacles) {
      const double r = o.radius + env.safety_margin;
      cables.moving.push_back(
          {KeepOutRegion{o.name, CenterAt(o, l.PointTime(q)), Eigen::Vector2d(r, r), 2}, o.height});
    }
  }
  if (!cables.volumes.empty() || !cables.moving.empty())
    problem.AddConstraint(Block("cable_clearance", std::move(cables)));
}

// The paper's cost at the nodes (or, for a replan, the distance to the motion it revises) and
// the wheel effort.
void AddDriveCosts(nlp::Problem& problem, const TranscriptionSpec& spec, const DriveLayout& l) {
  const int n = spec.num_nodes;
  if (spec.reference.empty()) {
    problem.AddCost(Block("margin",
                          detail::MarginCostElement<DriveLayout>{l, n - 1, spec.weight_margin},
                          nlp::Sum::kYes));
    problem.AddCost(Block("base_motion",
                          detail::DriveBaseMotionCostElement{l, spec.weight_base_motion},
                          nlp::Sum::kYes));
  } else {
    problem.AddCost(Block(
        "tracking", detail::ReferenceTrackingCostElement{l, spec.weight_tracking, spec.reference},
        nlp::Sum::kYes));
  }
  problem.AddCost(Block("wheel_effort", detail::WheelEffortCostElement{l, spec.weight_wheel_effort},
                        nlp::Sum::kYes));
}

}  // namespace

std::unique_ptr<nlp::Problem> BuildDriveTranscription(const Scenario& scenario,
                                                      const WrenchModel& model,
                                                      const TranscriptionSpec& spec,
                                                      DriveLayout* layout_out) {
  const detail::WithReachableObstacles reachable(scenario);
  const Scenario& s = reachable.get();
  CheckDriveInput(s, spec);
  auto problem = std::make_unique<nlp::Problem>();
  const DriveLayout l = AddDriveVariables(*problem, s, spec);
  BoundDriveNodes(*problem, s, spec, l);
  BoundDrivePoints(*problem, s, spec, l);
  AddPlatformConstraints(*problem, spec, l);
  AddBaseConstraints(*problem, s, spec, l);
  const std::shared_ptr<const StaticKeepOut> keep_out = detail::KeepOutOf(s, spec);
  AddDrivePoseConstraints(*problem, s, model, spec, l, *keep_out);
  AddCableClearance(*problem, s, l, *keep_out);
  AddDriveCosts(*problem, spec, l);
  if (layout_out) *layout_out = l;
  return problem;
}

namespace {

double Unwrapped(double angle, double near) {
  return near + std::remainder(angle - near, 2 * M_PI);
}

// Headings along a base's node path: the direction of travel at each node, or its opposite when
// that turns less; held where the base does not move.
std::vector<double> PathHeadings(const std::vector<Eigen::VectorXd>& nodes, int j) {
  const int n = static_cast<int>(nodes.size());
  std::vector<double> heading(n, nodes[0][Config::Heading(j)]);
  constexpr double kStill = 1e-4;  // m between neighbouring nodes
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector2d d =
        Config::BaseOf(nodes[std::min(i + 1, n - 1)], j) - Config::BaseOf(nodes[i - 1], j);
    heading[i] = heading[i - 1];
    if (i == n - 1 || d.norm() < kStill) continue;
    const double forward = Unwrapped(std::atan2(d.y(), d.x()), heading[i - 1]);
    const double backward = Unwrapped(forward + M_PI, heading[i - 1]);
    heading[i] = std::abs(forward - heading[i - 1]) <= std::abs(backward - heading[i - 1])
                     ? forward
                     : backward;
  }
  return heading;
}

}  // namespace

void FillDriveInitialPoint(const Scenario& s, const WrenchModel& model, const DriveLayout& l,
                           const std::vector<Eigen::VectorXd>& nodes,
                           const std::vector<DriveNode>& drive, std::span<double> x) {
  const int n = l.num_nodes, p = l.num_bases;
  const bool given = static_cast<int>(drive.size()) == n;
  std::vector<Eigen::VectorXd> config = nodes;
  for (int j = 0; j < p; ++j) {
    const std::vector<double> heading = PathHeadings(nodes, j);
    for (int i = 0; i < n; ++i) {
      if (!given) config[i][Config::Heading(j)] = heading[i];
    }
  }
  for (int i = 0; i < n; ++i) {
    const int prev = std::max(0, i - 1), next = std::min(n - 1, i + 1);
    const double span = l.NodeTime(next) - l.NodeTime(prev);
    for (int a = 0; a < 3; ++a) {
      x[l.Position(i, a)] = config[i][Config::Platform(a)];
      x[l.Velocity(i, a)] =
          given ? drive[i].platform_velocity[a]
                : (i == 0 || i == n - 1 ? 0.0 : (config[next][a] - config[prev][a]) / span);
    }
    for (int j = 0; j < p; ++j) {
      const BaseSpec& b = s.robot.bases[j];
      x[l.Pose(i, j, 0)] = config[i][Config::Base(j, 0)];
      x[l.Pose(i, j, 1)] = config[i][Config::Base(j, 1)];
      x[l.Pose(i, j, 2)] = config[i][Config::Heading(j)];
      WheelState w;
      if (given) {
        w = drive[i].wheels[j];
      } else if (i > 0 && i < n - 1) {
        const Eigen::Vector2d d = Config::BaseOf(config[next], j) - Config::BaseOf(config[prev], j);
        const double theta = config[i][Config::Heading(j)];
        const double v = d.dot(Eigen::Vector2d(std::cos(theta), std::sin(theta))) / span;
        const double turn =
            (config[next][Config::Heading(j)] - config[prev][Config::Heading(j)]) / span;
        const double half = 0.5 * b.wheel_separation * turn;
        w.left = std::clamp((v - half) / b.wheel_radius, -b.max_wheel_speed, b.max_wheel_speed);
        w.right = std::clamp((v + half) / b.wheel_radius, -b.max_wheel_speed, b.max_wheel_speed);
      }
      x[l.WheelVar(i, j, DriveLayout::kLeftSpeed)] = w.left;
      x[l.WheelVar(i, j, DriveLayout::kRightSpeed)] = w.right;
      x[l.WheelVar(i, j, DriveLayout::kLeftAcceleration)] = w.left_acceleration;
      x[l.WheelVar(i, j, DriveLayout::kRightAcceleration)] = w.right_acceleration;
    }
  }
  // Interior points on the motion of the given rates, else on the straight line between nodes.
  for (int q = n - 1; q < l.num_points(); ++q) {
    const int k = l.IntervalOf(q);
    const double f = l.FractionOf(q), h = l.Length(k);
    Eigen::VectorXd c = (1 - f) * config[k] + f * config[k + 1];
    if (given) {
      for (int a = 0; a < 3; ++a) {
        c[Config::Platform(a)] =
            drive::HermiteValue<double>({config[k][a], drive[k].platform_velocity[a],
                                         config[k + 1][a], drive[k + 1].platform_velocity[a]},
                                        h, f);
      }
      for (int j = 0; j < p; ++j) {
        const drive::Pose2<double> pose = drive::PoseAt(BaseIntervalOf(config, drive, k, j),
                                                        WheelGeometryOf(s.robot.bases[j]), h, f);
        c.segment<3>(Config::Base(j)) << pose.x, pose.y, pose.theta;
      }
    }
    for (int i = 0; i < c.size(); ++i) x[l.InteriorConfig(q, i)] = c[i];
  }
  for (int q = 0; q < l.num_points(); ++q) {
    Eigen::VectorXd c(Config::Size(p));
    for (int a = 0; a < 3; ++a) c[Config::Platform(a)] = x[l.PlatformVar(q, a)];
    for (int j = 0; j < p; ++j) {
      for (int a = 0; a < 2; ++a) c[Config::Base(j, a)] = x[l.BaseVar(q, j, a)];
      c[Config::Heading(j)] = x[l.HeadingVar(q, j)];
    }
    FillWrenchGuess(s, model, c, &x[l.CapacityVar(q, 0)], &x[l.MarginVar(q)]);
  }
}

std::vector<Eigen::VectorXd> DriveNodesOf(const DriveLayout& l, const double* x) {
  std::vector<Eigen::VectorXd> nodes(l.num_nodes, Eigen::VectorXd(Config::Size(l.num_bases)));
  for (int i = 0; i < l.num_nodes; ++i) {
    for (int a = 0; a < 3; ++a) nodes[i][Config::Platform(a)] = x[l.Position(i, a)];
    for (int j = 0; j < l.num_bases; ++j) {
      for (int a = 0; a < 2; ++a) nodes[i][Config::Base(j, a)] = x[l.Pose(i, j, a)];
      nodes[i][Config::Heading(j)] = x[l.Pose(i, j, 2)];
    }
  }
  return nodes;
}

std::vector<DriveNode> DriveRatesOf(const DriveLayout& l, const double* x) {
  std::vector<DriveNode> out(l.num_nodes);
  for (int i = 0; i < l.num_nodes; ++i) {
    for (int a = 0; a < 3; ++a) out[i].platform_velocity[a] = x[l.Velocity(i, a)];
    for (int j = 0; j < l.num_bases; ++j) {
      out[i].wheels.push_back({x[l.WheelVar(i, j, DriveLayout::kLeftSpeed)],
                               x[l.WheelVar(i, j, DriveLayout::kRightSpeed)],
                               x[l.WheelVar(i, j, DriveLayout::kLeftAcceleration)],
                               x[l.WheelVar(i, j, DriveLayout::kRightAcceleration)]});
    }
  }
  return out;
}

}  // namespace mcdpr
