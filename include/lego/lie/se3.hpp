#pragma once
// SE(3): rigid transforms as (R, p), their exponential, logarithm and adjoint. Conventions
// (docs/conventions.md): twists and screw axes are [ω; v], angular part first (Modern Robotics
// order); the product of exponentials is the space-frame form T(θ) = exp([S1]θ1) ··· exp([Sn]θn) M;
// rotations act on column vectors and map body coordinates to world coordinates; angles are radians
// and lengths metres unless a file format says otherwise.
#include "lego/lie/so3.hpp"

namespace lego {

// A rigid transform x ↦ R x + p.
template <class Scalar>
struct SE3Tpl {
  Matrix3<Scalar> R = Matrix3<Scalar>::Identity();
  Vector3<Scalar> p = Vector3<Scalar>::Zero();

  SE3Tpl() = default;
  SE3Tpl(const Matrix3<Scalar>& rotation, const Vector3<Scalar>& translation) : R(rotation), p(translation) {}

  static SE3Tpl Identity() { return SE3Tpl(); }
  // The transform of a homogeneous 4×4 matrix.
  static SE3Tpl from_matrix(const Matrix4<Scalar>& T) { return SE3Tpl(T.template topLeftCorner<3, 3>(), T.template topRightCorner<3, 1>()); }

  SE3Tpl operator*(const SE3Tpl& b) const { return SE3Tpl(R * b.R, R * b.p + p); }
  SE3Tpl inverse() const { return SE3Tpl(R.transpose(), -(R.transpose() * p)); }
  // The image of a point.
  template <class Derived>
  Vector3<Scalar> act(const Eigen::MatrixBase<Derived>& x) const { return R * x + p; }
  Matrix4<Scalar> matrix() const {
    Matrix4<Scalar> T = Matrix4<Scalar>::Identity();
    T.template topLeftCorner<3, 3>() = R;
    T.template topRightCorner<3, 1>() = p;
    return T;
  }
  template <class NewScalar>
  SE3Tpl<NewScalar> cast() const { return SE3Tpl<NewScalar>(R.template cast<NewScalar>(), p.template cast<NewScalar>()); }
};
using SE3 = SE3Tpl<double>;

namespace se3 {

// The 4×4 matrix [ξ] of the twist ξ = [ω; v].
template <class Derived>
Matrix4<typename Derived::Scalar> hat(const Eigen::MatrixBase<Derived>& xi) {
  using S = typename Derived::Scalar;
  Matrix4<S> X = Matrix4<S>::Zero();
  X.template topLeftCorner<3, 3>() = so3::hat(xi.template head<3>());
  X.template topRightCorner<3, 1>() = xi.template tail<3>();
  return X;
}

// The twist [ω; v] of an se(3) matrix.
template <class Derived>
Vector6<typename Derived::Scalar> vee(const Eigen::MatrixBase<Derived>& X) {
  Vector6<typename Derived::Scalar> xi;
  xi << so3::vee(X.template topLeftCorner<3, 3>()), X.template topRightCorner<3, 1>();
  return xi;
}

// exp([ξ]) = (exp[ω], J_l(ω) v).
template <class Derived>
SE3Tpl<typename Derived::Scalar> exp(const Eigen::MatrixBase<Derived>& xi) {
  using S = typename Derived::Scalar;
  const Vector3<S> w = xi.template head<3>();
  return SE3Tpl<S>(so3::exp(w), so3::left_jacobian(w) * xi.template tail<3>());
}

// log(T) = [ω; J_l(ω)⁻¹ p] with ω = log(R) ∈ [0, π].
template <class Scalar>
Vector6<Scalar> log(const SE3Tpl<Scalar>& T) {
  const Vector3<Scalar> w = so3::log(T.R);
  Vector6<Scalar> xi;
  xi << w, so3::left_jacobian_inverse(w) * T.p;
  return xi;
}

// Ad_T, so that Ad_T ξ is the twist ξ expressed in the frame T maps into: [Ad_T ξ] = T [ξ] T⁻¹.
template <class Scalar>
Matrix6<Scalar> adjoint(const SE3Tpl<Scalar>& T) {
  Matrix6<Scalar> A;
  A.template topLeftCorner<3, 3>() = T.R;
  A.template topRightCorner<3, 3>().setZero();
  A.template bottomLeftCorner<3, 3>() = so3::hat(T.p) * T.R;
  A.template bottomRightCorner<3, 3>() = T.R;
  return A;
}

// Ad_T ξ without forming the 6×6 matrix.
template <class Scalar, class Derived>
Vector6<Scalar> adjoint_act(const SE3Tpl<Scalar>& T, const Eigen::MatrixBase<Derived>& xi) {
  Vector6<Scalar> out;
  out.template head<3>() = T.R * xi.template head<3>();
  out.template tail<3>() = T.p.cross(out.template head<3>()) + T.R * xi.template tail<3>();
  return out;
}

}  // namespace se3
}  // namespace lego
