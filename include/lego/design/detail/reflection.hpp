#pragma once
// The reflections across the sagittal plane y = 0 of design/mirror.hpp (paper App. B.3), alone: the
// decoders need them and nothing of a curated robot, so design/decode.hpp includes this and not
// design/mirror.hpp (which adds how far a robot's arms are from each other's mirror image).
#include <Eigen/Core>

#include "lego/core/types.hpp"

namespace lego::design {

// The reflection of a point or an axis (a 3-vector) across y = 0.
template <class D>
Vector3<typename D::Scalar> mirror_point(const Eigen::MatrixBase<D>& point) {
  const Vector3<typename D::Scalar> v = point;
  return Vector3<typename D::Scalar>(v.x(), -v.y(), v.z());
}

// The screw slot (ωx ωy ωz qx qy qz) reflected across y = 0.
template <class D>
Vector6<typename D::Scalar> mirror_screw_slot(const Eigen::MatrixBase<D>& s) {
  Vector6<typename D::Scalar> m = s;
  m[1] = -m[1];
  m[4] = -m[4];
  return m;
}

// The DH slot (θ, d, a, α, τ) of the reflected chain: rotations reverse sense, lengths stay.
template <class D>
Eigen::Matrix<typename D::Scalar, 5, 1> mirror_dh_slot(const Eigen::MatrixBase<D>& s) {
  Eigen::Matrix<typename D::Scalar, 5, 1> m = s;
  m[0] = -m[0];
  m[3] = -m[3];
  return m;
}

// The rotation by θ about the reflected axis equals the reflection of the rotation by −θ about the
// axis: a mirrored joint driven by −θ reproduces the mirror image of the original driven by θ.
template <class S>
S mirror_angle(S theta) { return -theta; }

}  // namespace lego::design
