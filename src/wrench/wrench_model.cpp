// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/wrench/wrench_model.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "facet_enumeration.h"
#include "mcdpr/common/throw.h"
#include "mcdpr/wrench/cable.h"

namespace mcdpr {

WrenchModel::WrenchModel(const Robot& robot, const RequiredWrenchSet& rws)
    : rws_(rws), tension_min_(robot.cables.tension_min), tension_max_(robot.cables.tension_max) {
  if (robot.General()) throw UnsupportedRobot(robot);
  for (const BaseSpec& base : robot.bases) {
    tipping_.push_back(MakeTippingModel(base, robot.gravity, robot.tipping_heading));
  }
}

WrenchWorkspace WrenchModel::MakeWorkspace() const {
  const int m = num_cables();
  return WrenchWorkspace{Eigen::Matrix3Xd(3, m), Eigen::VectorXd(m), Eigen::VectorXd(m)};
}

bool WrenchModel::ComputeIntervals(const Eigen::VectorXd& state, WrenchWorkspace& ws,
                                   std::vector<CableReport>* reports, double* gap) const {
  MCDPR_THROW_UNLESS(state.size() == state_size(), state.size(), num_cables());
  const ad::V3<double> p(state[0], state[1], state[2]);
  bool ok = true;
  *gap = 0;
  for (int j = 0; j < num_cables(); ++j) {
    const CableGeometry<double> cable =
        MakeCable(p, state[Config::Base(j, 0)], state[Config::Base(j, 1)], exit_height(j));
    const Eigen::Vector3d u(cable.u.x, cable.u.y, cable.u.z);
    const TensionInterval interval = EffectiveTensionInterval(
        tipping_[j], u, state[Config::Heading(j)], tension_min_, tension_max_);
    ws.u.col(j) = u;
    ws.lo[j] = interval.lo;
    ws.hi[j] = interval.hi;
    if (interval.empty()) {
      // No tension keeps this base down: its cable is held at the admissible tension nearest
      // to its tipping limit, and the gap left is the margin's deficit.
      ok = false;
      ws.lo[j] = ws.hi[j] = std::clamp(interval.hi, tension_min_, tension_max_);
      *gap = std::max(*gap, std::min(interval.lo - interval.hi, tension_max_ - tension_min_));
    }
    if (reports) reports->push_back(CableReport{cable.length, u, interval, 0, -1});
  }
  return ok;
}

PoseEvaluation WrenchModel::Evaluate(const Eigen::VectorXd& state) const {
  PoseEvaluation out;
  WrenchWorkspace ws = MakeWorkspace();
  double gap = 0;
  out.interval_empty = !ComputeIntervals(state, ws, &out.cables, &gap);
  out.aws = ComputeAvailableWrenchSet(ws.u, ws.lo, ws.hi);
  out.margin = ComputeCapacityMargin(out.aws, rws_);
  if (out.interval_empty) {
    out.margin.value = std::min(out.margin.value, -gap);
  } else if (out.margin.value >= 0) {
    out.tension = DistributeTensions(ws.u, rws_.center, ws.lo, ws.hi);
  }
  for (int j = 0; j < num_cables(); ++j) {
    CableReport& c = out.cables[j];
    const double t = out.tension.feasible ? out.tension.tensions[j] : tension_max_;
    c.worst_tipping_moment =
        WorstTippingMoment(tipping_[j], c.direction, state[Config::Heading(j)], t, &c.worst_edge);
  }
  return out;
}

double WrenchModel::CapacityMarginValue(const Eigen::VectorXd& state, WrenchWorkspace& ws) const {
  double gap = 0;
  const bool ok = ComputeIntervals(state, ws, nullptr, &gap);
  double mu = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d& c = rws_.center;
  const Eigen::Vector3d& d = rws_.half_width;
  detail::ForEachFacet(ws.u, ws.lo, ws.hi, [&](const Eigen::Vector3d& n, double offset, int, int) {
    mu = std::min(mu, offset - n.dot(c) - n.cwiseAbs().dot(d));
  });
  return ok ? mu : std::min(mu, -gap);
}

WrenchModel WrenchModelOf(const Scenario& s) {
  return WrenchModel(
      s.robot, MakeRequiredWrenchSet(s.robot.platform_mass, s.robot.gravity, s.task.disturbance));
}

Eigen::VectorXd StartState(const Scenario& s) {
  Eigen::VectorXd x(Config::Size(s.robot.num_bases()));
  Config::PlatformOf(x) = s.task.start;
  for (int j = 0; j < s.robot.num_bases(); ++j) {
    Config::BaseOf(x, j) = s.robot.bases[j].start;
    x[Config::Heading(j)] = s.robot.bases[j].start_heading;
  }
  return x;
}

Eigen::Vector3d ExitPoint(const Robot& robot, const Eigen::VectorXd& x, int j) {
  return {x[Config::Base(j, 0)], x[Config::Base(j, 1)], robot.bases[j].exit_height};
}

}  // namespace mcdpr
