#include "robots/hand_description.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "objects/error.hpp"
#include "robot_test_util.hpp"
#include "robots/ik.hpp"
#include "robots/kinematics.hpp"

namespace graspsim {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(HandDescription, TestRobotLoads) {
  const RobotDescription d = load_robot_description(test::robots_data("test_arm_hand.yaml"));
  EXPECT_EQ(d.name, "test_arm_hand");
  EXPECT_EQ(d.model.links[d.arm_base_link].name, "base_link");
  EXPECT_EQ(d.model.links[d.arm_tool_link].name, "palm_link");
  ASSERT_EQ(d.arm_joints.size(), 7u);
  EXPECT_EQ(d.model.joints[d.arm_joints[0]].name, "j1");
  EXPECT_EQ(d.model.joints[d.arm_joints[6]].name, "j7");
  ASSERT_EQ(d.fingers.size(), 3u);
  EXPECT_EQ(d.thumb(), 2);
  EXPECT_EQ(d.fingers[d.thumb()].name, "T");
  EXPECT_EQ(d.finger_index("F2"), 1);
  EXPECT_EQ(d.fingers[0].closing_sign, (std::vector<int>{0, 1, 1}));
  EXPECT_EQ(d.model.links[d.fingers[0].tip_link].name, "f1_distal");
  EXPECT_TRUE(d.fingers[2].pad_normal.isApprox(Eigen::Vector3d(0, -1, 0)));
  EXPECT_TRUE(d.palm.patch_center.isApprox(Eigen::Vector3d(0, 0, 0.01)));
  EXPECT_EQ(d.preshapes.size(), 4u);
  EXPECT_NEAR(d.preshapes.at(GraspType::spherical).at(d.model.joint_index("f1_spread")), M_PI / 3, 1e-12);
  EXPECT_EQ(d.arm_q_indices().size(), 7u);
  EXPECT_EQ(d.hand_q_indices().size(), 8u);
  const Eigen::VectorXd q = d.apply_preshape(GraspType::thumb_supported_pinch, Eigen::VectorXd::Zero(d.model.nq));
  EXPECT_NEAR(q[d.model.joints[d.model.joint_index("f2_spread")].q_index], M_PI / 2, 1e-12);
  // No GraspType value names "power": the nearest is a value outside the enumeration.
  EXPECT_THROW(d.apply_preshape(static_cast<GraspType>(99), q), std::invalid_argument);
  // The visual mesh came through package:// and the description's own package_paths.
  EXPECT_TRUE(d.model.links[d.arm_tool_link].visuals.at(0).mesh);
}

TEST(HandDescription, WamLoadsWithEffortOverrides) {
  GRASPSIM_REQUIRE_WAM();
  for (const char* urdf : {"wam_bh282.urdf", "wam_bh282.relative.urdf"}) {
    const RobotDescription d = load_robot_description(test::wam_yaml(urdf));
    EXPECT_EQ(d.arm_joints.size(), 7u);
    EXPECT_EQ(d.model.joints[d.arm_joints[0]].name, "/j1");
    EXPECT_DOUBLE_EQ(d.model.joints[d.model.joint_index("/j01")].effort, 1.5);  // URDF says 0
    EXPECT_DOUBLE_EQ(d.model.joints[d.model.joint_index("/j00")].effort, 1.0);
    EXPECT_DOUBLE_EQ(d.model.joints[d.model.joint_index("/j1")].effort, 1.8);  // not overridden
    EXPECT_EQ(d.fingers[d.thumb()].joints.size(), 2u);
    // The spread preshape drives the follower /j10 through /j00.
    const Eigen::VectorXd q = d.apply_preshape(GraspType::spherical, Eigen::VectorXd::Zero(d.model.nq));
    EXPECT_NEAR(q[d.model.joints[d.model.joint_index("/j10")].q_index], M_PI / 3, 1e-12);
  }
}

// Writes a variant of the test robot's description (edited text) next to the original, so relative paths hold.
std::string variant(const std::string& from, const std::string& to, const std::string& name) {
  std::string text = read(test::robots_data("test_arm_hand.yaml"));
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const auto dir = test::temp_dir();
  std::filesystem::copy_file(test::robots_data("test_arm_hand.urdf"), dir / "test_arm_hand.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::create_directories(dir / "meshes");
  std::filesystem::copy_file(test::robots_data("meshes/palm.obj"), dir / "meshes" / "palm.obj",
                             std::filesystem::copy_options::overwrite_existing);
  return test::write_file(dir / name, text);
}

std::string error_of(const std::string& path) {
  try {
    load_robot_description(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.detail();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

TEST(HandDescription, AMovingLinkWithoutMassOrInertiaIsAWarning) {
  EXPECT_TRUE(load_robot_description(test::robots_data("test_arm_hand.yaml")).warnings.empty());
  // The same robot with F1's distal link massless and F2's distal link without inertia.
  const std::string path = variant("urdf: test_arm_hand.urdf", "urdf: massless.urdf", "massless.yaml");
  std::string urdf = read(test::robots_data("test_arm_hand.urdf"));
  const std::string f1 = "<link name=\"f1_distal\">\n    <inertial>";
  const auto at = urdf.find(f1);
  ASSERT_NE(at, std::string::npos);
  const auto end = urdf.find("</inertial>", at);
  urdf.erase(at + f1.size() - std::string("<inertial>").size(), end + std::string("</inertial>").size() - (at + f1.size() - std::string("<inertial>").size()));
  const auto f2 = urdf.find("<link name=\"f2_distal\">");
  const auto inertia = urdf.find("<inertia ", f2);
  urdf.replace(inertia, urdf.find("/>", inertia) + 2 - inertia, "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>");
  test::write_file(std::filesystem::path(path).parent_path() / "massless.urdf", urdf);
  const RobotDescription d = load_robot_description(path);
  ASSERT_EQ(d.warnings.size(), 2u);
  EXPECT_NE(d.warnings[0].find("link 'f1_distal' has no mass"), std::string::npos) << d.warnings[0];
  EXPECT_NE(d.warnings[1].find("link 'f2_distal' has no inertia"), std::string::npos) << d.warnings[1];
  EXPECT_NE(d.warnings[0].find("1 g"), std::string::npos);
}

TEST(HandDescription, IkToleranceAndRestartsAreSettings) {
  const std::string path = variant("urdf: test_arm_hand.urdf", "urdf: test_arm_hand.urdf\nik: {position_tolerance: 0.005, max_restarts: 3}", "ik.yaml");
  const RobotDescription d = load_robot_description(path);
  EXPECT_EQ(d.ik_position_tolerance_m, 0.005);
  EXPECT_EQ(d.ik_max_restarts, 3);
  const ArmIkOptions o = arm_ik_options(d);
  EXPECT_EQ(o.position_tolerance_m, 0.005);
  EXPECT_EQ(o.max_restarts, 3);
  EXPECT_EQ(o.max_iterations, ArmIkOptions{}.max_iterations);  // the rest keeps its defaults
  const std::string bad = variant("urdf: test_arm_hand.urdf", "urdf: test_arm_hand.urdf\nik: {tolerance: 0.005}", "ik_bad.yaml");
  EXPECT_NE(error_of(bad).find("unknown key 'ik.tolerance'"), std::string::npos);
  const std::string negative = variant("urdf: test_arm_hand.urdf", "urdf: test_arm_hand.urdf\nik: {max_restarts: -1}", "ik_neg.yaml");
  EXPECT_NE(error_of(negative).find("'ik.max_restarts' must be a whole number"), std::string::npos);
}

TEST(HandDescription, JointTheUrdfLacks) {
  const std::string path = variant("[f1_spread, f1_proximal_joint", "[f1_spread, f1_knuckle", "lacks.yaml");
  const std::string msg = error_of(path);
  EXPECT_NE(msg.find("finger 'F1' joints"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'f1_knuckle'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lacks"), std::string::npos) << msg;
  try {
    load_robot_description(path);
  } catch (const InputError& e) {
    EXPECT_GT(e.line(), 0);  // the YAML line of the bad name
  }
}

TEST(HandDescription, FingerWithNoJoints) {
  const std::string msg =
      error_of(variant("joints: [t_proximal_joint, t_distal_joint]\n    closing: [1, 1]", "joints: []\n    closing: []",
                       "nojoints.yaml"));
  EXPECT_NE(msg.find("finger 'T' has no joints"), std::string::npos) << msg;
}

TEST(HandDescription, OtherMismatches) {
  EXPECT_NE(error_of(variant("tool_link: palm_link", "tool_link: wrist", "link.yaml")).find("link 'wrist'"),
            std::string::npos);
  EXPECT_NE(error_of(variant("base_link: base_link, tool_link: palm_link", "base_link: palm_link, tool_link: link3",
                             "chain.yaml"))
                .find("not connected"),
            std::string::npos);
  EXPECT_NE(error_of(variant("role: thumb", "role: finger", "thumbs.yaml")).find("exactly one finger must have role thumb"),
            std::string::npos);
  EXPECT_NE(error_of(variant("[f2_spread, f2_proximal_joint, f2_distal_joint]", "[f2_spread, f2_distal_joint, f2_proximal_joint]",
                             "order.yaml"))
                .find("do not form a chain in order"),
            std::string::npos);
  EXPECT_NE(error_of(variant("tip_link: f1_distal", "tip_link: f2_distal", "tip.yaml")).find("'tip_link' f2_distal"),
            std::string::npos);
  EXPECT_NE(error_of(variant("closing: [0, 1, 1]", "closing: [0, 1]", "closing.yaml")).find("'closing'"),
            std::string::npos);
  EXPECT_NE(error_of(variant("  pinch:", "  power:", "type.yaml")).find("unknown grasp type 'power'"),
            std::string::npos);
  EXPECT_NE(error_of(variant("normal: [0, 0, 1]", "normal: [0, 0, 0]", "normal.yaml")).find("non-zero"),
            std::string::npos);
  EXPECT_NE(error_of(variant("urdf: test_arm_hand.urdf", "urdf: nowhere.urdf", "urdf.yaml")).find("does not exist"),
            std::string::npos);
  EXPECT_NE(error_of(variant("name: test_arm_hand", "name: test_arm_hand\ncolour: red", "key.yaml"))
                .find("unknown key 'colour'"),
            std::string::npos);
  const std::string malformed = error_of(variant("fingers:", "fingers: [", "malformed.yaml"));
  EXPECT_NE(malformed.find("malformed YAML"), std::string::npos) << malformed;
}

TEST(HandDescription, HandWithoutArm) {
  // base_link = tool_link: no arm joints; arm IK moves nothing and reports the tool's error.
  const RobotDescription d = load_robot_description(
      variant("base_link: base_link, tool_link: palm_link", "base_link: palm_link, tool_link: palm_link", "hand.yaml"));
  EXPECT_TRUE(d.arm_joints.empty());
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(d.model.nq);
  Eigen::Isometry3d X_target = forward_kinematics(d.model, q)[d.arm_tool_link];
  std::mt19937_64 rng(1);
  EXPECT_TRUE(solve_arm_ik(d, X_target, q, {}, rng).converged);
  X_target.translation().x() += 0.1;
  const IkResult r = solve_arm_ik(d, X_target, q, {}, rng);
  EXPECT_FALSE(r.converged);
  EXPECT_NEAR(r.position_error_m, 0.1, 1e-12);
  // Different links with no moving joint between them remain an error.
  EXPECT_NE(error_of(variant("base_link: base_link, tool_link: palm_link", "base_link: link7, tool_link: palm_link",
                             "fixed_arm.yaml"))
                .find("has no moving joint"),
            std::string::npos);
}

TEST(HandDescription, UrdfErrorsNameTheUrdf) {
  const std::string path = variant("name: test_arm_hand", "name: test_arm_hand", "ok.yaml");
  const auto dir = std::filesystem::path(path).parent_path();
  std::filesystem::remove(dir / "meshes" / "palm.obj");
  try {
    load_robot_description(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "test_arm_hand.urdf").string());
    EXPECT_NE(e.detail().find("link 'palm_link' visual mesh"), std::string::npos) << e.detail();
  }
}

}  // namespace
}  // namespace graspsim
