#define BOOST_TEST_MODULE stats
// stats/: summary statistics against numpy, the Mann–Whitney U test against scipy, the sign test
// against exact binomial tails, k-means on separable clusters.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <vector>

#include "lego/core/rng.hpp"
#include "lego/stats/kmeans.hpp"
#include "lego/stats/rank_tests.hpp"
#include "lego/stats/summary.hpp"

namespace stats = lego::stats;

BOOST_AUTO_TEST_CASE(summary_statistics_match_numpy) {
  // numpy: mean, std(ddof=1), quantile 0.25 / 0.5 / 0.75 ('linear').
  const std::vector<double> v = {3.0, 1.0, 4.0, 1.5, 9.0, 2.6};
  const stats::Summary s = stats::summarize(v);
  BOOST_TEST(s.mean == 3.516666666666667, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.std == 2.891654658956817, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.q25 == 1.775, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.median == 2.8, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.q75 == 3.75, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.min == 1.0);
  BOOST_TEST(s.max == 9.0);
  BOOST_TEST(stats::sample_std({5.0}) == 0.0);
  BOOST_CHECK_THROW(stats::mean({}), lego::InvalidArgument);
  BOOST_CHECK_THROW(stats::mean({1.0, std::nan("")}), lego::InvalidArgument);
}

BOOST_AUTO_TEST_CASE(mann_whitney_matches_scipy) {
  // scipy.stats.mannwhitneyu(x, y, alternative='less', method=...) (scipy 1.10.1).
  auto check = [](const std::vector<double>& x, const std::vector<double>& y, double u, double p, bool exact) {
    const stats::MannWhitney r = stats::mann_whitney_less(x, y);
    BOOST_TEST(r.u == u);
    BOOST_TEST(r.exact == exact);
    BOOST_TEST(r.p == p, boost::test_tools::tolerance(1e-12));
  };
  // No ties: exact (scipy method='exact').
  check({1.1, 2.3, 0.7, 4.2, 3.3}, {5.1, 6.2, 2.9, 7.7, 4.8, 8.0}, 2.0, 0.008658008658008658, true);
  check({97.5, 99.1, 101.2, 95.0, 102.3, 98.8, 100.1, 96.4, 103.0, 97.9},
        {150.2, 140.1, 160.3, 99.5, 155.0, 148.7, 162.1, 139.9, 151.2, 145.5}, 4.0, 6.495052934681418e-05, true);
  check({3, 1, 4, 1.5, 5, 9, 2.6}, {2.7, 1.8, 2.8, 1.9}, 18.0, 0.793939393939394, true);
  // Ties: normal approximation with tie and continuity correction (scipy method='asymptotic').
  check({1, 2, 2, 3, 3, 3, 4}, {2, 3, 4, 4, 5, 5}, 8.5, 0.03913121473857309, false);
  // Ten of each, fully separated: the smallest exact p, 1 / C(20, 10).
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) a.push_back(i), b.push_back(100 + i);
  BOOST_TEST(stats::mann_whitney_less(a, b).p == 1.0 / 184756.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(stats::mann_whitney_less(b, a).p == 1.0);
  BOOST_TEST(stats::mann_whitney_less({1, 1}, {1, 1}).p == 1.0);
}

BOOST_AUTO_TEST_CASE(kmeans_recovers_separable_clusters) {
  lego::Rng data_rng(7);
  const Eigen::Vector2d centre[3] = {{0, 0}, {10, 0}, {0, 10}};
  Eigen::MatrixXd X(2, 60);
  for (int i = 0; i < 60; ++i) X.col(i) = centre[i % 3] + 0.5 * Eigen::Vector2d{data_rng.normal(), data_rng.normal()};
  lego::Rng rng(1);
  const stats::KMeansResult r = stats::kmeans(X, 3, rng);
  for (int i = 3; i < 60; ++i) BOOST_TEST(r.label[std::size_t(i)] == r.label[std::size_t(i % 3)]);
  BOOST_TEST(r.label[0] != r.label[1]);
  BOOST_TEST(r.label[1] != r.label[2]);
  BOOST_TEST(r.label[0] != r.label[2]);
  lego::Rng rng2(1);
  BOOST_TEST(stats::kmeans(X, 3, rng2).label == r.label);  // a function of the seed
  lego::Rng rng3(1);
  BOOST_CHECK_THROW(stats::kmeans(X, 61, rng3), lego::InvalidArgument);
}

BOOST_AUTO_TEST_CASE(sign_test_is_the_binomial_tail) {
  // P(X >= k), X ~ Binomial(n, 1/2), counted by hand: C(10, k) / 1024 summed over the tail.
  BOOST_TEST(stats::sign_test_at_least(10, 10) == 1.0 / 1024);
  BOOST_TEST(stats::sign_test_at_least(8, 10) == 56.0 / 1024);
  BOOST_TEST(stats::sign_test_at_least(5, 10) == 638.0 / 1024);
  BOOST_TEST(stats::sign_test_at_least(0, 10) == 1.0);
  BOOST_TEST(stats::sign_test_at_least(11, 10) == 0.0);
  BOOST_TEST(stats::sign_test_at_least(1, 1) == 0.5);
  BOOST_CHECK_THROW(stats::sign_test_at_least(1, -1), lego::InvalidArgument);
  BOOST_CHECK_THROW(stats::sign_test_at_least(1, 1001), lego::InvalidArgument);
}
