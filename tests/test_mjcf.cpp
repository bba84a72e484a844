#define BOOST_TEST_MODULE mjcf
#include <boost/test/unit_test.hpp>

// io/mjcf.hpp on small inline documents, in the style of Pinocchio's MJCF tests: orientation
// conversions against textbook rotations, compiler angle / eulerseq / autolimits (and several
// <compiler> merging), default classes, childclass, ref, frames, includes, free and ball joints.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "lego/io/mjcf.hpp"
#include "lego/kinematics/fk.hpp"

namespace {

using lego::io::parse_mjcf;
using lego::io::Robot;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;
const double pi = lego::ScalarTraits<double>::pi();
const double tol = 1e-12;

// A one-body robot whose body carries `orientation`, under `compiler`.
Robot one_body(const std::string& orientation, const std::string& compiler = "") {
  return parse_mjcf("<mujoco>" + compiler + "<worldbody><body name='b' " + orientation +
                        "><joint name='j' axis='1 0 0'/></body></worldbody></mujoco>",
                    "inline.xml");
}
Matrix3d body_rotation(const Robot& r) { return r.bodies[0].pose.R; }

lego::ParseError error_of(const std::string& text) {
  try {
    parse_mjcf(text, "bad.xml");
  } catch (const lego::ParseError& e) {
    return e;
  }
  BOOST_FAIL("expected a ParseError");
  throw;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string dir = std::string(LEGO_BINARY_DIR) + "/test_mjcf_files";
  std::filesystem::create_directories(dir + "/sub");
  std::ofstream(dir + "/" + name) << text;
  return dir + "/" + name;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_orientation_form_gives_the_same_rotation) {
  // Rz(90°): x → y, y → -x.
  const Matrix3d Rz = AngleAxisd(pi / 2, Vector3d::UnitZ()).toRotationMatrix();
  const double h = std::sqrt(0.5);
  const std::string forms[] = {"quat='" + std::to_string(h) + " 0 0 " + std::to_string(h) + "'",
                               "axisangle='0 0 1 90'", "euler='0 0 90'", "xyaxes='0 1 0 -1 0 0'",
                               "quat='2 0 0 2'" /* normalised */, "axisangle='0 0 5 90'"};
  for (const std::string& f : forms) BOOST_TEST((body_rotation(one_body(f)) - Rz).norm() < 1e-6, f);
  // axisangle in radians under angle="radian".
  BOOST_TEST((body_rotation(one_body("axisangle='0 0 1 1.5707963267948966'", "<compiler angle='radian'/>")) - Rz).norm() < tol);
  // zaxis: the shortest rotation taking z to the given direction: z → x is +90° about y.
  const Matrix3d Ry = AngleAxisd(pi / 2, Vector3d::UnitY()).toRotationMatrix();
  BOOST_TEST((body_rotation(one_body("zaxis='1 0 0'")) - Ry).norm() < tol);
  BOOST_TEST((body_rotation(one_body("zaxis='0 0 1'")) - Matrix3d::Identity()).norm() < tol);
  BOOST_TEST((body_rotation(one_body("zaxis='0 0 -1'")) * Vector3d::UnitZ() + Vector3d::UnitZ()).norm() < tol);
  // xyaxes orthogonalises y against x.
  BOOST_TEST((body_rotation(one_body("xyaxes='1 0 0 1 1 0'")) - Matrix3d::Identity()).norm() < tol);
  // Two orientations on one element are an error, as in MuJoCo.
  BOOST_CHECK_THROW(one_body("quat='1 0 0 0' euler='0 0 0'"), lego::ParseError);
}

BOOST_AUTO_TEST_CASE(eulerseq_lower_is_intrinsic_upper_is_extrinsic) {
  const double a = 0.3, b = -0.7, c = 1.1;
  const std::string euler = "euler='0.3 -0.7 1.1'";
  const Matrix3d X = AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix();
  const Matrix3d Y = AngleAxisd(b, Vector3d::UnitY()).toRotationMatrix();
  const Matrix3d Z = AngleAxisd(c, Vector3d::UnitZ()).toRotationMatrix();
  const auto R = [&](const std::string& seq) {
    return body_rotation(one_body(euler, "<compiler angle='radian' eulerseq='" + seq + "'/>"));
  };
  BOOST_TEST((R("xyz") - X * Y * Z).norm() < tol);  // moving axes: post-multiply
  BOOST_TEST((R("XYZ") - Z * Y * X).norm() < tol);  // fixed axes: pre-multiply
  BOOST_TEST((R("zyx") - AngleAxisd(a, Vector3d::UnitZ()) * AngleAxisd(b, Vector3d::UnitY()) *
                             AngleAxisd(c, Vector3d::UnitX()).toRotationMatrix()).norm() < tol);
  // Mixed case: x intrinsic, Y extrinsic, z intrinsic.
  BOOST_TEST((R("xYz") - Y * X * Z).norm() < tol);
  BOOST_CHECK_THROW(R("xyw"), lego::ParseError);
  // The default sequence is xyz and the default unit degree.
  BOOST_TEST((body_rotation(one_body("euler='30 0 0'")) - AngleAxisd(pi / 6, Vector3d::UnitX()).toRotationMatrix()).norm() < tol);
}

BOOST_AUTO_TEST_CASE(several_compilers_merge) {
  const Robot r = one_body("euler='0.3 0 0.2'",
                           "<compiler angle='radian'/><compiler eulerseq='ZYX'/><compiler meshdir='x'/>");
  // ZYX, fixed axes: Z by 0.3 first, then X by 0.2 about the world x: R = Rx(0.2) Rz(0.3).
  const Matrix3d expected = AngleAxisd(0.2, Vector3d::UnitX()) * AngleAxisd(0.3, Vector3d::UnitZ()).toRotationMatrix();
  BOOST_TEST((body_rotation(r) - expected).norm() < tol);
}

BOOST_AUTO_TEST_CASE(joint_pos_axis_range_limited_ref) {
  const Robot r = parse_mjcf(R"(<mujoco><worldbody>
      <body name='a' pos='1 0 0' euler='0 0 90'>
        <joint name='h' pos='0 0.5 0' axis='0 0 2' range='-90 45' ref='30'/>
        <body name='s' pos='0 1 0'><joint name='s' type='slide' axis='1 0 0' range='-0.1 0.2'/></body>
        <body name='u' pos='0 0 1'><joint name='u' limited='false' range='-1 1'/></body>
        <body name='z' pos='0 0 1'><joint name='z' range='0 0'/></body>
      </body></worldbody></mujoco>)",
                             "inline.xml");
  BOOST_TEST_REQUIRE(r.model.num_joints() == 4);
  const auto& h = r.model.joint(0);
  BOOST_TEST((h.axis - Vector3d::UnitZ()).norm() < tol);
  BOOST_TEST((h.anchor - Vector3d(0.5, 0, 0)).norm() < 1e-12);  // body rotated 90° about z
  BOOST_TEST(h.limited);
  BOOST_TEST(std::abs(h.lower + pi / 2) < tol);
  BOOST_TEST(std::abs(h.upper - pi / 4) < tol);
  BOOST_TEST(std::abs(h.reference - pi / 6) < tol);
  const auto& s = r.model.joint(1);
  BOOST_TEST((s.type == lego::kinematics::JointType::prismatic));
  BOOST_TEST((s.axis - Vector3d::UnitY()).norm() < tol);
  BOOST_TEST(s.lower == -0.1);  // slide ranges are lengths, never converted
  BOOST_TEST(s.upper == 0.2);
  BOOST_TEST(!r.model.joint(2).limited);
  BOOST_TEST(!r.model.joint(3).limited);  // autolimits: range "0 0" is MuJoCo's "no range"
  // At q = ref the world is as written; moving h by +60° from ref turns the child about z.
  lego::kinematics::Data d(r.model);
  Eigen::VectorXd q = r.model.reference_configuration();
  q[0] += pi / 3;
  lego::kinematics::fk(r.model, d, q);
  const Vector3d expected = Vector3d(0.5, 0, 0) + AngleAxisd(pi / 3, Vector3d::UnitZ()) * (Vector3d(0, 0, 0) - Vector3d(0.5, 0, 0));
  BOOST_TEST((d.anchor.col(1) - expected).norm() < 1e-12);
  // autolimits="false": a range alone leaves the joint free.
  const Robot off = parse_mjcf("<mujoco><compiler autolimits='false'/><worldbody><body><joint range='-1 1'/>"
                               "</body></worldbody></mujoco>", "inline.xml");
  BOOST_TEST(!off.model.joint(0).limited);
}

BOOST_AUTO_TEST_CASE(default_classes_childclass_and_class) {
  const Robot r = parse_mjcf(R"(<mujoco><compiler angle='radian'/>
      <default>
        <joint axis='0 1 0' range='-1 1'/>
        <default class='arm'>
          <joint range='-2 2'/>
          <default class='wrist'><joint axis='1 0 0' type='slide'/></default>
        </default>
      </default>
      <worldbody>
        <body name='base'><joint name='root'/>
          <body name='arm' childclass='arm'>
            <joint name='a1'/>
            <joint name='a2' range='-3 3'/>
            <joint name='w' class='wrist'/>
            <body name='hand'><joint name='h'/></body>
            <body name='other' childclass='wrist'><joint name='o' class='main'/></body>
          </body>
        </body>
      </worldbody></mujoco>)",
                             "inline.xml");
  const auto& m = r.model;
  const auto J = [&](const char* n) { return m.joint(m.find_joint(n)); };
  BOOST_TEST((J("root").axis - Vector3d::UnitY()).norm() < tol);  // main class
  BOOST_TEST(J("root").upper == 1.0);
  BOOST_TEST(J("a1").upper == 2.0);                                 // childclass
  BOOST_TEST((J("a1").axis - Vector3d::UnitY()).norm() < tol);      // inherited from main
  BOOST_TEST(J("a2").upper == 3.0);                                 // own attribute wins
  BOOST_TEST((J("w").type == lego::kinematics::JointType::prismatic));  // explicit class
  BOOST_TEST((J("w").axis - Vector3d::UnitX()).norm() < tol);
  BOOST_TEST(J("w").upper == 2.0);                                  // wrist inherits arm's range
  BOOST_TEST(J("h").upper == 2.0);                                  // childclass reaches grandchildren
  BOOST_TEST((J("h").type == lego::kinematics::JointType::revolute));
  BOOST_TEST((J("o").type == lego::kinematics::JointType::revolute));  // class='main' overrides childclass
  BOOST_CHECK_THROW(parse_mjcf("<mujoco><worldbody><body><joint class='nope'/></body></worldbody></mujoco>", "x.xml"),
                    lego::ParseError);
  // A nested class inherits what its parent writes after it too (MuJoCo reads a class's own elements
  // before its nested classes).
  const Robot late = parse_mjcf("<mujoco><compiler angle='radian'/><default><default class='c'/><joint range='-1 0.5'/>"
                                "</default><worldbody><body><joint name='j' class='c'/></body></worldbody></mujoco>",
                                "late.xml");
  BOOST_TEST(late.model.joint(0).limited);
  BOOST_TEST(late.model.joint(0).upper == 0.5);
}

BOOST_AUTO_TEST_CASE(frames_compose_into_their_children) {
  const Robot r = parse_mjcf(R"(<mujoco><compiler angle='radian'/><worldbody>
      <body name='a'>
        <frame pos='1 0 0' axisangle='0 0 1 1.5707963267948966'>
          <frame pos='0 1 0'><body name='b' pos='1 0 0'><joint name='j' axis='1 0 0'/></body></frame>
        </frame>
      </body></worldbody></mujoco>)",
                             "inline.xml");
  // World position of b: (1,0,0) + Rz90 ((0,1,0) + (1,0,0)) = (0, 1, 0).
  const auto& b = r.bodies[r.find_body("b")];
  BOOST_TEST((b.pose.p - Vector3d(0, 1, 0)).norm() < 1e-12);
  BOOST_TEST((r.model.joint(0).axis - Vector3d::UnitY()).norm() < 1e-12);
  BOOST_TEST(b.parent == r.find_body("a"));
}

BOOST_AUTO_TEST_CASE(joints_of_a_body_come_before_its_children) {
  const Robot r = parse_mjcf("<mujoco><worldbody><body name='a'><body name='c'><joint name='cj'/></body>"
                             "<joint name='aj'/><joint name='aj2' axis='1 0 0'/></body></worldbody></mujoco>",
                             "inline.xml");
  BOOST_TEST(r.model.joint(0).name == "aj");
  BOOST_TEST(r.model.joint(1).name == "aj2");
  BOOST_TEST(r.model.joint(1).parent == 0);  // a body's second joint moves with its first
  BOOST_TEST(r.model.joint(2).name == "cj");
  BOOST_TEST(r.model.joint(2).parent == 1);
  BOOST_TEST(r.bodies[1].carrier == 2);
  BOOST_TEST(r.model.frame(r.model.find_frame("a")).joint == 1);
}

BOOST_AUTO_TEST_CASE(free_and_ball_joints) {
  const Robot r = parse_mjcf(R"(<mujoco><worldbody>
      <body name='pelvis' pos='0 0 1'><freejoint name='root'/>
        <body name='rod' pos='0 0 -0.5'><joint name='ball' type='ball' axis='0 1 0' pos='0 0 0.1'/></body>
      </body></worldbody></mujoco>)",
                             "inline.xml");
  BOOST_TEST(r.floating_base);
  BOOST_TEST(r.free_joint == "root");
  BOOST_TEST(r.bodies[r.base_body].name == "pelvis");
  BOOST_TEST_REQUIRE(r.model.num_joints() == 3);
  BOOST_TEST(r.model.joint(0).name == "ball");
  BOOST_TEST(r.model.joint(1).name == "ball_1");
  BOOST_TEST(r.model.joint(2).name == "ball_2");
  Matrix3d axes;
  for (int k = 0; k < 3; ++k) {
    axes.col(k) = r.model.joint(k).axis;
    BOOST_TEST((r.model.joint(k).anchor - Vector3d(0, 0, 0.6)).norm() < tol);
    BOOST_TEST(!r.model.joint(k).limited);
    BOOST_TEST(r.sources[k].ball_component == k);
  }
  BOOST_TEST((axes.col(0) - Vector3d::UnitY()).norm() < tol);
  BOOST_TEST((axes.transpose() * axes - Matrix3d::Identity()).norm() < tol);
  BOOST_TEST(axes.determinant() > 0);
  // A free joint below the top level is an error, as in MuJoCo.
  BOOST_CHECK_THROW(parse_mjcf("<mujoco><worldbody><body><body><freejoint/></body></body></worldbody></mujoco>", "x.xml"),
                    lego::ParseError);
}

BOOST_AUTO_TEST_CASE(includes_resolve_against_the_main_file) {
  write("sub/body.xml", "<mujoco><joint name='inc' axis='0 1 0'/><body name='leaf' pos='0 0 1'/></mujoco>");
  write("sub/defaults.xml", "<mujoco><compiler angle='radian'/><default><joint range='-1 1'/></default></mujoco>");
  const std::string main = write("main.xml",
                                 "<mujoco><include file='sub/defaults.xml'/><worldbody><body name='b'>"
                                 "<include file='sub/body.xml'/></body></worldbody></mujoco>");
  const Robot r = lego::io::load_mjcf(main);
  BOOST_TEST_REQUIRE(r.model.num_joints() == 1);
  BOOST_TEST(r.model.joint(0).name == "inc");
  BOOST_TEST(r.model.joint(0).upper == 1.0);  // radian from the included compiler
  BOOST_TEST(r.find_body("leaf") == 1);
  BOOST_TEST(r.sources[0].file.find("body.xml") != std::string::npos);
  // The same file spliced at two sites is fine; a file including itself is a cycle.
  const std::string twice = write("twice.xml", "<mujoco><worldbody><body name='x'><include file='sub/body.xml'/></body>"
                                               "<body name='y'><include file='sub/body.xml'/></body></worldbody></mujoco>");
  BOOST_TEST(lego::io::load_mjcf(twice).model.num_joints() == 2);
  write("sub/cycle.xml", "<mujoco><include file='cycle2.xml'/></mujoco>");
  write("cycle2.xml", "<mujoco><include file='sub/cycle.xml'/></mujoco>");
  const std::string cyc = write("cycle_main.xml", "<mujoco><include file='sub/cycle.xml'/><worldbody/></mujoco>");
  try {
    lego::io::load_mjcf(cyc);
    BOOST_FAIL("expected an include cycle error");
  } catch (const lego::ParseError& e) {
    BOOST_TEST(e.message().find("include cycle") != std::string::npos);
    BOOST_TEST(e.line() == 1u);
  }
  const std::string missing = write("missing.xml", "<mujoco>\n<include file='nowhere.xml'/></mujoco>");
  try {
    lego::io::load_mjcf(missing);
    BOOST_FAIL("expected a missing include error");
  } catch (const lego::ParseError& e) {
    BOOST_TEST(e.file() == missing);
    BOOST_TEST(e.line() == 2u);
  }
}

BOOST_AUTO_TEST_CASE(errors_name_the_line) {
  const auto e1 = error_of("<mujoco><worldbody>\n<body>\n<joint type='screw'/></body></worldbody></mujoco>");
  BOOST_TEST(e1.line() == 3u);
  BOOST_TEST(e1.message().find("unknown joint type 'screw'") != std::string::npos);
  const auto e2 = error_of("<mujoco><worldbody><body pos='0 0'/></worldbody></mujoco>");
  BOOST_TEST(e2.message().find("expected 3 numbers") != std::string::npos);
  const auto e3 = error_of("<mujoco><worldbody><body><joint axis='0 0 0'/></body></worldbody></mujoco>");
  BOOST_TEST(e3.message().find("non-zero") != std::string::npos);
  const auto e4 = error_of("<robot/>");
  BOOST_TEST(e4.message().find("<mujoco>") != std::string::npos);
  const auto e5 = error_of("<mujoco><worldbody><body><joint range='1 -1' limited='true'/></body></worldbody></mujoco>");
  BOOST_TEST(e5.message().find("lower <= upper") != std::string::npos);
}

// Mass properties (Model::inertias): <inertial> in every form, lumping, MuJoCo's inertiafromgeom
// rules for primitive geoms against hand-computed values, and the errors of bad values.
namespace inertial_cases {

using lego::kinematics::Inertia;

// The inertia the Model's joint `name` carries.
Inertia of(const Robot& r, const std::string& name) {
  const int j = r.model.find_joint(name);
  BOOST_TEST_REQUIRE(j >= 0);
  return r.model.inertia(j);
}
Robot body_with(const std::string& inside, const std::string& compiler = "", const std::string& body = "") {
  return parse_mjcf("<mujoco>" + compiler + "<worldbody><body name='b' " + body + "><joint name='j'/>" + inside +
                        "</body></worldbody></mujoco>",
                    "inertial.xml");
}

BOOST_AUTO_TEST_CASE(diaginertia_in_a_rotated_frame) {
  // Body at (1, 2, 3) turned 90° about x; inertial at (0.1, 0, 0) in it, its axes turned 90° about z.
  const Robot r = body_with("<inertial pos='0.1 0 0' quat='0.7071067811865476 0 0 0.7071067811865476' mass='2' "
                            "diaginertia='1 2 3'/>",
                            "", "pos='1 2 3' euler='90 0 0'");
  const Inertia I = of(r, "j");
  BOOST_TEST(I.mass == 2.0);
  BOOST_TEST((I.com - Vector3d(1.1, 2, 3)).norm() < tol);
  // Rz(90) diag(1, 2, 3) Rz(90)ᵀ = diag(2, 1, 3); then Rx(90): y → z, z → −y: diag(2, 3, 1).
  BOOST_TEST((I.rotational - Vector3d(2, 3, 1).asDiagonal().toDenseMatrix()).norm() < 1e-12);
  // The same with the inertial's orientation as euler in degrees (the compiler's default).
  const Robot e = body_with("<inertial pos='0.1 0 0' euler='0 0 90' mass='2' diaginertia='1 2 3'/>", "",
                            "pos='1 2 3' euler='90 0 0'");
  BOOST_TEST((of(e, "j").rotational - I.rotational).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(fullinertia_is_xx_yy_zz_xy_xz_yz_in_the_body_frame) {
  const Robot r = body_with("<inertial pos='0 0 0' mass='1' fullinertia='1 2 3 0.1 0.2 0.3'/>", "<compiler angle='radian'/>",
                            "euler='0 0 0.4'");
  Matrix3d local;
  local << 1, 0.1, 0.2, 0.1, 2, 0.3, 0.2, 0.3, 3;
  const Matrix3d R = AngleAxisd(0.4, Vector3d::UnitZ()).toRotationMatrix();
  BOOST_TEST((of(r, "j").rotational - R * local * R.transpose()).norm() < 1e-12);
  // No orientation with fullinertia, and not both tensors.
  BOOST_CHECK_THROW(body_with("<inertial pos='0 0 0' mass='1' quat='1 0 0 0' fullinertia='1 2 3 0 0 0'/>"), lego::ParseError);
  BOOST_CHECK_THROW(body_with("<inertial pos='0 0 0' mass='1' diaginertia='1 1 1' fullinertia='1 2 3 0 0 0'/>"),
                    lego::ParseError);
}

BOOST_AUTO_TEST_CASE(fixed_children_are_lumped_into_the_carrier) {
  // Two point masses (zero rotational inertia) 1 kg at x = 0 and 3 kg at x = 1 (a fixed child):
  // 4 kg at x = 0.75, I_yy = I_zz = 1·0.75² + 3·0.25² = 0.75, I_xx = 0.
  const Robot r = parse_mjcf(R"(<mujoco><worldbody>
      <body name='base'><inertial pos='5 5 5' mass='9' diaginertia='1 1 1'/>
        <body name='arm'><joint name='j'/><inertial pos='0 0 0' mass='1' diaginertia='0 0 0'/>
          <body name='tool' pos='1 0 0'><inertial pos='0 0 0' mass='3' diaginertia='0 0 0'/></body>
        </body>
        <body name='wrist' pos='0 1 0'><joint name='w1'/><joint name='w2' axis='1 0 0'/>
          <inertial pos='0 0 0' mass='0.5' diaginertia='0.1 0.2 0.25'/></body>
      </body></worldbody></mujoco>)",
                             "lump.xml");
  const Inertia I = of(r, "j");
  BOOST_TEST(I.mass == 4.0);
  BOOST_TEST((I.com - Vector3d(0.75, 0, 0)).norm() < tol);
  BOOST_TEST((I.rotational - Vector3d(0, 0.75, 0.75).asDiagonal().toDenseMatrix()).norm() < tol);
  // A body with two joints: the last carries it, the first moves a massless body.
  BOOST_TEST(of(r, "w1").mass == 0.0);
  BOOST_TEST(of(r, "w2").mass == 0.5);
  // The base (fixed to the world) carries no joint: its 9 kg drop out.
  double total = 0;
  for (const Inertia& J : r.model.inertias()) total += J.mass;
  BOOST_TEST(total == 4.5);
}

BOOST_AUTO_TEST_CASE(inertiafromgeom_box_sphere_capsule) {
  const double pi = lego::ScalarTraits<double>::pi();
  // Box of half-extents 0.1 0.2 0.3, density 1000: m = 8·0.006·1000 = 48, I_xx = m(b² + c²)/3.
  const Inertia box = of(body_with("<geom type='box' size='0.1 0.2 0.3' pos='0 0 1'/>"), "j");
  BOOST_TEST(std::abs(box.mass - 48.0) < 1e-12);
  BOOST_TEST((box.com - Vector3d(0, 0, 1)).norm() < tol);
  BOOST_TEST((box.rotational - Vector3d(48 * 0.13 / 3, 48 * 0.10 / 3, 48 * 0.05 / 3).asDiagonal().toDenseMatrix()).norm() < 1e-12);
  // Sphere r = 0.1 with density 500 (from a default class): m = 4/3 π r³ ρ, I = 2/5 m r².
  const Robot s = parse_mjcf("<mujoco><default><default class='light'><geom density='500'/></default></default>"
                             "<worldbody><body><joint name='j'/><geom class='light' size='0.1'/></body></worldbody></mujoco>",
                             "sphere.xml");
  const double ms = 4.0 / 3 * pi * 1e-3 * 500;
  BOOST_TEST(std::abs(of(s, "j").mass - ms) < 1e-12);
  BOOST_TEST((of(s, "j").rotational - (0.4 * ms * 0.01) * Matrix3d::Identity()).norm() < 1e-14);
  // Capsule r = 0.1, cylinder length h = 0.4 along x (fromto), density 1000: a cylinder and two
  // hemispheres, each hemisphere 83/320 m r² about its own centroid, 3r/8 from its flat face.
  const Inertia cap = of(body_with("<geom type='capsule' fromto='-0.2 0 0 0.2 0 0' size='0.1'/>"), "j");
  const double r = 0.1, h = 0.4, mc = pi * r * r * h * 1000, mh = 2.0 / 3 * pi * r * r * r * 1000;
  const double d = h / 2 + 3 * r / 8;
  const double axial = mc * r * r / 2 + 2 * mh * 2 * r * r / 5;
  const double across = mc * (3 * r * r + h * h) / 12 + 2 * mh * (83.0 / 320 * r * r + d * d);
  BOOST_TEST(std::abs(cap.mass - (mc + 2 * mh)) < 1e-12);
  BOOST_TEST((cap.rotational - Vector3d(axial, across, across).asDiagonal().toDenseMatrix()).norm() < 1e-13);
  // MuJoCo 2.2.2 (body_mass, body_inertia) on the same capsule along z.
  BOOST_TEST(std::abs(cap.mass - 16.7551608191456) < 1e-12);
  BOOST_TEST(std::abs(across - 0.446106156809751) < 1e-13);
  BOOST_TEST(std::abs(axial - 0.0795870138909414) < 1e-13);
}

BOOST_AUTO_TEST_CASE(inertiafromgeom_rules) {
  // mass overrides density; a geom outside inertiagrouprange and a plane weigh nothing.
  const Inertia m = of(body_with("<geom type='box' size='1 1 1' mass='2'/><geom type='sphere' size='1' group='4'/>",
                                 "<compiler inertiagrouprange='0 3'/>"),
                       "j");
  BOOST_TEST(m.mass == 2.0);
  BOOST_TEST((m.rotational - (2.0 * 2 / 3) * Matrix3d::Identity()).norm() < 1e-14);
  // An <inertial> wins over the geoms under "auto", the geoms win under "true", none under "false".
  const std::string both = "<inertial pos='0 0 0' mass='3' diaginertia='1 1 1'/><geom type='box' size='1 1 1' mass='2'/>";
  BOOST_TEST(of(body_with(both), "j").mass == 3.0);
  BOOST_TEST(of(body_with(both, "<compiler inertiafromgeom='true'/>"), "j").mass == 2.0);
  BOOST_TEST(of(body_with("<geom type='box' size='1 1 1'/>", "<compiler inertiafromgeom='false'/>"), "j").mass == 0.0);
  // Geoms inside a <frame> are the body's, placed by the frame.
  const Inertia f = of(body_with("<frame pos='0 0 2'><geom type='sphere' size='0.1' mass='1'/></frame>"), "j");
  BOOST_TEST((f.com - Vector3d(0, 0, 2)).norm() < tol);
  // A mesh's mass cannot be known: the body is massless, and Robot::warnings says so.
  const Robot mesh = body_with("<geom type='mesh' mesh='arm'/><geom type='box' size='1 1 1'/>");
  BOOST_TEST(of(mesh, "j").mass == 0.0);
  BOOST_TEST_REQUIRE(mesh.warnings.size() == 1u);
  BOOST_TEST(mesh.warnings[0].find("inertial.xml:1: body 'b' is massless") == 0u);
  // ... unless the mesh weighs nothing anyway (density 0: a visual geom).
  BOOST_TEST(body_with("<geom type='mesh' mesh='arm' density='0'/>").warnings.empty());
  // boundmass and settotalmass.
  BOOST_TEST(of(body_with("", "<compiler boundmass='0.25'/>"), "j").mass == 0.25);
  const Robot total = body_with("<geom type='box' size='1 1 1' mass='2'/>", "<compiler settotalmass='5'/>");
  BOOST_TEST(std::abs(of(total, "j").mass - 5) < 1e-12);
}

BOOST_AUTO_TEST_CASE(bad_mass_properties_name_the_line) {
  const auto where = [](const std::string& inside, const std::string& what) {
    const auto e = error_of("<mujoco><worldbody><body><joint/>\n" + inside + "</body></worldbody></mujoco>");
    BOOST_TEST(e.line() == 2u, inside);
    BOOST_TEST(e.message().find(what) != std::string::npos, e.message());
  };
  where("<inertial pos='0 0 0' mass='-1' diaginertia='1 1 1'/>", "expected a mass >= 0");
  where("<inertial pos='0 0 0' mass='nan' diaginertia='1 1 1'/>", "'mass' of <inertial>");
  where("<inertial pos='0 0 0' mass='1' diaginertia='1 1'/>", "expected 3 numbers");
  where("<inertial pos='0 0 0' mass='1' diaginertia='1 -1 1'/>", "principal moments >= 0");
  where("<inertial pos='0 0 0' mass='1' fullinertia='1 1 1 0 0'/>", "expected 6 numbers");
  where("<inertial mass='1' diaginertia='1 1 1'/>", "expected a 'pos' attribute");
  where("<inertial pos='0 0 0' diaginertia='1 1 1'/>", "expected a 'mass' attribute");
  where("<inertial pos='0 0 0' mass='1'/><inertial pos='0 0 0' mass='1'/>", "at most one <inertial>");
  where("<geom type='box' size='1 1 inf'/>", "'size' of <geom>");
  where("<geom type='box' size='1 1'/>", "expected 3 positive size values for a box geom");
  where("<geom type='cone' size='1'/>", "unknown geom type 'cone'");
  where("<geom size='1' density='-5'/>", "expected a density >= 0");
  where("<geom size='1' mass='-5'/>", "expected a mass >= 0");
  where("<geom type='sphere' fromto='0 0 0 1 0 0' size='1'/>", "fromto only on a capsule");
  where("<geom type='capsule' fromto='0 0 0 0 0 0' size='1'/>", "two distinct points");
  const auto c = error_of("<mujoco>\n<compiler inertiafromgeom='maybe'/><worldbody><body/></worldbody></mujoco>");
  BOOST_TEST(c.line() == 2u);
  BOOST_TEST(c.message().find("expected 'true', 'false' or 'auto'") != std::string::npos);
}

}  // namespace inertial_cases

// JointSource::effort from <actuator>: |gear| × the actuator's force bound, as MuJoCo 2.2.2 compiles the
// settings (the expected values are MuJoCo's actuator_gear, ctrlrange and forcerange on the same files).
namespace effort_cases {

// The effort of joint `name` in a robot with a hinge j, a slide s, a ball b (free base) and `rest`.
double effort_of(const std::string& actuators, const std::string& name = "j", const std::string& head = "") {
  const Robot r = parse_mjcf("<mujoco>" + head + R"(<worldbody>
      <body name='base'><freejoint name='root'/>
        <body name='a' childclass='arm'><joint name='j'/>
          <body name='c'><joint name='s' type='slide'/><body name='d'><joint name='b' type='ball'/></body></body>
        </body>
      </body></worldbody><actuator>)" + actuators + "</actuator></mujoco>",
                             "effort.xml");
  const int j = r.model.find_joint(name);
  BOOST_TEST_REQUIRE(j >= 0);
  return r.sources[std::size_t(j)].effort;
}
const std::string arm_class = "<default><default class='arm'><motor ctrlrange='-1 1'/></default></default>";

BOOST_AUTO_TEST_CASE(motor_ctrlrange_forcerange_and_gear) {
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='-2 3' gear='5'/>", "j", arm_class) == 15.0);
  BOOST_TEST(effort_of("<motor joint='j' forcerange='-7 4' gear='-2'/>", "j", arm_class) == 14.0);
  BOOST_TEST(effort_of("<motor joint='s' ctrlrange='-10 10' forcerange='-3 2'/>", "s", arm_class) == 3.0);  // N
  // The control's force clamped to forcerange: in [0, 0.5] here, tighter than either range alone.
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='0 1' forcerange='-5 0.5'/>", "j", arm_class) == 0.5);
  // gear has up to six numbers; a hinge uses the first.
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='-1 1' gear='3 1 2 0 0 0'/>", "j", arm_class) == 3.0);
  BOOST_CHECK_THROW(effort_of("<motor joint='j' ctrlrange='-1 1' gear='3 1 2 0 0 0 7'/>", "j", arm_class), lego::ParseError);
  BOOST_TEST(effort_of("<motor joint='j'/>", "j", arm_class) == 0.0);  // no bound stated
  // Two actuators on one joint: MuJoCo adds their forces, so their bounds add.
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='-2 2'/><motor joint='j' forcerange='-1 1' gear='3'/>", "j", arm_class) == 5.0);
  BOOST_TEST(effort_of("<motor joint='s' ctrlrange='-2 2'/>", "j", arm_class) == 0.0);  // another joint's
}

BOOST_AUTO_TEST_CASE(servos_are_bounded_by_forcerange_only) {
  // force = kp (ctrl − q): the control range does not bound it.
  BOOST_TEST(effort_of("<position joint='j' kp='100' ctrlrange='-1 1'/>", "j", arm_class) == 0.0);
  BOOST_TEST(effort_of("<position joint='j' kp='100' ctrlrange='-1 1' forcerange='-5 5' gear='2'/>", "j", arm_class) == 10.0);
  BOOST_TEST(effort_of("<velocity joint='j' kv='3' ctrlrange='-1 1' forcerange='-1 2'/>", "j", arm_class) == 2.0);
  // <general>: gain · ctrl with a fixed gain and neither bias nor dynamics.
  BOOST_TEST(effort_of("<general joint='j' ctrlrange='-1 1' gainprm='-4 2'/>", "j", arm_class) == 4.0);
  BOOST_TEST(effort_of("<general joint='j' ctrlrange='-1 1' gainprm='4' biastype='affine'/>", "j", arm_class) == 0.0);
  BOOST_TEST(effort_of("<general joint='j' ctrlrange='-1 1' dyntype='filter'/>", "j", arm_class) == 0.0);
  BOOST_TEST(effort_of("<general joint='j' ctrlrange='-1 1' gaintype='affine'/>", "j", arm_class) == 0.0);
  BOOST_TEST(effort_of("<cylinder joint='j' ctrlrange='0 1' forcerange='-6 6'/>", "j", arm_class) == 6.0);
}

BOOST_AUTO_TEST_CASE(default_classes_give_ranges_and_gear) {
  const std::string defaults = R"(<default>
      <motor ctrlrange='-2 2' gear='3'/>
      <default class='big'><motor gear='10'/><default class='bigger'><general gainprm='2'/></default></default>
      <default class='servo'><position kp='50'/></default>
      <default class='late'/>
      <general forcerange='-1 1' forcelimited='false'/>
      <default class='both'><position kp='9' forcerange='-2 2' forcelimited='true'/><motor ctrlrange='-5 5'/></default>
      <default class='arm'><motor ctrlrange='-7 7'/></default>
    </default>)";
  BOOST_TEST(effort_of("<motor joint='j'/>", "j", defaults) == 6.0);  // main class, not the body's childclass
  BOOST_TEST(effort_of("<motor joint='j' class='big'/>", "j", defaults) == 20.0);
  BOOST_TEST(effort_of("<general joint='j' class='bigger'/>", "j", defaults) == 40.0);  // gain 2 × ctrl 2 × gear 10
  BOOST_TEST(effort_of("<motor joint='j' class='big' gear='1'/>", "j", defaults) == 2.0);
  BOOST_TEST(effort_of("<motor joint='j' class='arm'/>", "j", defaults) == 21.0);
  // A <motor> element makes a servo class's actuator a motor again (MuJoCo's one actuator per class).
  BOOST_TEST(effort_of("<general joint='j' class='servo'/>", "j", defaults) == 0.0);
  BOOST_TEST(effort_of("<motor joint='j' class='servo'/>", "j", defaults) == 6.0);
  BOOST_TEST(effort_of("<general joint='j' class='both'/>", "j", defaults) == 6.0);  // min(5, 2) × gear 3
  // A nested class inherits what its parent writes after it.
  BOOST_TEST(effort_of("<motor joint='j' class='late' forcelimited='true'/>", "j", defaults) == 3.0);
  BOOST_CHECK_THROW(effort_of("<motor joint='j' class='nope'/>", "j", defaults), lego::ParseError);
}

BOOST_AUTO_TEST_CASE(limited_flags_and_autolimits) {
  const std::string off = "<compiler autolimits='false'/>" + arm_class;
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='-2 2'/>", "j", off) == 0.0);  // a range alone binds nothing
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='-2 2' ctrllimited='true'/>", "j", off) == 2.0);
  BOOST_TEST(effort_of("<motor joint='j' forcerange='-3 3' forcelimited='auto'/>", "j", off) == 0.0);
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='-2 2' ctrllimited='false'/>", "j", arm_class) == 0.0);
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='2 -2' ctrllimited='false'/>", "j", arm_class) == 0.0);  // unused
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='0 0'/>", "j", arm_class) == 0.0);  // MuJoCo's "no range"
  BOOST_TEST(effort_of("<motor joint='j' ctrlrange='-2 2' ctrllimited='auto'/>", "j", arm_class) == 2.0);
}

BOOST_AUTO_TEST_CASE(actuators_not_on_a_hinge_or_slide_are_not_read) {
  BOOST_TEST(effort_of("<motor joint='b' ctrlrange='-2 2'/>", "b", arm_class) == 0.0);
  BOOST_TEST(effort_of("<motor joint='root' ctrlrange='-2 2'/><motor tendon='t' ctrlrange='-2 2'/>"
                       "<motor site='x' ctrlrange='-2 2'/>",
                       "j", arm_class) == 0.0);
  BOOST_TEST(effort_of("<motor jointinparent='j' ctrlrange='-2 2'/>", "j", arm_class) == 2.0);
  // Declared joints carry the same effort; the ball's second hinge is no joint of the file.
  const Robot r = parse_mjcf("<mujoco><worldbody><body><joint name='h'/><body><joint name='b' type='ball'/></body></body>"
                             "</worldbody><actuator><motor joint='h' ctrlrange='-4 4'/></actuator></mujoco>",
                             "declared.xml");
  BOOST_TEST(r.declared_joints()[0].effort == 4.0);
  BOOST_CHECK_THROW(parse_mjcf("<mujoco><worldbody><body><joint name='b' type='ball'/></body></worldbody>"
                               "<actuator><motor joint='b_1'/></actuator></mujoco>", "x.xml"),
                    lego::ParseError);
}

BOOST_AUTO_TEST_CASE(actuators_in_included_files) {
  write("sub/actuators.xml", "<mujoco><actuator><motor joint='inc' ctrlrange='-3 3' gear='2'/></actuator></mujoco>");
  write("sub/body.xml", "<mujoco><joint name='inc' axis='0 1 0'/><body name='leaf' pos='0 0 1'/></mujoco>");
  const std::string main = write("with_actuators.xml", "<mujoco><worldbody><body name='b'><include file='sub/body.xml'/>"
                                                      "</body></worldbody><include file='sub/actuators.xml'/></mujoco>");
  BOOST_TEST(lego::io::load_mjcf(main).sources[0].effort == 6.0);
}

BOOST_AUTO_TEST_CASE(bad_actuators_name_the_line) {
  const auto where = [](const std::string& actuator, const std::string& what) {
    const auto e = error_of("<mujoco><worldbody><body><joint name='j'/></body></worldbody><actuator>\n" + actuator +
                            "</actuator></mujoco>");
    BOOST_TEST(e.file() == "bad.xml");
    BOOST_TEST(e.line() == 2u, actuator);
    BOOST_TEST(e.message().find(what) != std::string::npos, e.message());
  };
  where("<motor joint='knee' ctrlrange='-1 1'/>", "no joint called 'knee'");
  where("<motor joint='j' ctrlrange='1 -1'/>", "expected ctrlrange lower < upper");
  where("<motor joint='j' ctrllimited='true'/>", "expected ctrlrange lower < upper");
  where("<motor joint='j' forcerange='2 2'/>", "expected forcerange lower < upper");
  where("<motor joint='j' ctrllimited='maybe'/>", "expected 'true', 'false' or 'auto'");
  where("<general joint='j' gaintype='linear'/>", "expected 'fixed', 'affine', 'muscle' or 'user'");
  where("<motor joint='j' gear=''/>", "expected 1 to 6 numbers");
  where("<motor joint='j' ctrlrange='-1 nan'/>", "'ctrlrange' of <motor>");
  where("<position joint='j' kp='x'/>", "'kp' of <position>");
  where("<motor joint='j' ctrlrange='-1e300 1e300' gear='1e300'/>", "not finite");
}

}  // namespace effort_cases
