#pragma once
// Summary statistics of a handful of runs: mean, sample std, quantiles. Conventions follow numpy so a
// reader can check a number with one line of Python:
//  - std is the sample standard deviation (ddof = 1; a single value has std 0, not NaN);
//  - quantile is numpy's default 'linear' rule on the sorted values.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "lego/core/error.hpp"

namespace lego::stats {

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

}  // namespace lego::stats
