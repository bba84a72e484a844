#define BOOST_TEST_MODULE kinematics
#include <boost/mpl/list.hpp>
#include "support/count_allocations.hpp"  // first: it configures Eigen

#include <boost/test/unit_test.hpp>

#include "lego/kinematics/fk.hpp"
#include "support/random_models.hpp"

using namespace lego;
using namespace lego::kinematics;
using lego::testing::random_tree;

BOOST_AUTO_TEST_CASE(fk_matches_body_frame_recursion_on_random_trees) {
  // The screw model (world axes at the reference) against the classical recursion over body frames.
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const auto tree = random_tree(rng, 1 + int(rng.below(25)));
    const Model model = tree.model();
    Data data(model);
    for (int k = 0; k < 5; ++k) {
      Eigen::VectorXd q(model.num_joints());
      for (int j = 0; j < q.size(); ++j) q[j] = rng.uniform(-3, 3);
      fk(model, data, q);
      const std::vector<SE3> T = tree.world(q);
      for (int j = 0; j < model.num_joints(); ++j) {
        // Body j's pose = g_j · (its pose at q = 0); its axis moves with its parent only.
        const SE3 T0 = tree.world(Eigen::VectorXd::Zero(q.size()))[j];
        BOOST_TEST(((data.joint_motion(j) * T0).matrix() - T[j].matrix()).norm() < 1e-12);
        BOOST_TEST((data.axis.col(j) - T[j].R * tree.bodies[j].axis).norm() < 1e-12);
        if (tree.bodies[j].type == JointType::revolute) BOOST_TEST((data.anchor.col(j) - T[j].p).norm() < 1e-12);
      }
      for (int f = 0; f < model.num_frames(); ++f) {
        const auto& [b, x] = tree.points[f];
        BOOST_TEST((data.frame_pose[f].p - T[b].act(x)).norm() < 1e-12);
        BOOST_TEST((data.frame_pose[f].R - T[b].R).norm() < 1e-12);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(ur5_textbook_forward_kinematics) {
  // Modern Robotics Example 4.5 (UR5): θ2 = -π/2, θ5 = π/2, all else 0.
  const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;
  const Eigen::Vector3d Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  std::vector<Joint> J(6);
  const Eigen::Vector3d axes[6] = {Z, Y, Y, Y, -Z, Y};
  const Eigen::Vector3d anchors[6] = {{0, 0, 0}, {0, 0, H1}, {L1, 0, H1}, {L1 + L2, 0, H1}, {L1 + L2, W1, 0},
                                      {L1 + L2, 0, H1 - H2}};
  for (int i = 0; i < 6; ++i) {
    J[i].name = "j" + std::to_string(i + 1);
    J[i].parent = i - 1;
    J[i].axis = axes[i];
    J[i].anchor = anchors[i];
  }
  Eigen::Matrix4d M;
  M << -1, 0, 0, L1 + L2, 0, 0, 1, W1 + W2, 0, 1, 0, H1 - H2, 0, 0, 0, 1;
  const Model model(J, {{"ee", 5, SE3::from_matrix(M)}});
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[1] = -ScalarTraits<double>::pi() / 2;
  q[4] = ScalarTraits<double>::pi() / 2;
  fk(model, data, q);
  Eigen::Matrix4d expected;
  expected << 0, -1, 0, 0.095, 1, 0, 0, 0.109, 0, 0, 1, 0.988, 0, 0, 0, 1;
  BOOST_TEST((data.frame_pose[0].matrix() - expected).cwiseAbs().maxCoeff() < 1e-12);
}

BOOST_AUTO_TEST_CASE(reference_offsets_shift_the_zero) {
  // A joint with reference r is at its given axis/anchor when q = r (MJCF `ref`).
  Joint a;
  a.name = "a";
  a.axis = Eigen::Vector3d::UnitZ();
  a.reference = 0.5;
  const Model model({a}, {{"tip", 0, SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0))}});
  Data data(model);
  fk(model, data, Eigen::VectorXd::Constant(1, 0.5));
  BOOST_TEST((data.frame_pose[0].p - Eigen::Vector3d(1, 0, 0)).norm() < 1e-15);
  fk(model, data, Eigen::VectorXd::Constant(1, 0.5 + ScalarTraits<double>::pi() / 2));
  BOOST_TEST((data.frame_pose[0].p - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(jacobians_against_finite_differences) {
  Rng rng(12);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Model model = random_tree(rng, 1 + int(rng.below(20)), 0.3).model();
    Data data(model), probe(model);
    const int n = model.num_joints();
    Eigen::VectorXd q(n);
    for (int j = 0; j < n; ++j) q[j] = rng.uniform(-2, 2);
    fk(model, data, q);
    Matrix3X<double> Jp(3, n);
    Matrix6X<double> Js(3 + 3, n), Jf(6, n);
    space_jacobian(model, data, Js);
    for (int f = 0; f < model.num_frames(); ++f) {
      frame_point_jacobian(model, data, f, Jp);
      frame_space_jacobian(model, data, f, Jf);
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        fk(model, probe, qp);
        const SE3 Tp = probe.frame_pose[f];
        fk(model, probe, qm);
        const SE3 Tm = probe.frame_pose[f];
        const Eigen::Vector3d dp = (Tp.p - Tm.p) / (2 * h);
        BOOST_TEST((Jp.col(j) - dp).norm() < 1e-8);
        // Space twist: dT/dq_j T⁻¹ = [ξ_j].
        const Eigen::Matrix4d dT = (Tp.matrix() - Tm.matrix()) / (2 * h);
        const Vector6<double> xi = se3::vee(Eigen::Matrix4d(dT * data.frame_pose[f].inverse().matrix()));
        BOOST_TEST((Jf.col(j) - xi).norm() < 1e-7);
        if (Jf.col(j).norm() > 0) BOOST_TEST((Jf.col(j) - Js.col(j)).norm() == 0.0);
      }
    }
  }
}

using Scalars = boost::mpl::list<float, double>;

BOOST_AUTO_TEST_CASE_TEMPLATE(no_allocation_after_data_is_built, S, Scalars) {
  const ModelTpl<S> model = lego::testing::humanoid_upper_body().cast<S>();
  DataTpl<S> data(model);
  VectorX<S> q = VectorX<S>::Zero(model.num_joints());
  Matrix3X<S> J(3, model.num_joints());
  Matrix6X<S> Js(6, model.num_joints());
  lego::testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    q[k % q.size()] = S(0.01) * S(k);
    fk(model, data, q);
    for (int f = 0; f < model.num_frames(); ++f) frame_point_jacobian(model, data, f, J);
    space_jacobian(model, data, Js);
    frame_space_jacobian(model, data, k % model.num_frames(), Js);
  }
  BOOST_TEST(counter.count() == 0);
}

BOOST_AUTO_TEST_CASE(model_validation) {
  Joint a;
  a.name = "a";
  a.parent = 0;  // not an earlier joint
  BOOST_CHECK_THROW(Model({a}), InvalidArgument);
  a.parent = -1;
  a.axis.setZero();
  BOOST_CHECK_THROW(Model({a}), InvalidArgument);
  a.axis = Eigen::Vector3d(0, 0, 2);
  a.limited = true;
  a.lower = 1;
  a.upper = -1;
  BOOST_CHECK_THROW(Model({a}), InvalidArgument);
  a.upper = 2;
  a.anchor.x() = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(Model({a}), InvalidArgument);
  a.anchor.x() = 0;
  const Model m({a}, {{"f", 0, SE3()}});
  BOOST_TEST(m.joint(0).axis.norm() == 1.0);  // normalised
  BOOST_TEST(m.find_joint("a") == 0);
  BOOST_TEST(m.find_joint("b") == -1);
  BOOST_TEST(m.find_frame("f") == 0);
  BOOST_CHECK_THROW(Model({a}, {{"f", 3, SE3()}}), InvalidArgument);
  // fk rejects a wrong-sized or non-finite configuration instead of reading garbage.
  Data d(m);
  BOOST_CHECK_THROW(fk(m, d, Eigen::VectorXd::Zero(2)), InvalidArgument);
  BOOST_CHECK_THROW(fk(m, d, Eigen::VectorXd::Constant(1, std::nan(""))), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(float_instantiation_agrees_with_double) {
  Rng rng(14);
  const Model model = random_tree(rng, 12).model();
  const ModelTpl<float> modelf = model.cast<float>();
  Data data(model);
  DataTpl<float> dataf(modelf);
  Eigen::VectorXd q(model.num_joints());
  for (int j = 0; j < q.size(); ++j) q[j] = rng.uniform(-2, 2);
  fk(model, data, q);
  fk(modelf, dataf, q.cast<float>());
  Matrix3X<float> J(3, model.num_joints());
  for (int f = 0; f < model.num_frames(); ++f) {
    BOOST_TEST((dataf.frame_pose[f].p.cast<double>() - data.frame_pose[f].p).norm() < 1e-4);
    frame_point_jacobian(modelf, dataf, f, J);
    BOOST_TEST(J.allFinite());
  }
}
