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
#include "lego/design/decode.hpp"
#include "lego/design/mirror.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/lie/se3.hpp"

namespace lego::design {

using DhVector = Eigen::Matrix<double, dh_features, 1>;
using DhSlot = Eigen::Matrix<double, 5, 1>;  // (θ, d, a, α, τ)
inline constexpr int dh_tcp_slot = half_slots;  // slot 20: the right TCP

struct DhOptions {
  // |d| ≤ clamp or |a| ≤ clamp is set to 0 (paper §V-A); 0 disables the clamp (exact round trip).
  double clamp = 0.01;
};

// A decoded DH joint slot is active when ‖(θ, d, a, α, τ)‖ reaches this (our choice: docs/design.md).
inline constexpr double dh_activation_threshold = 0.5;

// A curated robot's DH slots: columns 0–19 the half layout, 20 the right TCP.
struct DhFeatures {
  Eigen::Matrix<double, 5, dh_slots> slots = Eigen::Matrix<double, 5, dh_slots>::Zero();
  std::array<bool, half_slots> valid{};
  int wrapped = 0;  // joints whose θ was shifted by 2π to clear the activity threshold
  // What the encoding loses (normalised units / radians): the largest distance between a joint's
  // anchor and the one its slot rebuilds, and between their axes. Rounding only (~1e-15), unless the
  // clamp or the near-parallel snap (detail::dh_parallel_sine) moved a joint.
  double anchor_error = 0, axis_error = 0;
};

// The DH link transform Rz(θ) Tz(d) Tx(a) Rx(α).
inline SE3 dh_link(double theta, double d, double a, double alpha) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX())).toRotationMatrix();
  return SE3(R, Eigen::Vector3d(a * std::cos(theta), a * std::sin(theta), d));
}

namespace detail {
// Below this sine of the angle between consecutive axes they count as parallel (their common normal
// is then not unique: it is taken through the previous frame's origin, d = 0). Skew axes meet their
// common normal at d ≈ offset / sine: 9·10⁴ shoulder-to-base distances for x1's torso → shoulder pair
// (sine 7·10⁻⁶, quaternion rounding in its file), a value no learner should see. 10⁻⁴ rad is above
// every such rounding in the dataset and below any deliberate design angle (none in 10⁻⁴ … 10⁻¹);
// the snap moves the axis by at most that angle, reported in DhFeatures::axis_error.
inline constexpr double dh_parallel_sine = 1e-4;

inline void dh_clamp(DhSlot& v, double clamp) {
  if (std::abs(v[1]) <= clamp) v[1] = 0;
  if (std::abs(v[2]) <= clamp) v[2] = 0;
}

// atan2(s, c) with a rounding-level s read as 0: parallel and antiparallel directions give exactly
// 0 and π, not ±π or ±1e-16 depending on the last bit of a cross product (the dataset must regenerate
// bit for bit, and ±π are far apart as features).
inline double dh_angle(double s, double c) {
  if (std::abs(s) <= 1e-12 * std::abs(c)) return c < 0 ? ScalarTraits<double>::pi() : 0.0;
  return std::atan2(s, c);
}

// (θ, d, a, α, τ) of the line through q along unit z, relative to frame F (standard DH: x of the new
// frame along the common normal, oriented as z_F × z when the axes are not parallel).
inline DhSlot dh_line(const SE3& F, const Eigen::Vector3d& z, const Eigen::Vector3d& q) {
  const Eigen::Vector3d xp = F.R.col(0), zp = F.R.col(2), o = F.p;
  const Eigen::Vector3d c = zp.cross(z);
  const double s = c.norm();
  Eigen::Vector3d x, foot;
  double d = 0, a = 0;
  if (s > dh_parallel_sine) {
    x = c / s;
    const Eigen::Vector3d r = q - o;
    d = r.cross(z).dot(c) / (s * s);                // foot on the previous axis: o + d zp
    const double t = r.cross(zp).dot(c) / (s * s);  // foot on the new axis: q + t z
    foot = q + t * z;
    a = (foot - (o + d * zp)).dot(x);
  } else {
    const Eigen::Vector3d r = q - o, perp = r - r.dot(zp) * zp;
    a = perp.norm();
    if (a > ScalarTraits<double>::dummy_precision()) {
      x = perp / a;
    } else {  // the same line: keep the previous x
      x = xp;
      a = 0;
    }
    foot = o + perp;
  }
  DhSlot v;
  v[0] = dh_angle(xp.cross(x).dot(zp), xp.dot(x));
  v[1] = d;
  v[2] = a;
  v[3] = dh_angle(zp.cross(z).dot(x), zp.dot(z));
  v[4] = (q - foot).dot(z);
  return v;
}

// The frame of a joint slot and its anchor: F · link, anchor = origin + τ z.
inline SE3 dh_apply(const SE3& F, const DhSlot& v) { return F * dh_link(v[0], v[1], v[2], v[3]); }

// Whether a DH joint slot is active.
inline bool dh_active(const DhSlot& v) { return v.stableNorm() >= dh_activation_threshold; }

// The reflection of a frame across y = 0, kept right-handed (y flips): M R diag(1, −1, 1), M p.
inline SE3 mirror_frame(const SE3& F) {
  SE3 m;
  for (int k = 0; k < 3; ++k) m.R.col(k) = mirror_point(F.R.col(k));
  m.R.col(1) = -m.R.col(1);
  m.p = mirror_point(F.p);
  return m;
}
}  // namespace detail

// The DH features of a robot from its screw features (normalised, canonical frame). Each joint is
// encoded relative to the frame the decoder will have rebuilt (clamp included), so clamping errors
// never accumulate along the chain.
inline DhFeatures encode_dh(const ScrewFeatures& f, const DhOptions& options = {}) {
  DhFeatures out;
  auto encode = [&](SE3& F, int h) {
    const int s = full_of_half(h);
    if (!f.valid[s]) return;
    const Eigen::Vector3d z = f.slots.col(s).head<3>(), q = f.slots.col(s).tail<3>();
    DhSlot v = detail::dh_line(F, z, q);
    detail::dh_clamp(v, options.clamp);
    const SE3 G = detail::dh_apply(F, v);
    v[4] = (q - G.p).dot(G.R.col(2));  // τ against the rebuilt frame: the anchor is q projected on the rebuilt axis
    out.anchor_error = std::max(out.anchor_error, (G.p + v[4] * G.R.col(2) - q).norm());
    out.axis_error = std::max(out.axis_error, (G.R.col(2) - z).norm());
    if (!detail::dh_active(v)) {  // a real joint that would read as padding: θ + 2π is the same rotation
      v[0] += 2 * ScalarTraits<double>::pi();
      ++out.wrapped;
    }
    out.slots.col(h) = v;
    out.valid[h] = true;
    F = G;
  };
  SE3 torso;  // the base frame: base body origin, canonical axes
  for (int h = 0; h < half_offset(Group::neck); ++h) encode(torso, h);
  SE3 neck = torso;
  for (int h = half_offset(Group::neck); h < half_offset(Group::girdle); ++h) encode(neck, h);
  SE3 arm = torso;
  for (int h = half_offset(Group::girdle); h < half_slots; ++h) encode(arm, h);
  // The TCP: the hand point in cylindrical coordinates about the last frame's z (α = τ = 0).
  const Eigen::Vector3d local = arm.R.transpose() * (f.hand[int(Side::right)] - arm.p);
  // A hand point on that axis has no direction about it: θ = 0. Below 1e-9 shoulder-to-base distances
  // (a fraction of a nanometre) the radius is the rounding of the file's numbers and its angle noise
  // that the last bit of the forward kinematics swings by up to a radian (baxter: radius 3e-12).
  const double radius = std::hypot(local.x(), local.y());
  const bool on_axis = radius <= 1e-9;
  DhSlot tcp;
  tcp << (on_axis ? 0.0 : std::atan2(local.y(), local.x())), local.z(), on_axis ? 0.0 : radius, 0, 0;
  detail::dh_clamp(tcp, options.clamp);
  out.slots.col(dh_tcp_slot) = tcp;
  return out;
}

// The 105-D vector: slots 0–20 in order, each (θ, d, a, α, τ).
inline DhVector dh_vector(const DhFeatures& f) { return Eigen::Map<const DhVector>(f.slots.data()); }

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
DecodedDesign decode_dh(const Eigen::MatrixBase<D>& x, const DhOptions& options = {}) {
  detail::require_design(x, dh_features, "decode_dh");
  BodySlots body;
  auto slot = [&](int h) {
    DhSlot v = x.template segment<5>(5 * h);
    detail::dh_clamp(v, options.clamp);
    return v;
  };
  auto chain = [&](SE3 F, int first, int last, Side side) {
    for (int h = first; h < last; ++h) {
      DhSlot v = slot(h);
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
  const SE3 torso = chain(SE3(), 0, half_offset(Group::neck), Side::right);
  chain(torso, half_offset(Group::neck), half_offset(Group::girdle), Side::right);
  const SE3 hand_frame = chain(torso, half_offset(Group::girdle), half_slots, Side::right);
  chain(detail::mirror_frame(torso), half_offset(Group::girdle), half_slots, Side::left);
  const DhSlot tcp = slot(dh_tcp_slot);
  const Eigen::Vector3d hand = hand_frame.act(Eigen::Vector3d(tcp[2] * std::cos(tcp[0]), tcp[2] * std::sin(tcp[0]), tcp[1]));
  // Points of the right groups in chain order (a parent is known before its children).
  std::array<Eigen::Vector3d, num_group_kinds> point;
  for (int k = 0; k < num_group_kinds; ++k) {
    const Group g = Group(k);
    if (g == Group::neck) continue;
    const int first = full_offset(g, Side::right);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    int count = 0;
    for (int s = first; s < first + slot_count(g); ++s)
      if (body.active[s]) p += body.anchor.col(s), ++count;
    point[k] = count > 0 ? Eigen::Vector3d(p / double(count))
               : g == Group::torso ? Eigen::Vector3d::Zero()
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
