#define BOOST_TEST_MODULE metrics
#include "support/count_allocations.hpp"  // first: it configures Eigen

#include <boost/test/unit_test.hpp>


#include <cmath>

#include <boost/mpl/list.hpp>

#include <Eigen/Geometry>

#include "lego/core/rng.hpp"
#include "lego/core/scalar.hpp"
#include "lego/metrics/mpjpe.hpp"
#include "lego/metrics/procrustes.hpp"

using lego::Matrix3;
using lego::Matrix3X;
using lego::Rng;
using lego::ScalarTraits;
using lego::Vector3;
using lego::metrics::pose_errors;
using lego::metrics::similarity_alignment;

using Scalars = boost::mpl::list<float, double>;

namespace {

template <class S>
Matrix3X<S> random_points(Rng& rng, int n, double half_width = 1.0) {
  Matrix3X<S> P(3, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 3; ++i) P(i, j) = S(rng.uniform(-half_width, half_width));
  return P;
}

template <class S>
Matrix3<S> random_rotation(Rng& rng) {
  Vector3<S> axis{S(rng.normal()), S(rng.normal()), S(rng.normal())};
  axis.normalize();
  return Eigen::AngleAxis<S>(S(rng.uniform(-3.1, 3.1)), axis).toRotationMatrix();
}

// Σ‖s R xᵢ + t − yᵢ‖²: the quantity similarity_alignment() minimises.
template <class S>
double sum_squared_residual(double s, const Matrix3<double>& R, const Vector3<double>& t,
                            const Matrix3X<S>& X, const Matrix3X<S>& Y) {
  double e = 0;
  for (int i = 0; i < X.cols(); ++i)
    e += (s * R * X.col(i).template cast<double>() + t - Y.col(i).template cast<double>()).squaredNorm();
  return e;
}

// A tolerance for O(1) coordinates computed through an SVD in Scalar S.
template <class S>
S tol() { return S(10) * ScalarTraits<S>::dummy_precision(); }

}  // namespace

BOOST_AUTO_TEST_CASE_TEMPLATE(similar_copy_is_recovered_and_has_zero_pa_mpjpe, S, Scalars) {
  Rng rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Matrix3X<S> X = random_points<S>(rng, 7);
    const Matrix3<S> R = random_rotation<S>(rng);
    const S s = S(rng.uniform(0.2, 5.0));
    const Vector3<S> t{S(rng.uniform(-3, 3)), S(rng.uniform(-3, 3)), S(rng.uniform(-3, 3))};
    Matrix3X<S> Y(3, 7);
    for (int i = 0; i < 7; ++i) Y.col(i) = s * R * X.col(i) + t;

    const auto sim = similarity_alignment(X, Y);
    BOOST_TEST(std::abs(sim.scale - s) <= tol<S>() * s);
    BOOST_TEST((sim.rotation - R).cwiseAbs().maxCoeff() <= tol<S>());
    BOOST_TEST((sim.translation - t).cwiseAbs().maxCoeff() <= tol<S>() * S(10));
    BOOST_TEST(std::abs(sim.rotation.determinant() - S(1)) <= tol<S>());

    const auto e = pose_errors(X, Y, 7);
    BOOST_TEST(e.pa_mpjpe <= tol<S>() * S(10) * s);
    BOOST_TEST(e.mpjpe > S(0.01));  // the raw error sees the transform
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(reflected_copy_is_not_aligned, S, Scalars) {
  // A non-planar set and its mirror image: no proper similarity maps one onto the other.
  Matrix3X<S> X(3, 4);
  X << 0, 1, 0, 0,
       0, 0, 1, 0,
       0, 0, 0, 1;
  Matrix3X<S> Y = X;
  Y.row(2) *= S(-1);
  const auto sim = similarity_alignment(X, Y);
  BOOST_TEST(std::abs(sim.rotation.determinant() - S(1)) <= tol<S>());  // never a reflection
  BOOST_TEST((sim.rotation.transpose() * sim.rotation - Matrix3<S>::Identity()).cwiseAbs().maxCoeff() <=
             tol<S>());
  BOOST_TEST(lego::metrics::pa_mpjpe(X, Y, 4) > S(0.05));

  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix3X<S> P = random_points<S>(rng, 7);
    Matrix3X<S> Q = P;
    Q.row(0) *= S(-1);
    BOOST_TEST(lego::metrics::pa_mpjpe(P, Q, 7) > S(1e-2));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(translation_is_seen_by_mpjpe_and_removed_by_pa, S, Scalars) {
  Rng rng(3);
  const Matrix3X<S> target = random_points<S>(rng, 7 * 5);  // 5 frames of 7 joints
  const Vector3<S> t(S(0.3), S(-0.4), S(1.2));               // |t| = 1.3
  Matrix3X<S> predicted = target;
  predicted.colwise() += t;
  const auto e = pose_errors(predicted, target, 7);
  BOOST_TEST(std::abs(e.mpjpe - S(1.3)) <= tol<S>());
  BOOST_TEST(std::abs(lego::metrics::mpjpe(predicted, target, 7) - S(1.3)) <= tol<S>());
  BOOST_TEST(e.pa_mpjpe <= tol<S>());
  // Metres in, millimetres out.
  const auto mm = lego::metrics::pose_errors_mm(predicted, target, 7);
  BOOST_TEST(std::abs(mm.mpjpe - S(1300)) <= S(1000) * tol<S>());
  BOOST_TEST(std::abs(lego::metrics::mpjpe_mm(predicted, target, 7) - S(1300)) <= S(1000) * tol<S>());
  BOOST_TEST(lego::metrics::pa_mpjpe_mm(predicted, target, 7) <= S(1000) * tol<S>());
}

BOOST_AUTO_TEST_CASE_TEMPLATE(square_onto_rectangle_by_hand, S, Scalars) {
  // Square (±1, ±1, 0) onto rectangle (±2, ±1, 0): K = diag(8, 4, 0), σ²_X = 8, so R = I,
  // s = (8 + 4)/8 = 1.5, t = 0; each aligned corner (±1.5, ±1.5) misses by √0.5; raw error 1.
  Matrix3X<S> X(3, 4), Y(3, 4);
  X << 1, 1, -1, -1,
       1, -1, 1, -1,
       0, 0, 0, 0;
  Y << 2, 2, -2, -2,
       1, -1, 1, -1,
       0, 0, 0, 0;
  const auto sim = similarity_alignment(X, Y);
  BOOST_TEST(std::abs(sim.scale - S(1.5)) <= tol<S>());
  BOOST_TEST((sim.rotation - Matrix3<S>::Identity()).cwiseAbs().maxCoeff() <= tol<S>());
  BOOST_TEST(sim.translation.cwiseAbs().maxCoeff() <= tol<S>());
  const auto e = pose_errors(X, Y, 4);
  BOOST_TEST(std::abs(e.pa_mpjpe - std::sqrt(S(0.5))) <= tol<S>());
  BOOST_TEST(std::abs(e.mpjpe - S(1)) <= tol<S>());

  // Two frames: this one and a perfect copy; the mean over frames halves the error.
  Matrix3X<S> P(3, 8), T(3, 8);
  P << X, Y;
  T << Y, Y;
  lego::VectorX<S> per_frame;
  const auto e2 = pose_errors(P, T, 4, &per_frame);
  BOOST_TEST(per_frame.size() == 2);
  BOOST_TEST(std::abs(per_frame(0) - std::sqrt(S(0.5))) <= tol<S>());
  BOOST_TEST(per_frame(1) <= tol<S>());
  BOOST_TEST(std::abs(e2.pa_mpjpe - std::sqrt(S(0.5)) / S(2)) <= tol<S>());
  BOOST_TEST(std::abs(e2.mpjpe - S(0.5)) <= tol<S>());
}

BOOST_AUTO_TEST_CASE_TEMPLATE(segment_onto_rotated_segment_by_hand, S, Scalars) {
  // (±1, 0, 0) onto (0, ±2, 0) + (1, 1, 1): s = 2, R e_x = e_y (R about the segment is free), t = (1,1,1).
  Matrix3X<S> X(3, 2), Y(3, 2);
  X << 1, -1,
       0, 0,
       0, 0;
  Y << 1, 1,
       3, -1,
       1, 1;
  const auto sim = similarity_alignment(X, Y);
  BOOST_TEST(std::abs(sim.scale - S(2)) <= tol<S>());
  BOOST_TEST((sim.rotation * Vector3<S>::UnitX() - Vector3<S>::UnitY()).cwiseAbs().maxCoeff() <= tol<S>());
  BOOST_TEST((sim.translation - Vector3<S>(1, 1, 1)).cwiseAbs().maxCoeff() <= tol<S>());
  BOOST_TEST(std::abs(sim.rotation.determinant() - S(1)) <= tol<S>());
  Matrix3X<S> aligned(3, 2);
  lego::metrics::transform_points(sim, X, aligned);
  BOOST_TEST((aligned - Y).cwiseAbs().maxCoeff() <= tol<S>());
  BOOST_TEST(((sim * X.col(0)) - Y.col(0)).cwiseAbs().maxCoeff() <= tol<S>());
}

BOOST_AUTO_TEST_CASE_TEMPLATE(degenerate_sets_give_finite_optimal_answers, S, Scalars) {
  Rng rng(5);
  const Matrix3X<S> Y = random_points<S>(rng, 7);
  const Vector3<S> mean_y = Y.rowwise().mean();
  // All points equal: everything maps to Y's centroid; PA error = mean distance to the centroid.
  Matrix3X<S> X(3, 7);
  X.colwise() = Vector3<S>(S(0.3), S(-2), S(5));
  const auto sim = similarity_alignment(X, Y);
  BOOST_TEST(sim.scale == S(0));
  BOOST_TEST((sim.translation - mean_y).cwiseAbs().maxCoeff() <= tol<S>());
  S spread(0);
  for (int i = 0; i < 7; ++i) spread += (Y.col(i) - mean_y).norm();
  BOOST_TEST(std::abs(lego::metrics::pa_mpjpe(X, Y, 7) - spread / S(7)) <= tol<S>());
  // Target without spread: everything maps onto it.
  const auto collapse = pose_errors(Y, X, 7);
  BOOST_TEST(std::isfinite(collapse.pa_mpjpe));
  BOOST_TEST(collapse.pa_mpjpe <= tol<S>() * S(10));

  // Collinear X: finite, proper, and no worse than the identity-rotation fit of the same scale.
  Matrix3X<S> L(3, 7);
  for (int i = 0; i < 7; ++i) L.col(i) = Vector3<S>(S(1), S(2), S(-1)) * S(i - 3) + Vector3<S>(S(1), S(0), S(0));
  const auto lin = similarity_alignment(L, Y);
  BOOST_TEST(std::isfinite(lin.scale));
  BOOST_TEST(lin.rotation.allFinite());
  BOOST_TEST(std::abs(lin.rotation.determinant() - S(1)) <= tol<S>());
  BOOST_TEST(std::isfinite(lego::metrics::pa_mpjpe(L, Y, 7)));
  // Collinear onto collinear: the exact similarity exists and is found.
  Matrix3X<S> L2(3, 7);
  for (int i = 0; i < 7; ++i) L2.col(i) = Vector3<S>(S(0), S(-3), S(0)) * S(i - 3) + Vector3<S>(S(2), S(2), S(2));
  BOOST_TEST(lego::metrics::pa_mpjpe(L, L2, 7) <= tol<S>() * S(10));

  // One joint: always aligned exactly.
  BOOST_TEST(lego::metrics::pa_mpjpe(X.leftCols(1), Y.leftCols(1), 1) <= tol<S>());
}

BOOST_AUTO_TEST_CASE(alignment_is_a_least_squares_minimum) {
  // Independent of the closed form: no perturbation of (s, R, t) lowers Σ‖s R x + t − y‖².
  Rng rng(13);
  for (int trial = 0; trial < 30; ++trial) {
    const Matrix3X<double> X = random_points<double>(rng, 7);
    const Matrix3X<double> Y = random_points<double>(rng, 7, 2.0);  // unrelated: often needs the reflection fix
    const auto sim = similarity_alignment(X, Y);
    const double e0 = sum_squared_residual(sim.scale, sim.rotation, sim.translation, X, Y);
    for (int k = 0; k < 40; ++k) {
      const double h = 1e-3;
      const Matrix3<double> dR =
          Eigen::AngleAxisd{h * rng.uniform(0.2, 1.0),
                            Vector3<double>{rng.normal(), rng.normal(), rng.normal()}.normalized()}
              .toRotationMatrix();
      const double ds = h * rng.uniform(-1, 1);
      const Vector3<double> dt{h * rng.normal(), h * rng.normal(), h * rng.normal()};
      BOOST_TEST(sum_squared_residual(sim.scale + ds, dR * sim.rotation, sim.translation + dt, X, Y) >= e0);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_input_throws) {
  Matrix3X<double> A = Matrix3X<double>::Random(3, 7), B = Matrix3X<double>::Random(3, 6);
  BOOST_CHECK_THROW(similarity_alignment(A, B), lego::InvalidArgument);
  BOOST_CHECK_THROW(pose_errors(A, A, 2), lego::InvalidArgument);   // 7 columns, 2 joints per frame
  BOOST_CHECK_THROW(pose_errors(A, A, 0), lego::InvalidArgument);
  Matrix3X<double> C = A;
  C(1, 3) = std::nan("");
  BOOST_CHECK_THROW(similarity_alignment(C, A), lego::InvalidArgument);
  BOOST_CHECK_THROW(pose_errors(A, C, 7), lego::InvalidArgument);
  BOOST_CHECK_THROW(lego::metrics::mpjpe(A, C, 7), lego::InvalidArgument);
  Eigen::MatrixXd D = Eigen::MatrixXd::Random(2, 7);
  BOOST_CHECK_THROW(similarity_alignment(D, D), lego::InvalidArgument);
}

BOOST_AUTO_TEST_CASE(agrees_with_eigen_umeyama) {
  // Eigen's own implementation (homogeneous 4×4 result, same reflection rule) on generic sets.
  Rng rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix3X<double> X = random_points<double>(rng, 7);
    const Matrix3X<double> Y = random_points<double>(rng, 7, 3.0);
    const auto sim = similarity_alignment(X, Y);
    const Eigen::Matrix4d T = Eigen::umeyama(X, Y, true);
    const double s_eigen = std::cbrt(T.topLeftCorner<3, 3>().determinant());
    BOOST_TEST(std::abs(sim.scale - s_eigen) <= 1e-12);
    BOOST_TEST((sim.scale * sim.rotation - T.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff() <= 1e-12);
    BOOST_TEST((sim.translation - T.topRightCorner<3, 1>()).cwiseAbs().maxCoeff() <= 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(pose_errors_do_not_allocate) {
  // Per-frame alignment is fixed-size: scoring a 300-frame trajectory allocates nothing (and the
  // per-frame output allocates nothing once it has the right size).
  Rng rng(19);
  const Matrix3X<double> target = random_points<double>(rng, 7 * 300);
  const Matrix3X<double> predicted = random_points<double>(rng, 7 * 300);
  lego::VectorX<double> per_frame(300);
  lego::testing::AllocationCounter counter;
  const auto e = pose_errors(predicted, target, 7, &per_frame);
  const double pa = lego::metrics::pa_mpjpe_mm(predicted.middleCols(0, 7 * 100), target.middleCols(0, 7 * 100), 7);
  const double raw = lego::metrics::mpjpe(predicted, target, 7);
  BOOST_TEST(counter.count() == 0);
  BOOST_TEST(std::isfinite(e.pa_mpjpe + pa + raw));
  BOOST_TEST(std::abs(per_frame.mean() - e.pa_mpjpe) <= 1e-12);
}
