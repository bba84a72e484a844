#pragma once
// The convex hull of a small point set in 2-D or 3-D as its facets (half-spaces n·z ≤ c), by brute
// force over every pair (2-D) or triple (3-D) of points: a subset spans a facet when every point lies
// on one side of its line or plane. O(N^{m+1}): meant for tens of points (the latent codes of a
// dataset), where it is exact and has no degenerate cases to get wrong. Coplanar or collinear points
// give several facets on one supporting hyperplane, which changes no membership test.
#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/types.hpp"

namespace lego::geometry {

// A facet: the points z with normal · z ≤ offset are on its inner side; `points` are the indices of
// the m points that span it (m = 2 or 3), normal is unit length.
template <class Scalar>
struct HullFacetTpl {
  VectorX<Scalar> normal;
  Scalar offset = 0;
  std::array<int, 3> points{-1, -1, -1};
};
using HullFacet = HullFacetTpl<double>;

// The facets of the convex hull of the columns of Z (m × N with m = 2 or 3, finite). Points within
// 1e-9 of the points' extent from a hyperplane count as on it. A set that spans less than m
// dimensions (collinear in 2-D, coplanar in 3-D) gives its line or plane from both sides: in_hull()
// then accepts the points of that affine hull, not only those between the points. Throws
// InvalidArgument for another m or non-finite points.
template <class Derived>
std::vector<HullFacetTpl<typename Derived::Scalar>> convex_hull_facets(const Eigen::MatrixBase<Derived>& Z) {
  using S = typename Derived::Scalar;
  const int m = int(Z.rows()), N = int(Z.cols());
  require(m == 2 || m == 3, "convex_hull_facets: points must have 2 or 3 rows");
  require(Z.allFinite(), "convex_hull_facets: points must be finite");
  std::vector<HullFacetTpl<S>> facets;
  if (N == 0) return facets;
  const S extent = (Z.rowwise().maxCoeff() - Z.rowwise().minCoeff()).maxCoeff();
  const S tol = S(1e-9) * std::max(extent, std::numeric_limits<S>::min());
  auto consider = [&](std::array<int, 3> idx) {
    // The normal of the line through two points, or of the plane through three (a × b), written out
    // so that one body serves fixed- and dynamic-size point sets.
    VectorX<S> n(m);
    auto d = [&](int p, int r) { return Z(r, idx[p]) - Z(r, idx[0]); };
    if (m == 2) n << -d(1, 1), d(1, 0);
    else n << d(1, 1) * d(2, 2) - d(1, 2) * d(2, 1), d(1, 2) * d(2, 0) - d(1, 0) * d(2, 2), d(1, 0) * d(2, 1) - d(1, 1) * d(2, 0);
    if (!(n.norm() > S(1e-12) * extent * extent)) return;  // coincident or collinear spanning points
    n.normalize();
    const S c = n.dot(Z.col(idx[0]));
    bool below = true, above = true;
    for (int l = 0; l < N; ++l) {
      const S s = n.dot(Z.col(l)) - c;
      below = below && s <= tol;
      above = above && s >= -tol;
    }
    if (below) facets.push_back({n, c, idx});
    if (above) facets.push_back({VectorX<S>(-n), -c, idx});  // both when every point is on it
  };
  for (int i = 0; i < N; ++i)
    for (int j = i + 1; j < N; ++j) {
      if (m == 2) consider({i, j, -1});
      else
        for (int k = j + 1; k < N; ++k) consider({i, j, k});
    }
  return facets;
}

// Whether z lies in the hull given by `facets` (within `tolerance` of every facet); false for an
// empty facet list.
template <class S, class Derived>
bool in_hull(const std::vector<HullFacetTpl<S>>& facets, const Eigen::MatrixBase<Derived>& z, S tolerance) {
  for (const HullFacetTpl<S>& f : facets)
    if (f.normal.dot(z) > f.offset + tolerance) return false;
  return !facets.empty();
}

}  // namespace lego::geometry
