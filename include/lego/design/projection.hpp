#pragma once
// An optional feasibility projection of a 120-D screw design vector (half layout, screw_features.hpp)
// towards what a designer would build (docs/feasibility.md). The decoder accepts any vector, so a
// learned decoder's output can have axes a few degrees off the frame's directions and joints of one
// group whose anchors sit millimetres apart, where real robots align their axes with the body and
// stack a group's joints on one point (a spherical shoulder or wrist). Two moves, both idempotent:
//  - snap: an active axis (‖ω‖ ≥ ε, as decode_screw) within `axis_tolerance` of ±x, ±y or ±z of the
//    canonical frame becomes that direction exactly, with unit length;
//  - merge: within one group, neighbouring active joints (consecutive in the chain the decoder builds)
//    whose anchors lie closer than `anchor_tolerance` move to the mean of their anchors; repeated,
//    the closest pair first, until no two neighbours in a group are that close, so the result is a
//    fixed point. A mean keeps the sum of the group's anchors, hence its point of interest (the JOI).
// Inactive slots, and so N_tot, are untouched. Nothing here is part of the paper's protocol.
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/types.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/design/taxonomy.hpp"

namespace lego::design {

template <class Scalar>
struct ProjectionOptionsTpl {
  // 10°: tilts of 15° and more (the A-pose's 30° abduction, tilted shoulder pitches) stay; a few
  // degrees go, noise or not (on the curated robots also 26 axes the A-pose tilts by 0.1–8°).
  Scalar axis_tolerance = deg2rad(Scalar(10));
  // In the normalised unit (the shoulder-to-base distance): 0.05 is 1.8 cm at the dataset's median
  // scale (0.37 m; 0.6–6.9 cm over its 0.11–1.37 m), below most link offsets placed on purpose.
  Scalar anchor_tolerance = Scalar(0.05);
};
using ProjectionOptions = ProjectionOptionsTpl<double>;

template <class Scalar>
struct ProjectedDesignTpl {
  ScrewVectorTpl<Scalar> x;  // the projected vector
  int snapped = 0;           // axes that moved onto a principal direction
  int merged = 0;            // anchors that moved onto a shared mean
};
using ProjectedDesign = ProjectedDesignTpl<double>;

// The projection of the 120-D screw vector x (see the header comment). Throws InvalidArgument for a
// wrong size or a non-finite value, a negative or non-finite tolerance, or an axis tolerance of 45°
// or more (the nearest principal direction would no longer be unique).
template <class D, class S = typename D::Scalar>
ProjectedDesignTpl<S> project_design(const Eigen::MatrixBase<D>& x, const ProjectionOptionsTpl<S>& options = {}) {
  detail::require_design(x, screw_features, "project_design");
  using std::atan2;
  using std::abs;
  using std::sqrt;
  const S quarter_turn = ScalarTraits<S>::pi() / S(4);
  if (!(options.axis_tolerance >= S(0) && options.axis_tolerance < quarter_turn))
    throw InvalidArgument("project_design: expected 0 <= axis_tolerance < 45 degrees");
  if (!(options.anchor_tolerance >= S(0) && lego::is_finite(options.anchor_tolerance)))
    throw InvalidArgument("project_design: expected a finite anchor_tolerance >= 0");
  ProjectedDesignTpl<S> out;
  out.x = x;
  std::vector<bool> active(half_slots);
  for (int h = 0; h < half_slots; ++h) {
    const Vector3<S> w = out.x.template segment<3>(6 * h);
    Vector3<S> u;
    active[std::size_t(h)] = detail::activate(w, u);
    if (!active[std::size_t(h)]) continue;
    int k = 0;
    for (int c = 1; c < 3; ++c)
      if (abs(u[c]) > abs(u[k])) k = c;
    const S off = sqrt(u[(k + 1) % 3] * u[(k + 1) % 3] + u[(k + 2) % 3] * u[(k + 2) % 3]);
    if (!(atan2(off, abs(u[k])) <= options.axis_tolerance)) continue;
    Vector3<S> snapped = Vector3<S>::Zero();
    snapped[k] = u[k] > S(0) ? S(1) : S(-1);
    if (snapped != w) out.x.template segment<3>(6 * h) = snapped, ++out.snapped;
  }
  // Merge, group by group. A cluster is a run of neighbouring active slots sharing one anchor.
  struct Cluster { std::vector<int> slots; Vector3<S> point; };
  for (int g = 0; g < num_group_kinds; ++g) {
    std::vector<Cluster> clusters;
    for (int h = half_offset(Group(g)); h < half_offset(Group(g)) + slot_count(Group(g)); ++h)
      if (active[std::size_t(h)]) clusters.push_back({{h}, out.x.template segment<3>(6 * h + 3)});
    while (clusters.size() > 1) {
      std::size_t best = clusters.size();
      S closest = options.anchor_tolerance;
      for (std::size_t c = 0; c + 1 < clusters.size(); ++c) {
        const S d = (clusters[c].point - clusters[c + 1].point).norm();
        if (d < closest) closest = d, best = c;
      }
      if (best == clusters.size()) break;
      Cluster& a = clusters[best];
      a.slots.insert(a.slots.end(), clusters[best + 1].slots.begin(), clusters[best + 1].slots.end());
      clusters.erase(clusters.begin() + std::ptrdiff_t(best) + 1);
      // The mean of the original anchors; anchors that already coincide keep their value exactly,
      // which is what makes a second projection a no-op.
      bool equal = true;
      Vector3<S> sum = Vector3<S>::Zero();
      const Vector3<S> first = x.template segment<3>(6 * a.slots.front() + 3);
      for (int h : a.slots) {
        const Vector3<S> q = x.template segment<3>(6 * h + 3);
        equal = equal && q == first;
        sum += q / S(a.slots.size());  // /n first: no overflow
      }
      a.point = equal ? first : sum;
    }
    for (const Cluster& c : clusters)
      for (int h : c.slots)
        if (out.x.template segment<3>(6 * h + 3) != c.point) out.x.template segment<3>(6 * h + 3) = c.point, ++out.merged;
  }
  return out;
}

}  // namespace lego::design
