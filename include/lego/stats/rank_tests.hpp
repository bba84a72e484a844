#pragma once
// One-sided tests for comparing runs over a handful of seeds, as scipy computes them:
//  - mann_whitney_less(x, y) is scipy.stats.mannwhitneyu(x, y, alternative='less'): U = #{x_i > y_j}
//    + ½ #{x_i = y_j}, p = P(U ≤ u) under H0. Exact (the null distribution counted) when there are no
//    ties, the normal approximation with tie correction and continuity correction otherwise.
//  - sign_test_at_least(k, n) is scipy.stats.binomtest(k, n, 0.5, alternative='greater').pvalue: the
//    chance of k or more "wins" in n paired comparisons when each is a coin flip.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/stats/summary.hpp"

namespace lego::stats {

// A one-sided Mann–Whitney result: U of the first sample, the p-value, and how it was computed.
struct MannWhitney {
  double u = 0;
  double p = 1;
  bool exact = false;
};

namespace detail {
// P(U ≤ u) for samples of sizes n1, n2 without ties: the number of rank arrangements with
// U = k, by the recursion c(n1, n2, k) = c(n1 − 1, n2, k − n2) + c(n1, n2 − 1, k) (the largest value
// belongs to the first or to the second sample), divided by C(n1 + n2, n1). Counts are doubles: exact
// below 2^53, i.e. far beyond the 10 + 10 runs used here.
inline double mann_whitney_exact_cdf(int n1, int n2, double u) {
  // table[j][k]: arrangements of (i, j) with U = k, built up over i.
  const int kmax = n1 * n2;
  std::vector<std::vector<double>> prev(std::size_t(n2 + 1), std::vector<double>(std::size_t(kmax + 1), 0.0));
  for (int j = 0; j <= n2; ++j) prev[std::size_t(j)][0] = 1;  // i = 0: U = 0 only
  for (int i = 1; i <= n1; ++i) {
    std::vector<std::vector<double>> cur(std::size_t(n2 + 1), std::vector<double>(std::size_t(kmax + 1), 0.0));
    cur[0][0] = 1;  // j = 0: U = 0 only
    for (int j = 1; j <= n2; ++j)
      for (int k = 0; k <= i * j; ++k) {
        double c = cur[std::size_t(j - 1)][std::size_t(k)];     // largest value in sample 2
        if (k >= j) c += prev[std::size_t(j)][std::size_t(k - j)];  // largest in sample 1: beats all j
        cur[std::size_t(j)][std::size_t(k)] = c;
      }
    prev = std::move(cur);
  }
  double below = 0, total = 0;
  for (int k = 0; k <= kmax; ++k) {
    total += prev[std::size_t(n2)][std::size_t(k)];
    if (double(k) <= u + 1e-9) below += prev[std::size_t(n2)][std::size_t(k)];
  }
  return below / total;
}
}  // namespace detail

// One-sided test that x tends to be smaller than y (scipy's alternative='less', see the file comment).
// Throws InvalidArgument for an empty sample or a non-finite value.
inline MannWhitney mann_whitney_less(const std::vector<double>& x, const std::vector<double>& y) {
  require(!x.empty() && !y.empty(), "mann_whitney_less: both samples must be non-empty");
  mean(x);
  mean(y);
  const std::size_t n1 = x.size(), n2 = y.size();
  MannWhitney r;
  for (double a : x)
    for (double b : y) r.u += a > b ? 1.0 : a == b ? 0.5 : 0.0;
  // Tie groups over the pooled sample, for the exactness decision and the variance correction.
  std::vector<double> pooled(x);
  pooled.insert(pooled.end(), y.begin(), y.end());
  std::sort(pooled.begin(), pooled.end());
  double tie_term = 0;
  for (std::size_t i = 0; i < pooled.size();) {
    std::size_t j = i;
    while (j < pooled.size() && pooled[j] == pooled[i]) ++j;
    const double t = double(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  if (tie_term == 0) {
    r.exact = true;
    r.p = detail::mann_whitney_exact_cdf(int(n1), int(n2), r.u);
    return r;
  }
  const double N = double(n1 + n2), m = double(n1) * double(n2) / 2;
  const double var = double(n1) * double(n2) / 12 * ((N + 1) - tie_term / (N * (N - 1)));
  if (!(var > 0)) {  // every value equal: no evidence either way
    r.p = 1;
    return r;
  }
  const double z = (r.u - m + 0.5) / std::sqrt(var);  // continuity correction towards the null
  r.p = 0.5 * std::erfc(-z / std::sqrt(2.0));
  return r;
}

// P(X ≥ k) for X ~ Binomial(n, 1/2): the one-sided sign test of k wins in n pairs. Throws
// InvalidArgument unless 0 ≤ n ≤ 1000 (the coefficients stay exact in double far beyond the 10 seeds used).
inline double sign_test_at_least(int k, int n) {
  require(n >= 0 && n <= 1000, "sign_test_at_least: n must lie in [0, 1000]");
  double p = 0, c = 1;  // c = C(n, i)
  for (int i = 0; i <= n; ++i) {
    if (i >= k) p += c;
    c = c * double(n - i) / double(i + 1);
  }
  return p / std::pow(2.0, n);
}

}  // namespace lego::stats
