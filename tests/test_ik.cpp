#define BOOST_TEST_MODULE ik
#include "support/count_allocations.hpp"  // first: it configures Eigen

#include <algorithm>
#include <limits>

#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include "lego/kinematics/ik.hpp"
#include "support/random_models.hpp"

using namespace lego;
using namespace lego::kinematics;
using lego::testing::random_tree;

namespace {

Eigen::VectorXd random_within_limits(const Model& model, Rng& rng) {
  Eigen::VectorXd q(model.num_joints());
  for (int j = 0; j < q.size(); ++j) {
    const Joint& J = model.joint(j);
    q[j] = J.limited ? rng.uniform(J.lower, J.upper) : rng.uniform(-3, 3);
  }
  return q;
}

void require_within_limits(const Model& model, const Eigen::VectorXd& q) {
  for (int j = 0; j < q.size(); ++j) BOOST_TEST_REQUIRE(model.joint(j).within_limits(q[j]), "joint " << j << " q=" << q[j]);
}

std::vector<IkTarget> targets_at(const Model& model, Data& data, const Eigen::VectorXd& q) {
  fk(model, data, q);
  std::vector<IkTarget> targets;
  for (int f = 0; f < model.num_frames(); ++f) targets.push_back({f, data.frame_pose[f].p, 1.0});
  return targets;
}

}  // namespace

// Both the exact steps (the default) and the retargeting settings: active-set solves cut at 4
// passes, rejected steps halved up to 3 times.
IkOptions retargeting_like(IkOptions o) {
  o.max_active_set_passes = 4;
  o.backtracking_halvings = 3;
  return o;
}

BOOST_DATA_TEST_CASE(recovers_random_reachable_configurations, boost::unit_test::data::make({0, 1}), cut_short) {
  // 1000 random trees, all points of interest as targets, warm start within ±0.5 rad of a random
  // reachable configuration (the per-frame retargeting situation).
  Rng rng(21);
  int converged = 0;
  const int trials = 1000;
  IkOptions options;
  options.max_iterations = 200;
  if (cut_short) options = retargeting_like(options);
  for (int trial = 0; trial < trials; ++trial) {
    const Model model = random_tree(rng, 2 + int(rng.below(19))).model();
    Data data(model);
    const Eigen::VectorXd q_star = random_within_limits(model, rng);
    const auto targets = targets_at(model, data, q_star);
    Eigen::VectorXd q = q_star;
    for (int j = 0; j < q.size(); ++j) q[j] += rng.uniform(-0.5, 0.5);
    Eigen::VectorXd q_start = q;  // where ik starts: the warm start clamped into the limits
    for (int j = 0; j < q.size(); ++j) {
      const Joint& J = model.joint(j);
      if (J.limited) q_start[j] = std::clamp(q_start[j], J.lower, J.upper);
    }
    fk(model, data, q_start);
    const double start_cost = ik_cost(model, data, targets).cost;
    const IkResult r = ik(model, data, targets, q, options);
    BOOST_TEST(r.cost <= start_cost);  // descent: never worse than the start
    require_within_limits(model, q);
    BOOST_TEST_REQUIRE(q.allFinite());
    double worst = 0;
    for (const auto& t : targets) worst = std::max(worst, (data.frame_pose[t.frame].p - t.position).norm());
    BOOST_TEST(std::abs(worst - r.max_error) < 1e-12);  // the reported error is the returned iterate's
    if (worst <= 1e-6) {
      ++converged;
      BOOST_TEST(int(r.status) == int(IkStatus::converged));
    } else {
      // A miss is a local minimum (at the limits or away from them), not a run out of iterations;
      // cut-short steps descend more slowly, and 1 of the 1000 trials still improves at 200.
      BOOST_TEST((r.status == IkStatus::stalled_at_limits || r.status == IkStatus::unreachable ||
                  (cut_short && r.status == IkStatus::max_iterations)));
      BOOST_TEST_MESSAGE("trial " << trial << ": n=" << model.num_joints() << " status=" << int(r.status)
                         << " it=" << r.iterations << " err=" << r.max_error);
    }
  }
  BOOST_TEST_MESSAGE("IK converged in " << converged << " / " << trials << " trials");
  // 98.9 % with g++ and clang++ alike (the random trees are the same on both): a 0.5 rad warm start
  // of 2-20 joints with limits reaches its own configuration's points in at least 98.5 % of trials.
  BOOST_TEST(converged >= 985);
}

BOOST_AUTO_TEST_CASE(constrained_step_is_the_box_quadratic_minimiser) {
  // The active-set step against brute force: min ½ dqᵀ(H + λ²I)dq − gᵀdq over the box, the best
  // feasible solution of all 3ⁿ free / at-lower / at-upper assignments (the minimiser is one of them).
  Rng rng(23);
  const int n = 5;
  std::vector<Joint> joints(n);
  for (int j = 0; j < n; ++j) {
    joints[std::size_t(j)].name = "j" + std::to_string(j);
    joints[std::size_t(j)].parent = j - 1;
    joints[std::size_t(j)].axis = Eigen::Vector3d::UnitZ();
    joints[std::size_t(j)].limited = true;
    joints[std::size_t(j)].lower = -0.2;
    joints[std::size_t(j)].upper = 0.3;
  }
  const Model model(joints, {{"tip", n - 1, SE3()}});
  Data data(model);
  auto& w = data.scratch.ik;
  int active_cases = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return rng.uniform(-1, 1); });
    w.H = B.transpose() * B;
    if (trial % 3 == 0) w.H.row(2).setZero(), w.H.col(2).setZero();  // a joint no target sees
    w.g = Eigen::VectorXd::NullaryExpr(n, [&] { return rng.uniform(-2, 2); });
    if (trial % 3 == 0) w.g[2] = 0;
    for (int j = 0; j < n; ++j) w.q[j] = rng.below(4) == 0 ? (rng.below(2) ? 0.3 : -0.2) : rng.uniform(-0.2, 0.3);
    const double lambda2 = 1e-2;
    const Eigen::MatrixXd A = w.H + lambda2 * Eigen::MatrixXd::Identity(n, n);
    auto objective = [&](const Eigen::VectorXd& dq) { return 0.5 * dq.dot(A * dq) - w.g.dot(dq); };
    double best = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_dq;
    for (int code = 0; code < 243; ++code) {  // 3⁵ assignments
      Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
      std::vector<int> free;
      for (int j = 0, c = code; j < n; ++j, c /= 3) {
        if (c % 3 == 0) free.push_back(j);
        else dq[j] = (c % 3 == 1 ? -0.2 : 0.3) - w.q[j];
      }
      const int k = int(free.size());
      Eigen::MatrixXd Aff(k, k);
      Eigen::VectorXd rhs(k);
      for (int a = 0; a < k; ++a) {
        rhs[a] = w.g[free[a]] - A.row(free[a]).dot(dq);
        for (int b = 0; b < k; ++b) Aff(a, b) = A(free[a], free[b]);
      }
      const Eigen::VectorXd x = Aff.llt().solve(rhs);
      for (int a = 0; a < k; ++a) dq[free[a]] = x[a];
      bool feasible = true;
      for (int j = 0; j < n; ++j) feasible = feasible && w.q[j] + dq[j] >= -0.2 - 1e-12 && w.q[j] + dq[j] <= 0.3 + 1e-12;
      if (feasible && objective(dq) < best) best = objective(dq), best_dq = dq;
    }
    BOOST_TEST_REQUIRE(kinematics::detail::ik_constrained_step(model, w, lambda2, 0));
    for (int j = 0; j < n; ++j) BOOST_TEST_REQUIRE(model.joint(j).within_limits(w.q[j] + w.dq[j]));
    BOOST_TEST((w.dq - best_dq).cwiseAbs().maxCoeff() < 1e-9, "trial " << trial << ": " << w.dq.transpose() << " vs " << best_dq.transpose());
    if (trial % 3 == 0) BOOST_TEST(w.dq[2] == 0.0);  // no target sees it: no step
    for (int j = 0; j < n; ++j) active_cases += std::abs(w.q[j] + best_dq[j] - 0.3) < 1e-12 || std::abs(w.q[j] + best_dq[j] + 0.2) < 1e-12;
    // Cut short, the step is still feasible (ik keeps it only if it lowers the true cost).
    BOOST_TEST_REQUIRE(kinematics::detail::ik_constrained_step(model, w, lambda2, 1));
    for (int j = 0; j < n; ++j) BOOST_TEST_REQUIRE(model.joint(j).within_limits(w.q[j] + w.dq[j]));
  }
  BOOST_TEST(active_cases > 300);  // the limits bind in most trials: the active set is exercised
}

BOOST_AUTO_TEST_CASE(humanoid_six_targets_from_neutral) {
  const Model model = lego::testing::humanoid_upper_body();
  Data data(model);
  Rng rng(22);
  int converged = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q_star = random_within_limits(model, rng);
    const auto targets = targets_at(model, data, q_star);
    Eigen::VectorXd q = q_star + 0.3 * Eigen::VectorXd::NullaryExpr(q_star.size(), [&] { return rng.uniform(-1, 1); });
    const IkResult r = ik(model, data, targets, q);
    require_within_limits(model, q);
    converged += r.status == IkStatus::converged;
  }
  BOOST_TEST(converged >= 195);
}

BOOST_AUTO_TEST_CASE(unreachable_targets_give_a_finite_best_effort) {
  Rng rng(23);
  for (int trial = 0; trial < 200; ++trial) {
    const Model model = random_tree(rng, 1 + int(rng.below(12))).model();
    Data data(model);
    std::vector<IkTarget> targets;
    for (int f = 0; f < model.num_frames(); ++f)
      targets.push_back({f, 50.0 * lego::testing::random_unit(rng), rng.uniform(0.1, 2.0)});
    Eigen::VectorXd q = random_within_limits(model, rng);
    fk(model, data, q);
    double start_cost = 0;
    for (const auto& t : targets) start_cost += t.weight * (data.frame_pose[t.frame].p - t.position).squaredNorm() / 2;
    const IkResult r = ik(model, data, targets, q);
    BOOST_TEST_REQUIRE(q.allFinite());
    require_within_limits(model, q);
    BOOST_TEST(std::isfinite(r.max_error));
    BOOST_TEST(r.cost <= start_cost + 1e-12);  // the best iterate is never worse than the start
    BOOST_TEST(int(r.status) != int(IkStatus::converged));
  }
}

BOOST_AUTO_TEST_CASE(limits_stop_the_step_at_the_boundary) {
  // One hinge about z with the tip at (1,0,0), limited to [0, 0.5]; the target at 90° is past the limit.
  Joint a;
  a.name = "a";
  a.axis = Eigen::Vector3d::UnitZ();
  a.limited = true;
  a.lower = 0;
  a.upper = 0.5;
  const Model model({a}, {{"tip", 0, SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0))}});
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 2.0);  // outside: clamped into the box first
  const IkResult r = ik(model, data, {{0, Eigen::Vector3d(0, 1, 0), 1.0}}, q);
  BOOST_TEST(q[0] == 0.5);
  BOOST_TEST(int(r.status) == int(IkStatus::stalled_at_limits));
  // The same target without a limit is reached.
  a.limited = false;
  const Model free_model({a}, {{"tip", 0, SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0))}});
  Data free_data(free_model);
  q[0] = 0;
  BOOST_TEST(int(ik(free_model, free_data, {{0, Eigen::Vector3d(0, 1, 0), 1.0}}, q).status) == int(IkStatus::converged));
  BOOST_TEST(std::abs(q[0] - ScalarTraits<double>::pi() / 2) < 1e-6);
}

BOOST_AUTO_TEST_CASE(degenerate_trees_never_produce_nan) {
  // Zero-length links, coincident and parallel axes, points on the axes: singular Jacobians everywhere.
  std::vector<Joint> J;
  for (int i = 0; i < 8; ++i) {
    Joint j;
    j.name = "j" + std::to_string(i);
    j.parent = i - 1;
    j.axis = i % 2 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(0, 0, -1);  // all parallel
    j.anchor.setZero();                                                   // all coincident
    J.push_back(j);
  }
  const Model model(J, {{"on_axis", 7, SE3()}, {"near", 7, SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1))}});
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(8);
  const IkResult r = ik(model, data, {{0, Eigen::Vector3d(1, 2, 3), 1.0}, {1, Eigen::Vector3d(-1, 0, 0), 0.5}}, q);
  BOOST_TEST(q.allFinite());
  BOOST_TEST(std::isfinite(r.max_error));
  // No targets at all, and a zero weight: nothing to do, nothing broken.
  BOOST_TEST(int(ik(model, data, {}, q).status) == int(IkStatus::converged));
  ik(model, data, {{1, Eigen::Vector3d(5, 5, 5), 0.0}}, q);
  BOOST_TEST(q.allFinite());
}

BOOST_AUTO_TEST_CASE(bad_arguments_throw) {
  const Model model = lego::testing::humanoid_upper_body();
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_joints());
  BOOST_CHECK_THROW(ik(model, data, {{99, Eigen::Vector3d::Zero(), 1.0}}, q), InvalidArgument);
  BOOST_CHECK_THROW(ik(model, data, {{0, Eigen::Vector3d::Constant(std::nan("")), 1.0}}, q), InvalidArgument);
  BOOST_CHECK_THROW(ik(model, data, {{0, Eigen::Vector3d::Zero(), -1.0}}, q), InvalidArgument);
  Eigen::VectorXd wrong = Eigen::VectorXd::Zero(3);
  BOOST_CHECK_THROW(ik(model, data, {}, wrong), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(warm_started_solve_does_not_allocate) {
  const Model model = lego::testing::humanoid_upper_body();
  Data data(model);
  Rng rng(24);
  const Eigen::VectorXd q_star = random_within_limits(model, rng);
  const auto targets = targets_at(model, data, q_star);
  Eigen::VectorXd q = q_star + Eigen::VectorXd::Constant(q_star.size(), 0.05);
  lego::testing::AllocationCounter counter;
  ik(model, data, targets, q);
  BOOST_TEST(counter.count() == 0);
}
