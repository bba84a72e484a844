#pragma once
// An immutable kinematic tree of 1-DoF screw joints, in the space-frame product-of-exponentials form.
//
// Every joint is given by its world-frame axis and anchor at the reference configuration q = ref
// (so the reference configuration is the zero of every joint's displacement θ = q - ref). Frames
// (bodies, sites, points of interest) are attached to the last joint on their path from the base.
// Optionally every joint's body carries mass properties (InertiaTpl, for dynamics/): the body joint j
// moves, with everything rigidly fixed to it; a joint followed by another on the same file body
// (a ball joint's first hinges) moves a massless body.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/lie/se3.hpp"

namespace lego::kinematics {

enum class JointType : unsigned char { revolute, prismatic };

template <class Scalar>
struct JointTpl {
  std::string name;
  JointType type = JointType::revolute;
  int parent = -1;                               // parent joint, -1 = the fixed base
  Vector3<Scalar> axis = Vector3<Scalar>::UnitZ();  // unit, world frame, at the reference configuration
  Vector3<Scalar> anchor = Vector3<Scalar>::Zero();  // a point on the axis, world frame, reference configuration
  Scalar reference = 0;                          // q at which axis and anchor are given (MJCF `ref`)
  bool limited = false;                          // whether [lower, upper] binds
  Scalar lower = -ScalarTraits<Scalar>::infinity();
  Scalar upper = ScalarTraits<Scalar>::infinity();

  // Whether q lies within the limits (always true for an unlimited joint).
  bool within_limits(Scalar q) const { return !limited || (q >= lower && q <= upper); }
};

// Mass properties of a rigid body, in world coordinates at the reference configuration.
template <class Scalar>
struct InertiaTpl {
  Scalar mass = 0;
  Vector3<Scalar> com = Vector3<Scalar>::Zero();         // centre of mass
  Matrix3<Scalar> rotational = Matrix3<Scalar>::Zero();  // about the centre of mass, world axes

  // Two bodies rigidly joined: masses add, the centre of mass is the weighted mean, the rotational
  // inertias move to it by the parallel-axis theorem.
  InertiaTpl operator+(const InertiaTpl& o) const {
    InertiaTpl out;
    out.mass = mass + o.mass;
    if (!(out.mass > Scalar(0))) {  // massless, perhaps with inertia (MJCF mass="0" diaginertia): nothing moves it
      out.com = com;
      out.rotational = rotational + o.rotational;
      return out;
    }
    out.com = (mass * com + o.mass * o.com) / out.mass;
    auto shifted = [&](const InertiaTpl& b) {
      const Vector3<Scalar> d = b.com - out.com;
      return Matrix3<Scalar>(b.rotational + b.mass * (d.squaredNorm() * Matrix3<Scalar>::Identity() - d * d.transpose()));
    };
    out.rotational = shifted(*this) + shifted(o);
    return out;
  }
};

template <class Scalar>
struct FrameTpl {
  std::string name;
  int joint = -1;                             // the joint that carries it, -1 = the fixed base
  SE3Tpl<Scalar> pose = SE3Tpl<Scalar>::Identity();  // world pose at the reference configuration
};

namespace detail {
// What forward kinematics needs of a joint, packed contiguously and precomputed: the reference
// screw's exp is (R(θ), -sinθ u - (1 - cosθ) w) with u = ω × q and w = ω × (ω × q).
template <class Scalar>
struct ScrewConstants {
  Vector3<Scalar> axis, anchor, u, w;
  Scalar reference;
  int parent;
  JointType type;
};

// The same constants laid out for fk's AVX-512 composition of double models (fk.hpp), two padded
// 4-vectors a row: exp([S] θ)'s rotation columns and translation are c·I + s·[a]× + k·a aᵀ and
// −s·u − k·w with (c, s, k) = (cos θ, sin θ, 1 − cos θ) for a revolute joint; (1, θ, 0) with A2 = [0 | a]
// gives a prismatic joint's (I, θ a). Kept for every double model, whatever the instruction set, so
// that the Model's layout is the same in every translation unit.
struct alignas(64) WideScrew {
  double a1[8], b1[8];  // [a × e0 | a × e1], [a0 a | a1 a]: columns 0 and 1 of E are c·I1 + s·a1 + k·b1
  double a2[8], b2[8];  // [a × e2 | −u], [a2 a | −w]: column 2 of E and t are c·I2 + s·a2 + k·b2
  double px[8], py[8], pz[8];  // [a_x, ×4 | q_x, ×4] …: the world axis and anchor are G's columns times them

  // A template, so that a program that never builds a model does not compile it (nor the Eigen
  // expressions in it) when including the header.
  template <class V>
  WideScrew(JointType type, const V& a, const V& q, const V& u, const V& w) {
    const auto put = [](double* row, double x0, double x1, double x2, double y0, double y1, double y2) {
      row[0] = x0, row[1] = x1, row[2] = x2, row[4] = y0, row[5] = y1, row[6] = y2;
      row[3] = row[7] = 0;
    };
    const double ax = a[0], ay = a[1], az = a[2];
    if (type == JointType::revolute) {
      put(a1, 0, az, -ay, -az, 0, ax);
      put(b1, ax * ax, ax * ay, ax * az, ay * ax, ay * ay, ay * az);
      put(a2, ay, -ax, 0, -u[0], -u[1], -u[2]);
      put(b2, az * ax, az * ay, az * az, -w[0], -w[1], -w[2]);
    } else {
      put(a1, 0, 0, 0, 0, 0, 0);
      put(b1, 0, 0, 0, 0, 0, 0);
      put(a2, 0, 0, 0, ax, ay, az);
      put(b2, 0, 0, 0, 0, 0, 0);
    }
    put(px, ax, ax, ax, q[0], q[0], q[0]);
    put(py, ay, ay, ay, q[1], q[1], q[1]);
    put(pz, az, az, az, q[2], q[2], q[2]);
  }
};
}  // namespace detail

template <class Scalar>
class ModelTpl {
 public:
  using Joint = JointTpl<Scalar>;
  using Frame = FrameTpl<Scalar>;

  using Inertia = InertiaTpl<Scalar>;

  ModelTpl() = default;
  // Validates and freezes the tree: parents precede children, axes are unit (normalised here,
  // an axis of zero length is an error), every number is finite, lower ≤ upper on limited joints,
  // frames refer to existing joints; inertias are none (a massless model) or one per joint, with a
  // finite mass ≥ 0 and a finite symmetric rotational inertia. Throws InvalidArgument naming the
  // offending joint or frame.
  ModelTpl(std::vector<Joint> joints, std::vector<Frame> frames = {}, std::vector<Inertia> inertias = {})
      : joints_(std::move(joints)), frames_(std::move(frames)), inertias_(std::move(inertias)),
        num_joints_(int(joints_.size())), num_frames_(int(frames_.size())) {
    const int n = num_joints_;
    path_offset_.assign(1, 0);
    for (int j = 0; j < n; ++j) {
      Joint& J = joints_[j];
      const std::string who = "joint '" + J.name + "'";
      if (J.parent < -1 || J.parent >= j)
        throw InvalidArgument(who + ": parent index must be -1 or an earlier joint");
      if (!J.axis.allFinite() || !J.anchor.allFinite() || !lego::is_finite(J.reference))
        throw InvalidArgument(who + ": axis, anchor and reference must be finite");
      const Scalar norm = J.axis.norm();
      if (!(norm > ScalarTraits<Scalar>::dummy_precision()))
        throw InvalidArgument(who + ": axis has zero length");
      J.axis /= norm;
      if (J.limited && (lego::is_nan(J.lower) || lego::is_nan(J.upper) || J.lower > J.upper))
        throw InvalidArgument(who + ": limits must satisfy lower <= upper");
      // Path from the base: the parent's path, then j.
      if (J.parent >= 0)
        path_.insert(path_.end(), path_.begin() + path_offset_[J.parent], path_.begin() + path_offset_[J.parent + 1]);
      path_.push_back(j);
      path_offset_.push_back(int(path_.size()));
      const Vector3<Scalar> u = J.axis.cross(J.anchor);
      screws_.push_back({J.axis, J.anchor, u, J.axis.cross(u), J.reference, J.parent, J.type});
      if constexpr (std::is_same_v<Scalar, double>) wide_screws_.emplace_back(J.type, J.axis, J.anchor, u, screws_.back().w);
    }
    // Joints by depth in the tree (ties in index order): still parents first, and the joints of one
    // depth on different branches (the two arms) come one after the other, so forward kinematics can
    // overlap the chains instead of waiting on one joint after the other along a single arm.
    level_order_.resize(std::size_t(n));
    std::vector<int> depth(std::size_t(n), 0);
    for (int j = 0; j < n; ++j) {
      level_order_[std::size_t(j)] = j;
      if (joints_[j].parent >= 0) depth[std::size_t(j)] = depth[std::size_t(joints_[j].parent)] + 1;
    }
    std::stable_sort(level_order_.begin(), level_order_.end(),
                     [&](int a, int b) { return depth[std::size_t(a)] < depth[std::size_t(b)]; });
    for (const Frame& f : frames_) {
      if (f.joint < -1 || f.joint >= n) throw InvalidArgument("frame '" + f.name + "': joint index out of range");
      if (!f.pose.R.allFinite() || !f.pose.p.allFinite()) throw InvalidArgument("frame '" + f.name + "': pose must be finite");
    }
    if (!inertias_.empty() && int(inertias_.size()) != n)
      throw InvalidArgument("model: " + std::to_string(inertias_.size()) + " inertias for " + std::to_string(n) +
                            " joints (give none or one per joint)");
    for (std::size_t j = 0; j < inertias_.size(); ++j) {
      const Inertia& I = inertias_[j];
      const std::string who = "the inertia of joint '" + joints_[j].name + "'";
      if (!lego::is_finite(I.mass) || I.mass < Scalar(0)) throw InvalidArgument(who + ": mass must be finite and >= 0");
      if (!I.com.allFinite() || !I.rotational.allFinite()) throw InvalidArgument(who + ": centre of mass and inertia must be finite");
      using std::abs;
      const Scalar scale = I.rotational.cwiseAbs().maxCoeff();
      if (!((I.rotational - I.rotational.transpose()).cwiseAbs().maxCoeff() <= ScalarTraits<Scalar>::dummy_precision() * (Scalar(1) + scale)))
        throw InvalidArgument(who + ": the rotational inertia must be symmetric");
    }
  }

  int num_joints() const { return num_joints_; }
  int num_frames() const { return num_frames_; }
  const Joint& joint(int j) const { return joints_[j]; }
  const Frame& frame(int f) const { return frames_[f]; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Frame>& frames() const { return frames_; }
  // Whether the bodies carry mass properties (else every body is massless).
  bool has_inertias() const { return !inertias_.empty(); }
  // The mass properties of the body joint j moves (zero for a massless model).
  Inertia inertia(int j) const { return inertias_.empty() ? Inertia{} : inertias_[std::size_t(j)]; }
  const std::vector<Inertia>& inertias() const { return inertias_; }

  // The joints from the base to j inclusive, root first (those that move joint j's body).
  std::pair<const int*, const int*> path(int j) const {
    return {path_.data() + path_offset_[j], path_.data() + path_offset_[j + 1]};
  }
  // Whether joint a is j or one of its ancestors.
  bool supports(int a, int j) const {
    for (; j >= 0; j = joints_[j].parent)
      if (j == a) return true;
    return false;
  }

  // Every joint once, parents before children, ordered by depth in the tree (see the constructor).
  const std::vector<int>& level_order() const { return level_order_; }
  // Precomputed per-joint constants of forward kinematics, in joint order.
  const std::vector<detail::ScrewConstants<Scalar>>& screws() const { return screws_; }
  // The same for fk's AVX-512 composition (double models only; empty otherwise).
  const std::vector<detail::WideScrew>& wide_screws() const { return wide_screws_; }

  // Index of the joint / frame called `name`, or -1.
  int find_joint(const std::string& name) const { return find(joints_, name); }
  int find_frame(const std::string& name) const { return find(frames_, name); }

  // The reference configuration (every joint at `reference`).
  VectorX<Scalar> reference_configuration() const {
    VectorX<Scalar> q(num_joints());
    for (int j = 0; j < num_joints(); ++j) q[j] = joints_[j].reference;
    return q;
  }

  template <class NewScalar>
  ModelTpl<NewScalar> cast() const {
    std::vector<JointTpl<NewScalar>> joints;
    for (const Joint& J : joints_)
      joints.push_back({J.name, J.type, J.parent, J.axis.template cast<NewScalar>(), J.anchor.template cast<NewScalar>(),
                        NewScalar(J.reference), J.limited, NewScalar(J.lower), NewScalar(J.upper)});
    std::vector<FrameTpl<NewScalar>> frames;
    for (const Frame& f : frames_) frames.push_back({f.name, f.joint, f.pose.template cast<NewScalar>()});
    std::vector<InertiaTpl<NewScalar>> inertias;
    for (const Inertia& I : inertias_)
      inertias.push_back({NewScalar(I.mass), I.com.template cast<NewScalar>(), I.rotational.template cast<NewScalar>()});
    return ModelTpl<NewScalar>(std::move(joints), std::move(frames), std::move(inertias));
  }

 private:
  template <class T>
  static int find(const std::vector<T>& items, const std::string& name) {
    for (std::size_t i = 0; i < items.size(); ++i)
      if (items[i].name == name) return int(i);
    return -1;
  }
  std::vector<Joint> joints_;
  std::vector<Frame> frames_;
  std::vector<Inertia> inertias_;
  std::vector<int> path_, path_offset_{0}, level_order_;
  std::vector<detail::ScrewConstants<Scalar>> screws_;
  std::vector<detail::WideScrew> wide_screws_;
  // The sizes, kept (not recomputed from the vectors) as the cheap operands of every call's checks.
  int num_joints_ = 0, num_frames_ = 0;
};

using Joint = JointTpl<double>;
using Frame = FrameTpl<double>;
using Inertia = InertiaTpl<double>;
using Model = ModelTpl<double>;

}  // namespace lego::kinematics

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp): every
// program of the project makes models.
#define LEGO_MODEL_INSTANCES(prefix) prefix template class kinematics::ModelTpl<double>;
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_MODEL_INSTANCES(extern)
}  // namespace lego
#endif
