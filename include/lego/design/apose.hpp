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
#include "lego/design/detail/curated_robot.hpp"
#include "lego/kinematics/ik.hpp"

namespace lego::design {

inline constexpr double apose_abduction_deg = 30.0;

// Canonical-frame direction of the upper arm and forearm of `side` in the A-pose.
template <class S = double>
Vector3<S> apose_direction(Side side) {
  using std::cos;
  using std::sin;
  const S a = deg2rad(S(apose_abduction_deg));
  return {S(0), side == Side::left ? S(sin(a)) : S(-sin(a)), S(-cos(a))};
}

// Canonical-frame elbow flexion axis of the A-pose: flexing about it moves the hand forward.
template <class S = double>
Vector3<S> apose_flexion_axis(Side side) { return apose_direction<S>(side).cross(Vector3<S>::UnitX()); }

// Points of interest of one arm, in the canonical frame.
template <class Scalar>
struct ArmPointsTpl {
  Vector3<Scalar> shoulder, elbow, wrist;
};
using ArmPoints = ArmPointsTpl<double>;

namespace detail {

template <class S>
Vector3<S> mean_anchor(const CuratedRobotTpl<S>& c, const kinematics::DataTpl<S>& data, Group g, Side side) {
  Vector3<S> sum = Vector3<S>::Zero();
  int n = 0;
  for (int k = 0; k < slot_count(g); ++k) {
    const int j = c.slots[full_offset(g, side) + k];
    if (j < 0) continue;
    sum += data.anchor.col(j);
    ++n;
  }
  return n ? Vector3<S>(sum / S(n)) : Vector3<S>::Constant(S(std::nan("")));
}

template <class S>
bool has_group(const CuratedRobotTpl<S>& c, Group g, Side side) {
  return c.slots[full_offset(g, side)] >= 0;
}

// The joints of group g on `side` (in slot order).
template <class S>
std::vector<int> group_joints(const CuratedRobotTpl<S>& c, Group g, Side side) {
  std::vector<int> joints;
  for (int k = 0; k < slot_count(g); ++k)
    if (c.slots[full_offset(g, side) + k] >= 0) joints.push_back(c.slots[full_offset(g, side) + k]);
  return joints;
}

// World hand point (hand body origin, or the curation's hand_point on it) after fk().
template <class S>
Vector3<S> hand_point_world(const CuratedRobotTpl<S>& c, const kinematics::DataTpl<S>& data, Side side) {
  const int f = c.robot.bodies[c.hand_body[int(side)]].frame;
  const Vector3<S> hand_point = c.curation.arms[int(side)].hand_point.template cast<S>();
  return data.frame_pose[f].R * hand_point + data.frame_pose[f].p;
}

// World points of interest after fk(): shoulder = mean shoulder anchors (else upper arm, else girdle),
// elbow = elbow anchor (else the forearm anchor, else the shoulder–wrist midpoint), wrist = mean wrist
// anchors (else the hand point).
template <class S>
ArmPointsTpl<S> world_points(const CuratedRobotTpl<S>& c, const kinematics::DataTpl<S>& data, Side side) {
  ArmPointsTpl<S> p;
  const std::string who = "curation of '" + c.curation.robot + "': " + std::string(side_prefix(side));
  if (has_group(c, Group::shoulder, side)) p.shoulder = mean_anchor(c, data, Group::shoulder, side);
  else if (has_group(c, Group::upper_arm, side)) p.shoulder = mean_anchor(c, data, Group::upper_arm, side);
  else if (has_group(c, Group::girdle, side)) p.shoulder = mean_anchor(c, data, Group::girdle, side);
  else throw InvalidArgument(who + "arm has no shoulder, upper-arm or girdle joint to place the shoulder point");
  p.wrist = has_group(c, Group::wrist, side) ? mean_anchor(c, data, Group::wrist, side) : hand_point_world(c, data, side);
  if (has_group(c, Group::elbow, side)) p.elbow = mean_anchor(c, data, Group::elbow, side);
  else if (has_group(c, Group::forearm, side)) p.elbow = mean_anchor(c, data, Group::forearm, side);
  else p.elbow = (p.shoulder + p.wrist) / S(2);
  return p;
}

template <class S>
S angle_between(const Vector3<S>& a, const Vector3<S>& b) {
  using std::atan2;
  return atan2(a.cross(b).norm(), a.dot(b));
}

// +1 when increasing the elbow joint flexes the arm. The elbow is "straight" at q_s, the value that
// turns the reference forearm into line with the upper arm (projected on the plane normal to the elbow
// axis); the flexion side is the side of q_s with the larger range. An unlimited elbow flexes the way
// its reference is bent (+1 when straight).
template <class S>
S flexion_sign(const CuratedRobotTpl<S>& c, const kinematics::DataTpl<S>& reference, Side side) {
  using std::atan2;
  using std::round;
  const int e = c.slots[full_offset(Group::elbow, side)];
  const ArmPointsTpl<S> p = world_points(c, reference, side);
  const Vector3<S> w = reference.axis.col(e);
  const Vector3<S> u = p.elbow - p.shoulder, f = p.wrist - p.elbow;
  const Vector3<S> up = u - w * w.dot(u), fp = f - w * w.dot(f);
  const kinematics::JointTpl<S>& J = c.robot.model.joint(e);
  const S pi = ScalarTraits<S>::pi();
  if (up.norm() <= S(1e-9) || fp.norm() <= S(1e-9)) return S(1);
  // Signed rotation about w taking fp onto up.
  const S theta = atan2(w.dot(fp.cross(up)), fp.dot(up));
  if (!J.limited) return theta <= S(0) ? S(1) : S(-1);  // straightening by θ < 0 means the bend was positive
  S qs = J.reference + theta;
  // The representative of q_s (mod 2π) nearest the middle of the range.
  const S mid = (J.lower + J.upper) / S(2);
  qs += S(2) * pi * round((mid - qs) / (S(2) * pi));
  return J.upper - qs >= qs - J.lower ? S(1) : S(-1);
}

}  // namespace detail

// How far one arm is from the rule, in radians (and metres for position_error).
template <class Scalar>
struct AposeArmResidualTpl {
  Scalar upper_arm = 0;     // angle between shoulder→elbow and d
  Scalar forearm = 0;       // angle between elbow→wrist and d
  Scalar elbow_bend = 0;    // angle between shoulder→elbow and elbow→wrist
  Scalar flexion_axis = 0;  // angle between the elbow's flexion axis and d × x̂ (palm rule); 0 without elbow
  Scalar position_error = 0;  // largest IK target distance at the solution (0 when only evaluated)
  bool forearm_defined = true;  // false when the wrist point lies on the elbow (forearm and bend then 0)
  kinematics::IkStatus status = kinematics::IkStatus::converged;
  // The largest of the four angles.
  Scalar worst() const { return std::max({upper_arm, forearm, elbow_bend, flexion_axis}); }
};
using AposeArmResidual = AposeArmResidualTpl<double>;

template <class Scalar>
struct AposeTpl {
  VectorX<Scalar> q;                             // every model joint
  std::array<AposeArmResidualTpl<Scalar>, 2> arms;  // by Side
  std::array<ArmPointsTpl<Scalar>, 2> points;       // canonical frame, at q
  bool within_limits = true;  // every solved (shoulder, upper-arm, elbow) joint within its limits
};
using Apose = AposeTpl<double>;

// The JOI of `side` in the canonical frame at configuration q.
template <class S, class D>
ArmPointsTpl<S> arm_points(const CuratedRobotTpl<S>& c, const Eigen::MatrixBase<D>& q, Side side) {
  kinematics::DataTpl<S> data(c.robot.model);
  kinematics::fk(c.robot.model, data, q);
  ArmPointsTpl<S> p = detail::world_points(c, data, side);
  p.shoulder = c.rotation * p.shoulder;
  p.elbow = c.rotation * p.elbow;
  p.wrist = c.rotation * p.wrist;
  return p;
}

// The rule's residuals of configuration q (no solving).
template <class S, class D>
AposeTpl<S> evaluate_apose(const CuratedRobotTpl<S>& c, const Eigen::MatrixBase<D>& q) {
  const kinematics::ModelTpl<S>& model = c.robot.model;
  AposeTpl<S> a;
  a.q = q;
  kinematics::DataTpl<S> data(model), reference(model);
  kinematics::fk(model, data, a.q);
  kinematics::fk(model, reference, model.reference_configuration());
  for (Side side : {Side::left, Side::right}) {
    ArmPointsTpl<S> p = detail::world_points(c, data, side);
    p.shoulder = c.rotation * p.shoulder;
    p.elbow = c.rotation * p.elbow;
    p.wrist = c.rotation * p.wrist;
    a.points[int(side)] = p;
    const Vector3<S> d = apose_direction<S>(side);
    AposeArmResidualTpl<S>& r = a.arms[int(side)];
    const Vector3<S> upper = p.elbow - p.shoulder, fore = p.wrist - p.elbow;
    r.upper_arm = detail::angle_between(upper, d);
    r.forearm_defined = fore.norm() > ScalarTraits<S>::dummy_precision();
    r.forearm = r.forearm_defined ? detail::angle_between(fore, d) : S(0);
    r.elbow_bend = r.forearm_defined ? detail::angle_between(upper, fore) : S(0);
    const int e = c.slots[full_offset(Group::elbow, side)];
    if (e >= 0) {
      const S s = detail::flexion_sign(c, reference, side);
      const Vector3<S> flexion = s * (c.rotation * data.axis.col(e));
      r.flexion_axis = detail::angle_between(flexion, apose_flexion_axis<S>(side));
    }
  }
  for (Side side : {Side::left, Side::right})
    for (Group g : {Group::shoulder, Group::upper_arm, Group::elbow})
      for (int j : detail::group_joints(c, g, side))
        if (!model.joint(j).within_limits(a.q[j])) a.within_limits = false;
  return a;
}

template <class Scalar>
struct AposeOptionsTpl {
  Scalar flexion_weight = Scalar(0.25);  // weight of the palm-rule target relative to the elbow and wrist points
  int restarts = 24;                     // random starts tried when the reference start does not reach the rule
  std::uint64_t seed = 20260101;
  Scalar tolerance = Scalar(1e-9);       // metres (model length units)
};
using AposeOptions = AposeOptionsTpl<double>;

// The A-pose of the curated robot (see the file comment), starting from c.apose for the frozen joints
// and from the reference for the solved ones. Throws InvalidArgument when an arm has no shoulder point.
template <class S>
AposeTpl<S> solve_apose(const CuratedRobotTpl<S>& c, const AposeOptionsTpl<S>& options = {}) {
  const kinematics::ModelTpl<S>& model = c.robot.model;
  const int n = model.num_joints();
  kinematics::DataTpl<S> reference(model);
  kinematics::fk(model, reference, model.reference_configuration());

  // Variables: shoulder, upper arm, elbow of both arms; every other joint frozen at its start value.
  VectorX<S> start = c.apose;
  std::vector<char> variable(n, 0);
  for (Side side : {Side::left, Side::right})
    for (Group g : {Group::shoulder, Group::upper_arm, Group::elbow})
      for (int j : detail::group_joints(c, g, side)) {
        variable[j] = 1;
        start[j] = model.joint(j).reference;
      }
  std::vector<kinematics::JointTpl<S>> joints = model.joints();
  for (int j = 0; j < n; ++j) {
    // A zero-width range on a solved joint is an exporter's placeholder (THEMIS writes 0 0 on every
    // arm joint), not a locked joint: it is solved as unlimited, and reported by within_limits.
    if (variable[j] && joints[j].limited && joints[j].lower == joints[j].upper) joints[j].limited = false;
    if (!variable[j]) {
      joints[j].limited = true;
      joints[j].lower = joints[j].upper = start[j];
    }
  }
  std::array<S, 2> sign{S(1), S(1)};
  for (Side side : {Side::left, Side::right})
    if (detail::has_group(c, Group::elbow, side)) sign[int(side)] = detail::flexion_sign(c, reference, side);

  const Matrix3<S> Rt = c.rotation.transpose();  // canonical → file world
  kinematics::IkOptionsTpl<S> ik_options;
  ik_options.tolerance = options.tolerance;
  ik_options.max_iterations = 300;

  // One solve from q: the targets depend on the shoulder point, which moves with the shoulder joints,
  // so targets are rebuilt around the current shoulder point until it stops moving.
  auto solve_from = [&](VectorX<S> q, S& cost, S& error) {
    kinematics::DataTpl<S> data(model);
    for (int outer = 0; outer < 12; ++outer) {
      kinematics::fk(model, data, q);
      std::vector<kinematics::FrameTpl<S>> frames;
      std::vector<kinematics::IkTargetTpl<S>> targets;
      auto add = [&](int carrier, const Vector3<S>& world, const Vector3<S>& target, S weight) {
        const SE3Tpl<S> g = data.joint_motion(carrier);
        kinematics::FrameTpl<S> f;
        f.name = "apose_point";
        f.joint = carrier;
        f.pose.R.setIdentity();
        f.pose.p = g.R.transpose() * (world - g.p);
        frames.push_back(f);
        targets.push_back({int(frames.size()) - 1, target, weight});
      };
      for (Side side : {Side::left, Side::right}) {
        const ArmPointsTpl<S> p = detail::world_points(c, data, side);
        const Vector3<S> d = Rt * apose_direction<S>(side);
        const S Lu = (p.elbow - p.shoulder).norm(), Lf = (p.wrist - p.elbow).norm();
        const int e = c.slots[full_offset(Group::elbow, side)];
        const Vector3<S> elbow_target = p.shoulder + Lu * d;
        if (e >= 0) {
          add(e, p.elbow, elbow_target, S(1));
          add(e, p.elbow + Lu * sign[int(side)] * data.axis.col(e), elbow_target + Lu * (Rt * apose_flexion_axis<S>(side)),
              options.flexion_weight);
        }
        // The wrist point is rigid with the deepest joint among those that place it (wrist joints are frozen).
        int carrier = -1;
        const std::vector<int> wrist = detail::group_joints(c, Group::wrist, side);
        if (!wrist.empty()) carrier = *std::max_element(wrist.begin(), wrist.end());
        else carrier = c.robot.bodies[c.hand_body[int(side)]].carrier;
        // A hand point on the elbow axis (no forearm length) gives the forearm no direction to aim.
        if (carrier >= 0 && Lf > options.tolerance) add(carrier, p.wrist, p.shoulder + (Lu + Lf) * d, S(1));
      }
      const kinematics::ModelTpl<S> augmented(joints, frames);
      kinematics::DataTpl<S> work(augmented);
      const Vector3<S> before_l = detail::world_points(c, data, Side::left).shoulder;
      const Vector3<S> before_r = detail::world_points(c, data, Side::right).shoulder;
      const kinematics::IkResultTpl<S> r = kinematics::ik(augmented, work, targets, q, ik_options);
      cost = r.cost;
      error = r.max_error;
      kinematics::fk(model, data, q);
      const S moved = std::max(S((detail::world_points(c, data, Side::left).shoulder - before_l).norm()),
                               S((detail::world_points(c, data, Side::right).shoulder - before_r).norm()));
      if (moved <= options.tolerance) break;
    }
    return q;
  };

  S best_cost = 0, best_error = 0;
  VectorX<S> best = solve_from(start, best_cost, best_error);
  Rng rng(options.seed);
  for (int k = 0; k < options.restarts && best_error > S(10) * options.tolerance; ++k) {
    VectorX<S> q = start;
    for (int j = 0; j < n; ++j) {
      if (!variable[j]) continue;
      const kinematics::JointTpl<S>& J = joints[j];
      const S lo = J.limited ? J.lower : J.reference - ScalarTraits<S>::pi();
      const S hi = J.limited ? J.upper : J.reference + ScalarTraits<S>::pi();
      q[j] = S(rng.uniform(double(lo), double(hi)));
    }
    S cost = 0, error = 0;
    VectorX<S> candidate = solve_from(q, cost, error);
    if (cost < best_cost * S(1 - 1e-9)) {
      best = candidate;
      best_cost = cost;
      best_error = error;
    }
  }
  AposeTpl<S> a = evaluate_apose(c, best);
  for (AposeArmResidualTpl<S>& r : a.arms) {
    r.position_error = best_error;
    r.status = best_error <= S(10) * options.tolerance ? kinematics::IkStatus::converged : kinematics::IkStatus::stalled_at_limits;
  }
  return a;
}

// The curation's <pose> entries for configuration q: every solved (shoulder, upper-arm, elbow) joint.
template <class S, class D>
std::vector<std::pair<std::string, double>> apose_entries(const CuratedRobotTpl<S>& c, const Eigen::MatrixBase<D>& q) {
  std::vector<std::pair<std::string, double>> pose;
  for (Side side : {Side::left, Side::right})
    for (Group g : {Group::shoulder, Group::upper_arm, Group::elbow})
      for (int j : detail::group_joints(c, g, side)) pose.emplace_back(c.robot.model.joint(j).name, double(q[j]));
  return pose;
}

}  // namespace lego::design
