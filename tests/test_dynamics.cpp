#define BOOST_TEST_MODULE dynamics
// dynamics/rnea.hpp: the planar double pendulum's textbook equations of motion; the power balance
// d(T + V)/dt = τ·q̇ on random trees with random bodies along smooth trajectories, with T and V from
// finite differences of forward kinematics (independent of the recursion's velocities); the
// joint-space inertia from unit accelerations is symmetric, positive definite and gives the same
// kinetic energy; float against double; InertiaTpl's rigid join; bad input.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "lego/core/rng.hpp"
#include "lego/dynamics/rnea.hpp"
#include "lego/lie/so3.hpp"
#include "support/random_models.hpp"

using namespace lego;
using V3 = Eigen::Vector3d;

namespace {

// A random body: mass in [0.2, 2], centre of mass near `near`, principal moments that satisfy the
// triangle inequality, random principal axes.
kinematics::Inertia random_body(Rng& rng, const V3& near) {
  kinematics::Inertia I;
  I.mass = rng.uniform(0.2, 2.0);
  I.com = near + 0.1 * testing::random_unit(rng);
  const double a = rng.uniform(0.01, 0.1), b = rng.uniform(0.01, 0.1), c = rng.uniform(std::abs(a - b) + 1e-3, a + b);
  const Eigen::Matrix3d R = testing::random_rotation(rng);
  I.rotational = R * V3(a, b, c).asDiagonal() * R.transpose();
  return I;
}

// A random tree of n joints with a random body on every joint.
kinematics::Model random_dynamic_tree(Rng& rng, int n) {
  const kinematics::Model m = testing::random_tree(rng, n, 0.15).model();
  std::vector<kinematics::Inertia> bodies;
  for (int j = 0; j < n; ++j) bodies.push_back(random_body(rng, m.joint(j).anchor));
  return kinematics::Model(m.joints(), m.frames(), bodies);
}

// Kinetic and potential energy at q(t) from forward kinematics alone: each body's centre-of-mass
// velocity and angular velocity by fourth-order central differences of its placed pose over q(t ± h),
// q(t ± 2h).
template <class Q>
double energy(const kinematics::Model& model, Q&& q_of_t, double t, const V3& gravity) {
  const double h = 1e-4;
  std::vector<kinematics::Data> at(5, kinematics::Data(model));  // t − 2h, t − h, t, t + h, t + 2h
  for (int k = 0; k < 5; ++k) kinematics::fk(model, at[std::size_t(k)], q_of_t(t + (k - 2) * h));
  double T = 0, U = 0;
  for (int j = 0; j < model.num_joints(); ++j) {
    const kinematics::Inertia& I = model.inertia(j);
    SE3 g[5];
    for (int k = 0; k < 5; ++k) g[k] = at[std::size_t(k)].joint_motion(j);
    auto com = [&](int k) { return V3(g[k].R * I.com + g[k].p); };
    auto turn = [&](int from, int to) { return so3::log(Eigen::Matrix3d(g[to].R * g[from].R.transpose())); };
    const V3 v = (8 * (com(3) - com(1)) - (com(4) - com(0))) / (12 * h);
    const V3 omega = (8 * turn(1, 3) - turn(0, 4)) / (12 * h);
    const SE3& gc = g[2];
    const Eigen::Matrix3d Iw = gc.R * I.rotational * gc.R.transpose();
    T += 0.5 * I.mass * v.squaredNorm() + 0.5 * omega.dot(Iw * omega);
    U -= I.mass * gravity.dot(gc.R * I.com + gc.p);
  }
  return T + U;
}

}  // namespace

// Two point masses on massless links in the x–z plane, both hinges about +y (Spong, Hutchinson and
// Vidyasagar's planar elbow arm, with angles φ = −q about −y and gravity along −z).
BOOST_AUTO_TEST_CASE(double_pendulum_textbook) {
  const double l1 = 0.7, l2 = 0.45, m1 = 1.3, m2 = 0.8, g = 9.81;
  std::vector<kinematics::Joint> J(2);
  J[0] = {"shoulder", kinematics::JointType::revolute, -1, V3::UnitY(), V3::Zero()};
  J[1] = {"elbow", kinematics::JointType::revolute, 0, V3::UnitY(), V3(l1, 0, 0)};
  std::vector<kinematics::Inertia> bodies(2);
  bodies[0].mass = m1;
  bodies[0].com = V3(l1, 0, 0);
  bodies[1].mass = m2;
  bodies[1].com = V3(l1 + l2, 0, 0);
  const kinematics::Model model(J, {}, bodies);
  kinematics::Data data(model);
  Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d q(rng.uniform(-3, 3), rng.uniform(-3, 3)), v(rng.uniform(-4, 4), rng.uniform(-4, 4)),
        a(rng.uniform(-9, 9), rng.uniform(-9, 9));
    Eigen::Vector2d tau;
    dynamics::rnea(model, data, q, v, a, dynamics::standard_gravity(), tau);
    const Eigen::Vector2d p = -q, pd = -v, pdd = -a;  // φ about −y
    const double c1 = std::cos(p[0]), c2 = std::cos(p[1]), s2 = std::sin(p[1]), c12 = std::cos(p[0] + p[1]);
    const double t1 = (m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2)) * pdd[0] + m2 * (l2 * l2 + l1 * l2 * c2) * pdd[1] -
                      m2 * l1 * l2 * s2 * (2 * pd[0] * pd[1] + pd[1] * pd[1]) + (m1 + m2) * g * l1 * c1 + m2 * g * l2 * c12;
    const double t2 = m2 * (l2 * l2 + l1 * l2 * c2) * pdd[0] + m2 * l2 * l2 * pdd[1] + m2 * l1 * l2 * s2 * pd[0] * pd[0] + m2 * g * l2 * c12;
    BOOST_TEST(tau[0] == -t1, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(tau[1] == -t2, boost::test_tools::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(power_balance_on_random_trees) {
  Rng rng(17);
  const V3 gravity = dynamics::standard_gravity();
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 9;
    const kinematics::Model model = random_dynamic_tree(rng, n);
    Eigen::VectorXd q0(n), amp(n), w(n), phase(n);
    for (int j = 0; j < n; ++j) q0[j] = rng.uniform(-1, 1), amp[j] = rng.uniform(0.2, 1), w[j] = rng.uniform(0.5, 3), phase[j] = rng.uniform(0, 6);
    auto q_of_t = [&](double t) { return Eigen::VectorXd(q0 + amp.cwiseProduct((w * t + phase).array().sin().matrix())); };
    kinematics::Data data(model);
    for (double t : {0.1, 0.7, 1.3}) {
      const Eigen::VectorXd q = q_of_t(t);
      const Eigen::VectorXd v = amp.cwiseProduct(w).cwiseProduct((w * t + phase).array().cos().matrix());
      const Eigen::VectorXd a = -amp.cwiseProduct(w).cwiseProduct(w).cwiseProduct((w * t + phase).array().sin().matrix());
      Eigen::VectorXd tau(n);
      dynamics::rnea(model, data, q, v, a, gravity, tau);
      const double h = 1e-3;
      auto E = [&](double s) { return energy(model, q_of_t, s, gravity); };
      const double dE = (8 * (E(t + h) - E(t - h)) - (E(t + 2 * h) - E(t - 2 * h))) / (12 * h);
      const double power = tau.dot(v);
      BOOST_TEST(std::abs(dE - power) <= 1e-6 * (1 + std::abs(power)), "trial " << trial << " t " << t << ": dE/dt " << dE << ", τ·q̇ " << power);
    }
  }
}

BOOST_AUTO_TEST_CASE(joint_space_inertia_is_symmetric_positive_definite) {
  Rng rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 3 + trial % 8;
    const kinematics::Model model = random_dynamic_tree(rng, n);
    kinematics::Data data(model);
    Eigen::VectorXd q(n), v(n);
    for (int j = 0; j < n; ++j) q[j] = rng.uniform(-2, 2), v[j] = rng.uniform(-1, 1);
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd tau(n), bias(n);
    for (int i = 0; i < n; ++i)
      dynamics::rnea(model, data, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Unit(n, i), V3::Zero(), M.col(i));
    BOOST_TEST((M - M.transpose()).cwiseAbs().maxCoeff() < 1e-12 * (1 + M.cwiseAbs().maxCoeff()));
    BOOST_TEST((Eigen::LLT<Eigen::MatrixXd>(M).info() == Eigen::Success));
    // ½ q̇ᵀ M q̇ is the kinetic energy from finite differences (no gravity).
    auto q_of_t = [&](double t) { return Eigen::VectorXd(q + t * v); };
    const double T = energy(model, q_of_t, 0.0, V3::Zero());
    BOOST_TEST(0.5 * v.dot(M * v) == T, boost::test_tools::tolerance(1e-6));
    // Linearity in q̈: τ(q̈) − τ(0) = M q̈.
    const Eigen::VectorXd a = Eigen::VectorXd::Random(n);
    dynamics::rnea(model, data, q, v, a, V3(0, 0, -9.81), tau);
    dynamics::rnea(model, data, q, v, Eigen::VectorXd::Zero(n), V3(0, 0, -9.81), bias);
    BOOST_TEST((tau - bias - M * a).cwiseAbs().maxCoeff() < 1e-10 * (1 + tau.cwiseAbs().maxCoeff()));
  }
}

BOOST_AUTO_TEST_CASE(float_agrees_with_double_and_massless_models) {
  Rng rng(29);
  const kinematics::Model model = random_dynamic_tree(rng, 8);
  const kinematics::ModelTpl<float> mf = model.cast<float>();
  kinematics::Data data(model);
  kinematics::DataTpl<float> df(mf);
  Eigen::VectorXd q = Eigen::VectorXd::Random(8), v = Eigen::VectorXd::Random(8), a = Eigen::VectorXd::Random(8), tau(8);
  Eigen::VectorXf tf(8);
  dynamics::rnea(model, data, q, v, a, dynamics::standard_gravity(), tau);
  dynamics::rnea(mf, df, q.cast<float>(), v.cast<float>(), a.cast<float>(), dynamics::standard_gravity<float>(), tf);
  BOOST_TEST((tf.cast<double>() - tau).cwiseAbs().maxCoeff() < 1e-4 * (1 + tau.cwiseAbs().maxCoeff()));
  const kinematics::Model massless(model.joints(), model.frames());
  kinematics::Data dm(massless);
  dynamics::rnea(massless, dm, q, v, a, dynamics::standard_gravity(), tau);
  BOOST_TEST(tau.isZero());
}

BOOST_AUTO_TEST_CASE(rigid_join_and_bad_input) {
  kinematics::Inertia a, b;
  a.mass = 1;
  a.com = V3(1, 0, 0);
  b.mass = 3;
  b.com = V3(-1, 0, 0);
  const kinematics::Inertia c = a + b;
  BOOST_TEST(c.mass == 4.0);
  BOOST_TEST((c.com - V3(-0.5, 0, 0)).norm() < 1e-15);
  // Two points 2 apart: about their centre, I_yy = I_zz = 1·1.5² + 3·0.5² = 3, I_xx = 0.
  BOOST_TEST((c.rotational - V3(0, 3, 3).asDiagonal().toDenseMatrix()).norm() < 1e-14);

  Rng rng(31);
  const kinematics::Model model = random_dynamic_tree(rng, 4);
  kinematics::Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4), tau(4);
  BOOST_CHECK_THROW(dynamics::rnea(model, data, q, Eigen::VectorXd::Zero(3), q, dynamics::standard_gravity(), tau), InvalidArgument);
  Eigen::VectorXd nan = q;
  nan[1] = std::nan("");
  // A non-finite velocity or acceleration (found during the forward pass) is named, and tau is left as it was.
  tau.setConstant(7);
  const auto message_of = [&](const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
    try {
      dynamics::rnea(model, data, q, v, a, dynamics::standard_gravity(), tau);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  BOOST_TEST(message_of(nan, q) == "rnea: the velocity is not finite");
  BOOST_TEST(message_of(q, nan) == "rnea: the acceleration is not finite");
  BOOST_TEST((tau.array() == 7).all());
  BOOST_CHECK_THROW(dynamics::rnea(model, data, nan, q, q, dynamics::standard_gravity(), tau), InvalidArgument);
  Eigen::VectorXd short_tau(3);
  BOOST_CHECK_THROW(dynamics::rnea(model, data, q, q, q, dynamics::standard_gravity(), short_tau), InvalidArgument);
  std::vector<kinematics::Inertia> bodies = model.inertias();
  bodies[2].mass = -1;
  BOOST_CHECK_THROW(kinematics::Model(model.joints(), model.frames(), bodies), InvalidArgument);
  bodies[2].mass = 1;
  bodies[2].rotational(0, 1) += 1;
  BOOST_CHECK_THROW(kinematics::Model(model.joints(), model.frames(), bodies), InvalidArgument);
  bodies.pop_back();
  BOOST_CHECK_THROW(kinematics::Model(model.joints(), model.frames(), bodies), InvalidArgument);
}
