#include "robots/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>

#include "objects/error.hpp"
#include "objects/mesh.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// Collects console_bridge messages (urdfdom reports its parse errors only through them) so that they can go
// into the InputError message instead of stderr. console_bridge's handler is process-global: one parse at a time.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

std::mutex& parse_mutex() {
  static std::mutex mutex;
  return mutex;
}

urdf::ModelInterfaceSharedPtr parse_with_messages(const std::string& xml, std::vector<std::string>& messages) {
  std::lock_guard<std::mutex> lock(parse_mutex());
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    handler.messages.push_back(e.what());
    model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  messages = std::move(handler.messages);
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  if (quat.norm() > 0) quat.normalize();
  X.linear() = quat.toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

bool is_finite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

struct MeshCache {
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const TriangleMesh>> meshes;
};

class Builder {
 public:
  Builder(const std::string& file, const UrdfLoadOptions& options)
      : file_(file), search_path_(package_search_path(options.package_paths)), options_(options) {}

  RobotModel build(const urdf::ModelInterface& urdf_model) {
    RobotModel model;
    model.name = urdf_model.getName();
    model.urdf_path = file_;
    if (urdf_model.links_.empty()) throw InputError(file_, "URDF has no links");

    // Structure checks urdfdom leaves out: a link that is the child of two joints (urdfdom silently keeps one),
    // joints naming links that do not exist.
    std::map<std::string, std::string> parent_joint_of;
    for (const auto& [name, joint] : urdf_model.joints_) {
      if (!urdf_model.getLink(joint->parent_link_name))
        throw InputError(file_, "joint '" + name + "' names parent link '" + joint->parent_link_name +
                                    "', which does not exist");
      if (!urdf_model.getLink(joint->child_link_name))
        throw InputError(file_, "joint '" + name + "' names child link '" + joint->child_link_name +
                                    "', which does not exist");
      auto [it, inserted] = parent_joint_of.emplace(joint->child_link_name, name);
      if (!inserted)
        throw InputError(file_, "link '" + joint->child_link_name + "' has two parent joints ('" + it->second +
                                    "' and '" + name + "'): the joints do not form a tree (a cycle)");
      if (joint->parent_link_name == joint->child_link_name)
        throw InputError(file_, "joint '" + name + "' connects link '" + joint->child_link_name +
                                    "' to itself (a cycle)");
    }
    std::vector<std::string> roots;
    for (const auto& [name, link] : urdf_model.links_)
      if (!parent_joint_of.count(name)) roots.push_back(name);
    if (roots.empty()) throw InputError(file_, "every link has a parent joint: the joints form a cycle (no root)");
    if (roots.size() > 1)
      throw InputError(file_, "more than one root link ('" + roots[0] + "' and '" + roots[1] +
                                  "'): the links do not form one tree");

    // Depth-first from the root; children in urdfdom's order (joint names sorted). Links and joints come out in
    // topological order: index order is parent before child.
    std::vector<std::pair<std::string, int>> stack{{roots[0], -1}};  // link name, parent joint index
    std::map<std::string, bool> visited;
    while (!stack.empty()) {
      auto [link_name, parent_joint] = stack.back();
      stack.pop_back();
      if (visited[link_name]) throw InputError(file_, "link '" + link_name + "' is reached twice (a cycle)");
      visited[link_name] = true;
      const auto urdf_link = urdf_model.getLink(link_name);
      const int link_index = static_cast<int>(model.links.size());
      model.links.push_back(make_link(*urdf_link));
      model.links.back().parent_joint = parent_joint;
      if (parent_joint >= 0) {
        model.joints[parent_joint].child_link = link_index;
        model.links[model.joints[parent_joint].parent_link].child_joints.push_back(parent_joint);
      }
      // Push children in reverse so that they are visited in order.
      std::vector<urdf::JointSharedPtr> children;
      for (const auto& [name, joint] : urdf_model.joints_)
        if (joint->parent_link_name == link_name) children.push_back(joint);
      for (auto it = children.rbegin(); it != children.rend(); ++it) {
        const int joint_index = static_cast<int>(model.joints.size());
        model.joints.push_back(make_joint(**it));
        model.joints.back().parent_link = link_index;
        stack.emplace_back((*it)->child_link_name, joint_index);
      }
    }
    if (model.links.size() != urdf_model.links_.size())
      throw InputError(file_, "some links are not connected to the root link '" + roots[0] + "' (a cycle)");

    // Joints were created when their parent was expanded, which is a topological order already; the DFS above
    // creates them in reverse sibling order, so renumber in order of their child links.
    std::vector<int> order(model.joints.size());
    for (std::size_t j = 0; j < model.joints.size(); ++j) order[j] = static_cast<int>(j);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return model.joints[a].child_link < model.joints[b].child_link; });
    std::vector<int> new_index(model.joints.size());
    for (std::size_t k = 0; k < order.size(); ++k) new_index[order[k]] = static_cast<int>(k);
    std::vector<Joint> joints;
    joints.reserve(model.joints.size());
    for (int old : order) joints.push_back(model.joints[old]);
    model.joints = std::move(joints);
    for (auto& link : model.links) {
      if (link.parent_joint >= 0) link.parent_joint = new_index[link.parent_joint];
      for (int& c : link.child_joints) c = new_index[c];
      std::sort(link.child_joints.begin(), link.child_joints.end());
    }
    model.root_link = 0;
    model.joints_in_topological_order.clear();
    int q = 0;
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      model.joints_in_topological_order.push_back(static_cast<int>(j));
      if (model.joints[j].type != JointType::fixed) model.joints[j].q_index = q++;
    }
    model.nq = q;

    // Mimic joints: resolve names, reject fixed leaders and mimic cycles.
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      const auto& urdf_joint = urdf_model.getJoint(model.joints[j].name);
      if (!urdf_joint->mimic) continue;
      Joint& joint = model.joints[j];
      const std::string& leader_name = urdf_joint->mimic->joint_name;
      const int leader = model.joint_index(leader_name);
      if (leader < 0)
        throw InputError(file_, "joint '" + joint.name + "' mimics joint '" + leader_name +
                                    "', which does not exist");
      if (model.joints[leader].type == JointType::fixed || joint.type == JointType::fixed)
        throw InputError(file_, "joint '" + joint.name + "' mimics joint '" + leader_name +
                                    "': mimic joints and their leaders must be movable");
      if (leader == static_cast<int>(j))
        throw InputError(file_, "joint '" + joint.name + "' mimics itself");
      joint.mimic = Mimic{leader, urdf_joint->mimic->multiplier, urdf_joint->mimic->offset, false};
    }
    for (const auto& joint : model.joints) {
      int steps = 0;
      for (const Joint* j = &joint; j->mimic; j = &model.joints[j->mimic->joint])
        if (++steps > static_cast<int>(model.joints.size()))
          throw InputError(file_, "mimic joints form a cycle through joint '" + joint.name + "'");
    }
    return model;
  }

 private:
  Link make_link(const urdf::Link& urdf_link) {
    Link link;
    link.name = urdf_link.name;
    if (urdf_link.inertial) {
      const urdf::Inertial& in = *urdf_link.inertial;
      Inertial inertial;
      inertial.mass = in.mass;
      inertial.X_LI = to_isometry(in.origin);
      inertial.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      if (!(in.mass >= 0) || !std::isfinite(in.mass))
        throw InputError(file_, "link '" + link.name + "' has an invalid mass " + std::to_string(in.mass));
      if (!inertial.inertia.allFinite() || !is_finite(inertial.X_LI))
        throw InputError(file_, "link '" + link.name + "' has a non-finite inertial");
      link.inertial = inertial;
    }
    for (const auto& collision : urdf_link.collision_array)
      if (collision && collision->geometry)
        link.collisions.push_back(make_geometry(*collision->geometry, collision->origin, link.name, "collision",
                                                options_.load_collision_meshes));
    for (const auto& visual : urdf_link.visual_array) {
      if (!visual || !visual->geometry) continue;
      Geometry geometry =
          make_geometry(*visual->geometry, visual->origin, link.name, "visual", options_.load_visual_meshes);
      if (visual->material) {
        const auto& c = visual->material->color;
        geometry.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
      }
      link.visuals.push_back(std::move(geometry));
    }
    return link;
  }

  Geometry make_geometry(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& link_name,
                         const char* role, bool load_mesh_file) {
    Geometry geometry;
    geometry.X_LG = to_isometry(origin);
    const std::string where = "link '" + link_name + "' " + role;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(g);
        geometry.type = Geometry::Type::box;
        geometry.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        if (!(geometry.box_size.minCoeff() >= 0)) throw InputError(file_, where + " box has a negative size");
        break;
      }
      case urdf::Geometry::SPHERE:
        geometry.type = Geometry::Type::sphere;
        geometry.radius = static_cast<const urdf::Sphere&>(g).radius;
        if (!(geometry.radius >= 0)) throw InputError(file_, where + " sphere has a negative radius");
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
        geometry.type = Geometry::Type::cylinder;
        geometry.radius = cylinder.radius;
        geometry.length = cylinder.length;
        if (!(geometry.radius >= 0) || !(geometry.length >= 0))
          throw InputError(file_, where + " cylinder has a negative radius or length");
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(g);
        geometry.type = Geometry::Type::mesh;
        geometry.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        geometry.mesh_path = resolve_mesh_uri(mesh.filename, file_, search_path_, where + " mesh");
        if (load_mesh_file) geometry.mesh = load_cached(geometry.mesh_path, geometry.mesh_scale, where, mesh.filename);
        break;
      }
      default:
        throw InputError(file_, where + " has an unsupported geometry type");
    }
    return geometry;
  }

  std::shared_ptr<const TriangleMesh> load_cached(const std::string& path, const Eigen::Vector3d& scale,
                                                  const std::string& where, const std::string& uri) {
    const auto key = std::make_pair(path, std::array<double, 3>{scale.x(), scale.y(), scale.z()});
    auto it = cache_.meshes.find(key);
    if (it != cache_.meshes.end()) return it->second;
    std::shared_ptr<const TriangleMesh> mesh;
    try {
      mesh = std::make_shared<const TriangleMesh>(load_mesh(path, scale));
    } catch (const InputError& e) {
      throw InputError(file_, where + " mesh '" + uri + "' (" + path + "): " + e.detail());
    }
    cache_.meshes.emplace(key, mesh);
    return mesh;
  }

  Joint make_joint(const urdf::Joint& j) {
    Joint joint;
    joint.name = j.name;
    switch (j.type) {
      case urdf::Joint::REVOLUTE: joint.type = JointType::revolute; break;
      case urdf::Joint::CONTINUOUS: joint.type = JointType::continuous; break;
      case urdf::Joint::PRISMATIC: joint.type = JointType::prismatic; break;
      case urdf::Joint::FIXED: joint.type = JointType::fixed; break;
      case urdf::Joint::FLOATING:
        throw InputError(file_, "joint '" + j.name + "' is of type floating, which graspsim does not support "
                                "(use a fixed joint, or six joints for a moving base)");
      case urdf::Joint::PLANAR:
        throw InputError(file_, "joint '" + j.name + "' is of type planar, which graspsim does not support");
      default:
        throw InputError(file_, "joint '" + j.name + "' has an unknown type");
    }
    joint.X_PJ = to_isometry(j.parent_to_joint_origin_transform);
    if (!is_finite(joint.X_PJ)) throw InputError(file_, "joint '" + j.name + "' has a non-finite origin");
    joint.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
    if (joint.type != JointType::fixed) {
      const double n = joint.axis.norm();
      if (!(n > 1e-12) || !std::isfinite(n)) throw InputError(file_, "joint '" + j.name + "' has a zero axis");
      joint.axis /= n;
    }
    if (j.limits) {
      joint.lower = j.limits->lower;
      joint.upper = j.limits->upper;
      joint.effort = j.limits->effort;
      joint.velocity = j.limits->velocity;
    }
    if (joint.type == JointType::continuous) {
      joint.lower = -std::numeric_limits<double>::infinity();
      joint.upper = std::numeric_limits<double>::infinity();
    } else if (joint.type == JointType::revolute || joint.type == JointType::prismatic) {
      if (!j.limits) throw InputError(file_, "joint '" + j.name + "' (revolute/prismatic) has no <limit>");
      if (!(joint.lower <= joint.upper))
        throw InputError(file_, "joint '" + j.name + "' has lower limit " + std::to_string(joint.lower) +
                                    " above its upper limit " + std::to_string(joint.upper));
    }
    if (j.dynamics) {
      joint.damping = j.dynamics->damping;
      joint.friction = j.dynamics->friction;
    }
    return joint;
  }

  std::string file_;
  std::vector<std::string> search_path_;
  UrdfLoadOptions options_;
  MeshCache cache_;
};

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::vector<std::string> package_search_path(const std::vector<std::string>& extra) {
  std::vector<std::string> path;
  for (const auto& p : extra)
    if (!p.empty()) path.push_back(p);
  if (const char* env = std::getenv("GRASPSIM_PACKAGE_PATH")) {
    std::stringstream stream(env);
    std::string entry;
    while (std::getline(stream, entry, ':'))
      if (!entry.empty()) path.push_back(entry);
  }
  return path;
}

std::string resolve_mesh_uri(const std::string& uri, const std::string& urdf_file,
                             const std::vector<std::string>& search_path, const std::string& context) {
  const fs::path urdf_dir = fs::absolute(fs::path(urdf_file)).parent_path();
  auto existing = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  if (starts_with(uri, "package://")) {
    const std::string rest = uri.substr(10);
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash == 0)
      throw InputError(urdf_file, context + " '" + uri + "': malformed package:// URI (want package://PKG/path)");
    const std::string package = rest.substr(0, slash);
    const std::string relative = rest.substr(slash + 1);
    bool package_found = false;
    for (const auto& entry : search_path) {
      // "NAME=DIR" maps a package explicitly; otherwise DIR holds packages or is the package.
      std::vector<fs::path> candidates;
      const auto eq = entry.find('=');
      if (eq != std::string::npos) {
        if (entry.substr(0, eq) == package) candidates.push_back(fs::path(entry.substr(eq + 1)));
      } else {
        const fs::path root(entry);
        candidates.push_back(root / package);
        fs::path name = root.filename().empty() ? root.parent_path().filename() : root.filename();
        if (name == package) candidates.push_back(root);
      }
      for (const auto& dir : candidates) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) continue;
        package_found = true;
        const fs::path candidate = dir / relative;
        if (existing(candidate)) return fs::absolute(candidate).lexically_normal().string();
      }
    }
    std::string searched;
    for (const auto& entry : search_path) searched += (searched.empty() ? "" : ":") + entry;
    if (!package_found)
      throw InputError(urdf_file, context + " '" + uri + "': package '" + package +
                                      "' not found in the package path [" + searched +
                                      "] (give --package-path DIR, NAME=DIR, or set GRASPSIM_PACKAGE_PATH)");
    throw InputError(urdf_file, context + " '" + uri + "': mesh file not found in package '" + package +
                                    "' (package path [" + searched + "])");
  }
  fs::path path;
  if (starts_with(uri, "file://"))
    path = fs::path(uri.substr(7));
  else
    path = fs::path(uri);
  if (path.is_relative()) path = urdf_dir / path;
  if (!existing(path))
    throw InputError(urdf_file, context + " '" + uri + "': mesh file not found (" + path.lexically_normal().string() + ")");
  return fs::absolute(path).lexically_normal().string();
}

// TinyXML parses elements recursively: a few hundred thousand nested elements overflow the stack, and each
// element walks up to its document, so the parse takes time quadratic in the depth (16 KB nested 200 deep: 10 ms).
// A real URDF nests 5 to 8 deep (robot, link, collision, geometry, mesh; extension tags a few more), so anything
// past kMaxXmlDepth is rejected from a scan of the text (comments, CDATA, declarations and quoted attribute values
// skipped) before any parser sees it.
constexpr int kMaxXmlDepth = 32;

static void check_nesting_depth(const std::string& xml, const std::string& file) {
  int depth = 0;
  std::size_t i = 0;
  auto skip_past = [&](std::string_view end) {
    const std::size_t at = xml.find(end, i);
    i = at == std::string::npos ? xml.size() : at + end.size();
  };
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) skip_past("-->");
    else if (xml.compare(i, 9, "<![CDATA[") == 0) skip_past("]]>");
    else if (xml.compare(i, 2, "<?") == 0) skip_past(">");  // as TinyXML reads a declaration: to its first '>'
    else if (xml.compare(i, 2, "<!") == 0) skip_past(">");
    else if (xml.compare(i, 2, "</") == 0) --depth, skip_past(">");
    else if (const unsigned char next = i + 1 < xml.size() ? static_cast<unsigned char>(xml[i + 1]) : 0;
             !(std::isalpha(next) || next == '_' || next >= 127)) {
      skip_past(">");  // not an element's name: TinyXML reads an unknown node, to its first '>'
    } else {
      // A start tag: up to its '>' outside attribute values (a quote opens one only after '=', as TinyXML reads
      // them; anywhere else TinyXML stops at an error); "/>" closes it at once.
      char quote = 0, last = 0, previous = 0;  // previous: the last character outside whitespace
      for (++i; i < xml.size(); ++i) {
        const char c = xml[i];
        if (quote) {
          if (c == quote) quote = 0;
        } else if ((c == '"' || c == '\'') && previous == '=') {
          quote = c;
        } else if (c == '>') {
          break;
        }
        if (!std::isspace(static_cast<unsigned char>(c))) previous = c;
        last = c;
      }
      ++i;
      if (last != '/' && ++depth > kMaxXmlDepth)
        throw InputError(file, "malformed URDF: elements nested more than " + std::to_string(kMaxXmlDepth) + " deep");
    }
  }
}

// The joint graph read straight from the XML, checked before urdfdom sees it: urdfdom keeps one parent of a link
// with two silently, and on a loop it fails with "no root" and leaks the cyclic model it built. Returns quietly
// when the XML does not parse (urdfdom reports that).
static void check_joint_graph(const std::string& xml, const std::string& file) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return;
  std::map<std::string, std::string> parent_of, joint_of;  // child link -> parent link, child link -> joint
  std::vector<std::string> links;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    if (const char* name = l->Attribute("name")) links.push_back(name);
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* name = j->Attribute("name");
    if (!parent || !child || !name || !parent->Attribute("link") || !child->Attribute("link")) continue;
    const std::string c = child->Attribute("link"), p = parent->Attribute("link");
    if (c == p) throw InputError(file, "joint '" + std::string(name) + "' connects link '" + c + "' to itself (a cycle)");
    const auto [it, inserted] = joint_of.emplace(c, name);
    if (!inserted)
      throw InputError(file, "link '" + c + "' has two parent joints ('" + it->second + "' and '" + name +
                                 "'): the joints do not form a tree (a cycle)");
    parent_of[c] = p;
  }
  for (const auto& [child, joint] : joint_of) {
    std::string link = child;
    for (std::size_t steps = 0; parent_of.count(link); ++steps) {
      link = parent_of[link];
      if (steps > parent_of.size())
        throw InputError(file, "the joints form a cycle through link '" + child + "' (joint '" + joint + "')");
    }
  }
}

RobotModel parse_urdf(const std::string& xml, const std::string& file, const UrdfLoadOptions& options) {
  check_nesting_depth(xml, file);
  // TinyXML steps over a UTF-8 sequence by the length its first byte announces, also past the end of the text
  // when the sequence is cut short there, and then reads on beyond the buffer (a heap overflow, found fuzzing).
  // The text ends, for TinyXML, at its first NUL; four more after it keep every such step inside the buffer.
  const std::string padded = xml + std::string(4, '\0');
  check_joint_graph(padded, file);
  std::vector<std::string> messages;
  const urdf::ModelInterfaceSharedPtr urdf_model = parse_with_messages(padded, messages);
  if (!urdf_model) {
    std::string what = "malformed URDF";
    if (!messages.empty()) {
      what += ": ";
      for (std::size_t i = 0; i < messages.size(); ++i) what += (i ? "; " : "") + messages[i];
    }
    if (what.find("No root link") != std::string::npos)
      what += " (every link is some joint's child: the joints form a cycle)";
    throw InputError(file, what);
  }
  return Builder(file, options).build(*urdf_model);
}

RobotModel load_urdf(const std::string& path, const UrdfLoadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open URDF file");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_urdf(xml, path, options);
}

}  // namespace graspsim
