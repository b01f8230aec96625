// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/wrench/general_wrench.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "mcdpr/wrench/capacity_margin.h"

namespace mcdpr {
namespace {

Eigen::Vector3d Turned(double heading, const Eigen::Vector3d& v) {
  return Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) * v;
}

// A unit normal to the N - 1 columns (of N entries) of M, when they are independent.
// Mostly as [-A^-1 b; 1] for the rows M = [A b] of the columns, with a partial-pivot LU of the
// square part (a fifth of a full-pivot LU's time); where A is near singular, by a full-pivot LU.
template <int N>
bool UnitNormal(const Eigen::Matrix<double, N, N - 1>& columns, Eigen::Matrix<double, N, 1>* n) {
  const Eigen::Matrix<double, N - 1, N> rows = columns.transpose();
  const Eigen::Matrix<double, N - 1, N - 1> square = rows.template leftCols<N - 1>();
  const Eigen::PartialPivLU<Eigen::Matrix<double, N - 1, N - 1>> partial(square);
  if (std::abs(partial.determinant()) > 1e-6) {
    n->template head<N - 1>() = partial.solve(-rows.col(N - 1));
    (*n)[N - 1] = 1;
    n->normalize();
    return true;
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, N - 1, N>> full(rows);
  if (full.rank() < N - 1) return false;
  *n = full.kernel().col(0).normalized();
  return true;
}

// The margin over every facet of the zonotope W [lo, hi]: for each n - 1 independent columns,
// both sides of their hyperplane.
template <int N>
void ZonotopeMargin(const Eigen::MatrixXd& w, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                    const Eigen::VectorXd& center, const Eigen::VectorXd& half_width,
                    GeneralEvaluation* out) {
  using Vec = Eigen::Matrix<double, N, 1>;
  const int m = static_cast<int>(w.cols());
  out->margin = std::numeric_limits<double>::infinity();
  // Every combination of N - 1 columns, in lexicographic order.
  std::array<int, N - 1> pick;
  for (int k = 0; k < N - 1; ++k) pick[k] = k;
  bool any = false;
  while (m >= N - 1) {
    Eigen::Matrix<double, N, N - 1> columns;
    for (int k = 0; k < N - 1; ++k) columns.col(k) = w.col(pick[k]);
    Vec normal;
    if (UnitNormal<N>(columns, &normal)) {
      any = true;
      for (const double sign : {1.0, -1.0}) {
        const Vec n = sign * normal;
        double support = 0;
        for (int l = 0; l < m; ++l) {
          const double c = n.dot(w.col(l));
          support += c * lo[l] + (hi[l] - lo[l]) * std::max(c, 0.0);
        }
        const double distance = support - n.dot(center) - n.cwiseAbs().dot(half_width);
        if (distance < out->margin) {
          out->margin = distance;
          out->facet.assign(pick.begin(), pick.end());
          out->vertex = center + half_width.cwiseProduct(n.cwiseSign());
        }
      }
    }
    int k = N - 2;
    while (k >= 0 && pick[k] == m - (N - 1) + k) --k;
    if (k < 0) break;
    ++pick[k];
    for (int j = k + 1; j < N - 1; ++j) pick[j] = pick[j - 1] + 1;
  }
  if (any) return;
  // No n - 1 independent columns: the set is flat, and a normal to its span gives mu <= 0.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(w, Eigen::ComputeFullU);
  const Vec n = svd.matrixU().col(N - 1);
  out->margin = -std::abs(n.dot(center)) - n.cwiseAbs().dot(half_width);
  out->facet.clear();
  out->vertex = center;
}

}  // namespace

Eigen::Matrix3d RotationOf(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

GeneralPose StartPose(const Scenario& s) {
  GeneralPose pose{s.task.start, s.task.start_orientation, {}};
  for (const BaseSpec& b : s.robot.bases)
    pose.bases.emplace_back(b.start.x(), b.start.y(), b.start_heading);
  return pose;
}

GeneralPose WaypointPose(const Scenario& s, int w) {
  GeneralPose pose = StartPose(s);
  pose.position = s.task.waypoints[w].position;
  pose.rpy = s.task.waypoints[w].orientation;
  return pose;
}

GeneralWrenchModel::GeneralWrenchModel(const Scenario& s)
    : bases_(s.robot.bases),
      dof_(s.robot.RigidPlatform() ? 6 : 3),
      tension_min_(s.robot.cables.tension_min),
      tension_max_(s.robot.cables.tension_max),
      gravity_(s.robot.gravity) {
  for (int j = 0; j < s.robot.num_bases(); ++j) {
    const std::vector<CableSpec> cables = CablesOf(s.robot.bases[j]);
    if (!s.robot.bases[j].fixed && cables.size() > 1) {
      throw UnsupportedRobot("robot.bases[" + std::to_string(j) +
                             "].cables: " + std::to_string(cables.size()) +
                             " cables on mobile base " + s.robot.bases[j].name +
                             " couple their tensions through its tipping rows (a polytope of "
                             "tensions, not a box): this version does not evaluate that yet");
    }
    for (const CableSpec& c : cables) cables_.push_back({j, c.exit, c.attachment});
  }
  // The forces' part is the point-mass RWS; the weight has no moment about the centre of mass.
  const RequiredWrenchSet forces =
      MakeRequiredWrenchSet(s.robot.platform_mass, s.robot.gravity, s.task.disturbance);
  rws_center_ = Eigen::VectorXd::Zero(dof_);
  rws_center_.head<3>() = forces.center;
  rws_half_width_ = Eigen::VectorXd::Zero(dof_);
  rws_half_width_.head<3>() = forces.half_width;
  if (dof_ == 6 && s.task.moment_disturbance)
    rws_half_width_.tail<3>() = *s.task.moment_disturbance;
}

GeneralEvaluation GeneralWrenchModel::Evaluate(const GeneralPose& pose) const {
  const int m = num_cables();
  GeneralEvaluation out;
  out.wrench_matrix.resize(dof_, m);
  out.lo = Eigen::VectorXd::Constant(m, tension_min_);
  out.hi = Eigen::VectorXd::Constant(m, tension_max_);
  const Eigen::Matrix3d r = RotationOf(pose.rpy);
  bool empty = false;
  for (int k = 0; k < m; ++k) {
    const Cable& c = cables_[k];
    const Eigen::Vector3d& base = pose.bases[c.base];
    const Eigen::Vector3d origin(base.x(), base.y(), 0);
    const Eigen::Vector3d exit = origin + Turned(base.z(), c.exit);
    const Eigen::Vector3d arm = r * c.attachment;
    const Eigen::Vector3d d = exit - (pose.position + arm);
    out.lengths.push_back(d.norm());
    const Eigen::Vector3d u = d / d.norm();
    out.wrench_matrix.col(k).head<3>() = u;
    if (dof_ == 6) out.wrench_matrix.col(k).tail<3>() = arm.cross(u);
    const BaseSpec& b = bases_[c.base];
    if (b.fixed) continue;
    // The base's one cable: its tipping rows a t <= r narrow its interval (FORMAT.md, Statics).
    const Eigen::Vector3d weight(0, 0, -b.mass * gravity_);
    const Eigen::Vector3d cog = origin + Turned(base.z(), b.cog);
    const int edges = static_cast<int>(b.footprint.size());
    for (int o = 0; o < edges; ++o) {
      const Eigen::Vector3d c0 =
          origin + Turned(base.z(), {b.footprint[o].x(), b.footprint[o].y(), 0});
      const Eigen::Vector3d c1 = origin + Turned(base.z(), {b.footprint[(o + 1) % edges].x(),
                                                            b.footprint[(o + 1) % edges].y(), 0});
      const Eigen::Vector3d e = (c1 - c0).normalized();
      const double a = -e.dot((exit - c0).cross(u));
      const double rest = -e.dot((cog - c0).cross(weight));
      if (a > 0) out.hi[k] = std::min(out.hi[k], rest / a);
      if (a < 0) out.lo[k] = std::max(out.lo[k], rest / a);
      if (a == 0 && rest < 0) empty = true;
    }
    empty = empty || out.lo[k] > out.hi[k];
  }
  if (empty) {
    out.margin = -std::numeric_limits<double>::infinity();
    out.vertex = rws_center_;
    return out;
  }
  if (dof_ == 6)
    ZonotopeMargin<6>(out.wrench_matrix, out.lo, out.hi, rws_center_, rws_half_width_, &out);
  else
    ZonotopeMargin<3>(out.wrench_matrix, out.lo, out.hi, rws_center_, rws_half_width_, &out);
  return out;
}

}  // namespace mcdpr
