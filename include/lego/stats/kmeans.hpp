#pragma once
// Seeded k-means (e.g. the families of a latent map): k-means++ seeding, then Lloyd iterations until no assignment changes; the best of `restarts` runs by
// inertia. Every draw comes from the Rng passed in, so the clustering is a function of the seed.
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/rng.hpp"

namespace lego::stats {

struct KMeansResult {
  std::vector<int> label;     // per point (column), in [0, k)
  Eigen::MatrixXd centres;    // d × k
  double inertia = 0;         // sum of squared distances to the assigned centre
  int iterations = 0;         // Lloyd iterations of the kept run
};

namespace detail {
inline KMeansResult kmeans_once(const Eigen::MatrixXd& X, int k, Rng& rng, int max_iterations) {
  const Eigen::Index n = X.cols();
  KMeansResult r;
  r.centres.resize(X.rows(), k);
  // k-means++: the first centre uniform, each next one with probability ∝ squared distance.
  r.centres.col(0) = X.col(Eigen::Index(rng.below(std::uint64_t(n))));
  std::vector<double> d2(std::size_t(n), std::numeric_limits<double>::infinity());
  for (int c = 1; c < k; ++c) {
    double total = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      d2[std::size_t(i)] = std::min(d2[std::size_t(i)], (X.col(i) - r.centres.col(c - 1)).squaredNorm());
      total += d2[std::size_t(i)];
    }
    Eigen::Index pick = n - 1;
    if (total > 0) {
      double t = rng.uniform() * total;
      for (Eigen::Index i = 0; i < n; ++i) {
        t -= d2[std::size_t(i)];
        if (t < 0) {
          pick = i;
          break;
        }
      }
    } else {
      pick = Eigen::Index(rng.below(std::uint64_t(n)));
    }
    r.centres.col(c) = X.col(pick);
  }
  r.label.assign(std::size_t(n), -1);
  for (int it = 0; it < max_iterations; ++it) {
    bool changed = false;
    r.inertia = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      int best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (int c = 0; c < k; ++c) {
        const double d = (X.col(i) - r.centres.col(c)).squaredNorm();
        if (d < bd) bd = d, best = c;
      }
      if (r.label[std::size_t(i)] != best) changed = true;
      r.label[std::size_t(i)] = best;
      r.inertia += bd;
    }
    r.iterations = it + 1;
    if (!changed) break;
    // Update; an emptied cluster keeps its centre (it may win points back next iteration).
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(X.rows(), k);
    std::vector<int> count(std::size_t(k), 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      sum.col(r.label[std::size_t(i)]) += X.col(i);
      ++count[std::size_t(r.label[std::size_t(i)])];
    }
    for (int c = 0; c < k; ++c)
      if (count[std::size_t(c)] > 0) r.centres.col(c) = sum.col(c) / double(count[std::size_t(c)]);
  }
  return r;
}
}  // namespace detail

// k clusters of the columns of X (d × n, finite, n ≥ k ≥ 1): the lowest-inertia result of `restarts`
// k-means++ / Lloyd runs drawn from rng (ties: the earliest run). Throws InvalidArgument on bad input.
inline KMeansResult kmeans(const Eigen::MatrixXd& X, int k, Rng& rng, int restarts = 10, int max_iterations = 300) {
  require(k >= 1 && X.cols() >= k, "kmeans: need 1 <= k <= number of points");
  require(X.allFinite(), "kmeans: points must be finite");
  require(restarts >= 1 && max_iterations >= 1, "kmeans: restarts and max_iterations must be >= 1");
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  for (int r = 0; r < restarts; ++r) {
    KMeansResult run = detail::kmeans_once(X, k, rng, max_iterations);
    if (run.inertia < best.inertia) best = std::move(run);
  }
  return best;
}

}  // namespace lego::stats
