#pragma once
// design/curation.hpp without its robot-file readers: the curation format (parse, load, write), the
// CuratedRobotTpl and resolve() against a robot already loaded. The design headers that only take a
// curated robot include this one, so that including them does not parse io/load_robot.hpp (the
// MJCF and URDF readers); include design/curation.hpp itself, which adds load_curated_robots().
#include <array>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lego/core/types.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/io/robot.hpp"
#include "lego/io/xml.hpp"

namespace lego::design {

struct ArmCuration {
  // Joint names per arm group (girdle .. wrist), in chain order.
  std::array<std::vector<std::string>, 6> groups;
  // The hand (end-effector) body: the virtual wrist point when the arm has no wrist joint.
  std::string hand;
  // The hand point in the hand body's frame (the body origin unless a file's hand body is the
  // elbow link, as in H1, whose hand is a point down that link): XML attribute hand_point="x y z".
  Eigen::Vector3d hand_point = Eigen::Vector3d::Zero();

  std::vector<std::string>& group(Group g) { return groups[int(g) - int(Group::girdle)]; }
  const std::vector<std::string>& group(Group g) const { return groups[int(g) - int(Group::girdle)]; }
};

struct Curation {
  std::string robot;  // id (the folder name under robots/)
  std::string file;   // main model file, relative to the robot's folder
  std::string base;   // the upper-body base body
  // Roll, pitch, yaw (radians, R = Rz Ry Rx) taking the file's world frame to lego's canonical
  // frame (x forward, y left, z up); identity for almost every robot.
  Eigen::Vector3d rotation_rpy = Eigen::Vector3d::Zero();
  std::vector<std::string> torso, neck;  // joint names in chain order
  std::array<ArmCuration, 2> arms;       // indexed by Side (left, right)
  // The A-pose: joint name → value in the file's sense (rad or m); other joints stay at their reference.
  std::vector<std::pair<std::string, double>> pose;
  std::string note;  // free text: what was decided and why

  std::vector<std::string>& group(Group g, Side side) {
    return g == Group::torso ? torso : g == Group::neck ? neck : arms[int(side)].group(g);
  }
  const std::vector<std::string>& group(Group g, Side side) const {
    return g == Group::torso ? torso : g == Group::neck ? neck : arms[int(side)].group(g);
  }
};

// The curation resolved against the loaded robot, in the robot's Scalar.
template <class Scalar>
struct CuratedRobotTpl {
  Curation curation;
  io::RobotTpl<Scalar> robot;
  VectorX<Scalar> apose;                 // every model joint's value at the A-pose
  int base_body = -1;
  std::array<int, 2> hand_body{-1, -1};  // by Side
  std::array<int, full_slots> slots;     // full-layout slot → model joint, -1 = empty
  Matrix3<Scalar> rotation = Matrix3<Scalar>::Identity();  // file world → canonical frame
};
using CuratedRobot = CuratedRobotTpl<double>;

// The rotation R = Rz(yaw) Ry(pitch) Rx(roll) of a curation's roll, pitch, yaw (file world → canonical).
template <class S>
Matrix3<S> curation_rotation(const Eigen::Vector3d& rpy) {
  using AngleAxis = Eigen::AngleAxis<S>;
  return (AngleAxis(S(rpy.z()), Vector3<S>::UnitZ()) * AngleAxis(S(rpy.y()), Vector3<S>::UnitY()) *
          AngleAxis(S(rpy.x()), Vector3<S>::UnitX())).toRotationMatrix();
}

namespace detail {
inline std::vector<std::string> joint_names(const io::xml::Element& group) {
  std::vector<std::string> names;
  for (const io::xml::Element& j : io::xml::children(group)) {
    if (j.name() != "joint") j.fail("expected <joint name=\"...\"/> inside <group>");
    const io::xml::Attribute* a = j.attribute("name");
    if (!a || a->value.empty()) j.fail("expected a non-empty 'name' attribute");
    names.emplace_back(a->value);
  }
  return names;
}

inline std::string required(const io::xml::Element& e, std::string_view attribute) {
  const io::xml::Attribute* a = e.attribute(attribute);
  if (!a) e.fail("expected attribute '" + std::string(attribute) + "'");
  return std::string(a->value);
}

inline Group group_of(const io::xml::Element& e, bool arm) {
  const io::xml::Attribute* a = e.attribute("name");
  if (!a) e.fail("expected attribute 'name'");
  Group g;
  try {
    g = group_from_name(a->value);
  } catch (const InvalidArgument& error) {
    e.fail(*a, error.what());
  }
  if (is_arm_group(g) != arm)
    e.fail(*a, arm ? "expected an arm group (girdle .. wrist) inside <arm>" : "expected torso or neck outside <arm>");
  return g;
}

// s with the five XML special characters escaped.
inline std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

inline void write_group(std::ostream& out, const char* indent, Group g, const std::vector<std::string>& names) {
  out << indent << "<group name=\"" << group_name(g) << "\"";
  if (names.empty()) {
    out << "/>\n";
    return;
  }
  out << ">";
  for (const std::string& n : names) out << "<joint name=\"" << escape(n) << "\"/>";
  out << "</group>\n";
}
}  // namespace detail

// Parses a curation document (root <curation>); ParseError names file, line and column.
inline Curation parse_curation(const io::xml::Document& doc) {
  const io::xml::Element& root = doc.root();
  if (root.name() != "curation") root.fail("expected the root element <curation>");
  Curation c;
  c.robot = detail::required(root, "robot");
  c.file = detail::required(root, "file");
  c.base = detail::required(root, "base");
  if (const io::xml::Attribute* a = root.attribute("rotation")) root.numbers(*a, c.rotation_rpy.data(), 3);
  bool seen_arm[2] = {false, false};
  for (const io::xml::Element& e : io::xml::children(root)) {
    if (e.name() == "group") {
      const Group g = detail::group_of(e, false);
      c.group(g, Side::right) = detail::joint_names(e);
    } else if (e.name() == "arm") {
      const std::string side = detail::required(e, "side");
      if (side != "left" && side != "right") e.fail(*e.attribute("side"), "expected side=\"left\" or side=\"right\"");
      const Side s = side == "left" ? Side::left : Side::right;
      if (seen_arm[int(s)]) e.fail("the " + side + " arm is curated twice");
      seen_arm[int(s)] = true;
      c.arms[int(s)].hand = detail::required(e, "hand");
      if (const io::xml::Attribute* p = e.attribute("hand_point")) e.numbers(*p, c.arms[int(s)].hand_point.data(), 3);
      for (const io::xml::Element& g : io::xml::children(e)) {
        if (g.name() != "group") g.fail("expected <group> inside <arm>");
        c.arms[int(s)].group(detail::group_of(g, true)) = detail::joint_names(g);
      }
    } else if (e.name() == "pose") {
      const io::xml::Attribute* q = e.attribute("q");
      if (!q) e.fail("expected attribute 'q'");
      c.pose.emplace_back(detail::required(e, "joint"), e.number(*q));
    } else if (e.name() == "note") {
      c.note = std::string(e.text());
    } else {
      e.fail("expected <group>, <arm>, <pose> or <note>");
    }
  }
  if (!seen_arm[0] || !seen_arm[1]) root.fail("expected an <arm side=\"left\"> and an <arm side=\"right\">");
  return c;
}

// Reads data/curation/<id>.xml-style files.
inline Curation load_curation(const std::string& path) { return parse_curation(io::xml::load(path)); }

// The curation as XML, readable back by parse_curation (values with 17 significant digits).
inline std::string write_curation(const Curation& c) {
  std::ostringstream out;
  out.precision(17);
  out << "<curation robot=\"" << detail::escape(c.robot) << "\" file=\"" << detail::escape(c.file) << "\" base=\""
      << detail::escape(c.base) << "\"";
  if (!c.rotation_rpy.isZero()) out << " rotation=\"" << c.rotation_rpy.x() << " " << c.rotation_rpy.y() << " " << c.rotation_rpy.z() << "\"";
  out << ">\n";
  if (!c.note.empty()) out << "  <note>" << detail::escape(c.note) << "</note>\n";
  detail::write_group(out, "  ", Group::torso, c.torso);
  detail::write_group(out, "  ", Group::neck, c.neck);
  for (Side s : {Side::right, Side::left}) {
    const ArmCuration& arm = c.arms[int(s)];
    out << "  <arm side=\"" << (s == Side::left ? "left" : "right") << "\" hand=\"" << detail::escape(arm.hand) << "\"";
    if (!arm.hand_point.isZero())
      out << " hand_point=\"" << arm.hand_point.x() << " " << arm.hand_point.y() << " " << arm.hand_point.z() << "\"";
    out << ">\n";
    for (int k = int(Group::girdle); k <= int(Group::wrist); ++k)
      detail::write_group(out, "    ", Group(k), c.arms[int(s)].group(Group(k)));
    out << "  </arm>\n";
  }
  for (const auto& [joint, q] : c.pose) out << "  <pose joint=\"" << detail::escape(joint) << "\" q=\"" << q << "\"/>\n";
  out << "</curation>\n";
  return out.str();
}

// Resolves names against the robot: slot → joint indices, the A-pose configuration, base and hand
// bodies. Throws InvalidArgument naming the robot and the name that does not resolve, a group with
// more joints than slots, or a joint used twice.
template <class S>
CuratedRobotTpl<S> resolve(const Curation& curation, io::RobotTpl<S> robot) {
  CuratedRobotTpl<S> r;
  r.curation = curation;
  const std::string who = "curation of '" + curation.robot + "': ";
  auto joint_index = [&](const std::string& name) {
    const int j = robot.model.find_joint(name);
    if (j < 0) throw InvalidArgument(who + "no joint '" + name + "' in " + robot.file);
    return j;
  };
  auto body_index = [&](const std::string& name) {
    const int b = robot.find_body(name);
    if (b < 0) throw InvalidArgument(who + "no body '" + name + "' in " + robot.file);
    return b;
  };
  r.base_body = body_index(curation.base);
  for (Side s : {Side::left, Side::right}) r.hand_body[int(s)] = body_index(curation.arms[int(s)].hand);
  r.slots.fill(-1);
  std::vector<char> used(robot.model.num_joints(), 0);
  for (int k = 0; k < num_group_kinds; ++k) {
    const Group g = Group(k);
    for (Side s : {Side::left, Side::right}) {
      if (!is_arm_group(g) && s == Side::left) continue;
      const auto& names = curation.group(g, s);
      if (int(names.size()) > slot_count(g))
        throw InvalidArgument(who + std::string(side_prefix(s)) + std::string(group_name(g)) + " has " +
                              std::to_string(names.size()) + " joints, more than its " + std::to_string(slot_count(g)) + " slots");
      for (std::size_t i = 0; i < names.size(); ++i) {
        const int j = joint_index(names[i]);
        if (used[j]) throw InvalidArgument(who + "joint '" + names[i] + "' is curated twice");
        used[j] = 1;
        r.slots[full_offset(g, s) + int(i)] = j;
      }
    }
  }
  r.apose = robot.model.reference_configuration();
  for (const auto& [name, q] : curation.pose) r.apose[joint_index(name)] = S(q);
  r.rotation = curation_rotation<S>(curation.rotation_rpy);
  r.robot = std::move(robot);
  return r;
}

}  // namespace lego::design
