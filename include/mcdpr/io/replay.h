// SPDX-License-Identifier: BSD-3-Clause
// The 3D replay of report.html: the scene (floor, tables, obstacles, the bases' keep-out
// outlines, waypoints, the robot's geometry) and one or more tracks (a planned, simulated or
// compared motion), as the JSON the page's viewer (src/io/replay/viewer.js) reads:
//   floor {min, max}; tables [{name, center, size, height}]; obstacles [{name, center, radius,
//   height}]; moving_obstacles [{name, radius, height, path: [t0, x0, y0, t1, ...]}]; keep_out
//   [{name, outline: [x0, y0, x1, y1, ...]}]; bases [{name, footprint: [x0, y0, ...] (base frame),
//   radius, exit_height}]; tension {min, max}; waypoints [{name, position}]; tracks [{name, t: [n],
//   platform: [3 n], bases: [3 p n] (x, y, heading of each base, frame after frame), tensions: [p
//   n] (null: none feasible), mu: [n] (null: unknown)}].
// Positions are rounded to 0.1 mm, angles to 1e-4 rad and forces to 1 mN: the viewer needs no
// more, and the page stays small (scenario 1's plan page is about 1.6 MB, most of it three.js).
#pragma once

#include <string>
#include <vector>

#include "mcdpr/model/scenario.h"
#include "mcdpr/trajectory/replay_track.h"

namespace mcdpr::io {

// The scene of `scenario` with its tracks, as JSON text safe to place in an HTML <script>
// element (no "</" in it).
std::string ReplaySceneJson(const Scenario& scenario, const std::vector<ReplayTrack>& tracks);

}  // namespace mcdpr::io
