// SPDX-License-Identifier: BSD-3-Clause
// The layout of a robot configuration, the one vector every module passes around:
//   x = [p_x p_y p_z | b1_x b1_y theta_1 | ... | bp_x bp_y theta_p]
// the platform position P, then for each base M_j its reference point O_bj and its heading theta_j
// (the angle from F0's x axis to the base frame's x axis, its driving direction), all in F0
// (m, rad). Motion samples keep their velocities and accelerations in the same layout.
// Every index into a configuration goes through this type, so that a change of the layout is a
// change of this file.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "mcdpr/common/throw.h"

namespace mcdpr {

struct Config {
  static constexpr int kPlatformSize = 3;
  static constexpr int kBaseSize = 3;  // x, y, heading

  static constexpr int Size(int num_bases) { return kPlatformSize + kBaseSize * num_bases; }
  static constexpr int Platform(int axis) { return axis; }
  // Component `axis` (0: x, 1: y) of base j's reference point.
  static constexpr int Base(int j, int axis = 0) { return kPlatformSize + kBaseSize * j + axis; }
  static constexpr int Heading(int j) { return kPlatformSize + kBaseSize * j + 2; }
  // The base a component belongs to, or -1 for the platform.
  static constexpr int BaseOfComponent(int c) {
    return c < kPlatformSize ? -1 : (c - kPlatformSize) / kBaseSize;
  }
  static constexpr bool IsHeading(int c) {
    return c >= kPlatformSize && (c - kPlatformSize) % kBaseSize == 2;
  }

  // The number of bases of a configuration of `size` entries; throws when no count fits.
  static int NumBases(Eigen::Index size) {
    // A configuration has 3 + 3 p entries.
    MCDPR_THROW_UNLESS(size >= kPlatformSize && (size - kPlatformSize) % kBaseSize == 0, size);
    return static_cast<int>((size - kPlatformSize) / kBaseSize);
  }

  template <class V>
  static auto PlatformOf(V&& x) {
    return x.template head<kPlatformSize>();
  }
  template <class V>
  static auto BaseOf(V&& x, int j) {
    return x.template segment<2>(Base(j));
  }
};

}  // namespace mcdpr
