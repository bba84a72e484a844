#pragma once
// Pareto dominance over evaluated designs: N points with m objectives each, the columns of an m × N
// matrix, every objective minimised. A point with +inf in some objective is a design that could not
// be scored: every scored (all-finite) point dominates it, and unscored points compare among
// themselves by ordinary dominance (+inf ≤ +inf). This keeps dominance a strict partial order, so the
// fronts of non_dominated_sort are well defined, and an unscored design is on the front only when no
// design was scored. NaN and -inf are rejected: neither is a score a design can have.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/types.hpp"

namespace lego::opt {

namespace detail {

// Throws InvalidArgument unless every objective of `points` is a number other than -inf.
template <class Derived>
void require_objectives(const Eigen::MatrixBase<Derived>& points, const char* who) {
  for (Eigen::Index j = 0; j < points.cols(); ++j)
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      const auto v = value_of(points(i, j));
      if (std::isnan(v) || v == -std::numeric_limits<decltype(v)>::infinity())
        throw InvalidArgument(std::string(who) + ": objective " + std::to_string(i) + " of point " + std::to_string(j) +
                              " is " + (std::isnan(v) ? "NaN" : "-inf") +
                              " (objectives must be finite, or +inf for a design that could not be scored)");
    }
}

// Whether column j of `points` is scored (every objective finite); checked inputs only.
template <class Derived>
bool scored(const Eigen::MatrixBase<Derived>& points, Eigen::Index j) {
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    if (!is_finite(points(i, j))) return false;
  return true;
}

// dominates() on columns a and b of checked points, their scored flags precomputed.
template <class Derived>
bool dominates_column(const Eigen::MatrixBase<Derived>& points, Eigen::Index a, bool a_scored, Eigen::Index b,
                      bool b_scored) {
  if (a_scored != b_scored) return a_scored;
  bool strictly = false;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (points(i, b) < points(i, a)) return false;
    if (points(i, a) < points(i, b)) strictly = true;
  }
  return strictly;
}

// scored() of every column, computed once so the O(N²) pair loops do not repeat it.
template <class Derived>
std::vector<char> scored_flags(const Eigen::MatrixBase<Derived>& points) {
  std::vector<char> s(std::size_t(points.cols()));
  for (Eigen::Index j = 0; j < points.cols(); ++j) s[std::size_t(j)] = scored(points, j);
  return s;
}

}  // namespace detail

// Whether a dominates b (column vectors of one size m ≥ 1; in errors a is point 0, b point 1): a ≤ b in every objective and a < b in one, or a
// is scored and b is not (has a +inf). Throws InvalidArgument on differing sizes, NaN or -inf.
template <class DA, class DB>
bool dominates(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  require(a.cols() == 1 && b.cols() == 1 && a.rows() == b.rows() && a.rows() >= 1,
          "dominates: a and b must be vectors of one size m >= 1");
  using Scalar = typename DA::Scalar;
  MatrixX<Scalar> ab(a.rows(), 2);
  for (Eigen::Index i = 0; i < a.rows(); ++i) ab(i, 0) = a(i), ab(i, 1) = Scalar(b(i));  // element-wise: no packet store GCC misreads
  detail::require_objectives(ab, "dominates");
  return detail::dominates_column(ab, 0, detail::scored(ab, 0), 1, detail::scored(ab, 1));
}

// The indices, in increasing order, of the points (columns of the m × N `points`, m ≥ 1) that no
// point dominates. Identical points do not dominate each other, so all copies of a front point are on
// the front. O(m N²) time, O(N) memory. Throws InvalidArgument on NaN or -inf.
template <class Derived>
std::vector<Eigen::Index> pareto_front(const Eigen::MatrixBase<Derived>& points) {
  require(points.rows() >= 1, "pareto_front: points must have m >= 1 objectives (rows)");
  detail::require_objectives(points, "pareto_front");
  const std::vector<char> s = detail::scored_flags(points);
  std::vector<Eigen::Index> front;
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    bool dominated = false;
    for (Eigen::Index k = 0; k < points.cols() && !dominated; ++k)
      dominated = k != j && detail::dominates_column(points, k, s[std::size_t(k)], j, s[std::size_t(j)]);
    if (!dominated) front.push_back(j);
  }
  return front;
}

// The non-domination rank of each point (columns of the m × N `points`, m ≥ 1): 0 for the Pareto
// front, k for the front of what remains once ranks 0..k-1 are removed. Deb's fast non-dominated sort
// (NSGA-II): O(m N²) time and O(N²) memory for the lists of whom each point dominates. Throws
// InvalidArgument on NaN or -inf.
template <class Derived>
std::vector<int> non_dominated_sort(const Eigen::MatrixBase<Derived>& points) {
  require(points.rows() >= 1, "non_dominated_sort: points must have m >= 1 objectives (rows)");
  detail::require_objectives(points, "non_dominated_sort");
  const std::size_t n = std::size_t(points.cols());
  const std::vector<char> s = detail::scored_flags(points);
  std::vector<std::vector<Eigen::Index>> dominated_by(n);  // S_p: the points p dominates
  std::vector<int> count(n, 0), rank(n, -1);               // n_p: how many points dominate p
  for (Eigen::Index p = 0; p < points.cols(); ++p)
    for (Eigen::Index q = p + 1; q < points.cols(); ++q) {
      if (detail::dominates_column(points, p, s[std::size_t(p)], q, s[std::size_t(q)]))
        dominated_by[std::size_t(p)].push_back(q), ++count[std::size_t(q)];
      else if (detail::dominates_column(points, q, s[std::size_t(q)], p, s[std::size_t(p)]))
        dominated_by[std::size_t(q)].push_back(p), ++count[std::size_t(p)];
    }
  std::vector<Eigen::Index> current, next;
  for (std::size_t p = 0; p < n; ++p)
    if (count[p] == 0) rank[p] = 0, current.push_back(Eigen::Index(p));
  for (int r = 0; !current.empty(); ++r, current.swap(next)) {
    next.clear();
    for (Eigen::Index p : current)
      for (Eigen::Index q : dominated_by[std::size_t(p)])
        if (--count[std::size_t(q)] == 0) rank[std::size_t(q)] = r + 1, next.push_back(q);
  }
  return rank;
}

// NSGA-II's crowding distance of each point within the points of its own rank (`ranks`, one ≥ 0 per
// column of the m × N `points`, usually from non_dominated_sort): the sum over objectives of the gap
// between its two neighbours in that objective, divided by the objective's range over the front. The
// two ends in each objective (ties broken by index) get +inf, as does every point of a front of at
// most two; an objective whose range over the front is zero or infinite adds nothing to the interior
// points. Throws InvalidArgument on NaN, -inf, a negative rank or sizes that disagree.
template <class Derived>
VectorX<typename Derived::Scalar> crowding_distance(const Eigen::MatrixBase<Derived>& points, const std::vector<int>& ranks) {
  using Scalar = typename Derived::Scalar;
  require(points.rows() >= 1, "crowding_distance: points must have m >= 1 objectives (rows)");
  require(ranks.size() == std::size_t(points.cols()), "crowding_distance: one rank per point (column) is needed");
  require(std::all_of(ranks.begin(), ranks.end(), [](int r) { return r >= 0; }), "crowding_distance: ranks must be >= 0");
  detail::require_objectives(points, "crowding_distance");
  const Scalar inf = ScalarTraits<Scalar>::infinity();
  VectorX<Scalar> d = VectorX<Scalar>::Zero(points.cols());
  const int fronts = ranks.empty() ? 0 : *std::max_element(ranks.begin(), ranks.end()) + 1;
  std::vector<std::vector<Eigen::Index>> members(static_cast<std::size_t>(fronts));
  for (Eigen::Index j = 0; j < points.cols(); ++j) members[std::size_t(ranks[std::size_t(j)])].push_back(j);
  for (std::vector<Eigen::Index>& f : members) {
    if (f.size() <= 2) {
      for (Eigen::Index j : f) d(j) = inf;
      continue;
    }
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      std::sort(f.begin(), f.end(), [&](Eigen::Index a, Eigen::Index b) {
        return points(i, a) < points(i, b) || (!(points(i, b) < points(i, a)) && a < b);
      });
      d(f.front()) = inf, d(f.back()) = inf;
      const Scalar range = points(i, f.back()) - points(i, f.front());
      if (!(range > Scalar(0)) || !is_finite(range)) continue;
      for (std::size_t k = 1; k + 1 < f.size(); ++k)
        d(f[k]) += (points(i, f[k + 1]) - points(i, f[k - 1])) / range;
    }
  }
  return d;
}

}  // namespace lego::opt
