#pragma once
// What a loaded robot file is: the kinematics::Model plus the body tree it came from, so that
// downstream code (curation by chain topology from the base to each hand) can walk it.
// load_robot() (dispatch on the root element) lives in io/load_robot.hpp.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/kinematics/model.hpp"
#include "lego/lie/se3.hpp"

namespace lego::io {

// One rigid body (MJCF <body>, URDF <link>); the world body of MJCF is not listed.
struct Body {
  std::string name;
  int parent = -1;                 // parent body, -1 = the world / none (the root)
  SE3Tpl<double> pose;             // world pose at the reference configuration
  std::vector<int> joints;         // model joints this body carries, in order
  int carrier = -1;                // last model joint on the path from the base (-1 = fixed to the base)
  int frame = -1;                  // the model frame named as the body
  std::size_t line = 0;            // where it is declared
};

// A URDF <mimic>: q[joint] = multiplier * q[leader] + offset (recorded, not enforced by the Model).
struct Mimic {
  int joint = -1, leader = -1;
  double multiplier = 1, offset = 0;
};

// Where a model joint came from.
struct JointSource {
  int body = -1;                   // the body it moves
  std::string file;                // the file that declares it (MJCF includes may differ from Robot::file)
  std::size_t line = 0;
  int ball_component = -1;         // MJCF ball joint expanded into three hinges: 0, 1, 2; else -1
  // The range the file writes (after unit conversion), whether or not it binds; 0 0 when none.
  // The Model keeps ±inf on unlimited joints; this is for reports (inspect_model) and curation.
  double range_lower = 0, range_upper = 0;
};

struct Robot {
  std::string name, file;
  kinematics::Model model;         // one frame per body, named as the body
  std::vector<Body> bodies;
  std::vector<JointSource> sources;  // one per model joint
  std::vector<Mimic> mimics;
  // An MJCF free joint was found: the model is fixed-base at that body (pose as in the file).
  bool floating_base = false;
  int base_body = 0;               // the free joint's body, else the first (root) body
  std::string free_joint;          // its name (may be empty)

  // Index of the body called `name`, or -1.
  int find_body(const std::string& body_name) const {
    for (std::size_t i = 0; i < bodies.size(); ++i)
      if (bodies[i].name == body_name) return int(i);
    return -1;
  }
};

// Accumulates bodies and joints in tree order (a body before its joints, its joints before its
// children) and freezes them into a Robot.
class RobotBuilder {
 public:
  // Adds a body under `parent` (-1 = world) with world pose `pose`; returns its index.
  int add_body(std::string name, int parent, const SE3Tpl<double>& pose, std::size_t line) {
    Body b;
    b.name = std::move(name);
    b.parent = parent;
    b.pose = pose;
    b.carrier = parent >= 0 ? robot_.bodies[parent].carrier : -1;
    b.line = line;
    robot_.bodies.push_back(std::move(b));
    return int(robot_.bodies.size()) - 1;
  }

  // Adds a joint moving `body` (given in world coordinates at the reference configuration);
  // it follows the body's earlier joints. Returns its model index.
  int add_joint(int body, kinematics::Joint joint, JointSource source) {
    Body& b = robot_.bodies[body];
    joint.parent = b.carrier;
    joints_.push_back(std::move(joint));
    const int index = int(joints_.size()) - 1;
    b.joints.push_back(index);
    b.carrier = index;
    source.body = body;
    robot_.sources.push_back(std::move(source));
    return index;
  }

  Robot& robot() { return robot_; }
  const std::vector<kinematics::Joint>& joints() const { return joints_; }

  // Builds the Model (one frame per body); InvalidArgument from the Model becomes a ParseError
  // at the offending joint's line.
  Robot finish() {
    std::vector<kinematics::Frame> frames;
    frames.reserve(robot_.bodies.size());
    for (std::size_t i = 0; i < robot_.bodies.size(); ++i) {
      Body& b = robot_.bodies[i];
      b.frame = int(i);
      frames.push_back({b.name, b.carrier, b.pose});
    }
    // Finite inputs can still compose to an overflow (positions near 1e308): say where.
    for (const Body& b : robot_.bodies)
      if (!b.pose.R.allFinite() || !b.pose.p.allFinite())
        throw ParseError(robot_.file, b.line, 0, "body '" + b.name + "': its world pose is not finite (numbers too large)");
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      const kinematics::Joint& J = joints_[j];
      const JointSource& src = robot_.sources[j];
      if (!J.axis.allFinite() || !J.anchor.allFinite() || !std::isfinite(J.reference))
        throw ParseError(src.file, src.line, 0, "joint '" + J.name + "': its world axis or anchor is not finite (numbers too large)");
      if (J.limited && !(J.lower <= J.upper))
        throw ParseError(src.file, src.line, 0, "joint '" + J.name + "': expected lower limit <= upper limit");
    }
    try {
      robot_.model = kinematics::Model(std::move(joints_), std::move(frames));
    } catch (const InvalidArgument& e) {
      throw ParseError(robot_.file, 1, 0, e.what());  // not reachable after the checks above; never silent
    }
    return std::move(robot_);
  }

 private:
  Robot robot_;
  std::vector<kinematics::Joint> joints_;
};

}  // namespace lego::io
