// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include "mcdpr/io/input_file.h"
#include "mcdpr/model/validation.h"

namespace mcdpr::io {
namespace {

constexpr std::size_t kMaxFileBytes = 4 << 20;  // scenarios are small; refuse huge files up front
constexpr int kMaxDepth = 16;                   // no valid scenario nests deeper than this
// YAML nodes, aliases expanded: the largest scenario the validation takes has 16 moving
// obstacles of 10 000 [t, x, y] points, 4 nodes each (640 000), beside a few thousand others.
constexpr long kMaxNodes = 1000000;

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Nesting depth of a document, up to `limit`; `budget` counts the nodes visited and stops the
// walk at zero, since aliases can make a small file a tree of billions of nodes.
int Depth(const YAML::Node& node, int limit, long& budget) {
  if (limit <= 0 || --budget < 0) return 1;
  int deepest = 0;
  if (node.IsMap()) {
    for (const auto& kv : node) {
      deepest = std::max(deepest, Depth(kv.second, limit - 1, budget));
      if (budget < 0) break;
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) {
      deepest = std::max(deepest, Depth(item, limit - 1, budget));
      if (budget < 0) break;
    }
  } else {
    return 0;
  }
  return deepest + 1;
}

// Reads nodes of one document, remembering where each key path was for later messages.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& message) const {
    throw ScenarioError(Where(mark) + (path.empty() ? "(top level)" : path) + ": " + message);
  }

  std::string Where(const YAML::Mark& mark) const {
    if (mark.is_null()) return source_ + ": ";
    return source_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) +
           ": ";
  }

  // The mark of the longest recorded prefix of path (validation issues carry paths only).
  YAML::Mark MarkOf(const std::string& path) const {
    std::string p = path;
    while (!p.empty()) {
      auto it = marks_.find(p);
      if (it != marks_.end()) return it->second;
      const std::size_t cut = p.find_last_of(".[");
      if (cut == std::string::npos) break;
      p = p.substr(0, cut);
    }
    return YAML::Mark::null_mark();
  }

  // A map whose keys must all be in `allowed`; an unknown key gets a did-you-mean.
  void ExpectMap(const YAML::Node& node, const std::string& path,
                 const std::vector<std::string>& allowed) {
    Record(node, path);
    if (!node.IsMap()) Fail(node.Mark(), path, "must be a mapping (key: value)");
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) Fail(kv.first.Mark(), path, "keys must be plain names");
      const std::string key = kv.first.Scalar();
      const std::string full = Join(path, key);
      if (!seen.insert(key).second) Fail(kv.first.Mark(), full, "duplicate key");
      if (key == "<<") {
        Fail(kv.first.Mark(), full,
             "YAML merge keys are not supported: write the keys out, or use base_defaults for "
             "what the bases share");
      }
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string best;
        int best_distance = 4;
        for (const std::string& candidate : allowed) {
          const int d = EditDistance(key, candidate);
          if (d < best_distance) best_distance = d, best = candidate;
        }
        Fail(kv.first.Mark(), full,
             "unknown key" + (best.empty() ? std::string() : " (did you mean '" + best + "'?)"));
      }
      Record(kv.second, full);
    }
  }

  YAML::Node Required(const YAML::Node& map, const std::string& path, const std::string& key) {
    YAML::Node child = map[key];
    if (!child) Fail(map.Mark(), Join(path, key), "missing required key");
    return child;
  }

  double Number(const YAML::Node& node, const std::string& path) {
    if (!node.IsScalar()) Fail(node.Mark(), path, "must be a number");
    const std::string text = node.Scalar();
    double value = 0;
    try {
      std::size_t used = 0;
      value = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      // YAML spellings of infinity and NaN are numbers too, and they are rejected below.
      std::string lower = text;
      std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
      if (lower == ".nan" || lower == ".inf" || lower == "-.inf" || lower == "+.inf") {
        Fail(node.Mark(), path, "must be a finite number (got " + text + ")");
      }
      Fail(node.Mark(), path, "must be a number (got '" + text + "')");
    }
    if (!std::isfinite(value))
      Fail(node.Mark(), path, "must be a finite number (got " + text + ")");
    return value;
  }

  int Integer(const YAML::Node& node, const std::string& path) {
    const double v = Number(node, path);
    if (v != std::floor(v) || std::abs(v) > 1e9) Fail(node.Mark(), path, "must be an integer");
    return static_cast<int>(v);
  }

  std::string Text(const YAML::Node& node, const std::string& path) {
    if (!node.IsScalar()) Fail(node.Mark(), path, "must be a string");
    return node.Scalar();
  }

  bool Bool(const YAML::Node& node, const std::string& path) {
    Record(node, path);
    const std::string text = node.IsScalar() ? node.Scalar() : "";
    if (text == "true") return true;
    if (text != "false") Fail(node.Mark(), path, "must be true or false");
    return false;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const YAML::Node& node, const std::string& path) {
    if (!node.IsSequence() || node.size() != N) {
      Fail(node.Mark(), path, "must be a list of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = Number(node[i], path + "[" + std::to_string(i) + "]");
    return v;
  }

  YAML::Node Sequence(const YAML::Node& node, const std::string& path) {
    Record(node, path);
    if (!node.IsSequence()) Fail(node.Mark(), path, "must be a list");
    return node;
  }

  // Required child `key` of `map` (at `path`), read as a number / vector.
  double NumberAt(const YAML::Node& map, const std::string& path, const std::string& key) {
    return Number(Required(map, path, key), Join(path, key));
  }
  template <int N>
  Eigen::Matrix<double, N, 1> VectorAt(const YAML::Node& map, const std::string& path,
                                       const std::string& key) {
    return Vector<N>(Required(map, path, key), Join(path, key));
  }
  // Optional `name` of a list entry; entries without one are named prefix + (index + 1).
  std::string NameAt(const YAML::Node& map, const std::string& path, const std::string& prefix,
                     std::size_t index) {
    return map["name"] ? Text(map["name"], Join(path, "name")) : prefix + std::to_string(index + 1);
  }
  // Calls read(entry, entry_path, index) for every entry of the optional list map[key], each entry
  // a mapping with keys from `allowed`.
  template <class Read>
  void Entries(const YAML::Node& map, const std::string& path, const std::string& key,
               const std::vector<std::string>& allowed, Read&& read) {
    if (!map[key]) return;
    const std::string list_path = Join(path, key);
    const YAML::Node list = Sequence(map[key], list_path);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string entry_path = Index(list_path, i);
      ExpectMap(list[i], entry_path, allowed);
      read(list[i], entry_path, i);
    }
  }

  void Record(const YAML::Node& node, const std::string& path) { marks_[path] = node.Mark(); }

  // A base's field taken from robot.base_defaults: what is wrong with it is said once, where it
  // is written, not once per base.
  void Alias(const std::string& path, const std::string& written_at) {
    aliases_.emplace_back(path, written_at);
  }
  std::string Aliased(const std::string& path) const {
    for (const auto& [from, to] : aliases_) {
      const bool under =
          path.size() > from.size() && (path[from.size()] == '.' || path[from.size()] == '[');
      if (path.rfind(from, 0) == 0 && (path.size() == from.size() || under))
        return to + path.substr(from.size());
    }
    return path;
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string Index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

 private:
  std::string source_;
  std::map<std::string, YAML::Mark> marks_;
  std::vector<std::pair<std::string, std::string>> aliases_;
};

// In the order they are read: whether a base is fixed and carries its own cables decides which of
// the others it must have.
const std::vector<std::string> kBaseFields = {"fixed",
                                              "cables",
                                              "exit_height",
                                              "radius",
                                              "mass",
                                              "cog",
                                              "footprint",
                                              "wheel_radius",
                                              "wheel_separation",
                                              "max_wheel_speed",
                                              "max_wheel_acceleration",
                                              "wheel_friction",
                                              "start_heading",
                                              "drum_radius"};
// Optional base fields; a missing one keeps the BaseSpec default (examples/FORMAT.md, README).
const std::set<std::string> kOptionalBaseFields = {
    "max_wheel_acceleration", "wheel_friction", "start_heading", "drum_radius", "cables", "fixed"};
// What a fixed base need not have (it never moves and cannot tip: FORMAT.md, "General robots").
const std::set<std::string> kOptionalForFixedBases = {
    "radius", "mass", "cog", "footprint", "wheel_radius", "wheel_separation", "max_wheel_speed"};
// Without max_wheel_acceleration a wheel reaches max_wheel_speed in this time.
constexpr double kDefaultSpeedUpTime = 1.0;  // s

// Base fields come from the base entry when present there, else from robot.base_defaults.
void ReadBaseField(Reader& r, const std::string& key, const YAML::Node& entry,
                   const YAML::Node& defaults, const std::string& path, BaseSpec& base) {
  // yaml-cpp nodes rebind badly once invalid, so pick the source before making the handle.
  const bool own = static_cast<bool>(entry[key]);
  const bool shared = !own && defaults && defaults[key];
  const std::string where = Reader::Join(shared ? "robot.base_defaults" : path, key);
  const YAML::Node node = own ? entry[key] : shared ? defaults[key] : YAML::Node();
  if (shared) r.Alias(Reader::Join(path, key), where);
  if (!own && !shared) {
    if (kOptionalBaseFields.count(key)) return;
    if (base.fixed && kOptionalForFixedBases.count(key)) return;
    if (key == "exit_height" && !base.cables.empty()) return;  // ignored beside its cables
    r.Fail(entry.Mark(), Reader::Join(path, key),
           "missing (neither in the base entry nor in robot.base_defaults)");
  }
  if (key == "exit_height") base.exit_height = r.Number(node, where);
  if (key == "radius") base.radius = r.Number(node, where);
  if (key == "mass") base.mass = r.Number(node, where);
  if (key == "cog") base.cog = r.Vector<3>(node, where);
  if (key == "wheel_radius") base.wheel_radius = r.Number(node, where);
  if (key == "wheel_separation") base.wheel_separation = r.Number(node, where);
  if (key == "max_wheel_speed") base.max_wheel_speed = r.Number(node, where);
  if (key == "max_wheel_acceleration") base.max_wheel_acceleration = r.Number(node, where);
  if (key == "wheel_friction") base.wheel_friction = r.Number(node, where);
  if (key == "start_heading") base.start_heading = r.Number(node, where);
  if (key == "drum_radius") base.drum_radius = r.Number(node, where);
  if (key == "fixed") base.fixed = r.Bool(node, where);
  if (key == "cables") {
    r.Sequence(node, where);
    base.cables.clear();
    for (std::size_t k = 0; k < node.size(); ++k) {
      const std::string at = Reader::Index(where, k);
      r.ExpectMap(node[k], at, {"name", "exit", "attachment"});
      base.cables.push_back({r.NameAt(node[k], at, base.name + ".", k),
                             r.VectorAt<3>(node[k], at, "exit"),
                             r.VectorAt<3>(node[k], at, "attachment")});
    }
  }
  if (key == "footprint") {
    r.Sequence(node, where);
    base.footprint.clear();
    for (std::size_t i = 0; i < node.size(); ++i) {
      base.footprint.push_back(r.Vector<2>(node[i], Reader::Index(where, i)));
    }
  }
}

Robot ReadRobot(Reader& r, const YAML::Node& node) {
  r.ExpectMap(node, "robot",
              {"gravity", "platform", "cables", "base_defaults", "bases", "min_base_distance",
               "tipping_heading"});
  Robot robot;
  robot.gravity = r.NumberAt(node, "robot", "gravity");
  const YAML::Node platform = r.Required(node, "robot", "platform");
  r.ExpectMap(platform, "robot.platform", {"mass", "inertia", "size"});
  robot.platform_mass = r.NumberAt(platform, "robot.platform", "mass");
  if (platform["inertia"])
    robot.platform_inertia = r.VectorAt<3>(platform, "robot.platform", "inertia");
  if (platform["size"]) robot.platform_size = r.VectorAt<3>(platform, "robot.platform", "size");

  const YAML::Node cables = r.Required(node, "robot", "cables");
  const std::string at = "robot.cables";
  r.ExpectMap(cables, at, {"tension_min", "tension_max", "length_min", "length_max"});
  robot.cables = {r.NumberAt(cables, at, "tension_min"), r.NumberAt(cables, at, "tension_max"),
                  r.NumberAt(cables, at, "length_min"), r.NumberAt(cables, at, "length_max")};

  const YAML::Node defaults = node["base_defaults"];
  if (defaults) r.ExpectMap(defaults, "robot.base_defaults", kBaseFields);
  std::vector<std::string> entry_keys = kBaseFields;
  entry_keys.insert(entry_keys.end(), {"name", "start"});
  r.Required(node, "robot", "bases");
  r.Entries(node, "robot", "bases", entry_keys,
            [&](const YAML::Node& entry, const std::string& path, std::size_t j) {
              BaseSpec base;
              base.name = r.NameAt(entry, path, "M", j);
              base.start = r.VectorAt<2>(entry, path, "start");
              for (const std::string& key : kBaseFields) {
                ReadBaseField(r, key, entry, defaults, path, base);
              }
              const char* accel = "max_wheel_acceleration";
              if (!entry[accel] && !(defaults && defaults[accel]))
                base.max_wheel_acceleration = base.max_wheel_speed / kDefaultSpeedUpTime;
              robot.bases.push_back(base);
            });
  robot.min_base_distance = r.NumberAt(node, "robot", "min_base_distance");
  if (node["tipping_heading"]) {
    const std::string mode = r.Text(node["tipping_heading"], "robot.tipping_heading");
    if (mode == "fixed") {
      robot.tipping_heading = TippingHeading::kFixed;
    } else if (mode == "worst_case") {
      robot.tipping_heading = TippingHeading::kWorstCase;
    } else {
      r.Fail(node["tipping_heading"].Mark(), "robot.tipping_heading",
             "must be 'fixed' or 'worst_case' (got '" + mode + "')");
    }
  }
  return robot;
}

Environment ReadEnvironment(Reader& r, const YAML::Node& node) {
  const std::string path = "environment";
  r.ExpectMap(node, path, {"floor", "safety_margin", "tables", "obstacles", "moving_obstacles"});
  Environment env;
  const YAML::Node floor = r.Required(node, path, "floor");
  r.ExpectMap(floor, "environment.floor", {"x", "y"});
  const Eigen::Vector2d fx = r.VectorAt<2>(floor, "environment.floor", "x");
  const Eigen::Vector2d fy = r.VectorAt<2>(floor, "environment.floor", "y");
  env.floor_min = {fx[0], fy[0]};
  env.floor_max = {fx[1], fy[1]};
  env.safety_margin = node["safety_margin"] ? r.NumberAt(node, path, "safety_margin") : 0.0;
  r.Entries(
      node, path, "tables", {"name", "center", "size", "height"},
      [&](const YAML::Node& e, const std::string& at, std::size_t i) {
        env.tables.push_back(Table{r.NameAt(e, at, "T", i), r.VectorAt<2>(e, at, "center"),
                                   r.VectorAt<2>(e, at, "size"), r.NumberAt(e, at, "height")});
      });
  r.Entries(
      node, path, "obstacles", {"name", "center", "radius", "height"},
      [&](const YAML::Node& e, const std::string& at, std::size_t i) {
        env.obstacles.push_back(Obstacle{r.NameAt(e, at, "O", i), r.VectorAt<2>(e, at, "center"),
                                         r.NumberAt(e, at, "radius"), r.NumberAt(e, at, "height")});
      });
  r.Entries(
      node, path, "moving_obstacles", {"name", "radius", "height", "path"},
      [&](const YAML::Node& e, const std::string& at, std::size_t i) {
        MovingObstacle o{
            r.NameAt(e, at, "MO", i), r.NumberAt(e, at, "radius"), r.NumberAt(e, at, "height"), {}};
        const std::string where = Reader::Join(at, "path");
        const YAML::Node points = r.Sequence(r.Required(e, at, "path"), where);
        for (std::size_t k = 0; k < points.size(); ++k) {
          const Eigen::Vector3d txy = r.Vector<3>(points[k], Reader::Index(where, k));
          o.path.push_back({txy[0], txy.tail<2>()});
        }
        env.moving_obstacles.push_back(std::move(o));
      });
  return env;
}

Task ReadTask(Reader& r, const YAML::Node& node) {
  const std::string path = "task";
  r.ExpectMap(node, path,
              {"start", "start_orientation", "dt", "steps", "waypoints", "required_wrench"});
  Task task;
  task.start = r.VectorAt<3>(node, path, "start");
  if (node["start_orientation"])
    task.start_orientation = r.VectorAt<3>(node, path, "start_orientation");
  task.dt = r.NumberAt(node, path, "dt");
  task.steps = r.Integer(r.Required(node, path, "steps"), "task.steps");
  r.Required(node, path, "waypoints");
  r.Entries(node, path, "waypoints", {"name", "step", "position", "orientation"},
            [&](const YAML::Node& e, const std::string& at, std::size_t i) {
              Waypoint w{r.NameAt(e, at, "P", i),
                         r.Integer(r.Required(e, at, "step"), at + ".step"),
                         r.VectorAt<3>(e, at, "position")};
              if (e["orientation"]) w.orientation = r.VectorAt<3>(e, at, "orientation");
              task.waypoints.push_back(w);
            });
  if (node["required_wrench"]) {
    const YAML::Node rws = node["required_wrench"];
    r.ExpectMap(rws, "task.required_wrench", {"disturbance"});
    if (const YAML::Node d = rws["disturbance"]) {
      // Three forces, or forces and moments (a rigid platform's: FORMAT.md).
      const std::string at = "task.required_wrench.disturbance";
      if (d.IsSequence() && d.size() == 6) {
        const Eigen::Matrix<double, 6, 1> six = r.Vector<6>(d, at);
        task.disturbance = six.head<3>();
        task.moment_disturbance = six.tail<3>();
      } else if (d.IsSequence() && d.size() != 3) {
        r.Fail(d.Mark(), at, "must be a list of 3 numbers (forces) or 6 (forces and moments)");
      } else {
        task.disturbance = r.Vector<3>(d, at);
      }
    }
  }
  return task;
}

PlannerSettings ReadPlanner(Reader& r, const YAML::Node& node) {
  r.ExpectMap(node, "planner",
              {"weights", "max_speed", "platform_z", "max_tilt", "max_angular_speed"});
  PlannerSettings s;
  const YAML::Node weights = r.Required(node, "planner", "weights");
  r.ExpectMap(weights, "planner.weights", {"capacity_margin", "base_motion"});
  s.weight_capacity_margin = r.NumberAt(weights, "planner.weights", "capacity_margin");
  s.weight_base_motion = r.NumberAt(weights, "planner.weights", "base_motion");
  const YAML::Node speed = r.Required(node, "planner", "max_speed");
  r.ExpectMap(speed, "planner.max_speed", {"platform", "base"});
  s.max_speed_platform = r.NumberAt(speed, "planner.max_speed", "platform");
  s.max_speed_base = r.NumberAt(speed, "planner.max_speed", "base");
  const Eigen::Vector2d z = r.VectorAt<2>(node, "planner", "platform_z");
  s.platform_z_min = z[0];
  s.platform_z_max = z[1];
  if (node["max_tilt"]) s.max_tilt = r.NumberAt(node, "planner", "max_tilt");
  if (node["max_angular_speed"])
    s.max_angular_speed = r.NumberAt(node, "planner", "max_angular_speed");
  return s;
}

// The 1-based line where a second YAML document starts, or 0. yaml-cpp's LoadAll cannot be used
// to count documents (see below), so the markers are found in the text: a `---` line after
// content, or content after a `...` line. Both are document boundaries wherever they stand at
// the start of a line (YAML forbids them inside scalars there).
int SecondDocumentLine(const std::string& text) {
  bool content = false, ended = false;
  int line = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view l(text.data() + begin, end - begin);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    ++line;
    begin = end + 1;
    const auto marker = [&](std::string_view m) {
      return l.substr(0, 3) == m && (l.size() == 3 || l[3] == ' ' || l[3] == '\t');
    };
    const std::size_t first = l.find_first_not_of(" \t");
    const bool blank = first == std::string_view::npos || l[first] == '#';
    if (marker("---")) {
      if (content || ended) return line;
      const std::size_t after = l.find_first_not_of(" \t", 3);  // "--- value" holds content
      content = after != std::string_view::npos && l[after] != '#';
    } else if (marker("...")) {
      ended = true;
    } else if (!blank && l[0] != '%') {
      if (ended) return line;
      content = true;
    }
  }
  return 0;
}

}  // namespace

Scenario LoadScenarioText(const std::string& text, const std::string& source) {
  Reader r(source);
  if (text.size() > kMaxFileBytes) {
    throw ScenarioError(source + ": file is " + std::to_string(text.size()) +
                        " bytes, above the limit of " + std::to_string(kMaxFileBytes) +
                        " for a scenario");
  }
  if (text.find('\0') != std::string::npos) {
    throw ScenarioError(source + ": not a text file (it contains NUL bytes)");
  }
  if (const int line = SecondDocumentLine(text)) {
    throw ScenarioError(source + ":" + std::to_string(line) +
                        ":1: a second YAML document: a scenario file holds one");
  }
  YAML::Node root;
  try {
    // YAML::Load, not LoadAll: yaml-cpp 0.7's LoadAll allocates without bound on some 10-byte
    // inputs (found by the fuzzer); a second document is found by SecondDocumentLine.
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(r.Where(e.mark) + "YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) {
    // Old Mac line endings (CR only) make one long comment line of a whole file.
    const bool cr_only =
        text.find('\r') != std::string::npos && text.find('\n') == std::string::npos;
    throw ScenarioError(source + (cr_only ? ": CR-only line endings (convert them to LF or CRLF): "
                                            "no scenario read"
                                          : ": empty file, expected a scenario"));
  }
  long budget = kMaxNodes;
  const int depth = Depth(root, kMaxDepth + 1, budget);
  if (budget < 0) {
    throw ScenarioError(r.Where(root.Mark()) + "document has more than " +
                        std::to_string(kMaxNodes) +
                        " YAML nodes once its aliases are expanded: not a scenario");
  }
  if (depth > kMaxDepth) {
    throw ScenarioError(r.Where(root.Mark()) + "document nests deeper than " +
                        std::to_string(kMaxDepth) + " levels: not a scenario");
  }
  try {
    r.ExpectMap(root, "", {"format", "name", "robot", "environment", "task", "planner"});
    const std::string format = r.Text(r.Required(root, "", "format"), "format");
    if (format != "mcdpr-scenario/1") {
      r.Fail(root["format"].Mark(), "format", "must be 'mcdpr-scenario/1' (got '" + format + "')");
    }
    Scenario s;
    s.name =
        root["name"] ? r.Text(root["name"], "name") : std::filesystem::path(source).stem().string();
    s.robot = ReadRobot(r, r.Required(root, "", "robot"));
    s.environment = ReadEnvironment(r, r.Required(root, "", "environment"));
    s.task = ReadTask(r, r.Required(root, "", "task"));
    s.planner = ReadPlanner(r, r.Required(root, "", "planner"));
    const std::vector<ValidationIssue> issues = ValidateScenario(s);
    if (!issues.empty()) {
      std::string message;
      std::set<std::string> said;
      for (const ValidationIssue& issue : issues) {
        const std::string path = r.Aliased(issue.path);
        const std::string line = r.Where(r.MarkOf(path)) + path + ": " + issue.message;
        if (!said.insert(line).second) continue;
        if (!message.empty()) message += "\n";
        message += line;
      }
      throw ScenarioError(message);
    }
    return s;
  } catch (const YAML::Exception& e) {
    // yaml-cpp throws on malformed conversions deep inside; keep its position.
    throw ScenarioError(r.Where(e.mark) + "invalid scenario: " + e.msg);
  }
}

std::string ReadScenarioFile(const std::string& path) {
  return ReadInputFile(path, "scenario", kMaxFileBytes);
}

Scenario LoadScenarioFile(const std::string& path) {
  return LoadScenarioText(ReadScenarioFile(path), path);
}

}  // namespace mcdpr::io
