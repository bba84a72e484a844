#pragma once
// Every result and scratch buffer of the kinematics algorithms for one model, allocated once; and the
// checks that a Data, an output matrix or an index fits the model (Pinocchio's model.check(data)).
#include <cstddef>
#include <string>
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
  Column rotate(const S& x, const S& y, const S& z) const { return c0 * x + c1 * y + c2 * z; }
  Column apply(const S& x, const S& y, const S& z) const { return rotate(x, y, z) + p; }
};

// Scratch of the damped-least-squares IK (ik.hpp).
template <class S>
struct IkScratch {
  explicit IkScratch(int n)
      : H(n, n), A(n, n), g(n), rhs(n), dq(n), q(n), q_trial(n), inverse_diagonal(n), J(3, n), clamped(std::size_t(n)),
        free(std::size_t(n)) {}
  MatrixX<S> H, A;
  VectorX<S> g, rhs, dq, q, q_trial, inverse_diagonal;
  Matrix3X<S> J;
  std::vector<signed char> clamped;  // per joint: 0 free, +1 pinned at upper, -1 at lower
  std::vector<int> free;             // the free joints of an active-set pass
};

// Scratch of inverse dynamics (dynamics/rnea.hpp): per joint, its screw (s_ω, s_v), its body's
// spatial velocity (ω, v) and acceleration (α, a) at the world origin and the spatial force (n, f) it
// passes to its parent; padded 4-vectors (w = 0) like fk's motions, one joint's together.
template <class S>
struct DynamicsScratch {
  using Column = typename PaddedMotion<S>::Column;
  struct Body {
    Column screw_omega, screw_v, omega, velocity, alpha, acceleration, moment, force;
  };
  explicit DynamicsScratch(int n) : bodies(std::size_t(n)) {}
  std::vector<Body> bodies;
};

// The buffers the algorithms work in. Internal: their layout and meaning may change at any time;
// read results through DataTpl's public members and joint_motion() only.
template <class S>
struct DataScratch {
  explicit DataScratch(int n)
      : padded_motion(std::size_t(n)), theta(n), sin_theta(n), cos_theta(n), ik(n), dynamics(n) {}
  // g_j of every joint (see DataTpl::joint_motion) in the layout fk() composes with.
  std::vector<PaddedMotion<S>> padded_motion;
  // Every joint's θ = q − reference and its sine and cosine, formed in one pass before composing.
  VectorX<S> theta, sin_theta, cos_theta;
  IkScratch<S> ik;
  DynamicsScratch<S> dynamics;
};

// The error paths of the checks, out of line so that the checks cost a compare in the hot code.
[[noreturn]] [[gnu::cold, gnu::noinline]] inline void throw_data_mismatch(const char* who, int model_joints, int model_frames,
                                                                          int data_joints, int data_frames) {
  throw InvalidArgument(std::string(who) + ": data was made for a model with " + std::to_string(data_joints) + " joints and " +
                        std::to_string(data_frames) + " frames, but the model has " + std::to_string(model_joints) +
                        " joints and " + std::to_string(model_frames) + " frames (make the Data from this model)");
}
[[noreturn]] [[gnu::cold, gnu::noinline]] inline void throw_bad_size(const char* who, const char* what, long expected_rows,
                                                                     long expected_cols, long rows, long cols) {
  throw InvalidArgument(std::string(who) + ": " + what + " must be " + std::to_string(expected_rows) + " x " +
                        std::to_string(expected_cols) + " (one column per joint), but is " + std::to_string(rows) + " x " +
                        std::to_string(cols));
}
[[noreturn]] [[gnu::cold, gnu::noinline]] inline void throw_bad_index(const char* who, const char* what, long index, long lowest,
                                                                      long end) {
  throw InvalidArgument(std::string(who) + ": " + what + " " + std::to_string(index) + " is out of range [" +
                        std::to_string(lowest) + ", " + std::to_string(end) + ")");
}
}  // namespace detail

template <class Scalar>
struct DataTpl {
  // Buffers sized for model; every algorithm checks that it is given the model of this shape.
  explicit DataTpl(const ModelTpl<Scalar>& model)
      : axis(3, model.num_joints()),
        anchor(3, model.num_joints()),
        frame_pose(std::size_t(model.num_frames())),
        scratch(model.num_joints()),
        num_joints_(model.num_joints()),
        num_frames_(model.num_frames()) {}

  // --- Results of fk() ---
  // World axis and anchor of every joint at q, placed by its ancestors' motion (MuJoCo's xaxis / xanchor).
  Matrix3X<Scalar> axis, anchor;
  // World pose of every frame at q.
  std::vector<SE3Tpl<Scalar>> frame_pose;
  // g_j, the world displacement (from the reference configuration) of the body joint j moves,
  // including j's own motion (kept in fk's padded layout, read out on demand). Throws InvalidArgument
  // unless 0 <= j < num_joints().
  SE3Tpl<Scalar> joint_motion(int j) const {
    if (j < 0 || j >= num_joints_) detail::throw_bad_index("joint_motion", "joint index", j, 0, num_joints_);
    const detail::PaddedMotion<Scalar>& g = scratch.padded_motion[std::size_t(j)];
    SE3Tpl<Scalar> out;
    out.R << g.c0.template head<3>(), g.c1.template head<3>(), g.c2.template head<3>();
    out.p = g.p.template head<3>();
    return out;
  }

  // The joint and frame counts of the model this Data was made for.
  int num_joints() const { return num_joints_; }
  int num_frames() const { return num_frames_; }

  // Internal working buffers of the algorithms (not results; see detail::DataScratch).
  detail::DataScratch<Scalar> scratch;

 private:
  int num_joints_, num_frames_;
};

// Whether data was made for a model of model's shape (the same joint and frame counts).
template <class S>
bool data_fits(const ModelTpl<S>& model, const DataTpl<S>& data) {
  return data.num_joints() == model.num_joints() && data.num_frames() == model.num_frames();
}

namespace detail {
// Throws InvalidArgument, naming `who`, unless data was made for a model of model's shape.
template <class S>
void check_data(const ModelTpl<S>& model, const DataTpl<S>& data, const char* who) {
  if (!data_fits(model, data))
    throw_data_mismatch(who, model.num_joints(), model.num_frames(), data.num_joints(), data.num_frames());
}

// Throws InvalidArgument unless the matrix M is rows × (the model's joint count).
template <class S, class D>
void check_jacobian_size(const ModelTpl<S>& model, const Eigen::MatrixBase<D>& M, long rows, const char* who) {
  if (M.rows() != rows || M.cols() != model.num_joints())
    throw_bad_size(who, "J_out", rows, model.num_joints(), long(M.rows()), long(M.cols()));
}

// Throws InvalidArgument unless f is a frame index of model.
template <class S>
void check_frame_index(const ModelTpl<S>& model, int f, const char* who) {
  if (f < 0 || f >= model.num_frames()) throw_bad_index(who, "frame index", f, 0, model.num_frames());
}
}  // namespace detail

using Data = DataTpl<double>;

}  // namespace lego::kinematics

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_DATA_INSTANCES(prefix) prefix template struct kinematics::DataTpl<double>;
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_DATA_INSTANCES(extern)
}  // namespace lego
#endif
