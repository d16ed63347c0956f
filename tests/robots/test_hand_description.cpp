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

namespace graspsim {
namespace {

std::string with_couplings(const std::string& couplings, const std::string& name) {
  return variant("preshapes:", "couplings:\n" + couplings + "preshapes:", name);
}

TEST(HandDescriptionCouplings, AFollowerIsDrivenByItsLeaderInForwardKinematics) {
  const RobotDescription d =
      load_robot_description(with_couplings("  f1_distal_joint: {leader: f1_proximal_joint, ratio: 0.5, offset: 0.1}\n",
                                            "coupled.yaml"));
  const RobotModel& m = d.model;
  const Joint& distal = m.joints[m.joint_index("f1_distal_joint")];
  ASSERT_TRUE(distal.mimic);
  EXPECT_TRUE(distal.mimic->from_description);
  EXPECT_EQ(distal.mimic->joint, m.joint_index("f1_proximal_joint"));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  q[m.joints[m.joint_index("f1_proximal_joint")].q_index] = 0.8;
  q[distal.q_index] = -5.0;  // ignored: a follower's value comes from its leader
  EXPECT_NEAR(expand_mimic(m, q)[distal.q_index], 0.5 * 0.8 + 0.1, 1e-15);
  // The distal link turns by the coupled value relative to the proximal link.
  const auto X = forward_kinematics(m, q);
  const Eigen::Isometry3d X_PD = X[distal.parent_link].inverse() * X[distal.child_link];
  const Eigen::Isometry3d expected = distal.X_PJ * joint_motion(distal, 0.5);
  EXPECT_TRUE(X_PD.isApprox(expected, 1e-12));
  // The solvers see one DOF fewer: the follower is no free coordinate of F1.
  EXPECT_EQ(finger_free_q_indices(d, d.finger_index("F1"), false).size(), 2u);
}

TEST(HandDescriptionCouplings, ChainsResolveToTheIndependentJoint) {
  const RobotDescription d = load_robot_description(
      with_couplings("  f2_distal_joint: {leader: f2_proximal_joint, ratio: 0.5}\n"
                     "  f2_proximal_joint: {leader: f1_proximal_joint, ratio: 1.0, offset: 0.2}\n",
                     "chain.yaml"));
  const RobotModel& m = d.model;
  const Joint& distal = m.joints[m.joint_index("f2_distal_joint")];
  ASSERT_TRUE(distal.mimic);
  EXPECT_EQ(distal.mimic->joint, m.joint_index("f1_proximal_joint"));
  EXPECT_NEAR(distal.mimic->multiplier, 0.5, 1e-15);
  EXPECT_NEAR(distal.mimic->offset, 0.1, 1e-15);  // 0.5 * 0.2
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  q[m.joints[m.joint_index("f1_proximal_joint")].q_index] = 0.6;
  EXPECT_NEAR(expand_mimic(m, q)[distal.q_index], 0.5 * (0.6 + 0.2), 1e-15);
}

TEST(HandDescriptionCouplings, TheLeadersRangeKeepsItsFollowersWithinTheirLimits) {
  // f1_distal_joint in [-0.3, 1.8] and f1_proximal_joint in [-0.3, 2.0]: at ratio 1.5 the leader may only span
  // [-0.2, 1.2].
  const RobotDescription d = load_robot_description(
      with_couplings("  f1_distal_joint: {leader: f1_proximal_joint, ratio: 1.5}\n", "narrow.yaml"));
  const Joint& leader = d.model.joints[d.model.joint_index("f1_proximal_joint")];
  EXPECT_NEAR(leader.lower, -0.2, 1e-12);
  EXPECT_NEAR(leader.upper, 1.2, 1e-12);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 200; ++i) EXPECT_TRUE(within_limits(d.model, random_configuration(d.model, rng), 1e-12));
  // A ratio with no leader value keeping the follower within its limits is an error naming the coupling.
  const std::string msg =
      error_of(with_couplings("  f1_distal_joint: {leader: f1_proximal_joint, offset: 3.0}\n", "empty.yaml"));
  EXPECT_NE(msg.find("'couplings.f1_distal_joint'"), std::string::npos) << msg;
}

TEST(HandDescriptionCouplings, AUrdfMimicNoLeaderValueCanKeepWithinItsLimitsIsAWarning) {
  const std::string path = variant("urdf: test_arm_hand.urdf", "urdf: far_mimic.urdf", "far_mimic.yaml");
  std::string urdf = read(test::robots_data("test_arm_hand.urdf"));
  const std::string from = "<mimic joint=\"t_proximal_joint\" multiplier=\"0.5\" offset=\"0\"/>";
  ASSERT_NE(urdf.find(from), std::string::npos);
  urdf.replace(urdf.find(from), from.size(), "<mimic joint=\"t_proximal_joint\" multiplier=\"0.5\" offset=\"3\"/>");
  test::write_file(std::filesystem::path(path).parent_path() / "far_mimic.urdf", urdf);
  const RobotDescription d = load_robot_description(path);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("mimic joint 't_distal_joint'"), std::string::npos) << d.warnings[0];
  const Joint& leader = d.model.joints[d.model.joint_index("t_proximal_joint")];
  EXPECT_EQ(leader.lower, -0.3);  // left as given
  EXPECT_EQ(leader.upper, 2.0);
}

TEST(HandDescriptionCouplings, BadCouplingsAreInputErrorsNamingTheKey) {
  const std::pair<std::string, std::string> cases[] = {
      {"  f1_nowhere: {leader: f1_proximal_joint}\n", "names joint 'f1_nowhere'"},
      {"  f1_distal_joint: {leader: f1_nowhere}\n", "'couplings.f1_distal_joint.leader' names joint 'f1_nowhere'"},
      {"  f1_distal_joint: {leader: j1}\n", "which is in no finger"},
      {"  f1_distal_joint: {leader: f1_distal_joint}\n", "cannot follow itself"},
      {"  f1_distal_joint: {leader: f1_proximal_joint, ratio: 0}\n", "must not be 0"},
      {"  f1_distal_joint: {leader: f1_proximal_joint, gain: 2}\n", "unknown key 'gain'"},
      {"  t_distal_joint: {leader: f1_proximal_joint}\n", "already mimics 't_proximal_joint' in the URDF"},
      {"  f1_distal_joint: {leader: f2_distal_joint}\n  f2_distal_joint: {leader: f1_distal_joint}\n", "cycle"},
  };
  int i = 0;
  for (const auto& [yaml, expected] : cases) {
    const std::string msg = error_of(with_couplings(yaml, "bad" + std::to_string(i++) + ".yaml"));
    EXPECT_NE(msg.find(expected), std::string::npos) << yaml << " -> " << msg;
  }
}

TEST(HandDescriptionCouplings, TheWildHandCouplesItsUrdfWithoutMimicTags) {
  const RobotDescription d = load_robot_description(test::robots_data("wild_hand.yaml"));
  const RobotModel& m = d.model;
  EXPECT_EQ(m.nq, 11);
  int followers = 0;
  for (const Joint& j : m.joints) followers += j.mimic.has_value();
  EXPECT_EQ(followers, 4);
  // The scissor spread: F2 swings by minus F1's spread.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  q[m.joints[m.joint_index("f1_spread")].q_index] = 0.15;
  EXPECT_NEAR(expand_mimic(m, q)[m.joints[m.joint_index("f2_spread")].q_index], -0.15, 1e-15);
  EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
}

TEST(HandDescriptionMount, AHandFromItsOwnUrdfMountsOnAnArmLink) {
  const RobotDescription mounted = load_robot_description(test::robots_data("arm6_wild_hand.yaml"));
  const RobotDescription hand = load_robot_description(test::robots_data("wild_hand.yaml"));
  const RobotModel& m = mounted.model;
  EXPECT_EQ(m.nq, 6 + 11);
  EXPECT_EQ(mounted.arm_joints.size(), 6u);
  const int flange = m.link_index("arm6_flange"), palm = m.link_index("wh_palm");
  ASSERT_GE(flange, 0);
  ASSERT_GE(palm, 0);
  std::mt19937_64 rng(5);
  const Eigen::VectorXd q = random_configuration(m, rng);
  const auto X = forward_kinematics(m, q);
  // The palm sits 0.035 m along the flange's z axis.
  const Eigen::Isometry3d X_FP = X[flange].inverse() * X[palm];
  EXPECT_TRUE(X_FP.isApprox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.035)), 1e-12));
  // Below the palm, the mounted hand moves as the hand alone does with the same hand joint values.
  Eigen::VectorXd q_hand = Eigen::VectorXd::Zero(hand.model.nq);
  for (const Joint& j : hand.model.joints)
    if (j.q_index >= 0) q_hand[j.q_index] = q[m.joints[m.joint_index(j.name)].q_index];
  const auto X_hand = forward_kinematics(hand.model, q_hand);
  for (const FingerDescription& f : hand.fingers) {
    const int tip = m.link_index(hand.model.links[f.tip_link].name);
    EXPECT_TRUE((X[palm].inverse() * X[tip]).isApprox(X_hand[hand.palm.link].inverse() * X_hand[f.tip_link], 1e-12))
        << f.name;
  }
  // The couplings apply to the composed model's joints.
  EXPECT_TRUE(m.joints[m.joint_index("f2_spread")].mimic);
}

TEST(HandDescriptionMount, BadMountsAreInputErrors) {
  const std::string dir = test::robots_data("");
  auto mount_error = [&](const std::string& mount, const std::string& name) {
    std::string text = read(test::robots_data("arm6_wild_hand.yaml"));
    const auto a = text.find("mount: "), b = text.find('\n', a);
    text.replace(a, b - a, "mount: " + mount);
    text.replace(text.find("urdf: arm6.urdf"), 15, "urdf: " + dir + "arm6.urdf");
    return error_of(test::write_file(test::temp_dir() / name, text));
  };
  std::string msg = mount_error("{urdf: " + dir + "wild_hand.urdf, link: nowhere}", "link.yaml");
  EXPECT_NE(msg.find("'mount.link' names link 'nowhere'"), std::string::npos) << msg;
  msg = mount_error("{urdf: " + dir + "none.urdf, link: arm6_flange}", "file.yaml");
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  msg = mount_error("{urdf: " + dir + "arm6.urdf, link: arm6_flange}", "clash.yaml");
  EXPECT_NE(msg.find("in both the arm's and the hand's URDF"), std::string::npos) << msg;
  msg = mount_error("{urdf: " + dir + "wild_hand.urdf, link: arm6_flange, offset: [0, 0, 1]}", "key.yaml");
  EXPECT_NE(msg.find("unknown key 'offset'"), std::string::npos) << msg;
}

TEST(HandDescriptionMount, AnArmAloneHasNoHandAndCannotGrasp) {
  const RobotDescription d = load_robot_description(test::robots_data("arm6.yaml"));
  EXPECT_FALSE(d.has_hand());
  EXPECT_EQ(d.arm_joints.size(), 6u);
  EXPECT_EQ(d.palm.link, d.arm_tool_link);
  try {
    require_hand(d);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), d.file);
    EXPECT_NE(e.detail().find("arm without a hand"), std::string::npos) << e.detail();
  }
  // Fingers given must still be three.
  std::string text = read(test::robots_data("arm6.yaml")) + "palm: {link: arm6_flange, normal: [0, 0, 1]}\nfingers: []\n";
  text.replace(text.find("urdf: arm6.urdf"), 15, "urdf: " + test::robots_data("arm6.urdf"));
  EXPECT_NE(error_of(test::write_file(test::temp_dir() / "fingers.yaml", text)).find("exactly three fingers"),
            std::string::npos);
}

}  // namespace
}  // namespace graspsim
