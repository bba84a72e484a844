#pragma once
// A decoded design as a URDF that ROS tools load (check_urdf, robot_state_publisher, RViz, MoveIt,
// Gazebo's URDF import), the twin of design_mjcf: the same tree, joint names, world axes, anchors,
// limits and JOI frames, scaled by the same `scale`. Every joint's link keeps the world orientation
// (rpy 0), as design_mjcf's bodies do, so each <axis> is the joint's world axis at the A-pose.
// URDF has no capsule: each of design_mjcf's capsules is a cylinder along the same segment, each
// body's sphere a sphere, both as visual and collision, with the mass and inertia of that geometry
// at MuJoCo's default density. The JOI frames are links on fixed joints, so TF carries l_shoulder …
// r_wrist. Numbers are written as the shortest text that reads back to the same double.
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"
#include "lego/core/scalar.hpp"
#include "lego/kinematics/model.hpp"
#include "lego/plot/svg.hpp"             // plot::escape
#include "lego/report/design_mjcf.hpp"   // base_to_neck_scale, the scale both writers take

namespace lego::report {

// URDF requires effort (N·m) and velocity (rad/s) on every revolute <limit>. Designs carry no
// actuators, so these are nominal: the order of a small servo (Dynamixel XL430 class) for a robot of
// 124 mm base-to-neck. lego reads neither; MoveIt reads the velocity, so replace both for hardware.
inline constexpr double design_urdf_effort = 1.5;
inline constexpr double design_urdf_velocity = 6.0;

// The URDF link moved by the joint `joint`: "<joint>_link". design_mjcf names its body as the joint,
// but URDF's link names become TF frames and SDFormat ≥ 1.7 (Gazebo) rejects a model whose link and
// joint share a name (Pinocchio too names a frame after each), so the link gets a suffix.
inline std::string urdf_link_name(const std::string& joint) { return joint + "_link"; }

// The fixed joint attaching the link of frame `frame` (the link is named as the frame, as
// design_mjcf's site is): "<frame>_fixed".
inline std::string urdf_frame_joint_name(const std::string& frame) { return frame + "_fixed"; }

namespace detail {

// Roll, pitch, yaw (radians) with R = Rz(yaw) Ry(pitch) Rx(roll), URDF's convention (the inverse of
// lego::rotation_from_rpy). Yaw comes from R Rx(roll)ᵀ = Rz(yaw) Ry(pitch), so near pitch = ±π/2,
// where roll is ill-determined, yaw absorbs roll's error and the angles still give back R.
template <class S>
Vector3<S> rpy_from_rotation(const Matrix3<S>& R) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const S roll = atan2(R(2, 1), R(2, 2));
  const S cr = cos(roll), sr = sin(roll);
  const S yaw = atan2(sr * R(0, 2) - cr * R(0, 1), cr * R(1, 1) - sr * R(1, 2));
  const S pitch = atan2(-R(2, 0), cos(yaw) * R(0, 0) + sin(yaw) * R(1, 0));
  return {roll, pitch, yaw};
}

// Roll, pitch and yaw = 0 of the rotation taking z (a URDF cylinder's axis) onto the unit vector d:
// Ry(pitch) Rx(roll) z = (cos roll sin pitch, −sin roll, cos roll cos pitch). Exact at d = ±y.
template <class S>
Vector3<S> rpy_z_onto(const Vector3<S>& d) {
  using std::atan2;
  using std::hypot;
  return {atan2(-d.y(), hypot(d.x(), d.z())), atan2(d.x(), d.z()), S(0)};
}

inline constexpr double urdf_site_radius = design_site_radius;
inline constexpr double urdf_density = 1000;  // MuJoCo's default geom density, as design_mjcf's

// Appends the shortest text of v that reads back to v; +0 for −0, which reads the same but looks odd.
inline void urdf_number(std::string& out, double v) { append_number(out, v + 0.0); }

template <class S>
void urdf_xyz(std::string& out, const Vector3<S>& v) {
  for (int i = 0; i < 3; ++i) {
    if (i) out += ' ';
    urdf_number(out, double(v[i]));
  }
}

// One solid of a link, in the link frame: a sphere at `centre`, or a cylinder of `length` along the
// unit `direction` centred there.
template <class S>
struct UrdfSolid {
  Vector3<S> centre, direction;
  S length;  // 0 for the sphere
};

// Mass, centre of mass and inertia about it (link frame) of `solids` (cylinders of radius r, spheres
// of radius b) at urdf_density, each solid's own inertia moved by the parallel-axis theorem; overlaps
// count twice, as MuJoCo sums geoms.
template <class S>
void urdf_inertial(const std::vector<UrdfSolid<S>>& solids, S r, S b, S& mass, Vector3<S>& com, Matrix3<S>& inertia) {
  const S pi = ScalarTraits<S>::pi(), rho = S(urdf_density);
  std::vector<S> m(solids.size());
  mass = 0;
  com.setZero();
  for (std::size_t i = 0; i < solids.size(); ++i) {
    m[i] = solids[i].length > 0 ? rho * pi * r * r * solids[i].length : rho * S(4) / S(3) * pi * b * b * b;
    mass += m[i];
    com += m[i] * solids[i].centre;
  }
  com /= mass;
  const Matrix3<S> E = Matrix3<S>::Identity();
  inertia.setZero();
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const UrdfSolid<S>& s = solids[i];
    if (s.length > 0) {
      // About its centre: m (3r² + L²) / 12 across the axis d, m r² / 2 along it.
      const S across = m[i] * (S(3) * r * r + s.length * s.length) / S(12), along = m[i] * r * r / S(2);
      const Matrix3<S> ddT = s.direction * s.direction.transpose();
      inertia += across * (E - ddT) + along * ddT;
    } else {
      inertia += S(2) / S(5) * m[i] * b * b * E;
    }
    const Vector3<S> c = s.centre - com;
    inertia += m[i] * (c.squaredNorm() * E - c * c.transpose());
  }
}

}  // namespace detail

// The URDF text of `model` named `name`, positions multiplied by `scale` (base_to_neck_scale(model,
// 0.124) as for design_mjcf): a root link "base"; per joint a revolute joint (continuous when
// unlimited) and its link urdf_link_name(joint); per frame a fixed joint urdf_frame_joint_name(frame)
// and a link named as the frame, at the frame's whole pose (design_mjcf's site keeps its position;
// decoded JOI frames have the world orientation). Joints are written depth first, children in index
// order, as design_mjcf nests its bodies. The base and every joint link have an <inertial>: Gazebo's
// URDF import drops a massless link with all its children (KDL, in robot_state_publisher, warns that
// it ignores the root's inertia, and works on); frame links are massless, as URDF allows, and Gazebo
// lumps them into their parents. Throws InvalidArgument for a non-positive or non-finite scale, an
// empty robot name, a prismatic joint or a non-zero reference (decoded designs have neither; URDF has
// no reference position), a joint limited to [0, 0] (URDF readers take 0 0 for "no limits"), and an
// empty or repeated name among links and joints (one namespace, for SDFormat).
template <class S>
std::string design_urdf(const kinematics::ModelTpl<S>& model, const std::string& name, S scale,
                        const design::LinkVolumeOptionsTpl<S>& volumes = {}) {
  using V = Vector3<S>;
  require(scale > 0 && std::isfinite(scale), "design_urdf: scale must be positive and finite");
  require(!name.empty(), "design_urdf: the robot name must not be empty (urdfdom requires one)");
  // design_mjcf's link volumes (metres), so the twins look and collide alike.
  const S radius = scale * design::link_radius(model, volumes), ball = S(design::joint_ball_factor) * radius;
  const S min_link = scale * (volumes.min_length_fraction * design::link_length_scale(model));
  const int n = model.num_joints();
  std::set<std::string> names{"base"};
  auto claim = [&](const std::string& what, const std::string& item) {
    if (item.empty()) throw InvalidArgument("design_urdf: " + what + " has an empty name");
    if (!names.insert(item).second)
      throw InvalidArgument("design_urdf: the name '" + item + "' of " + what + " is already a link or joint name");
  };
  std::vector<std::vector<int>> children(std::size_t(n + 1)), frames(std::size_t(n + 1));  // 0 = base, j + 1 = joint j
  for (int j = 0; j < n; ++j) {
    const kinematics::JointTpl<S>& J = model.joint(j);
    const std::string who = "design_urdf: joint '" + J.name + "'";
    if (J.type != kinematics::JointType::revolute) throw InvalidArgument(who + " is prismatic; only revolute joints are written");
    if (J.reference != S(0)) throw InvalidArgument(who + " has a non-zero reference, which URDF cannot express");
    if (J.limited && J.lower == S(0) && J.upper == S(0))
      throw InvalidArgument(who + " is limited to [0, 0], which URDF readers take for no limits");
    claim("joint " + std::to_string(j), J.name);
    claim("the link of joint '" + J.name + "'", urdf_link_name(J.name));
    children[std::size_t(J.parent + 1)].push_back(j);
  }
  for (int f = 0; f < model.num_frames(); ++f) {
    const kinematics::FrameTpl<S>& F = model.frame(f);
    claim("frame " + std::to_string(f), F.name);
    claim("the fixed joint of frame '" + F.name + "'", urdf_frame_joint_name(F.name));
    frames[std::size_t(F.joint + 1)].push_back(f);
  }
  auto origin = [&](int node) -> V { return node == 0 ? V(V::Zero()) : V(scale * model.joint(node - 1).anchor); };
  auto link_name = [&](int node) { return node == 0 ? std::string("base") : urdf_link_name(model.joint(node - 1).name); };

  std::string out;
  auto number = [&](double v) { detail::urdf_number(out, v); };
  auto xyz = [&](const V& v) { detail::urdf_xyz(out, v); };
  // One visual (with `material`) and, unless visual_only, the same collision of a solid.
  auto shape = [&](const detail::UrdfSolid<S>& s, const char* material, double sphere_radius, bool visual_only) {
    for (const char* kind : {"visual", "collision"}) {
      if (visual_only && kind[0] == 'c') break;
      out += "    <";
      out += kind;
      out += ">\n";
      if (s.length > 0) {
        out += "      <origin xyz=\"";
        xyz(s.centre);
        out += "\" rpy=\"";
        xyz(detail::rpy_z_onto(s.direction));
        out += "\"/>\n      <geometry><cylinder radius=\"";
        number(double(radius));
        out += "\" length=\"";
        number(double(s.length));
        out += "\"/></geometry>\n";
      } else {
        out += "      <geometry><sphere radius=\"";
        number(sphere_radius);
        out += "\"/></geometry>\n";
      }
      if (kind[0] == 'v') out += std::string("      <material name=\"") + material + "\"/>\n";
      out += "    </";
      out += kind;
      out += ">\n";
    }
  };
  // The <inertial> of `solids`: mass, centre of mass and the inertia about it, in the link's axes.
  auto inertial = [&](const std::vector<detail::UrdfSolid<S>>& solids) {
    S mass;
    V com;
    Matrix3<S> I;
    detail::urdf_inertial(solids, radius, ball, mass, com, I);
    out += "    <inertial>\n      <origin xyz=\"";
    xyz(com);
    out += "\" rpy=\"0 0 0\"/>\n      <mass value=\"";
    number(double(mass));
    out += "\"/>\n      <inertia";
    const char* entries[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
    const int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k) {
      out += std::string(" ") + entries[k] + "=\"";
      number(double(I(rows[k], cols[k])));
      out += '"';
    }
    out += "/>\n    </inertial>\n";
  };
  out += "<?xml version=\"1.0\"?>\n<robot name=\"" + plot::escape(name) + "\">\n";
  out += "  <!-- written by lego::report::design_urdf, the twin of design_mjcf; base-to-neck scaled, A-pose at q = 0 -->\n";
  // design_mjcf's colours; URDF names a material once at the robot level.
  out += "  <material name=\"lego_link\"><color rgba=\"0.55 0.6 0.7 1\"/></material>\n";
  out += "  <material name=\"lego_site\"><color rgba=\"1 0.3 0.2 1\"/></material>\n";

  // Depth first from the base: a node's joint, its link, its frames' fixed joints and links, then its children.
  std::vector<int> stack{0};
  std::vector<detail::UrdfSolid<S>> solids;
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    const V o = origin(node);
    const std::string link = plot::escape(link_name(node));
    if (node > 0) {
      const kinematics::JointTpl<S>& J = model.joint(node - 1);
      out += "  <joint name=\"" + plot::escape(J.name) + "\" type=\"" + (J.limited ? "revolute" : "continuous") + "\">\n";
      out += "    <parent link=\"" + plot::escape(link_name(J.parent + 1)) + "\"/>\n    <child link=\"" + link + "\"/>\n";
      out += "    <origin xyz=\"";
      xyz(V(o - origin(J.parent + 1)));
      out += "\" rpy=\"0 0 0\"/>\n    <axis xyz=\"";
      xyz(J.axis);
      out += "\"/>\n";
      if (J.limited) {
        out += "    <limit lower=\"";
        number(double(J.lower));
        out += "\" upper=\"";
        number(double(J.upper));
        out += "\" effort=\"";
        number(design_urdf_effort);
        out += "\" velocity=\"";
        number(design_urdf_velocity);
        out += "\"/>\n";
      }
      out += "    <dynamics damping=\"0.1\"/>\n  </joint>\n";  // design_mjcf's joint damping
    }
    // The solids design_mjcf gives this body: its sphere, a capsule to each child and frame that is
    // not closer than the link volumes' minimum length. The sphere collides here (MuJoCo's URDF import
    // takes the mass from the collision geometry), not in design_mjcf: a margin at the joints that
    // the collision geometry of ROS tools keeps, conservatively.
    solids.assign(1, {V::Zero(), V::UnitZ(), S(0)});
    auto segment = [&](const V& to) {
      const S length = to.norm();
      if (length >= min_link) solids.push_back({V(S(0.5) * to), V(to / length), length});
    };
    for (int c : children[std::size_t(node)]) segment(V(origin(c + 1) - o));
    for (int f : frames[std::size_t(node)]) segment(V(scale * model.frame(f).pose.p - o));
    out += "  <link name=\"" + link + "\">\n";
    inertial(solids);
    for (const auto& s : solids) shape(s, "lego_link", double(ball), false);
    out += "  </link>\n";
    for (int f : frames[std::size_t(node)]) {
      const kinematics::FrameTpl<S>& F = model.frame(f);
      const std::string frame = plot::escape(F.name);
      out += "  <joint name=\"" + plot::escape(urdf_frame_joint_name(F.name)) + "\" type=\"fixed\">\n";
      out += "    <parent link=\"" + link + "\"/>\n    <child link=\"" + frame + "\"/>\n    <origin xyz=\"";
      xyz(V(scale * F.pose.p - o));
      out += "\" rpy=\"";
      xyz(detail::rpy_from_rotation(F.pose.R));
      out += "\"/>\n  </joint>\n  <link name=\"" + frame + "\">\n";
      shape({V::Zero(), V::UnitZ(), S(0)}, "lego_site", detail::urdf_site_radius, true);
      out += "  </link>\n";
    }
    const auto& ch = children[std::size_t(node)];
    for (auto c = ch.rbegin(); c != ch.rend(); ++c) stack.push_back(*c + 1);
  }
  out += "</robot>\n";
  return out;
}

}  // namespace lego::report

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_DESIGN_URDF_INSTANCES(prefix) prefix template std::string report::design_urdf(const kinematics::ModelTpl<double>&, const std::string&, double, const design::LinkVolumeOptionsTpl<double>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_DESIGN_URDF_INSTANCES(extern)
}  // namespace lego
#endif
