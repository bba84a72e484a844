#pragma once
// Forward kinematics over a screw tree (product of exponentials) and its Jacobians.
// None of these allocate: every output lives in Data or in the caller's matrix.
#include <cmath>

#include "lego/core/sincos.hpp"
#include "lego/kinematics/data.hpp"

namespace lego::kinematics {

namespace detail {
// Rotation about the unit axis u by the angle whose sine and cosine are s and c:
// c I + s [u] + (1 - c) u uᵀ.
template <class S>
Matrix3<S> rotation_about(const Vector3<S>& u, S s, S c) {
  const S k = S(1) - c;
  Matrix3<S> R;
  R << c + k * u.x() * u.x(), k * u.x() * u.y() - s * u.z(), k * u.x() * u.z() + s * u.y(),
       k * u.x() * u.y() + s * u.z(), c + k * u.y() * u.y(), k * u.y() * u.z() - s * u.x(),
       k * u.x() * u.z() - s * u.y(), k * u.y() * u.z() + s * u.x(), c + k * u.z() * u.z();
  return R;
}

template <class S, class D>
void check_configuration(const ModelTpl<S>& model, const Eigen::MatrixBase<D>& q) {
  if (q.size() != model.num_joints()) throw InvalidArgument("kinematics: configuration size differs from the model's joint count");
  if (!q.allFinite()) throw InvalidArgument("kinematics: configuration is not finite");
}
}  // namespace detail

// World motion of every joint's body, world axes and anchors, and frame poses at configuration q.
// Throws InvalidArgument if q has the wrong size or a non-finite entry.
template <class S, class D>
void fk(const ModelTpl<S>& model, DataTpl<S>& data, const Eigen::MatrixBase<D>& q) {
  detail::check_configuration(model, q);
  const auto& screws = model.screws();
  const int n = model.num_joints();
  for (int j = 0; j < n; ++j) {
    const detail::ScrewConstants<S>& J = screws[j];
    SE3Tpl<S>& g = data.joint_motion[j];
    const S theta = S(q[j]) - J.reference;
    // g_j = g_parent · exp([S_j] θ) with S_j the joint's reference screw. (Composing on the left with
    // the current world screw instead is equal in exact arithmetic, but feeds each rotation's rounding
    // back into the next axis and doubles the error per joint.)
    Matrix3<S> E = Matrix3<S>::Identity();
    Vector3<S> t;
    if (J.type == JointType::revolute) {
      S s, c;
      sincos(theta, s, c);
      E = detail::rotation_about(J.axis, s, c);
      t = -s * J.u - (S(1) - c) * J.w;
    } else {
      t = theta * J.axis;
    }
    if (J.parent < 0) {
      data.axis.col(j) = J.axis;
      data.anchor.col(j) = J.anchor;
      g.R = E;
      g.p = t;
    } else {
      const SE3Tpl<S>& G = data.joint_motion[J.parent];
      data.axis.col(j).noalias() = G.R * J.axis;
      data.anchor.col(j).noalias() = G.R * J.anchor;
      data.anchor.col(j) += G.p;
      g.p.noalias() = G.R * t;
      g.p += G.p;
      g.R.noalias() = G.R * E;
    }
  }
  for (int f = 0; f < model.num_frames(); ++f) {
    const FrameTpl<S>& F = model.frame(f);
    if (F.joint < 0) {
      data.frame_pose[f] = F.pose;
      continue;
    }
    const SE3Tpl<S>& G = data.joint_motion[F.joint];
    data.frame_pose[f].R.noalias() = G.R * F.pose.R;
    data.frame_pose[f].p.noalias() = G.R * F.pose.p;
    data.frame_pose[f].p += G.p;
  }
}

// ∂p/∂q (3 × n) of the world point p carried by joint `joint` (-1 = base), after fk().
// Columns of joints that do not move it are zero.
template <class S, class D>
void point_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, int joint, const Vector3<S>& p,
                    const Eigen::MatrixBase<D>& J_out) {
  auto& J = const_cast<Eigen::MatrixBase<D>&>(J_out);
  J.setZero();
  if (joint < 0) return;
  const auto [first, last] = model.path(joint);
  for (const int* it = first; it != last; ++it) {
    const int j = *it;
    if (model.joint(j).type == JointType::revolute)
      J.col(j) = data.axis.col(j).cross(p - data.anchor.col(j));
    else
      J.col(j) = data.axis.col(j);
  }
}

// ∂p/∂q (3 × n) of the origin of frame f, after fk().
template <class S, class D>
void frame_point_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, int f, const Eigen::MatrixBase<D>& J_out) {
  point_jacobian(model, data, model.frame(f).joint, data.frame_pose[f].p, J_out);
}

// Space Jacobian (6 × n): column j is joint j's current unit twist [ω; v] in the world frame,
// so the world twist of the body joint k carries is the sum of the columns on k's path times q̇.
template <class S, class D>
void space_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, const Eigen::MatrixBase<D>& J_out) {
  auto& J = const_cast<Eigen::MatrixBase<D>&>(J_out);
  for (int j = 0; j < model.num_joints(); ++j) {
    if (model.joint(j).type == JointType::revolute) {
      J.col(j).template head<3>() = data.axis.col(j);
      J.col(j).template tail<3>() = -data.axis.col(j).cross(data.anchor.col(j));
    } else {
      J.col(j).template head<3>().setZero();
      J.col(j).template tail<3>() = data.axis.col(j);
    }
  }
}

// Space Jacobian of frame f (6 × n): space_jacobian() with the columns of joints that do not move f zeroed.
template <class S, class D>
void frame_space_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, int f, const Eigen::MatrixBase<D>& J_out) {
  auto& J = const_cast<Eigen::MatrixBase<D>&>(J_out);
  space_jacobian(model, data, J);
  const int carrier = model.frame(f).joint;
  for (int j = 0; j < model.num_joints(); ++j)
    if (carrier < 0 || !model.supports(j, carrier)) J.col(j).setZero();
}

}  // namespace lego::kinematics
