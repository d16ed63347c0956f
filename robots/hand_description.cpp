#include "robots/hand_description.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <stdexcept>

#include "objects/error.hpp"
#include "objects/yaml_reader.hpp"
#include "robots/kinematics.hpp"
#include "robots/mount.hpp"

namespace graspsim {

int RobotDescription::thumb() const {
  for (int i = 0; i < static_cast<int>(fingers.size()); ++i)
    if (fingers[i].role == FingerRole::thumb) return i;
  return -1;
}

int RobotDescription::finger_index(const std::string& finger_name) const {
  for (int i = 0; i < static_cast<int>(fingers.size()); ++i)
    if (fingers[i].name == finger_name) return i;
  return -1;
}

int RobotDescription::finger_of(HandPart part) const {
  if (part == HandPart::thumb) return thumb();
  if (part != HandPart::finger1 && part != HandPart::finger2) return -1;
  int seen = 0;
  for (int i = 0; i < static_cast<int>(fingers.size()); ++i)
    if (fingers[i].role != FingerRole::thumb && seen++ == (part == HandPart::finger1 ? 0 : 1)) return i;
  return -1;
}

HandPart RobotDescription::part_of_finger(int finger) const {
  for (HandPart part : kHandFingers)
    if (finger_of(part) == finger && finger >= 0) return part;
  return HandPart::none;
}

std::string RobotDescription::part_name(HandPart part) const {
  if (part == HandPart::palm) return "palm";
  const int f = finger_of(part);
  return f >= 0 ? fingers[f].name : "";
}

std::vector<int> RobotDescription::arm_q_indices() const {
  std::vector<int> out;
  for (int j : arm_joints) out.push_back(model.joints[j].q_index);
  return out;
}

std::vector<int> RobotDescription::hand_q_indices() const {
  std::vector<int> out;
  for (const auto& finger : fingers)
    for (int j : finger.joints)
      if (model.joints[j].q_index >= 0 &&
          std::find(out.begin(), out.end(), model.joints[j].q_index) == out.end())
        out.push_back(model.joints[j].q_index);
  return out;
}

Eigen::VectorXd RobotDescription::apply_preshape(GraspType grasp_type, const Eigen::VectorXd& q) const {
  if (std::find(std::begin(kAllGraspTypes), std::end(kAllGraspTypes), grasp_type) == std::end(kAllGraspTypes))
    throw std::invalid_argument("unknown grasp type " + std::to_string(static_cast<int>(grasp_type)));
  Eigen::VectorXd out = q;
  if (const auto it = preshapes.find(grasp_type); it != preshapes.end())
    for (const auto& [joint, angle] : it->second) out[model.joints[joint].q_index] = angle;
  return expand_mimic(model, out);
}

namespace {

namespace fs = std::filesystem;

// The shared YAML reader plus what a robot description names: links and joints of its URDF. Messages quote the
// key ("'palm.normal' must be a non-zero vector") as users write it.
class Reader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  YAML::Node require(const YAML::Node& parent, const std::string& key, const std::string& path) const {
    if (!parent.IsMap()) fail(parent, "'" + path + "' must be a mapping");
    const YAML::Node node = parent[key];
    if (!node) fail(parent, "missing key '" + (path.empty() ? key : path + "." + key) + "'");
    return node;
  }

  std::string string(const YAML::Node& node, const std::string& key) const { return text(node, quoted(key)); }
  double number(const YAML::Node& node, const std::string& key) const { return YamlReader::number(node, quoted(key)); }
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const YAML::Node& node, const std::string& key) const {
    return YamlReader::vector<N>(node, quoted(key));
  }
  Eigen::Vector3d unit(const YAML::Node& node, const std::string& key) const { return YamlReader::unit(node, quoted(key)); }

  int link(const RobotModel& model, const YAML::Node& node, const std::string& key) const {
    const std::string name = string(node, key);
    const int index = model.link_index(name);
    if (index < 0) fail(node, "'" + key + "' names link '" + name + "', which the URDF " + model.urdf_path + " lacks");
    return index;
  }

  int joint(const RobotModel& model, const YAML::Node& node, const std::string& key) const {
    const std::string name = string(node, key);
    const int index = model.joint_index(name);
    if (index < 0)
      fail(node, "'" + key + "' names joint '" + name + "', which the URDF " + model.urdf_path + " lacks");
    return index;
  }

 private:
  static std::string quoted(const std::string& key) { return "'" + key + "'"; }
};

bool is_ancestor(const RobotModel& model, int ancestor, int link) {
  for (int l = link;; l = model.joints[model.links[l].parent_joint].parent_link) {
    if (l == ancestor) return true;
    if (model.links[l].parent_joint < 0) return false;
  }
}

// couplings: {follower: {leader, ratio, offset}}, follower and leader finger joints: installed as mimics.
void apply_couplings(const Reader& r, const YAML::Node& couplings, const std::set<int>& finger_joints,
                     RobotModel& model) {
  if (!couplings.IsMap()) r.fail(couplings, "'couplings' must map follower joints to {leader, ratio, offset}");
  for (const auto& entry : couplings) {
    const int f = r.joint(model, entry.first, "couplings");
    const std::string key = "couplings." + model.joints[f].name;
    if (!finger_joints.count(f))
      r.fail(entry.first, "'" + key + "' names joint '" + model.joints[f].name + "', which is in no finger");
    if (model.joints[f].mimic)
      r.fail(entry.first, "'" + key + "': joint '" + model.joints[f].name + "' already mimics '" +
                              model.joints[model.joints[f].mimic->joint].name + "' in the URDF");
    r.allow_keys(entry.second, {"leader", "ratio", "offset"}, "'" + key + "'");
    const YAML::Node leader_node = r.required(entry.second, "leader", "'" + key + "'");
    const int l = r.joint(model, leader_node, key + ".leader");
    if (!finger_joints.count(l))
      r.fail(leader_node, "'" + key + ".leader' names joint '" + model.joints[l].name + "', which is in no finger");
    if (l == f) r.fail(leader_node, "'" + key + ".leader': joint '" + model.joints[f].name + "' cannot follow itself");
    Mimic coupling{l, 1.0, 0.0, true};
    if (entry.second["ratio"]) coupling.multiplier = r.number(entry.second["ratio"], key + ".ratio");
    if (coupling.multiplier == 0.0) r.fail(entry.second["ratio"], "'" + key + ".ratio' must not be 0");
    if (entry.second["offset"]) coupling.offset = r.number(entry.second["offset"], key + ".offset");
    model.joints[f].mimic = coupling;
  }
  for (const auto& entry : couplings) {
    const int f = model.joint_index(entry.first.as<std::string>());
    int steps = 0;
    for (const Joint* j = &model.joints[f]; j->mimic; j = &model.joints[j->mimic->joint])
      if (++steps > static_cast<int>(model.joints.size()))
        r.fail(entry.first, "'couplings': followers form a cycle through joint '" + model.joints[f].name + "'");
  }
}

// Every mimic (URDF or coupling) made to follow an independent joint directly, q_f = m q_root + o, and each
// independent joint's range narrowed to the values that keep its followers within theirs, so that solvers moving
// leaders within limits never push a follower past its own.
void resolve_mimic_chains(const Reader& r, const YAML::Node& couplings, RobotModel& model,
                          std::vector<std::string>& warnings) {
  for (Joint& joint : model.joints) {
    if (!joint.mimic) continue;
    Mimic resolved = *joint.mimic;
    while (const auto& next = model.joints[resolved.joint].mimic) {
      resolved.offset += resolved.multiplier * next->offset;
      resolved.multiplier *= next->multiplier;
      resolved.joint = next->joint;
    }
    joint.mimic = resolved;
  }
  for (const Joint& follower : model.joints) {
    if (!follower.mimic || follower.type == JointType::continuous || !(follower.lower < follower.upper)) continue;
    Joint& leader = model.joints[follower.mimic->joint];
    const bool limited = leader.lower < leader.upper;  // as the simulator reads limits
    const double m = follower.mimic->multiplier, o = follower.mimic->offset;
    const double a = (follower.lower - o) / m, b = (follower.upper - o) / m;
    const double lo = std::max(limited ? leader.lower : -INFINITY, std::min(a, b));
    const double hi = std::min(limited ? leader.upper : INFINITY, std::max(a, b));
    if (!(lo <= hi + 1e-12)) {
      const std::string what = "no value of joint '" + leader.name + "' within its limits keeps joint '" +
                               follower.name + "' within its own";
      if (follower.mimic->from_description && couplings && couplings[follower.name])
        r.fail(couplings[follower.name], "'couplings." + follower.name + "': " + what);
      // A URDF as shipped: said, and left as it is.
      warnings.push_back(model.urdf_path + ": mimic joint '" + follower.name + "': " + what + "; limits left as given");
      continue;
    }
    leader.lower = lo;
    leader.upper = std::max(lo, hi);
  }
}

}  // namespace

namespace {

RobotDescription load_description(const std::string& path, const YAML::Node& root,
                                  const std::vector<std::string>& package_paths, const UrdfLoadOptions& urdf_options) {
  const Reader r(path);
  if (!root.IsMap()) throw InputError(path, "a robot description must be a YAML mapping");
  static const std::set<std::string> known_keys{"name",          "urdf",          "mount", "arm",      "palm",
                                                "fingers",       "preshapes",     "couplings",
                                                "effort_overrides", "package_paths", "ik"};
  for (const auto& entry : root)
    if (!known_keys.count(entry.first.as<std::string>()))
      r.fail(entry.first, "unknown key '" + entry.first.as<std::string>() + "'");

  const fs::path yaml_dir = fs::absolute(fs::path(path)).parent_path();
  RobotDescription desc;
  desc.file = path;
  desc.name = root["name"] ? r.string(root["name"], "name") : fs::path(path).stem().string();

  // Package roots: the caller's first, then the description's own (relative to the YAML; "NAME=DIR" too).
  UrdfLoadOptions options = urdf_options;
  options.package_paths.insert(options.package_paths.begin(), package_paths.begin(), package_paths.end());
  if (const YAML::Node paths = root["package_paths"]) {
    if (!paths.IsSequence()) r.fail(paths, "'package_paths' must be a list of folders");
    for (const auto& p : paths) {
      std::string entry = r.string(p, "package_paths");
      const auto eq = entry.find('=');
      const std::string dir = eq == std::string::npos ? entry : entry.substr(eq + 1);
      fs::path d(dir);
      if (d.is_relative()) d = yaml_dir / d;
      options.package_paths.push_back((eq == std::string::npos ? "" : entry.substr(0, eq + 1)) +
                                      d.lexically_normal().string());
    }
  }
  const YAML::Node urdf_node = r.require(root, "urdf", "");
  fs::path urdf_path(r.string(urdf_node, "urdf"));
  if (urdf_path.is_relative()) urdf_path = yaml_dir / urdf_path;
  urdf_path = urdf_path.lexically_normal();
  {
    std::error_code ec;
    if (!fs::is_regular_file(urdf_path, ec))
      r.fail(urdf_node, "'urdf' names '" + urdf_path.string() + "', which does not exist");
  }
  desc.model = load_urdf(urdf_path.string(), options);
  RobotModel& model = desc.model;

  // mount: a hand from a URDF of its own, fixed to a link of `urdf` (the arm) at an offset.
  if (const YAML::Node mount = root["mount"]) {
    r.allow_keys(mount, {"urdf", "link", "xyz", "rpy", "joint"}, "'mount'");
    const std::string hand_urdf = r.path(r.required(mount, "urdf", "'mount'"), "'mount.urdf'");
    {
      std::error_code ec;
      if (!fs::is_regular_file(hand_urdf, ec))
        r.fail(mount["urdf"], "'mount.urdf' names '" + hand_urdf + "', which does not exist");
    }
    const int arm_link = r.link(model, r.required(mount, "link", "'mount'"), "mount.link");
    Eigen::Isometry3d X_AH = Eigen::Isometry3d::Identity();
    if (mount["xyz"]) X_AH.translation() = r.vector<3>(mount["xyz"], "mount.xyz");
    if (mount["rpy"]) {
      const Eigen::Vector3d rpy = r.vector<3>(mount["rpy"], "mount.rpy");
      // URDF's convention: fixed axes x, y, z, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
      X_AH.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    }
    const std::string joint_name = mount["joint"] ? r.string(mount["joint"], "mount.joint") : "hand_mount";
    const RobotModel hand = load_urdf(hand_urdf, options);
    try {
      model = mount_model(model, arm_link, hand, X_AH, joint_name);
    } catch (const std::invalid_argument& e) {
      r.fail(mount, std::string("'mount': ") + e.what());
    }
  }

  // effort_overrides: joint name -> effort limit.
  if (const YAML::Node overrides = root["effort_overrides"]) {
    if (!overrides.IsMap()) r.fail(overrides, "'effort_overrides' must map joint names to effort limits");
    for (const auto& entry : overrides) {
      const int j = r.joint(model, entry.first, "effort_overrides");
      const double effort = r.number(entry.second, "effort_overrides." + entry.first.as<std::string>());
      if (!(effort > 0)) r.fail(entry.second, "'effort_overrides." + model.joints[j].name + "' must be positive");
      model.joints[j].effort = effort;
    }
  }

  // ik: the arm IK's grasping tolerance and restart budget (the grasp pose solver and the self-test use them).
  if (const YAML::Node ik = root["ik"]) {
    if (!ik.IsMap()) r.fail(ik, "'ik' must be a mapping (position_tolerance, max_restarts)");
    for (const auto& entry : ik) {
      const std::string key = entry.first.as<std::string>();
      if (key == "position_tolerance") {
        desc.ik_position_tolerance_m = r.number(entry.second, "ik.position_tolerance");
        if (!(*desc.ik_position_tolerance_m > 0)) r.fail(entry.second, "'ik.position_tolerance' must be positive");
      } else if (key == "max_restarts") {
        const double n = r.number(entry.second, "ik.max_restarts");
        if (!(n >= 0 && n == std::floor(n))) r.fail(entry.second, "'ik.max_restarts' must be a whole number >= 0");
        desc.ik_max_restarts = static_cast<int>(n);
      } else {
        r.fail(entry.first, "unknown key 'ik." + key + "' (expected position_tolerance, max_restarts)");
      }
    }
  }

  // arm
  const YAML::Node arm = r.require(root, "arm", "");
  desc.arm_base_link = r.link(model, r.require(arm, "base_link", "arm"), "arm.base_link");
  desc.arm_tool_link = r.link(model, r.require(arm, "tool_link", "arm"), "arm.tool_link");
  if (!is_ancestor(model, desc.arm_base_link, desc.arm_tool_link))
    r.fail(arm, "arm chain is not connected: 'arm.base_link' " + model.links[desc.arm_base_link].name +
                    " is not an ancestor of 'arm.tool_link' " + model.links[desc.arm_tool_link].name);
  for (int j : joint_path(model, desc.arm_base_link, desc.arm_tool_link)) {
    if (model.joints[j].type == JointType::fixed) continue;
    if (model.joints[j].mimic)
      r.fail(arm, "arm chain joint '" + model.joints[j].name + "' is a mimic joint, which arm IK does not support");
    desc.arm_joints.push_back(j);
  }
  // base_link == tool_link describes a hand without an arm (floating-hand mode); otherwise the chain must move.
  if (desc.arm_joints.empty() && desc.arm_base_link != desc.arm_tool_link)
    r.fail(arm, "the arm chain from 'arm.base_link' to 'arm.tool_link' has no moving joint (give the same link "
                "for both to describe a hand without an arm)");

  // palm (an arm alone may leave it out: its tool link, normal +z)
  if (!root["palm"] && !root["fingers"]) desc.palm.link = desc.arm_tool_link;
  const YAML::Node palm = root["palm"] || root["fingers"] ? r.require(root, "palm", "") : YAML::Node(YAML::NodeType::Map);
  if (desc.palm.link < 0) {
    desc.palm.link = r.link(model, r.require(palm, "link", "palm"), "palm.link");
    if (!is_ancestor(model, desc.arm_tool_link, desc.palm.link))
      r.fail(palm["link"], "'palm.link' " + model.links[desc.palm.link].name + " is not the arm's tool link or below it");
    desc.palm.normal = r.unit(r.require(palm, "normal", "palm"), "palm.normal");
    if (palm["approach_offset"]) desc.palm.approach_offset = r.number(palm["approach_offset"], "palm.approach_offset");
    if (const YAML::Node patch = palm["patch"]) {
      desc.palm.patch_center = r.vector<3>(r.require(patch, "center", "palm.patch"), "palm.patch.center");
      desc.palm.patch_half_size = r.vector<2>(r.require(patch, "half_size", "palm.patch"), "palm.patch.half_size");
      if (!(desc.palm.patch_half_size.minCoeff() >= 0))
        r.fail(patch["half_size"], "'palm.patch.half_size' must not be negative");
    }
  }

  // fingers (none: an arm alone, for its IK self-test)
  const YAML::Node fingers = root["fingers"] ? root["fingers"] : YAML::Node(YAML::NodeType::Sequence);
  if (!fingers.IsSequence() || (fingers.size() != 3 && root["fingers"]))
    r.fail(fingers, "'fingers' must be a list of exactly three fingers (or absent, for an arm alone)");
  std::set<int> used_joints;
  for (std::size_t f = 0; f < fingers.size(); ++f) {
    const YAML::Node node = fingers[f];
    const std::string key = "fingers[" + std::to_string(f) + "]";
    FingerDescription finger;
    finger.name = r.string(r.require(node, "name", key), key + ".name");
    const std::string fkey = "finger '" + finger.name + "'";
    if (desc.finger_index(finger.name) >= 0) r.fail(node["name"], "two fingers are named '" + finger.name + "'");
    if (const YAML::Node role = node["role"]) {
      const std::string value = r.string(role, key + ".role");
      if (value == "thumb")
        finger.role = FingerRole::thumb;
      else if (value != "finger")
        r.fail(role, fkey + ": 'role' must be 'finger' or 'thumb', got '" + value + "'");
    }
    const YAML::Node joints = r.require(node, "joints", key);
    if (!joints.IsSequence() || joints.size() == 0)
      r.fail(joints, fkey + " has no joints: 'joints' must list its joints from base to tip");
    for (const auto& j : joints) {
      const int index = r.joint(model, j, fkey + " joints");
      if (model.joints[index].type == JointType::fixed)
        r.fail(j, fkey + ": joint '" + model.joints[index].name + "' is fixed; list only moving joints");
      if (!used_joints.insert(index).second)
        r.fail(j, fkey + ": joint '" + model.joints[index].name + "' is listed twice (in this or another finger)");
      if (std::find(desc.arm_joints.begin(), desc.arm_joints.end(), index) != desc.arm_joints.end())
        r.fail(j, fkey + ": joint '" + model.joints[index].name + "' belongs to the arm chain");
      finger.joints.push_back(index);
    }
    const YAML::Node closing = r.require(node, "closing", key);
    if (!closing.IsSequence() || closing.size() != joints.size())
      r.fail(closing, fkey + ": 'closing' must list one sign (-1, 0, +1) per joint (" +
                          std::to_string(joints.size()) + ")");
    for (const auto& c : closing) {
      const double sign = r.number(c, fkey + " closing");
      if (sign != -1 && sign != 0 && sign != 1) r.fail(c, fkey + ": closing signs must be -1, 0 or 1");
      finger.closing_sign.push_back(static_cast<int>(sign));
    }
    finger.tip_link = r.link(model, r.require(node, "tip_link", key), fkey + " tip_link");
    const YAML::Node pad = r.require(node, "pad", key);
    finger.pad_offset = r.vector<3>(r.require(pad, "offset", key + ".pad"), fkey + " pad.offset");
    finger.pad_normal = r.unit(r.require(pad, "normal", key + ".pad"), fkey + " pad.normal");

    // The joints must form one chain: each joint's child is an ancestor of the next joint, the first joint
    // hangs below the palm (or the arm tool link), and the last joint's child link leads to the tip link.
    for (std::size_t k = 0; k + 1 < finger.joints.size(); ++k) {
      const Joint& a = model.joints[finger.joints[k]];
      const Joint& b = model.joints[finger.joints[k + 1]];
      if (!is_ancestor(model, a.child_link, b.parent_link))
        r.fail(joints[k + 1], fkey + ": joints do not form a chain: '" + b.name + "' does not follow '" + a.name +
                                  "' (list them base to tip)");
      for (int j : joint_path(model, a.child_link, b.parent_link)) {
        if (model.joints[j].type == JointType::fixed) continue;
        if (std::find(finger.joints.begin(), finger.joints.end(), j) != finger.joints.end())
          r.fail(joints[k + 1], fkey + ": joints do not form a chain in order: '" + model.joints[j].name +
                                    "' lies between '" + a.name + "' and '" + b.name + "' (list them base to tip)");
        r.fail(joints[k + 1], fkey + ": moving joint '" + model.joints[j].name + "' between '" + a.name +
                                  "' and '" + b.name + "' is not listed");
      }
    }
    const Joint& first = model.joints[finger.joints.front()];
    const Joint& last = model.joints[finger.joints.back()];
    if (!is_ancestor(model, desc.arm_tool_link, first.parent_link))
      r.fail(joints[0], fkey + ": first joint '" + first.name + "' is not below the arm's tool link");
    if (!is_ancestor(model, last.child_link, finger.tip_link))
      r.fail(node["tip_link"], fkey + ": 'tip_link' " + model.links[finger.tip_link].name +
                                   " is not at the end of its joints (after '" + last.name + "')");
    for (int j : joint_path(model, last.child_link, finger.tip_link))
      if (model.joints[j].type != JointType::fixed)
        r.fail(node["tip_link"], fkey + ": moving joint '" + model.joints[j].name + "' before 'tip_link' is not listed");
    desc.fingers.push_back(std::move(finger));
  }
  int thumbs = 0;
  for (const auto& finger : desc.fingers) thumbs += finger.role == FingerRole::thumb;
  if (thumbs != 1 && root["fingers"])
    r.fail(fingers, "exactly one finger must have role thumb, found " + std::to_string(thumbs));

  if (const YAML::Node couplings = root["couplings"]) apply_couplings(r, couplings, used_joints, model);
  resolve_mimic_chains(r, root["couplings"], model, desc.warnings);

  // preshapes
  if (const YAML::Node preshapes = root["preshapes"]) {
    if (!preshapes.IsMap()) r.fail(preshapes, "'preshapes' must map grasp types to {joint: angle}");
    for (const auto& entry : preshapes) {
      const std::string type = entry.first.as<std::string>();
      const std::optional<GraspType> grasp_type = grasp_type_from_string(type);
      if (!grasp_type)
        r.fail(entry.first, "unknown grasp type '" + type + "' in 'preshapes' (known: " + known_grasp_types() + ")");
      auto& angles = desc.preshapes[*grasp_type];
      if (entry.second.IsNull()) continue;
      if (!entry.second.IsMap()) r.fail(entry.second, "'preshapes." + type + "' must map joint names to angles");
      for (const auto& a : entry.second) {
        const int j = r.joint(model, a.first, "preshapes." + type);
        if (!used_joints.count(j))
          r.fail(a.first, "'preshapes." + type + "' names joint '" + model.joints[j].name + "', which is in no finger");
        if (model.joints[j].mimic)
          r.fail(a.first, "'preshapes." + type + "' names mimic joint '" + model.joints[j].name +
                              "'; give its leader instead");
        const double angle = r.number(a.second, "preshapes." + type + "." + model.joints[j].name);
        if (angle < model.joints[j].lower - 1e-9 || angle > model.joints[j].upper + 1e-9)
          r.fail(a.second, "'preshapes." + type + "." + model.joints[j].name + "' = " + std::to_string(angle) +
                               " is outside the joint limits [" + std::to_string(model.joints[j].lower) + ", " +
                               std::to_string(model.joints[j].upper) + "]");
        angles[j] = angle;
      }
    }
  }
  return desc;
}

// A body moved by a joint (a link and the links welded to it by fixed joints) with no mass, or whose only mass
// has a zero principal moment, cannot be simulated as given.
void warn_about_massless_links(RobotDescription& desc) {
  const RobotModel& m = desc.model;
  for (const Link& link : m.links) {
    if (link.parent_joint < 0 || m.joints[link.parent_joint].type == JointType::fixed) continue;
    bool massless = true, no_inertia = true;
    std::vector<const Link*> body{&link};
    for (std::size_t i = 0; i < body.size(); ++i) {
      if (body[i]->inertial && body[i]->inertial->mass > 0.0) {
        massless = false;
        no_inertia = no_inertia && !(body[i]->inertial->inertia.diagonal().minCoeff() > 0.0);
      }
      for (int j : body[i]->child_joints)
        if (m.joints[j].type == JointType::fixed) body.push_back(&m.links[m.joints[j].child_link]);
    }
    if (massless || no_inertia)
      desc.warnings.push_back(m.urdf_path + ": link '" + link.name + "' has no " + (massless ? "mass" : "inertia") +
                              "; the simulator gives it 1 g and 1e-7 kg m^2");
  }
}

}  // namespace

void require_hand(const RobotDescription& desc) {
  if (!desc.has_hand())
    throw InputError(desc.file, "robot '" + desc.name + "' is an arm without a hand (no 'fingers'): `graspsim robot` "
                                "runs its IK self-test, but it cannot grasp");
}

RobotDescription load_robot_description(const std::string& path, const std::vector<std::string>& package_paths,
                                        const UrdfLoadOptions& urdf_options) {
  reject_folder(path);
  // A URDF where its description is wanted is an easy mistake; YAML's own message ("illegal map value") says
  // nothing about it.
  {
    std::ifstream in(path, std::ios::binary);
    std::string head(512, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    const std::size_t first = head.find_first_not_of(" \t\r\n");
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".urdf" || ext == ".xacro" || (first != std::string::npos && head[first] == '<'))
      throw InputError(path,
                       "this looks like a URDF; `graspsim robot` (and --robot) wants the robot description YAML that "
                       "names it (see tools/README.md, 'Robot descriptions')");
  }
  // Const: looking a key up never inserts it.
  const YAML::Node root = YamlReader(path).load("cannot open robot description");
  try {
    RobotDescription desc = load_description(path, root, package_paths, urdf_options);
    warn_about_massless_links(desc);
    return desc;
  } catch (const YAML::Exception& e) {  // e.g. a list where a name was expected
    throw InputError(path, "unexpected YAML content: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0);
  }
}

}  // namespace graspsim
