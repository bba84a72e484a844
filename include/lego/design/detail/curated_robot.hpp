#pragma once
// The Curation (what a curation file says) and the CuratedRobotTpl resolved from it against a robot
// already loaded: what the design headers that take a curated robot need, without the XML reader
// and writer (design/detail/curation_file.hpp) or the robot-file readers (design/curation.hpp,
// io/load_robot.hpp), so that including them parses neither.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lego/core/types.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/io/robot.hpp"
#include "lego/kinematics/data.hpp"
#include "lego/lie/so3.hpp"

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

// The base name meaning the file's own origin when no body has that name.
inline constexpr const char* world_body = "world";

// The curation resolved against the loaded robot, in the robot's Scalar.
template <class Scalar>
struct CuratedRobotTpl {
  Curation curation;
  io::RobotTpl<Scalar> robot;
  VectorX<Scalar> apose;                 // every model joint's value at the A-pose
  int base_body = -1;                    // -1: the file's origin (curation base "world")
  std::array<int, 2> hand_body{-1, -1};  // by Side
  std::array<int, full_slots> slots;     // full-layout slot → model joint, -1 = empty
  Matrix3<Scalar> rotation = Matrix3<Scalar>::Identity();  // file world → canonical frame

  // The base's origin in the canonical frame, from forward kinematics `data` of robot.model.
  Vector3<Scalar> base_point(const kinematics::DataTpl<Scalar>& data) const {
    return base_body < 0 ? Vector3<Scalar>::Zero() : Vector3<Scalar>(rotation * data.frame_pose[robot.bodies[base_body].frame].p);
  }
};
using CuratedRobot = CuratedRobotTpl<double>;

// The rotation of a curation's roll, pitch, yaw (file world → canonical frame), in Scalar S.
template <class S>
Matrix3<S> curation_rotation(const Eigen::Vector3d& rpy) {
  return rotation_from_rpy(S(rpy.x()), S(rpy.y()), S(rpy.z()));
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
  // "world" without a body of that name: the file's origin (two arms mounted on a table).
  r.base_body = curation.base == world_body && robot.find_body(world_body) < 0 ? -1 : body_index(curation.base);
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
  // The taxonomy's order: the torso one chain from the base; each arm one chain after it, girdle →
  // shoulder → upper arm → elbow → forearm → wrist, to its hand; the neck after the torso and off
  // both arms. A wrist proximal to the elbow, or a joint of another branch, is an error.
  const kinematics::ModelTpl<S>& m = robot.model;
  auto chain = [&](const std::vector<int>& js, int after, const std::string& what) {
    for (int j : js) {
      if ((after >= 0 && !m.supports(after, j)) || after == j)
        throw InvalidArgument(who + what + ": joint '" + m.joint(j).name + "' does not follow '" + m.joint(after).name +
                              "' along one chain from the base (the taxonomy's order: torso, then girdle, shoulder, upper arm, "
                              "elbow, forearm, wrist)");
      after = j;
    }
    return after;
  };
  auto slots_of = [&](Group g, Side side) {
    std::vector<int> js;
    for (int k = 0; k < slot_count(g); ++k)
      if (const int j = r.slots[full_offset(g, side) + k]; j >= 0) js.push_back(j);
    return js;
  };
  const int torso_end = chain(slots_of(Group::torso, Side::right), -1, "torso");
  for (Side s : {Side::left, Side::right}) {
    int last = torso_end;
    for (int g = int(Group::girdle); g <= int(Group::wrist); ++g)
      last = chain(slots_of(Group(g), s), last, std::string(side_prefix(s)) + std::string(group_name(Group(g))));
    if (last >= 0 && last != torso_end) {
      const int carrier = robot.bodies[r.hand_body[int(s)]].carrier;
      if (!(carrier >= 0 && m.supports(last, carrier)))
        throw InvalidArgument(who + std::string(side_prefix(s)) + "hand '" + curation.arms[int(s)].hand +
                              "' is not carried by the arm's last joint '" + m.joint(last).name + "'");
    }
  }
  const std::vector<int> neck = slots_of(Group::neck, Side::right);
  chain(neck, torso_end, "neck");
  for (int j : neck)
    for (Side s : {Side::left, Side::right})
      for (int a : slots_of(Group::elbow, s))
        if (m.supports(j, a))
          throw InvalidArgument(who + "neck joint '" + m.joint(j).name + "' carries the " + std::string(side_prefix(s)) + "arm");
  r.apose = robot.model.reference_configuration();
  for (const auto& [name, q] : curation.pose) r.apose[joint_index(name)] = S(q);
  r.rotation = curation_rotation<S>(curation.rotation_rpy);
  r.robot = std::move(robot);
  return r;
}

}  // namespace lego::design

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_CURATED_ROBOT_INSTANCES(prefix) prefix template design::CuratedRobotTpl<double> design::resolve(const design::Curation&, io::RobotTpl<double>);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_CURATED_ROBOT_INSTANCES(extern)
}  // namespace lego
#endif
