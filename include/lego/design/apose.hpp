#pragma once
// The A-pose rule (docs/curation.md), applied the same way to every robot:
//  - everything except the shoulder, upper-arm and elbow joints stays where the curation's start
//    configuration puts it (the reference: torso, neck, legs, girdle, forearm and wrist);
//  - upper arm (shoulder point → elbow point) along d = (0, ±sin 30°, −cos 30°) in the canonical
//    frame (+ for the left arm): hanging down, abducted 30° in the frontal plane;
//  - elbow straight: forearm (elbow point → wrist point) along the same d;
//  - palms towards the thighs, made operational as: the elbow's flexion axis s·ω (s = the sign that
//    bends the forearm the way the robot's elbow flexes) is d × x̂, i.e. flexing the elbow would move
//    the hand forward (+x), as a human's does from a neutral-forearm A-pose. Forearm and wrist
//    rotations stay at their reference, so the palm faces the thigh exactly when the robot's hand is
//    neutral at its reference about the forearm — the limit of this rule.
// Solved by kinematics::ik on the shoulder, upper-arm and elbow joints within their limits; when
// the pose is out of range the closest feasible configuration is kept and its residual angles
// reported (paper §IV-C, "or the closest feasible configuration").
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "lego/core/rng.hpp"
#include "lego/core/scalar.hpp"
#include "lego/design/curation.hpp"
#include "lego/kinematics/ik.hpp"

namespace lego::design {

inline constexpr double apose_abduction_deg = 30.0;

// Canonical-frame direction of the upper arm and forearm of `side` in the A-pose.
inline Eigen::Vector3d apose_direction(Side side) {
  const double a = deg2rad(apose_abduction_deg);
  return {0.0, side == Side::left ? std::sin(a) : -std::sin(a), -std::cos(a)};
}

// Canonical-frame elbow flexion axis of the A-pose: flexing about it moves the hand forward.
inline Eigen::Vector3d apose_flexion_axis(Side side) { return apose_direction(side).cross(Eigen::Vector3d::UnitX()); }

// Points of interest of one arm, in the canonical frame.
struct ArmPoints {
  Eigen::Vector3d shoulder, elbow, wrist;
};

namespace detail {

inline Eigen::Vector3d mean_anchor(const CuratedRobot& c, const kinematics::Data& data, Group g, Side side) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int k = 0; k < slot_count(g); ++k) {
    const int j = c.slots[full_offset(g, side) + k];
    if (j < 0) continue;
    sum += data.anchor.col(j);
    ++n;
  }
  return n ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Constant(std::nan(""));
}

inline bool has_group(const CuratedRobot& c, Group g, Side side) {
  return c.slots[full_offset(g, side)] >= 0;
}

// The joints of group g on `side` (in slot order).
inline std::vector<int> group_joints(const CuratedRobot& c, Group g, Side side) {
  std::vector<int> joints;
  for (int k = 0; k < slot_count(g); ++k)
    if (c.slots[full_offset(g, side) + k] >= 0) joints.push_back(c.slots[full_offset(g, side) + k]);
  return joints;
}

// World hand point (hand body origin, or the curation's hand_point on it) after fk().
inline Eigen::Vector3d hand_point_world(const CuratedRobot& c, const kinematics::Data& data, Side side) {
  const int f = c.robot.bodies[c.hand_body[int(side)]].frame;
  return data.frame_pose[f].R * c.curation.arms[int(side)].hand_point + data.frame_pose[f].p;
}

// World points of interest after fk(): shoulder = mean shoulder anchors (else upper arm, else girdle),
// elbow = elbow anchor (else the forearm anchor, else the shoulder–wrist midpoint), wrist = mean wrist
// anchors (else the hand point).
inline ArmPoints world_points(const CuratedRobot& c, const kinematics::Data& data, Side side) {
  ArmPoints p;
  const std::string who = "curation of '" + c.curation.robot + "': " + std::string(side_prefix(side));
  if (has_group(c, Group::shoulder, side)) p.shoulder = mean_anchor(c, data, Group::shoulder, side);
  else if (has_group(c, Group::upper_arm, side)) p.shoulder = mean_anchor(c, data, Group::upper_arm, side);
  else if (has_group(c, Group::girdle, side)) p.shoulder = mean_anchor(c, data, Group::girdle, side);
  else throw InvalidArgument(who + "arm has no shoulder, upper-arm or girdle joint to place the shoulder point");
  p.wrist = has_group(c, Group::wrist, side) ? mean_anchor(c, data, Group::wrist, side) : hand_point_world(c, data, side);
  if (has_group(c, Group::elbow, side)) p.elbow = mean_anchor(c, data, Group::elbow, side);
  else if (has_group(c, Group::forearm, side)) p.elbow = mean_anchor(c, data, Group::forearm, side);
  else p.elbow = (p.shoulder + p.wrist) / 2;
  return p;
}

inline double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// +1 when increasing the elbow joint flexes the arm. The elbow is "straight" at q_s, the value that
// turns the reference forearm into line with the upper arm (projected on the plane normal to the elbow
// axis); the flexion side is the side of q_s with the larger range. An unlimited elbow flexes the way
// its reference is bent (+1 when straight).
inline double flexion_sign(const CuratedRobot& c, const kinematics::Data& reference, Side side) {
  const int e = c.slots[full_offset(Group::elbow, side)];
  const ArmPoints p = world_points(c, reference, side);
  const Eigen::Vector3d w = reference.axis.col(e);
  const Eigen::Vector3d u = p.elbow - p.shoulder, f = p.wrist - p.elbow;
  const Eigen::Vector3d up = u - w * w.dot(u), fp = f - w * w.dot(f);
  const kinematics::Joint& J = c.robot.model.joint(e);
  const double pi = ScalarTraits<double>::pi();
  if (up.norm() <= 1e-9 || fp.norm() <= 1e-9) return 1.0;
  // Signed rotation about w taking fp onto up.
  const double theta = std::atan2(w.dot(fp.cross(up)), fp.dot(up));
  if (!J.limited) return theta <= 0 ? 1.0 : -1.0;  // straightening by θ < 0 means the bend was positive
  double qs = J.reference + theta;
  // The representative of q_s (mod 2π) nearest the middle of the range.
  const double mid = (J.lower + J.upper) / 2;
  qs += 2 * pi * std::round((mid - qs) / (2 * pi));
  return J.upper - qs >= qs - J.lower ? 1.0 : -1.0;
}

}  // namespace detail

// How far one arm is from the rule, in radians (and metres for position_error).
struct AposeArmResidual {
  double upper_arm = 0;     // angle between shoulder→elbow and d
  double forearm = 0;       // angle between elbow→wrist and d
  double elbow_bend = 0;    // angle between shoulder→elbow and elbow→wrist
  double flexion_axis = 0;  // angle between the elbow's flexion axis and d × x̂ (palm rule); 0 without elbow
  double position_error = 0;  // largest IK target distance at the solution (0 when only evaluated)
  bool forearm_defined = true;  // false when the wrist point lies on the elbow (forearm and bend then 0)
  kinematics::IkStatus status = kinematics::IkStatus::converged;
  // The largest of the four angles.
  double worst() const { return std::max({upper_arm, forearm, elbow_bend, flexion_axis}); }
};

struct Apose {
  Eigen::VectorXd q;                   // every model joint
  std::array<AposeArmResidual, 2> arms;  // by Side
  std::array<ArmPoints, 2> points;       // canonical frame, at q
  bool within_limits = true;  // every solved (shoulder, upper-arm, elbow) joint within its limits
};

// The JOI of `side` in the canonical frame at configuration q.
inline ArmPoints arm_points(const CuratedRobot& c, const Eigen::VectorXd& q, Side side) {
  kinematics::Data data(c.robot.model);
  kinematics::fk(c.robot.model, data, q);
  ArmPoints p = detail::world_points(c, data, side);
  p.shoulder = c.rotation * p.shoulder;
  p.elbow = c.rotation * p.elbow;
  p.wrist = c.rotation * p.wrist;
  return p;
}

// The rule's residuals of configuration q (no solving).
inline Apose evaluate_apose(const CuratedRobot& c, const Eigen::VectorXd& q) {
  const kinematics::Model& model = c.robot.model;
  Apose a;
  a.q = q;
  kinematics::Data data(model), reference(model);
  kinematics::fk(model, data, q);
  kinematics::fk(model, reference, model.reference_configuration());
  for (Side side : {Side::left, Side::right}) {
    ArmPoints p = detail::world_points(c, data, side);
    p.shoulder = c.rotation * p.shoulder;
    p.elbow = c.rotation * p.elbow;
    p.wrist = c.rotation * p.wrist;
    a.points[int(side)] = p;
    const Eigen::Vector3d d = apose_direction(side);
    AposeArmResidual& r = a.arms[int(side)];
    r.upper_arm = detail::angle_between(p.elbow - p.shoulder, d);
    r.forearm_defined = (p.wrist - p.elbow).norm() > ScalarTraits<double>::dummy_precision();
    r.forearm = r.forearm_defined ? detail::angle_between(p.wrist - p.elbow, d) : 0.0;
    r.elbow_bend = r.forearm_defined ? detail::angle_between(p.elbow - p.shoulder, p.wrist - p.elbow) : 0.0;
    const int e = c.slots[full_offset(Group::elbow, side)];
    if (e >= 0) {
      const double s = detail::flexion_sign(c, reference, side);
      r.flexion_axis = detail::angle_between(s * (c.rotation * data.axis.col(e)), apose_flexion_axis(side));
    }
  }
  for (Side side : {Side::left, Side::right})
    for (Group g : {Group::shoulder, Group::upper_arm, Group::elbow})
      for (int j : detail::group_joints(c, g, side))
        if (!model.joint(j).within_limits(q[j])) a.within_limits = false;
  return a;
}

struct AposeOptions {
  double flexion_weight = 0.25;  // weight of the palm-rule target relative to the elbow and wrist points
  int restarts = 24;             // random starts tried when the reference start does not reach the rule
  std::uint64_t seed = 20260101;
  double tolerance = 1e-9;       // metres (model length units)
};

// The A-pose of the curated robot (see the file comment), starting from c.apose for the frozen joints
// and from the reference for the solved ones. Throws InvalidArgument when an arm has no shoulder point.
inline Apose solve_apose(const CuratedRobot& c, const AposeOptions& options = {}) {
  const kinematics::Model& model = c.robot.model;
  const int n = model.num_joints();
  kinematics::Data reference(model);
  kinematics::fk(model, reference, model.reference_configuration());

  // Variables: shoulder, upper arm, elbow of both arms; every other joint frozen at its start value.
  Eigen::VectorXd start = c.apose;
  std::vector<char> variable(n, 0);
  for (Side side : {Side::left, Side::right})
    for (Group g : {Group::shoulder, Group::upper_arm, Group::elbow})
      for (int j : detail::group_joints(c, g, side)) {
        variable[j] = 1;
        start[j] = model.joint(j).reference;
      }
  std::vector<kinematics::Joint> joints = model.joints();
  for (int j = 0; j < n; ++j) {
    // A zero-width range on a solved joint is an exporter's placeholder (THEMIS writes 0 0 on every
    // arm joint), not a locked joint: it is solved as unlimited, and reported by within_limits.
    if (variable[j] && joints[j].limited && joints[j].lower == joints[j].upper) joints[j].limited = false;
    if (!variable[j]) {
      joints[j].limited = true;
      joints[j].lower = joints[j].upper = start[j];
    }
  }
  std::array<double, 2> sign{1.0, 1.0};
  for (Side side : {Side::left, Side::right})
    if (detail::has_group(c, Group::elbow, side)) sign[int(side)] = detail::flexion_sign(c, reference, side);

  const Eigen::Matrix3d Rt = c.rotation.transpose();  // canonical → file world
  kinematics::IkOptions ik_options;
  ik_options.tolerance = options.tolerance;
  ik_options.max_iterations = 300;

  // One solve from q: the targets depend on the shoulder point, which moves with the shoulder joints,
  // so targets are rebuilt around the current shoulder point until it stops moving.
  auto solve_from = [&](Eigen::VectorXd q, double& cost, double& error) {
    kinematics::Data data(model);
    for (int outer = 0; outer < 12; ++outer) {
      kinematics::fk(model, data, q);
      std::vector<kinematics::Frame> frames;
      std::vector<kinematics::IkTarget> targets;
      auto add = [&](int carrier, const Eigen::Vector3d& world, const Eigen::Vector3d& target, double weight) {
        const SE3Tpl<double> g = data.joint_motion(carrier);
        kinematics::Frame f;
        f.name = "apose_point";
        f.joint = carrier;
        f.pose.R.setIdentity();
        f.pose.p = g.R.transpose() * (world - g.p);
        frames.push_back(f);
        targets.push_back({int(frames.size()) - 1, target, weight});
      };
      for (Side side : {Side::left, Side::right}) {
        const ArmPoints p = detail::world_points(c, data, side);
        const Eigen::Vector3d d = Rt * apose_direction(side);
        const double Lu = (p.elbow - p.shoulder).norm(), Lf = (p.wrist - p.elbow).norm();
        const int e = c.slots[full_offset(Group::elbow, side)];
        const Eigen::Vector3d elbow_target = p.shoulder + Lu * d;
        if (e >= 0) {
          add(e, p.elbow, elbow_target, 1.0);
          add(e, p.elbow + Lu * sign[int(side)] * data.axis.col(e), elbow_target + Lu * (Rt * apose_flexion_axis(side)),
              options.flexion_weight);
        }
        // The wrist point is rigid with the deepest joint among those that place it (wrist joints are frozen).
        int carrier = -1;
        const std::vector<int> wrist = detail::group_joints(c, Group::wrist, side);
        if (!wrist.empty()) carrier = *std::max_element(wrist.begin(), wrist.end());
        else carrier = c.robot.bodies[c.hand_body[int(side)]].carrier;
        // A hand point on the elbow axis (no forearm length) gives the forearm no direction to aim.
        if (carrier >= 0 && Lf > options.tolerance) add(carrier, p.wrist, p.shoulder + (Lu + Lf) * d, 1.0);
      }
      const kinematics::Model augmented(joints, frames);
      kinematics::Data work(augmented);
      const Eigen::Vector3d before_l = detail::world_points(c, data, Side::left).shoulder;
      const Eigen::Vector3d before_r = detail::world_points(c, data, Side::right).shoulder;
      const kinematics::IkResult r = kinematics::ik(augmented, work, targets, q, ik_options);
      cost = r.cost;
      error = r.max_error;
      kinematics::fk(model, data, q);
      const double moved = std::max((detail::world_points(c, data, Side::left).shoulder - before_l).norm(),
                                    (detail::world_points(c, data, Side::right).shoulder - before_r).norm());
      if (moved <= options.tolerance) break;
    }
    return q;
  };

  double best_cost = 0, best_error = 0;
  Eigen::VectorXd best = solve_from(start, best_cost, best_error);
  Rng rng(options.seed);
  for (int k = 0; k < options.restarts && best_error > 10 * options.tolerance; ++k) {
    Eigen::VectorXd q = start;
    for (int j = 0; j < n; ++j) {
      if (!variable[j]) continue;
      const kinematics::Joint& J = joints[j];
      const double lo = J.limited ? J.lower : J.reference - ScalarTraits<double>::pi();
      const double hi = J.limited ? J.upper : J.reference + ScalarTraits<double>::pi();
      q[j] = rng.uniform(lo, hi);
    }
    double cost = 0, error = 0;
    Eigen::VectorXd candidate = solve_from(q, cost, error);
    if (cost < best_cost * (1 - 1e-9)) {
      best = candidate;
      best_cost = cost;
      best_error = error;
    }
  }
  Apose a = evaluate_apose(c, best);
  for (AposeArmResidual& r : a.arms) {
    r.position_error = best_error;
    r.status = best_error <= 10 * options.tolerance ? kinematics::IkStatus::converged : kinematics::IkStatus::stalled_at_limits;
  }
  return a;
}

// The curation's <pose> entries for configuration q: every solved (shoulder, upper-arm, elbow) joint.
inline std::vector<std::pair<std::string, double>> apose_entries(const CuratedRobot& c, const Eigen::VectorXd& q) {
  std::vector<std::pair<std::string, double>> pose;
  for (Side side : {Side::left, Side::right})
    for (Group g : {Group::shoulder, Group::upper_arm, Group::elbow})
      for (int j : detail::group_joints(c, g, side)) pose.emplace_back(c.robot.model.joint(j).name, q[j]);
  return pose;
}

}  // namespace lego::design
