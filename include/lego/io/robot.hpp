#pragma once
// What a loaded robot file is: the kinematics::Model plus the body tree it came from, so that
// downstream code (curation by chain topology from the base to each hand) can walk it, and the joints
// as the file declares them (a ball or free joint is one joint there, three hinges or none in the
// Model). load_robot() (dispatch on the root element) lives in io/load_robot.hpp.
//
// Every type is templated on the Scalar of its Model (files are read in double and converted), so
// nothing here is compiled until a program loads a robot.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/kinematics/model.hpp"
#include "lego/lie/se3.hpp"

namespace lego::io {

// One rigid body (MJCF <body>, URDF <link>); the world body of MJCF is not listed.
template <class Scalar>
struct BodyTpl {
  std::string name;
  int parent = -1;                 // parent body, -1 = the world / none (the root)
  SE3Tpl<Scalar> pose;             // world pose at the reference configuration
  std::vector<int> joints;         // model joints this body carries, in order
  int carrier = -1;                // last model joint on the path from the base (-1 = fixed to the base)
  int frame = -1;                  // the model frame named as the body
  std::size_t line = 0;            // where it is declared
};

// An MJCF free joint: it moves its body in the file; the Model keeps that body fixed at its file pose.
template <class Scalar>
struct FreeJointTpl {
  int body = -1;
  std::string name;                // may be empty
  bool limited = false;            // the range the file writes (MuJoCo lists it; it binds nothing)
  Scalar lower = 0, upper = 0;
};

// A URDF <mimic>: q[joint] = multiplier * q[leader] + offset (recorded, not enforced by the Model).
template <class Scalar>
struct MimicTpl {
  int joint = -1, leader = -1;
  Scalar multiplier = 1, offset = 0;
};

// Where a model joint came from.
template <class Scalar>
struct JointSourceTpl {
  int body = -1;                   // the body it moves
  std::string file;                // the file that declares it (MJCF includes may differ from Robot::file)
  std::size_t line = 0;
  int ball_component = -1;         // MJCF ball joint expanded into three hinges: 0, 1, 2; else -1
  // The range the file writes (after unit conversion), whether or not it binds; 0 0 when none.
  // The Model keeps ±inf on unlimited joints; this is for reports (inspect_model) and curation.
  // For a ball joint's first component: the ball's own range (0 and its cone angle) and limit flag.
  Scalar range_lower = 0, range_upper = 0;
  bool range_limited = false;
  // The largest |force| the file lets an actuator apply (N·m on a hinge, N on a slide); 0 = none stated.
  // URDF: the <limit effort>; MJCF: the bound of the actuators on the joint (docs/formats.md).
  Scalar effort = 0;
};

// A joint as the file declares it, for listings that follow MuJoCo's joint table.
enum class DeclaredJointType { hinge, slide, ball, free };

template <class Scalar>
struct DeclaredJointTpl {
  std::string name;
  DeclaredJointType type = DeclaredJointType::hinge;
  int body = -1;
  int model_joint = -1;                      // the Model joint (a ball's first hinge), -1 for free
  Vector3<Scalar> axis = Vector3<Scalar>::UnitZ();   // world axis at the reference
  Vector3<Scalar> anchor = Vector3<Scalar>::Zero();  // world anchor at the reference
  bool limited = false;
  Scalar lower = 0, upper = 0;               // the range the file writes (0 0 when none)
  Scalar effort = 0;                         // JointSource::effort (0 for ball and free joints)
};

constexpr const char* declared_type_name(DeclaredJointType t) {
  return t == DeclaredJointType::hinge ? "hinge" : t == DeclaredJointType::slide ? "slide"
       : t == DeclaredJointType::ball ? "ball" : "free";
}

template <class Scalar>
struct RobotTpl {
  std::string name, file;
  kinematics::ModelTpl<Scalar> model;  // one frame per body, named as the body
  std::vector<BodyTpl<Scalar>> bodies;
  std::vector<JointSourceTpl<Scalar>> sources;  // one per model joint
  std::vector<MimicTpl<Scalar>> mimics;
  std::vector<FreeJointTpl<Scalar>> free_joints;  // in body order
  // An MJCF free joint was found: the model is fixed-base at that body (pose as in the file).
  bool floating_base = false;
  int base_body = 0;               // the first free joint's body, else the first (root) body
  std::string free_joint;          // its name (may be empty)
  // What the file holds that the references (MuJoCo 2.2.2, urdfdom) accept and ignore, and lego
  // ignored too, and what lego leaves out that MuJoCo uses (an MJCF body whose mass comes from mesh
  // geoms is massless): "file:line: what and why", in file order. Loading never fails for these.
  std::vector<std::string> warnings;

  // Index of the body called `name`, or -1.
  int find_body(const std::string& body_name) const {
    for (std::size_t i = 0; i < bodies.size(); ++i)
      if (bodies[i].name == body_name) return int(i);
    return -1;
  }

  // Every joint in the order MuJoCo numbers them (body by body, a body's joints in file order): a
  // ball joint is one entry (its first hinge's axis, which is the ball's axis), a free joint one entry
  // with MuJoCo's axis (world z) and anchor (the body's origin).
  std::vector<DeclaredJointTpl<Scalar>> declared_joints() const {
    std::vector<DeclaredJointTpl<Scalar>> out;
    std::size_t next_free = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const BodyTpl<Scalar>& B = bodies[b];
      if (next_free < free_joints.size() && free_joints[next_free].body == int(b)) {
        const FreeJointTpl<Scalar>& F = free_joints[next_free++];
        DeclaredJointTpl<Scalar> d;
        d.name = F.name;
        d.type = DeclaredJointType::free;
        d.body = int(b);
        d.axis = Vector3<Scalar>::UnitZ();  // MuJoCo copies a free joint's axis (z) unrotated
        d.anchor = B.pose.p;
        d.limited = F.limited;
        d.lower = F.lower;
        d.upper = F.upper;
        out.push_back(std::move(d));
      }
      for (const int j : B.joints) {
        const kinematics::JointTpl<Scalar>& J = model.joint(j);
        const JointSourceTpl<Scalar>& src = sources[std::size_t(j)];
        if (src.ball_component > 0) continue;  // the ball's second and third hinges
        DeclaredJointTpl<Scalar> d;
        d.name = J.name;
        d.type = src.ball_component == 0 ? DeclaredJointType::ball
               : J.type == kinematics::JointType::revolute ? DeclaredJointType::hinge : DeclaredJointType::slide;
        d.body = int(b);
        d.model_joint = j;
        d.axis = J.axis;
        d.anchor = J.anchor;
        // A limited hinge or slide reports its Model limits; the others the range the file writes.
        const bool ball = src.ball_component == 0, model_limits = !ball && J.limited;
        d.limited = ball ? src.range_limited : J.limited;
        d.lower = model_limits ? J.lower : src.range_lower;
        d.upper = model_limits ? J.upper : src.range_upper;
        d.effort = src.effort;
        out.push_back(std::move(d));
      }
    }
    return out;
  }
};

using Body = BodyTpl<double>;
using FreeJoint = FreeJointTpl<double>;
using Mimic = MimicTpl<double>;
using JointSource = JointSourceTpl<double>;
using DeclaredJoint = DeclaredJointTpl<double>;
using Robot = RobotTpl<double>;

// The mass properties of a body of `mass` whose centre of mass is the world point `com` and whose
// rotational inertia about it is `local` in axes of world rotation R.
template <class Scalar>
kinematics::InertiaTpl<Scalar> placed_inertia(Scalar mass, const Vector3<Scalar>& com, const Matrix3<Scalar>& R,
                                              const Matrix3<Scalar>& local) {
  kinematics::InertiaTpl<Scalar> I;
  I.mass = mass;
  I.com = com;
  const Matrix3<Scalar> world = R * local * R.transpose();
  I.rotational = Scalar(0.5) * (world + world.transpose());  // exactly symmetric despite rounding
  return I;
}

// Accumulates bodies and joints in tree order (a body before its joints, its joints before its
// children) and freezes them into a Robot.
template <class Scalar>
class RobotBuilderTpl {
 public:
  // Adds a body under `parent` (-1 = world) with world pose `pose`; returns its index.
  int add_body(std::string name, int parent, const SE3Tpl<Scalar>& pose, std::size_t line) {
    BodyTpl<Scalar> b;
    b.name = std::move(name);
    b.parent = parent;
    b.pose = pose;
    b.carrier = parent >= 0 ? robot_.bodies[std::size_t(parent)].carrier : -1;
    b.line = line;
    robot_.bodies.push_back(std::move(b));
    return int(robot_.bodies.size()) - 1;
  }

  // Adds a joint moving `body` (given in world coordinates at the reference configuration);
  // it follows the body's earlier joints. Returns its model index.
  int add_joint(int body, kinematics::JointTpl<Scalar> joint, JointSourceTpl<Scalar> source) {
    BodyTpl<Scalar>& b = robot_.bodies[std::size_t(body)];
    joint.parent = b.carrier;
    joints_.push_back(std::move(joint));
    const int index = int(joints_.size()) - 1;
    b.joints.push_back(index);
    b.carrier = index;
    source.body = body;
    robot_.sources.push_back(std::move(source));
    return index;
  }

  // Gives `body` its own mass properties (world coordinates at the reference configuration); a body
  // never given any is massless. finish() lumps every body into its carrier joint.
  void set_inertia(int body, const kinematics::InertiaTpl<Scalar>& inertia) {
    if (body_inertia_.size() <= std::size_t(body)) body_inertia_.resize(std::size_t(body) + 1);
    body_inertia_[std::size_t(body)] = inertia;
  }

  RobotTpl<Scalar>& robot() { return robot_; }
  const std::vector<kinematics::JointTpl<Scalar>>& joints() const { return joints_; }

  // Builds the Model (one frame per body, one inertia per joint: the sum of the bodies it carries, a
  // body carried by the last joint on its path from the base; bodies fixed to the base drop out);
  // InvalidArgument from the Model becomes a ParseError at the offending joint's line.
  RobotTpl<Scalar> finish() {
    std::vector<kinematics::FrameTpl<Scalar>> frames;
    frames.reserve(robot_.bodies.size());
    for (std::size_t i = 0; i < robot_.bodies.size(); ++i) {
      BodyTpl<Scalar>& b = robot_.bodies[i];
      b.frame = int(i);
      frames.push_back({b.name, b.carrier, b.pose});
    }
    // Finite inputs can still compose to an overflow (positions near 1e308): say where.
    for (const BodyTpl<Scalar>& b : robot_.bodies)
      if (!b.pose.R.allFinite() || !b.pose.p.allFinite())
        throw ParseError(robot_.file, b.line, 0, "body '" + b.name + "': its world pose is not finite (numbers too large)");
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      const kinematics::JointTpl<Scalar>& J = joints_[j];
      const JointSourceTpl<Scalar>& src = robot_.sources[j];
      if (!J.axis.allFinite() || !J.anchor.allFinite() || !is_finite(J.reference))
        throw ParseError(src.file, src.line, 0, "joint '" + J.name + "': its world axis or anchor is not finite (numbers too large)");
      if (J.limited && !(J.lower <= J.upper))
        throw ParseError(src.file, src.line, 0, "joint '" + J.name + "': expected lower limit <= upper limit");
    }
    std::vector<kinematics::InertiaTpl<Scalar>> inertias(joints_.size());
    for (std::size_t i = 0; i < body_inertia_.size(); ++i) {
      const BodyTpl<Scalar>& b = robot_.bodies[i];
      const kinematics::InertiaTpl<Scalar>& I = body_inertia_[i];
      if (!is_finite(I.mass) || !I.com.allFinite() || !I.rotational.allFinite())
        throw ParseError(robot_.file, b.line, 0,
                         "body '" + b.name + "': its mass properties are not finite (numbers too large)");
      if (b.carrier >= 0) inertias[std::size_t(b.carrier)] = lump(inertias[std::size_t(b.carrier)], I);
    }
    for (std::size_t j = 0; j < inertias.size(); ++j) {
      const kinematics::InertiaTpl<Scalar>& I = inertias[j];
      const JointSourceTpl<Scalar>& src = robot_.sources[j];
      if (!is_finite(I.mass) || !I.com.allFinite() || !I.rotational.allFinite())
        throw ParseError(src.file, src.line, 0,
                         "joint '" + joints_[j].name + "': the mass properties of the bodies it moves are not finite");
    }
    try {
      robot_.model = kinematics::ModelTpl<Scalar>(std::move(joints_), std::move(frames), std::move(inertias));
    } catch (const InvalidArgument& e) {
      throw ParseError(robot_.file, 1, 0, e.what());  // not reachable after the checks above; never silent
    }
    return std::move(robot_);
  }

 private:
  // a + b rigidly joined; exactly b when a is empty (the common case of one body per joint).
  static kinematics::InertiaTpl<Scalar> lump(const kinematics::InertiaTpl<Scalar>& a,
                                             const kinematics::InertiaTpl<Scalar>& b) {
    if (a.mass == Scalar(0) && a.rotational.isZero()) return b;
    if (b.mass == Scalar(0) && b.rotational.isZero()) return a;
    return a + b;
  }

  RobotTpl<Scalar> robot_;
  std::vector<kinematics::JointTpl<Scalar>> joints_;
  std::vector<kinematics::InertiaTpl<Scalar>> body_inertia_;  // per body (shorter when the last ones are massless)
};

using RobotBuilder = RobotBuilderTpl<double>;

}  // namespace lego::io

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_ROBOT_BUILDER_INSTANCES(prefix) prefix template class io::RobotBuilderTpl<double>;
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_ROBOT_BUILDER_INSTANCES(extern)
}  // namespace lego
#endif
