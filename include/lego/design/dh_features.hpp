#pragma once
// The DH + τ baseline of the paper (App. B.2, C.2): every joint as (θ, d, a, α, τ) relative to the
// previous joint's DH frame along the taxonomy chain, computed numerically from consecutive axis
// lines at the A-pose, plus one TCP slot per arm (the hand point); 21 × 5 = 105 values for the
// torso, neck and right arm. Lengths are in the screw features' normalised units; the base frame
// is the base body (canonical axes), which is the paper's rebasing of the first spine joint's d.
// Conventions (standard DH, link transform Rz(θ) Tz(d) Tx(a) Rx(α)), the activity rule and the
// clamp: docs/design.md.
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/types.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/mirror.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/lie/se3.hpp"

namespace lego::design {

template <class Scalar> using DhVectorTpl = Eigen::Matrix<Scalar, dh_features, 1>;
template <class Scalar> using DhSlotTpl = Eigen::Matrix<Scalar, dh_values_per_slot, 1>;  // (θ, d, a, α, τ)
using DhVector = DhVectorTpl<double>;
using DhSlot = DhSlotTpl<double>;
inline constexpr int dh_tcp_slot = half_slots;  // slot 20: the right TCP

template <class Scalar>
struct DhOptionsTpl {
  // |d| ≤ clamp or |a| ≤ clamp is set to 0 (paper §V-A); 0 disables the clamp (exact round trip).
  Scalar clamp = Scalar(0.01);
};
using DhOptions = DhOptionsTpl<double>;

// A decoded DH joint slot is active when ‖(θ, d, a, α, τ)‖ reaches this (our choice: docs/design.md).
inline constexpr double dh_activation_threshold = 0.5;

// A curated robot's DH slots: columns 0–19 the half layout, 20 the right TCP.
template <class Scalar>
struct DhFeaturesTpl {
  using Slots = Eigen::Matrix<Scalar, dh_values_per_slot, dh_slots>;
  Slots slots = Slots::Zero();
  std::array<bool, half_slots> valid{};
  int wrapped = 0;  // joints whose θ was shifted by 2π to clear the activity threshold
  // What the encoding loses (normalised units / radians): the largest distance between a joint's
  // anchor and the one its slot rebuilds, and between their axes. Rounding only (~1e-15), unless the
  // clamp or the near-parallel snap (detail::dh_parallel_sine) moved a joint.
  Scalar anchor_error = 0, axis_error = 0;
};
using DhFeatures = DhFeaturesTpl<double>;

// The DH link transform Rz(θ) Tz(d) Tx(a) Rx(α).
template <class S>
SE3Tpl<S> dh_link(S theta, S d, S a, S alpha) {
  using std::cos;
  using std::sin;
  const Matrix3<S> R = (Eigen::AngleAxis<S>(theta, Vector3<S>::UnitZ()) * Eigen::AngleAxis<S>(alpha, Vector3<S>::UnitX())).toRotationMatrix();
  return SE3Tpl<S>(R, Vector3<S>(a * cos(theta), a * sin(theta), d));
}

namespace detail {
// Below this sine of the angle between consecutive axes they count as parallel (their common normal
// is then not unique: it is taken through the previous frame's origin, d = 0). Skew axes meet their
// common normal at d ≈ offset / sine: 9·10⁴ shoulder-to-base distances for x1's torso → shoulder pair
// (sine 7·10⁻⁶, quaternion rounding in its file), a value no learner should see. 10⁻⁴ rad is above
// every such rounding in the dataset and below any deliberate design angle (none in 10⁻⁴ … 10⁻¹);
// the snap moves the axis by at most that angle, reported in DhFeatures::axis_error.
inline constexpr double dh_parallel_sine = 1e-4;

template <class S>
void dh_clamp(DhSlotTpl<S>& v, const S& clamp) {
  using std::abs;
  if (abs(v[1]) <= clamp) v[1] = S(0);
  if (abs(v[2]) <= clamp) v[2] = S(0);
}

// atan2(s, c) with a rounding-level s read as 0: parallel and antiparallel directions give exactly
// 0 and π, not ±π or ±1e-16 depending on the last bit of a cross product (the dataset must regenerate
// bit for bit, and ±π are far apart as features).
template <class S>
S dh_angle(const S& s, const S& c) {
  using std::abs;
  using std::atan2;
  if (abs(s) <= S(1e-12) * abs(c)) return c < S(0) ? ScalarTraits<S>::pi() : S(0);
  return atan2(s, c);
}

// (θ, d, a, α, τ) of the line through q along unit z, relative to frame F (standard DH: x of the new
// frame along the common normal, oriented as z_F × z when the axes are not parallel).
template <class S, class Dz, class Dq>
DhSlotTpl<S> dh_line(const SE3Tpl<S>& F, const Eigen::MatrixBase<Dz>& z_axis, const Eigen::MatrixBase<Dq>& q_anchor) {
  const Vector3<S> z = z_axis, q = q_anchor;
  const Vector3<S> xp = F.R.col(0), zp = F.R.col(2), o = F.p;
  const Vector3<S> c = zp.cross(z);
  const S s = c.norm();
  Vector3<S> x, foot;
  S d = 0, a = 0;
  if (s > S(dh_parallel_sine)) {
    x = c / s;
    const Vector3<S> r = q - o;
    d = r.cross(z).dot(c) / (s * s);           // foot on the previous axis: o + d zp
    const S t = r.cross(zp).dot(c) / (s * s);  // foot on the new axis: q + t z
    foot = q + t * z;
    a = (foot - (o + d * zp)).dot(x);
  } else {
    const Vector3<S> r = q - o, perp = r - r.dot(zp) * zp;
    a = perp.norm();
    if (a > ScalarTraits<S>::dummy_precision()) {
      x = perp / a;
    } else {  // the same line: keep the previous x
      x = xp;
      a = S(0);
    }
    foot = o + perp;
  }
  DhSlotTpl<S> v;
  v[0] = dh_angle(xp.cross(x).dot(zp), xp.dot(x));
  v[1] = d;
  v[2] = a;
  v[3] = dh_angle(zp.cross(z).dot(x), zp.dot(z));
  v[4] = (q - foot).dot(z);
  return v;
}

// The frame of a joint slot and its anchor: F · link, anchor = origin + τ z.
template <class S>
SE3Tpl<S> dh_apply(const SE3Tpl<S>& F, const DhSlotTpl<S>& v) { return F * dh_link(v[0], v[1], v[2], v[3]); }

// Whether a DH joint slot (θ, d, a, α, τ) is active.
template <class D>
bool dh_active(const Eigen::MatrixBase<D>& slot) {
  using S = typename D::Scalar;
  const DhSlotTpl<S> v = slot;
  return v.stableNorm() >= S(dh_activation_threshold);
}

// The reflection of a frame across y = 0, kept right-handed (y flips): M R diag(1, −1, 1), M p.
template <class S>
SE3Tpl<S> mirror_frame(const SE3Tpl<S>& F) {
  SE3Tpl<S> m;
  for (int k = 0; k < 3; ++k) m.R.col(k) = mirror_point(F.R.col(k));
  m.R.col(1) = -m.R.col(1);
  m.p = mirror_point(F.p);
  return m;
}
}  // namespace detail

// The DH features of a robot from its screw features (normalised, canonical frame). Each joint is
// encoded relative to the frame the decoder will have rebuilt (clamp included), so clamping errors
// never accumulate along the chain.
template <class S>
DhFeaturesTpl<S> encode_dh(const ScrewFeaturesTpl<S>& f, const DhOptionsTpl<S>& options = {}) {
  DhFeaturesTpl<S> out;
  auto encode = [&](SE3Tpl<S>& F, int h) {
    const int s = full_of_half(h);
    if (!f.valid[s]) return;
    const Vector3<S> z = f.slots.col(s).template head<3>(), q = f.slots.col(s).template tail<3>();
    DhSlotTpl<S> v = detail::dh_line(F, z, q);
    detail::dh_clamp(v, options.clamp);
    const SE3Tpl<S> G = detail::dh_apply(F, v);
    v[4] = (q - G.p).dot(G.R.col(2));  // τ against the rebuilt frame: the anchor is q projected on the rebuilt axis
    out.anchor_error = std::max(out.anchor_error, (G.p + v[4] * G.R.col(2) - q).norm());
    out.axis_error = std::max(out.axis_error, (G.R.col(2) - z).norm());
    if (!detail::dh_active(v)) {  // a real joint that would read as padding: θ + 2π is the same rotation
      v[0] += S(2) * ScalarTraits<S>::pi();
      ++out.wrapped;
    }
    out.slots.col(h) = v;
    out.valid[h] = true;
    F = G;
  };
  SE3Tpl<S> torso;  // the base frame: base body origin, canonical axes
  for (int h = 0; h < half_offset(Group::neck); ++h) encode(torso, h);
  SE3Tpl<S> neck = torso;
  for (int h = half_offset(Group::neck); h < half_offset(Group::girdle); ++h) encode(neck, h);
  SE3Tpl<S> arm = torso;
  for (int h = half_offset(Group::girdle); h < half_slots; ++h) encode(arm, h);
  // The TCP: the hand point in cylindrical coordinates about the last frame's z (α = τ = 0).
  const Vector3<S> local = arm.R.transpose() * (f.hand[int(Side::right)] - arm.p);
  // A hand point on that axis has no direction about it: θ = 0. Below 1e-9 shoulder-to-base distances
  // (a fraction of a nanometre) the radius is the rounding of the file's numbers and its angle noise
  // that the last bit of the forward kinematics swings by up to a radian (baxter: radius 3e-12).
  using std::atan2;
  using std::hypot;
  const S radius = hypot(local.x(), local.y());
  const bool on_axis = radius <= S(1e-9);
  DhSlotTpl<S> tcp;
  tcp << (on_axis ? S(0) : atan2(local.y(), local.x())), local.z(), on_axis ? S(0) : radius, S(0), S(0);
  detail::dh_clamp(tcp, options.clamp);
  out.slots.col(dh_tcp_slot) = tcp;
  return out;
}

// The 105-D vector: slots 0–20 in order, each (θ, d, a, α, τ).
template <class S>
DhVectorTpl<S> dh_vector(const DhFeaturesTpl<S>& f) { return Eigen::Map<const DhVectorTpl<S>>(f.slots.data()); }

// The number of active joints of the mirrored body of the 105-D vector x (no allocation).
template <class D>
int dh_n_tot(const Eigen::MatrixBase<D>& x) {
  detail::require_design(x, dh_features, "dh_n_tot");
  int n = 0;
  for (int h = 0; h < half_slots; ++h)
    if (detail::dh_active(x.template segment<5>(5 * h))) n += is_arm_group(half_group(h)) ? 2 : 1;
  return n;
}

// The mirrored full upper body of the 105-D DH vector x: active slots chained from the base frame
// (inactive ones dropped, not applied), the clamp applied to every d and a, the left arm built from
// the mirrored slots (θ, α negated) on the mirror image of its attachment frame. JOI: the mean anchor
// of the group's active joints, else the parent group's point (the wrist: the TCP point; the torso:
// the base). Throws InvalidArgument for a wrong size or a non-finite value.
template <class D>
DecodedDesignTpl<typename D::Scalar> decode_dh(const Eigen::MatrixBase<D>& x, const DhOptionsTpl<typename D::Scalar>& options = {}) {
  using S = typename D::Scalar;
  using std::cos;
  using std::sin;
  detail::require_design(x, dh_features, "decode_dh");
  BodySlotsTpl<S> body;
  auto slot = [&](int h) {
    DhSlotTpl<S> v = x.template segment<5>(5 * h);
    detail::dh_clamp(v, options.clamp);
    return v;
  };
  auto chain = [&](SE3Tpl<S> F, int first, int last, Side side) {
    for (int h = first; h < last; ++h) {
      DhSlotTpl<S> v = slot(h);
      if (!detail::dh_active(v)) continue;
      if (side == Side::left) v = mirror_dh_slot(v);
      F = detail::dh_apply(F, v);
      const int s = side == Side::left ? full_of_half(h) - (half_slots - half_offset(Group::girdle)) : full_of_half(h);
      body.active[s] = true;
      body.axis.col(s) = F.R.col(2);
      body.anchor.col(s) = F.p + v[4] * F.R.col(2);
    }
    return F;
  };
  const SE3Tpl<S> torso = chain(SE3Tpl<S>(), 0, half_offset(Group::neck), Side::right);
  chain(torso, half_offset(Group::neck), half_offset(Group::girdle), Side::right);
  const SE3Tpl<S> hand_frame = chain(torso, half_offset(Group::girdle), half_slots, Side::right);
  chain(detail::mirror_frame(torso), half_offset(Group::girdle), half_slots, Side::left);
  const DhSlotTpl<S> tcp = slot(dh_tcp_slot);
  const Vector3<S> hand = hand_frame.act(Vector3<S>(tcp[2] * cos(tcp[0]), tcp[2] * sin(tcp[0]), tcp[1]));
  // Points of the right groups in chain order (a parent is known before its children).
  std::array<Vector3<S>, num_group_kinds> point;
  for (int k = 0; k < num_group_kinds; ++k) {
    const Group g = Group(k);
    if (g == Group::neck) continue;
    const int first = full_offset(g, Side::right);
    Vector3<S> p = Vector3<S>::Zero();
    int count = 0;
    for (int s = first; s < first + slot_count(g); ++s)
      if (body.active[s]) p += body.anchor.col(s), ++count;
    point[k] = count > 0 ? Vector3<S>(p / S(count))
               : g == Group::torso ? Vector3<S>::Zero()
               : g == Group::wrist ? hand
               : point[int(parent_group(g))];
  }
  for (Group g : {Group::shoulder, Group::elbow, Group::wrist}) {
    body.joi[joi_index(g, Side::right)] = point[int(g)];
    body.joi[joi_index(g, Side::left)] = mirror_point(point[int(g)]);
  }
  return build_upper_body(body);
}

}  // namespace lego::design
