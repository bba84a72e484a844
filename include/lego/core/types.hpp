#pragma once
// The fixed- and dynamic-size Eigen types every module works with, per Scalar. Conventions that go
// with them (twist order, product of exponentials, quaternion order): docs/conventions.md.
#include <Eigen/Core>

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

}  // namespace lego
