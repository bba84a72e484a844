#pragma once
// lego's conventions, pinned in one place (see docs/conventions.md):
//  - Twists and screw axes are [ω; v]: angular part first, then linear (Modern Robotics order).
//    A screw axis (ω, q, h) has twist [ω; -ω × q + h ω]; a prismatic axis is [0; v].
//  - Space-frame product of exponentials: T(θ) = exp([S1]θ1) ··· exp([Sn]θn) M.
//  - Rotations act on column vectors; R maps body coordinates to world coordinates.
//  - Quaternions are written (w, x, y, z) everywhere lego reads or writes them (as MJCF does);
//    Eigen::Quaternion's constructor takes the same order, its storage (coeffs()) is x, y, z, w.
//  - Angles are radians and lengths metres unless a file format says otherwise.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lego {

template <class Scalar> using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar> using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
template <class Scalar> using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
template <class Scalar> using Matrix4 = Eigen::Matrix<Scalar, 4, 4>;
template <class Scalar> using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;
template <class Scalar> using Matrix3X = Eigen::Matrix<Scalar, 3, Eigen::Dynamic>;
template <class Scalar> using Matrix6X = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>;
template <class Scalar> using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <class Scalar> using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

// The rotation of the unit quaternion (w, x, y, z); the quaternion is normalised first.
template <class Scalar>
Matrix3<Scalar> rotation_from_wxyz(Scalar w, Scalar x, Scalar y, Scalar z) {
  return Eigen::Quaternion<Scalar>(w, x, y, z).normalized().toRotationMatrix();
}

}  // namespace lego
