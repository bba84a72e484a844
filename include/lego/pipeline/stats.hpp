#pragma once
// Summary statistics of a handful of runs (mean, sample std, quantiles) and the one-sided
// Mann–Whitney U test that the paper's comparison over 10 seeds calls for. Conventions follow
// numpy / scipy so a reader can check a number with one line of Python:
//  - std is the sample standard deviation (ddof = 1; a single value has std 0, not NaN);
//  - quantile is numpy's default 'linear' rule on the sorted values;
//  - mann_whitney_less(x, y) is scipy.stats.mannwhitneyu(x, y, alternative='less'): U = #{x_i > y_j}
//    + ½ #{x_i = y_j}, p = P(U ≤ u) under H0. Exact (the null distribution counted) when there are no
//    ties, the normal approximation with tie correction and continuity correction otherwise.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "lego/core/error.hpp"

namespace lego::pipeline {

// The arithmetic mean of v; throws InvalidArgument when v is empty or holds a non-finite value.
inline double mean(const std::vector<double>& v) {
  require(!v.empty(), "mean: no values");
  double s = 0;
  for (double x : v) {
    require(std::isfinite(x), "mean: non-finite value");
    s += x;
  }
  return s / double(v.size());
}

// The sample standard deviation (ddof = 1) of v; 0 for one value. Same errors as mean().
inline double sample_std(const std::vector<double>& v) {
  const double m = mean(v);
  if (v.size() < 2) return 0;
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

// The q-quantile (q in [0, 1]) of v by numpy's 'linear' rule; same errors as mean().
inline double quantile(std::vector<double> v, double q) {
  require(q >= 0 && q <= 1, "quantile: q must lie in [0, 1]");
  mean(v);  // validates
  std::sort(v.begin(), v.end());
  const double h = q * double(v.size() - 1);
  const std::size_t i = std::size_t(std::floor(h));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (h - double(i)) * (v[i + 1] - v[i]);
}

// Mean, spread and range of a set of run results.
struct Summary {
  double mean = 0, std = 0, min = 0, q25 = 0, median = 0, q75 = 0, max = 0;
  std::size_t n = 0;
};

// The Summary of v; same errors as mean().
inline Summary summarize(const std::vector<double>& v) {
  Summary s;
  s.n = v.size();
  s.mean = mean(v);
  s.std = sample_std(v);
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  s.q25 = quantile(v, 0.25);
  s.median = quantile(v, 0.5);
  s.q75 = quantile(v, 0.75);
  return s;
}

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

}  // namespace lego::pipeline
