#pragma once
// Self-collision of a kinematic tree dressed in capsules, as MuJoCo sees the same bodies: a
// CollisionModel (immutable: the capsules each body carries and the pairs to check) beside a
// kinematics::Model, a CollisionData (every buffer, made once), and after fk() the exact signed
// distance of the checked pairs, the minimum clearance, the colliding pairs, and each pair distance's
// gradient in the joint coordinates (for collision-aware IK).
//
// Which pairs are checked is MuJoCo's rule for a file with one body per joint (the export of
// report/design_mjcf.hpp): not two capsules of one body; not a parent and its child, unless one of
// them is the fixed base (MuJoCo's parent filter skips bodies welded to the world); and not the body
// pairs excluded because they touch at the reference configuration (the <exclude> elements the export
// writes).
#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/geometry/capsule.hpp"
#include "lego/kinematics/data.hpp"
#include "lego/kinematics/model.hpp"

namespace lego::geometry {

// A capsule carried by a body of a kinematics::Model: the body joint `joint` moves (-1: the fixed
// base), the capsule given in world coordinates at the reference configuration (as the model's frames).
template <class Scalar>
struct BodyCapsuleTpl {
  std::string name;
  int joint = -1;
  CapsuleTpl<Scalar> capsule;
};
using BodyCapsule = BodyCapsuleTpl<double>;

template <class Scalar>
struct CollisionModelOptionsTpl {
  // Body pairs with two capsules at most this far apart at the reference configuration are excluded
  // (they touch by construction, e.g. links meeting at a joint); 0: touching or overlapping.
  Scalar exclude_within = 0;
};
using CollisionModelOptions = CollisionModelOptionsTpl<double>;

template <class Scalar>
class CollisionModelTpl {
 public:
  using Body = std::pair<int, int>;  // two joints (-1: the base), first < second

  CollisionModelTpl() = default;
  // Capsules on the bodies of `model`; the checked pairs follow from the tree and the reference
  // configuration. Throws InvalidArgument for a capsule on a joint `model` lacks, a negative or
  // non-finite radius or a non-finite endpoint.
  CollisionModelTpl(const kinematics::ModelTpl<Scalar>& model, std::vector<BodyCapsuleTpl<Scalar>> capsules,
                    const CollisionModelOptionsTpl<Scalar>& options = {})
      : capsules_(std::move(capsules)), num_joints_(model.num_joints()) {
    for (const auto& c : capsules_) {
      const std::string who = "capsule '" + c.name + "'";
      if (c.joint < -1 || c.joint >= model.num_joints()) throw InvalidArgument(who + ": joint index out of range");
      if (!c.capsule.a.allFinite() || !c.capsule.b.allFinite()) throw InvalidArgument(who + ": endpoints must be finite");
      if (!lego::is_finite(c.capsule.radius) || c.capsule.radius < Scalar(0)) throw InvalidArgument(who + ": radius must be finite and >= 0");
    }
    auto parent = [&](int j) { return j < 0 ? -2 : model.joint(j).parent; };
    const int n = int(capsules_.size());
    std::vector<std::array<int, 2>> candidates;  // pairs past the tree filter, before the exclusions are known
    for (int i = 0; i < n; ++i)
      for (int k = i + 1; k < n; ++k) {
        const int a = capsules_[std::size_t(i)].joint, b = capsules_[std::size_t(k)].joint;
        if (a == b || (a >= 0 && b >= 0 && (parent(a) == b || parent(b) == a))) continue;
        const Body body{std::min(a, b), std::max(a, b)};
        const Scalar d = capsule_distance(capsules_[std::size_t(i)].capsule, capsules_[std::size_t(k)].capsule).distance;
        if (d <= options.exclude_within)
          if (std::find(excluded_.begin(), excluded_.end(), body) == excluded_.end()) excluded_.push_back(body);
        candidates.push_back({i, k});
      }
    std::sort(excluded_.begin(), excluded_.end());
    for (const auto& pk : candidates) {
      const int a = capsules_[std::size_t(pk[0])].joint, b = capsules_[std::size_t(pk[1])].joint;
      if (!std::binary_search(excluded_.begin(), excluded_.end(), Body{std::min(a, b), std::max(a, b)})) pairs_.push_back(pk);
    }
  }

  const std::vector<BodyCapsuleTpl<Scalar>>& capsules() const { return capsules_; }
  int num_capsules() const { return int(capsules_.size()); }
  // The checked pairs, as capsule indices (first < second), in index order.
  const std::vector<std::array<int, 2>>& pairs() const { return pairs_; }
  int num_pairs() const { return int(pairs_.size()); }
  // The body pairs left out because they touch at the reference configuration, sorted.
  const std::vector<Body>& excluded() const { return excluded_; }
  // The joint count of the kinematic model it was made for.
  int num_joints() const { return num_joints_; }

 private:
  std::vector<BodyCapsuleTpl<Scalar>> capsules_;
  std::vector<std::array<int, 2>> pairs_;
  std::vector<Body> excluded_;
  int num_joints_ = 0;
};
using CollisionModel = CollisionModelTpl<double>;

template <class Scalar>
struct CollisionDataTpl {
  explicit CollisionDataTpl(const CollisionModelTpl<Scalar>& cmodel)
      : world(std::size_t(cmodel.num_capsules())), distance(std::size_t(cmodel.num_pairs())),
        center(std::size_t(cmodel.num_capsules())), bound(std::size_t(cmodel.num_capsules())),
        num_capsules_(cmodel.num_capsules()), num_pairs_(cmodel.num_pairs()) {
    near.reserve(std::size_t(num_pairs_));
    colliding.reserve(std::size_t(num_pairs_));
  }
  // --- Results of self_collision() ---
  std::vector<CapsuleTpl<Scalar>> world;  // every capsule at the configuration of the last fk()
  // Per pair: the exact distance where it was computed (pairs in `near`, and the closest pair), else
  // a lower bound from the bounding spheres.
  std::vector<CapsuleDistanceTpl<Scalar>> distance;
  std::vector<int> near;       // the pairs closer than `within` (exact distances), in pair order
  std::vector<int> colliding;  // the pairs with distance < 0, in pair order
  Scalar min_distance = ScalarTraits<Scalar>::infinity();  // over every checked pair (+∞: none)
  int closest = -1;                                         // the pair that attains it

  int num_capsules() const { return num_capsules_; }
  int num_pairs() const { return num_pairs_; }

  // Scratch: bounding sphere (centre, radius) of every world capsule.
  std::vector<Vector3<Scalar>> center;
  std::vector<Scalar> bound;

 private:
  int num_capsules_, num_pairs_;
};
using CollisionData = CollisionDataTpl<double>;

// What self_collision found.
template <class Scalar>
struct SelfCollisionTpl {
  Scalar min_distance = ScalarTraits<Scalar>::infinity();  // the smallest signed pair distance (+∞: no pairs)
  int colliding = 0;                                        // pairs with distance < 0
};
using SelfCollision = SelfCollisionTpl<double>;

namespace detail {
template <class S>
void check_collision(const kinematics::ModelTpl<S>& model, const CollisionModelTpl<S>& cmodel, const CollisionDataTpl<S>& cdata,
                     const char* who) {
  if (cmodel.num_joints() != model.num_joints())
    throw InvalidArgument(std::string(who) + ": the collision model was made for a model with " +
                          std::to_string(cmodel.num_joints()) + " joints, but the model has " + std::to_string(model.num_joints()));
  if (cdata.num_capsules() != cmodel.num_capsules() || cdata.num_pairs() != cmodel.num_pairs())
    throw InvalidArgument(std::string(who) + ": the collision data was made for another collision model");
}

// A world point at the reference configuration moved by the body of joint j (-1: the base).
template <class S>
Vector3<S> moved(const kinematics::DataTpl<S>& data, int j, const Vector3<S>& x) {
  if (j < 0) return x;
  return data.scratch.padded_motion[std::size_t(j)].apply(x.x(), x.y(), x.z()).template head<3>();
}

// self_collision without the checks.
template <class S>
SelfCollisionTpl<S> self_collision_unchecked(const CollisionModelTpl<S>& cmodel, const kinematics::DataTpl<S>& data,
                                             CollisionDataTpl<S>& cdata, S within) {
  using std::sqrt;
  const auto& caps = cmodel.capsules();
  for (std::size_t i = 0; i < caps.size(); ++i) {
    CapsuleTpl<S>& w = cdata.world[i];
    w.a = moved(data, caps[i].joint, caps[i].capsule.a);
    w.b = moved(data, caps[i].joint, caps[i].capsule.b);
    w.radius = caps[i].capsule.radius;
    cdata.center[i] = S(0.5) * (w.a + w.b);
    cdata.bound[i] = S(0.5) * (w.b - w.a).norm() + w.radius;
  }
  cdata.near.clear();
  cdata.colliding.clear();
  cdata.min_distance = ScalarTraits<S>::infinity();
  cdata.closest = -1;
  SelfCollisionTpl<S> out;
  // Exact only where the bounding spheres allow a distance below max(within, the smallest so far): a
  // pair skipped has a lower bound above the final minimum, so the minimum is exact in any order.
  const auto& pairs = cmodel.pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::size_t i = std::size_t(pairs[k][0]), j = std::size_t(pairs[k][1]);
    const S reach = std::max(within, cdata.min_distance) + cdata.bound[i] + cdata.bound[j];
    const S gap2 = (cdata.center[i] - cdata.center[j]).squaredNorm();
    CapsuleDistanceTpl<S>& d = cdata.distance[k];
    if (reach < S(0) || gap2 >= reach * reach) {
      d.distance = sqrt(gap2) - cdata.bound[i] - cdata.bound[j];  // a lower bound, not the distance
      continue;
    }
    d = capsule_distance(cdata.world[i], cdata.world[j]);
    if (d.distance < within) cdata.near.push_back(int(k));
    if (d.distance < S(0)) cdata.colliding.push_back(int(k));
    if (d.distance < cdata.min_distance) {
      cdata.min_distance = d.distance;
      cdata.closest = int(k);
    }
  }
  out.min_distance = cdata.min_distance;
  out.colliding = int(cdata.colliding.size());
  return out;
}

// ∂d/∂θ of pair k's distance (after self_collision computed it exactly) into the n-vector `row`:
// the velocity of the first capsule's closest point minus the second's, along the normal.
template <class S, class D>
void pair_distance_gradient_unchecked(const kinematics::ModelTpl<S>& model, const kinematics::DataTpl<S>& data,
                                      const CollisionModelTpl<S>& cmodel, const CollisionDataTpl<S>& cdata, int k,
                                      Eigen::MatrixBase<D>& row) {
  row.setZero();
  const CapsuleDistanceTpl<S>& d = cdata.distance[std::size_t(k)];
  const auto& pk = cmodel.pairs()[std::size_t(k)];
  const int body[2] = {cmodel.capsules()[std::size_t(pk[0])].joint, cmodel.capsules()[std::size_t(pk[1])].joint};
  const Vector3<S> point[2] = {d.closest.p, d.closest.q};
  for (int side = 0; side < 2; ++side) {
    if (body[side] < 0) continue;
    const S sign = side == 0 ? S(1) : S(-1);
    const auto [first, last] = model.path(body[side]);
    for (const int* it = first; it != last; ++it) {
      const int j = *it;
      const Vector3<S> v = model.joint(j).type == kinematics::JointType::revolute
                               ? Vector3<S>(data.axis.col(j).cross(point[side] - data.anchor.col(j)))
                               : Vector3<S>(data.axis.col(j));
      row[j] += sign * v.dot(d.normal);
    }
  }
}
}  // namespace detail

// The capsules of `cmodel` placed at the configuration fk() last evaluated in `data`, and the checked
// pairs' distances into `cdata`: the exact minimum over every pair, the pairs closer than `within`
// (exact distances, in cdata.near) and the colliding pairs. Allocates nothing. Throws InvalidArgument
// if data, cmodel and cdata were not made for model.
template <class S>
SelfCollisionTpl<S> self_collision(const kinematics::ModelTpl<S>& model, const kinematics::DataTpl<S>& data,
                                   const CollisionModelTpl<S>& cmodel, CollisionDataTpl<S>& cdata, S within = S(0)) {
  kinematics::detail::check_data(model, data, "self_collision");
  detail::check_collision(model, cmodel, cdata, "self_collision");
  return detail::self_collision_unchecked(cmodel, data, cdata, within);
}

// ∂d/∂q (1 × n) of checked pair k's signed distance at the state of the last self_collision(), which
// must have computed it exactly (k in cdata.near, or cdata.closest). Where the axes intersect the
// normal is undefined and the gradient is 0. Throws InvalidArgument for a bad k or mismatched data.
template <class S, class D>
void pair_distance_gradient(const kinematics::ModelTpl<S>& model, const kinematics::DataTpl<S>& data,
                            const CollisionModelTpl<S>& cmodel, const CollisionDataTpl<S>& cdata, int k,
                            const Eigen::MatrixBase<D>& row_out) {
  auto& row = const_cast<Eigen::MatrixBase<D>&>(row_out);
  kinematics::detail::check_data(model, data, "pair_distance_gradient");
  detail::check_collision(model, cmodel, cdata, "pair_distance_gradient");
  if (k < 0 || k >= cmodel.num_pairs()) kinematics::detail::throw_bad_index("pair_distance_gradient", "pair", k, 0, cmodel.num_pairs());
  if (row.size() != model.num_joints()) kinematics::detail::throw_bad_size("pair_distance_gradient", "row", 1, model.num_joints(), 1, long(row.size()));
  detail::pair_distance_gradient_unchecked(model, data, cmodel, cdata, k, row);
}

// Capsules along the links of `model` at its reference configuration: on each joint's body, one from
// its anchor to every child joint's anchor and one to every frame it carries; on the base, from the
// origin to the root joints' anchors and to its frames. Segments shorter than `min_length` are left
// out (coincident anchors: a ball joint's axes). Names: "<body>-><child joint or frame>".
template <class S>
std::vector<BodyCapsuleTpl<S>> link_capsules(const kinematics::ModelTpl<S>& model, S radius, S min_length) {
  require(lego::is_finite(radius) && radius >= S(0), "link_capsules: radius must be finite and >= 0");
  std::vector<BodyCapsuleTpl<S>> out;
  auto origin = [&](int j) { return j < 0 ? Vector3<S>(Vector3<S>::Zero()) : model.joint(j).anchor; };
  auto name = [&](int j) { return j < 0 ? std::string("base") : model.joint(j).name; };
  auto add = [&](int body, const Vector3<S>& to, const std::string& what) {
    if ((to - origin(body)).norm() >= min_length) out.push_back({name(body) + "->" + what, body, {origin(body), to, radius}});
  };
  for (int body = -1; body < model.num_joints(); ++body) {
    for (int c = 0; c < model.num_joints(); ++c)
      if (model.joint(c).parent == body) add(body, model.joint(c).anchor, model.joint(c).name);
    for (int f = 0; f < model.num_frames(); ++f)
      if (model.frame(f).joint == body) add(body, model.frame(f).pose.p, model.frame(f).name);
  }
  return out;
}

}  // namespace lego::geometry

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_SELF_COLLISION_INSTANCES(prefix) prefix template class geometry::CollisionModelTpl<double>;
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_SELF_COLLISION_INSTANCES(extern)
}  // namespace lego
#endif
