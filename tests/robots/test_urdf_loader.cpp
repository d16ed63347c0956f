#include "robots/urdf_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "objects/error.hpp"
#include "robot_test_util.hpp"
#include "robots/kinematics.hpp"

namespace graspsim {
namespace {

using test::temp_dir;
using test::write_file;

// base --(revolute z, at (1,0,0))--> link1 --(prismatic x, at (0,1,0), yaw pi/2)--> link2 --(fixed, (0,0,1))-->
// link3; link4 hangs off link1 through a continuous joint mimicking j1 (x 2 + 0.1).
const char* kSmallUrdf = R"(<?xml version="1.0"?>
<robot name="small">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
      <mass value="2.5"/>
      <inertia ixx="1" ixy="0.1" ixz="0.2" iyy="2" iyz="0.3" izz="3"/>
    </inertial>
    <collision><origin xyz="0 0 0.5"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
    <visual><geometry><cylinder radius="0.02" length="0.4"/></geometry><material name="red"><color rgba="1 0 0 1"/></material></visual>
  </link>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
    <dynamics damping="0.5" friction="0.25"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 1 0" rpy="0 0 1.5707963267948966"/><axis xyz="2 0 0"/>
    <limit lower="0" upper="1" effort="100" velocity="0.5"/>
  </joint>
  <joint name="j3" type="fixed">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 1"/>
  </joint>
  <joint name="j4" type="continuous">
    <parent link="link1"/><child link="link4"/>
    <axis xyz="1 0 0"/>
    <mimic joint="j1" multiplier="2" offset="0.1"/>
  </joint>
</robot>
)";

TEST(UrdfLoader, SmallModelStructure) {
  const RobotModel m = parse_urdf(kSmallUrdf, "small.urdf");
  EXPECT_EQ(m.name, "small");
  ASSERT_EQ(m.links.size(), 5u);
  ASSERT_EQ(m.joints.size(), 4u);
  EXPECT_EQ(m.links[m.root_link].name, "base");
  EXPECT_EQ(m.nq, 3);
  // Topological order: each joint's parent link is the root or the child of an earlier joint.
  std::vector<bool> placed(m.links.size(), false);
  placed[m.root_link] = true;
  for (int j : m.joints_in_topological_order) {
    EXPECT_TRUE(placed[m.joints[j].parent_link]) << m.joints[j].name;
    placed[m.joints[j].child_link] = true;
  }
  const Joint& j2 = m.joints[m.joint_index("j2")];
  EXPECT_EQ(j2.type, JointType::prismatic);
  EXPECT_TRUE(j2.axis.isApprox(Eigen::Vector3d::UnitX()));  // normalised
  EXPECT_DOUBLE_EQ(j2.upper, 1.0);
  EXPECT_DOUBLE_EQ(j2.effort, 100.0);
  const Joint& j1 = m.joints[m.joint_index("j1")];
  EXPECT_DOUBLE_EQ(j1.damping, 0.5);
  EXPECT_DOUBLE_EQ(j1.friction, 0.25);
  EXPECT_EQ(m.joints[m.joint_index("j3")].q_index, -1);
  const Joint& j4 = m.joints[m.joint_index("j4")];
  EXPECT_EQ(j4.type, JointType::continuous);
  EXPECT_TRUE(std::isinf(j4.lower) && j4.lower < 0 && std::isinf(j4.upper));
  ASSERT_TRUE(j4.mimic.has_value());
  EXPECT_EQ(j4.mimic->joint, m.joint_index("j1"));
  EXPECT_DOUBLE_EQ(j4.mimic->multiplier, 2.0);
  EXPECT_DOUBLE_EQ(j4.mimic->offset, 0.1);

  const Link& link1 = m.links[m.link_index("link1")];
  ASSERT_TRUE(link1.inertial.has_value());
  EXPECT_DOUBLE_EQ(link1.inertial->mass, 2.5);
  Eigen::Matrix3d I;
  I << 1, 0.1, 0.2, 0.1, 2, 0.3, 0.2, 0.3, 3;
  EXPECT_TRUE(link1.inertial->inertia.isApprox(I));
  EXPECT_TRUE(link1.inertial->X_LI.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(link1.inertial->X_LI.linear().col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  ASSERT_EQ(link1.collisions.size(), 2u);
  EXPECT_EQ(link1.collisions[0].type, Geometry::Type::box);
  EXPECT_TRUE(link1.collisions[0].box_size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(link1.collisions[0].X_LG.translation().isApprox(Eigen::Vector3d(0, 0, 0.5)));
  EXPECT_EQ(link1.collisions[1].type, Geometry::Type::sphere);
  EXPECT_DOUBLE_EQ(link1.collisions[1].radius, 0.05);
  ASSERT_EQ(link1.visuals.size(), 1u);
  EXPECT_EQ(link1.visuals[0].type, Geometry::Type::cylinder);
  EXPECT_DOUBLE_EQ(link1.visuals[0].length, 0.4);
  EXPECT_TRUE(link1.visuals[0].rgba.isApprox(Eigen::Vector4d(1, 0, 0, 1)));
}

TEST(UrdfLoader, ForwardKinematicsMatchesHandComputedPoses) {
  const RobotModel m = parse_urdf(kSmallUrdf, "small.urdf");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  q[m.joints[m.joint_index("j1")].q_index] = M_PI / 2;
  q[m.joints[m.joint_index("j2")].q_index] = 0.5;
  q[m.joints[m.joint_index("j4")].q_index] = 123.0;  // a mimic follower's entry is ignored
  const auto X = forward_kinematics(m, q);
  // link1: at (1,0,0), yawed 90 degrees.
  EXPECT_TRUE(X[m.link_index("link1")].translation().isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(X[m.link_index("link1")].linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  // link2: joint origin (1,0,0) + Rz(90)(0,1,0) = (0,0,0), yaw 180; slid 0.5 along its x = world -x.
  EXPECT_TRUE(X[m.link_index("link2")].translation().isApprox(Eigen::Vector3d(-0.5, 0, 0), 1e-12));
  EXPECT_TRUE(X[m.link_index("link2")].linear().isApprox(
      Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  // link3: 1 m above link2.
  EXPECT_TRUE(X[m.link_index("link3")].translation().isApprox(Eigen::Vector3d(-0.5, 0, 1), 1e-12));
  // link4: rotated about link1's x (world y) by 2 * pi/2 + 0.1.
  const Eigen::Matrix3d R4 = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                             Eigen::AngleAxisd(M_PI + 0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(X[m.link_index("link4")].linear().isApprox(R4, 1e-12));
  const Eigen::VectorXd qe = expand_mimic(m, q);
  EXPECT_NEAR(qe[m.joints[m.joint_index("j4")].q_index], M_PI + 0.1, 1e-15);
}

std::string expect_input_error(const std::string& xml, const std::string& file, const UrdfLoadOptions& o = {}) {
  try {
    parse_urdf(xml, file, o);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    return e.detail();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(UrdfLoader, MalformedUrdfNamesFile) {
  const std::string msg = expect_input_error("<robot name='x'><link name='a'></robot>", "broken.urdf");
  EXPECT_NE(msg.find("malformed URDF"), std::string::npos) << msg;
  const std::string dir = temp_dir().string();
  const std::string path = write_file(temp_dir() / "bad.urdf", "<robot><joint name='j'/></robot>");
  try {
    load_urdf(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_THROW(load_urdf(dir + "/does_not_exist.urdf"), InputError);
}

// Nesting is refused past 32 levels, before TinyXML parses it (its time grows with the square of the depth); a
// URDF with extension tags nested well beyond a real one's depth still loads.
TEST(UrdfLoader, ElementsNestedFarBeyondAnyRobotAreRefusedBeforeParsing) {
  const auto nested = [](int depth) {
    std::string xml = "<robot name='r'><link name='a'><visual><geometry><box size='1 1 1'/></geometry></visual>";
    for (int i = 0; i < depth; ++i) xml += "<extension>";
    for (int i = 0; i < depth; ++i) xml += "</extension>";
    return xml + "</link></robot>";
  };
  EXPECT_EQ(parse_urdf(nested(20), "deep.urdf").links.size(), 1u);  // 22 levels in all
  const std::string msg = expect_input_error(nested(40), "deep.urdf");
  EXPECT_NE(msg.find("nested more than 32 deep"), std::string::npos) << msg;
  // A declaration left open ends at its first '>' for TinyXML, so what follows it still counts.
  const std::string open_declaration = "<robot name='r'><?xml version='1.0'" + nested(40).substr(15);
  EXPECT_NE(expect_input_error(open_declaration, "deep.urdf").find("nested more than"), std::string::npos);
  // So does a '<' that starts no name (TinyXML reads an unknown node to its first '>', quotes and all).
  const std::string unknown_node = "<robot name='r'><'a'''x>" + nested(40).substr(16);
  EXPECT_NE(expect_input_error(unknown_node, "deep.urdf").find("nested more than"), std::string::npos);
  // Quotes delimit an attribute's value, where "/>" does not close the element.
  const std::string quoted = "<robot name='r'><link name='a'><x a='/>'>" + nested(40).substr(31) + "</x>";
  EXPECT_NE(expect_input_error(quoted, "deep.urdf").find("nested more than"), std::string::npos);
}

TEST(UrdfLoader, RejectsFloatingAndPlanarJoints) {
  const std::string floating = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="free_base" type="floating"><parent link="a"/><child link="b"/></joint></robot>)";
  const std::string msg = expect_input_error(floating, "f.urdf");
  EXPECT_NE(msg.find("joint 'free_base'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("floating"), std::string::npos) << msg;
  const std::string planar = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="slide" type="planar"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>)";
  EXPECT_NE(expect_input_error(planar, "p.urdf").find("planar"), std::string::npos);
}

TEST(UrdfLoader, RejectsCycles) {
  // A link with two parents.
  const std::string two_parents = R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="ac" type="fixed"><parent link="a"/><child link="c"/></joint>
    <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint></robot>)";
  std::string msg = expect_input_error(two_parents, "two_parents.urdf");
  EXPECT_NE(msg.find("link 'c' has two parent joints"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cycle"), std::string::npos) << msg;
  // A loop with no root.
  const std::string loop = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)";
  msg = expect_input_error(loop, "loop.urdf");
  EXPECT_NE(msg.find("cycle"), std::string::npos) << msg;
}

TEST(UrdfLoader, RejectsBadMimic) {
  const std::string xml = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
      <limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="ghost"/></joint></robot>)";
  const std::string msg = expect_input_error(xml, "m.urdf");
  EXPECT_NE(msg.find("'ghost'"), std::string::npos) << msg;
}

std::string mesh_urdf(const std::string& filename) {
  return R"(<robot name="r"><link name="palm"><visual><geometry><mesh filename=")" + filename +
         R"(" scale="2 2 2"/></geometry></visual></link></robot>)";
}

TEST(UrdfLoader, MissingMeshNamesUrdfLinkAndMesh) {
  const std::string file = (temp_dir() / "robot.urdf").string();
  const std::string msg = expect_input_error(mesh_urdf("meshes/nothing_here.stl"), file);
  EXPECT_NE(msg.find("link 'palm' visual mesh"), std::string::npos) << msg;
  EXPECT_NE(msg.find("meshes/nothing_here.stl"), std::string::npos) << msg;
  const std::string pkg = expect_input_error(mesh_urdf("package://no_such_pkg/a.stl"), file);
  EXPECT_NE(pkg.find("package 'no_such_pkg' not found"), std::string::npos) << pkg;
  EXPECT_NE(pkg.find("link 'palm'"), std::string::npos) << pkg;
}

TEST(UrdfLoader, ResolvesRelativeFileAndPackageUris) {
  const auto dir = temp_dir();
  const std::string obj = test::robots_data("meshes/palm.obj");
  std::filesystem::create_directories(dir / "root" / "my_pkg" / "meshes");
  std::filesystem::copy_file(obj, dir / "root" / "my_pkg" / "meshes" / "palm.obj",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(obj, dir / "palm.obj", std::filesystem::copy_options::overwrite_existing);
  const std::string file = (dir / "robot.urdf").string();

  auto check = [&](const RobotModel& m) {
    const Geometry& g = m.links[0].visuals.at(0);
    EXPECT_EQ(g.type, Geometry::Type::mesh);
    EXPECT_TRUE(g.mesh_scale.isApprox(Eigen::Vector3d(2, 2, 2)));
    ASSERT_TRUE(g.mesh);
    // The unit cube scaled by 2.
    double max_x = -1;
    for (const auto& v : g.mesh->vertices) max_x = std::max(max_x, v.x());
    EXPECT_NEAR(max_x, 1.0, 1e-9);
  };
  check(parse_urdf(mesh_urdf("palm.obj"), file));                          // relative to the URDF
  check(parse_urdf(mesh_urdf("file://" + (dir / "palm.obj").string()), file));
  UrdfLoadOptions root;  // a root holding package folders
  root.package_paths = {(dir / "root").string()};
  check(parse_urdf(mesh_urdf("package://my_pkg/meshes/palm.obj"), file, root));
  UrdfLoadOptions itself;  // the package folder itself
  itself.package_paths = {(dir / "root" / "my_pkg").string()};
  check(parse_urdf(mesh_urdf("package://my_pkg/meshes/palm.obj"), file, itself));
  UrdfLoadOptions mapped;  // NAME=DIR
  mapped.package_paths = {"other_name=" + (dir / "root" / "my_pkg").string()};
  check(parse_urdf(mesh_urdf("package://other_name/meshes/palm.obj"), file, mapped));
  // GRASPSIM_PACKAGE_PATH, colon-separated, after the flags.
  ::setenv("GRASPSIM_PACKAGE_PATH", ("/nonexistent:" + (dir / "root").string()).c_str(), 1);
  check(parse_urdf(mesh_urdf("package://my_pkg/meshes/palm.obj"), file));
  const auto path = package_search_path({"/flag"});
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[0], "/flag");
  EXPECT_EQ(path[1], "/nonexistent");
  ::unsetenv("GRASPSIM_PACKAGE_PATH");
  // Without loading, the mesh must still exist, but stays unloaded.
  UrdfLoadOptions lazy = root;
  lazy.load_visual_meshes = false;
  const RobotModel m = parse_urdf(mesh_urdf("package://my_pkg/meshes/palm.obj"), file, lazy);
  EXPECT_FALSE(m.links[0].visuals[0].mesh);
  EXPECT_FALSE(m.links[0].visuals[0].mesh_path.empty());
  EXPECT_THROW(parse_urdf(mesh_urdf("package://my_pkg/meshes/none.obj"), file, lazy), InputError);
}

TEST(UrdfLoader, TestRobotLoads) {
  UrdfLoadOptions o;
  o.package_paths = {"test_robot_meshes=" + test::robots_data("meshes")};
  const RobotModel m = load_urdf(test::robots_data("test_arm_hand.urdf"), o);
  EXPECT_EQ(m.nq, 15);
  EXPECT_EQ(m.links[m.root_link].name, "base_link");
  EXPECT_TRUE(m.joints[m.joint_index("t_distal_joint")].mimic.has_value());
}

// ---- The Barrett WAM + BarrettHand from testdata ----

UrdfLoadOptions wam_options() {
  UrdfLoadOptions o;
  o.package_paths = {"herb_description=" + test::wam_dir()};
  return o;
}

Eigen::Isometry3d origin(double x, double y, double z, double r, double p, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << x, y, z;
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

Eigen::Isometry3d rot(const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return X;
}

TEST(UrdfLoaderWam, LoadsBothUrdfs) {
  GRASPSIM_REQUIRE_WAM();
  const RobotModel a = load_urdf(test::wam_dir() + "/wam_bh282.urdf", wam_options());
  const RobotModel b = load_urdf(test::wam_dir() + "/wam_bh282.relative.urdf");  // no package path needed
  for (const RobotModel* m : {&a, &b}) {
    EXPECT_EQ(m->links.size(), 18u);
    EXPECT_EQ(m->joints.size(), 17u);
    EXPECT_EQ(m->nq, 15);
    EXPECT_EQ(m->links[m->root_link].name, "/wam_base");
    for (const auto& link : m->links) EXPECT_EQ(link.name[0], '/');
    int mimics = 0;
    for (const auto& joint : m->joints) mimics += joint.mimic.has_value();
    EXPECT_EQ(mimics, 4);
    EXPECT_DOUBLE_EQ(m->joints[m->joint_index("/j01")].effort, 0.0);  // as declared; descriptions override
    const Joint& j02 = m->joints[m->joint_index("/j02")];
    ASSERT_TRUE(j02.mimic);
    EXPECT_EQ(m->joints[j02.mimic->joint].name, "/j01");
    EXPECT_NEAR(j02.mimic->multiplier, 0.321428571429, 1e-12);
    // Every link has its geometry, meshes loaded.
    const Link& palm = m->links[m->link_index("/hand_base")];
    ASSERT_EQ(palm.collisions.size(), 1u);
    ASSERT_TRUE(palm.collisions[0].mesh);
    EXPECT_GT(palm.collisions[0].mesh->triangles.size(), 20000u);
    EXPECT_TRUE(palm.collisions[0].X_LG.translation().isApprox(Eigen::Vector3d(-0.112, -0.056, -0.023)));
    const Link& wam1 = m->links[m->link_index("/wam1")];
    ASSERT_TRUE(wam1.inertial);
    EXPECT_NEAR(wam1.inertial->inertia(0, 1), -0.00213041, 1e-12);  // off-diagonal terms kept
    EXPECT_NEAR(wam1.inertial->inertia(1, 0), -0.00213041, 1e-12);
  }
  for (std::size_t l = 0; l < a.links.size(); ++l) {
    EXPECT_EQ(a.links[l].name, b.links[l].name);
    for (std::size_t g = 0; g < a.links[l].visuals.size(); ++g)
      EXPECT_EQ(a.links[l].visuals[g].mesh_path, b.links[l].visuals[g].mesh_path);
  }
}

TEST(UrdfLoaderWam, ForwardKinematicsMatchesComposedJointOrigins) {
  GRASPSIM_REQUIRE_WAM();
  UrdfLoadOptions o = wam_options();
  o.load_collision_meshes = o.load_visual_meshes = false;
  const RobotModel m = load_urdf(test::wam_dir() + "/wam_bh282.urdf", o);
  std::mt19937_64 rng(7);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng);
    auto qv = [&](const char* name) { return q[m.joints[m.joint_index(name)].q_index]; };
    const auto X = forward_kinematics(m, q);
    // The arm: joint origins copied from wam_bh282.urdf, each joint rotating about its z.
    Eigen::Isometry3d T = origin(0.22, 0.14, 0.346, -1.1127E-16, 0, 0) * rot(z, qv("/j1"));
    EXPECT_TRUE(X[m.link_index("/wam1")].isApprox(T, 1e-12));
    T = T * origin(0, 0, 0, -1.5708, -4.0281E-16, -3.9443E-31) * rot(z, qv("/j2"));
    T = T * origin(0, 0, 0, 1.5708, -3.9443E-31, 4.0281E-16) * rot(z, qv("/j3"));
    T = T * origin(0.045, 0, 0.55, -1.5708, 0, 0) * rot(z, qv("/j4"));
    EXPECT_TRUE(X[m.link_index("/wam4")].isApprox(T, 1e-12));
    T = T * origin(-0.045, 0, 0, 1.5708, 0, 0) * rot(z, qv("/j5"));
    T = T * origin(0, 0, 0.3, -1.5708, 0, 0) * rot(z, qv("/j6"));
    T = T * origin(0, 0, 0, 1.5708, 0, 0) * rot(z, qv("/j7"));
    EXPECT_TRUE(X[m.link_index("/wam7")].isApprox(T, 1e-12));
    T = T * origin(0, 0, 0.072, 0, 0, 1.5707963267948966);
    EXPECT_TRUE(X[m.link_index("/hand_base")].isApprox(T, 1e-12));
    const Eigen::Isometry3d H = T;
    // Finger 1 (/j10 mimics the spread /j00 x 1; /j12 mimics /j11 x 0.321428571429).
    T = H * origin(0.025, 0, 0.0754, -9.2871E-30, -0.0058448, -1.5708) *
        rot(Eigen::Vector3d(0.0058448, 0, 0.99998), qv("/j00"));
    EXPECT_TRUE(X[m.link_index("/finger1_0")].isApprox(T, 1e-12));
    T = T * origin(0.05, 0.001, -0.028, 1.5707963267948966, 0, 0) * rot(z, qv("/j11"));
    T = T * origin(0.0699356847396015, 0.00300000000003377, 0.000199999999999378, 1.95799899548702E-16,
                   2.29686057908074E-16, 0.700079983587682) *
        rot(z, 0.321428571429 * qv("/j11"));
    EXPECT_TRUE(X[m.link_index("/finger1_2")].isApprox(T, 1e-12));
    // The thumb.
    T = H * origin(-0.0018, 0.053, 0.048, 1.5707963267948966, 0, 1.5707963267948966) * rot(z, qv("/j21"));
    T = T * origin(0.0699356847396236, 0.00300000000000011, 0.000199999999999993, 5.6276902721421E-16,
                   5.75421399737176E-16, 0.698131700797743) *
        rot(z, 0.321428571429 * qv("/j21"));
    EXPECT_TRUE(X[m.link_index("/finger2_2")].isApprox(T, 1e-12));
  }
}

TEST(UrdfLoaderWam, MimicFollowersTrackLeaders) {
  GRASPSIM_REQUIRE_WAM();
  UrdfLoadOptions o = wam_options();
  o.load_collision_meshes = o.load_visual_meshes = false;
  const RobotModel m = load_urdf(test::wam_dir() + "/wam_bh282.urdf", o);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q = random_configuration(m, rng);
    const Eigen::VectorXd qe = expand_mimic(m, q);
    for (const auto& joint : m.joints) {
      if (!joint.mimic) continue;
      const Joint& leader = m.joints[joint.mimic->joint];
      EXPECT_NEAR(qe[joint.q_index], joint.mimic->multiplier * qe[leader.q_index] + joint.mimic->offset, 1e-15)
          << joint.name;
    }
    // FK ignores follower entries: scrambling them changes nothing; moving a leader moves its followers.
    Eigen::VectorXd scrambled = q;
    for (const auto& joint : m.joints)
      if (joint.mimic) scrambled[joint.q_index] += 1.0;
    const auto X = forward_kinematics(m, q), Xs = forward_kinematics(m, scrambled);
    for (std::size_t l = 0; l < X.size(); ++l) EXPECT_TRUE(X[l].isApprox(Xs[l], 1e-14)) << m.links[l].name;
    const int j01 = m.joint_index("/j01"), j02 = m.joint_index("/j02");
    Eigen::VectorXd moved = q;
    moved[m.joints[j01].q_index] += 0.3;
    const auto Xm = forward_kinematics(m, moved);
    const int distal = m.link_index("/finger0_2"), proximal = m.link_index("/finger0_1");
    const Eigen::Isometry3d X_PD = X[proximal].inverse() * X[distal];
    const Eigen::Isometry3d X_PDm = Xm[proximal].inverse() * Xm[distal];
    const double turned = Eigen::AngleAxisd(X_PD.linear().transpose() * X_PDm.linear()).angle();
    EXPECT_NEAR(turned, m.joints[j02].mimic->multiplier * 0.3, 1e-9);
  }
}


// The COLLADA visuals declare Y_UP, yet their coordinates are Z-up like the collision STLs (ROS tools take them
// as written): the loaded visual and collision meshes of a link must occupy the same box in the link frame.
TEST(UrdfLoaderWam, YUpColladaVisualsLineUpWithCollisionMeshes) {
  GRASPSIM_REQUIRE_WAM();
  const RobotModel m = load_urdf(test::wam_dir() + "/wam_bh282.urdf", wam_options());
  auto box = [](const Geometry& g) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto& v : g.mesh->vertices) {
      const Eigen::Vector3d p = g.X_LG * v;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    return std::make_pair(lo, hi);
  };
  for (const char* name : {"/finger0_1", "/finger1_2", "/finger2_1", "/wam2", "/wam7"}) {
    const Link& link = m.links[m.link_index(name)];
    ASSERT_FALSE(link.visuals.empty() || link.collisions.empty()) << name;
    ASSERT_TRUE(link.visuals[0].mesh && link.collisions[0].mesh) << name;
    EXPECT_NE(link.visuals[0].mesh_path.find(".dae"), std::string::npos);
    const auto [vlo, vhi] = box(link.visuals[0]);
    const auto [clo, chi] = box(link.collisions[0]);
    const Eigen::Vector3d vc = 0.5 * (vlo + vhi), cc = 0.5 * (clo + chi);
    EXPECT_LT((vc - cc).norm(), 0.01) << name << ": visual centre " << vc.transpose() << " collision " << cc.transpose();
    EXPECT_LT(((vhi - vlo) - (chi - clo)).cwiseAbs().maxCoeff(), 0.02) << name;
  }
}

}  // namespace
}  // namespace graspsim
