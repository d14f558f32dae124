#include "engine/robot/robot_description.h"

#include "engine/input_error.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

// Values written in the URDF with at most 17 significant digits read back exactly; rotations
// pass through urdfdom's quaternion, so they agree to rounding.
constexpr double kRotationTolerance = 1e-15;
// btConvexHullComputer rounds hull vertices to ~1e-4 of the points' box (convex_decomposition.h).
constexpr double kHullTolerance_m = 1e-4 * 0.04;

const char* const kInertialA = R"(
    <inertial><mass value="1.5"/><origin xyz="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.025"/></inertial>)";

/// A box-shaped link named `name` with a valid inertia.
std::string link(const std::string& name, const std::string& inertial = kInertialA) {
  return "<link name=\"" + name + "\">" + inertial + "</link>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child,
                  const std::string& limit =
                      "<limit lower=\"-1\" upper=\"1\" effort=\"0.95\" velocity=\"8.48\"/>") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><axis xyz=\"0 0 1\"/>" + limit + "</joint>\n";
}

std::string robot(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"test_robot\">\n" + body + "</robot>\n";
}

class RobotDescriptionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() /
           ("griplab_robot_description_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  /// A unit cube OBJ (side 1, centred on the origin): with scale s its hull is s/2 * corners.
  fs::path write_cube_obj(const std::string& name) const {
    std::string obj;
    for (int i = 0; i < 8; ++i) {
      obj += "v " + std::to_string((i & 1) ? 0.5 : -0.5) + " " +
             std::to_string((i & 2) ? 0.5 : -0.5) + " " + std::to_string((i & 4) ? 0.5 : -0.5) +
             "\n";
    }
    // Outward CCW faces of the cube with vertex index bits (x, y, z) = (1, 2, 4).
    obj += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    return write(name, obj);
  }

  /// The InputError message of loading `urdf_text`, or "" if it loads.
  std::string error_of(const std::string& urdf_text) {
    path_ = write("robot.urdf", urdf_text);
    try {
      (void)load_robot_description(path_);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  /// Asserts the error names the file and every one of `names` (urdfdom's own messages write
  /// names in brackets, griplab's in quotes, so the names here are searched bare).
  void expect_error_naming(const std::string& urdf_text, std::initializer_list<std::string> names) {
    const std::string message = error_of(urdf_text);
    ASSERT_FALSE(message.empty()) << "expected an InputError";
    EXPECT_NE(message.find(path_.string()), std::string::npos) << message;
    for (const std::string& n : names) {
      EXPECT_NE(message.find(n), std::string::npos) << n << " in: " << message;
    }
  }

  fs::path dir_;
  fs::path path_;
};

TEST_F(RobotDescriptionTest, TwoLinkChainParsesWithExactNumbers) {
  write_cube_obj("cube.obj");
  const std::string text = robot(R"(
  <link name="base">
    <inertial><mass value="1.25"/><origin xyz="0.01 -0.02 0.03" rpy="0 0 0"/>
      <inertia ixx="0.004" ixy="0.0001" ixz="-0.0002" iyy="0.005" iyz="0.0003" izz="0.006"/>
    </inertial>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
  </link>
  <link name="finger">
    <inertial><mass value="0.25"/><origin xyz="0 0 0.04" rpy="0.1 0.2 0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0004"/></inertial>
    <collision><geometry><cylinder radius="0.01" length="0.08"/></geometry></collision>
    <collision><origin xyz="0 0 0.08"/><geometry><sphere radius="0.012"/></geometry></collision>
    <collision><geometry><mesh filename="cube.obj" scale="0.02 0.03 0.04"/></geometry></collision>
  </link>
  <joint name="knuckle" type="revolute">
    <parent link="base"/><child link="finger"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 1.5"/>
    <axis xyz="0 0 2"/>
    <limit lower="-0.5" upper="1.25" effort="0.95" velocity="8.48"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>)");
  path_ = write("chain.urdf", text);
  const RobotDescription r = load_robot_description(path_);

  EXPECT_EQ(r.name, "test_robot");
  EXPECT_EQ(r.root_link, "base");
  ASSERT_EQ(r.links.size(), 2u);
  ASSERT_EQ(r.joints.size(), 1u);
  EXPECT_EQ(r.links[0].name, "base");
  EXPECT_EQ(r.links[1].name, "finger");
  EXPECT_DOUBLE_EQ(r.total_mass_kg(), 1.5);

  const LinkDescription& base = r.links[0];
  EXPECT_EQ(base.mass_kg, 1.25);
  EXPECT_EQ(base.T_L_I.translation(), Eigen::Vector3d(0.01, -0.02, 0.03));
  Eigen::Matrix3d I;
  I << 0.004, 0.0001, -0.0002, 0.0001, 0.005, 0.0003, -0.0002, 0.0003, 0.006;
  EXPECT_EQ(base.I_I_kgm2, I);
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_EQ(base.collisions[0].kind, CollisionKind::box);
  EXPECT_EQ(base.collisions[0].box_size_m, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(base.collisions[0].T_L_C.translation(), Eigen::Vector3d(0, 0, 0.05));

  const LinkDescription& finger = r.links[1];
  const Eigen::Matrix3d R_L_I = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  EXPECT_LT((finger.T_L_I.linear() - R_L_I).cwiseAbs().maxCoeff(), kRotationTolerance);
  EXPECT_EQ(finger.I_I_kgm2.diagonal(), Eigen::Vector3d(0.0002, 0.0003, 0.0004));
  ASSERT_EQ(finger.collisions.size(), 3u);
  EXPECT_EQ(finger.collisions[0].kind, CollisionKind::cylinder);
  EXPECT_EQ(finger.collisions[0].radius_m, 0.01);
  EXPECT_EQ(finger.collisions[0].length_m, 0.08);
  EXPECT_EQ(finger.collisions[1].kind, CollisionKind::sphere);
  EXPECT_EQ(finger.collisions[1].radius_m, 0.012);
  const CollisionElement& mesh = finger.collisions[2];
  EXPECT_EQ(mesh.kind, CollisionKind::mesh);
  EXPECT_EQ(mesh.mesh_file, dir_ / "cube.obj");
  EXPECT_EQ(mesh.mesh_scale, Eigen::Vector3d(0.02, 0.03, 0.04));
  ASSERT_EQ(mesh.hull_points_C.size(), 8u);
  for (const Eigen::Vector3d& p : mesh.hull_points_C) {
    EXPECT_NEAR(std::abs(p.x()), 0.01, kHullTolerance_m);
    EXPECT_NEAR(std::abs(p.y()), 0.015, kHullTolerance_m);
    EXPECT_NEAR(std::abs(p.z()), 0.02, kHullTolerance_m);
  }

  const JointDescription& j = r.joints[0];
  EXPECT_EQ(j.name, "knuckle");
  EXPECT_EQ(j.kind, JointKind::revolute);
  EXPECT_EQ(j.parent_link, "base");
  EXPECT_EQ(j.child_link, "finger");
  EXPECT_EQ(j.T_P_J.translation(), Eigen::Vector3d(0.1, 0, 0.2));
  const Eigen::Matrix3d R_P_J = Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((j.T_P_J.linear() - R_P_J).cwiseAbs().maxCoeff(), kRotationTolerance);
  EXPECT_EQ(j.axis_J, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(j.lower, -0.5);
  EXPECT_EQ(j.upper, 1.25);
  EXPECT_EQ(j.effort, 0.95);
  EXPECT_EQ(j.velocity, 8.48);
  EXPECT_EQ(j.damping, 0.03);
  EXPECT_EQ(j.friction, 0.001);
}

TEST_F(RobotDescriptionTest, LinksAreInTopologicalOrderWithSiblingsInFileOrder) {
  // Joints listed child-first and out of name order.
  const RobotDescription r = [&] {
    path_ = write("tree.urdf", robot(link("tip") + link("palm") + link("b") + link("a") +
                                     joint("z_tip", "revolute", "a", "tip") +
                                     joint("y_b", "fixed", "palm", "b", "") +
                                     joint("x_a", "continuous", "palm", "a", "")));
    return load_robot_description(path_);
  }();
  ASSERT_EQ(r.links.size(), 4u);
  EXPECT_EQ(r.root_link, "palm");
  EXPECT_EQ(r.links[0].name, "palm");
  EXPECT_EQ(r.links[1].name, "b");  // y_b comes before x_a in the file
  EXPECT_EQ(r.links[2].name, "a");
  EXPECT_EQ(r.links[3].name, "tip");
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    EXPECT_EQ(r.joints[i].child_link, r.links[i + 1].name);
  }
  EXPECT_EQ(r.joints[2].kind, JointKind::revolute);
  EXPECT_EQ(r.joints[1].kind, JointKind::continuous);
  EXPECT_TRUE(std::isinf(r.joints[1].effort));  // continuous without <limit>
  EXPECT_TRUE(std::isinf(r.joints[1].lower));
}

TEST_F(RobotDescriptionTest, MissingFileIsAnInputErrorNamingIt) {
  const fs::path missing = dir_ / "nowhere.urdf";
  try {
    (void)load_robot_description(missing);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST_F(RobotDescriptionTest, DirectoryIsNotAReadableFile) {
  try {
    (void)load_robot_description(dir_);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir_.string()), std::string::npos) << e.what();
  }
}

TEST_F(RobotDescriptionTest, MalformedXmlQuotesUrdfdom) {
  const std::string message = error_of("<robot name=\"r\"><link name=\"a\"></robot>");
  ASSERT_FALSE(message.empty());
  EXPECT_NE(message.find(path_.string()), std::string::npos) << message;
  EXPECT_NE(message.find("urdfdom"), std::string::npos) << message;
}

TEST_F(RobotDescriptionTest, MissingMeshNamesLinkAndFile) {
  expect_error_naming(robot(R"(<link name="palm">)" + std::string(kInertialA) +
                            R"(<collision><geometry><mesh filename="palm.stl"/></geometry>
                               </collision></link>)"),
                      {"'palm'", "palm.stl"});
}

TEST_F(RobotDescriptionTest, UnknownJointTypeNamesJoint) {
  expect_error_naming(robot(link("a") + link("b") + joint("hinge", "screw", "a", "b")), {"hinge"});
}

TEST_F(RobotDescriptionTest, FloatingAndPlanarJointsAreNotSupported) {
  for (const std::string type : {"floating", "planar"}) {
    expect_error_naming(robot(link("a") + link("b") + joint("free", type, "a", "b", "")),
                        {"'free'", type});
  }
}

TEST_F(RobotDescriptionTest, NegativeMassNamesLink) {
  expect_error_naming(robot(link("palm", R"(<inertial><mass value="-0.1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)")),
                      {"'palm'"});
}

TEST_F(RobotDescriptionTest, ZeroMassWithInertiaNamesLink) {
  expect_error_naming(robot(link("palm", R"(<inertial><mass value="0"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)")),
                      {"'palm'"});
}

TEST_F(RobotDescriptionTest, MasslessMovingLinkNamesLinkAndJoint) {
  expect_error_naming(
      robot(link("palm") + "<link name=\"tip\"/>" + joint("knuckle", "revolute", "palm", "tip")),
      {"'tip'", "'knuckle'"});
}

TEST_F(RobotDescriptionTest, MasslessLinkWithMovingChildrenNamesLink) {
  // "mount" is massless and carries the moving "tip"; its fixed parent gives it no mass
  // either, since the root "world" is massless too.
  expect_error_naming(robot("<link name=\"world\"/><link name=\"mount\"/>" + link("tip") +
                            joint("weld", "fixed", "world", "mount", "") +
                            joint("knuckle", "revolute", "mount", "tip")),
                      {"'mount'"});
}

TEST_F(RobotDescriptionTest, MasslessFrameOnAMassiveLinkIsAccepted) {
  path_ = write("frames.urdf",
                robot("<link name=\"world\"/>" + link("palm") + "<link name=\"tip_frame\"/>" +
                      link("tip") + joint("weld", "fixed", "world", "palm", "") +
                      joint("knuckle", "revolute", "palm", "tip") +
                      joint("marker", "fixed", "tip", "tip_frame", "")));
  EXPECT_EQ(load_robot_description(path_).links.size(), 4u);
}

TEST_F(RobotDescriptionTest, InertiaNotPositiveDefiniteNamesLink) {
  expect_error_naming(robot(link("palm", R"(<inertial><mass value="1"/>
      <inertia ixx="0.01" ixy="0.02" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)")),
                      {"'palm'"});
}

TEST_F(RobotDescriptionTest, InertiaBreakingTriangleInequalityNamesLink) {
  // Positive definite, but 0.05 > 0.01 + 0.02: no body has these principal moments.
  const std::string message = error_of(robot(link("palm", R"(<inertial><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.05"/></inertial>)")));
  EXPECT_NE(message.find(path_.string()), std::string::npos) << message;
  EXPECT_NE(message.find("'palm'"), std::string::npos) << message;
  EXPECT_NE(message.find("triangle inequality"), std::string::npos) << message;
}

TEST_F(RobotDescriptionTest, LinkWithTwoParentsNamesLinkAndJoints) {
  expect_error_naming(
      robot(link("palm") + link("a") + link("b") + joint("knuckle_1", "revolute", "palm", "a") +
            joint("knuckle_2", "revolute", "a", "b") + joint("knuckle_3", "revolute", "palm", "b")),
      {"'b'", "knuckle_2", "knuckle_3"});
}

TEST_F(RobotDescriptionTest, LoopWithoutRootNamesJoints) {
  // Every link has a parent: urdfdom finds no root; the message still names the joints.
  expect_error_naming(robot(link("a") + link("b") + joint("hinge_ab", "revolute", "a", "b") +
                            joint("hinge_ba", "revolute", "b", "a")),
                      {"hinge_ab", "hinge_ba"});
}

TEST_F(RobotDescriptionTest, LoopDetachedFromTheTreeNamesLinks) {
  // urdfdom accepts this (one root, "palm"); the loop c <-> d is unreachable from it.
  expect_error_naming(robot(link("palm") + link("link_c") + link("link_d") +
                            joint("hinge_cd", "revolute", "link_c", "link_d") +
                            joint("hinge_dc", "revolute", "link_d", "link_c")),
                      {"link_c", "link_d"});
}

TEST_F(RobotDescriptionTest, JointNamingMissingLinkNamesJointAndLink) {
  expect_error_naming(robot(link("palm") + joint("knuckle", "revolute", "palm", "ghost")),
                      {"knuckle", "ghost"});
}

TEST_F(RobotDescriptionTest, LowerLimitAboveUpperNamesJoint) {
  expect_error_naming(robot(link("palm") + link("tip") +
                            joint("knuckle", "revolute", "palm", "tip",
                                  "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>")),
                      {"'knuckle'"});
}

TEST_F(RobotDescriptionTest, NonPositiveEffortNamesJoint) {
  expect_error_naming(
      robot(link("palm") + link("tip") +
            joint("knuckle", "prismatic", "palm", "tip",
                  "<limit lower=\"0\" upper=\"0.1\" effort=\"0\" velocity=\"1\"/>")),
      {"'knuckle'"});
}

TEST_F(RobotDescriptionTest, NonPositiveVelocityNamesJoint) {
  expect_error_naming(robot(link("palm") + link("tip") +
                            joint("knuckle", "revolute", "palm", "tip",
                                  "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"-2\"/>")),
                      {"'knuckle'"});
}

TEST_F(RobotDescriptionTest, RevoluteWithoutLimitsQuotesUrdfdomNamingJoint) {
  expect_error_naming(
      robot(link("palm") + link("tip") + joint("knuckle", "revolute", "palm", "tip", "")),
      {"knuckle", "urdfdom"});
}

TEST(LeapHandSharedCopyTest, FailsNamingTheMissingPalmMesh) {
  // The shared copy beside the checkout (../shared), absent on a machine with the clone alone.
  const fs::path urdf = fs::path(GRIPLAB_SOURCE_DIR) / ".." / "shared" / "hands" / "leap_hand" / "robot.urdf";
  if (!fs::exists(urdf)) GTEST_SKIP() << urdf << " is not on this machine";
  try {
    (void)load_robot_description(urdf);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(urdf.string()), std::string::npos) << message;
    EXPECT_NE(message.find("'palm_lower'"), std::string::npos) << message;
    EXPECT_NE(message.find("palm_lower.stl"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace griplab::engine
