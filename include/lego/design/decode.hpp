#pragma once
// A 120-D screw design vector → the kinematics::Model of a full, mirrored upper body (paper §IV-E,
// App. B.3, C.3): slots with ‖ω‖ ≥ 0.5 become joints (axis renormalised), the others are dropped;
// the chain is rebuilt from the taxonomy (torso from the base; neck and both arms after the last
// active torso joint; each arm girdle → shoulder → upper arm → elbow → forearm → wrist); the left
// arm is the reflection of the right; the joints of interest are frames named as design::joi_frames.
// The A-pose is the reference configuration (q = 0) and every joint gets the default range.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/types.hpp"
#include "lego/design/detail/reflection.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/kinematics/model.hpp"

namespace lego::design {

// A decoded slot is a joint when its axis norm reaches this (activation threshold ε, App. C.3).
inline constexpr double activation_threshold = 0.5;

// Every decoded joint may move ±150° about the A-pose (decoded designs carry no limits; why this
// range: docs/design.md).
template <class S = double>
S default_joint_range() { return deg2rad(S(150.0)); }

// A decoded design: the mirrored full upper body and where its joints came from.
template <class Scalar>
struct DecodedDesignTpl {
  kinematics::ModelTpl<Scalar> model;
  std::array<int, full_slots> joint_of_slot{};  // full-layout slot → model joint, -1 = inactive
  int n_tot = 0;                                // active joints of the mirrored body
};
using DecodedDesign = DecodedDesignTpl<double>;

// The name of the joint decoded from full-layout slot s: "torso_0", "neck_1", "l_shoulder_2", "r_wrist_0".
inline std::string slot_name(int s) {
  const Group g = full_group(s);
  const std::string prefix = is_arm_group(g) ? std::string(side_prefix(full_side(s))) : std::string();
  return prefix + std::string(group_name(g)) + "_" + std::to_string(s - full_offset(g, full_side(s)));
}

// The full body to build, slot by slot, in normalised canonical coordinates at the A-pose.
template <class Scalar>
struct BodySlotsTpl {
  using Columns = Eigen::Matrix<Scalar, 3, full_slots>;
  std::array<bool, full_slots> active{};
  Columns axis = Columns::Zero();    // unit where active
  Columns anchor = Columns::Zero();
  std::array<Vector3<Scalar>, 6> joi{};  // positions, in design::joi_frames order
};
using BodySlots = BodySlotsTpl<double>;

// Index into design::joi_frames of group g (shoulder, elbow or wrist) on `side`.
constexpr int joi_index(Group g, Side side) {
  return (side == Side::left ? 0 : 3) + (g == Group::shoulder ? 0 : g == Group::elbow ? 1 : 2);
}

// The model of `body`: active slots chained by the taxonomy, JOI frames carried by the last active
// joint at or before their group (else the last active torso joint, else the base).
template <class S>
DecodedDesignTpl<S> build_upper_body(const BodySlotsTpl<S>& body) {
  DecodedDesignTpl<S> out;
  out.joint_of_slot.fill(-1);
  std::vector<kinematics::JointTpl<S>> joints;
  joints.reserve(full_slots);
  const S range = default_joint_range<S>();
  auto add = [&](int s, int parent) {
    kinematics::JointTpl<S> J;
    J.name = slot_name(s);
    J.parent = parent;
    J.axis = body.axis.col(s);
    J.anchor = body.anchor.col(s);
    J.limited = true;
    J.lower = -range;
    J.upper = range;
    joints.push_back(std::move(J));
    out.joint_of_slot[s] = int(joints.size()) - 1;
    return out.joint_of_slot[s];
  };
  int torso_tip = -1;
  const int neck = half_offset(Group::neck);
  for (int s = 0; s < neck; ++s)
    if (body.active[s]) torso_tip = add(s, torso_tip);
  for (int s = neck, tip = torso_tip; s < half_offset(Group::girdle); ++s)
    if (body.active[s]) tip = add(s, tip);
  std::vector<kinematics::FrameTpl<S>> frames;
  frames.reserve(joi_frames.size());
  for (Side side : {Side::left, Side::right}) {
    int tip = torso_tip;
    std::array<int, num_group_kinds> carrier{};
    for (int k = int(Group::girdle); k <= int(Group::wrist); ++k) {
      const int first = full_offset(Group(k), side);
      for (int s = first; s < first + slot_count(Group(k)); ++s)
        if (body.active[s]) tip = add(s, tip);
      carrier[k] = tip;
    }
    for (Group g : {Group::shoulder, Group::elbow, Group::wrist}) {
      const int i = joi_index(g, side);
      frames.push_back({std::string(joi_frames[i]), carrier[int(g)], SE3Tpl<S>(Matrix3<S>::Identity(), body.joi[i])});
    }
  }
  // frames were pushed left (shoulder, elbow, wrist) then right: the joi_frames order.
  out.n_tot = int(joints.size());
  out.model = kinematics::ModelTpl<S>(std::move(joints), std::move(frames));
  return out;
}

namespace detail {
template <class D>
void require_design(const Eigen::MatrixBase<D>& x, int size, const char* what) {
  if (x.size() != size)
    throw InvalidArgument(std::string(what) + ": expected " + std::to_string(size) + " values, got " + std::to_string(x.size()));
  if (!x.allFinite()) throw InvalidArgument(std::string(what) + ": expected finite values (the design vector holds NaN or inf)");
}
// Whether a decoded axis is active; its unit direction in `unit`. stableNorm: no overflow for huge values.
template <class S>
bool activate(const Vector3<S>& w, Vector3<S>& unit) {
  const S n = w.stableNorm();
  if (!(n >= S(activation_threshold))) return false;
  unit = w / n;
  return true;
}
}  // namespace detail

// The number of active joints of the mirrored body of the 120-D vector x (no allocation).
template <class D>
int screw_n_tot(const Eigen::MatrixBase<D>& x) {
  detail::require_design(x, screw_features, "screw_n_tot");
  int n = 0;
  for (int h = 0; h < half_slots; ++h)
    if (Vector3<typename D::Scalar>(x.template segment<3>(6 * h)).stableNorm() >= typename D::Scalar(activation_threshold))
      n += is_arm_group(half_group(h)) ? 2 : 1;
  return n;
}

// The mirrored full upper body of the 120-D screw vector x (half layout). JOI positions are the
// mean decoded q of their group's slots, active or not. Throws InvalidArgument for a wrong size or
// a non-finite value; any finite vector decodes (all-zero: no joints, JOI at the base).
template <class D>
DecodedDesignTpl<typename D::Scalar> decode_screw(const Eigen::MatrixBase<D>& x) {
  using S = typename D::Scalar;
  detail::require_design(x, screw_features, "decode_screw");
  BodySlotsTpl<S> body;
  for (int h = 0; h < half_slots; ++h) {
    const int s = full_of_half(h);
    const Vector3<S> w = x.template segment<3>(6 * h), q = x.template segment<3>(6 * h + 3);
    Vector3<S> u = Vector3<S>::Zero();
    body.active[s] = detail::activate(w, u);
    if (body.active[s]) body.axis.col(s) = u;
    body.anchor.col(s) = q;
    if (is_arm_group(half_group(h))) {  // the left twin
      const int l = s - (half_slots - half_offset(Group::girdle));
      body.active[l] = body.active[s];
      if (body.active[l]) body.axis.col(l) = mirror_point(u);
      body.anchor.col(l) = mirror_point(q);
    }
  }
  for (Group g : {Group::shoulder, Group::elbow, Group::wrist}) {
    Vector3<S> p = Vector3<S>::Zero();
    const int first = half_offset(g), n = slot_count(g);
    for (int h = first; h < first + n; ++h) p += x.template segment<3>(6 * h + 3) / S(n);  // /n first: no overflow
    body.joi[joi_index(g, Side::right)] = p;
    body.joi[joi_index(g, Side::left)] = mirror_point(p);
  }
  return build_upper_body(body);
}

}  // namespace lego::design

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_DECODE_INSTANCES(prefix) prefix template design::DecodedDesignTpl<double> design::build_upper_body(const design::BodySlotsTpl<double>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_DECODE_INSTANCES(extern)
}  // namespace lego
#endif
