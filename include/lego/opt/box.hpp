#pragma once
// An axis-aligned search box [lower, upper] ⊂ R^d and the samplers every box optimiser shares.
#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/rng.hpp"
#include "lego/core/types.hpp"

namespace lego::opt {

template <class Scalar>
class BoxTpl {
 public:
  // The box [lower, upper]; throws InvalidArgument unless both are finite, of one size d ≥ 1, and
  // lower < upper in every coordinate.
  BoxTpl(VectorX<Scalar> lower, VectorX<Scalar> upper) : lower_(std::move(lower)), upper_(std::move(upper)) {
    require(lower_.size() >= 1 && lower_.size() == upper_.size(), "Box: bounds must have one size d >= 1");
    require(lower_.allFinite() && upper_.allFinite(), "Box: bounds must be finite");
    require((lower_.array() < upper_.array()).all(), "Box: lower < upper must hold in every coordinate");
  }

  // The cube [lo, hi]^dim (the paper's latent and raw boxes are [-15, 15]^d).
  static BoxTpl cube(Eigen::Index dim, Scalar lo, Scalar hi) {
    require(dim >= 1, "Box::cube: dimension must be >= 1");
    return BoxTpl(VectorX<Scalar>::Constant(dim, lo), VectorX<Scalar>::Constant(dim, hi));
  }

  Eigen::Index dim() const { return lower_.size(); }
  const VectorX<Scalar>& lower() const { return lower_; }
  const VectorX<Scalar>& upper() const { return upper_; }

  // True when lower ≤ x ≤ upper in every coordinate (x of size dim()).
  template <class Derived>
  bool contains(const Eigen::MatrixBase<Derived>& x) const {
    return x.size() == dim() && (x.array() >= lower_.array()).all() && (x.array() <= upper_.array()).all();
  }

 private:
  VectorX<Scalar> lower_, upper_;
};

using Box = BoxTpl<double>;

// Overwrites x (size box.dim()) with a uniform sample of the box, drawing exactly dim() uniforms from
// rng in coordinate order (so a sample's draws are the same in every optimiser).
template <class Scalar, class Derived>
void sample_uniform(const BoxTpl<Scalar>& box, Rng& rng, const Eigen::MatrixBase<Derived>& x_out) {
  auto& x = const_cast<Eigen::MatrixBase<Derived>&>(x_out);  // Eigen's idiom for writable expressions
  for (Eigen::Index i = 0; i < box.dim(); ++i) {
    const Scalar lo = box.lower()(i), hi = box.upper()(i);
    // Rounding of lo + (hi - lo)·u in Scalar may reach hi; keep the half-open [lo, hi).
    x(i) = std::min(Scalar(rng.uniform(double(lo), double(hi))), hi);
  }
}

// Overwrites x with a sample of N(centre, σ² I) truncated to the box, one coordinate at a time.
// The box is a product of intervals, so per-coordinate rejection samples exactly the truncated
// isotropic Gaussian while each coordinate accepts with probability ≥ ~0.45 when the centre is in the
// box and σ ≤ 0.6·width (always true for VOO); a coordinate still outside after `max_redraws`
// is clipped, which bounds the work for any σ. centre must lie in the box.
template <class Scalar, class DerivedC, class DerivedX>
void sample_truncated_gaussian(const BoxTpl<Scalar>& box, Rng& rng, const Eigen::MatrixBase<DerivedC>& centre,
                               Scalar sigma, const Eigen::MatrixBase<DerivedX>& x_out, int max_redraws = 64) {
  auto& x = const_cast<Eigen::MatrixBase<DerivedX>&>(x_out);
  for (Eigen::Index i = 0; i < box.dim(); ++i) {
    const Scalar lo = box.lower()(i), hi = box.upper()(i);
    Scalar v = centre(i) + sigma * Scalar(rng.normal());
    for (int k = 0; k < max_redraws && (v < lo || v > hi); ++k) v = centre(i) + sigma * Scalar(rng.normal());
    x(i) = std::clamp(v, lo, hi);
  }
}

// The search region of the data: the per-coordinate range of the columns of `points` (d × N, N ≥ 1),
// widened on each side by `margin` × its extent (a coordinate with no extent by `margin` × the largest
// extent), then clipped to `within` (e.g. the paper's box). Throws InvalidArgument for no points, a
// negative or non-finite margin, points of another dimension, or a region that misses `within`.
template <class Scalar, class Derived>
BoxTpl<Scalar> data_box(const Eigen::MatrixBase<Derived>& points, Scalar margin, const BoxTpl<Scalar>& within) {
  require(points.cols() >= 1 && points.rows() == within.dim(), "data_box: expected d x N points, N >= 1, d the box's dimension");
  require(margin >= 0 && std::isfinite(double(margin)), "data_box: the margin must be finite and >= 0");
  require(points.allFinite(), "data_box: the points must be finite");
  const VectorX<Scalar> lo = points.rowwise().minCoeff(), hi = points.rowwise().maxCoeff();
  VectorX<Scalar> extent = hi - lo;
  const Scalar widest = extent.maxCoeff() > Scalar(0) ? extent.maxCoeff() : Scalar(1);
  for (Eigen::Index i = 0; i < extent.size(); ++i)
    if (!(extent(i) > Scalar(0))) extent(i) = widest;
  const VectorX<Scalar> a = (lo - margin * extent).cwiseMax(within.lower()), b = (hi + margin * extent).cwiseMin(within.upper());
  require((a.array() < b.array()).all(), "data_box: the points' region does not overlap the box it is clipped to");
  return BoxTpl<Scalar>(a, b);
}

}  // namespace lego::opt
