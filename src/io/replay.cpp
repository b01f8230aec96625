// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/replay.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "mcdpr/model/configuration.h"
#include "mcdpr/model/geometry.h"
#include "mcdpr/planning/keep_out_region.h"

namespace mcdpr::io {
namespace {

using nlohmann::json;

// v rounded to a multiple of 1/scale; NaN and infinities become null (JSON has neither). The
// division by the exact scale gives the double nearest the decimal, which prints short.
json Rounded(double v, double scale) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * scale) / scale;
}

constexpr double kMetre = 1e4, kRadian = 1e4, kNewton = 1e3, kSecond = 1e4;

json Point(const Eigen::Vector2d& p) { return {Rounded(p.x(), kMetre), Rounded(p.y(), kMetre)}; }
json Point(const Eigen::Vector3d& p) {
  return {Rounded(p.x(), kMetre), Rounded(p.y(), kMetre), Rounded(p.z(), kMetre)};
}

// The boundary rho = 1 of a keep-out region, x = A sgn(cos s) |cos s|^(2/q), as a closed outline.
json Outline(const KeepOutRegion& r) {
  constexpr int kPoints = 96;
  json outline = json::array();
  for (int k = 0; k < kPoints; ++k) {
    const double s = 2 * M_PI * k / kPoints;
    const double c = std::cos(s), n = std::sin(s);
    const double e = 2.0 / r.exponent;
    outline.push_back(Rounded(
        r.center.x() + r.semi_axes.x() * std::copysign(std::pow(std::abs(c), e), c), kMetre));
    outline.push_back(Rounded(
        r.center.y() + r.semi_axes.y() * std::copysign(std::pow(std::abs(n), e), n), kMetre));
  }
  return outline;
}

json Track(const ReplayTrack& track, int p) {
  json t = json::array(), platform = json::array(), bases = json::array(), tensions = json::array(),
       mu = json::array();
  for (const ReplayFrame& f : track.frames) {
    t.push_back(Rounded(f.t, kSecond));
    for (int a = 0; a < Config::kPlatformSize; ++a) {
      platform.push_back(Rounded(f.x(Config::Platform(a)), kMetre));
    }
    for (int j = 0; j < p; ++j) {
      bases.push_back(Rounded(f.x(Config::Base(j, 0)), kMetre));
      bases.push_back(Rounded(f.x(Config::Base(j, 1)), kMetre));
      bases.push_back(Rounded(f.x(Config::Heading(j)), kRadian));
      tensions.push_back(f.tensions.size() == p ? Rounded(f.tensions(j), kNewton) : json(nullptr));
    }
    mu.push_back(Rounded(f.capacity_margin, kNewton));
  }
  return {{"name", track.name},   {"t", t},  {"platform", platform}, {"bases", bases},
          {"tensions", tensions}, {"mu", mu}};
}

}  // namespace

std::string ReplaySceneJson(const Scenario& scenario, const std::vector<ReplayTrack>& tracks) {
  const Environment& env = scenario.environment;
  const Robot& robot = scenario.robot;
  const int p = robot.num_bases();
  json scene;
  scene["floor"] = {{"min", Point(env.floor_min)}, {"max", Point(env.floor_max)}};
  scene["tables"] = json::array();
  for (const Table& t : env.tables) {
    scene["tables"].push_back({{"name", t.name},
                               {"center", Point(t.center)},
                               {"size", Point(t.size)},
                               {"height", Rounded(t.height, kMetre)}});
  }
  scene["obstacles"] = json::array();
  for (const Obstacle& o : env.obstacles) {
    scene["obstacles"].push_back({{"name", o.name},
                                  {"center", Point(o.center)},
                                  {"radius", Rounded(o.radius, kMetre)},
                                  {"height", Rounded(o.height, kMetre)}});
  }
  scene["moving_obstacles"] = json::array();
  for (const MovingObstacle& o : env.moving_obstacles) {
    json path = json::array();
    for (const ObstacleWaypoint& w : o.path) {
      path.push_back(Rounded(w.t, kSecond));
      path.push_back(Rounded(w.position.x(), kMetre));
      path.push_back(Rounded(w.position.y(), kMetre));
    }
    scene["moving_obstacles"].push_back({{"name", o.name},
                                         {"radius", Rounded(o.radius, kMetre)},
                                         {"height", Rounded(o.height, kMetre)},
                                         {"path", path}});
  }
  // The regions the bases' reference points keep out of (Eq. 18), for the widest base.
  double inflation = 0;
  for (const BaseSpec& b : robot.bases) inflation = std::max(inflation, Inflation(b, env));
  scene["keep_out"] = json::array();
  for (const KeepOutRegion& r : MakeKeepOutRegions(env, inflation)) {
    scene["keep_out"].push_back({{"name", r.name}, {"outline", Outline(r)}});
  }
  scene["bases"] = json::array();
  for (const BaseSpec& b : robot.bases) {
    json footprint = json::array();
    for (const Eigen::Vector2d& c : b.footprint) {
      footprint.push_back(Rounded(c.x(), kMetre));
      footprint.push_back(Rounded(c.y(), kMetre));
    }
    scene["bases"].push_back({{"name", b.name},
                              {"footprint", footprint},
                              {"radius", Rounded(b.radius, kMetre)},
                              {"exit_height", Rounded(b.exit_height, kMetre)}});
  }
  scene["tension"] = {{"min", robot.cables.tension_min}, {"max", robot.cables.tension_max}};
  scene["waypoints"] = json::array();
  for (const Waypoint& w : scenario.task.waypoints) {
    scene["waypoints"].push_back({{"name", w.name}, {"position", Point(w.position)}});
  }
  scene["tracks"] = json::array();
  for (const ReplayTrack& t : tracks) scene["tracks"].push_back(Track(t, p));
  // Names are the user's: escaped so that no "</script>" can end the element early.
  std::string text = scene.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string safe;
  safe.reserve(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] == '<' && k + 1 < text.size() && text[k + 1] == '/') {
      safe += "<\\/";
      ++k;
    } else {
      safe += text[k];
    }
  }
  return safe;
}

}  // namespace mcdpr::io
