// SPDX-License-Identifier: BSD-3-Clause
// Dynamic validation of a planned motion in MuJoCo (the paper's V-REP check, Section IV.B): the
// robot of mjcf_model.h runs the whole trajectory at a fixed step, headless.
//
// Control, as on the real robot:
//  - bases: at every sample of the motion (the command rate), the tracking controller of
//    robot_commands.h (BaseTracker) is stepped from the *simulated* pose of the base (as with
//    localisation) and its wheel speeds are held until the next sample by the wheels' velocity
//    actuators;
//  - winches: tension feedforward (CommandSample::holding: the plan's tension vector at the
//    sample, or where none is feasible one that holds the platform) plus a PD on the
//    cable length toward the planned length and rate (interpolated at every physics step),
//    clamped to [0, tension_max]: a cable never pushes.
// The run starts from the static equilibrium of the start configuration: the robot is built
// there and held for `settle_time` (wheels stopped, winches at the start lengths) before t = 0.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mcdpr/simulation/mjcf_model.h"
#include "mcdpr/trajectory/motion_plan.h"
#include "mcdpr/trajectory/robot_commands.h"

namespace mcdpr::sim {

struct SimulationSample;

struct SimulationOptions {
  MjcfOptions model;
  double settle_time = 1.0;        // s before t = 0
  double winch_stiffness = 1000;   // N/m
  double winch_damping = 40;       // N s/m
  bool localised_lengths = true;   // length reference from the simulated exit points (else planned)
  double lift_threshold = 0.002;   // m: a caster this far above its rest height has lifted off
  double tilt_threshold = 0.0524;  // rad (3 degrees): a base tilted more has tipped
  // How the simulated bases follow the samples: the motion's own (MotionPlan::base_motion).
  BaseMotion base_motion = BaseMotion::kTrackPath;
  // Called once per sample; return false to stop (the result is then marked interrupted).
  std::function<bool()> keep_going;
  // Closed loop (closed_loop.h): called at every sample k > 0 with what was measured there; a
  // revision replaces the samples and commands from k on (the first at sample k's time, at the
  // same rate), and the controllers follow it from then on.
  struct Revision {
    std::vector<MotionSample> samples;
    std::vector<CommandSample> commands;
  };
  std::function<std::optional<Revision>(std::size_t k, const SimulationSample& measured)> revise;
};

struct SimulatedBase {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // O_bj in F0, m
  double heading = 0;                                  // rad about z, in (-pi, pi]
  double wheel_left = 0, wheel_right = 0;              // measured wheel speeds, rad/s
  double tilt = 0;                                     // rad between the base's z axis and F0's
  // m, the highest caster bottom above its height on a level chassis (MjcfOptions::
  // caster_clearance above the floor; <= 0 when none is higher)
  double lift = 0;
  double tracking_error = 0;  // m, distance to the planned position at the same time
};

struct SimulationSample {
  double t = 0;                                        // s, 0 at the plan's start
  Eigen::Vector3d platform = Eigen::Vector3d::Zero();  // simulated P, F0, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // simulated dP/dt, m/s
  Eigen::Vector3d planned = Eigen::Vector3d::Zero();   // planned P at t
  double error = 0;                                    // |platform - planned|, m
  Eigen::VectorXd tensions;                            // N, every cable
  std::vector<SimulatedBase> bases;
};

struct Contact {
  double t = 0;      // first time, s
  std::string what;  // "base M1 touches table T1", "bases M1 and M2 touch"
};

struct SimulationSummary {
  double max_error = 0, rms_error = 0;  // platform position error over the samples, m
  double max_error_time = 0;            // s
  double max_tension = 0;               // N
  int max_tension_cable = -1;
  double max_tilt = 0;  // rad
  int max_tilt_base = -1;
  std::vector<double> max_tracking_error;  // m, per base: simulated against planned position
  std::vector<Contact> contacts;           // base-furniture and base-base contacts, first time each
  std::vector<int> tipped;                 // bases that lifted off or tilted past the threshold
  std::vector<double> tip_time;            // s, first time, per entry of tipped
  // Per base at its start heading under the start's winch feedforward: the least wheel friction
  // that holds it still with its free-rolling casters (traction.h; +inf: it tips whatever the
  // friction), to compare with its wheel_friction. Empty when the start has no holding tension
  // vector.
  std::vector<double> start_headings;  // rad
  std::vector<double> start_wheel_friction;
  bool unstable = false;    // MuJoCo reported an unstable simulation
  bool non_finite = false;  // a recorded error, tension or tracking figure was NaN or infinite
  bool interrupted = false;
  double duration = 0;  // simulated s after settling
  double wall_time_s = 0;
  double real_time_factor = 0;  // simulated s per wall-clock s
};

struct SimulationResult {
  std::vector<SimulationSample> samples;  // at the motion's sample times
  SimulationSummary summary;
  std::string mjcf;  // the model as simulated (at the start configuration)
};

// The acceptance checks of a run against the scenario: no base tipped, no tension above
// tension_max by more than `tension_slack` (fraction), no contact of a base with furniture or
// another base, a stable simulation, the platform error below `max_error` (m) and every base
// within kMaxBaseTrackingError of its planned path (a base that slides or cannot drive its path
// falls behind) at every sample. Returns one line per failed check (empty: the run validates the
// plan).
inline constexpr double kTensionSlack = 0.05;
inline constexpr double kMaxPlatformError = 0.01;      // m
inline constexpr double kMaxBaseTrackingError = 0.03;  // m
std::vector<std::string> Failures(const Scenario& scenario, const SimulationSummary& summary,
                                  double tension_slack = kTensionSlack,
                                  double max_error = kMaxPlatformError);

// Runs the motion: samples and commands from ProfilePlan (same length, same times). Throws
// std::invalid_argument on mismatched inputs and std::runtime_error when MuJoCo rejects the
// model (with MuJoCo's message).
SimulationResult Simulate(const Scenario& scenario, const std::vector<MotionSample>& samples,
                          const std::vector<CommandSample>& commands,
                          const SimulationOptions& options = {});
// The same for a planned motion, its bases following it as it was planned
// (MotionPlan::base_motion).
SimulationResult Simulate(const MotionPlan& motion, SimulationOptions options = {});

// Holds configuration x (the bases at its headings) for `duration` seconds with the given tension
// feedforward (one per cable, N): a static test.
SimulationResult SimulateStatic(const Scenario& scenario, const Eigen::VectorXd& x,
                                const Eigen::VectorXd& tensions, double duration,
                                const SimulationOptions& options = {});

}  // namespace mcdpr::sim
