#pragma once
// The screw features of a curated robot (paper §IV-B, App. B.1, C.1, C.3): every slot's world
// (ω, q) at the A-pose, in the canonical frame (x forward, y left, z up), base-relative and divided
// by the shoulder-to-base distance; missing slots padded (ω = 0) and imputed (q from the group mean,
// else from the nearest ancestor group, else the base; an empty wrist from the hand point). See
// docs/design.md for each choice and its reason.
#include <array>
#include <string>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/design/detail/curated_robot.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"

namespace lego::design {

// Below this axis norm a slot counts as missing at extraction (App. C.3).
inline constexpr double extraction_threshold = 1e-2;

template <class Scalar> using ScrewVectorTpl = Eigen::Matrix<Scalar, screw_features, 1>;  // 120: torso, neck, right arm
template <class Scalar> using FullScrewVectorTpl = Eigen::Matrix<Scalar, full_slots * screw_values_per_slot, 1>;  // 180
using ScrewVector = ScrewVectorTpl<double>;
using FullScrewVector = FullScrewVectorTpl<double>;

// A curated robot's slots at its A-pose, normalised. q_canonical (m) = base + scale · q.
template <class Scalar>
struct ScrewFeaturesTpl {
  using Slots = Eigen::Matrix<Scalar, 6, full_slots>;
  // Column s = full-layout slot s: (ωx, ωy, ωz, qx, qy, qz); ω = 0 for a missing slot, q imputed.
  Slots slots = Slots::Zero();
  std::array<bool, full_slots> valid{};  // the slot holds a curated joint
  // The hand point per Side (hand body origin, or the curation's hand_point on it): the virtual wrist, the TCP.
  std::array<Vector3<Scalar>, 2> hand{Vector3<Scalar>::Zero(), Vector3<Scalar>::Zero()};
  Vector3<Scalar> base = Vector3<Scalar>::Zero();  // base body origin in the canonical frame (m)
  Scalar scale = 1;                                // shoulder-to-base distance (m)
};
using ScrewFeatures = ScrewFeaturesTpl<double>;

// The point of interest of group g on `side`: the mean q of its slots (imputed slots included, so
// a partly empty group keeps the mean of its joints and an empty one its inherited point).
template <class S>
Vector3<S> group_point(const ScrewFeaturesTpl<S>& f, Group g, Side side = Side::right) {
  const int first = full_offset(g, side), n = slot_count(g);
  Vector3<S> p = Vector3<S>::Zero();
  for (int s = first; s < first + n; ++s) p += f.slots.col(s).template tail<3>() / S(n);
  return p;
}

// A normalised position back in metres, in the canonical frame.
template <class S, class D>
Vector3<S> denormalise(const ScrewFeaturesTpl<S>& f, const Eigen::MatrixBase<D>& q_normalised) {
  const Vector3<S> q = q_normalised;
  return f.base + f.scale * q;
}

// The screw features of `robot` at its A-pose. Throws InvalidArgument if a curated joint is not
// revolute or if the shoulders' midpoint coincides with the base (no scale).
template <class S>
ScrewFeaturesTpl<S> encode_screw(const CuratedRobotTpl<S>& robot) {
  const kinematics::ModelTpl<S>& model = robot.robot.model;
  kinematics::DataTpl<S> data(model);
  kinematics::fk(model, data, robot.apose);
  const Matrix3<S>& R = robot.rotation;
  ScrewFeaturesTpl<S> f;
  f.base = robot.base_point(data);
  for (Side side : {Side::left, Side::right}) {  // the hand point: curation's hand_point on the hand body
    const SE3Tpl<S>& H = data.frame_pose[robot.robot.bodies[robot.hand_body[int(side)]].frame];
    const Vector3<S> hand_point = robot.curation.arms[int(side)].hand_point.template cast<S>();
    f.hand[int(side)] = R * H.act(hand_point) - f.base;
  }

  // Pass 1, in metres (base-relative): the curated joints.
  for (int s = 0; s < full_slots; ++s) {
    const int j = robot.slots[s];
    if (j < 0) continue;
    if (model.joint(j).type != kinematics::JointType::revolute)
      throw InvalidArgument("curation of '" + robot.curation.robot + "': joint '" + model.joint(j).name +
                            "' is not revolute (the screw representation holds revolute joints only)");
    const Vector3<S> w = R * data.axis.col(j);
    if (w.norm() < S(extraction_threshold)) continue;
    f.slots.col(s) << w, R * data.anchor.col(j) - f.base;
    f.valid[s] = true;
  }
  // Pass 2: impute group by group in chain order, so a parent group is complete before its children.
  for (int k = 0; k < num_group_kinds; ++k) {
    const Group g = Group(k);
    for (Side side : {Side::left, Side::right}) {
      if (!is_arm_group(g) && side == Side::left) continue;
      const int first = full_offset(g, side), n = slot_count(g);
      Vector3<S> fill = Vector3<S>::Zero();
      int count = 0;
      for (int s = first; s < first + n; ++s)
        if (f.valid[s]) fill += f.slots.col(s).template tail<3>(), ++count;
      if (count > 0) fill /= S(count);
      else if (g == Group::wrist) fill = f.hand[int(side)];              // the virtual wrist
      else if (g != Group::torso) fill = group_point(f, parent_group(g), side);
      // (an empty torso inherits the base: zero)
      for (int s = first; s < first + n; ++s)
        if (!f.valid[s]) f.slots.col(s) << S(0), S(0), S(0), fill;
    }
  }
  // Normalise by the distance from the base to the shoulders' midpoint.
  const Vector3<S> mid = S(0.5) * (group_point(f, Group::shoulder, Side::left) + group_point(f, Group::shoulder, Side::right));
  f.scale = mid.norm();
  if (!(f.scale > S(1e-6)))
    throw InvalidArgument("curation of '" + robot.curation.robot +
                          "': the shoulders' midpoint coincides with the base, so there is no scale (expected a distance > 1 µm)");
  f.slots.template bottomRows<3>() /= f.scale;
  for (Vector3<S>& h : f.hand) h /= f.scale;
  return f;
}

// The 180-D vector: the 30 full-layout slots in order, each (ωx ωy ωz qx qy qz).
template <class S>
FullScrewVectorTpl<S> full_vector(const ScrewFeaturesTpl<S>& f) {
  return Eigen::Map<const FullScrewVectorTpl<S>>(f.slots.data());
}

// The 120-D vector of the paper: torso, neck and the right arm (half-layout order).
template <class S>
ScrewVectorTpl<S> half_vector(const ScrewFeaturesTpl<S>& f) {
  ScrewVectorTpl<S> x;
  for (int h = 0; h < half_slots; ++h) x.template segment<6>(6 * h) = f.slots.col(full_of_half(h));
  return x;
}

}  // namespace lego::design
