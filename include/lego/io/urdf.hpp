#pragma once
// URDF → Robot: links and joints (revolute, continuous, prismatic, fixed, floating, planar), origins
// (xyz, fixed-axis rpy: R = Rz(yaw) Ry(pitch) Rx(roll)), axes (default 1 0 0, normalised), limits,
// mimic records, effort limits. As MuJoCo 2.2.2 imports them: a floating joint is a free joint (the Model keeps its
// link at the file pose, like an MJCF free joint); a planar joint is two prismatic joints NAME_TX,
// NAME_TY along the x and y of the minimal rotation taking z to the axis, then a revolute NAME_RZ
// about the axis, all unlimited.
// Only direct children <link>/<joint> of <robot> are read, so xacro leftovers, <gazebo>,
// <transmission> (whose <joint> children are not joints) and vendor elements are skipped.
// Fixed joints are merged: their child link is a body carried by the parent's last joint.
// Mass properties: each link's <inertial> (origin xyz/rpy, mass, inertia in the origin's axes) goes
// to the Model joint that carries the link; a link without <inertial> is massless.
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "lego/core/scalar.hpp"
#include "lego/io/robot.hpp"
#include "lego/io/xml.hpp"
#include "lego/lie/so3.hpp"

namespace lego::io {

namespace urdf::detail {

using xml::Attribute;
using xml::Element;

template <class Scalar>
struct JointRecord {
  const Element* element;
  std::string name, type;
  int parent = -1, child = -1;  // link indices
  SE3Tpl<Scalar> origin;        // child link frame in the parent link frame
  Vector3<Scalar> axis = Vector3<Scalar>::UnitX();
  bool limited = false;
  Scalar lower = 0, upper = 0;
  Scalar effort = 0;  // <limit effort>: N·m (revolute, continuous) or N (prismatic); 0 when absent
  const Element* mimic = nullptr;
};

inline const Attribute& required(const Element& e, const char* name) {
  const Attribute* a = e.attribute(name);
  if (!a) e.fail(std::string("expected a '") + name + "' attribute");
  return *a;
}

// The three numbers of attribute a of e, in Scalar.
template <class Scalar>
Vector3<Scalar> vector3(const Element& e, const Attribute& a) {
  double v[3];
  e.numbers(a, v, 3);
  return Vector3<Scalar>(Scalar(v[0]), Scalar(v[1]), Scalar(v[2]));
}

// <origin xyz rpy> as a transform (identity when absent).
template <class Scalar>
SE3Tpl<Scalar> origin(const Element* o) {
  SE3Tpl<Scalar> T;
  if (!o) return T;
  if (const Attribute* a = o->attribute("xyz")) T.p = vector3<Scalar>(*o, *a);
  if (const Attribute* a = o->attribute("rpy")) {
    const Vector3<Scalar> r = vector3<Scalar>(*o, *a);
    T.R = rotation_from_rpy(r[0], r[1], r[2]);
  }
  return T;
}

// The effort of a <limit> (0 when absent); a negative one is an error.
inline double effort(const Element& limit) {
  const Attribute* a = limit.attribute("effort");
  if (!a) return 0;
  const double v = limit.number(*a);
  if (v < 0) limit.fail(*a, "expected an effort >= 0");
  return v;
}

// The minimal rotation taking z to the unit vector a (about z × a); a half turn about x for a = −z.
template <class Scalar>
Matrix3<Scalar> z_to(const Vector3<Scalar>& a) {
  using std::atan2;
  const Vector3<Scalar> c = Vector3<Scalar>::UnitZ().cross(a);
  const Scalar s = c.norm();
  const Vector3<Scalar> k = s < Scalar(1e-10) ? Vector3<Scalar>::UnitX() : Vector3<Scalar>(c / s);
  return Eigen::AngleAxis<Scalar>(atan2(s, a.z()), k).toRotationMatrix();
}

// A link's <inertial> (origin, mass, inertia about the centre of mass in the origin's axes) placed
// in the world by the link's pose. As urdfdom, the inertia is not checked for positive principal
// moments (real files break that: armar6's upper_neck).
template <class Scalar>
kinematics::InertiaTpl<Scalar> inertial(const Element& in, const SE3Tpl<Scalar>& link) {
  const SE3Tpl<Scalar> frame = link * origin<Scalar>(in.child("origin"));
  const Element* mass = in.child("mass");
  if (!mass) in.fail("expected a <mass value=...> element");
  const Attribute& value = required(*mass, "value");
  const double m = mass->number(value);
  if (m < 0) mass->fail(value, "expected a mass >= 0");
  const Element* inertia = in.child("inertia");
  if (!inertia) in.fail("expected an <inertia ixx=... ixy=... ixz=... iyy=... iyz=... izz=...> element");
  static constexpr const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  double v[6];
  for (int k = 0; k < 6; ++k) v[k] = inertia->number(required(*inertia, names[k]));
  Eigen::Matrix3d I;
  I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  return placed_inertia<Scalar>(Scalar(m), frame.p, frame.R, I.template cast<Scalar>());
}

template <class Scalar>
RobotTpl<Scalar> read(const xml::Document& doc) {
  const Element& root = doc.root();
  if (root.name() != "robot") root.fail("expected the root element <robot> of a URDF file");
  RobotBuilderTpl<Scalar> builder;
  RobotTpl<Scalar>& robot = builder.robot();
  robot.name = std::string(root.value_or("name", ""));
  robot.file = doc.file();

  std::vector<const Element*> links;
  std::unordered_map<std::string_view, int> link_index;
  std::vector<JointRecord<Scalar>> joints;
  std::unordered_map<std::string_view, int> joint_index;
  for (const Element& e : xml::children(root)) {
    if (e.name() == "link") {
      const Attribute& name = required(e, "name");
      if (!link_index.emplace(name.value, int(links.size())).second)
        e.fail(name, "duplicate link '" + std::string(name.value) + "'");
      links.push_back(&e);
    } else if (e.name() == "joint") {
      JointRecord<Scalar> J;
      J.element = &e;
      const Attribute& name = required(e, "name");
      J.name = std::string(name.value);
      J.type = std::string(required(e, "type").value);
      if (!joint_index.emplace(name.value, int(joints.size())).second)
        e.fail(name, "duplicate joint '" + J.name + "'");
      joints.push_back(std::move(J));
    }
  }
  if (links.empty()) root.fail("expected at least one <link>");

  // Resolve each joint's links, type, origin, axis and limits.
  std::vector<int> parent_joint(links.size(), -1);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    JointRecord<Scalar>& J = joints[j];
    const Element& e = *J.element;
    const Attribute* type = e.attribute("type");
    if (J.type != "revolute" && J.type != "continuous" && J.type != "prismatic" && J.type != "fixed" &&
        J.type != "floating" && J.type != "planar")
      e.fail(*type, "unknown joint type '" + J.type + "' (expected revolute, continuous, prismatic, fixed, floating or planar)");
    for (const char* which : {"parent", "child"}) {
      const Element* c = e.child(which);
      if (!c) e.fail(std::string("joint '") + J.name + "': expected a <" + which + " link=...> element");
      const Attribute& link = required(*c, "link");
      const auto it = link_index.find(link.value);
      if (it == link_index.end())
        c->fail(link, std::string("joint '") + J.name + "': " + which + " link '" + std::string(link.value) +
                          "' is not defined");
      (which[0] == 'p' ? J.parent : J.child) = it->second;
    }
    if (J.parent == J.child) e.fail("joint '" + J.name + "': parent and child are the same link");
    if (parent_joint[J.child] >= 0)
      e.fail("link '" + std::string(links[J.child]->value_or("name", "")) + "' is the child of both joint '" +
             joints[parent_joint[J.child]].name + "' and joint '" + J.name + "'");
    parent_joint[J.child] = int(j);
    J.origin = origin<Scalar>(e.child("origin"));
    // Fixed and floating joints ignore their axis (exporters write "0 0 0" there).
    if (const Element* a = J.type == "fixed" || J.type == "floating" ? nullptr : e.child("axis")) {
      if (const Attribute* xyz = a->attribute("xyz")) {
        J.axis = vector3<Scalar>(*a, *xyz);
        const Scalar n = J.axis.norm();
        if (!(n > ScalarTraits<Scalar>::dummy_precision()) || !std::isfinite(n))
          a->fail(*xyz, "expected a non-zero axis (of representable length)");
        J.axis /= n;
      }
    }
    if (J.type == "continuous") {
      // No limits; a <limit> there only gives the range recorded in JointSource.
      if (const Element* limit = e.child("limit")) {
        J.lower = Scalar(limit->number_or("lower", 0));
        J.upper = Scalar(limit->number_or("upper", 0));
        J.effort = Scalar(effort(*limit));
      }
    } else if (J.type == "revolute" || J.type == "prismatic") {
      const Element* limit = e.child("limit");
      if (!limit) e.fail("joint '" + J.name + "' of type " + J.type + ": expected a <limit> element");
      J.lower = Scalar(limit->number_or("lower", 0));
      J.upper = Scalar(limit->number_or("upper", 0));
      if (J.lower > J.upper) limit->fail("joint '" + J.name + "': expected lower <= upper");
      J.effort = Scalar(effort(*limit));
      // lower = upper = 0 means "no limits" to exporters (SolidWorks) and to MuJoCo's importer.
      J.limited = !(J.lower == 0 && J.upper == 0);
    }
    J.mimic = e.child("mimic");
  }

  // One root; every link reachable from it (otherwise the joints form a cycle).
  std::vector<int> roots;
  for (std::size_t l = 0; l < links.size(); ++l)
    if (parent_joint[l] < 0) roots.push_back(int(l));
  if (roots.size() > 1) {
    std::string names;
    for (std::size_t k = 0; k < roots.size() && k < 8; ++k)
      names += (k ? ", '" : "'") + std::string(links[roots[k]]->value_or("name", "")) + "'";
    if (roots.size() > 8) names += ", ...";
    links[roots[1]]->fail("expected one root link, found " + std::to_string(roots.size()) + ": " + names);
  }
  if (roots.empty()) root.fail("expected a root link, but every link is a joint's child (the joints form a cycle)");

  // Children lists in file order, then a depth-first walk from the root.
  std::vector<std::vector<int>> child_joints(links.size());
  for (std::size_t j = 0; j < joints.size(); ++j) child_joints[joints[j].parent].push_back(int(j));
  std::vector<int> link_body(links.size(), -1);
  struct Item {
    int link, joint;  // joint = the joint leading to link (-1 for the root)
  };
  std::vector<Item> stack{{roots[0], -1}};
  std::vector<int> model_joint(joints.size(), -1);
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const Element& link = *links[it.link];
    SE3Tpl<Scalar> pose;
    int parent_body = -1;
    if (it.joint >= 0) {
      const JointRecord<Scalar>& J = joints[it.joint];
      parent_body = link_body[J.parent];
      pose = robot.bodies[parent_body].pose * J.origin;
    }
    const int b = builder.add_body(std::string(link.value_or("name", "")), parent_body, pose, link.location().line);
    link_body[it.link] = b;
    if (const Element* in = link.child("inertial")) builder.set_inertia(b, inertial(*in, pose));
    if (it.joint >= 0 && joints[it.joint].type == "floating") {
      const JointRecord<Scalar>& J = joints[it.joint];
      robot.free_joints.push_back({b, J.name, false, Scalar(0), Scalar(0)});
      if (!robot.floating_base) {
        robot.floating_base = true;
        robot.base_body = b;
        robot.free_joint = J.name;
      }
    } else if (it.joint >= 0 && joints[it.joint].type == "planar") {
      const JointRecord<Scalar>& J = joints[it.joint];
      const Matrix3<Scalar> Rz = pose.R * z_to(J.axis);
      const std::size_t line = J.element->location().line;
      const char* suffix[3] = {"_TX", "_TY", "_RZ"};
      for (int k = 0; k < 3; ++k) {
        kinematics::JointTpl<Scalar> K;
        K.name = J.name + suffix[k];
        K.type = k < 2 ? kinematics::JointType::prismatic : kinematics::JointType::revolute;
        K.axis = Rz.col(k);
        K.anchor = pose.p;
        const int mj = builder.add_joint(b, std::move(K), {-1, doc.file(), line, -1, Scalar(0), Scalar(0), false});
        if (k == 2) model_joint[it.joint] = mj;
      }
    } else if (it.joint >= 0 && joints[it.joint].type != "fixed") {
      const JointRecord<Scalar>& J = joints[it.joint];
      kinematics::JointTpl<Scalar> K;
      K.name = J.name;
      K.type = J.type == "prismatic" ? kinematics::JointType::prismatic : kinematics::JointType::revolute;
      K.axis = pose.R * J.axis;
      K.anchor = pose.p;
      K.limited = J.limited;
      if (J.limited) {
        K.lower = J.lower;
        K.upper = J.upper;
      }
      model_joint[it.joint] =
          builder.add_joint(b, std::move(K),
                            {-1, doc.file(), J.element->location().line, -1, J.lower, J.upper, J.limited, J.effort});
    }
    // Push in reverse so children are visited in file order.
    const auto& kids = child_joints[it.link];
    for (auto k = kids.rbegin(); k != kids.rend(); ++k) stack.push_back({joints[*k].child, *k});
  }
  for (std::size_t l = 0; l < links.size(); ++l)
    if (link_body[l] < 0)
      links[l]->fail("link '" + std::string(links[l]->value_or("name", "")) +
                     "' is not reachable from the root link: the joints form a cycle");

  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointRecord<Scalar>& J = joints[j];
    if (!J.mimic) continue;
    // urdfdom requires the leader's name and checks nothing else; MuJoCo ignores <mimic>. A mimic that
    // cannot couple anything is ignored with a warning, as they load such files.
    const Attribute& leader = required(*J.mimic, "joint");
    const auto it = joint_index.find(leader.value);
    auto warn = [&](const std::string& why) {
      robot.warnings.push_back(doc.file() + ":" + std::to_string(J.mimic->location().line) + ": <mimic> of joint '" + J.name +
                               "' ignored: " + why);
    };
    if (model_joint[j] < 0) {
      warn("a fixed or floating joint cannot follow another");
      continue;
    }
    if (it == joint_index.end() || model_joint[it->second] < 0) {
      warn("its leader '" + std::string(leader.value) + "' is not a moving joint of this robot, so the joint moves on its own");
      continue;
    }
    robot.mimics.push_back({model_joint[j], model_joint[it->second], Scalar(J.mimic->number_or("multiplier", 1)),
                            Scalar(J.mimic->number_or("offset", 0))});
  }
  return builder.finish();
}

}  // namespace urdf::detail

// Loads the URDF file at `path`. Throws ParseError.
template <class Scalar = double>
RobotTpl<Scalar> load_urdf(const std::string& path) {
  return urdf::detail::read<Scalar>(xml::load(path));
}

// Parses URDF text held in memory; `file` names it in errors.
template <class Scalar = double>
RobotTpl<Scalar> parse_urdf(std::string_view text, const std::string& file = "<memory>") {
  return urdf::detail::read<Scalar>(xml::parse(text, file));
}

}  // namespace lego::io

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_URDF_INSTANCES(prefix) prefix template io::RobotTpl<double> io::urdf::detail::read<double>(const io::xml::Document&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_URDF_INSTANCES(extern)
}  // namespace lego
#endif
