// SPDX-License-Identifier: BSD-3-Clause
// What the real robot is sent (Section IV): wheel speeds of each differential-drive base and
// lengths/speeds of each winch, from the sampled motion profile.
//
// A differential drive cannot follow every planar path at every speed (it cannot move sideways,
// and where a base creeps while its path turns, following the tangent would take an unbounded
// yaw rate). So the wheel commands come from a tracking controller run on the unicycle model of
// each base, one command per sample, held until the next (zero-order hold, as a motor controller
// applies them):
//   - the base aims at the reference velocity plus a correction of its position error;
//   - its heading turns toward that direction, or toward its opposite when that is the smaller
//     turn (it drives backwards rather than turning on the spot when the path reverses);
//   - it drives along its heading with the part of that velocity the heading allows;
//   - below 5 cm/s of aimed speed it turns toward the first reference point 3 cm away within the
//     next 1.5 s (a stopped base turns toward its next motion before it starts), and holds its
//     heading when there is none; before its first motion it faces its first 3 cm;
//   - wheel speeds are scaled down together to max_wheel_speed when they would exceed it.
// The simulated pose is part of the command; its distance to the planned position is the
// tracking error that the motion check bounds.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/trajectory/motion_profile.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr {

struct BaseCommand {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // simulated reference point, F0, m
  double heading = 0;                                  // rad, unwrapped, about F0's z
  double speed = 0;       // m/s along the heading (negative: backwards), held until the next sample
  double yaw_rate = 0;    // rad/s, held until the next sample
  double wheel_left = 0;  // rad/s
  double wheel_right = 0;  // rad/s
  bool saturated = false;  // wheel speeds had to be scaled down to max_wheel_speed
};

struct CableCommand {
  double length = 0;      // |A_j - P|, m
  double rate = 0;        // dL/dt, m/s
  double drum_angle = 0;  // rad reeled in since t = 0: (L(0) - L(t)) / drum_radius
  double drum_speed = 0;  // rad/s, -rate / drum_radius
};

struct CommandSample {
  double t = 0;
  std::vector<BaseCommand> bases;
  std::vector<CableCommand> cables;
  double capacity_margin = 0;  // exact mu at the sample, N
  Eigen::VectorXd tensions;    // a feasible tension vector, empty where none exists
  // The winches' feedforward: `tensions` where it exists, else a tension vector that holds the
  // platform (W t = f) within [tension_min, tension_max] with the tipping limits ignored (a pose
  // whose tipping conditions fail still needs its platform held; the motion check reports the
  // failure); empty where not even that exists. N.
  Eigen::VectorXd holding;
};

// How the bases follow a motion.
enum class BaseMotion {
  kTrackPath,  // a path of points (the paper's formulation, the greedy planner): BaseTracker
  kDrive,      // a differential-drive plan's own motion, headings included: DriveTracker
};

// The wheel controller of one base, stepped one sample period at a time from the pose the base
// is at: the unicycle model's in MakeCommands, a simulated or localised one elsewhere.
class WheelController {
 public:
  virtual ~WheelController() = default;
  // The heading to start with, rad (F0).
  virtual double InitialHeading() const = 0;
  // The command held over [t_k, t_k+1] from the pose (position in F0, m; heading, rad) at t_k;
  // at the last sample, a stop. Its position and heading are the given pose.
  virtual BaseCommand Step(std::size_t k, const Eigen::Vector2d& position, double heading) = 0;
};

// A controller of base j along a sampled reference motion. samples: kept by reference (it must
// outlive the controller).
class SampledController : public WheelController {
 public:
  SampledController(const BaseSpec& base, const std::vector<MotionSample>& samples, int j)
      : base_(base), samples_(samples), j_(j) {}

 protected:
  const BaseSpec& base_;
  const std::vector<MotionSample>& samples_;
  int j_;
};

// The tracking controller of a path (above).
class BaseTracker : public SampledController {
 public:
  using SampledController::SampledController;
  // The direction of the first 3 cm of the base's path.
  double InitialHeading() const override;
  BaseCommand Step(std::size_t k, const Eigen::Vector2d& position, double heading) override;

 private:
  bool backward_ = false;
};

// The planned motion of a differential-drive base: over each sample period the speed and turn
// rate that carry the planned pose at t_k to the one at t_k+1 along an arc (its feedforward),
// plus a unicycle tracking feedback on the pose error in the base frame (Kanayama et al. 1990):
//   v = v_ff cos(e_theta) + k_x e_x,   w = w_ff + v_ff k_y e_y + k_theta sin(e_theta).
class DriveTracker : public SampledController {
 public:
  using SampledController::SampledController;
  // The plan's start heading.
  double InitialHeading() const override;
  BaseCommand Step(std::size_t k, const Eigen::Vector2d& position, double heading) override;
};

std::unique_ptr<WheelController> MakeWheelController(BaseMotion motion, const BaseSpec& base,
                                                     const std::vector<MotionSample>& samples,
                                                     int j);

// Pose of a unicycle after `dt` seconds at constant speed v (m/s) and yaw rate w (rad/s).
void IntegrateUnicycle(Eigen::Vector2d& position, double& heading, double v, double w, double dt);

// The largest wheel acceleration the commands ask for: finite differences of consecutive wheel
// speeds over their sample period, as a motor controller sees them (rad/s^2).
double LargestWheelAcceleration(const std::vector<CommandSample>& commands);

// The wheel and winch commands at every sample. Asks keep_going every 256 samples; when it says
// stop, the commands made so far are returned (fewer than the samples).
std::vector<CommandSample> MakeCommands(const Scenario& scenario, const WrenchModel& model,
                                        const std::vector<MotionSample>& samples,
                                        BaseMotion motion = BaseMotion::kTrackPath,
                                        const std::function<bool()>& keep_going = {});

}  // namespace mcdpr
