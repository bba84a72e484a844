#define BOOST_TEST_MODULE voo
#include "support/count_allocations.hpp"  // first: it configures Eigen

#include <boost/test/unit_test.hpp>


#include <cmath>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "lego/core/rng.hpp"
#include "lego/core/scalar.hpp"
#include "lego/opt/box.hpp"
#include "lego/opt/voo.hpp"
#include <algorithm>
#include <limits>
#include <string>
#include <boost/mpl/list.hpp>
#include "lego/io/xml.hpp"
#include "lego/opt/pareto.hpp"
#include "lego/report/pareto_svg.hpp"

using lego::Rng;
using lego::VectorX;
using lego::opt::Box;
using lego::opt::VooAcceptance;
using lego::opt::VooOptions;
using lego::opt::VooResult;
using lego::opt::VooSampleKind;
using Ref = Eigen::Ref<const Eigen::VectorXd>;

namespace {

constexpr double kPi = lego::ScalarTraits<double>::pi();

// Sphere with its minimum (0) off the box centre.
double sphere(const Ref& x) {
  double s = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double c = 3.7 - 2.9 * double(i % 3);
    s += (x(i) - c) * (x(i) - c);
  }
  return s;
}

// Branin on [-5, 10] × [0, 15]: global minimum 0.397887 at three points.
double branin(const Ref& x) {
  const double b = 5.1 / (4 * kPi * kPi), c = 5 / kPi, t = 1 / (8 * kPi);
  const double u = x(1) - b * x(0) * x(0) + c * x(0) - 6;
  return u * u + 10 * (1 - t) * std::cos(x(0)) + 10;
}

// Rastrigin on [-5.12, 5.12]^d: minimum 0 at the origin, a grid of local minima.
double rastrigin(const Ref& x) {
  double s = 10 * double(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) s += x(i) * x(i) - 10 * std::cos(2 * kPi * x(i));
  return s;
}

struct Problem {
  const char* name;
  double (*f)(const Ref&);
  Box box;
  bool voo_must_win;
};

std::vector<Problem> problems() {
  return {
      {"sphere-2D", sphere, Box::cube(2, -15, 15), true},
      {"sphere-3D", sphere, Box::cube(3, -15, 15), true},
      {"branin-2D", branin, Box((Eigen::VectorXd(2) << -5, 0).finished(), (Eigen::VectorXd(2) << 10, 15).finished()),
       true},
      {"rastrigin-2D", rastrigin, Box::cube(2, -5.12, 5.12), false},
      {"rastrigin-3D", rastrigin, Box::cube(3, -5.12, 5.12), false},
  };
}

// The best of `budget` uniform samples, drawn with the same sampler VOO uses.
double random_search(double (*f)(const Ref&), const Box& box, int budget, Rng& rng) {
  Eigen::VectorXd x(box.dim());
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < budget; ++i) {
    lego::opt::sample_uniform(box, rng, x);
    best = std::min(best, f(x));
  }
  return best;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}

double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

void check_bitwise_equal(const VooResult& a, const VooResult& b) {
  BOOST_TEST(a.size() == b.size());
  BOOST_TEST((a.points.array() == b.points.array()).all());
  BOOST_TEST((a.values.array() == b.values.array()).all());
  BOOST_TEST((a.best_so_far.array() == b.best_so_far.array()).all());
  BOOST_TEST((a.kinds == b.kinds));
  BOOST_TEST((a.inner_tries == b.inner_tries));
  BOOST_TEST(a.best_index == b.best_index);
  BOOST_TEST(a.failures == b.failures);
  BOOST_TEST(a.first_failure == b.first_failure);
}

// The earliest minimiser of values(0..n-1) among finite values, or -1.
Eigen::Index best_before(const VooResult& r, Eigen::Index n) {
  Eigen::Index b = -1;
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::isfinite(r.values(i)) && (b < 0 || r.values(i) < r.values(b))) b = i;
  return b;
}

// Structural invariants every result must satisfy, recomputed from its own points and values.
void check_invariants(const VooResult& r, const Box& box, const VooOptions& o) {
  BOOST_TEST(r.size() == o.n_init + o.iterations);
  BOOST_TEST(r.points.cols() == r.size());
  int outside = 0;
  for (Eigen::Index i = 0; i < r.size(); ++i) outside += !box.contains(r.points.col(i));
  BOOST_TEST(outside == 0);
  double running = std::numeric_limits<double>::infinity();
  bool curve_ok = true;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    running = std::min(running, r.values(i));
    curve_ok = curve_ok && r.best_so_far(i) == running;
    const bool init = i < o.n_init;
    curve_ok = curve_ok && (init == (r.kinds[i] == VooSampleKind::initial));
    curve_ok = curve_ok && r.inner_tries[i] >= 0 && r.inner_tries[i] <= o.max_inner_tries;
  }
  BOOST_TEST(curve_ok);
  BOOST_TEST(r.best_index == best_before(r, r.size()));
  if (r.has_best()) {
    BOOST_TEST(r.best_value == r.values(r.best_index));
    BOOST_TEST((r.best_point.array() == r.points.col(r.best_index).array()).all());
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(voo_beats_random_search_on_the_same_budget) {
  constexpr int kSeeds = 200;
  VooOptions paper;  // 16 + 30 = 46 evaluations and the acceptance rule as the paper writes it
  paper.acceptance = VooAcceptance::paper_radius;
  const int budget = paper.n_init + paper.iterations;
  std::cout << "mean ± std of the best of " << budget << " evaluations over " << kSeeds << " seeds\n"
            << std::left << std::setw(14) << "problem" << std::setw(22) << "VOO paper radius" << std::setw(22)
            << "VOO exact Voronoi" << "uniform random\n";
  for (const Problem& p : problems()) {
    std::vector<double> voo_paper, voo_exact, rs;
    for (int seed = 0; seed < kSeeds; ++seed) {
      VooOptions exact = paper;
      exact.acceptance = VooAcceptance::exact_voronoi;
      Rng r1(Rng::derive_seed(123456789, seed)), r2(Rng::derive_seed(123456789, seed)),
          r3(Rng::derive_seed(987654321, seed));
      const VooResult a = lego::opt::minimize(p.f, p.box, paper, r1);
      const VooResult b = lego::opt::minimize(p.f, p.box, exact, r2);
      check_invariants(a, p.box, paper);
      check_invariants(b, p.box, exact);
      voo_paper.push_back(a.best_value);
      voo_exact.push_back(b.best_value);
      rs.push_back(random_search(p.f, p.box, budget, r3));
    }
    std::cout << std::setw(14) << p.name << std::fixed << std::setprecision(4) << std::right << std::setw(8)
              << mean(voo_paper) << " ± " << std::left << std::setw(11) << stddev(voo_paper) << std::right
              << std::setw(8) << mean(voo_exact) << " ± " << std::left << std::setw(11) << stddev(voo_exact)
              << mean(rs) << " ± " << stddev(rs) << std::defaultfloat << "\n";
    if (p.voo_must_win) {
      BOOST_TEST(mean(voo_paper) < mean(rs), p.name << ": VOO (paper radius) no better than random search");
      BOOST_TEST(mean(voo_exact) < mean(rs), p.name << ": VOO (exact Voronoi) no better than random search");
    }
  }
  std::cout.flush();
}

BOOST_AUTO_TEST_CASE(longer_budgets) {
  // With σ ∝ the best point's nearest-neighbour distance, every accepted local sample near the best
  // halves that distance, so local steps shrink geometrically and the search stalls wherever it is;
  // with the paper's squared radius most local samples then become fallbacks right next to the best,
  // leaving only the global samples to make progress. Measured here, asserted only where it holds.
  constexpr int kSeeds = 40;
  const Box box = Box::cube(2, -15, 15);
  const Box branin_box((Eigen::VectorXd(2) << -5, 0).finished(), (Eigen::VectorXd(2) << 10, 15).finished());
  for (int iterations : {100, 300}) {
    std::vector<double> paper, exact, rs, paper_b, exact_b, rs_b;
    int paper_fallbacks = 0, exact_fallbacks = 0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      VooOptions o;
      o.iterations = iterations;
      o.acceptance = VooAcceptance::paper_radius;
      VooOptions e = o;
      e.acceptance = VooAcceptance::exact_voronoi;
      Rng r1(seed), r2(seed), r3(seed + 1000);
      const VooResult a = lego::opt::minimize(sphere, box, o, r1);
      const VooResult b = lego::opt::minimize(sphere, box, e, r2);
      const VooResult c = lego::opt::minimize(branin, branin_box, o, r1);
      const VooResult d = lego::opt::minimize(branin, branin_box, e, r2);
      check_invariants(a, box, o);
      check_invariants(b, box, e);
      check_invariants(c, branin_box, o);
      check_invariants(d, branin_box, e);
      for (VooSampleKind k : a.kinds) paper_fallbacks += k == VooSampleKind::local_fallback;
      for (VooSampleKind k : b.kinds) exact_fallbacks += k == VooSampleKind::local_fallback;
      paper.push_back(a.best_value);
      exact.push_back(b.best_value);
      paper_b.push_back(c.best_value);
      exact_b.push_back(d.best_value);
      rs.push_back(random_search(sphere, box, 16 + iterations, r3));
      rs_b.push_back(random_search(branin, branin_box, 16 + iterations, r3));
      // The known minimum is a floor no run may cross.
      BOOST_TEST(c.best_value >= 0.397887 - 1e-6);
      BOOST_TEST(d.best_value >= 0.397887 - 1e-6);
    }
    std::cout << 16 + iterations << " evaluations, mean best over " << kSeeds << " seeds: sphere-2D paper "
              << mean(paper) << " (" << paper_fallbacks << " fallbacks), exact " << mean(exact) << " ("
              << exact_fallbacks << " fallbacks), random " << mean(rs) << "; branin paper " << mean(paper_b)
              << ", exact " << mean(exact_b) << ", random " << mean(rs_b) << "\n";
    // Only the clear margin is asserted: on Branin the two are within noise of each other here.
    BOOST_TEST(mean(exact) < mean(rs));
  }
}

BOOST_AUTO_TEST_CASE(deterministic_per_seed) {
  const Box box = Box::cube(3, -15, 15);
  for (VooAcceptance acc : {VooAcceptance::paper_radius, VooAcceptance::exact_voronoi}) {
    VooOptions o;
    o.acceptance = acc;
    Rng a(7), b(7), c(8);
    const VooResult ra = lego::opt::minimize(sphere, box, o, a);
    const VooResult rb = lego::opt::minimize(sphere, box, o, b);
    const VooResult rc = lego::opt::minimize(sphere, box, o, c);
    check_bitwise_equal(ra, rb);
    BOOST_TEST(!(ra.points.array() == rc.points.array()).all());
    // The generators end in the same state too: nothing else drew from them.
    BOOST_TEST(a() == b());
  }
}

BOOST_AUTO_TEST_CASE(ask_tell_by_hand_equals_minimize) {
  const Box box = Box::cube(2, -15, 15);
  VooOptions o;
  o.acceptance = VooAcceptance::exact_voronoi;
  Rng r1(99), r2(99);
  const VooResult ref = lego::opt::minimize(branin, box, o, r1);
  lego::opt::Voo voo(box, o);
  Eigen::VectorXd values(16);
  while (voo.num_evaluated() < 46) {
    const Eigen::Ref<const Eigen::MatrixXd> X = voo.ask(r2);
    for (Eigen::Index i = 0; i < X.cols(); ++i) values(i) = branin(X.col(i));
    voo.tell(values.head(X.cols()));
  }
  check_bitwise_equal(ref, voo.result());
}

BOOST_AUTO_TEST_CASE(identical_for_one_and_two_threads) {
  const Box box = Box::cube(3, -15, 15);
  // An objective that fails on part of the box, to compare failure reports too.
  auto f = [](const Ref& x) -> double {
    if (x(0) > 9) throw std::runtime_error("x0 too large");
    if (x(1) > 11) return std::nan("");
    return rastrigin(x / 3);
  };
  for (int batch : {1, 4}) {
    for (VooAcceptance acc : {VooAcceptance::paper_radius, VooAcceptance::exact_voronoi}) {
      VooOptions o1;
      o1.batch_size = batch;
      o1.iterations = 60;
      o1.acceptance = acc;
      VooOptions o2 = o1;
      o2.threads = 2;
      VooOptions o5 = o1;
      o5.threads = 5;
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        Rng a(seed), b(seed), c(seed);
        const VooResult r1 = lego::opt::minimize(f, box, o1, a);
        const VooResult r2 = lego::opt::minimize(f, box, o2, b);
        const VooResult r5 = lego::opt::minimize(f, box, o5, c);
        check_bitwise_equal(r1, r2);
        check_bitwise_equal(r1, r5);
        check_invariants(r2, box, o2);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(nan_and_throwing_objectives_count_as_infinity) {
  const Box box = Box::cube(2, -15, 15);
  auto f = [](const Ref& x) -> double {
    if (x(0) > 5) return std::nan("");
    if (x(1) > 10) throw std::runtime_error("simulated retargeting failure");
    if (x(1) < -12) return -std::numeric_limits<double>::infinity();
    return sphere(x);
  };
  for (int threads : {1, 2}) {
    VooOptions o;
    o.threads = threads;
    o.iterations = 100;
    Rng rng(5);
    const VooResult r = lego::opt::minimize(f, box, o, rng);
    check_invariants(r, box, o);
    // Recount from the points, independently of the optimiser's bookkeeping.
    Eigen::Index expected = 0, first = -1;
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      const bool fails = r.points(0, i) > 5 || r.points(1, i) > 10 || r.points(1, i) < -12;
      expected += fails;
      if (fails && first < 0) first = i;
      BOOST_TEST((fails ? r.values(i) == std::numeric_limits<double>::infinity() : std::isfinite(r.values(i))));
    }
    BOOST_TEST(expected > 0);
    BOOST_TEST(r.failures == expected);
    BOOST_TEST(r.first_failure.find("evaluation " + std::to_string(first) + " ") == 0);
    BOOST_TEST(r.has_best());
    BOOST_TEST(std::isfinite(r.best_value));
    std::cout << threads << " thread(s): " << r.failures << " failures of " << r.size() << "; first: " << r.first_failure
              << "\n";
  }
  // Nothing ever succeeds: no best, every later sample is global, nothing hangs.
  VooOptions o;
  Rng rng(6);
  const VooResult none = lego::opt::minimize([](const Ref&) -> double { throw std::logic_error("always"); }, box, o, rng);
  BOOST_TEST(none.failures == 46);
  BOOST_TEST(!none.has_best());
  BOOST_TEST(none.best_point.size() == 0);
  BOOST_TEST(none.first_failure == "evaluation 0 threw: always");
  for (Eigen::Index i = o.n_init; i < none.size(); ++i) BOOST_TEST((none.kinds[i] == VooSampleKind::global));
}

BOOST_AUTO_TEST_CASE(accepted_local_samples_satisfy_their_acceptance_test) {
  // Recompute, for every accepted local sample i, the best point b among 0..i-1 and check the rule.
  int checked_exact = 0, checked_paper = 0, fallbacks = 0;
  for (int d : {2, 3}) {
    const Box box = Box::cube(d, -15, 15);
    for (VooAcceptance acc : {VooAcceptance::paper_radius, VooAcceptance::exact_voronoi}) {
      for (int seed = 0; seed < 30; ++seed) {
        VooOptions o;
        o.iterations = 120;
        o.acceptance = acc;
        Rng rng(Rng::derive_seed(31337, seed));
        const VooResult r = lego::opt::minimize(rastrigin, box, o, rng);
        for (Eigen::Index i = o.n_init; i < r.size(); ++i) {
          const VooSampleKind k = r.kinds[i];
          if (k == VooSampleKind::local_fallback) ++fallbacks;
          if (k != VooSampleKind::local_uniform && k != VooSampleKind::local_gaussian) continue;
          const Eigen::Index b = best_before(r, i);
          BOOST_REQUIRE(b >= 0);
          const double to_best = (r.points.col(i) - r.points.col(b)).norm();
          double nearest_other = std::numeric_limits<double>::infinity(), nn_of_best = nearest_other;
          for (Eigen::Index j = 0; j < i; ++j) {
            if (j == b) continue;
            nearest_other = std::min(nearest_other, (r.points.col(i) - r.points.col(j)).norm());
            nn_of_best = std::min(nn_of_best, (r.points.col(b) - r.points.col(j)).norm());
          }
          if (acc == VooAcceptance::exact_voronoi) {
            BOOST_TEST(to_best < nearest_other);
            ++checked_exact;
          } else {
            BOOST_TEST(to_best < nn_of_best * nn_of_best);
            ++checked_paper;
          }
          BOOST_TEST(r.inner_tries[i] >= 1);
          BOOST_TEST((r.inner_tries[i] <= o.n_switch) == (k == VooSampleKind::local_uniform));
        }
      }
    }
  }
  std::cout << "acceptance checked on " << checked_exact << " exact-Voronoi and " << checked_paper
            << " paper-radius local samples (" << fallbacks << " fallbacks)\n";
  BOOST_TEST(checked_exact > 500);
  BOOST_TEST(checked_paper > 500);
}

BOOST_AUTO_TEST_CASE(inner_loop_respects_its_bound) {
  // In a tiny box every nearest-neighbour distance is < 0.2, so the paper's radius r = nn² < 0.04
  // is smaller than the Gaussian's typical step 0.6·nn: most local samples exhaust their tries.
  const Box box = Box::cube(2, -0.05, 0.05);
  for (int max_tries : {500, 37}) {
    VooOptions o;
    o.acceptance = VooAcceptance::paper_radius;
    o.iterations = 200;
    o.max_inner_tries = max_tries;
    o.n_switch = std::min(20, max_tries);
    Rng rng(3);
    const VooResult r = lego::opt::minimize(sphere, box, o, rng);
    check_invariants(r, box, o);
    int fallbacks = 0, over = 0;
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      over += r.inner_tries[i] > max_tries;
      if (r.kinds[i] == VooSampleKind::local_fallback) {
        ++fallbacks;
        BOOST_TEST(r.inner_tries[i] == max_tries);
      }
    }
    BOOST_TEST(over == 0);
    BOOST_TEST(fallbacks > 20);
    std::cout << "max_inner_tries " << max_tries << ": " << fallbacks << " fallbacks in " << r.size() - o.n_init
              << " iterations\n";
  }
}

BOOST_AUTO_TEST_CASE(high_dimensional_run_works) {
  // The direct 120-D baseline's box. (Speed is measured by benchmarks, not asserted here.)
  const Box box = Box::cube(120, -15, 15);
  for (VooAcceptance acc : {VooAcceptance::paper_radius, VooAcceptance::exact_voronoi}) {
    VooOptions o;
    o.acceptance = acc;
    Rng rng(123456789);
    const VooResult paper_budget = lego::opt::minimize(sphere, box, o, rng);
    check_invariants(paper_budget, box, o);
    o.iterations = 300;
    const VooResult long_run = lego::opt::minimize(sphere, box, o, rng);
    check_invariants(long_run, box, o);
    // Progress over the initial design, measured on the objective itself.
    BOOST_TEST(long_run.best_value < long_run.best_so_far(o.n_init - 1));
  }
}

BOOST_AUTO_TEST_CASE(misuse_throws) {
  const Box box = Box::cube(2, -1, 1);
  VooOptions bad;
  bad.n_init = 1;
  BOOST_CHECK_THROW(lego::opt::Voo(box, bad), lego::InvalidArgument);
  bad = VooOptions();
  bad.p_global = 1.5;
  BOOST_CHECK_THROW(lego::opt::Voo(box, bad), lego::InvalidArgument);
  bad = VooOptions();
  bad.threads = 0;
  BOOST_CHECK_THROW(lego::opt::Voo(box, bad), lego::InvalidArgument);
  BOOST_CHECK_THROW(Box::cube(2, 1, 1), lego::InvalidArgument);
  BOOST_CHECK_THROW(Box::cube(0, -1, 1), lego::InvalidArgument);
  BOOST_CHECK_THROW(Box(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(3)), lego::InvalidArgument);

  lego::opt::Voo voo(box, VooOptions());
  Rng rng(1);
  const Eigen::Ref<const Eigen::MatrixXd> X = voo.ask(rng);
  BOOST_TEST(X.cols() == 16);
  BOOST_CHECK_THROW(voo.ask(rng), lego::InvalidArgument);                     // not told yet
  BOOST_CHECK_THROW(voo.tell(Eigen::VectorXd::Zero(3)), lego::InvalidArgument);  // wrong count
  voo.tell(Eigen::VectorXd::LinSpaced(16, 16, 1));
  BOOST_TEST(voo.best_index() == 15);
  BOOST_TEST(voo.default_batch() == 1);
  BOOST_CHECK_THROW(voo.ask(rng, 0), lego::InvalidArgument);
  BOOST_TEST(voo.ask(rng, 3).cols() == 3);  // a batch of 3, pending until told
  BOOST_TEST(voo.num_pending() == 3);
}

BOOST_AUTO_TEST_CASE(float_instantiation) {
  // The ask/tell state and minimize() compile and run for float too.
  const lego::opt::BoxTpl<float> box = lego::opt::BoxTpl<float>::cube(3, -15.f, 15.f);
  VooOptions o;
  Rng rng(11);
  const auto r = lego::opt::minimize(
      [](const Eigen::Ref<const Eigen::VectorXf>& x) { return x.squaredNorm(); }, box, o, rng);
  BOOST_TEST(r.size() == 46);
  BOOST_TEST(r.best_value < r.best_so_far(15) + 1e-6f);
  BOOST_TEST(std::isfinite(r.best_value));
}

BOOST_AUTO_TEST_CASE(steady_state_ask_tell_does_not_allocate) {
  // After the constructor reserved n_init + iterations points, a whole run of ask/evaluate/tell
  // allocates nothing, in 2-D and in 120-D, with either acceptance test.
  for (int d : {2, 120}) {
    for (VooAcceptance acc : {VooAcceptance::paper_radius, VooAcceptance::exact_voronoi}) {
      VooOptions o;
      o.iterations = 200;
      o.acceptance = acc;
      const Box box = Box::cube(d, -15, 15);
      lego::opt::Voo voo(box, o);
      Rng rng(d);
      Eigen::VectorXd values(o.n_init);
      lego::testing::AllocationCounter counter;
      while (voo.num_evaluated() < o.n_init + o.iterations) {
        const Eigen::Ref<const Eigen::MatrixXd> X = voo.ask(rng);
        auto head = values.head(X.cols());
        lego::opt::evaluate_batch<double>(sphere, X, 1, head);
        voo.tell(head);
      }
      BOOST_TEST(counter.count() == 0);
      BOOST_TEST(voo.num_evaluated() == 216);
    }
  }
}

// opt::data_box: the points' range widened by the margin, clipped to the outer box.
BOOST_AUTO_TEST_CASE(data_box_around_points) {
  Eigen::MatrixXd P(2, 3);
  P << -1, 0, 3,  //
      2, 2, 2;    // no extent in y: widened by margin × the widest extent (4)
  const lego::opt::Box outer = lego::opt::Box::cube(2, -15, 15);
  const lego::opt::Box b = lego::opt::data_box(P, 0.25, outer);
  BOOST_TEST(b.lower()(0) == -2.0);
  BOOST_TEST(b.upper()(0) == 4.0);
  BOOST_TEST(b.lower()(1) == 1.0);
  BOOST_TEST(b.upper()(1) == 3.0);
  for (Eigen::Index i = 0; i < P.cols(); ++i) BOOST_TEST(b.contains(P.col(i)));
  // Clipped to the outer box; a region that misses it, bad margins and shapes throw.
  const lego::opt::Box clipped = lego::opt::data_box(P, 10.0, outer);
  BOOST_TEST((clipped.lower().array() == -15).all());
  BOOST_TEST(clipped.upper()(0) == 15.0);
  BOOST_CHECK_THROW(lego::opt::data_box(Eigen::MatrixXd(Eigen::MatrixXd::Constant(2, 1, 20.0)), 0.1, outer), lego::InvalidArgument);
  BOOST_CHECK_THROW(lego::opt::data_box(P, -0.1, outer), lego::InvalidArgument);
  BOOST_CHECK_THROW(lego::opt::data_box(Eigen::MatrixXd(3, 2), 0.1, outer), lego::InvalidArgument);
  BOOST_CHECK_THROW(lego::opt::data_box(Eigen::MatrixXd(2, 0), 0.1, outer), lego::InvalidArgument);
}

// opt/pareto.hpp against a brute-force O(N²) dominance check on random point sets (2, 3 and 4
// objectives, ties and duplicates), non_dominated_sort against the definition of its ranks and against
// peeling fronts one at a time, hand-worked examples (front, ranks, crowding distances), unscored
// (+inf) designs, NaN and -inf rejected; report/pareto_svg.hpp parsed as XML: one dot per design, the
// front, the line along the 2-D front in x order, the chosen ring.
namespace pareto_cases {
using namespace lego;
using Eigen::Index;

namespace {

using Scalars = boost::mpl::list<float, double>;
constexpr double inf = std::numeric_limits<double>::infinity();

template <class S>
using Points = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

// Dominance as the definition states it, written independently of the header: a ≤ b everywhere and
// a < b somewhere, where an unscored point (any +inf) loses to every scored one.
template <class S>
bool brute_dominates(const Points<S>& P, Index a, Index b) {
  const bool sa = P.col(a).allFinite(), sb = P.col(b).allFinite();
  if (sa && !sb) return true;
  if (!sa && sb) return false;
  bool le = true, lt = false;
  for (Index i = 0; i < P.rows(); ++i) le = le && P(i, a) <= P(i, b), lt = lt || P(i, a) < P(i, b);
  return le && lt;
}

template <class S>
std::vector<Index> brute_front(const Points<S>& P, const std::vector<char>& alive) {
  std::vector<Index> f;
  for (Index j = 0; j < P.cols(); ++j) {
    if (!alive[std::size_t(j)]) continue;
    bool dominated = false;
    for (Index k = 0; k < P.cols(); ++k) dominated = dominated || (alive[std::size_t(k)] && brute_dominates(P, k, j));
    if (!dominated) f.push_back(j);
  }
  return f;
}

// m × n points on a coarse integer grid (so objectives tie often), with some columns copies of
// earlier ones (exact duplicates) and, when `unscored` > 0, that many columns with a +inf.
template <class S>
Points<S> random_points(Rng& rng, int m, int n, int levels, int unscored = 0) {
  Points<S> P(m, n);
  for (Index j = 0; j < n; ++j) {
    if (j > 0 && rng.below(5) == 0) {
      P.col(j) = P.col(Index(rng.below(std::uint64_t(j))));
      continue;
    }
    for (Index i = 0; i < m; ++i) P(i, j) = S(rng.below(std::uint64_t(levels))) - S(levels / 2);
  }
  for (int u = 0; u < unscored; ++u) P(Index(rng.below(std::uint64_t(m))), Index(rng.below(std::uint64_t(n)))) = S(inf);
  return P;
}

// Elements of the SVG called `name` with class `cls` (any class when empty), the whole tree searched.
void collect(const io::xml::Element& e, const std::string& name, const std::string& cls, std::vector<const io::xml::Element*>& out) {
  if (e.name() == name && (cls.empty() || e.value_or("class", "") == cls)) out.push_back(&e);
  for (const io::xml::Element& c : io::xml::children(e)) collect(c, name, cls, out);
}
std::vector<const io::xml::Element*> elements(const io::xml::Document& d, const std::string& name, const std::string& cls = "") {
  std::vector<const io::xml::Element*> out;
  collect(d.root(), name, cls, out);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE_TEMPLATE(front_matches_brute_force, S, Scalars) {
  Rng rng(11);
  int fronts_with_duplicates = 0;
  for (int m : {2, 3, 4})
    for (int trial = 0; trial < 40; ++trial) {
      const int n = 1 + int(rng.below(60)), levels = 2 + int(rng.below(8));
      const Points<S> P = random_points<S>(rng, m, n, levels, trial % 4 == 3 ? 3 : 0);
      const std::vector<Index> front = opt::pareto_front(P);
      BOOST_TEST(front == brute_front(P, std::vector<char>(std::size_t(n), 1)), "m " << m << " n " << n << " trial " << trial);
      BOOST_TEST(std::is_sorted(front.begin(), front.end()));
      for (std::size_t a = 0; a < front.size(); ++a)
        for (std::size_t b = a + 1; b < front.size(); ++b) fronts_with_duplicates += P.col(front[a]) == P.col(front[b]);
      for (Index a = 0; a < std::min(n, 12); ++a)
        for (Index b = 0; b < std::min(n, 12); ++b) BOOST_TEST(opt::dominates(P.col(a), P.col(b)) == brute_dominates(P, a, b));
    }
  BOOST_TEST(fronts_with_duplicates > 0);  // the sets did exercise identical points on the front
}

BOOST_AUTO_TEST_CASE_TEMPLATE(ranks_satisfy_their_definition, S, Scalars) {
  Rng rng(12);
  int deepest = 0;
  for (int m : {2, 3, 4})
    for (int trial = 0; trial < 30; ++trial) {
      const int n = 1 + int(rng.below(70));
      const Points<S> P = random_points<S>(rng, m, n, 3 + int(rng.below(6)), trial % 3 == 2 ? 4 : 0);
      const std::vector<int> rank = opt::non_dominated_sort(P);
      BOOST_TEST_REQUIRE(rank.size() == std::size_t(n));
      for (Index p = 0; p < n; ++p) {
        const int k = rank[std::size_t(p)];
        BOOST_TEST_REQUIRE(k >= 0);
        deepest = std::max(deepest, k);
        bool by_previous = false;
        for (Index q = 0; q < n; ++q) {
          if (rank[std::size_t(q)] >= k) BOOST_TEST(!brute_dominates(P, q, p), "rank " << k << " point dominated at same/higher rank");
          if (rank[std::size_t(q)] == k - 1) by_previous = by_previous || brute_dominates(P, q, p);
        }
        BOOST_TEST((k == 0 || by_previous), "point " << p << " of rank " << k << " not dominated by rank " << k - 1);
      }
      // Peeling: rank k is the brute-force front of what remains once ranks < k are removed.
      std::vector<char> alive(std::size_t(n), 1);
      for (int k = 0; std::count(alive.begin(), alive.end(), 1) > 0; ++k) {
        const std::vector<Index> f = brute_front(P, alive);
        std::vector<Index> at_k;
        for (Index p = 0; p < n; ++p)
          if (rank[std::size_t(p)] == k) at_k.push_back(p);
        BOOST_TEST(f == at_k, "rank " << k);
        for (Index p : f) alive[std::size_t(p)] = 0;
      }
    }
  BOOST_TEST(deepest >= 3);  // some sets were deep enough to test ranks beyond the first two
}

BOOST_AUTO_TEST_CASE(results_follow_the_points_under_permutation) {
  Rng rng(13);
  const Points<double> P = random_points<double>(rng, 3, 50, 5);
  std::vector<Index> perm(50);
  for (Index j = 0; j < 50; ++j) perm[std::size_t(j)] = j;
  for (Index j = 49; j > 0; --j) std::swap(perm[std::size_t(j)], perm[rng.below(std::uint64_t(j + 1))]);
  Points<double> Q(3, 50);
  for (Index j = 0; j < 50; ++j) Q.col(j) = P.col(perm[std::size_t(j)]);
  const std::vector<int> rp = opt::non_dominated_sort(P), rq = opt::non_dominated_sort(Q);
  for (Index j = 0; j < 50; ++j) BOOST_TEST(rq[std::size_t(j)] == rp[std::size_t(perm[std::size_t(j)])]);
  BOOST_TEST(opt::non_dominated_sort(P) == rp);  // deterministic
}

BOOST_AUTO_TEST_CASE(hand_worked_example) {
  // Minimise both: (1,5) (2,3) (3,4) (4,1) (2,3) (5,5). (3,4) loses to (2,3); (5,5) to (3,4).
  Points<double> P(2, 6);
  P << 1, 2, 3, 4, 2, 5,
       5, 3, 4, 1, 3, 5;
  BOOST_TEST(opt::pareto_front(P) == (std::vector<Index>{0, 1, 3, 4}));
  BOOST_TEST(opt::non_dominated_sort(P) == (std::vector<int>{0, 0, 1, 0, 0, 2}));
  // Crowding in front 0: objective 0 sorts 0,1,4,3 (range 3), objective 1 sorts 3,1,4,0 (range 4), so
  // point 1 gets (2-1)/3 + (3-1)/4 and point 4 gets (4-2)/3 + (5-3)/4; the rest are ends or alone.
  const Eigen::VectorXd d = opt::crowding_distance(P, opt::non_dominated_sort(P));
  BOOST_TEST(d(1) == 1.0 / 3 + 0.5, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(d(4) == 2.0 / 3 + 0.5, boost::test_tools::tolerance(1e-15));
  for (Index j : {0, 2, 3, 5}) BOOST_TEST(std::isinf(d(j)));
  // Dominance: equal points do not dominate; one strictly better objective suffices; a trade-off is neither.
  const Eigen::Vector2d a(1, 2), b(1, 3), c(2, 1);
  BOOST_TEST(!opt::dominates(a, a));
  BOOST_TEST(opt::dominates(a, b));
  BOOST_TEST(!opt::dominates(b, a));
  BOOST_TEST(!opt::dominates(b, c));
  BOOST_TEST(!opt::dominates(c, b));
  // One point, and no points.
  BOOST_TEST(opt::pareto_front(Points<double>::Zero(3, 1)) == (std::vector<Index>{0}));
  BOOST_TEST(opt::pareto_front(Points<double>(3, 0)).empty());
  BOOST_TEST(opt::non_dominated_sort(Points<double>(3, 0)).empty());
  // A chain in 3 objectives: each point beats the next in one objective and ties the others.
  Points<double> C(3, 4);
  C << 0, 1, 1, 1,
       0, 0, 1, 1,
       0, 0, 0, 1;
  BOOST_TEST(opt::non_dominated_sort(C) == (std::vector<int>{0, 1, 2, 3}));
}

BOOST_AUTO_TEST_CASE(crowding_distance_edge_cases) {
  // Fronts of one or two points are all ends.
  Points<double> P(2, 3);
  P << 0, 1, 2,
       2, 1, 0;
  const Eigen::VectorXd two = opt::crowding_distance(P, {0, 0, 1});
  BOOST_TEST((std::isinf(two(0)) && std::isinf(two(1)) && std::isinf(two(2))));
  // An objective constant over the front adds nothing (no 0/0); the ends are still +inf.
  Points<double> Q(2, 4);
  Q << 0, 1, 2, 4,
       7, 7, 7, 7;
  const Eigen::VectorXd q = opt::crowding_distance(Q, {0, 0, 0, 0});
  BOOST_TEST(q(1) == 0.5);
  BOOST_TEST(q(2) == 0.75);
  BOOST_TEST((std::isinf(q(0)) && std::isinf(q(3))));
  // A front of unscored points: infinite ranges add nothing, and no NaN comes out.
  Points<double> U(3, 4);
  U << inf, 1, 2, inf,
       1, inf, 3, 2,
       3, 2, inf, 2;
  BOOST_TEST(opt::non_dominated_sort(U) == (std::vector<int>{0, 0, 0, 0}));
  const Eigen::VectorXd u = opt::crowding_distance(U, opt::non_dominated_sort(U));
  BOOST_TEST(!u.array().isNaN().any());
  BOOST_CHECK_THROW(opt::crowding_distance(Q, {0, 0, 0}), InvalidArgument);
  BOOST_CHECK_THROW(opt::crowding_distance(Q, {0, -1, 0, 0}), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(unscored_designs_lose_to_every_scored_one) {
  // Design 2 is best in objective 0 but could not be scored in objective 1.
  Points<double> P(2, 4);
  P << 5, 6, 0, 9,
       5, 4, inf, 9;
  BOOST_TEST(opt::pareto_front(P) == (std::vector<Index>{0, 1}));
  BOOST_TEST(opt::non_dominated_sort(P) == (std::vector<int>{0, 0, 2, 1}));  // below even (9, 9)
  BOOST_TEST(opt::dominates(Eigen::Vector2d(100, 100), Eigen::Vector2d(0, inf)));
  BOOST_TEST(!opt::dominates(Eigen::Vector2d(0, inf), Eigen::Vector2d(100, 100)));
  // When nothing could be scored, the unscored compare among themselves (+inf ties +inf).
  Points<double> U(2, 4);
  U << inf, inf, 1, inf,
       1, 2, inf, inf;
  BOOST_TEST(opt::pareto_front(U) == (std::vector<Index>{0, 2}));
  BOOST_TEST(opt::non_dominated_sort(U) == (std::vector<int>{0, 1, 0, 2}));
  BOOST_TEST(!opt::dominates(Eigen::Vector2d(inf, inf), Eigen::Vector2d(inf, inf)));
}

BOOST_AUTO_TEST_CASE(nan_and_minus_infinity_are_rejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double bad : {nan, -inf}) {
    Points<double> P(3, 5);
    P.setOnes();
    P(1, 3) = bad;
    BOOST_CHECK_THROW(opt::pareto_front(P), InvalidArgument);
    BOOST_CHECK_THROW(opt::non_dominated_sort(P), InvalidArgument);
    BOOST_CHECK_THROW(opt::crowding_distance(P, std::vector<int>(5, 0)), InvalidArgument);
    BOOST_CHECK_THROW(opt::dominates(P.col(0), P.col(3)), InvalidArgument);
    BOOST_CHECK_THROW(opt::dominates(P.col(3), P.col(0)), InvalidArgument);
    BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b", "c"}, 0, 1, -1, "t"), InvalidArgument);
  }
  Points<double> P = Points<double>::Ones(2, 3);
  P(0, 2) = nan;
  try {
    opt::pareto_front(P);
    BOOST_FAIL("NaN accepted");
  } catch (const InvalidArgument& e) {
    BOOST_TEST(std::string(e.what()).find("objective 0 of point 2 is NaN") != std::string::npos, e.what());
  }
  BOOST_CHECK_THROW(opt::dominates(Eigen::Vector2d(1, 2), Eigen::Vector3d(1, 2, 3)), InvalidArgument);
  BOOST_CHECK_THROW(opt::pareto_front(Points<double>(0, 4)), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(svg_draws_every_design_the_front_and_the_chosen_one) {
  Rng rng(14);
  const int n = 40;
  Points<double> P = random_points<double>(rng, 3, n, 7);
  P(1, 5) = inf;  // one design could not be scored: still drawn, in the ∞ band
  const std::vector<Index> front = opt::pareto_front(P);
  // A front design whose two drawn objectives differ, so a ring drawn with them swapped would show.
  Index chosen = -1;
  for (Index j : front)
    if (P(0, j) != P(1, j)) chosen = j;
  BOOST_TEST_REQUIRE(chosen >= 0);
  const std::string svg = report::pareto_svg(P, {"error <mm>", "joints & links", "mass"}, 0, 1, chosen, "front of \"designs\"");
  const io::xml::Document doc = io::xml::parse(svg, "pareto.svg");  // throws unless well-formed
  BOOST_TEST(std::string(doc.root().name()) == "svg");
  BOOST_TEST(elements(doc, "circle", "point").size() == std::size_t(n));
  BOOST_TEST(elements(doc, "circle", "front").size() == front.size());
  const auto ring = elements(doc, "circle", "chosen");
  BOOST_TEST_REQUIRE(ring.size() == 1u);
  // The ring sits on the chosen design's dot.
  const auto dots = elements(doc, "circle", "point");
  BOOST_TEST(ring[0]->value_or("cx", "") == dots[std::size_t(chosen)]->value_or("cx", ""));
  BOOST_TEST(ring[0]->value_or("cy", "") == dots[std::size_t(chosen)]->value_or("cy", ""));
  const auto label = elements(doc, "text", "chosen-label");
  BOOST_TEST_REQUIRE(label.size() == 1u);
  BOOST_TEST(std::string(label[0]->text()).find("design " + std::to_string(chosen)) == 0);
  BOOST_TEST(svg.find("error &lt;mm&gt;") != std::string::npos);
  BOOST_TEST(svg.find("\u221e") != std::string::npos);
  // The line joins exactly the front points non-dominated in objectives 0 and 1, left to right.
  Points<double> F2(2, Index(front.size()));
  for (std::size_t k = 0; k < front.size(); ++k) F2.col(Index(k)) = P.block(0, front[k], 2, 1);
  const std::size_t traced = opt::pareto_front(F2).size();
  const auto lines = elements(doc, "polyline", "front-line");
  BOOST_TEST_REQUIRE(lines.size() == 1u);
  std::vector<double> xs;
  const std::string pts(lines[0]->value_or("points", ""));
  for (std::size_t at = 0; at < pts.size();) {
    xs.push_back(std::stod(pts.substr(at)));
    at = pts.find(' ', at);
    if (at == std::string::npos) break;
    ++at;
  }
  BOOST_TEST(xs.size() == traced);
  BOOST_TEST(std::is_sorted(xs.begin(), xs.end()));
  BOOST_TEST(traced < front.size());  // in 3 objectives some front points are hidden in these two axes
  // No chosen design: no ring, no label.
  const io::xml::Document none = io::xml::parse(report::pareto_svg(P, {"a", "b", "c"}, 2, 0, -1, "t"), "none.svg");
  BOOST_TEST(elements(none, "circle", "chosen").empty());
  BOOST_TEST(elements(none, "text", "chosen-label").empty());
  BOOST_TEST(elements(none, "circle", "point").size() == std::size_t(n));
  // Bad arguments.
  BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b"}, 0, 1, -1, "t"), InvalidArgument);
  BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b", "c"}, 0, 0, -1, "t"), InvalidArgument);
  BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b", "c"}, 0, 3, -1, "t"), InvalidArgument);
  BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b", "c"}, 0, 1, n, "t"), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(svg_of_a_two_objective_front_joins_all_of_it) {
  Points<float> P(2, 5);
  P << 1, 2, 3, 4, 3,
       4, 2, 1, 0.5f, 3;
  const io::xml::Document doc = io::xml::parse(report::pareto_svg(P, {"f1", "f2"}, 0, 1, 3, "two"), "two.svg");
  const auto dots = elements(doc, "circle", "point"), ring = elements(doc, "circle", "chosen");
  BOOST_TEST_REQUIRE(dots.size() == 5u);
  BOOST_TEST_REQUIRE(ring.size() == 1u);
  BOOST_TEST(ring[0]->value_or("cx", "") == dots[3]->value_or("cx", ""));
  BOOST_TEST(ring[0]->value_or("cy", "") == dots[3]->value_or("cy", ""));
  BOOST_TEST(elements(doc, "circle", "front").size() == 4u);
  BOOST_TEST_REQUIRE(elements(doc, "polyline", "front-line").size() == 1u);
  const std::string pts(elements(doc, "polyline", "front-line")[0]->value_or("points", ""));
  BOOST_TEST(std::count(pts.begin(), pts.end(), ',') == 4);
}
}  // namespace pareto_cases
