#pragma once
// Similarity (Procrustes) alignment of two 3-D point sets, Umeyama (1991), in the SPIN/HMR form used
// by PA-MPJPE: centre, SVD of the 3×3 cross-covariance, reflection fix diag(1, 1, sign det), scale
// s = tr(DS)/σ²_X. Everything is fixed-size: no heap, safe to call per frame in a hot loop.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/types.hpp"

namespace lego::metrics {

// y = s·R·x + t with s ≥ 0 and R a proper rotation (det R = +1).
template <class Scalar>
struct SimilarityTpl {
  Scalar scale = Scalar(1);
  Matrix3<Scalar> rotation = Matrix3<Scalar>::Identity();
  Vector3<Scalar> translation = Vector3<Scalar>::Zero();

  // The image s·R·x + t of one point x.
  template <class Derived>
  Vector3<Scalar> operator*(const Eigen::MatrixBase<Derived>& x) const {
    return scale * (rotation * x) + translation;
  }
};

using Similarity = SimilarityTpl<double>;

namespace detail {
// The centroid of the columns of a 3×N set (N ≥ 1), accumulated without a temporary.
template <class Derived>
Vector3<typename Derived::Scalar> centroid(const Eigen::MatrixBase<Derived>& P) {
  using S = typename Derived::Scalar;
  Vector3<S> c = Vector3<S>::Zero();
  for (Eigen::Index i = 0; i < P.cols(); ++i) c += P.col(i);
  return c / S(P.cols());
}
}  // namespace detail

// The similarity minimising Σᵢ ‖s·R·xᵢ + t − yᵢ‖² over s ≥ 0, R ∈ SO(3), t, for X and Y of size
// 3 × N (N ≥ 1, matching columns, finite); reflections are never returned. Degenerate X (all points
// equal up to dummy_precision of its magnitude) gives s = 0, R = I, t = mean(Y): every point maps
// onto Y's centroid, which is the least-squares optimum. Collinear or planar sets give a finite,
// optimal (not unique) R. Throws InvalidArgument on a size mismatch or non-finite input.
template <class DerivedX, class DerivedY>
SimilarityTpl<typename DerivedX::Scalar> similarity_alignment(const Eigen::MatrixBase<DerivedX>& X,
                                                 const Eigen::MatrixBase<DerivedY>& Y) {
  using S = typename DerivedX::Scalar;
  static_assert(std::is_same<S, typename DerivedY::Scalar>::value, "similarity_alignment: X and Y Scalar differ");
  require(X.rows() == 3 && Y.rows() == 3, "similarity_alignment: point sets must have 3 rows");
  require(X.cols() == Y.cols() && X.cols() >= 1, "similarity_alignment: point sets must have the same N >= 1 columns");
  require(X.allFinite() && Y.allFinite(), "similarity_alignment: non-finite point coordinates");

  const Vector3<S> mx = detail::centroid(X);
  const Vector3<S> my = detail::centroid(Y);
  // K = Σ (yᵢ − μ_y)(xᵢ − μ_x)ᵀ and σ²_X = Σ ‖xᵢ − μ_x‖² (both unnormalised: the 1/N cancels in s).
  Matrix3<S> K = Matrix3<S>::Zero();
  S var_x(0);
  for (Eigen::Index i = 0; i < X.cols(); ++i) {
    const Vector3<S> dx = X.col(i) - mx;
    const Vector3<S> dy = Y.col(i) - my;
    K.noalias() += dy * dx.transpose();
    var_x += dx.squaredNorm();
  }

  SimilarityTpl<S> sim;
  // Rounding alone leaves centred coordinates of about eps·|X|; below that X carries no shape.
  const S magnitude = std::max(S(1), X.cwiseAbs().maxCoeff());
  const S spread_floor = ScalarTraits<S>::dummy_precision() * magnitude;
  if (var_x <= S(X.cols()) * spread_floor * spread_floor) {
    sim.scale = S(0);
    sim.translation = my;
    return sim;
  }

  // Square 3×3: Jacobi needs no QR preconditioner; fixed size keeps it on the stack.
  const Eigen::JacobiSVD<Matrix3<S>, Eigen::NoQRPreconditioner> svd(K, Eigen::ComputeFullU |
                                                                          Eigen::ComputeFullV);
  const Matrix3<S>& U = svd.matrixU();
  const Matrix3<S>& V = svd.matrixV();
  // Singular values are sorted decreasingly: flipping the last one costs the least residual.
  Vector3<S> d(S(1), S(1), S(1));
  if (U.determinant() * V.determinant() < S(0)) d(2) = S(-1);
  sim.rotation.noalias() = U * d.asDiagonal() * V.transpose();
  sim.scale = svd.singularValues().dot(d) / var_x;
  // tr(DS) < 0 only from rounding when K ≈ 0 (Y has no spread): the optimum is then s = 0.
  sim.scale = std::max(sim.scale, S(0));
  sim.translation = my - sim.scale * (sim.rotation * mx);
  return sim;
}

// Writes s·R·xᵢ + t for every column of X (3 × N) into `out` (3 × N, already sized; may not alias X).
template <class Scalar, class DerivedX, class DerivedOut>
void transform_points(const SimilarityTpl<Scalar>& sim, const Eigen::MatrixBase<DerivedX>& X,
                      const Eigen::MatrixBase<DerivedOut>& out) {
  auto& o = const_cast<Eigen::MatrixBase<DerivedOut>&>(out);  // Eigen's idiom for writable expressions
  require(X.rows() == 3 && o.rows() == 3 && o.cols() == X.cols(), "transform_points: size mismatch");
  const Matrix3<Scalar> sR = sim.scale * sim.rotation;
  for (Eigen::Index i = 0; i < X.cols(); ++i) o.col(i).noalias() = sR * X.col(i) + sim.translation;
}

}  // namespace lego::metrics
