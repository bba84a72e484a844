#pragma once
// Capsules (a segment swept by a ball) and their exact distance: the closest points of two segments
// in 3-D, parallel and zero-length segments included, and the distance's gradient; and a solid
// capsule's mass properties. A sphere is a capsule whose segment has zero length.
#include <algorithm>
#include <cmath>

#include "lego/core/scalar.hpp"
#include "lego/core/types.hpp"
#include "lego/kinematics/model.hpp"

namespace lego::geometry {

// The closest points of segments [p0, p1] and [q0, q1]: p = p0 + s (p1 − p0), q = q0 + t (q1 − q0).
template <class Scalar>
struct SegmentClosestTpl {
  Scalar s = 0, t = 0;
  Vector3<Scalar> p = Vector3<Scalar>::Zero(), q = Vector3<Scalar>::Zero();
  Scalar distance = 0;  // |p − q|
};
using SegmentClosest = SegmentClosestTpl<double>;

// The closest points of two segments: the unconstrained minimiser of |p(s) − q(t)|² clamped into
// [0, 1]², each parameter re-solved after the other is clamped (exact for the convex quadratic over the
// square). Parallel segments have a line of minimisers: s = 0 (or the end of the overlap) is taken.
// A segment shorter than ε times the pair's extent is treated as its first point.
template <class S>
SegmentClosestTpl<S> segment_closest_points(const Vector3<S>& p0, const Vector3<S>& p1, const Vector3<S>& q0,
                                            const Vector3<S>& q1) {
  using std::sqrt;
  const Vector3<S> d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const S a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  const S tiny = ScalarTraits<S>::epsilon() * (a + e + r.squaredNorm());
  auto unit = [](S x) { return std::clamp(x, S(0), S(1)); };
  S s(0), t(0);
  if (a <= tiny && e <= tiny) {
    // two points
  } else if (a <= tiny) {
    t = unit(f / e);
  } else {
    const S c = d1.dot(r);
    if (e <= tiny) {
      s = unit(-c / a);
    } else {
      const S b = d1.dot(d2), denom = a * e - b * b;  // ≥ 0; 0 when parallel
      s = denom > ScalarTraits<S>::epsilon() * a * e ? unit((b * f - c * e) / denom) : S(0);
      t = (b * s + f) / e;
      if (t < S(0)) {
        t = 0;
        s = unit(-c / a);
      } else if (t > S(1)) {
        t = 1;
        s = unit((b - c) / a);
      }
    }
  }
  SegmentClosestTpl<S> out;
  out.s = s;
  out.t = t;
  out.p = p0 + s * d1;
  out.q = q0 + t * d2;
  out.distance = (out.p - out.q).norm();
  return out;
}

// A capsule: the points within `radius` of the segment [a, b].
template <class Scalar>
struct CapsuleTpl {
  Vector3<Scalar> a = Vector3<Scalar>::Zero(), b = Vector3<Scalar>::Zero();
  Scalar radius = 0;
};
using Capsule = CapsuleTpl<double>;

// The signed distance of two capsules (negative: the penetration depth) and where it is taken.
template <class Scalar>
struct CapsuleDistanceTpl {
  Scalar distance = 0;  // |p − q| − r₁ − r₂
  // Unit direction from the second capsule's closest axis point to the first's: moving the first
  // capsule along it by δ raises the distance by δ. Zero when the axes intersect (no direction).
  Vector3<Scalar> normal = Vector3<Scalar>::Zero();
  SegmentClosestTpl<Scalar> closest;  // on the two axes
};
using CapsuleDistance = CapsuleDistanceTpl<double>;

// The distance of capsules c1 and c2. Its gradient (where the closest points are unique, else a
// one-sided derivative) is, for the endpoints: ∂/∂a₁ = (1 − s) n, ∂/∂b₁ = s n, ∂/∂a₂ = −(1 − t) n,
// ∂/∂b₂ = −t n (the closest points are stationary, so only the endpoints' weights at them count);
// for rigid motions of the capsules, the velocities of the closest points dotted with ±n.
template <class S>
CapsuleDistanceTpl<S> capsule_distance(const CapsuleTpl<S>& c1, const CapsuleTpl<S>& c2) {
  CapsuleDistanceTpl<S> out;
  out.closest = segment_closest_points(c1.a, c1.b, c2.a, c2.b);
  out.distance = out.closest.distance - c1.radius - c2.radius;
  if (out.closest.distance > S(0)) out.normal = (out.closest.p - out.closest.q) / out.closest.distance;
  return out;
}

// The mass properties of a solid capsule of uniform `density` (a sphere when a = b): a cylinder of
// height h = |b − a| and two hemispheres, each part's inertia about the capsule's centre (the
// hemispheres' centres of mass 3r/8 beyond the cylinder's ends), as MuJoCo computes a capsule geom's.
template <class S>
kinematics::InertiaTpl<S> capsule_inertia(const CapsuleTpl<S>& c, S density) {
  const S pi = ScalarTraits<S>::pi(), r = c.radius;
  const Vector3<S> axis = c.b - c.a;
  const S h = axis.norm(), half = h / S(2);
  const S cylinder = density * pi * r * r * h, spheres = density * S(4) / S(3) * pi * r * r * r;
  const S along = cylinder * r * r / S(2) + spheres * S(2) * r * r / S(5);
  const S across = cylinder * (S(3) * r * r + h * h) / S(12) + spheres * (S(2) * r * r / S(5) + half * half + S(3) * half * r / S(4));
  kinematics::InertiaTpl<S> out;
  out.mass = cylinder + spheres;
  out.com = S(0.5) * (c.a + c.b);
  const Vector3<S> d = h > S(0) ? Vector3<S>(axis / h) : Vector3<S>(Vector3<S>::UnitZ());
  const Matrix3<S> ddT = d * d.transpose();
  out.rotational = across * (Matrix3<S>::Identity() - ddT) + along * ddT;
  return out;
}

}  // namespace lego::geometry
