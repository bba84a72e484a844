#pragma once
// Mirroring across the sagittal plane y = 0 (paper App. B.3): the left arm of every decoded design
// is the reflection of its right arm. A screw slot reflects by negating the y of ω and of q; a DH
// slot by negating θ and α (exact relative to a reflected attachment frame: see dh_features.hpp).
// The reflections themselves are in design/detail/reflection.hpp; this header adds how far a robot's
// arms are from each other's mirror image.
#include <algorithm>

#include <Eigen/Core>

#include "lego/core/types.hpp"
#include "lego/design/detail/reflection.hpp"
#include "lego/design/screw_features.hpp"

namespace lego::design {

// How far a robot's real left arm is from the mirror image of its right arm: the largest distance
// (metres) between the left shoulder, elbow and wrist points and the mirrored right ones, at the A-pose.
template <class S>
S arm_asymmetry(const ScrewFeaturesTpl<S>& f) {
  S worst = 0;
  for (Group g : {Group::shoulder, Group::elbow, Group::wrist})
    worst = std::max(worst, S((group_point(f, g, Side::left) - mirror_point(group_point(f, g, Side::right))).norm()));
  return worst * f.scale;
}

// The A-pose with every curated left-arm joint set to mirror its right twin (same group, same
// index), so that the left arm is posed as the mirror image of the right one whatever the two A-pose
// solutions did. Joint by joint down the chain, once the joints above are mirrored: a twin whose
// axis is then the reflected right axis turns by the negated angle (mirror_angle), one whose axis is
// reversed by the same angle. False (q untouched) when the arms' groups differ in joint count.
template <class S>
bool mirror_left_pose(const CuratedRobotTpl<S>& r, VectorX<S>& q) {
  constexpr int shift = half_slots - half_offset(Group::girdle);  // right slot → left slot
  for (int s = full_offset(Group::girdle, Side::right); s < full_slots; ++s)
    if ((r.slots[s] < 0) != (r.slots[s - shift] < 0)) return false;
  const kinematics::ModelTpl<S>& m = r.robot.model;
  kinematics::DataTpl<S> right(m), left(m);
  kinematics::fk(m, right, r.apose);
  VectorX<S> p = r.apose;
  for (int s = full_offset(Group::girdle, Side::right); s < full_slots; ++s) {
    const int jr = r.slots[s], jl = r.slots[s - shift];
    if (jr < 0) continue;
    kinematics::fk(m, left, p);  // the left axis depends only on the joints above it, already set
    const S same = (r.rotation * left.axis.col(jl)).dot(mirror_point(r.rotation * right.axis.col(jr)));
    const S angle = r.apose[jr] - m.joint(jr).reference;
    p[jl] = m.joint(jl).reference + (same > S(0) ? mirror_angle(angle) : angle);
  }
  q = p;
  return true;
}

// The structural asymmetry of a robot: arm_asymmetry() with the left arm posed by mirror_left_pose(),
// so only the geometry of the two arms differs (metres); negative when the arms' joint counts differ.
template <class S>
S structural_asymmetry(const CuratedRobotTpl<S>& r) {
  CuratedRobotTpl<S> mirrored = r;
  if (!mirror_left_pose(r, mirrored.apose)) return S(-1);
  return arm_asymmetry(encode_screw(mirrored));
}

}  // namespace lego::design
