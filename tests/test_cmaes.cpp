#define BOOST_TEST_MODULE cmaes
// opt/cmaes.hpp against the textbook behaviour of CMA-ES (Hansen's tutorial): linear convergence on
// the sphere and a rotated ill-conditioned ellipsoid (the covariance learns the Hessian's shape),
// Rosenbrock's valley, the global minima of Branin and Hartmann-3, a growing step on a linear slope;
// against uniform search at the same budget; determinism for every thread count; failures.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lego/opt/cmaes.hpp"

using namespace lego;
using lego::opt::Box;
using lego::opt::CmaEs;
using lego::opt::CmaEsOptions;
using Eigen::VectorXd;

namespace {

using Ref = const Eigen::Ref<const VectorXd>&;

double sphere(Ref x) { return x.squaredNorm(); }
double rosenbrock(Ref x) { return 100 * std::pow(x(1) - x(0) * x(0), 2) + std::pow(1 - x(0), 2); }
double branin(Ref x) {
  const double pi = 3.14159265358979323846, b = 5.1 / (4 * pi * pi), c = 5 / pi, t = 1 / (8 * pi);
  return std::pow(x(1) - b * x(0) * x(0) + c * x(0) - 6, 2) + 10 * (1 - t) * std::cos(x(0)) + 10;
}
double hartmann3(Ref x) {
  const double a[4][3] = {{3, 10, 30}, {0.1, 10, 35}, {3, 10, 30}, {0.1, 10, 35}};
  const double p[4][3] = {{0.3689, 0.1170, 0.2673}, {0.4699, 0.4387, 0.7470}, {0.1091, 0.8732, 0.5547}, {0.0381, 0.5743, 0.8828}};
  const double alpha[4] = {1.0, 1.2, 3.0, 3.2};
  double f = 0;
  for (int i = 0; i < 4; ++i) {
    double s = 0;
    for (int j = 0; j < 3; ++j) s += a[i][j] * std::pow(x(j) - p[i][j], 2);
    f -= alpha[i] * std::exp(-s);
  }
  return f;
}
// An ellipsoid with condition number 1e6 in a rotated frame (fixed random rotation).
struct RotatedEllipsoid {
  Eigen::MatrixXd Q;
  explicit RotatedEllipsoid(int n) {
    Rng rng(7);
    Eigen::MatrixXd A(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = rng.normal();
    Q = Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
  }
  double operator()(Ref x) const {
    const VectorXd y = Q * x;
    double f = 0;
    for (Eigen::Index i = 0; i < y.size(); ++i) f += std::pow(1e6, double(i) / double(y.size() - 1)) * y(i) * y(i);
    return f;
  }
};

template <class F>
double cmaes_best(F f, const Box& box, int evaluations, std::uint64_t seed) {
  CmaEsOptions o;
  o.evaluations = evaluations;
  Rng rng(seed);
  return opt::minimize_cmaes(f, box, o, rng).best_value;
}

template <class F>
double uniform_best(F f, const Box& box, int evaluations, std::uint64_t seed) {
  Rng rng(seed);
  VectorXd x(box.dim());
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < evaluations; ++i) {
    opt::sample_uniform(box, rng, x);
    best = std::min(best, f(x));
  }
  return best;
}

}  // namespace

BOOST_AUTO_TEST_CASE(default_strategy_parameters_are_the_tutorials) {
  const CmaEs es(Box::cube(10, -1, 1), CmaEsOptions{});
  BOOST_TEST(es.population() == 10);  // 4 + ⌊3 ln 10⌋
  BOOST_TEST(CmaEs(Box::cube(2, -1, 1), CmaEsOptions{}).population() == 6);
  BOOST_TEST(es.sigma() == 0.6);  // 0.3 of the widest side
  BOOST_TEST(es.mean().isZero());
}

BOOST_AUTO_TEST_CASE(sphere_and_rotated_ellipsoid_converge) {
  BOOST_TEST(cmaes_best(sphere, Box::cube(5, -5, 5), 2000, 1) < 1e-12);
  // The rotated ellipsoid (condition 1e6) needs the covariance to learn its shape; the tutorial's
  // settings reach 1e-10 in 10-D within about 6000 evaluations.
  const RotatedEllipsoid ellipsoid(10);
  BOOST_TEST(cmaes_best(ellipsoid, Box::cube(10, -5, 5), 12000, 2) < 1e-10);
}

BOOST_AUTO_TEST_CASE(rosenbrock_branin_hartmann) {
  BOOST_TEST(cmaes_best(rosenbrock, Box::cube(2, -2, 2), 3000, 3) < 1e-12);
  const Box branin_box(Eigen::Vector2d(-5, 0), Eigen::Vector2d(10, 15));
  int branin_found = 0, hartmann_found = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    branin_found += cmaes_best(branin, branin_box, 600, seed) < 0.397887 + 1e-6;
    hartmann_found += cmaes_best(hartmann3, Box::cube(3, 0, 1), 600, seed) < -3.86278 + 1e-4;
  }
  // Branin's three minima are all global; Hartmann-3 has local minima a run may end in.
  BOOST_TEST(branin_found == 10);
  BOOST_TEST(hartmann_found >= 8);
}

BOOST_AUTO_TEST_CASE(step_size_grows_on_a_slope) {
  // On a linear function the cumulated path is long: σ must grow (Hansen's test of step-size control).
  CmaEs es(Box::cube(4, -1e6, 1e6), CmaEsOptions{0, 1e-6});
  Rng rng(5);
  const double s0 = es.sigma();
  for (int g = 0; g < 30; ++g) {
    const auto& X = es.ask(rng);
    VectorXd v(X.cols());
    for (Eigen::Index k = 0; k < X.cols(); ++k) v(k) = X(0, k);
    es.tell(v);
  }
  BOOST_TEST(es.sigma() > 10 * s0);
}

BOOST_AUTO_TEST_CASE(beats_uniform_search_at_the_same_budget) {
  // Median best over 10 seeds at a small budget: CMA-ES at least 10 × lower than uniform sampling.
  const RotatedEllipsoid ellipsoid(4);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return (v[4] + v[5]) / 2;
  };
  std::vector<double> cr, ur, ce, ue;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    cr.push_back(cmaes_best(rosenbrock, Box::cube(2, -2, 2), 400, seed));
    ur.push_back(uniform_best(rosenbrock, Box::cube(2, -2, 2), 400, seed));
    ce.push_back(cmaes_best(ellipsoid, Box::cube(4, -5, 5), 200, seed));
    ue.push_back(uniform_best(ellipsoid, Box::cube(4, -5, 5), 200, seed));
  }
  BOOST_TEST(median(cr) * 10 < median(ur), "Rosenbrock: CMA-ES " << median(cr) << ", uniform " << median(ur));
  BOOST_TEST(median(ce) * 10 < median(ue), "ellipsoid: CMA-ES " << median(ce) << ", uniform " << median(ue));
}

BOOST_AUTO_TEST_CASE(same_seed_same_run_for_any_thread_count_and_failures_rank_last) {
  auto f = [](Ref x) { return x(0) > 1 ? std::nan("") : sphere(x); };  // fails on part of the box
  const Box box = Box::cube(3, -4, 4);
  CmaEsOptions o;
  o.evaluations = 300;
  Rng a(9), b(9);
  const auto r1 = opt::minimize_cmaes(f, box, o, a);
  o.threads = 2;
  const auto r2 = opt::minimize_cmaes(f, box, o, b);
  BOOST_TEST((r1.points.array() == r2.points.array()).all());
  BOOST_TEST((r1.values.array() == r2.values.array()).all());
  BOOST_TEST(r1.size() == 300);
  BOOST_TEST(r1.failures > 0);
  BOOST_TEST(r1.first_failure.find("returned a non-finite value") != std::string::npos);
  BOOST_TEST(r1.best_value < 1e-3);
  BOOST_TEST(box.contains(r1.best_point));
  for (Eigen::Index i = 0; i < r1.size(); ++i) BOOST_TEST(box.contains(r1.points.col(i)));
  for (Eigen::Index i = 1; i < r1.size(); ++i) BOOST_TEST(r1.best_so_far(i) <= r1.best_so_far(i - 1));
}

BOOST_AUTO_TEST_CASE(bad_options_and_misuse_throw) {
  CmaEsOptions o;
  o.population = 1;
  BOOST_CHECK_THROW(CmaEs(Box::cube(2, 0, 1), o), InvalidArgument);
  BOOST_CHECK_THROW(CmaEs(Box::cube(2, 0, 1), CmaEsOptions{0, 0.0}), InvalidArgument);
  BOOST_CHECK_THROW(CmaEs(Box::cube(2, 0, 1), CmaEsOptions{}, VectorXd::Zero(3)), InvalidArgument);
  CmaEs es(Box::cube(2, 0, 1), CmaEsOptions{});
  BOOST_CHECK_THROW(es.tell(VectorXd::Zero(es.population())), InvalidArgument);
  Rng rng(1);
  es.ask(rng);
  BOOST_CHECK_THROW(es.ask(rng), InvalidArgument);
  BOOST_CHECK_THROW(es.tell(VectorXd::Zero(3)), InvalidArgument);
}
