// SPDX-License-Identifier: BSD-3-Clause
// Wrench feasibility of a general robot (examples/FORMAT.md, "General robots"): a platform of 3
// or 6 DoF held by m cables whose exits ride on fixed or mobile bases, each exit and attachment
// anywhere on its body.
//
// The wrench matrix W (n x m) has the columns u_k (point mass) or [u_k; (R b_k) x u_k] (rigid:
// force, then moment about the centre of mass), u_k = (A_k - B_k) / |A_k - B_k|. When no mobile
// base carries more than one cable the tension set T is a box: [tension_min, tension_max] per
// cable, narrowed by the tipping rows of a mobile base's one cable. The available wrench set W T
// is then a zonotope, and the capacity margin is exact by hyperplane shifting in n dimensions:
// every n - 1 linearly independent columns span a facet direction, whose normal's support gives
// the facet's offset. Several cables on one mobile base couple their tensions (T a polytope):
// not built yet (UnsupportedRobot).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "mcdpr/model/scenario.h"

namespace mcdpr {

// R = Rz(yaw) Ry(pitch) Rx(roll) of rpy = (roll, pitch, yaw).
Eigen::Matrix3d RotationOf(const Eigen::Vector3d& rpy);

// Where a general robot is: its platform and its bases (fixed bases at their start).
struct GeneralPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // of the platform's centre of mass, m
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();       // roll, pitch, yaw, rad
  std::vector<Eigen::Vector3d> bases;                  // x, y, heading of each base
};

// The pose of the task's start, and the platform at waypoint w with the bases at their starts.
GeneralPose StartPose(const Scenario& scenario);
GeneralPose WaypointPose(const Scenario& scenario, int w);

struct GeneralEvaluation {
  Eigen::MatrixXd wrench_matrix;  // n x m
  std::vector<double> lengths;    // |A_k - B_k| per cable, m
  Eigen::VectorXd lo, hi;         // the tension box, N
  // mu (Eq. 8 in n dimensions: forces in N and moments in N m weigh the same), N; -inf when the
  // tension box is empty (a base tips whatever its tension).
  double margin = 0;
  // The cables whose columns span the limiting facet (n - 1 of them; none when W has no facet,
  // its rank below n), and the RWS vertex nearest to it.
  std::vector<int> facet;
  Eigen::VectorXd vertex;
};

class GeneralWrenchModel {
 public:
  // Throws UnsupportedRobot when a mobile base carries several cables (coupled tipping rows).
  explicit GeneralWrenchModel(const Scenario& scenario);

  int dof() const { return dof_; }
  int num_cables() const { return static_cast<int>(cables_.size()); }
  GeneralEvaluation Evaluate(const GeneralPose& pose) const;

 private:
  struct Cable {
    int base;
    Eigen::Vector3d exit, attachment;
  };
  std::vector<Cable> cables_;
  std::vector<BaseSpec> bases_;
  int dof_ = 3;
  double tension_min_ = 0, tension_max_ = 0, gravity_ = 0;
  Eigen::VectorXd rws_center_, rws_half_width_;
};

}  // namespace mcdpr
