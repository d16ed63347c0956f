#pragma once
// Immutable description of a robot built from a URDF: links, joints, inertials and geometry. Independent of
// urdfdom types so that kinematics (robots/) and physics (sim/) read one plain model.
//
// Frames (Drake-style monograms): X_PJ is the joint frame J in the parent link frame P (the URDF joint origin);
// the child link frame coincides with the joint frame at q = 0. X_LI is a link's inertial frame in the link
// frame; X_LG a geometry's frame in the link frame. Units: metres, kilograms, radians, N, N m.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "objects/mesh.hpp"

namespace graspsim {

struct Inertial {
  double mass = 0.0;                                  // [kg]
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();  // centre-of-mass frame in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, in frame I [kg m^2] (may be non-diagonal)
};

struct Geometry {
  enum class Type { box, sphere, cylinder, mesh };
  Type type = Type::box;
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full edge lengths (as in URDF) [m]
  double radius = 0.0;                                 // sphere, cylinder [m]
  double length = 0.0;                                 // cylinder, along local z [m]
  std::string mesh_path;                               // resolved absolute path (mesh only)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  std::shared_ptr<const TriangleMesh> mesh;            // loaded and scaled (mesh only)
  Eigen::Vector4d rgba = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);  // visuals only
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  std::vector<Geometry> collisions;
  std::vector<Geometry> visuals;
  int parent_joint = -1;          // index into RobotModel::joints, -1 for the root
  std::vector<int> child_joints;  // indices into RobotModel::joints
};

enum class JointType { revolute, continuous, prismatic, fixed };

struct Mimic {
  int joint = -1;           // the joint followed (index into RobotModel::joints)
  double multiplier = 1.0;  // q = multiplier * q_followed + offset
  double offset = 0.0;
  // A coupling the robot description declares (`couplings`), not a URDF <mimic>: the two behave alike.
  bool from_description = false;
};

struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, in the joint frame
  double lower = 0.0, upper = 0.0;                   // position limits [rad or m] (continuous: -inf, inf)
  double effort = 0.0;                               // [N m or N]
  double velocity = 0.0;                             // [rad/s or m/s]
  double damping = 0.0, friction = 0.0;
  std::optional<Mimic> mimic;
  int q_index = -1;  // position in the configuration vector q (every non-fixed joint, mimic ones included)
};

struct RobotModel {
  std::string name;
  std::string urdf_path;
  std::vector<Link> links;
  std::vector<Joint> joints;
  int root_link = 0;
  std::vector<int> joints_in_topological_order;  // parents before children
  int nq = 0;  // size of q: number of non-fixed joints (mimic joints included, their value derived)

  int link_index(const std::string& link_name) const;    // -1 if absent
  int joint_index(const std::string& joint_name) const;  // -1 if absent
};

}  // namespace graspsim
