#pragma once
// Every result and scratch buffer of the kinematics algorithms for one model, allocated once.
#include <vector>

#include "lego/kinematics/model.hpp"

namespace lego::kinematics {

namespace detail {
// A rigid motion with its rotation's columns and its translation padded to 4 lanes, so that composing
// with it is 3 (or 4) broadcast multiply-adds on whole columns: one SIMD instruction per column with
// AVX, two with SSE2, instead of Eigen's scalar 3 × 3 product (3 rows do not fill a packet).
template <class S>
struct PaddedMotion {
  using Column = Eigen::Matrix<S, 4, 1>;
  Column c0, c1, c2, p;

  // R x and R x + p for the 3-vector x = (x, y, z).
  Column rotate(S x, S y, S z) const { return c0 * x + c1 * y + c2 * z; }
  Column apply(S x, S y, S z) const { return rotate(x, y, z) + p; }
};
}  // namespace detail

template <class Scalar>
struct DataTpl {
  explicit DataTpl(const ModelTpl<Scalar>& model)
      : axis(3, model.num_joints()),
        anchor(3, model.num_joints()),
        frame_pose(model.num_frames()),
        padded_motion(std::size_t(model.num_joints())),
        theta(model.num_joints()), sin_theta(model.num_joints()), cos_theta(model.num_joints()),
        ik(model.num_joints()) {}

  // Result of fk(): g_j, the world displacement (from the reference configuration) of the body joint
  // j moves, including j's own motion (kept in fk's padded layout, read out on demand).
  SE3Tpl<Scalar> joint_motion(int j) const {
    const detail::PaddedMotion<Scalar>& g = padded_motion[std::size_t(j)];
    SE3Tpl<Scalar> out;
    out.R << g.c0.template head<3>(), g.c1.template head<3>(), g.c2.template head<3>();
    out.p = g.p.template head<3>();
    return out;
  }
  // World axis and anchor of every joint at q, placed by its ancestors' motion (MuJoCo's xaxis / xanchor).
  Matrix3X<Scalar> axis, anchor;
  // World pose of every frame at q.
  std::vector<SE3Tpl<Scalar>> frame_pose;
  // g_j of every joint in the layout fk() composes with.
  std::vector<detail::PaddedMotion<Scalar>> padded_motion;
  // Every joint's θ = q − reference and, for fk's vectorised sincos, its sine and cosine.
  Eigen::VectorXd theta, sin_theta, cos_theta;

  // Scratch of the damped-least-squares IK (ik.hpp).
  struct IkScratch {
    explicit IkScratch(int n)
        : H(n, n), A(n, n), g(n), rhs(n), dq(n), q(n), q_trial(n), J(3, n), clamped(n) {}
    MatrixX<Scalar> H, A;
    VectorX<Scalar> g, rhs, dq, q, q_trial;
    Matrix3X<Scalar> J;
    std::vector<signed char> clamped;  // per joint: 0 free, +1 pinned at upper, -1 at lower
  } ik;
};

using Data = DataTpl<double>;

}  // namespace lego::kinematics
