// SPDX-License-Identifier: BSD-3-Clause
// Internal: the blocks of the paper's transcription alone (transcription.h): its Euler steps and
// the base-motion cost of Eq. 13.
#pragma once

#include <string>

#include "mcdpr/planning/transcription_layout.h"
#include "point_layout.h"

namespace mcdpr::detail {

// x_i[c] - x_{i-1}[c] - dt xdot_i[c] = 0 for node i >= 1 and state component c.
struct EulerElement {
  static constexpr int kVars = 3;
  static constexpr bool kLinear = true;
  TranscriptionLayout layout;
  double dt;
  int num_elements() const { return (layout.num_nodes - 1) * layout.state_size(); }
  int rows_per_element() const { return 1; }
  int Node(int e) const { return 1 + e / layout.state_size(); }
  int Component(int e) const { return e % layout.state_size(); }
  void Variables(int e, int* index) const {
    index[0] = layout.State(Node(e), Component(e));
    index[1] = layout.State(Node(e) - 1, Component(e));
    index[2] = layout.Velocity(Node(e), Component(e));
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = *hi = 0; }
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    out[0] = v[0] - v[1] - dt * v[2];
  }
  std::string Label(int e, int) const {
    return Step(Node(e)) + ": Euler step of state " + std::to_string(Component(e));
  }
};

// k2 |b_j,i - b_j,i-1|^2 = k2 dt^2 |bdot_j,i|^2 (Eq. 13, second term, through Eq. 11).
struct BaseMotionCostElement {
  static constexpr int kVars = 2;
  TranscriptionLayout layout;
  double weight, dt;
  int num_elements() const { return (layout.num_nodes - 1) * layout.num_bases; }
  int Node(int e) const { return 1 + e / layout.num_bases; }
  int Base(int e) const { return e % layout.num_bases; }
  int rows_per_element() const { return 1; }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 2; ++a) index[a] = layout.Velocity(Node(e), 3 + 2 * Base(e) + a);
  }
  void RowBounds(int, int, double*, double*) const {}
  template <class T>
  void Evaluate(int, const T* v, T* out) const {
    out[0] = (weight * dt * dt) * (v[0] * v[0] + v[1] * v[1]);
  }
  std::string Label(int e, int) const { return Step(Node(e)) + ": base motion cost"; }
};

}  // namespace mcdpr::detail
