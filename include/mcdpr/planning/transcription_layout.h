// SPDX-License-Identifier: BSD-3-Clause
// Decision-vector layout of the paper's direct transcription (Eqs. 10-12), nodes numbered from 0
// (node 0 is the paper's step 1, the given start; node i is step i + 1):
//   states      x_0 .. x_{N-1}, each [p_x p_y p_z b1_x b1_y ... bp_x bp_y]  (x_0 fixed by bounds)
//   velocities  xdot_1 .. xdot_{N-1}, same layout                            (Euler: Eq. 11)
//   margins     mu_1 .. mu_{N-1}, epigraph of the capacity margin            (Eq. 8, 13)
//   capacities  tau_{1,1} .. tau_{N-1,p}, tipping-limited tension capacities (Eq. 4-6)
// The paper's state has no base heading: its bases keep their start headings (the configurations
// it returns carry them, model/configuration.h).
#pragma once

#include <string>

#include "mcdpr/model/configuration.h"

namespace mcdpr {

struct TranscriptionLayout {
  int num_nodes = 0;
  int num_bases = 0;
  double dt = 0;                                                // s
  int states = 0, velocities = 0, margins = 0, capacities = 0;  // offsets of the variable sets

  int state_size() const { return 3 + 2 * num_bases; }
  int State(int node, int c) const { return states + node * state_size() + c; }
  int Platform(int node, int axis) const { return State(node, axis); }
  int Base(int node, int j, int axis) const { return State(node, 3 + 2 * j + axis); }
  int Velocity(int node, int c) const { return velocities + (node - 1) * state_size() + c; }
  int Margin(int node) const { return margins + node - 1; }
  int Capacity(int node, int j) const { return capacities + (node - 1) * num_bases + j; }
  int num_variables() const { return capacities + (num_nodes - 1) * num_bases; }
  // The points where the pose constraints hold: nodes 1..N-1 (the paper's steps 2..N).
  static constexpr bool kHeadingVariables = false;
  int num_points() const { return num_nodes - 1; }
  int PlatformVar(int q, int axis) const { return Platform(q + 1, axis); }
  int BaseVar(int q, int j, int axis) const { return Base(q + 1, j, axis); }
  int CapacityVar(int q, int j) const { return Capacity(q + 1, j); }
  int MarginVar(int q) const { return Margin(q + 1); }
  std::string PointName(int q) const { return "step " + std::to_string(q + 2); }
  double PointTime(int q) const { return (q + 1) * dt; }
  int bases() const { return num_bases; }

  // The configuration component (model/configuration.h) of state component c.
  static int ConfigComponent(int c) {
    return c < 3 ? Config::Platform(c) : Config::Base((c - 3) / 2, (c - 3) % 2);
  }
};

}  // namespace mcdpr
