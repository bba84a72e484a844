#pragma once
// Screw axes (ω, q, h): a unit direction ω, a point q on the axis, a pitch h (0 = revolute).
#include "lego/lie/se3.hpp"

namespace lego::screw {

// The unit twist [ω; -ω × q + h ω] of the screw axis (ω, q, h).
template <class D1, class D2>
Vector6<typename D1::Scalar> twist(const Eigen::MatrixBase<D1>& w, const Eigen::MatrixBase<D2>& q,
                                   typename D1::Scalar h = 0) {
  Vector6<typename D1::Scalar> xi;
  xi << w, -w.cross(q) + h * w;
  return xi;
}

// The unit twist [0; v] of a pure translation along the unit direction v (a prismatic joint).
template <class Derived>
Vector6<typename Derived::Scalar> translation_twist(const Eigen::MatrixBase<Derived>& v) {
  Vector6<typename Derived::Scalar> xi;
  xi << Vector3<typename Derived::Scalar>::Zero(), v;
  return xi;
}

// exp([S]θ) for the screw axis (ω, q, h) with unit ω: rotation θ about the line through q, and
// translation hθ along it. Equal to se3::exp(twist(ω, q, h) θ), computed without the series.
template <class D1, class D2>
SE3Tpl<typename D1::Scalar> exp(const Eigen::MatrixBase<D1>& w, const Eigen::MatrixBase<D2>& q,
                                typename D1::Scalar h, typename D1::Scalar theta) {
  using S = typename D1::Scalar;
  const Matrix3<S> R = so3::exp(w * theta);
  return SE3Tpl<S>(R, q - R * q + (h * theta) * w);
}

}  // namespace lego::screw
