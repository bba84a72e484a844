#define BOOST_TEST_MODULE kinematics_autodiff
// The kinematics for other scalars: float agrees with double, Eigen::AutoDiffScalar gives double's
// values and, as derivatives, the analytic Jacobians; and the argument checks of the kinematics API.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <boost/test/unit_test.hpp>

#include <array>
#include <string>

#include "lego/kinematics/ik.hpp"
#include "lego/lie/screw.hpp"
#include "support/random_models.hpp"

using namespace lego;
using namespace lego::kinematics;
using lego::testing::random_tree;
using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

namespace {

// The 20-joint humanoid, the humanoid with a frame on the base as well, and random trees of up to 25
// joints (prismatic joints included).
std::vector<Model> test_models(Rng& rng, int count) {
  const Model humanoid = lego::testing::humanoid_upper_body();
  std::vector<Frame> frames = humanoid.frames();
  frames.push_back({"base_site", -1, SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.1, -0.2, 0.3))});
  std::vector<Model> models{humanoid, Model(humanoid.joints(), frames)};
  for (int i = 2; i < count; ++i) models.push_back(random_tree(rng, 1 + int(rng.below(25)), 0.2).model());
  return models;
}

Eigen::VectorXd random_configuration(const Model& model, Rng& rng) {
  Eigen::VectorXd q(model.num_joints());
  for (int j = 0; j < q.size(); ++j) q[j] = rng.uniform(-2.5, 2.5);
  return q;
}

// q as autodiff variables: q[j].derivatives() is the unit vector j.
VectorX<AD> seeded(const Eigen::VectorXd& q) {
  VectorX<AD> x(q.size());
  for (Eigen::Index j = 0; j < q.size(); ++j) x[j] = AD(q[j], int(q.size()), int(j));
  return x;
}

// ∂x/∂q_j (0 for a constant, whose derivative vector is empty).
double derivative(const AD& x, Eigen::Index j) { return x.derivatives().size() ? x.derivatives()[j] : 0.0; }

template <class M>
Eigen::MatrixXd values(const M& m) {
  return m.unaryExpr([](const AD& x) { return x.value(); });
}

// Float errors scale with the size of the numbers: dummy_precision relative to max(1, |reference|).
double float_tolerance(double scale) { return double(ScalarTraits<float>::dummy_precision()) * std::max(1.0, scale); }

// The exception message of f(), or "" if it did not throw InvalidArgument.
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

BOOST_AUTO_TEST_CASE(scalar_traits_and_helpers_for_autodiff) {
  // Same thresholds as double, as autodiff constants; the helpers look at the value only.
  BOOST_TEST(ScalarTraits<AD>::epsilon().value() == ScalarTraits<double>::epsilon());
  BOOST_TEST(ScalarTraits<AD>::small_angle().value() == ScalarTraits<double>::small_angle());
  BOOST_TEST(ScalarTraits<AD>::dummy_precision().value() == ScalarTraits<double>::dummy_precision());
  BOOST_TEST(ScalarTraits<AD>::solver_precision().value() == ScalarTraits<double>::solver_precision());
  BOOST_TEST(ScalarTraits<AD>::pi().value() == ScalarTraits<double>::pi());
  BOOST_TEST(ScalarTraits<AD>::infinity().value() == ScalarTraits<double>::infinity());
  static_assert(ScalarTraits<double>::pi() > 3 && ScalarTraits<float>::epsilon() > 0, "constexpr for built-in types");
  static_assert(std::is_same_v<real_t<AD>, double> && std::is_same_v<real_t<float>, float>);
  BOOST_TEST(is_finite(AD(1.0, 2, 0)));
  BOOST_TEST(!is_finite(AD(std::numeric_limits<double>::infinity())));
  BOOST_TEST(is_nan(AD(std::nan(""))));
  BOOST_TEST(!is_nan(AD(0.0)));
  BOOST_TEST(value_of(AD(0.25, 3, 1)) == 0.25);
  // A model of autodiff scalars is validated like any other.
  JointTpl<AD> b;
  b.name = "b";
  b.reference = AD(std::nan(""));
  BOOST_CHECK_THROW(ModelTpl<AD>({b}), InvalidArgument);
  b.reference = AD(0.0);
  b.limited = true;
  b.lower = AD(std::nan(""));
  BOOST_CHECK_THROW(ModelTpl<AD>({b}), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(float_fk_and_jacobians_agree_with_double) {
  Rng rng(31);
  for (const Model& model : test_models(rng, 60)) {
    const ModelTpl<float> modelf = model.cast<float>();
    Data data(model);
    DataTpl<float> dataf(modelf);
    const int n = model.num_joints();
    Matrix3X<double> J(3, n);
    Matrix3X<float> Jf(3, n);
    Matrix6X<double> S(6, n);
    Matrix6X<float> Sf(6, n);
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd q = random_configuration(model, rng);
      fk(model, data, q);
      fk(modelf, dataf, q.cast<float>());
      const double scale = data.anchor.cwiseAbs().maxCoeff();
      BOOST_TEST((dataf.axis.cast<double>() - data.axis).cwiseAbs().maxCoeff() <= float_tolerance(1));
      BOOST_TEST((dataf.anchor.cast<double>() - data.anchor).cwiseAbs().maxCoeff() <= float_tolerance(scale));
      for (int j = 0; j < n; ++j)
        BOOST_TEST((dataf.joint_motion(j).matrix().cast<double>() - data.joint_motion(j).matrix()).cwiseAbs().maxCoeff() <=
                   float_tolerance(scale));
      space_jacobian(model, data, S);
      space_jacobian(modelf, dataf, Sf);
      BOOST_TEST((Sf.cast<double>() - S).cwiseAbs().maxCoeff() <= float_tolerance(scale));
      for (int f = 0; f < model.num_frames(); ++f) {
        BOOST_TEST((dataf.frame_pose[f].matrix().cast<double>() - data.frame_pose[f].matrix()).cwiseAbs().maxCoeff() <=
                   float_tolerance(scale));
        frame_point_jacobian(model, data, f, J);
        frame_point_jacobian(modelf, dataf, f, Jf);
        BOOST_TEST((Jf.cast<double>() - J).cwiseAbs().maxCoeff() <= float_tolerance(scale));
        frame_space_jacobian(model, data, f, S);
        frame_space_jacobian(modelf, dataf, f, Sf);
        BOOST_TEST((Sf.cast<double>() - S).cwiseAbs().maxCoeff() <= float_tolerance(scale));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(autodiff_fk_values_equal_double_and_derivatives_equal_the_jacobians) {
  Rng rng(32);
  int checked = 0;
  for (const Model& model : test_models(rng, 40)) {
    const ModelTpl<AD> model_ad = model.cast<AD>();
    Data data(model);
    DataTpl<AD> data_ad(model_ad);
    const int n = model.num_joints();
    Matrix3X<double> J(3, n);
    Matrix6X<double> S(6, n);
    Matrix3X<AD> J_ad(3, n);
    for (int k = 0; k < 2; ++k) {
      const Eigen::VectorXd q = random_configuration(model, rng);
      fk(model, data, q);
      fk(model_ad, data_ad, seeded(q));
      BOOST_TEST((values(data_ad.axis) - data.axis).cwiseAbs().maxCoeff() <= 1e-12);
      BOOST_TEST((values(data_ad.anchor) - data.anchor).cwiseAbs().maxCoeff() <= 1e-12);
      for (int f = 0; f < model.num_frames(); ++f) {
        const SE3Tpl<AD>& T = data_ad.frame_pose[f];
        BOOST_TEST((values(T.matrix()) - data.frame_pose[f].matrix()).cwiseAbs().maxCoeff() <= 1e-12);
        frame_point_jacobian(model, data, f, J);
        frame_space_jacobian(model, data, f, S);
        // The Jacobians of the autodiff Data have double's values too.
        frame_point_jacobian(model_ad, data_ad, f, J_ad);
        BOOST_TEST((values(J_ad) - J).cwiseAbs().maxCoeff() <= 1e-12);
        const Matrix3<double> R = values(T.R);
        for (int j = 0; j < n; ++j) {
          // ∂p/∂q_j is the point Jacobian's column j; (∂R/∂q_j) Rᵀ = [ω_j] and ∂p/∂q_j - ω_j × p = v_j
          // give the space Jacobian's column j (the twist [ω_j; v_j]).
          Eigen::Vector3d dp;
          Matrix3<double> dR;
          for (int r = 0; r < 3; ++r) {
            dp[r] = derivative(T.p[r], j);
            for (int c = 0; c < 3; ++c) dR(r, c) = derivative(T.R(r, c), j);
          }
          BOOST_TEST((dp - J.col(j)).norm() <= 1e-12, "frame " << f << " joint " << j);
          const Eigen::Vector3d w = so3::vee(Matrix3<double>(dR * R.transpose()));
          const Eigen::Vector3d v = dp - w.cross(data.frame_pose[f].p);
          BOOST_TEST((w - S.col(j).head<3>()).norm() <= 1e-12);
          BOOST_TEST((v - S.col(j).tail<3>()).norm() <= 1e-12);
          checked += J.col(j).norm() > 0;
        }
      }
    }
  }
  BOOST_TEST(checked > 1000);  // the comparison saw many moving columns, not only zeros
}

BOOST_AUTO_TEST_CASE(autodiff_model_is_shared_between_derivative_counts) {
  // fk computes with copies of the model's autodiff constants, so the model stays untouched (Eigen's
  // AutoDiffScalar would size their derivatives to the first variables they meet): one ModelTpl<AD>
  // serves q with n derivatives and then a directional derivative q(t) = q + t d with one.
  Rng rng(38);
  const Model model = lego::testing::humanoid_upper_body();
  const ModelTpl<AD> model_ad = model.cast<AD>();
  Data data(model);
  DataTpl<AD> data_ad(model_ad);
  const int n = model.num_joints();
  const Eigen::VectorXd q = random_configuration(model, rng), d = random_configuration(model, rng);
  fk(model_ad, data_ad, seeded(q));
  VectorX<AD> q_t(n);
  for (int j = 0; j < n; ++j) q_t[j] = AD(q[j], Eigen::VectorXd::Constant(1, d[j]));
  fk(model_ad, data_ad, q_t);
  fk(model, data, q);
  Matrix3X<double> J(3, n);
  for (int f = 0; f < model.num_frames(); ++f) {
    frame_point_jacobian(model, data, f, J);
    const Eigen::Vector3d Jd = J * d;
    for (int r = 0; r < 3; ++r) BOOST_TEST(std::abs(data_ad.frame_pose[f].p[r].derivatives()[0] - Jd[r]) <= 1e-12);
  }
  for (const auto& screw : model_ad.screws()) {
    BOOST_TEST(screw.axis.x().derivatives().size() == 0);
    BOOST_TEST(screw.w.z().derivatives().size() == 0);
    BOOST_TEST(screw.reference.derivatives().size() == 0);
  }
  BOOST_TEST(model_ad.frame(0).pose.p.x().derivatives().size() == 0);
}

BOOST_AUTO_TEST_CASE(ik_cost_for_float_and_autodiff) {
  Rng rng(33);
  for (const Model& model : test_models(rng, 40)) {
    const ModelTpl<float> modelf = model.cast<float>();
    const ModelTpl<AD> model_ad = model.cast<AD>();
    Data data(model);
    DataTpl<float> dataf(modelf);
    DataTpl<AD> data_ad(model_ad);
    const int n = model.num_joints();
    const Eigen::VectorXd q = random_configuration(model, rng);
    std::vector<IkTarget> targets;
    for (int f = 0; f < model.num_frames(); ++f)
      targets.push_back({f, Eigen::Vector3d{rng.normal(), rng.normal(), rng.normal()}, rng.uniform(0.1, 2.0)});
    std::vector<IkTargetTpl<float>> targets_f;
    std::vector<IkTargetTpl<AD>> targets_ad;
    for (const IkTarget& t : targets) {
      targets_f.push_back({t.frame, t.position.cast<float>(), float(t.weight)});
      targets_ad.push_back({t.frame, t.position.cast<AD>(), AD(t.weight)});
    }
    fk(model, data, q);
    fk(modelf, dataf, q.cast<float>());
    fk(model_ad, data_ad, seeded(q));
    const IkCost c = ik_cost(model, data, targets);
    const IkCostTpl<float> cf = ik_cost(modelf, dataf, targets_f);
    const IkCostTpl<AD> ca = ik_cost(model_ad, data_ad, targets_ad);
    // Against the definition, by hand.
    double cost = 0, max_error = 0;
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);  // ∂cost/∂q = -Σ wᵢ Jᵢᵀ eᵢ
    Matrix3X<double> J(3, n);
    for (const IkTarget& t : targets) {
      const Eigen::Vector3d e = t.position - data.frame_pose[t.frame].p;
      cost += t.weight * e.squaredNorm() / 2;
      max_error = std::max(max_error, e.norm());
      frame_point_jacobian(model, data, t.frame, J);
      gradient -= t.weight * J.transpose() * e;
    }
    BOOST_TEST(std::abs(c.cost - cost) <= 1e-12 * (1 + cost));
    BOOST_TEST(c.max_error == max_error);
    BOOST_TEST(std::abs(double(cf.cost) - cost) <= float_tolerance(cost));
    BOOST_TEST(std::abs(double(cf.max_error) - max_error) <= float_tolerance(max_error));
    BOOST_TEST(std::abs(ca.cost.value() - cost) <= 1e-12 * (1 + cost));
    BOOST_TEST(std::abs(ca.max_error.value() - max_error) <= 1e-12 * (1 + max_error));
    BOOST_TEST_REQUIRE(ca.cost.derivatives().size() == n);
    BOOST_TEST((ca.cost.derivatives() - gradient).norm() <= 1e-12 * (1 + gradient.norm()));
  }
  // No targets: zero cost.
  const Model model = lego::testing::humanoid_upper_body();
  Data data(model);
  fk(model, data, Eigen::VectorXd::Zero(model.num_joints()));
  BOOST_TEST(ik_cost(model, data, std::vector<IkTarget>{}).cost == 0.0);
}

BOOST_AUTO_TEST_CASE(ik_compiles_and_runs_for_float_and_autodiff) {
  // The solver itself is generic too: the values of the autodiff run are double's iterates.
  const Model model = lego::testing::humanoid_upper_body();
  Rng rng(34);
  Eigen::VectorXd q_star(model.num_joints());
  for (int j = 0; j < q_star.size(); ++j) q_star[j] = rng.uniform(model.joint(j).lower, model.joint(j).upper);
  Data data(model);
  fk(model, data, q_star);
  std::vector<IkTarget> targets;
  std::vector<IkTargetTpl<float>> targets_f;
  std::vector<IkTargetTpl<AD>> targets_ad;
  for (int f = 0; f < model.num_frames(); ++f) {
    targets.push_back({f, data.frame_pose[f].p, 1.0});
    targets_f.push_back({f, data.frame_pose[f].p.cast<float>(), 1.0f});
    targets_ad.push_back({f, data.frame_pose[f].p.cast<AD>(), AD(1.0)});
  }
  const Eigen::VectorXd q0 = q_star + Eigen::VectorXd::Constant(q_star.size(), 0.1);
  Eigen::VectorXd q = q0;
  const IkResult r = ik(model, data, targets, q);
  BOOST_TEST(int(r.status) == int(IkStatus::converged));
  const ModelTpl<float> modelf = model.cast<float>();
  DataTpl<float> dataf(modelf);
  IkOptionsTpl<float> options_f;
  options_f.tolerance = 1e-4f;
  Eigen::VectorXf qf = q0.cast<float>();
  const IkResultTpl<float> rf = ik(modelf, dataf, targets_f, qf, options_f);
  BOOST_TEST(int(rf.status) == int(IkStatus::converged));
  BOOST_TEST(rf.max_error <= 1e-4f);
  const ModelTpl<AD> model_ad = model.cast<AD>();
  DataTpl<AD> data_ad(model_ad);
  VectorX<AD> q_ad = q0.cast<AD>();
  const IkResultTpl<AD> ra = ik(model_ad, data_ad, targets_ad, q_ad);
  BOOST_TEST(int(ra.status) == int(IkStatus::converged));
  BOOST_TEST((values(q_ad) - q).cwiseAbs().maxCoeff() <= 1e-9);
}

BOOST_AUTO_TEST_CASE(screw_exp_for_float_and_autodiff) {
  Rng rng(35);
  const double pi = ScalarTraits<double>::pi();
  std::vector<double> angles = {0.0, 1e-9, 1e-5, ScalarTraits<double>::small_angle(), 0.5, 2.0, pi - 1e-3, pi, -1.3, 4.0};
  for (int i = 0; i < 200; ++i) angles.push_back(rng.uniform(-6, 6));
  for (const double theta : angles) {
    const Eigen::Vector3d w = lego::testing::random_unit(rng);
    const Eigen::Vector3d q{rng.normal(), rng.normal(), rng.normal()};
    const double h = rng.uniform(-0.5, 0.5);
    const SE3 T = screw::exp(w, q, h, theta);
    const SE3Tpl<float> Tf = screw::exp(w.cast<float>().eval(), q.cast<float>().eval(), float(h), float(theta));
    BOOST_TEST((Tf.matrix().cast<double>() - T.matrix()).cwiseAbs().maxCoeff() <= float_tolerance(q.norm() + std::abs(h * theta)),
               "theta " << theta);
    // Derivatives in θ (variable 0) and in the point q (variables 1-3).
    const Vector3<AD> w_ad = w.cast<AD>();
    Vector3<AD> q_ad;
    for (int r = 0; r < 3; ++r) q_ad[r] = AD(q[r], 4, 1 + r);
    const SE3Tpl<AD> Ta = screw::exp(w_ad, q_ad, AD(h), AD(theta, 4, 0));
    BOOST_TEST((values(Ta.matrix()) - T.matrix()).cwiseAbs().maxCoeff() <= 1e-12, "theta " << theta);
    // dT/dθ T⁻¹ = [ξ] with ξ the screw's unit twist.
    Eigen::Matrix4d dT = Eigen::Matrix4d::Zero();
    for (int r = 0; r < 3; ++r) {
      dT(r, 3) = derivative(Ta.p[r], 0);
      for (int c = 0; c < 3; ++c) dT(r, c) = derivative(Ta.R(r, c), 0);
    }
    const Vector6<double> xi = se3::vee(Eigen::Matrix4d(dT * T.inverse().matrix()));
    BOOST_TEST((xi - screw::twist(w, q, h)).norm() <= 1e-12, "theta " << theta);
    // p = q - R q + hθω, so ∂p/∂q = I - R.
    Matrix3<double> dp_dq;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) dp_dq(r, c) = derivative(Ta.p[r], 1 + c);
    BOOST_TEST((dp_dq - (Matrix3<double>::Identity() - T.R)).cwiseAbs().maxCoeff() <= 1e-12);
    // Constant θ and h, variable axis point only: ∂p/∂q = I - R again. (A fresh ω: Eigen's
    // AutoDiffScalar has sized the derivatives of w_ad's constants 4 in the call above.)
    Vector3<AD> q_only;
    for (int r = 0; r < 3; ++r) q_only[r] = AD(q[r], 3, r);
    const SE3Tpl<AD> Tq = screw::exp(w.cast<AD>().eval(), q_only, AD(h), AD(theta));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) dp_dq(r, c) = derivative(Tq.p[r], c);
    BOOST_TEST((dp_dq - (Matrix3<double>::Identity() - T.R)).cwiseAbs().maxCoeff() <= 1e-12);
    BOOST_TEST((values(Tq.matrix()) - T.matrix()).cwiseAbs().maxCoeff() <= 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(data_from_another_model_is_rejected) {
  Rng rng(36);
  const Model model = lego::testing::humanoid_upper_body();
  const Model other = random_tree(rng, 7).model();
  Data data(model), wrong(other);
  const int n = model.num_joints();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  Matrix3X<double> J(3, n);
  Matrix6X<double> S(6, n);
  BOOST_TEST(data_fits(model, data));
  BOOST_TEST(!data_fits(model, wrong));
  const std::string m = message_of([&] { fk(model, wrong, q); });
  BOOST_TEST(contains(m, "fk: data was made for a model with 7 joints"), m);
  BOOST_TEST(contains(m, "the model has 20 joints and 6 frames"), m);
  BOOST_TEST(contains(message_of([&] { point_jacobian(model, wrong, 3, Eigen::Vector3d::Zero().eval(), J); }), "point_jacobian: data"));
  BOOST_TEST(contains(message_of([&] { frame_point_jacobian(model, wrong, 0, J); }), "frame_point_jacobian: data"));
  BOOST_TEST(contains(message_of([&] { space_jacobian(model, wrong, S); }), "space_jacobian: data"));
  BOOST_TEST(contains(message_of([&] { frame_space_jacobian(model, wrong, 0, S); }), "frame_space_jacobian: data"));
  std::vector<IkTarget> targets{{0, Eigen::Vector3d::Zero(), 1.0}};
  Eigen::VectorXd q_ik = q;
  BOOST_TEST(contains(message_of([&] { ik(model, wrong, targets, q_ik); }), "ik: data"));
  BOOST_TEST(contains(message_of([&] { ik_cost(model, wrong, targets); }), "ik_cost: data"));
  // Same joint count, other frame count: still another model's Data.
  std::vector<Joint> joints = model.joints();
  const Model fewer_frames(joints, {model.frame(0)});
  Data fewer(fewer_frames);
  BOOST_TEST(contains(message_of([&] { fk(model, fewer, q); }), "20 joints and 1 frames"));
  // The right Data passes.
  BOOST_CHECK_NO_THROW(fk(model, data, q));
  BOOST_CHECK_NO_THROW(frame_point_jacobian(model, data, 5, J));
}

BOOST_AUTO_TEST_CASE(output_sizes_and_indices_are_checked) {
  const Model model = lego::testing::humanoid_upper_body();
  Data data(model);
  const int n = model.num_joints();
  fk(model, data, Eigen::VectorXd::Zero(n));
  Matrix3X<double> short_J(3, n - 1);
  Eigen::MatrixXd tall_J(6, n), point_J(3, n);
  Matrix6X<double> S(6, n), short_S(6, n + 1);
  std::string m = message_of([&] { frame_point_jacobian(model, data, 0, short_J); });
  BOOST_TEST((contains(m, "J_out must be 3 x 20") && contains(m, "but is 3 x 19")), m);
  BOOST_TEST(contains(message_of([&] { frame_point_jacobian(model, data, 0, tall_J); }), "must be 3 x 20 (one column per joint), but is 6 x 20"));
  BOOST_TEST(contains(message_of([&] { point_jacobian(model, data, 0, Eigen::Vector3d::Zero().eval(), tall_J); }), "but is 6 x 20"));
  BOOST_TEST(contains(message_of([&] { space_jacobian(model, data, point_J); }), "must be 6 x 20"));
  BOOST_TEST(contains(message_of([&] { space_jacobian(model, data, short_S); }), "but is 6 x 21"));
  BOOST_TEST(contains(message_of([&] { frame_space_jacobian(model, data, 0, point_J); }), "must be 6 x 20"));
  m = message_of([&] { frame_point_jacobian(model, data, 6, point_J); });
  BOOST_TEST(contains(m, "frame index 6 is out of range [0, 6)"), m);
  BOOST_TEST(contains(message_of([&] { frame_point_jacobian(model, data, -1, point_J); }), "frame index -1"));
  BOOST_TEST(contains(message_of([&] { frame_space_jacobian(model, data, 99, S); }), "frame index 99"));
  BOOST_TEST(contains(message_of([&] { point_jacobian(model, data, 20, Eigen::Vector3d::Zero().eval(), point_J); }), "joint index (-1 = the base) 20 is out of range [-1, 20)"));
  BOOST_TEST(contains(message_of([&] { point_jacobian(model, data, -2, Eigen::Vector3d::Zero().eval(), point_J); }), "-2 is out of range"));
  BOOST_TEST(contains(message_of([&] { data.joint_motion(20); }), "joint_motion: joint index 20"));
  BOOST_TEST(contains(message_of([&] { fk(model, data, Eigen::VectorXd::Zero(3)); }), "fk: configuration has 3 entries, but the model has 20 joints"));
  BOOST_TEST(contains(message_of([&] { fk(model, data, Eigen::VectorXd::Constant(n, std::nan(""))); }), "fk: configuration is not finite"));
  // A Jacobian block of a larger matrix of the right size is fine; the base (-1) has a zero Jacobian.
  Eigen::MatrixXd big = Eigen::MatrixXd::Constant(9, n, 7.0);
  BOOST_CHECK_NO_THROW(frame_point_jacobian(model, data, 2, big.middleRows(3, 3)));
  BOOST_TEST(big.topRows(3).cwiseEqual(7.0).all());
  BOOST_CHECK_NO_THROW(point_jacobian(model, data, -1, Eigen::Vector3d::Zero().eval(), point_J));
  BOOST_TEST(point_J.isZero(0.0));
  // The block holds frame 2's Jacobian.
  Matrix3X<double> J(3, n);
  frame_point_jacobian(model, data, 2, J);
  BOOST_TEST((big.middleRows(3, 3) - J).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(ik_takes_any_contiguous_range_of_targets) {
  const Model model = lego::testing::humanoid_upper_body();
  Data data(model);
  Rng rng(37);
  Eigen::VectorXd q_star(model.num_joints());
  for (int j = 0; j < q_star.size(); ++j) q_star[j] = rng.uniform(model.joint(j).lower, model.joint(j).upper);
  fk(model, data, q_star);
  std::array<IkTarget, 6> array;
  IkTarget c_array[6];
  for (int f = 0; f < 6; ++f) array[f] = c_array[f] = {f, data.frame_pose[f].p, 1.0 + f};
  const std::vector<IkTarget> vector(array.begin(), array.end());
  const Eigen::VectorXd q0 = q_star + Eigen::VectorXd::Constant(q_star.size(), 0.1);
  Eigen::VectorXd q_vector = q0, q_array = q0, q_c_array = q0, q_pointer = q0, q_list = q0;
  const IkResult r = ik(model, data, vector, q_vector);
  BOOST_TEST(int(r.status) == int(IkStatus::converged));
  const IkResult ra = ik(model, data, array, q_array);
  const IkResult rc = ik(model, data, c_array, q_c_array);
  const IkResult rp = ik(model, data, vector.data(), vector.size(), q_pointer);
  const IkResult rl = ik(model, data, {array[0], array[1], array[2], array[3], array[4], array[5]}, q_list);
  // The same targets give the same iterates, bit for bit, whatever holds them.
  for (const auto* other : {&ra, &rc, &rp, &rl}) {
    BOOST_TEST(other->iterations == r.iterations);
    BOOST_TEST(other->cost == r.cost);
  }
  BOOST_TEST((q_array - q_vector).norm() == 0.0);
  BOOST_TEST((q_c_array - q_vector).norm() == 0.0);
  BOOST_TEST((q_pointer - q_vector).norm() == 0.0);
  BOOST_TEST((q_list - q_vector).norm() == 0.0);
  // A prefix of the array through the pointer form: only the shoulders and elbows.
  Eigen::VectorXd q_prefix = q0;
  ik(model, data, array.data(), 2, q_prefix);
  BOOST_TEST(ik_cost(model, data, array.data(), 2).max_error <= 1e-6);
  // ik_cost takes the same ranges.
  fk(model, data, q_vector);
  BOOST_TEST(ik_cost(model, data, array).cost == ik_cost(model, data, vector).cost);
  BOOST_TEST(ik_cost(model, data, c_array).cost == ik_cost(model, data, vector.data(), vector.size()).cost);
  // Null with a count, and bad targets, are reported with their index.
  Eigen::VectorXd q = q0;
  BOOST_TEST(contains(message_of([&] { ik(model, data, static_cast<const IkTarget*>(nullptr), 3, q); }), "ik: targets is null but count is 3"));
  BOOST_CHECK_NO_THROW(ik(model, data, static_cast<const IkTarget*>(nullptr), 0, q));
  array[4].frame = 6;
  BOOST_TEST(contains(message_of([&] { ik(model, data, array, q); }), "ik: target 4 has frame index 6, out of range [0, 6)"));
  array[4].frame = 4;
  array[2].weight = -1;
  BOOST_TEST(contains(message_of([&] { ik(model, data, array, q); }), "target 2 has weight -1"));
  array[2].weight = 1;
  array[1].position.x() = std::nan("");
  BOOST_TEST(contains(message_of([&] { ik_cost(model, data, array); }), "ik_cost: target 1 has a non-finite position"));
  BOOST_TEST(contains(message_of([&] { ik(model, data, vector, Eigen::VectorXd::Zero(2).eval()); }), "ik: configuration has 2 entries"));
}
