#define BOOST_TEST_MODULE lie
#include <boost/mpl/list.hpp>
#include <boost/test/unit_test.hpp>

#include "lego/core/rng.hpp"
#include "lego/lie/screw.hpp"

using namespace lego;
using Scalars = boost::mpl::list<float, double>;

namespace {

template <class S>
S tol() { return std::is_same_v<S, float> ? S(2e-5) : S(1e-12); }

template <class S>
Vector3<S> random_vector(Rng& rng, double scale = 1) {
  return (scale * Eigen::Vector3d{rng.normal(), rng.normal(), rng.normal()}).cast<S>();
}

template <class S>
Matrix3<S> random_rotation(Rng& rng) {
  return Eigen::Quaterniond{rng.normal(), rng.normal(), rng.normal(), rng.normal()}.normalized()
      .toRotationMatrix().cast<S>();
}

// The angles where closed forms break down, seeded on purpose (Sophus-style).
template <class S>
std::vector<S> edge_angles() {
  const S pi = ScalarTraits<S>::pi();
  return {S(0), S(1e-9), S(1e-5), ScalarTraits<S>::small_angle(), S(0.5), S(2), pi - S(1e-3), pi - S(1e-9), pi};
}

template <class S>
bool orthonormal(const Matrix3<S>& R) {
  return (R.transpose() * R - Matrix3<S>::Identity()).norm() < 10 * tol<S>() && std::abs(R.determinant() - 1) < 10 * tol<S>();
}

}  // namespace

BOOST_AUTO_TEST_CASE_TEMPLATE(hat_vee, S, Scalars) {
  Rng rng(1);
  for (int i = 0; i < 100; ++i) {
    const Vector3<S> w = random_vector<S>(rng), x = random_vector<S>(rng);
    BOOST_TEST((so3::hat(w) * x - w.cross(x)).norm() < tol<S>() * 10);
    BOOST_TEST((so3::vee(so3::hat(w)) - w).norm() == S(0));
    Vector6<S> xi;
    xi << w, x;
    BOOST_TEST((se3::vee(se3::hat(xi)) - xi).norm() == S(0));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(so3_exp_log_round_trip, S, Scalars) {
  Rng rng(2);
  for (int i = 0; i < 500; ++i) {
    const Matrix3<S> R = random_rotation<S>(rng);
    const Vector3<S> w = so3::log(R);
    BOOST_TEST(w.norm() <= ScalarTraits<S>::pi() + tol<S>());
    BOOST_TEST((so3::exp(w) - R).norm() < 10 * tol<S>());
  }
  // Edge angles about random axes: log∘exp = id (θ < π) and exp∘log = id (all).
  for (S theta : edge_angles<S>()) {
    for (int i = 0; i < 20; ++i) {
      const Vector3<S> axis = random_vector<S>(rng).normalized();
      const Vector3<S> w = theta * axis;
      const Matrix3<S> R = so3::exp(w);
      BOOST_TEST(orthonormal(R));
      const Vector3<S> back = so3::log(R);
      BOOST_TEST(back.allFinite());
      BOOST_TEST((so3::exp(back) - R).norm() < 10 * tol<S>());
      if (theta < ScalarTraits<S>::pi() - S(1e-2)) {
        BOOST_TEST((back - w).norm() < 10 * tol<S>() * (1 + theta));
      } else {
        // At π, ±axis·π are the same rotation; the angle must be right either way.
        BOOST_TEST(std::abs(back.norm() - theta) < S(100) * tol<S>() + S(2e-9));
        BOOST_TEST(std::abs(std::abs(back.normalized().dot(axis)) - 1) < S(100) * tol<S>());
      }
    }
  }
  // Exactly π about the coordinate axes (a rotation matrix with integer entries).
  for (int k = 0; k < 3; ++k) {
    const Matrix3<S> R = Eigen::AngleAxis<S>(ScalarTraits<S>::pi(), Vector3<S>::Unit(k)).toRotationMatrix();
    const Vector3<S> w = so3::log(R);
    BOOST_TEST(std::abs(std::abs(w[k]) - ScalarTraits<S>::pi()) < 10 * tol<S>());
    BOOST_TEST((so3::exp(w) - R).norm() < 10 * tol<S>());
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(so3_exp_is_rodrigues_against_eigen, S, Scalars) {
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const Vector3<S> w = random_vector<S>(rng, 1.5);
    const Matrix3<S> ref = Eigen::AngleAxis<S>(w.norm(), w.normalized()).toRotationMatrix();
    BOOST_TEST((so3::exp(w) - ref).norm() < 10 * tol<S>());
  }
}

BOOST_AUTO_TEST_CASE(modern_robotics_golden_values) {
  // Lynch & Park, Modern Robotics, library examples: MatrixExp3, MatrixLog3, MatrixExp6, MatrixLog6,
  // Adjoint, ScrewToAxis.
  Eigen::Matrix3d expected;
  expected << -0.69492056, 0.71352099, 0.08929286,
              -0.19200697, -0.30378504, 0.93319235,
               0.69297817, 0.6313497, 0.34810748;
  BOOST_TEST((so3::exp(Eigen::Vector3d(1, 2, 3)) - expected).cwiseAbs().maxCoeff() < 1e-8);

  Eigen::Matrix3d R;
  R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  BOOST_TEST((so3::log(R) - Eigen::Vector3d(1.20919958, 1.20919958, 1.20919958)).cwiseAbs().maxCoeff() < 1e-8);

  Eigen::Matrix4d T;
  T << 1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 3, 0, 0, 0, 1;
  Vector6<double> xi;
  xi << 1.57079632, 0, 0, 0, 2.35619449, 2.35619449;
  BOOST_TEST((se3::exp(xi).matrix() - T).cwiseAbs().maxCoeff() < 1e-7);  // inputs given to 8 digits
  Vector6<double> log_expected;
  log_expected << 1.57079633, 0, 0, 0, 2.35619449, 2.35619449;
  BOOST_TEST((se3::log(SE3::from_matrix(T)) - log_expected).cwiseAbs().maxCoeff() < 1e-8);

  Matrix6<double> Ad;
  Ad << 1, 0, 0, 0, 0, 0,
        0, 0, -1, 0, 0, 0,
        0, 1, 0, 0, 0, 0,
        0, 0, 3, 1, 0, 0,
        3, 0, 0, 0, 0, -1,
        0, 0, 0, 0, 1, 0;
  BOOST_TEST((se3::adjoint(SE3::from_matrix(T)) - Ad).cwiseAbs().maxCoeff() < 1e-12);

  Vector6<double> S_expected;
  S_expected << 0, 0, 1, 0, -3, 2;
  BOOST_TEST((screw::twist(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(3, 0, 0), 2.0) - S_expected).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(modern_robotics_fkin_space_and_jacobian_space) {
  // FKinSpace example: M, three screw axes (the third with pitch 0.1), θ = (π/2, 3, π).
  Eigen::Matrix4d M;
  M << -1, 0, 0, 0, 0, 1, 0, 6, 0, 0, -1, 2, 0, 0, 0, 1;
  Eigen::Matrix<double, 6, 3> Slist;
  Slist.col(0) << 0, 0, 1, 4, 0, 0;
  Slist.col(1) << 0, 0, 0, 0, 1, 0;
  Slist.col(2) << 0, 0, -1, -6, 0, -0.1;
  const double pi = ScalarTraits<double>::pi();
  const Eigen::Vector3d theta(pi / 2, 3, pi);
  SE3 T;
  for (int i = 0; i < 3; ++i) T = T * se3::exp(Slist.col(i) * theta[i]);
  T = T * SE3::from_matrix(M);
  Eigen::Matrix4d expected;
  expected << 0, 1, 0, -5, 1, 0, 0, 4, 0, 0, -1, 1.68584073, 0, 0, 0, 1;
  BOOST_TEST((T.matrix() - expected).cwiseAbs().maxCoeff() < 1e-8);

  // The same third joint as a screw (ω, q, h): ω = -z, q = (0, 6, 0), h = 0.1.
  const SE3 E = screw::exp(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 6, 0), 0.1, pi);
  BOOST_TEST((E.matrix() - se3::exp(Slist.col(2) * pi).matrix()).cwiseAbs().maxCoeff() < 1e-12);

  // JacobianSpace example: J_i = Ad(exp(S1θ1)···exp(S_{i-1}θ_{i-1})) S_i.
  Eigen::Matrix<double, 6, 4> S4;
  S4.col(0) << 0, 0, 1, 0, 0.2, 0.2;
  S4.col(1) << 1, 0, 0, 2, 0, 3;
  S4.col(2) << 0, 1, 0, 0, 2, 1;
  S4.col(3) << 1, 0, 0, 0.2, 0.3, 0.4;
  const Eigen::Vector4d th(0.2, 1.1, 0.1, 1.2);
  Eigen::Matrix<double, 6, 4> J, Jexpected;
  SE3 G;
  for (int i = 0; i < 4; ++i) {
    J.col(i) = se3::adjoint_act(G, S4.col(i));
    BOOST_TEST((J.col(i) - se3::adjoint(G) * S4.col(i)).norm() < 1e-12);
    G = G * se3::exp(S4.col(i) * th[i]);
  }
  Jexpected << 0, 0.98006658, -0.09011564, 0.95749426,
               0, 0.19866933, 0.4445544, 0.28487557,
               1, 0, 0.89120736, -0.04528405,
               0, 1.95218638, -2.21635216, -0.51161537,
               0.2, 0.43654132, -2.43712573, 2.77535713,
               0.2, 2.96026613, 3.23573065, 2.22512443;
  BOOST_TEST((J - Jexpected).cwiseAbs().maxCoeff() < 1e-7);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(se3_properties, S, Scalars) {
  Rng rng(4);
  for (int i = 0; i < 300; ++i) {
    const SE3Tpl<S> T{random_rotation<S>(rng), random_vector<S>(rng)};
    Vector6<S> xi;
    xi << random_vector<S>(rng), random_vector<S>(rng);
    // Inverse and composition.
    BOOST_TEST(((T * T.inverse()).matrix() - Matrix4<S>::Identity()).norm() < 10 * tol<S>());
    const SE3Tpl<S> U{random_rotation<S>(rng), random_vector<S>(rng)};
    BOOST_TEST(((T * U).matrix() - T.matrix() * U.matrix()).norm() < 10 * tol<S>());
    BOOST_TEST((T.inverse().matrix() - T.matrix().inverse()).norm() < 100 * tol<S>());
    // Ad_T ξ^ = T ξ^ T⁻¹, and exp(Ad_T ξ) = T exp(ξ) T⁻¹.
    const Matrix4<S> lhs = se3::hat(se3::adjoint(T) * xi);
    const Matrix4<S> rhs = T.matrix() * se3::hat(xi) * T.inverse().matrix();
    BOOST_TEST((lhs - rhs).norm() < 100 * tol<S>());
    BOOST_TEST((se3::exp(se3::adjoint(T) * xi).matrix() - (T * se3::exp(xi) * T.inverse()).matrix()).norm() <
               1000 * tol<S>());
    // exp ∘ log = id, and log ∘ exp = id inside |ω| < π.
    BOOST_TEST((se3::exp(se3::log(T)).matrix() - T.matrix()).norm() < 100 * tol<S>());
    if (xi.template head<3>().norm() < S(3))
      BOOST_TEST((se3::log(se3::exp(xi)) - xi).norm() < 1000 * tol<S>());
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(se3_exp_matches_matrix_exponential, S, Scalars) {
  // exp([ξ]) against a truncated power series of the 4×4 matrix (independent of the closed form).
  Rng rng(5);
  for (S theta : edge_angles<S>()) {
    Vector6<S> xi;
    xi << theta * random_vector<S>(rng).normalized(), random_vector<S>(rng);
    const Eigen::Matrix4d X = se3::hat(xi).template cast<double>();
    Eigen::Matrix4d sum = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
    for (int k = 1; k < 60; ++k) {
      term = term * X / double(k);
      sum += term;
    }
    BOOST_TEST((se3::exp(xi).matrix().template cast<double>() - sum).norm() < 100 * double(tol<S>()));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(screw_exp_equals_twist_exp, S, Scalars) {
  Rng rng(6);
  for (int i = 0; i < 200; ++i) {
    const Vector3<S> w = random_vector<S>(rng).normalized(), q = random_vector<S>(rng);
    const S h = S(rng.uniform(-0.5, 0.5)), theta = S(rng.uniform(-4, 4));
    const SE3Tpl<S> a = screw::exp(w, q, h, theta);
    const SE3Tpl<S> b = se3::exp(screw::twist(w, q, h) * theta);
    BOOST_TEST((a.matrix() - b.matrix()).norm() < 100 * tol<S>());
    // A revolute screw leaves its axis fixed: every point q + t ω is a fixed point.
    const Vector3<S> on_axis = q + S(0.7) * w;
    BOOST_TEST((screw::exp(w, q, S(0), theta).act(on_axis) - on_axis).norm() < 100 * tol<S>());
  }
  // A translation twist moves by θ v.
  const Vector3<S> v(0, 0, 1);
  BOOST_TEST((se3::exp(screw::translation_twist(v) * S(0.3)).p - S(0.3) * v).norm() < tol<S>());
}

BOOST_AUTO_TEST_CASE_TEMPLATE(so3_jacobians_against_finite_differences, S, Scalars) {
  // Central differences in double on the Scalar's function; float checks the float code path at float accuracy.
  Rng rng(7);
  const double h = std::is_same_v<S, float> ? 1e-3 : 1e-6;
  const double accuracy = std::is_same_v<S, float> ? 2e-2 : 1e-8;
  for (S theta : edge_angles<S>()) {
    if (theta > ScalarTraits<S>::pi() - S(0.1)) continue;  // J_r⁻¹ and log's chart end at π
    const Vector3<S> w = theta * random_vector<S>(rng).normalized();
    Matrix3<S> Jr, Jrinv;
    const Matrix3<S> R = so3::exp(w, &Jr);
    so3::log(R, &Jrinv);
    Eigen::Matrix3d fd_exp, fd_log;
    for (int k = 0; k < 3; ++k) {
      const Vector3<S> d = (h * Eigen::Vector3d::Unit(k)).cast<S>();
      // exp(w + d) = exp(w) exp(J_r d)  ⇒  J_r e_k ≈ log(exp(w)ᵀ exp(w + h e_k)) / h (central).
      fd_exp.col(k) = (so3::log(Matrix3<S>(R.transpose() * so3::exp(Vector3<S>(w + d)))) -
                       so3::log(Matrix3<S>(R.transpose() * so3::exp(Vector3<S>(w - d)))))
                          .template cast<double>() / (2 * h);
      // log(R exp(d)) ≈ w + J_r⁻¹ d.
      fd_log.col(k) = (so3::log(Matrix3<S>(R * so3::exp(d))) - so3::log(Matrix3<S>(R * so3::exp(Vector3<S>(-d)))))
                          .template cast<double>() / (2 * h);
    }
    BOOST_TEST((fd_exp - Jr.template cast<double>()).norm() < accuracy, "θ = " << theta);
    BOOST_TEST((fd_log - Jrinv.template cast<double>()).norm() < accuracy, "θ = " << theta);
    BOOST_TEST(((Jr * Jrinv) - Matrix3<S>::Identity()).norm() < 100 * tol<S>());
    BOOST_TEST((so3::left_jacobian(w) - Jr.transpose()).norm() < 10 * tol<S>());
    BOOST_TEST((so3::left_jacobian_inverse(w) - Jrinv.transpose()).norm() < 10 * tol<S>());
  }
}

BOOST_AUTO_TEST_CASE(quaternion_order_is_wxyz) {
  // 90° about z: (w, x, y, z) = (cos 45°, 0, 0, sin 45°).
  const double c = std::sqrt(0.5);
  const Eigen::Matrix3d R = rotation_from_wxyz(c, 0.0, 0.0, c);
  BOOST_TEST((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  // Not normalised on input: normalised on the way.
  BOOST_TEST((rotation_from_wxyz(2.0, 0.0, 0.0, 0.0) - Eigen::Matrix3d::Identity()).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(rpy_is_z_then_y_then_x_fixed_axes, S, Scalars) {
  // R = Rz(yaw) Ry(pitch) Rx(roll), against the elementary matrices written out.
  const S r = S(0.3), p = S(-1.1), y = S(2.4);
  using std::cos;
  using std::sin;
  Matrix3<S> Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, cos(r), -sin(r), 0, sin(r), cos(r);
  Ry << cos(p), 0, sin(p), 0, 1, 0, -sin(p), 0, cos(p);
  Rz << cos(y), -sin(y), 0, sin(y), cos(y), 0, 0, 0, 1;
  BOOST_TEST((rotation_from_rpy(r, p, y) - Rz * Ry * Rx).cwiseAbs().maxCoeff() < 10 * tol<S>());
  // Roll alone of 90° takes y to z.
  const Matrix3<S> R = rotation_from_rpy(S(std::acos(-1.0) / 2), S(0), S(0));
  BOOST_TEST((R * Vector3<S>::UnitY() - Vector3<S>::UnitZ()).norm() < 10 * tol<S>());
}
