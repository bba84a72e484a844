#pragma once
// Every result and scratch buffer of the kinematics algorithms for one model, allocated once.
#include <vector>

#include "lego/kinematics/model.hpp"

namespace lego::kinematics {

template <class Scalar>
struct DataTpl {
  explicit DataTpl(const ModelTpl<Scalar>& model)
      : joint_motion(model.num_joints()),
        axis(3, model.num_joints()),
        anchor(3, model.num_joints()),
        frame_pose(model.num_frames()),
        ik(model.num_joints()) {}

  // Results of fk(): g_j, the world displacement (from the reference configuration) of the body
  // joint j moves, including j's own motion.
  std::vector<SE3Tpl<Scalar>> joint_motion;
  // World axis and anchor of every joint at q, placed by its ancestors' motion (MuJoCo's xaxis / xanchor).
  Matrix3X<Scalar> axis, anchor;
  // World pose of every frame at q.
  std::vector<SE3Tpl<Scalar>> frame_pose;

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
