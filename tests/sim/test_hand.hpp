#pragma once
// A small three-finger hand built in code (no URDF): a palm box with F1 and F2 (spread, proximal, distal) on
// one side and a thumb (proximal, distal) opposite, fingers pointing along the palm normal +z at q = 0.
// Closing (positive proximal/distal angles) swings every finger toward the palm centre.
#include <Eigen/Geometry>
#include <map>
#include <string>

#include "robots/robot_model.hpp"
#include "sim/trial.hpp"

namespace graspsim::testing {

// The sim tests' scene: a table 0.6 m square whose top is at z = 0, centred at xy, the object resting on it at xy with
// orientation R_WO (as the pipeline places it, objects/scene.hpp).
inline void place_on_test_table(WorldModelOptions& opt, const ObjectModel& object,
                                const Eigen::Vector2d& xy = Eigen::Vector2d(0.6, 0.0),
                                const Eigen::Matrix3d& R_WO = Eigen::Matrix3d::Identity()) {
  opt.table.table_top_z = 0.0;
  opt.table.table_half_extents = Eigen::Vector3d(0.3, 0.3, 0.02);  // a thin top: the tests' table since they began
  opt.table.table_center_xy_W = xy;
  opt.table.object_xy_W = xy;
  opt.X_WO = place_object_on_table(object, opt.table, R_WO);
}

struct TestHandJoints {
  int f1_spread, f1_proximal, f1_distal, f2_spread, f2_proximal, f2_distal, thumb_proximal, thumb_distal;
};

inline Geometry box_geometry(const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
  Geometry g;
  g.type = Geometry::Type::box;
  g.box_size = size;
  g.X_LG.translation() = center;
  return g;
}

inline Inertial box_inertial(double mass, const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
  Inertial in;
  in.mass = mass;
  in.X_LI.translation() = center;
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  in.inertia = (mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal();
  return in;
}

// proximal / distal lengths [m]; finger bases at x = +-base_x (F1, F2 at y = +-base_y).
inline RobotModel make_test_hand(double proximal = 0.06, double distal = 0.045, double base_x = 0.045,
                                 double base_y = 0.025, double finger_effort = 2.0) {
  RobotModel m;
  m.name = "test_hand";
  m.urdf_path = "test_hand (in code)";
  auto add_link = [&](const std::string& name, const Inertial& in, const Geometry& g) {
    Link l;
    l.name = name;
    l.inertial = in;
    l.collisions.push_back(g);
    m.links.push_back(l);
    return static_cast<int>(m.links.size()) - 1;
  };
  auto add_joint = [&](const std::string& name, int parent, int child, const Eigen::Vector3d& xyz,
                       const Eigen::Vector3d& axis, double lower, double upper, double effort) {
    Joint j;
    j.name = name;
    j.type = JointType::revolute;
    j.parent_link = parent;
    j.child_link = child;
    j.X_PJ.translation() = xyz;
    j.axis = axis;
    j.lower = lower;
    j.upper = upper;
    j.effort = effort;
    j.velocity = 3.0;
    j.q_index = m.nq++;
    m.joints.push_back(j);
    const int index = static_cast<int>(m.joints.size()) - 1;
    m.links[child].parent_joint = index;
    m.links[parent].child_joints.push_back(index);
    m.joints_in_topological_order.push_back(index);
    return index;
  };
  const Eigen::Vector3d palm_size(2 * base_x + 0.02, 2 * base_y + 0.04, 0.02);
  const int palm = add_link("palm", box_inertial(0.6, palm_size, Eigen::Vector3d::Zero()),
                            box_geometry(palm_size, Eigen::Vector3d::Zero()));
  const Eigen::Vector3d knuckle(0.02, 0.02, 0.01);
  auto finger = [&](const std::string& name, double x, double y, const Eigen::Vector3d& axis, bool spread,
                    double effort) {
    int parent = palm;
    Eigen::Vector3d at(x, y, 0.01);
    if (spread) {
      const int base = add_link(name + "_base", box_inertial(0.03, knuckle, Eigen::Vector3d(0, 0, 0.005)),
                                box_geometry(knuckle, Eigen::Vector3d(0, 0, 0.005)));
      add_joint(name + "_spread", palm, base, at, Eigen::Vector3d::UnitZ(), -1.6, 1.6, effort);
      parent = base;
      at = Eigen::Vector3d(0, 0, 0.01);
    } else {
      at.z() = 0.02;
    }
    const Eigen::Vector3d ps(0.018, 0.018, proximal), ds(0.018, 0.018, distal);
    const int prox = add_link(name + "_proximal", box_inertial(0.04, ps, Eigen::Vector3d(0, 0, proximal / 2)),
                              box_geometry(ps, Eigen::Vector3d(0, 0, proximal / 2)));
    add_joint(name + "_proximal", parent, prox, at, axis, -0.6, 2.0, effort);
    const int dist = add_link(name + "_distal", box_inertial(0.03, ds, Eigen::Vector3d(0, 0, distal / 2)),
                              box_geometry(ds, Eigen::Vector3d(0, 0, distal / 2)));
    add_joint(name + "_distal", prox, dist, Eigen::Vector3d(0, 0, proximal), axis, -0.3, 1.6, effort / 2);
  };
  finger("f1", base_x, base_y, -Eigen::Vector3d::UnitY(), true, finger_effort);
  finger("f2", base_x, -base_y, -Eigen::Vector3d::UnitY(), true, finger_effort);
  finger("thumb", -base_x, 0.0, Eigen::Vector3d::UnitY(), false, 2 * finger_effort);
  m.root_link = palm;
  return m;
}

inline TestHandJoints test_hand_joints(const RobotModel& m) {
  return {m.joint_index("f1_spread"), m.joint_index("f1_proximal"), m.joint_index("f1_distal"),
          m.joint_index("f2_spread"), m.joint_index("f2_proximal"), m.joint_index("f2_distal"),
          m.joint_index("thumb_proximal"), m.joint_index("thumb_distal")};
}

// A top grasp: palm normal pointing down (-z of the object frame), palm origin `height` above the object
// origin; spread angles for F1 (F2 mirrored); proximal/distal start values.
inline TrialGrasp top_grasp(const RobotModel& m, double height, double spread = 0.0, double proximal = 0.0,
                            double distal = 0.0, double yaw = 0.0, double tilt = 0.0) {
  const TestHandJoints j = test_hand_joints(m);
  TrialGrasp g;
  g.palm_link = m.link_index("palm");
  g.X_OP = Eigen::Isometry3d::Identity();
  g.X_OP.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(3.141592653589793, Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY())).toRotationMatrix();
  g.X_OP.translation() = Eigen::Vector3d(0, 0, height);
  g.approach_P = Eigen::Vector3d::UnitZ();
  g.q = Eigen::VectorXd::Zero(m.nq);
  const std::pair<int, double> values[] = {{j.f1_spread, spread},         {j.f2_spread, -spread},   {j.f1_proximal, proximal},
                                           {j.f2_proximal, proximal},     {j.thumb_proximal, proximal},
                                           {j.f1_distal, distal},         {j.f2_distal, distal},    {j.thumb_distal, distal}};
  for (const auto& [joint, value] : values) g.q[m.joints[joint].q_index] = value;
  g.closing_sign.assign(m.joints.size(), 0);
  for (int joint : {j.f1_proximal, j.f2_proximal, j.thumb_proximal, j.f1_distal, j.f2_distal, j.thumb_distal})
    g.closing_sign[joint] = 1;
  // Every joint a finger of its own: a touch stops only the joint whose own link touched.
  for (const auto& [joint, value] : values) g.fingers.push_back({joint});
  return g;
}

}  // namespace graspsim::testing
