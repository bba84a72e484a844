#pragma once
// A decoded design as an MJCF that MuJoCo loads: one body per joint at its anchor (all bodies keep
// the world orientation, so the hinge axis in the body frame is the world axis at the A-pose), hinge
// ranges from the model's limits, and as collision geometry exactly the design's link volumes
// (design/link_volumes.hpp: a capsule from each body to its children and to the JOI sites it
// carries), with an <exclude> for every body pair they make touch at the A-pose, so MuJoCo checks the
// pairs lego checks. A sphere per body gives every moving body mass and draws the joint; it does not
// collide. Every moving body's <inertial> is design/link_volumes.hpp's design_dynamic_model: the mass
// properties of its geoms at MuJoCo's default density, exactly. Lengths are scaled so the base-to-neck distance (neck = midpoint of the shoulder JOI,
// docs/retargeting.md) is `base_to_neck` metres: the paper's hardware section uses 124 mm.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"
#include "lego/design/link_volumes.hpp"
#include "lego/kinematics/model.hpp"

namespace lego::report {

// The scale that maps the model's units to metres with the base-to-neck distance `base_to_neck`
// (neck = midpoint of the frames named l_shoulder and r_shoulder). Throws InvalidArgument when the
// model lacks them or its neck sits at the base.
template <class S>
S base_to_neck_scale(const kinematics::ModelTpl<S>& model, S base_to_neck) {
  return base_to_neck / design::base_to_neck_length(model);
}

// The radius of the JOI site markers of a design's robot files (metres; design_urdf uses the same).
inline constexpr double design_site_radius = 0.01;

namespace detail {
template <class S>
std::string mjcf_vec(const Vector3<S>& v) {
  return format_number(double(v.x())) + " " + format_number(double(v.y())) + " " + format_number(double(v.z()));
}
// The <inertial> of a body at `origin` (its frame keeps the world orientation) with mass properties I:
// principal axes and moments, so MuJoCo takes them as they are (it would diagonalise a full inertia
// to an absolute 1e-12, coarse for a small robot's 1e-5 kg·m²).
template <class S>
std::string mjcf_inertial(const kinematics::InertiaTpl<S>& I, const Vector3<S>& origin) {
  const Eigen::SelfAdjointEigenSolver<Matrix3<double>> eig(I.rotational.template cast<double>());
  Matrix3<double> R = eig.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  const Eigen::Quaterniond q(R);
  const Eigen::Vector3d d = eig.eigenvalues();
  return "<inertial pos=\"" + mjcf_vec(Vector3<S>(I.com - origin)) + "\" quat=\"" + format_number(q.w()) + " " + format_number(q.x()) +
         " " + format_number(q.y()) + " " + format_number(q.z()) + "\" mass=\"" + format_number(double(I.mass)) +
         "\" diaginertia=\"" + format_number(d.x()) + " " + format_number(d.y()) + " " + format_number(d.z()) + "\"/>";
}
}  // namespace detail

// The joints in the order design_mjcf writes them (depth first from the base, children in index
// order): MuJoCo's qpos order of the file.
template <class S>
std::vector<int> design_mjcf_joint_order(const kinematics::ModelTpl<S>& model) {
  std::vector<int> order, stack;
  for (int j = model.num_joints() - 1; j >= 0; --j)
    if (model.joint(j).parent < 0) stack.push_back(j);
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    for (int c = model.num_joints() - 1; c > j; --c)
      if (model.joint(c).parent == j) stack.push_back(c);
  }
  return order;
}

// The MJCF text of `model` (joints in tree order: every parent before its children) named `name`,
// positions multiplied by `scale`, its collision geometry the link volumes of `volumes`. Throws
// InvalidArgument for a non-positive scale.
template <class S>
std::string design_mjcf(const kinematics::ModelTpl<S>& model, const std::string& name, S scale,
                        const design::LinkVolumeOptionsTpl<S>& volumes = {}) {
  require(scale > 0 && std::isfinite(scale), "design_mjcf: scale must be positive");
  const int n = model.num_joints();
  std::vector<std::vector<int>> children(std::size_t(n + 1));  // index 0 = base, j + 1 = joint j
  std::vector<std::vector<int>> sites(std::size_t(n + 1)), capsules(std::size_t(n + 1));
  for (int j = 0; j < n; ++j) {
    const int p = model.joints()[std::size_t(j)].parent;
    require(p < j, "design_mjcf: joints must be in tree order");
    children[std::size_t(p + 1)].push_back(j);
  }
  for (int f = 0; f < model.num_frames(); ++f) sites[std::size_t(model.frames()[std::size_t(f)].joint + 1)].push_back(f);
  const geometry::CollisionModelTpl<S> collision = design::design_collision_model(model, volumes);
  const kinematics::ModelTpl<S> dynamic = design::design_dynamic_model(model, scale, volumes);
  for (int c = 0; c < collision.num_capsules(); ++c) capsules[std::size_t(collision.capsules()[std::size_t(c)].joint + 1)].push_back(c);
  const double radius = double(scale * design::link_radius(model, volumes)), ball = design::joint_ball_factor * radius;
  using V = Vector3<S>;
  auto origin = [&](int node) -> V { return node == 0 ? V(V::Zero()) : V(scale * model.joints()[std::size_t(node - 1)].anchor); };
  std::string out;
  out += "<mujoco model=\"" + name + "\">\n";
  out += "  <!-- written by lego::report::design_mjcf; base-to-neck scaled, A-pose at q = 0 -->\n";
  out += "  <compiler angle=\"radian\" autolimits=\"true\"/>\n";
  out += "  <option gravity=\"0 0 0\"/>\n";
  out += "  <default>\n    <joint type=\"hinge\" damping=\"0.1\"/>\n    <geom type=\"capsule\" size=\"" +
         format_number(radius) + "\" density=\"1000\" rgba=\"0.55 0.6 0.7 1\"/>\n    <site size=\"" +
         format_number(design_site_radius) + "\" rgba=\"1 0.3 0.2 1\"/>\n  </default>\n";
  out += "  <worldbody>\n";
  // Depth-first, explicit stack of (node, depth, closing).
  struct Item {
    int node, depth;
    bool close;
  };
  std::vector<Item> stack{{0, 2, false}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const std::string pad(std::size_t(2 * it.depth), ' ');
    if (it.close) {
      out += pad + "</body>\n";
      continue;
    }
    const V o = origin(it.node);
    const int parent = it.node == 0 ? -1 : model.joints()[std::size_t(it.node - 1)].parent + 1;
    const V rel = it.node == 0 ? o : V(o - origin(parent));
    const std::string body = it.node == 0 ? "base" : model.joints()[std::size_t(it.node - 1)].name;
    out += pad + "<body name=\"" + body + "\" pos=\"" + detail::mjcf_vec(rel) + "\">\n";
    if (it.node > 0) {
      const auto& J = model.joints()[std::size_t(it.node - 1)];
      out += pad + "  <joint name=\"" + J.name + "\" axis=\"" + detail::mjcf_vec(J.axis) + "\"";
      if (J.limited) out += " range=\"" + format_number(double(J.lower)) + " " + format_number(double(J.upper)) + "\"";
      out += "/>\n";
      out += pad + "  " + detail::mjcf_inertial(dynamic.inertia(it.node - 1), o) + "\n";
    }
    out += pad + "  <geom type=\"sphere\" size=\"" + format_number(ball) + "\" contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n";
    for (int c : capsules[std::size_t(it.node)]) {
      const auto& k = collision.capsules()[std::size_t(c)];
      out += pad + "  <geom name=\"" + k.name + "\" fromto=\"" + detail::mjcf_vec(V(scale * k.capsule.a - o)) + " " +
             detail::mjcf_vec(V(scale * k.capsule.b - o)) + "\"/>\n";
    }
    for (int f : sites[std::size_t(it.node)]) {
      const V to = scale * model.frames()[std::size_t(f)].pose.p - o;
      out += pad + "  <site name=\"" + model.frames()[std::size_t(f)].name + "\" pos=\"" + detail::mjcf_vec(to) + "\"/>\n";
    }
    stack.push_back({it.node, it.depth, true});
    const auto& ch = children[std::size_t(it.node)];
    for (auto c = ch.rbegin(); c != ch.rend(); ++c) stack.push_back({*c + 1, it.depth + 1, false});
  }
  out += "  </worldbody>\n";
  if (!collision.excluded().empty()) {
    // The link volumes that touch at the A-pose by construction (links meeting at a joint).
    out += "  <contact>\n";
    auto body = [&](int j) { return j < 0 ? std::string("base") : model.joint(j).name; };
    for (const auto& [a, b] : collision.excluded())
      out += "    <exclude body1=\"" + body(a) + "\" body2=\"" + body(b) + "\"/>\n";
    out += "  </contact>\n";
  }
  out += "</mujoco>\n";
  return out;
}

}  // namespace lego::report

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_DESIGN_MJCF_INSTANCES(prefix) prefix template std::string report::design_mjcf(const kinematics::ModelTpl<double>&, const std::string&, double, const design::LinkVolumeOptionsTpl<double>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_DESIGN_MJCF_INSTANCES(extern)
}  // namespace lego
#endif
