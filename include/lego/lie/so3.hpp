#pragma once
// SO(3): hat/vee, exponential (Rodrigues) and logarithm, with their right Jacobians.
// Jacobian convention (as manif): exp(ω + δ) ≈ exp(ω) exp(J_r(ω) δ).
// Generic in the scalar: sqrt, sin, cos and atan2 are called unqualified (after `using std::...`), so
// an autodiff scalar's own overloads are found by argument-dependent lookup.
#include <algorithm>
#include <cmath>

#include "lego/core/scalar.hpp"
#include <Eigen/Geometry>

#include "lego/core/types.hpp"

namespace lego::so3 {

// [ω]: the skew-symmetric matrix with [ω] x = ω × x.
template <class Derived>
Matrix3<typename Derived::Scalar> hat(const Eigen::MatrixBase<Derived>& w) {
  using S = typename Derived::Scalar;
  Matrix3<S> W;
  W << S(0), -w(2), w(1),
       w(2), S(0), -w(0),
       -w(1), w(0), S(0);
  return W;
}

// The vector of a skew-symmetric matrix (the skew part of any 3×3 matrix).
template <class Derived>
Vector3<typename Derived::Scalar> vee(const Eigen::MatrixBase<Derived>& W) {
  using S = typename Derived::Scalar;
  return Vector3<S>(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / S(2);
}

namespace detail {
// The coefficients of R = I + a[ω] + b[ω]² and J = I ∓ b[ω] + c[ω]² at angle θ,
// by series below small_angle() where the closed forms cancel catastrophically.
template <class S>
struct ExpCoefficients {
  S a, b, c;  // sinθ/θ, (1-cosθ)/θ², (θ-sinθ)/θ³
  explicit ExpCoefficients(const S& theta2) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const S theta = sqrt(theta2);
    if (theta < ScalarTraits<S>::small_angle()) {
      // 1/6 named: written inline, with Eigen's AutoDiffScalar it is a derivative expression of size 0
      // that cannot be added to θ²'s (a named constant's derivative vector can be resized).
      const S sixth = S(1) / S(6);
      a = S(1) - theta2 / S(6) * (S(1) - theta2 / S(20));
      b = S(0.5) - theta2 / S(24) * (S(1) - theta2 / S(30));
      c = sixth - theta2 / S(120) * (S(1) - theta2 / S(42));
    } else {
      const S s = sin(theta), co = cos(theta);
      a = s / theta;
      b = (S(1) - co) / theta2;
      c = (theta - s) / (theta2 * theta);
    }
  }
};

// d such that J_r⁻¹ = I + [ω]/2 + d[ω]²: d = 1/θ² - cot(θ/2)/(2θ).
template <class S>
S inverse_jacobian_coefficient(const S& theta2) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S theta = sqrt(theta2);
  if (theta < ScalarTraits<S>::small_angle()) {
    const S twelfth = S(1) / S(12);  // named, as in ExpCoefficients
    return twelfth + theta2 / S(720) + theta2 * theta2 / S(30240);
  }
  const S half = theta / S(2);
  return S(1) / theta2 - cos(half) / (S(2) * theta * sin(half));
}
}  // namespace detail

// Right Jacobian J_r(ω) of exp.
template <class Derived>
Matrix3<typename Derived::Scalar> right_jacobian(const Eigen::MatrixBase<Derived>& w) {
  using S = typename Derived::Scalar;
  const detail::ExpCoefficients<S> k(w.squaredNorm());
  const Matrix3<S> W = hat(w);
  return Matrix3<S>::Identity() - k.b * W + k.c * W * W;
}

// Left Jacobian J_l(ω) = J_r(-ω) = J_r(ω)ᵀ; also the V matrix of SE(3)'s exp.
template <class Derived>
Matrix3<typename Derived::Scalar> left_jacobian(const Eigen::MatrixBase<Derived>& w) {
  using S = typename Derived::Scalar;
  const detail::ExpCoefficients<S> k(w.squaredNorm());
  const Matrix3<S> W = hat(w);
  return Matrix3<S>::Identity() + k.b * W + k.c * W * W;
}

// Inverse right Jacobian J_r⁻¹(ω), defined for |ω| < 2π.
template <class Derived>
Matrix3<typename Derived::Scalar> right_jacobian_inverse(const Eigen::MatrixBase<Derived>& w) {
  using S = typename Derived::Scalar;
  const Matrix3<S> W = hat(w);
  return Matrix3<S>::Identity() + W / S(2) + detail::inverse_jacobian_coefficient(w.squaredNorm()) * W * W;
}

// Inverse left Jacobian J_l⁻¹(ω) = J_r⁻¹(ω)ᵀ.
template <class Derived>
Matrix3<typename Derived::Scalar> left_jacobian_inverse(const Eigen::MatrixBase<Derived>& w) {
  using S = typename Derived::Scalar;
  const Matrix3<S> W = hat(w);
  return Matrix3<S>::Identity() - W / S(2) + detail::inverse_jacobian_coefficient(w.squaredNorm()) * W * W;
}

// exp([ω]) by Rodrigues' formula; optionally its right Jacobian.
template <class Derived>
Matrix3<typename Derived::Scalar> exp(const Eigen::MatrixBase<Derived>& w,
                                      Matrix3<typename Derived::Scalar>* J_r = nullptr) {
  using S = typename Derived::Scalar;
  const detail::ExpCoefficients<S> k(w.squaredNorm());
  const Matrix3<S> W = hat(w);
  const Matrix3<S> W2 = W * W;
  if (J_r) *J_r = Matrix3<S>::Identity() - k.b * W + k.c * W2;
  return Matrix3<S>::Identity() + k.a * W + k.b * W2;
}

// log(R) ∈ [0, π]·axis, robust at θ → 0 (series) and θ → π (axis from the symmetric part);
// optionally the inverse right Jacobian at the result.
template <class Derived>
Vector3<typename Derived::Scalar> log(const Eigen::MatrixBase<Derived>& R,
                                      Matrix3<typename Derived::Scalar>* J_r_inv = nullptr) {
  using S = typename Derived::Scalar;
  using std::atan2;
  using std::sqrt;
  const Vector3<S> skew = vee(R);  // sinθ · axis
  const S s = skew.norm();
  const S c = std::clamp(S((R.trace() - S(1)) / S(2)), S(-1), S(1));
  const S theta = atan2(s, c);
  Vector3<S> w;
  if (c > S(-0.5)) {
    // θ < 2π/3: θ/sinθ is well conditioned (series near 0).
    const S f = theta < ScalarTraits<S>::small_angle()
                    ? S(1) + theta * theta / S(6) * (S(1) + S(7) * theta * theta / S(60))
                    : theta / s;
    w = f * skew;
  } else {
    // Near π the skew part vanishes; (R + Rᵀ)/2 - cosθ I = (1 - cosθ) n nᵀ gives the axis.
    const Matrix3<S> M = (R + R.transpose()) / S(2) - c * Matrix3<S>::Identity();
    Eigen::Index k;
    M.diagonal().maxCoeff(&k);
    Vector3<S> n = M.col(k) / sqrt(std::max(S(M(k, k) * (S(1) - c)), ScalarTraits<S>::epsilon()));
    n.normalize();
    if (n.dot(skew) < S(0)) n = -n;
    w = theta * n;
  }
  if (J_r_inv) *J_r_inv = right_jacobian_inverse(w);
  return w;
}

}  // namespace lego::so3

namespace lego {

// The rotation of the unit quaternion (w, x, y, z); the quaternion is normalised first. lego writes
// quaternions (w, x, y, z) wherever it reads or writes one, as MJCF does (Eigen's constructor takes
// the same order; its coeffs() storage is x, y, z, w).
template <class Scalar>
Matrix3<Scalar> rotation_from_wxyz(Scalar w, Scalar x, Scalar y, Scalar z) {
  return Eigen::Quaternion<Scalar>(w, x, y, z).normalized().toRotationMatrix();
}

// The rotation of roll, pitch, yaw (radians) as URDF defines them: R = Rz(yaw) Ry(pitch) Rx(roll).
template <class Scalar>
Matrix3<Scalar> rotation_from_rpy(Scalar roll, Scalar pitch, Scalar yaw) {
  using Angle = Eigen::AngleAxis<Scalar>;
  using V = Vector3<Scalar>;
  return (Angle(yaw, V::UnitZ()) * Angle(pitch, V::UnitY()) * Angle(roll, V::UnitX())).toRotationMatrix();
}

}  // namespace lego
