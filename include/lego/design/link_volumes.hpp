#pragma once
// The link volumes of a design: a capsule along every link of its kinematic tree
// (geometry::link_capsules), one radius for all of them, a fixed fraction of the design's
// base-to-neck length (link_length_scale), so that a design and the same design at another scale collide alike. The
// collision model built from them is what the retargeter checks and what report/design_mjcf exports
// as the collision geometry of the robot file.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/geometry/self_collision.hpp"
#include "lego/kinematics/model.hpp"

namespace lego::design {

// The base-to-neck length of a model with l_shoulder and r_shoulder frames: the distance from the
// base to the midpoint of the shoulders at the reference configuration (docs/retargeting.md). Throws
// InvalidArgument when the frames are missing or the neck sits at the base.
template <class S>
S base_to_neck_length(const kinematics::ModelTpl<S>& model) {
  const int l = model.find_frame("l_shoulder"), r = model.find_frame("r_shoulder");
  require(l >= 0 && r >= 0, "base_to_neck_length: the model has no l_shoulder / r_shoulder frames");
  using std::isfinite;
  const S d = (S(0.5) * (model.frame(l).pose.p + model.frame(r).pose.p)).norm();
  require(d > S(1e-9) && isfinite(d), "base_to_neck_length: the neck point coincides with the base");
  return d;
}

// The length the link volumes are proportioned to: base-to-neck; for a model without that (no
// shoulder frames, or the neck at the base: the empty design), the largest distance of a joint anchor
// or frame from the base, else 1.
template <class S>
S link_length_scale(const kinematics::ModelTpl<S>& model) {
  const int l = model.find_frame("l_shoulder"), r = model.find_frame("r_shoulder");
  if (l >= 0 && r >= 0) {
    const S d = (S(0.5) * (model.frame(l).pose.p + model.frame(r).pose.p)).norm();
    if (d > S(1e-9)) return d;
  }
  S reach(0);
  for (const auto& j : model.joints()) reach = std::max(reach, S(j.anchor.norm()));
  for (const auto& f : model.frames()) reach = std::max(reach, S(f.pose.p.norm()));
  return reach > S(1e-9) ? reach : S(1);
}

template <class Scalar>
struct LinkVolumeOptionsTpl {
  // Link radius / base-to-neck length. A person's upper arm is about 0.09 of the pelvis-to-neck
  // length and the forearm 0.07: one radius for every link, between the two.
  Scalar radius_fraction = Scalar(0.08);
  // Links shorter than this fraction of base-to-neck get no capsule (coincident anchors: the axes of
  // one ball joint).
  Scalar min_length_fraction = Scalar(0.01);
  // The solids' density (kg/m³): MuJoCo's default, which design_mjcf's geoms take.
  Scalar density = Scalar(1000);
};

// Each body's sphere (it gives every moving body mass and draws the joint; it does not collide) has
// this many link radii.
inline constexpr double joint_ball_factor = 1.5;
using LinkVolumeOptions = LinkVolumeOptionsTpl<double>;

// The radius of every link volume of `model` (its units).
template <class S>
S link_radius(const kinematics::ModelTpl<S>& model, const LinkVolumeOptionsTpl<S>& options = {}) {
  return options.radius_fraction * link_length_scale(model);
}

// The capsules and checked pairs of a design, in the model's units (proportioned to link_length_scale).
template <class S>
geometry::CollisionModelTpl<S> design_collision_model(const kinematics::ModelTpl<S>& model, const LinkVolumeOptionsTpl<S>& options = {}) {
  require(options.radius_fraction >= S(0) && options.min_length_fraction >= S(0),
          "design_collision_model: radius and min_length fractions must be >= 0");
  const S length = link_length_scale(model);
  return geometry::CollisionModelTpl<S>(model, geometry::link_capsules(model, link_radius(model, options), S(options.min_length_fraction * length)));
}

// The design with every length multiplied by `scale` (metres per model unit, e.g.
// report::base_to_neck_scale) and its bodies' mass properties: each body's link-volume capsules and
// its sphere, solid at options.density: the masses and inertias MuJoCo computes for design_mjcf's
// file at that scale (tests/test_dynamics_design.cpp). Throws InvalidArgument for a non-positive scale.
template <class S>
kinematics::ModelTpl<S> design_dynamic_model(const kinematics::ModelTpl<S>& model, S scale, const LinkVolumeOptionsTpl<S>& options = {}) {
  using std::isfinite;
  require(scale > S(0) && isfinite(scale), "design_dynamic_model: scale must be positive and finite");
  std::vector<kinematics::JointTpl<S>> joints = model.joints();
  std::vector<kinematics::FrameTpl<S>> frames = model.frames();
  for (auto& j : joints) j.anchor *= scale;
  for (auto& f : frames) f.pose.p *= scale;
  const geometry::CollisionModelTpl<S> volumes = design_collision_model(model, options);
  const S ball = S(joint_ball_factor) * (scale * link_radius(model, options));  // as design_mjcf writes it
  std::vector<kinematics::InertiaTpl<S>> bodies(model.joints().size());
  for (std::size_t j = 0; j < joints.size(); ++j)
    bodies[j] = geometry::capsule_inertia<S>({joints[j].anchor, joints[j].anchor, ball}, options.density);
  for (const auto& c : volumes.capsules()) {
    if (c.joint < 0) continue;  // on the base: no joint carries it
    const geometry::CapsuleTpl<S> metres{scale * c.capsule.a, scale * c.capsule.b, scale * c.capsule.radius};
    bodies[std::size_t(c.joint)] = bodies[std::size_t(c.joint)] + geometry::capsule_inertia(metres, options.density);
  }
  return kinematics::ModelTpl<S>(std::move(joints), std::move(frames), std::move(bodies));
}

}  // namespace lego::design
