#include "pipeline/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "objects/error.hpp"
#include "objects/yaml_reader.hpp"
#include "planner/taxonomy.hpp"

namespace graspsim::pipeline {
namespace {

// The shared YAML reader with scenario keys quoted in messages, as users write them ("'grasps' must be ...").
class ScenarioReader : public YamlReader {
 public:
  using YamlReader::YamlReader;
  static std::string quoted(const std::string& key) { return "'" + key + "'"; }
  std::string string(const YAML::Node& n, const std::string& key) const { return text(n, quoted(key)); }
  std::string path(const YAML::Node& n, const std::string& key) const { return YamlReader::path(n, quoted(key)); }
  double number(const YAML::Node& n, const std::string& key) const { return YamlReader::number(n, quoted(key)); }
  double positive(const YAML::Node& n, const std::string& key) const { return YamlReader::positive(n, quoted(key)); }
  double non_negative(const YAML::Node& n, const std::string& key) const {
    return YamlReader::non_negative(n, quoted(key));
  }
  bool boolean(const YAML::Node& n, const std::string& key) const { return YamlReader::boolean(n, quoted(key)); }
  // A whole number of at least `min`.
  long long at_least(const YAML::Node& n, const std::string& key, long long min) const {
    const long long v = integer(n, quoted(key));
    if (v < min) fail(n, quoted(key) + " must be at least " + std::to_string(min));
    return v;
  }
};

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
  const ScenarioReader r(path);
  const YAML::Node root = r.load("cannot read the scenario file");
  Scenario s;
  s.file = path;
  s.name = std::filesystem::path(path).stem().string();
  r.require_map(root, "a scenario file");
  r.allow_keys(root, {"name", "object", "robot", "mode", "grasps", "seed", "rejected_fraction", "friction", "types",
                      "grasps_per_type", "placement", "physics", "test", "description", "trials", "min_j", "taxonomy",
                      "scene", "expect", "contact_sets", "simulate_contact_sets"},
               "the scenario");
  if (!root["object"]) throw InputError(path, "the scenario names no 'object'");
  if (root["name"]) s.name = r.string(root["name"], "name");
  s.object_path = r.path(root["object"], "object");
  if (root["robot"]) s.robot_path = r.path(root["robot"], "robot");
  if (root["mode"]) {
    const std::string mode = r.string(root["mode"], "mode");
    if (mode == "arm") s.floating_hand = false;
    else if (mode == "floating_hand" || mode == "floating-hand") s.floating_hand = true;
    else r.fail(root["mode"], "'mode' must be arm or floating_hand, not '" + mode + "'");
  }
  if (root["grasps"]) s.grasps = static_cast<int>(r.at_least(root["grasps"], "grasps", 1));
  if (root["seed"]) s.seed = static_cast<unsigned long long>(r.at_least(root["seed"], "seed", 0));
  if (root["rejected_fraction"]) {
    s.rejected_fraction = r.number(root["rejected_fraction"], "rejected_fraction");
    if (!(s.rejected_fraction >= 0.0 && s.rejected_fraction <= 1.0))
      r.fail(root["rejected_fraction"], "'rejected_fraction' must be in [0, 1]");
  }
  if (root["friction"]) s.friction = r.non_negative(root["friction"], "friction");
  if (root["grasps_per_type"]) s.grasps_per_type = r.boolean(root["grasps_per_type"], "grasps_per_type");
  if (root["types"]) {
    if (!root["types"].IsSequence()) r.fail(root["types"], "'types' must be a list");
    // Parsed as the comma-separated list of `plan --types`, so that both report a bad name the same way.
    std::string joined;
    for (const auto& t : root["types"]) {
      const std::string name = r.string(t, "types");
      if (!grasp_type_from_string(name))  // here, where the line is known
        r.fail(t, "unknown grasp type '" + name + "' (expected pinch, spherical, thumb_supported_pinch, "
                  "palm_supported_pinch)");
      if (!joined.empty()) joined += ",";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on a + chain
      joined += name;
    }
    if (!joined.empty()) s.types = parse_grasp_types(joined, path);
  }
  if (root["trials"]) s.planner_trials = static_cast<int>(r.at_least(root["trials"], "trials", 1));
  if (root["min_j"]) s.min_J = r.non_negative(root["min_j"], "min_j");
  if (root["taxonomy"]) s.taxonomy_path = r.path(root["taxonomy"], "taxonomy");
  if (const YAML::Node sc = root["scene"]) {
    r.require_map(sc, "'scene'");
    r.allow_keys(sc, {"table", "object", "robot_base"}, "scene");
    if (const YAML::Node t = sc["table"]) {
      r.allow_keys(t, {"height", "size", "center"}, "scene.table");
      if (t["height"]) s.table_top_z = r.positive(t["height"], "height");
      if (t["size"]) {
        s.table_size = r.vector<2>(t["size"], "'scene.table.size'");
        if (!(s.table_size->minCoeff() > 0.0)) r.fail(t["size"], "'scene.table.size' must be positive");
      }
      if (t["center"]) s.table_center_xy = r.vector<2>(t["center"], "'scene.table.center'");
    }
    if (const YAML::Node o = sc["object"]) {
      r.allow_keys(o, {"xy", "yaw_deg"}, "scene.object");
      if (o["xy"]) s.object_xy_W = r.vector<2>(o["xy"], "'scene.object.xy'");
      if (o["yaw_deg"]) s.object_yaw_rad = r.number(o["yaw_deg"], "yaw_deg") * M_PI / 180.0;
    }
    if (const YAML::Node b = sc["robot_base"]) {
      r.allow_keys(b, {"position"}, "scene.robot_base");
      if (b["position"]) s.robot_base_S = r.vector<3>(b["position"], "'scene.robot_base.position'");
    }
  }
  if (const YAML::Node e = root["expect"]) {
    r.require_map(e, "'expect'");
    r.allow_keys(e, {"found", "min_j", "held", "agreement", "force_closure", "j_order"}, "expect");
    auto type_of = [&](const YAML::Node& n, const std::string& key) {
      const std::string name = r.string(n, key);
      const std::optional<GraspType> type = grasp_type_from_string(name);
      if (!type) r.fail(n, "unknown grasp type '" + name + "' in '" + key + "'");
      return *type;
    };
    if (const YAML::Node f = e["found"]) {
      if (!f.IsSequence()) r.fail(f, "'expect.found' must be a list of grasp types");
      for (const auto& t : f) s.expect.found.push_back(type_of(t, "expect.found"));
    }
    if (e["min_j"]) s.expect.min_J = r.non_negative(e["min_j"], "expect.min_j");
    if (const YAML::Node h = e["held"]) {
      if (!h.IsMap()) r.fail(h, "'expect.held' must map grasp types to true or false");
      for (const auto& kv : h) s.expect.held.emplace_back(type_of(kv.first, "expect.held"), r.boolean(kv.second, "expect.held"));
    }
    if (const YAML::Node f = e["force_closure"]) {
      if (!f.IsMap()) r.fail(f, "'expect.force_closure' must map contact-set names to true or false");
      for (const auto& kv : f)
        s.expect.force_closure.emplace_back(r.string(kv.first, "expect.force_closure"),
                                            r.boolean(kv.second, "expect.force_closure"));
    }
    if (const YAML::Node o = e["j_order"]) {
      if (!o.IsSequence() || o.size() < 2) r.fail(o, "'expect.j_order' must list at least two contact-set names");
      for (const auto& n : o) s.expect.J_order.push_back(r.string(n, "expect.j_order"));
    }
    if (e["agreement"]) {
      s.expect.agreement = r.number(e["agreement"], "expect.agreement");
      if (!(*s.expect.agreement >= 0.0 && *s.expect.agreement <= 1.0))
        r.fail(e["agreement"], "'expect.agreement' must be in [0, 1]");
    }
  }
  if (const YAML::Node sets = root["contact_sets"]) {
    if (!sets.IsSequence() || sets.size() == 0) r.fail(sets, "'contact_sets' must be a non-empty list");
    for (const auto& set : sets) {
      r.require_map(set, "a contact set");
      r.allow_keys(set, {"name", "contacts"}, "contact_sets");
      ContactSet cs;
      cs.name = r.string(r.required(set, "name", "a contact set"), "name");
      for (const ContactSet& other : s.contact_sets)
        if (other.name == cs.name) r.fail(set["name"], "contact set '" + cs.name + "' is named twice");
      const YAML::Node contacts = r.required(set, "contacts", "a contact set");
      if (!contacts.IsSequence() || contacts.size() == 0) r.fail(contacts, "'contacts' must be a non-empty list");
      for (const auto& c : contacts) {
        r.require_map(c, "a contact");
        r.allow_keys(c, {"position", "normal"}, "a contact");
        Contact contact;
        contact.position = r.vector<3>(r.required(c, "position", "a contact"), "'position'");
        const Eigen::Vector3d n = r.vector<3>(r.required(c, "normal", "a contact"), "'normal'");
        if (!(n.norm() > 1e-12)) r.fail(c["normal"], "'normal' must not be zero");
        contact.normal = n.normalized();
        cs.contacts.push_back(contact);
      }
      s.contact_sets.push_back(std::move(cs));
    }
  }
  if (const YAML::Node sim = root["simulate_contact_sets"]) {
    s.simulate_contact_sets = r.boolean(sim, "simulate_contact_sets");
    if (s.contact_sets.empty()) r.fail(sim, "'simulate_contact_sets' needs 'contact_sets'");
    for (const ContactSet& set : s.contact_sets)
      if (s.simulate_contact_sets && set.contacts.size() != 3)
        r.fail(sim, "contact set '" + set.name + "' has " + std::to_string(set.contacts.size()) +
                        " contacts; a simulated set is a pinch of three (thumb, F1, F2)");
  }
  auto names_a_set = [&](const std::string& name) {
    return std::any_of(s.contact_sets.begin(), s.contact_sets.end(), [&](const ContactSet& c) { return c.name == name; });
  };
  for (const auto& [name, fc] : s.expect.force_closure)
    if (!names_a_set(name)) r.fail(root["expect"]["force_closure"], "'expect.force_closure' names no contact set '" + name + "'");
  for (const std::string& name : s.expect.J_order)
    if (!names_a_set(name)) r.fail(root["expect"]["j_order"], "'expect.j_order' names no contact set '" + name + "'");
  if (const YAML::Node p = root["placement"]) {
    r.allow_keys(p, {"object_xy", "table_top_z"}, "placement");
    if (p["object_xy"]) s.object_xy_W = r.vector<2>(p["object_xy"], "'object_xy'");
    if (p["table_top_z"]) s.table_top_z = r.number(p["table_top_z"], "table_top_z");
  }
  if (const YAML::Node p = root["physics"]) {
    r.allow_keys(p, {"time_step", "solver_iterations", "gravity", "friction_anchors", "self_collision",
                     "lock_spread_joints", "warm_started_gjk", "flat_contact_patches", "base_tracking_gain",
                     "collider"},
                 "physics");
    if (p["time_step"]) s.physics.time_step_s = r.positive(p["time_step"], "time_step");
    if (p["solver_iterations"])
      s.physics.solver_iterations = static_cast<int>(r.at_least(p["solver_iterations"], "solver_iterations", 1));
    if (p["gravity"]) s.physics.gravity_mps2 = r.non_negative(p["gravity"], "gravity");
    if (p["friction_anchors"]) s.physics.friction_anchors = r.boolean(p["friction_anchors"], "friction_anchors");
    if (p["self_collision"]) s.physics.self_collision = r.boolean(p["self_collision"], "self_collision");
    if (p["lock_spread_joints"]) s.physics.lock_spread_joints = r.boolean(p["lock_spread_joints"], "lock_spread_joints");
    if (p["warm_started_gjk"]) s.physics.warm_started_gjk = r.boolean(p["warm_started_gjk"], "warm_started_gjk");
    if (p["flat_contact_patches"])
      s.physics.flat_contact_patches = r.boolean(p["flat_contact_patches"], "flat_contact_patches");
    if (p["base_tracking_gain"]) {
      s.physics.base_tracking_gain = r.number(p["base_tracking_gain"], "base_tracking_gain");
      if (!(s.physics.base_tracking_gain > 0.0 && s.physics.base_tracking_gain <= 1.0))
        r.fail(p["base_tracking_gain"], "'base_tracking_gain' must be in (0, 1]");
    }
    if (const YAML::Node c = p["collider"]) {
      r.allow_keys(c, {"max_hull_vertices", "max_hulls", "decomposition_triangles", "concavity"}, "physics.collider");
      ColliderSettings& cs = s.physics.collider;
      if (c["max_hull_vertices"])
        cs.max_hull_vertices = static_cast<int>(r.at_least(c["max_hull_vertices"], "max_hull_vertices", 4));
      if (c["max_hulls"]) cs.max_hulls = static_cast<int>(r.at_least(c["max_hulls"], "max_hulls", 1));
      if (c["decomposition_triangles"])
        cs.decomposition_triangles =
            static_cast<int>(r.at_least(c["decomposition_triangles"], "decomposition_triangles", 4));
      if (c["concavity"]) cs.concavity = r.positive(c["concavity"], "concavity");
    }
  }
  if (const YAML::Node t = root["test"]) {
    TrialSettings& ts = s.trial;
    r.allow_keys(t, {"grip_effort_fraction", "touch_effort_fraction", "touch_hold_fraction", "touch_approach",
                     "balanced_grip", "squeeze",
                     "lift", "hold", "gravity_test", "gravity_phase", "shake_test", "shake", "drop", "approach",
                     "home_to_pregrasp", "close_speed", "settle", "physics_failure", "torque_test", "torque_lever", "probe_phase",
                     "breakaway_test", "grip"},
                 "test");
    if (t["grip_effort_fraction"]) ts.grip_effort_fraction = r.positive(t["grip_effort_fraction"], "grip_effort_fraction");
    if (t["touch_effort_fraction"])
      ts.touch_effort_fraction = r.positive(t["touch_effort_fraction"], "touch_effort_fraction");
    if (t["touch_hold_fraction"]) ts.touch_hold_fraction = r.positive(t["touch_hold_fraction"], "touch_hold_fraction");
    if (t["touch_approach"]) ts.touch_approach = r.boolean(t["touch_approach"], "touch_approach");
    if (t["balanced_grip"]) ts.balanced_grip = r.boolean(t["balanced_grip"], "balanced_grip");
    if (t["squeeze"]) ts.squeeze_rad = r.positive(t["squeeze"], "squeeze");
    if (t["lift"]) ts.lift_m = r.non_negative(t["lift"], "lift");
    if (t["hold"]) ts.hold_s = r.non_negative(t["hold"], "hold");
    if (t["gravity_test"]) ts.gravity_test = r.boolean(t["gravity_test"], "gravity_test");
    if (t["gravity_phase"]) ts.gravity_phase_s = r.non_negative(t["gravity_phase"], "gravity_phase");
    if (t["shake_test"]) ts.shake_test = r.boolean(t["shake_test"], "shake_test");
    if (t["approach"]) ts.approach_s = r.positive(t["approach"], "approach");
    if (t["home_to_pregrasp"]) ts.home_to_pregrasp_s = r.positive(t["home_to_pregrasp"], "home_to_pregrasp");
    if (t["close_speed"]) ts.close_speed_rad_s = r.positive(t["close_speed"], "close_speed");
    if (t["settle"]) ts.settle_s = r.non_negative(t["settle"], "settle");
    if (const YAML::Node f = t["physics_failure"]) {
      r.allow_keys(f, {"penetration", "object_speed", "below_table", "scene_distance"}, "test.physics_failure");
      if (f["penetration"]) ts.failure_penetration_m = r.positive(f["penetration"], "penetration");
      if (f["object_speed"]) ts.failure_object_speed_mps = r.positive(f["object_speed"], "object_speed");
      if (f["below_table"]) ts.failure_below_table_m = r.positive(f["below_table"], "below_table");
      if (f["scene_distance"]) ts.failure_scene_distance_m = r.positive(f["scene_distance"], "scene_distance");
    }
    if (t["torque_test"]) ts.torque_test = r.boolean(t["torque_test"], "torque_test");
    if (t["torque_lever"]) s.grip.torque_lever_fraction = r.positive(t["torque_lever"], "torque_lever");
    if (t["probe_phase"]) ts.probe_phase_s = r.positive(t["probe_phase"], "probe_phase");
    if (t["breakaway_test"]) ts.breakaway_test = r.boolean(t["breakaway_test"], "breakaway_test");
    if (const YAML::Node g = t["grip"]) {
      r.allow_keys(g, {"force_control", "safety_factor", "friction_factor", "max_normal_force"}, "test.grip");
      if (g["force_control"]) s.grip.force_control = r.boolean(g["force_control"], "force_control");
      if (g["safety_factor"]) s.grip.safety_factor = r.positive(g["safety_factor"], "safety_factor");
      if (g["friction_factor"]) {
        s.grip.friction_factor = r.positive(g["friction_factor"], "friction_factor");
        if (s.grip.friction_factor > 1.0) r.fail(g["friction_factor"], "'friction_factor' must be in (0, 1]");
      }
      if (g["max_normal_force"]) s.grip.max_normal_force_n = r.positive(g["max_normal_force"], "max_normal_force");
    }
    if (const YAML::Node sh = t["shake"]) {
      r.allow_keys(sh, {"peak_accel", "translation_hz", "peak_angular_accel", "rotation_hz", "cycles"}, "test.shake");
      if (sh["peak_accel"]) ts.shake_peak_accel_mps2 = r.non_negative(sh["peak_accel"], "peak_accel");
      if (sh["translation_hz"]) ts.shake_translation_hz = r.positive(sh["translation_hz"], "translation_hz");
      if (sh["peak_angular_accel"])
        ts.shake_peak_angular_accel_radps2 = r.non_negative(sh["peak_angular_accel"], "peak_angular_accel");
      if (sh["rotation_hz"]) ts.shake_rotation_hz = r.positive(sh["rotation_hz"], "rotation_hz");
      if (sh["cycles"]) ts.shake_cycles = static_cast<int>(r.at_least(sh["cycles"], "cycles", 1));
    }
    if (const YAML::Node d = t["drop"]) {
      r.allow_keys(d, {"distance", "rotation_deg", "min_hand_links"}, "test.drop");
      if (d["distance"]) ts.drop_distance_m = r.positive(d["distance"], "distance");
      if (d["rotation_deg"]) ts.drop_rotation_deg = r.positive(d["rotation_deg"], "rotation_deg");
      if (d["min_hand_links"]) ts.min_hand_links = static_cast<int>(r.at_least(d["min_hand_links"], "min_hand_links", 0));
    }
  }
  return s;
}

}  // namespace graspsim::pipeline
