// SPDX-License-Identifier: BSD-3-Clause
// Deterministic random tasks: what the planner is judged on beyond the bundled scenarios
// (docs/benchmarks.md, the random-task suite). The same seed gives the same scenario on every
// machine: the draws come from a SplitMix64 stream, not from the standard library's
// distributions, whose algorithms are the implementation's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"

namespace mcdpr {

// A base of MoPICK (Turtlebot/Kobuki with a mast, as in the bundled scenarios), its wheel
// acceleration left to be set: 1.2 m exit height, 0.25 m radius, 9 kg, 0.3 m square footprint.
BaseSpec MoPickBase(const std::string& name, const Eigen::Vector2d& start);

// A variant of a task, as a user edits one: waypoints moved by up to +-0.4 m (+-0.15 m in z,
// within platform_z), tables and obstacles by up to +-0.3 m, each base's start heading drawn
// from [-pi, pi), the time step scaled by 0.6-1.6 with the waypoints kept at their times, and
// the platform's mass scaled by 0.7-1.3.
Scenario VariantOf(const Scenario& task, std::uint64_t seed);

// A room of its own: a 5-9 m by 4-7 m floor, 3 to 8 MoPICK-like bases on a ring around the
// platform's start, 2 to 4 waypoints up to 3 m apart with a table under some of them, 0 to 3
// cylindrical obstacles clear of the waypoints, and the time between waypoints from the distance
// at half the platform's max_speed plus time to turn the bases.
Scenario RandomRoom(std::uint64_t seed);

// Task `index` of the suite: even indices are variants of `tasks` in turn (index / 2 over
// them), odd ones random rooms; the seed of each is derived from `index`.
Scenario SuiteTask(const std::vector<Scenario>& tasks, int index);

}  // namespace mcdpr
