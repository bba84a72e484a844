#define BOOST_TEST_MODULE metrics_scipy
#include <boost/test/unit_test.hpp>

// Procrustes and PA-MPJPE against independent numpy/scipy implementations
// (tests/procrustes_reference.py), run as a child process on random point sets written here.
// Usage: test_metrics_scipy -- PYTHON ; skipped (with the reason) when no python3 with scipy is given.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lego/core/rng.hpp"
#include "lego/metrics/mpjpe.hpp"
#include "lego/metrics/procrustes.hpp"

namespace utf = boost::unit_test;
using lego::Matrix3;
using lego::Matrix3X;
using lego::Rng;
using lego::Vector3;

namespace {

constexpr int kSets = 300;
constexpr int kJoints = 7;
constexpr int kFrames = 40;
constexpr double kTol = 1e-10;

std::string python() {
  auto& suite = utf::framework::master_test_suite();
  return suite.argc >= 2 ? suite.argv[1] : "";
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Skips the test (printing why) unless a python3 that imports numpy and scipy was given.
boost::test_tools::assertion_result scipy_available(utf::test_unit_id) {
  boost::test_tools::assertion_result ok(true);
  const std::string py = python();
  if (py.empty()) {
    ok = false;
    ok.message() << "skipped: no python3 with scipy found at configure time";
  } else if (std::system((quoted(py) + " -c 'import numpy, scipy.spatial' >/dev/null 2>&1").c_str()) != 0) {
    ok = false;
    ok.message() << "skipped: " << py << " cannot import numpy and scipy";
  }
  if (!ok) std::cout << "test_metrics_scipy " << ok.message().str() << std::endl;
  return ok;
}

void write_rows(std::ostream& os, const Matrix3X<double>& M) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < M.cols(); ++c) os << M(r, c) << ' ';
}

Matrix3X<double> random_points(Rng& rng, int n, double half_width) {
  Matrix3X<double> P(3, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 3; ++i) P(i, j) = rng.uniform(-half_width, half_width);
  return P;
}

// Three kinds of pairs: unrelated (the reflection fix fires often), a noisy similar copy, a noisy
// mirrored copy (the fix fires and matters).
Matrix3X<double> partner(Rng& rng, const Matrix3X<double>& X, int kind) {
  if (kind == 0) return random_points(rng, int(X.cols()), 2.0);
  Vector3<double> axis{rng.normal(), rng.normal(), rng.normal()};
  const Matrix3<double> R = Eigen::AngleAxisd(rng.uniform(-3.1, 3.1), axis.normalized()).toRotationMatrix();
  const double s = rng.uniform(0.3, 3.0);
  const Vector3<double> t{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
  Matrix3X<double> Y(3, X.cols());
  for (int i = 0; i < X.cols(); ++i) {
    Vector3<double> x = X.col(i);
    if (kind == 2) x(1) = -x(1);
    Y.col(i) = s * R * x + t + 0.05 * Vector3<double>{rng.normal(), rng.normal(), rng.normal()};
  }
  return Y;
}

// Centred, unit Frobenius norm (scipy.spatial.procrustes' standardisation).
Matrix3X<double> standardised(const Matrix3X<double>& A) {
  Matrix3X<double> B = A.colwise() - A.rowwise().mean();
  return B / B.norm();
}

}  // namespace

BOOST_AUTO_TEST_CASE(matches_numpy_and_scipy, *utf::precondition(scipy_available)) {
  Rng rng(20260611);
  std::vector<Matrix3X<double>> X(kSets), Y(kSets);
  for (int k = 0; k < kSets; ++k) {
    X[k] = random_points(rng, kJoints, 1.0);
    Y[k] = partner(rng, X[k], k % 3);
  }
  // A trajectory: a noisy, per-frame differently transformed copy of a random target.
  Matrix3X<double> target(3, kJoints * kFrames), predicted(3, kJoints * kFrames);
  for (int f = 0; f < kFrames; ++f) {
    const Matrix3X<double> T = random_points(rng, kJoints, 0.4);
    target.middleCols(f * kJoints, kJoints) = T;
    predicted.middleCols(f * kJoints, kJoints) = partner(rng, T, 1 + f % 2);
  }

  const std::string dir = LEGO_BINARY_DIR;
  const std::string in = dir + "/test_metrics_scipy.in.txt", out = dir + "/test_metrics_scipy.out.txt";
  {
    std::ofstream os(in);
    os << std::setprecision(17);
    os << kSets << ' ' << kJoints << '\n';
    for (int k = 0; k < kSets; ++k) {
      write_rows(os, X[k]);
      write_rows(os, Y[k]);
      os << '\n';
    }
    os << kFrames << ' ' << kJoints << '\n';
    write_rows(os, predicted);
    os << '\n';
    write_rows(os, target);
    os << '\n';
    BOOST_REQUIRE(os.good());
  }
  std::remove(out.c_str());
  const std::string script = std::string(LEGO_SOURCE_DIR) + "/tests/procrustes_reference.py";
  const std::string cmd = quoted(python()) + " " + quoted(script) + " " + quoted(in) + " " + quoted(out);
  BOOST_REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, "reference script failed: " << cmd);

  std::ifstream is(out);
  BOOST_REQUIRE(is.good());
  int reflections = 0;
  double worst_ours = 0, worst_scipy = 0;
  for (int k = 0; k < kSets; ++k) {
    const auto sim = lego::metrics::similarity_alignment(X[k], Y[k]);
    double s;
    Matrix3<double> R;
    Vector3<double> t;
    Matrix3X<double> aligned_ref(3, kJoints), aligned(3, kJoints), scipy_aligned(3, kJoints);
    is >> s;
    for (int i = 0; i < 9; ++i) is >> R(i / 3, i % 3);
    for (int i = 0; i < 3; ++i) is >> t(i);
    for (int i = 0; i < 3 * kJoints; ++i) is >> aligned_ref(i / kJoints, i % kJoints);
    double disparity, det;
    is >> disparity >> det;
    for (int i = 0; i < 3 * kJoints; ++i) is >> scipy_aligned(i / kJoints, i % kJoints);
    BOOST_REQUIRE(is.good());

    // Direct numpy Umeyama (SPIN's compute_similarity_transform).
    lego::metrics::transform_points(sim, X[k], aligned);
    BOOST_TEST(std::abs(sim.scale - s) <= kTol);
    BOOST_TEST((sim.rotation - R).cwiseAbs().maxCoeff() <= kTol);
    BOOST_TEST((sim.translation - t).cwiseAbs().maxCoeff() <= kTol);
    BOOST_TEST((aligned - aligned_ref).cwiseAbs().maxCoeff() <= kTol);
    worst_ours = std::max(worst_ours, (aligned - aligned_ref).cwiseAbs().maxCoeff());

    // scipy.spatial.procrustes: same standardisation, but its fit may use a reflection.
    const Matrix3X<double> Xs = standardised(X[k]), Ys = standardised(Y[k]);
    const auto sim_s = lego::metrics::similarity_alignment(Xs, Ys);
    Matrix3X<double> fitted(3, kJoints);
    lego::metrics::transform_points(sim_s, Xs, fitted);
    const double ours = (fitted - Ys).squaredNorm();
    if (det > 0) {
      BOOST_TEST(std::abs(ours - disparity) <= kTol);
      BOOST_TEST((fitted - scipy_aligned).cwiseAbs().maxCoeff() <= kTol);
      worst_scipy = std::max(worst_scipy, (fitted - scipy_aligned).cwiseAbs().maxCoeff());
    } else {
      ++reflections;
      // A proper rotation can only do worse than scipy's reflection-allowed optimum.
      BOOST_TEST(ours >= disparity - kTol);
      if (k % 3 == 2) BOOST_TEST(ours > disparity + 1e-3);  // mirrored copies: strictly worse
    }
  }
  double pa_ref, raw_ref;
  is >> pa_ref >> raw_ref;
  BOOST_REQUIRE(!is.fail());
  const auto e = lego::metrics::pose_errors(predicted, target, kJoints);
  BOOST_TEST(std::abs(e.pa_mpjpe - pa_ref) <= kTol);
  BOOST_TEST(std::abs(e.mpjpe - raw_ref) <= kTol);
  BOOST_TEST(e.pa_mpjpe > 0.01);  // the noise and mirrored frames leave a real residual
  // Every mirrored pair needs the fix; the comparison must have exercised both branches.
  BOOST_TEST(reflections >= kSets / 3);
  BOOST_TEST(reflections < kSets);
  std::cout << "test_metrics_scipy: " << kSets << " sets (" << reflections
            << " where scipy reflects), max |ours - numpy| = " << worst_ours
            << ", max |ours - scipy| (proper cases) = " << worst_scipy << ", PA-MPJPE " << e.pa_mpjpe
            << " vs " << pa_ref << ", MPJPE " << e.mpjpe << " vs " << raw_ref << std::endl;
}
