#define BOOST_TEST_MODULE urdf
#include <boost/test/unit_test.hpp>

// io/urdf.hpp on small inline documents: rpy convention, axis default and normalisation, joint
// types and limits, fixed-joint merging, mimic, the real files' oddities, every structural error,
// and the same robot written as URDF and as MJCF giving the same kinematics at random q.
#include <cmath>
#include <string>

#include "lego/core/rng.hpp"
#include "lego/io/mjcf.hpp"
#include "lego/io/urdf.hpp"
#include "lego/kinematics/fk.hpp"

namespace {

using lego::io::parse_urdf;
using lego::io::Robot;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;
const double tol = 1e-12;

std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& inner = "") {
  return "<joint name='" + name + "' type='" + type + "'><parent link='" + parent + "'/><child link='" + child + "'/>" +
         inner + "</joint>";
}

lego::ParseError error_of(const std::string& text) {
  try {
    parse_urdf(text, "bad.urdf");
  } catch (const lego::ParseError& e) {
    return e;
  }
  BOOST_FAIL("expected a ParseError");
  throw;
}

}  // namespace

BOOST_AUTO_TEST_CASE(rpy_is_fixed_axis_roll_pitch_yaw) {
  const double r = 0.3, p = -0.4, y = 1.2;
  const Robot robot = parse_urdf("<robot name='t'><link name='a'/><link name='b'/>" +
                                 joint("j", "revolute", "a", "b",
                                       "<origin xyz='1 2 3' rpy='0.3 -0.4 1.2'/><axis xyz='0 0 1'/>"
                                       "<limit lower='-1' upper='1' effort='1' velocity='1'/>") +
                                 "</robot>");
  const Matrix3d R = (AngleAxisd(y, Vector3d::UnitZ()) * AngleAxisd(p, Vector3d::UnitY()) * AngleAxisd(r, Vector3d::UnitX()))
                         .toRotationMatrix();
  BOOST_TEST(robot.name == "t");
  BOOST_TEST_REQUIRE(robot.model.num_joints() == 1);
  BOOST_TEST((robot.model.joint(0).axis - R.col(2)).norm() < tol);
  BOOST_TEST((robot.model.joint(0).anchor - Vector3d(1, 2, 3)).norm() < tol);
  BOOST_TEST((robot.bodies[1].pose.R - R).norm() < tol);
  BOOST_TEST(robot.model.joint(0).limited);
  BOOST_TEST(robot.model.joint(0).lower == -1.0);
}

BOOST_AUTO_TEST_CASE(axis_default_types_limits_and_fixed_merging) {
  const std::string lim = "<limit lower='-0.5' upper='0.25' effort='1' velocity='1'/>";
  const Robot r = parse_urdf("<robot name='t'><link name='base'/><link name='l1'/><link name='l2'/><link name='l3'/>"
                             "<link name='l4'/><link name='tool'/>" +
                             joint("c", "continuous", "base", "l1") +
                             joint("f", "fixed", "l1", "l2", "<origin xyz='0 0 1'/><axis xyz='0 0 0'/>") +
                             joint("p", "prismatic", "l2", "l3", "<axis xyz='0 0 2'/>" + lim) +
                             joint("z", "revolute", "l3", "l4", "<limit lower='0' upper='0' effort='0' velocity='0'/>") +
                             joint("t", "fixed", "l4", "tool", "<origin xyz='0.1 0 0'/>") + "</robot>");
  const auto& m = r.model;
  BOOST_TEST_REQUIRE(m.num_joints() == 3);  // fixed joints merged
  BOOST_TEST(m.num_frames() == 6);          // one frame per link
  BOOST_TEST((m.joint(0).axis - Vector3d::UnitX()).norm() < tol);  // default axis
  BOOST_TEST(!m.joint(0).limited);                                 // continuous
  BOOST_TEST((m.joint(1).type == lego::kinematics::JointType::prismatic));
  BOOST_TEST((m.joint(1).axis - Vector3d::UnitZ()).norm() < tol);  // normalised
  BOOST_TEST((m.joint(1).anchor - Vector3d(0, 0, 1)).norm() < tol);
  BOOST_TEST(m.joint(1).parent == 0);
  BOOST_TEST(m.joint(1).upper == 0.25);
  BOOST_TEST(!m.joint(2).limited);  // lower = upper = 0: no limits (as MuJoCo's importer)
  const int tool = m.find_frame("tool");
  BOOST_TEST(m.frame(tool).joint == 2);  // carried through the fixed joint
  BOOST_TEST((m.frame(tool).pose.p - Vector3d(0.1, 0, 1)).norm() < tol);
  BOOST_TEST(r.bodies[r.find_body("l2")].carrier == 0);
  BOOST_TEST(!r.floating_base);
}

BOOST_AUTO_TEST_CASE(mimic_and_real_file_oddities) {
  const std::string lim = "<limit lower='-1' upper='1' effort='1' velocity='1'/>";
  const Robot r = parse_urdf(
      "<?xml version='1.0'?><robot name='odd' xmlns:xacro='http://ros.org/wiki/xacro'>"
      "<xacro:include filename='$(find x)/y.xacro'/><xacro:macro name='m'><joint name='fake'/></xacro:macro>"
      "<schedule_topic_creator_file>whatever</schedule_topic_creator_file>"
      "<link name='a'/><link name='b'/><link name='c'/>" +
      joint("r2/left_arm/joint0", "revolute", "a", "b", lim) +
      joint("g", "revolute", "b", "c", lim + "<mimic joint='r2/left_arm/joint0' multiplier='-2' offset='0.5'/>") +
      "<transmission name='t'><joint name='not_a_joint'><hardwareInterface>x</hardwareInterface></joint></transmission>"
      "<gazebo reference='a'/></robot>",
      "odd.URDF");
  BOOST_TEST(r.model.num_joints() == 2);
  BOOST_TEST(r.model.find_joint("r2/left_arm/joint0") == 0);
  BOOST_TEST_REQUIRE(r.mimics.size() == 1u);
  BOOST_TEST(r.mimics[0].joint == 1);
  BOOST_TEST(r.mimics[0].leader == 0);
  BOOST_TEST(r.mimics[0].multiplier == -2.0);
  BOOST_TEST(r.mimics[0].offset == 0.5);
  BOOST_TEST(r.sources[1].line == 1u);
}

// What MuJoCo 2.2.2 and urdfdom load and ignore, lego loads and ignores, saying so in Robot::warnings:
// a <mimic> on a fixed joint, and a <mimic> whose leader is not a moving joint.
BOOST_AUTO_TEST_CASE(meaningless_mimics_are_ignored_with_a_warning) {
  const std::string lim = "<limit lower='-1' upper='1' effort='1' velocity='1'/>";
  const Robot r = parse_urdf("<robot name='r'><link name='a'/><link name='b'/><link name='c'/><link name='d'/>" +
                                 joint("f", "fixed", "a", "b", "<mimic joint='g'/>") +
                                 joint("h", "revolute", "b", "c", lim + "<mimic joint='ghost' multiplier='2'/>") +
                                 joint("g", "fixed", "c", "d") + "</robot>",
                             "vendor.urdf");
  BOOST_TEST(r.model.num_joints() == 1);
  BOOST_TEST(r.mimics.empty());
  BOOST_TEST_REQUIRE(r.warnings.size() == 2u);
  BOOST_TEST(r.warnings[0] == "vendor.urdf:1: <mimic> of joint 'f' ignored: a fixed or floating joint cannot follow another");
  BOOST_TEST(r.warnings[1].find("<mimic> of joint 'h' ignored: its leader 'ghost' is not a moving joint") != std::string::npos);
  BOOST_TEST(parse_urdf("<robot><link name='a'/></robot>").warnings.empty());
}

// floating and planar joints as MuJoCo 2.2.2 imports them: a free joint; two slides along the x and
// y of the minimal rotation z → axis and a hinge about the axis (values read off MuJoCo's xaxis for
// the same file; test_mujoco_models compares it live).
BOOST_AUTO_TEST_CASE(floating_and_planar_joints) {
  const std::string lim = "<limit lower='-1' upper='1' effort='1' velocity='1'/>";
  const Robot r = parse_urdf("<robot name='r'><link name='w'/><link name='a'/><link name='b'/><link name='c'/>" +
                             joint("free", "floating", "w", "a", "<origin xyz='0 0 1'/>") +
                             joint("p", "planar", "a", "b", "<origin xyz='1 0 0'/><axis xyz='0 1 0'/>") +
                             joint("k", "revolute", "b", "c", lim) + "</robot>");
  BOOST_TEST(r.floating_base);
  BOOST_TEST(r.free_joint == "free");
  BOOST_TEST(r.bodies[r.base_body].name == "a");
  BOOST_TEST_REQUIRE(r.model.num_joints() == 4);
  const char* names[] = {"p_TX", "p_TY", "p_RZ", "k"};
  const Vector3d axes[] = {Vector3d(1, 0, 0), Vector3d(0, 0, -1), Vector3d(0, 1, 0), Vector3d(1, 0, 0)};
  for (int j = 0; j < 4; ++j) {
    BOOST_TEST(r.model.joint(j).name == names[j]);
    BOOST_TEST((r.model.joint(j).axis - axes[j]).norm() < 1e-12, names[j]);
    BOOST_TEST((r.model.joint(j).anchor - Vector3d(1, 0, 1)).norm() < 1e-12, names[j]);
  }
  BOOST_TEST((r.model.joint(0).type == lego::kinematics::JointType::prismatic));
  BOOST_TEST((r.model.joint(2).type == lego::kinematics::JointType::revolute));
  BOOST_TEST(!r.model.joint(2).limited);
  // An axis along −z: the half turn about x (MuJoCo's choice for the antiparallel case).
  const Robot down = parse_urdf("<robot><link name='a'/><link name='b'/>" + joint("p", "planar", "a", "b", "<axis xyz='0 0 -1'/>") +
                                "</robot>");
  BOOST_TEST((down.model.joint(1).axis - Vector3d(0, -1, 0)).norm() < 1e-12);
  BOOST_TEST((down.model.joint(2).axis - Vector3d(0, 0, -1)).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(structural_errors) {
  const std::string lim = "<limit lower='-1' upper='1' effort='1' velocity='1'/>";
  struct Case {
    std::string text, says;
  };
  const Case cases[] = {
      {"<robot><link name='a'/>" + joint("j", "revolute", "a", "b", lim) + "</robot>", "child link 'b' is not defined"},
      {"<robot><link name='b'/>" + joint("j", "revolute", "a", "b", lim) + "</robot>", "parent link 'a' is not defined"},
      {"<robot><link name='a'/><link name='b'/><link name='c'/>" + joint("j", "fixed", "a", "b") + "</robot>",
       "found 2: 'a', 'c'"},
      {"<robot><link name='a'/><link name='b'/><link name='r'/>" + joint("j", "fixed", "r", "a") +
           joint("k", "fixed", "a", "b") + joint("l", "fixed", "b", "a") + "</robot>",
       "child of both"},
      {"<robot><link name='a'/><link name='b'/>" + joint("j", "fixed", "a", "b") + joint("k", "fixed", "b", "a") + "</robot>",
       "cycle"},
      {"<robot><link name='a'/><link name='b'/>" + joint("j", "hinge", "a", "b") + "</robot>", "unknown joint type 'hinge'"},
      {"<robot><link name='a'/><link name='b'/>" + joint("j", "spherical", "a", "b") + "</robot>", "unknown joint type 'spherical'"},
      {"<robot><link name='a'/><link name='a'/></robot>", "duplicate link"},
      {"<robot><link name='a'/><link name='b'/>" + joint("j", "revolute", "a", "b") + "</robot>", "<limit>"},
      {"<robot><link name='a'/><link name='b'/>" + joint("j", "revolute", "a", "b", "<limit lower='x' upper='1'/>") + "</robot>",
       "expected a number"},
      {"<robot><link name='a'/><link name='b'/>" + joint("j", "continuous", "a", "b", "<axis xyz='0 0 0'/>") + "</robot>",
       "non-zero"},
      {"<robot><link/></robot>", "'name'"},
      {"<mujoco/>", "<robot>"},
  };
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT(c.text) {
      const lego::ParseError e = error_of(c.text);
      BOOST_TEST(e.file() == "bad.urdf");
      BOOST_TEST(e.line() > 0u);
      BOOST_TEST(e.message().find(c.says) != std::string::npos, e.message());
    }
  }
}

BOOST_AUTO_TEST_CASE(same_robot_as_urdf_and_mjcf) {
  const std::string lim = "<limit lower='-2' upper='2' effort='1' velocity='1'/>";
  const Robot u = parse_urdf(
      "<robot name='arm'><link name='base'/><link name='l1'/><link name='l2'/><link name='l3'/>" +
      joint("j1", "revolute", "base", "l1", "<origin xyz='0 0 0.3' rpy='0 0 0.5'/><axis xyz='0 0 1'/>" + lim) +
      joint("j2", "revolute", "l1", "l2", "<origin xyz='0.1 0 0.2' rpy='0.2 0.3 0'/><axis xyz='0 1 0'/>" + lim) +
      joint("j3", "prismatic", "l2", "l3", "<origin xyz='0 0.4 0' rpy='0 0 0'/><axis xyz='1 1 0'/>" + lim) + "</robot>");
  // MJCF: a body frame is the URDF joint frame; euler with eulerseq XYZ (extrinsic x, y, z) is rpy.
  const Robot x = lego::io::parse_mjcf(R"(<mujoco><compiler angle='radian' eulerseq='XYZ'/><worldbody>
      <body name='l1' pos='0 0 0.3' euler='0 0 0.5'><joint name='j1' axis='0 0 1' range='-2 2'/>
        <body name='l2' pos='0.1 0 0.2' euler='0.2 0.3 0'><joint name='j2' axis='0 1 0' range='-2 2'/>
          <body name='l3' pos='0 0.4 0'><joint name='j3' type='slide' axis='1 1 0' range='-2 2'/></body>
        </body></body></worldbody></mujoco>)",
                                       "arm.xml");
  BOOST_TEST_REQUIRE(u.model.num_joints() == x.model.num_joints());
  lego::kinematics::Data du(u.model), dx(x.model);
  lego::Rng rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(3);
    for (int j = 0; j < 3; ++j) q[j] = rng.uniform(-2, 2);
    lego::kinematics::fk(u.model, du, q);
    lego::kinematics::fk(x.model, dx, q);
    BOOST_TEST((du.axis - dx.axis).norm() < tol);
    BOOST_TEST((du.anchor - dx.anchor).norm() < tol);
    const int fu = u.model.find_frame("l3"), fx = x.model.find_frame("l3");
    BOOST_TEST((du.frame_pose[fu].p - dx.frame_pose[fx].p).norm() < tol);
    BOOST_TEST((du.frame_pose[fu].R - dx.frame_pose[fx].R).norm() < tol);
  }
}

// Mass properties (Model::inertias): <inertial> origin and rpy, lumping across fixed joints,
// massless links, and the errors of bad values.
namespace inertial_cases {

using lego::kinematics::Inertia;

std::string inertial(const std::string& origin, const std::string& mass, const std::string& inertia) {
  return "<inertial>" + origin + "<mass value='" + mass + "'/><inertia " + inertia + "/></inertial>";
}

BOOST_AUTO_TEST_CASE(inertial_origin_rpy_turns_the_tensor) {
  // Link frame: the joint origin (0 0 1, yaw 90°); inertial origin (0.1 0 0, roll 90°); a full tensor.
  const std::string I = "ixx='1' ixy='0.1' ixz='0.2' iyy='2' iyz='0.3' izz='3'";
  const Robot r = parse_urdf("<robot><link name='base'/><link name='l'>" +
                             inertial("<origin xyz='0.1 0 0' rpy='1.5707963267948966 0 0'/>", "2", I) + "</link>" +
                             joint("j", "continuous", "base", "l", "<origin xyz='0 0 1' rpy='0 0 1.5707963267948966'/>") +
                             "</robot>");
  const Inertia got = r.model.inertia(0);
  BOOST_TEST(got.mass == 2.0);
  BOOST_TEST((got.com - Vector3d(0, 0.1, 1)).norm() < tol);
  Matrix3d local;
  local << 1, 0.1, 0.2, 0.1, 2, 0.3, 0.2, 0.3, 3;
  const Matrix3d R = (AngleAxisd(M_PI / 2, Vector3d::UnitZ()) * AngleAxisd(M_PI / 2, Vector3d::UnitX())).toRotationMatrix();
  BOOST_TEST((got.rotational - R * local * R.transpose()).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(fixed_links_are_lumped_and_links_without_inertial_are_massless) {
  // 1 kg at the joint, 3 kg one metre along x through a fixed joint: 4 kg at x = 0.75, I_yy = I_zz = 0.75.
  const std::string point = "ixx='0' ixy='0' ixz='0' iyy='0' iyz='0' izz='0'";
  const Robot r = parse_urdf("<robot><link name='base'>" + inertial("", "9", point) + "</link><link name='arm'>" +
                             inertial("", "1", point) + "</link><link name='tool'>" + inertial("", "3", point) +
                             "</link><link name='sensor'/>" + joint("j", "continuous", "base", "arm") +
                             joint("f", "fixed", "arm", "tool", "<origin xyz='1 0 0'/>") +
                             joint("g", "fixed", "tool", "sensor") + "</robot>");
  BOOST_TEST_REQUIRE(r.model.num_joints() == 1);
  const Inertia I = r.model.inertia(0);
  BOOST_TEST(I.mass == 4.0);  // the base's 9 kg is fixed to the world, the sensor weighs nothing
  BOOST_TEST((I.com - Vector3d(0.75, 0, 0)).norm() < tol);
  BOOST_TEST((I.rotational - Vector3d(0, 0.75, 0.75).asDiagonal().toDenseMatrix()).norm() < tol);
  // Without any <inertial> the model is massless (and rnea gives zero torques).
  const Robot bare = parse_urdf("<robot><link name='a'/><link name='b'/>" + joint("j", "continuous", "a", "b") + "</robot>");
  BOOST_TEST(bare.model.inertia(0).mass == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_inertials_name_the_line) {
  const std::string I = "ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'";
  const auto where = [](const std::string& in, const std::string& what) {
    const auto e = error_of("<robot><link name='a'>\n" + in + "</link></robot>");
    BOOST_TEST(e.line() == 2u, in);
    BOOST_TEST(e.message().find(what) != std::string::npos, e.message());
  };
  where(inertial("", "-1", I), "expected a mass >= 0");
  where(inertial("", "nan", I), "'value' of <mass>");
  where(inertial("", "1", "ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='inf'"), "'izz' of <inertia>");
  where(inertial("", "1", "ixx='1' ixy='0' ixz='0' iyy='1' izz='1'"), "expected a 'iyz' attribute");
  where(inertial("", "1", "ixx='1 2' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'"), "'ixx' of <inertia>");
  where(inertial("<origin xyz='0 0'/>", "1", I), "expected 3 numbers");
  where("<inertial><inertia " + I + "/></inertial>", "expected a <mass value=...> element");
  where("<inertial><mass value='1'/></inertial>", "expected an <inertia");
}

}  // namespace inertial_cases

// JointSource::effort: the <limit effort> of each moving joint, as written (N·m or N).
BOOST_AUTO_TEST_CASE(limit_effort) {
  const Robot r = parse_urdf("<robot name='e'><link name='a'/><link name='b'/><link name='c'/><link name='d'/><link name='e'/>"
                             "<link name='f'/>" +
                             joint("r", "revolute", "a", "b", "<limit lower='-1' upper='1' effort='87.5' velocity='2'/>") +
                             joint("p", "prismatic", "b", "c", "<limit lower='0' upper='0.3' effort='1200' velocity='1'/>") +
                             joint("c", "continuous", "c", "d", "<limit effort='12'/>") +
                             joint("n", "revolute", "d", "e", "<limit lower='-1' upper='1'/>") +
                             joint("w", "planar", "e", "f", "<limit effort='5'/>") + "</robot>");
  const auto effort = [&](const char* name) { return r.sources[std::size_t(r.model.find_joint(name))].effort; };
  BOOST_TEST(effort("r") == 87.5);
  BOOST_TEST(effort("p") == 1200.0);
  BOOST_TEST(effort("c") == 12.0);  // a continuous joint has no range, but its effort counts
  BOOST_TEST(effort("n") == 0.0);   // none stated
  BOOST_TEST(effort("w_TX") == 0.0);  // a planar joint's one effort cannot be split into forces and a torque
  BOOST_TEST(effort("w_RZ") == 0.0);
  BOOST_TEST(r.declared_joints()[0].effort == 87.5);
  const auto e = error_of("<robot name='x'><link name='a'/><link name='b'/>\n" +
                          joint("r", "revolute", "a", "b", "<limit lower='-1' upper='1' effort='-3' velocity='1'/>") + "</robot>");
  BOOST_TEST(e.file() == "bad.urdf");
  BOOST_TEST(e.line() == 2u);
  BOOST_TEST(e.message().find("<limit effort>: expected an effort >= 0") != std::string::npos, e.message());
  const auto n = error_of("<robot name='x'><link name='a'/><link name='b'/>" +
                          joint("r", "revolute", "a", "b", "<limit lower='-1' upper='1' effort='lots' velocity='1'/>") + "</robot>");
  BOOST_TEST(n.message().find("'effort' of <limit>") != std::string::npos, n.message());
}
