// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/simulation/simulator.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>

#include "mcdpr/model/geometry.h"
#include "mcdpr/wrench/traction.h"
#include "mcdpr/wrench/wrench_model.h"

namespace mcdpr::sim {
namespace {

// MuJoCo reports instabilities through mjData::warning; its default handler would also print
// them. The simulator reads the counters instead, so the printout is silenced (process-wide: it
// is MuJoCo's one hook for it).
void QuietWarning(const char*) {}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, ModelDeleter> LoadModel(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "mcdpr_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot hold the model in its virtual file system");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo rejected the model: ") + error);
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

int Id(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::logic_error("MuJoCo model has no element named " + name);
  return id;
}

// What a geom is, for naming contacts.
struct GeomRole {
  int base = -1;  // the base it belongs to, -1: none
  bool chassis = false;
  std::string furniture;  // "table T1", "obstacle crate_a", or empty
};

class Run {
 public:
  Run(const Scenario& s, std::vector<MotionSample> motion, std::vector<CommandSample> sent,
      const SimulationOptions& o)
      : s_(s),
        samples_(std::move(motion)),
        commands_(std::move(sent)),
        o_(o),
        p_(s.robot.num_bases()) {
    if (samples_.size() < 2 || samples_.size() != commands_.size()) {
      throw std::invalid_argument("Simulate: need >= 2 samples and one command per sample");
    }
    // The trackers hold samples_ itself: a revision changes what they follow.
    for (int j = 0; j < p_; ++j)
      trackers_.push_back(MakeWheelController(o.base_motion, s.robot.bases[j], samples_, j));
    const std::vector<CommandSample>& commands = commands_;
    const std::vector<MotionSample>& samples = samples_;
    // The bases start at the headings the wheel commands start from, or the configuration's
    // where there are none (a static test).
    Eigen::VectorXd start = samples.front().x;
    if (static_cast<int>(commands.front().bases.size()) == p_) {
      for (int j = 0; j < p_; ++j) start[Config::Heading(j)] = commands.front().bases[j].heading;
    }
    for (int j = 0; j < p_; ++j) headings_.push_back(start[Config::Heading(j)]);
    mju_user_warning = QuietWarning;
    mjcf_ = BuildMjcf(s, start, o.model);
    model_ = LoadModel(mjcf_);
    data_.reset(mj_makeData(model_.get()));
    Index();
  }

  SimulationResult Execute() {
    const auto begin = std::chrono::steady_clock::now();
    mjModel* m = model_.get();
    mjData* d = data_.get();
    mj_forward(m, d);
    // Settling: wheels stopped, winches holding the start.
    SetWheels(std::vector<BaseCommand>(p_));
    bool stopped = false;
    for (long steps = 0; d->time < o_.settle_time; ++steps) {
      SetWinches(0, 0.0);
      MoveObstacles(0.0);
      mj_step(m, d);
      // Asked as often as between the motion's samples (a step is microseconds).
      if (steps % 256 == 255 && o_.keep_going && !o_.keep_going()) {
        stopped = true;
        break;
      }
    }
    const double t0 = d->time;
    SimulationResult out;
    out.mjcf = mjcf_;
    SimulationSummary& sum = out.summary;
    if (stopped) {
      sum.interrupted = true;
      return out;
    }
    sum.max_tracking_error.assign(p_, 0.0);
    StartTraction(sum);
    double squared = 0;
    for (std::size_t k = 0; k < samples_.size(); ++k) {
      out.samples.push_back(Record(k, d->time - t0));
      const SimulationSample& r = out.samples.back();
      // max() drops NaN: a figure that is not finite is flagged instead of lost.
      sum.non_finite = sum.non_finite || !std::isfinite(r.error);
      for (int j = 0; j < p_; ++j) {
        sum.non_finite = sum.non_finite || !std::isfinite(r.tensions[j]) ||
                         !std::isfinite(r.bases[j].tracking_error);
      }
      squared += r.error * r.error;
      if (r.error > sum.max_error) {
        sum.max_error = r.error;
        sum.max_error_time = r.t;
      }
      for (int j = 0; j < p_; ++j) {
        sum.max_tracking_error[j] = std::max(sum.max_tracking_error[j], r.bases[j].tracking_error);
        if (r.tensions[j] > sum.max_tension) {
          sum.max_tension = r.tensions[j];
          sum.max_tension_cable = j;
        }
      }
      if (o_.keep_going && !o_.keep_going()) {
        sum.interrupted = true;
        break;
      }
      if (o_.revise && k > 0) Revise(k, out.samples.back());
      if (k + 1 == samples_.size()) break;
      std::vector<BaseCommand> wheels;
      for (int j = 0; j < p_; ++j) {
        wheels.push_back(trackers_[j]->Step(k, r.bases[j].position, r.bases[j].heading));
      }
      SetWheels(wheels);
      const double t1 = samples_[k + 1].t, ta = samples_[k].t;
      while (d->time - t0 < t1 - 0.5 * m->opt.timestep) {
        SetWinches(k, (d->time - t0 - ta) / (t1 - ta));
        MoveObstacles(d->time - t0);
        mj_step(m, d);
        Watch(d->time - t0, sum);
      }
    }
    sum.rms_error = std::sqrt(squared / static_cast<double>(out.samples.size()));
    sum.unstable = d->warning[mjWARN_BADQACC].number > 0;
    sum.duration = d->time - t0;
    sum.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    sum.real_time_factor = sum.wall_time_s > 0 ? (d->time) / sum.wall_time_s : 0;
    return out;
  }

 private:
  // Splices a revision of the motion in at sample k (its first sample is sample k's time).
  void Revise(std::size_t k, const SimulationSample& measured) {
    std::optional<SimulationOptions::Revision> r = o_.revise(k, measured);
    if (!r) return;
    if (r->samples.empty() || r->samples.size() != r->commands.size() ||
        std::abs(r->samples.front().t - samples_[k].t) > 1e-9) {
      throw std::invalid_argument("Simulate: a revision must start at the sample it revises");
    }
    samples_.resize(k);
    commands_.resize(k);
    samples_.insert(samples_.end(), r->samples.begin(), r->samples.end());
    commands_.insert(commands_.end(), r->commands.begin(), r->commands.end());
  }

  // The moving obstacles where their paths put them at time t (s after the plan's start).
  void MoveObstacles(double t) {
    for (std::size_t k = 0; k < mocap_.size(); ++k) {
      const Eigen::Vector2d c = CenterAt(s_.environment.moving_obstacles[k], t);
      data_->mocap_pos[3 * mocap_[k]] = c.x();
      data_->mocap_pos[3 * mocap_[k] + 1] = c.y();
    }
  }

  void StartTraction(SimulationSummary& sum) const {
    const Eigen::VectorXd& x = samples_.front().x;
    sum.start_headings = headings_;
    // No tension vector holds the platform at the start: no cable force to hold against.
    if (commands_.front().holding.size() != p_) return;
    for (int j = 0; j < p_; ++j) {
      // The cable pulls its base toward the platform.
      const Eigen::Vector3d toward = (x.head<3>() - ExitPoint(s_.robot, x, j)).normalized();
      const Eigen::Vector3d force = commands_.front().holding[j] * toward;
      sum.start_wheel_friction.push_back(
          LeastWheelFriction(s_.robot.bases[j], s_.robot.gravity, headings_[j], force).friction);
    }
  }

  void Index() {
    const mjModel* m = model_.get();
    geoms_.assign(m->ngeom, GeomRole{});
    for (const Table& t : s_.environment.tables) {
      geoms_[Id(m, mjOBJ_GEOM, MjcfNames::Table(t))].furniture = "table " + t.name;
    }
    for (const Obstacle& ob : s_.environment.obstacles) {
      geoms_[Id(m, mjOBJ_GEOM, MjcfNames::Obstacle(ob))].furniture = "obstacle " + ob.name;
    }
    for (const MovingObstacle& ob : s_.environment.moving_obstacles) {
      geoms_[Id(m, mjOBJ_GEOM, MjcfNames::Moving(ob))].furniture = "moving obstacle " + ob.name;
      mocap_.push_back(m->body_mocapid[Id(m, mjOBJ_BODY, MjcfNames::Moving(ob))]);
    }
    for (int j = 0; j < p_; ++j) {
      const BaseSpec& b = s_.robot.bases[j];
      base_body_.push_back(Id(m, mjOBJ_BODY, MjcfNames::Base(b)));
      const int chassis = Id(m, mjOBJ_GEOM, MjcfNames::Chassis(b));
      geoms_[chassis] = {j, true, ""};
      std::vector<int> casters;
      for (std::size_t k = 0; k < b.footprint.size(); ++k) {
        casters.push_back(Id(m, mjOBJ_GEOM, MjcfNames::Caster(b, static_cast<int>(k))));
      }
      casters_.push_back(casters);
      wheel_left_.push_back(Id(m, mjOBJ_ACTUATOR, MjcfNames::Wheel(b, true)));
      wheel_right_.push_back(Id(m, mjOBJ_ACTUATOR, MjcfNames::Wheel(b, false)));
      winch_.push_back(Id(m, mjOBJ_ACTUATOR, MjcfNames::Winch(j)));
      tendon_.push_back(Id(m, mjOBJ_TENDON, MjcfNames::Cable(j)));
      exit_.push_back(Id(m, mjOBJ_SITE, MjcfNames::Exit(j)));
    }
    platform_body_ = Id(m, mjOBJ_BODY, "platform");
  }

  void SetWheels(const std::vector<BaseCommand>& c) {
    for (int j = 0; j < p_; ++j) {
      data_->ctrl[wheel_left_[j]] = c[j].wheel_left;
      data_->ctrl[wheel_right_[j]] = c[j].wheel_right;
    }
  }

  // Winch forces at fraction f of the sample period from sample k to k + 1. The length reference
  // is the cable's length from the exit point where the base actually is to the planned platform
  // position (inverse kinematics with the localised bases, as on the real robot): the bases'
  // tracking errors then move the platform as little as the cables allow instead of making the
  // redundant cables fight each other.
  void SetWinches(std::size_t k, double f) {
    const std::size_t k1 = std::min(k + 1, samples_.size() - 1);
    const Eigen::Vector3d p = (1 - f) * samples_[k].x.head<3>() + f * samples_[k1].x.head<3>();
    const Eigen::Vector3d v = (1 - f) * samples_[k].v.head<3>() + f * samples_[k1].v.head<3>();
    const CommandSample& a = commands_[k];
    const double tmax = s_.robot.cables.tension_max;
    for (int j = 0; j < p_; ++j) {
      const Eigen::Vector3d exit =
          Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * exit_[j]);
      Eigen::Vector3d exit_velocity;
      {
        mjtNum vel[6];
        mj_objectVelocity(model_.get(), data_.get(), mjOBJ_SITE, exit_[j], vel, 0);
        exit_velocity = Eigen::Vector3d(vel[3], vel[4], vel[5]);
      }
      const Eigen::Vector3d d = exit - p;
      double length = d.norm();
      double rate = d.dot(exit_velocity - v) / length;
      if (!o_.localised_lengths) {
        length = (1 - f) * a.cables[j].length + f * commands_[k1].cables[j].length;
        rate = (1 - f) * a.cables[j].rate + f * commands_[k1].cables[j].rate;
      }
      const double feedforward = a.holding.size() ? a.holding[j] : 0.0;
      const double tension = feedforward +
                             o_.winch_stiffness * (data_->ten_length[tendon_[j]] - length) +
                             o_.winch_damping * (data_->ten_velocity[tendon_[j]] - rate);
      data_->ctrl[winch_[j]] = -std::clamp(tension, 0.0, tmax);
    }
  }

  SimulationSample Record(std::size_t k, double t) const {
    const mjData* d = data_.get();
    SimulationSample r;
    r.t = t;
    r.platform = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * platform_body_);
    r.planned = samples_[k].x.head<3>();
    r.error = (r.platform - r.planned).norm();
    {
      mjtNum vel[6];
      mj_objectVelocity(model_.get(), d, mjOBJ_BODY, platform_body_, vel, 0);
      r.velocity = Eigen::Vector3d(vel[3], vel[4], vel[5]);
    }
    r.tensions.resize(p_);
    for (int j = 0; j < p_; ++j) {
      r.tensions[j] = -d->actuator_force[winch_[j]];
      r.bases.push_back(BaseState(j));
      r.bases.back().tracking_error =
          (r.bases.back().position - Config::BaseOf(samples_[k].x, j)).norm();
    }
    return r;
  }

  SimulatedBase BaseState(int j) const {
    const mjData* d = data_.get();
    const int b = base_body_[j];
    const double* R = d->xmat + 9 * b;  // row-major: R[3 * row + col]
    SimulatedBase out;
    out.position = Eigen::Vector2d(d->xpos[3 * b], d->xpos[3 * b + 1]);
    out.heading = std::atan2(R[3], R[0]);
    out.wheel_left = d->actuator_velocity[wheel_left_[j]];
    out.wheel_right = d->actuator_velocity[wheel_right_[j]];
    out.tilt = std::acos(std::clamp(R[8], -1.0, 1.0));
    out.lift = -1;
    for (int g : casters_[j]) {
      out.lift = std::max(
          out.lift, d->geom_xpos[3 * g + 2] - o_.model.caster_radius - o_.model.caster_clearance);
    }
    return out;
  }

  // Contacts and tipping after a physics step at time t.
  void Watch(double t, SimulationSummary& sum) {
    const mjData* d = data_.get();
    for (int c = 0; c < d->ncon; ++c) {
      const GeomRole& a = geoms_[d->contact[c].geom1];
      const GeomRole& b = geoms_[d->contact[c].geom2];
      std::string what;
      if (a.chassis && b.chassis) {
        what = "bases " + s_.robot.bases[std::min(a.base, b.base)].name + " and " +
               s_.robot.bases[std::max(a.base, b.base)].name + " touch";
      } else if (a.chassis && !b.furniture.empty()) {
        what = "base " + s_.robot.bases[a.base].name + " touches " + b.furniture;
      } else if (b.chassis && !a.furniture.empty()) {
        what = "base " + s_.robot.bases[b.base].name + " touches " + a.furniture;
      }
      if (!what.empty() && seen_.emplace(what, t).second) sum.contacts.push_back({t, what});
    }
    for (int j = 0; j < p_; ++j) {
      const SimulatedBase state = BaseState(j);
      if (state.tilt > sum.max_tilt) {
        sum.max_tilt = state.tilt;
        sum.max_tilt_base = j;
      }
      const bool tipped = state.lift > o_.lift_threshold || state.tilt > o_.tilt_threshold;
      if (tipped && std::find(sum.tipped.begin(), sum.tipped.end(), j) == sum.tipped.end()) {
        sum.tipped.push_back(j);
        sum.tip_time.push_back(t);
      }
    }
  }

  const Scenario& s_;
  std::vector<MotionSample> samples_;
  std::vector<CommandSample> commands_;
  const SimulationOptions& o_;
  const int p_;
  std::vector<std::unique_ptr<WheelController>> trackers_;
  std::vector<double> headings_;  // rad, every base at the start
  std::string mjcf_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::vector<GeomRole> geoms_;
  std::vector<int> mocap_;  // per moving obstacle, its mocap index
  std::vector<int> base_body_, wheel_left_, wheel_right_, winch_, tendon_, exit_;
  std::vector<std::vector<int>> casters_;
  int platform_body_ = -1;
  std::map<std::string, double> seen_;
};

}  // namespace

std::vector<std::string> Failures(const Scenario& s, const SimulationSummary& sum,
                                  double tension_slack, double max_error) {
  std::vector<std::string> out;
  const auto num = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", v);
    return std::string(buffer);
  };
  for (std::size_t i = 0; i < sum.tipped.size(); ++i) {
    out.push_back("base " + s.robot.bases[sum.tipped[i]].name +
                  " tipped at t = " + num(sum.tip_time[i]) + " s");
  }
  // A NaN passes every comparison below: a figure that is not finite fails the run by itself.
  if (sum.non_finite || !std::isfinite(sum.max_error) || !std::isfinite(sum.rms_error) ||
      !std::isfinite(sum.max_tension) || !std::isfinite(sum.max_tilt)) {
    out.push_back(
        "the platform error, a tension or a tracking error is not finite: the plan or "
        "the simulation diverged");
  }
  const double limit = (1 + tension_slack) * s.robot.cables.tension_max;
  if (sum.max_tension > limit) {
    out.push_back("cable " + std::to_string(sum.max_tension_cable + 1) + " tension " +
                  num(sum.max_tension) + " N > " + num(limit) + " N");
  }
  for (const Contact& c : sum.contacts) out.push_back(c.what + " at t = " + num(c.t) + " s");
  if (sum.max_error >= max_error) {
    out.push_back("platform error " + num(sum.max_error) + " m at t = " + num(sum.max_error_time) +
                  " s >= " + num(max_error) + " m");
  }
  for (std::size_t j = 0; j < sum.max_tracking_error.size(); ++j) {
    if (sum.max_tracking_error[j] > kMaxBaseTrackingError) {
      out.push_back("base " + s.robot.bases[j].name + " " + num(sum.max_tracking_error[j]) +
                    " m from its planned path > " + num(kMaxBaseTrackingError) + " m");
    }
  }
  if (sum.unstable) out.push_back("MuJoCo reported an unstable simulation");
  if (sum.interrupted) out.push_back("interrupted");
  return out;
}

SimulationResult Simulate(const Scenario& s, const std::vector<MotionSample>& samples,
                          const std::vector<CommandSample>& commands,
                          const SimulationOptions& options) {
  return Run(s, samples, commands, options).Execute();
}

SimulationResult Simulate(const MotionPlan& motion, SimulationOptions options) {
  options.base_motion = motion.base_motion;
  return Simulate(motion.scenario, motion.samples, motion.commands, options);
}

SimulationResult SimulateStatic(const Scenario& s, const Eigen::VectorXd& x,
                                const Eigen::VectorXd& tensions, double duration,
                                const SimulationOptions& options) {
  const int p = s.robot.num_bases();
  if (x.size() != Config::Size(p) || tensions.size() != p) {
    throw std::invalid_argument("SimulateStatic: configuration or tensions of the wrong size");
  }
  const int count = std::max(2, static_cast<int>(std::ceil(duration * 100)) + 1);
  std::vector<MotionSample> samples(count);
  std::vector<CommandSample> commands(count);
  for (int k = 0; k < count; ++k) {
    const double t = duration * k / (count - 1);
    samples[k] = {t, x, Eigen::VectorXd::Zero(x.size()), Eigen::VectorXd::Zero(x.size())};
    commands[k].t = t;
    commands[k].tensions = tensions;
    commands[k].holding = tensions;
    for (int j = 0; j < p; ++j) {
      commands[k].cables.push_back({(ExitPoint(s.robot, x, j) - x.head<3>()).norm(), 0, 0, 0});
    }
  }
  return Run(s, samples, commands, options).Execute();
}

}  // namespace mcdpr::sim
