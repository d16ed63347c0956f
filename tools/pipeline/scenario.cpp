#include "pipeline/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "objects/error.hpp"
#include "planner/taxonomy.hpp"

namespace graspsim::pipeline {
namespace {

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

template <typename T>
T get(const YAML::Node& n, const std::string& key, const std::string& file) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(file, "'" + key + "' has a bad value", line_of(n));
  }
}

void check_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where,
                const std::string& file) {
  if (!map.IsMap()) throw InputError(file, "'" + where + "' must be a map", line_of(map));
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) throw InputError(file, "unknown key '" + key + "' in " + where, line_of(kv.first));
  }
}

double positive(const YAML::Node& n, const std::string& key, const std::string& file, bool allow_zero = false) {
  const double v = get<double>(n, key, file);
  if (!(allow_zero ? v >= 0.0 : v > 0.0)) throw InputError(file, "'" + key + "' must be " + (allow_zero ? "non-negative" : "positive"), line_of(n));
  return v;
}

std::string resolve(const std::string& base_file, const std::string& path) {
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(base_file).parent_path() / p;
  return p.lexically_normal().string();
}

}  // namespace

bool is_scenario_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".yaml" && ext != ".yml") return false;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["object"] && !root["primitive"] && !root["mesh"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

Scenario load_scenario(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "cannot read the scenario file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "YAML syntax error: " + e.msg, e.mark.line + 1);
  }
  Scenario s;
  s.file = path;
  s.name = std::filesystem::path(path).stem().string();
  check_keys(root, {"name", "object", "robot", "mode", "grasps", "seed", "rejected_fraction", "friction", "types", "grasps_per_type",
                    "placement", "physics", "test", "description"},
             "the scenario", path);
  if (!root["object"]) throw InputError(path, "the scenario names no 'object'");
  if (root["name"]) s.name = get<std::string>(root["name"], "name", path);
  s.object_path = resolve(path, get<std::string>(root["object"], "object", path));
  if (root["robot"]) s.robot_path = resolve(path, get<std::string>(root["robot"], "robot", path));
  if (root["mode"]) {
    const std::string mode = get<std::string>(root["mode"], "mode", path);
    if (mode == "arm") s.floating_hand = false;
    else if (mode == "floating_hand" || mode == "floating-hand") s.floating_hand = true;
    else throw InputError(path, "'mode' must be arm or floating_hand, not '" + mode + "'", line_of(root["mode"]));
  }
  if (root["grasps"]) {
    s.grasps = get<int>(root["grasps"], "grasps", path);
    if (s.grasps < 1) throw InputError(path, "'grasps' must be at least 1", line_of(root["grasps"]));
  }
  if (root["seed"]) s.seed = get<unsigned long long>(root["seed"], "seed", path);
  if (root["rejected_fraction"]) {
    s.rejected_fraction = get<double>(root["rejected_fraction"], "rejected_fraction", path);
    if (!(s.rejected_fraction >= 0.0 && s.rejected_fraction <= 1.0))
      throw InputError(path, "'rejected_fraction' must be in [0, 1]", line_of(root["rejected_fraction"]));
  }
  if (root["friction"]) s.friction = positive(root["friction"], "friction", path, true);
  if (root["grasps_per_type"]) s.grasps_per_type = get<bool>(root["grasps_per_type"], "grasps_per_type", path);
  if (root["types"]) {
    if (!root["types"].IsSequence()) throw InputError(path, "'types' must be a list", line_of(root["types"]));
    // Parsed as the comma-separated list of `plan --types`, so that both report a bad name the same way.
    std::string joined;
    for (const auto& t : root["types"]) {
      if (!joined.empty()) joined += ",";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on a + chain
      joined += get<std::string>(t, "types", path);
    }
    if (!joined.empty()) s.types = parse_grasp_types(joined, path);
  }
  if (const YAML::Node p = root["placement"]) {
    check_keys(p, {"object_xy", "table_top_z"}, "placement", path);
    if (p["object_xy"]) {
      const auto v = get<std::vector<double>>(p["object_xy"], "object_xy", path);
      if (v.size() != 2) throw InputError(path, "'object_xy' needs 2 numbers", line_of(p["object_xy"]));
      s.object_xy_W = Eigen::Vector2d(v[0], v[1]);
    }
    if (p["table_top_z"]) s.table_top_z = get<double>(p["table_top_z"], "table_top_z", path);
  }
  if (const YAML::Node p = root["physics"]) {
    check_keys(p, {"time_step", "solver_iterations", "gravity", "friction_anchors", "self_collision", "lock_spread_joints",
                   "base_tracking_gain"},
               "physics", path);
    if (p["time_step"]) s.physics.time_step_s = positive(p["time_step"], "time_step", path);
    if (p["solver_iterations"]) {
      s.physics.solver_iterations = get<int>(p["solver_iterations"], "solver_iterations", path);
      if (s.physics.solver_iterations < 1) throw InputError(path, "'solver_iterations' must be at least 1", line_of(p["solver_iterations"]));
    }
    if (p["gravity"]) s.physics.gravity_mps2 = positive(p["gravity"], "gravity", path, true);
    if (p["friction_anchors"]) s.physics.friction_anchors = get<bool>(p["friction_anchors"], "friction_anchors", path);
    if (p["self_collision"]) s.physics.self_collision = get<bool>(p["self_collision"], "self_collision", path);
    if (p["lock_spread_joints"]) s.physics.lock_spread_joints = get<bool>(p["lock_spread_joints"], "lock_spread_joints", path);
    if (p["base_tracking_gain"]) {
      s.physics.base_tracking_gain = positive(p["base_tracking_gain"], "base_tracking_gain", path);
      if (s.physics.base_tracking_gain > 1.0)
        throw InputError(path, "'base_tracking_gain' must be in (0, 1]", line_of(p["base_tracking_gain"]));
    }
  }
  if (const YAML::Node t = root["test"]) {
    TrialSettings& ts = s.trial;
    check_keys(t, {"grip_effort_fraction", "touch_effort_fraction", "balanced_grip", "squeeze", "lift", "hold",
                   "gravity_test", "gravity_phase", "shake_test", "shake", "drop", "approach", "home_to_pregrasp",
                   "close_speed", "settle", "physics_failure"},
               "test", path);
    if (t["grip_effort_fraction"]) ts.grip_effort_fraction = positive(t["grip_effort_fraction"], "grip_effort_fraction", path);
    if (t["touch_effort_fraction"])
      ts.touch_effort_fraction = positive(t["touch_effort_fraction"], "touch_effort_fraction", path);
    if (t["balanced_grip"]) ts.balanced_grip = get<bool>(t["balanced_grip"], "balanced_grip", path);
    if (t["squeeze"]) ts.squeeze_rad = positive(t["squeeze"], "squeeze", path);
    if (t["lift"]) ts.lift_m = positive(t["lift"], "lift", path, true);
    if (t["hold"]) ts.hold_s = positive(t["hold"], "hold", path, true);
    if (t["gravity_test"]) ts.gravity_test = get<bool>(t["gravity_test"], "gravity_test", path);
    if (t["gravity_phase"]) ts.gravity_phase_s = positive(t["gravity_phase"], "gravity_phase", path, true);
    if (t["shake_test"]) ts.shake_test = get<bool>(t["shake_test"], "shake_test", path);
    if (t["approach"]) ts.approach_s = positive(t["approach"], "approach", path);
    if (t["home_to_pregrasp"]) ts.home_to_pregrasp_s = positive(t["home_to_pregrasp"], "home_to_pregrasp", path);
    if (t["close_speed"]) ts.close_speed_rad_s = positive(t["close_speed"], "close_speed", path);
    if (t["settle"]) ts.settle_s = positive(t["settle"], "settle", path, true);
    if (const YAML::Node sh = t["shake"]) {
      check_keys(sh, {"translation", "translation_hz", "rotation_deg", "rotation_hz", "cycles"}, "test.shake", path);
      if (sh["translation"]) ts.shake_translation_m = positive(sh["translation"], "translation", path, true);
      if (sh["translation_hz"]) ts.shake_translation_hz = positive(sh["translation_hz"], "translation_hz", path);
      if (sh["rotation_deg"]) ts.shake_rotation_deg = positive(sh["rotation_deg"], "rotation_deg", path, true);
      if (sh["rotation_hz"]) ts.shake_rotation_hz = positive(sh["rotation_hz"], "rotation_hz", path);
      if (sh["cycles"]) {
        ts.shake_cycles = get<int>(sh["cycles"], "cycles", path);
        if (ts.shake_cycles < 1) throw InputError(path, "'cycles' must be at least 1", line_of(sh["cycles"]));
      }
    }
    if (const YAML::Node d = t["drop"]) {
      check_keys(d, {"distance", "rotation_deg", "min_hand_links"}, "test.drop", path);
      if (d["distance"]) ts.drop_distance_m = positive(d["distance"], "distance", path);
      if (d["rotation_deg"]) ts.drop_rotation_deg = positive(d["rotation_deg"], "rotation_deg", path);
      if (d["min_hand_links"]) ts.min_hand_links = get<int>(d["min_hand_links"], "min_hand_links", path);
    }
    if (const YAML::Node f = t["physics_failure"]) {
      check_keys(f, {"penetration", "object_speed", "below_table", "scene_distance"}, "test.physics_failure", path);
      if (f["penetration"]) ts.failure_penetration_m = positive(f["penetration"], "penetration", path);
      if (f["object_speed"]) ts.failure_object_speed_mps = positive(f["object_speed"], "object_speed", path);
      if (f["below_table"]) ts.failure_below_table_m = positive(f["below_table"], "below_table", path);
      if (f["scene_distance"]) ts.failure_scene_distance_m = positive(f["scene_distance"], "scene_distance", path);
    }
  }
  return s;
}

}  // namespace graspsim::pipeline
