// SPDX-License-Identifier: BSD-3-Clause
// The controlled stop of a differential-drive robot: what the replanner falls back to when no
// revision of its motion can be taken (orchestration/replanner.h).
#pragma once

#include "mcdpr/kinematics/drive_state.h"
#include "mcdpr/model/scenario.h"
#include "mcdpr/trajectory/drive_profile.h"

namespace mcdpr {

// The controlled stop from `state`: each wheel's speed a cubic from its speed and acceleration to
// rest, the platform two Hermite pieces from its position, velocity and acceleration to rest (its
// acceleration continuous, zero at the end), over the shortest multiple of `step` (at least two)
// that keeps every wheel speed and acceleration, base speed and platform speed within its bound.
DriveProfile ControlledStop(const Scenario& scenario, const DriveState& state, double step);

}  // namespace mcdpr
