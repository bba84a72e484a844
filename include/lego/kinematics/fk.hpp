#pragma once
// Forward kinematics over a screw tree (product of exponentials) and its Jacobians.
// None of these allocate (for float and double): every output lives in Data or in the caller's matrix.
// Every function checks that data was made for model and that indices and output sizes fit, and
// throws lego::InvalidArgument otherwise.
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define LEGO_FK_AVX512 1
#endif

#include "lego/core/sincos.hpp"
#include "lego/kinematics/data.hpp"

namespace lego::kinematics {

namespace detail {
// Rotation about the unit axis u by the angle whose sine and cosine are s and c:
// c I + s [u] + (1 - c) u uᵀ. Always inlined: returned through memory, as GCC leaves it in a large
// translation unit (a whole pipeline's), it cost fk a quarter of its time.
template <class S>
[[gnu::always_inline]] inline Matrix3<S> rotation_about(const Vector3<S>& u, const S& s, const S& c) {
  const S k = S(1) - c;
  Matrix3<S> R;
  R << c + k * u.x() * u.x(), k * u.x() * u.y() - s * u.z(), k * u.x() * u.z() + s * u.y(),
       k * u.x() * u.y() + s * u.z(), c + k * u.y() * u.y(), k * u.y() * u.z() - s * u.x(),
       k * u.x() * u.z() - s * u.y(), k * u.y() * u.z() + s * u.x(), c + k * u.z() * u.z();
  return R;
}

[[noreturn]] [[gnu::cold, gnu::noinline]] inline void throw_configuration_size(const char* who, long given, int expected) {
  throw InvalidArgument(std::string(who) + ": configuration has " + std::to_string(given) + " entries, but the model has " +
                        std::to_string(expected) + " joints");
}
[[noreturn]] [[gnu::cold, gnu::noinline]] inline void throw_configuration_not_finite(const char* who) {
  throw InvalidArgument(std::string(who) + ": configuration is not finite (an entry is NaN or infinite)");
}

// Throws InvalidArgument, naming `who`, unless q has one finite entry per joint.
template <class S, class D>
void check_configuration(const ModelTpl<S>& model, const Eigen::MatrixBase<D>& q, const char* who) {
  if (q.size() != model.num_joints()) throw_configuration_size(who, long(q.size()), model.num_joints());
  if (!q.allFinite()) throw_configuration_not_finite(who);
}

// point_jacobian without the checks, for callers that made them.
template <class S, class D>
void point_jacobian_unchecked(const ModelTpl<S>& model, const DataTpl<S>& data, int joint, const Vector3<S>& p,
                              Eigen::MatrixBase<D>& J) {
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

// space_jacobian without the checks.
template <class S, class D>
void space_jacobian_unchecked(const ModelTpl<S>& model, const DataTpl<S>& data, Eigen::MatrixBase<D>& J) {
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
}  // namespace detail

namespace detail {
#ifdef LEGO_FK_AVX512
// g = G · exp([S] θ) for a double model with AVX-512, two of g's padded columns an instruction:
// E's columns and t are formed as vectors from the joint's WideScrew (no scalar 3 × 3), then
// [g.c0 | g.c1] and [g.c2 | g.p] are G's columns (each in both halves) times in-lane broadcasts of
// them, and [axis | anchor] likewise. G is 16 doubles (c0, c1, c2, p); the world axis and anchor
// go to axis_out and anchor_out (3 doubles each).
inline void compose_wide(const WideScrew& W, const double* G, double c, double s, double k, double* g, double* axis_out,
                         double* anchor_out) {
  alignas(64) static constexpr double identity_01[8] = {1, 0, 0, 0, 0, 1, 0, 0}, identity_2[8] = {0, 0, 1, 0, 0, 0, 0, 0};
  const __m512d G0 = _mm512_broadcast_f64x4(_mm256_loadu_pd(G)), G1 = _mm512_broadcast_f64x4(_mm256_loadu_pd(G + 4)),
                G2 = _mm512_broadcast_f64x4(_mm256_loadu_pd(G + 8)),
                P = _mm512_maskz_broadcast_f64x4(0xF0, _mm256_loadu_pd(G + 12));  // [0 | G.p]
  const __m512d C = _mm512_set1_pd(c), Sn = _mm512_set1_pd(s), K = _mm512_set1_pd(k);
  const __m512d Z1 = _mm512_fmadd_pd(K, _mm512_load_pd(W.b1), _mm512_fmadd_pd(Sn, _mm512_load_pd(W.a1), _mm512_mul_pd(C, _mm512_load_pd(identity_01))));
  const __m512d Z2 = _mm512_fmadd_pd(K, _mm512_load_pd(W.b2), _mm512_fmadd_pd(Sn, _mm512_load_pd(W.a2), _mm512_mul_pd(C, _mm512_load_pd(identity_2))));
  const auto times_G = [&](__m512d Z) {  // G's rotation times the two 3-vectors of Z
    __m512d r = _mm512_mul_pd(G0, _mm512_permutex_pd(Z, 0x00));
    r = _mm512_fmadd_pd(G1, _mm512_permutex_pd(Z, 0x55), r);
    return _mm512_fmadd_pd(G2, _mm512_permutex_pd(Z, 0xAA), r);
  };
  _mm512_storeu_pd(g, times_G(Z1));
  _mm512_storeu_pd(g + 8, _mm512_add_pd(times_G(Z2), P));
  __m512d x = _mm512_mul_pd(G0, _mm512_load_pd(W.px));
  x = _mm512_fmadd_pd(G1, _mm512_load_pd(W.py), x);
  x = _mm512_add_pd(_mm512_fmadd_pd(G2, _mm512_load_pd(W.pz), x), P);
  _mm256_mask_storeu_pd(axis_out, 0x7, _mm512_castpd512_pd256(x));
  _mm256_mask_storeu_pd(anchor_out, 0x7, _mm512_extractf64x4_pd(x, 1));
}
#endif

// fk without the frames: every joint's world motion, axis and anchor (what inverse dynamics needs).
template <class S, class D>
void fk_joints(const ModelTpl<S>& model, DataTpl<S>& data, const Eigen::MatrixBase<D>& q) {
  const auto& screws = model.screws();
  const int n = model.num_joints();
  detail::check_data(model, data, "fk");
  if (q.size() != n) detail::throw_configuration_size("fk", long(q.size()), n);
  auto& scratch = data.scratch;
  // check_configuration's finiteness test, fused into the pass that forms θ (a vectorised compare
  // for double; value_of looks through an autodiff scalar to its value).
  int non_finite = 0;
  for (int j = 0; j < n; ++j) {
    non_finite += !(std::abs(value_of(q[j])) <= std::numeric_limits<real_t<typename D::Scalar>>::max());
    operand_t<S, S> reference = screws[j].reference;
    scratch.theta[j] = S(q[j]) - reference;
  }
  if (non_finite) detail::throw_configuration_not_finite("fk");
  // The vectorised kernel for double, the scalar's own sin and cos otherwise (core/sincos.hpp).
  lego::detail::sincos_n(scratch.theta.data(), scratch.sin_theta.data(), scratch.cos_theta.data(), n);
  using Motion = detail::PaddedMotion<S>;
  using Column = typename Motion::Column;
  auto& motion = scratch.padded_motion;
#ifdef LEGO_FK_AVX512
  if constexpr (std::is_same_v<S, double>) {
    static_assert(sizeof(Motion) == 16 * sizeof(double), "compose_wide reads a motion as 16 doubles");
    alignas(64) static constexpr double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0};
    for (const int j : model.level_order()) {
      const ScrewConstants<S>& J = screws[std::size_t(j)];
      const bool revolute = J.type == JointType::revolute;
      const double c = revolute ? scratch.cos_theta[j] : 1.0, s = revolute ? scratch.sin_theta[j] : scratch.theta[j];
      compose_wide(model.wide_screws()[std::size_t(j)], J.parent < 0 ? identity : motion[std::size_t(J.parent)].c0.data(), c, s,
                   revolute ? 1.0 - c : 0.0, motion[std::size_t(j)].c0.data(), &data.axis(0, j), &data.anchor(0, j));
    }
    return;
  }
#endif
  for (const int j : model.level_order()) {
    operand_t<S, detail::ScrewConstants<S>> J = screws[std::size_t(j)];
    // g_j = g_parent · exp([S_j] θ) with S_j the joint's reference screw, exp = (E, t). (Composing on
    // the left with the current world screw instead is equal in exact arithmetic, but feeds each
    // rotation's rounding back into the next axis and doubles the error per joint.)
    Matrix3<S> E;
    Vector3<S> t;
    if (J.type == JointType::revolute) {
      const S s = scratch.sin_theta[j], c = scratch.cos_theta[j];
      E = detail::rotation_about(J.axis, s, c);
      t = -s * J.u - (S(1) - c) * J.w;
    } else {
      E.setIdentity();
      t = scratch.theta[j] * J.axis;
    }
    Motion& g = motion[std::size_t(j)];
    if (J.parent < 0) {
      g.c0 << E.col(0), S(0);
      g.c1 << E.col(1), S(0);
      g.c2 << E.col(2), S(0);
      g.p << t, S(0);
      data.axis.col(j) = J.axis;
      data.anchor.col(j) = J.anchor;
    } else {
      const Motion& G = motion[std::size_t(J.parent)];
      const Column axis = G.rotate(J.axis.x(), J.axis.y(), J.axis.z());
      const Column anchor = G.apply(J.anchor.x(), J.anchor.y(), J.anchor.z());
      g.c0 = G.rotate(E(0, 0), E(1, 0), E(2, 0));
      g.c1 = G.rotate(E(0, 1), E(1, 1), E(2, 1));
      g.c2 = G.rotate(E(0, 2), E(1, 2), E(2, 2));
      g.p = G.apply(t.x(), t.y(), t.z());
      data.axis.col(j) = axis.template head<3>();
      data.anchor.col(j) = anchor.template head<3>();
    }
  }
}

// The frames' world poses from the joints' motions fk_joints left in data.
template <class S>
void fk_frames(const ModelTpl<S>& model, DataTpl<S>& data) {
  using Motion = PaddedMotion<S>;
  const auto& motion = data.scratch.padded_motion;
  // By iterator, not up to num_frames(): that bound would be the entry check's, held in a register
  // through the joint loop (a spill per joint).
  SE3Tpl<S>* pose = data.frame_pose.data();
  for (const FrameTpl<S>& F : model.frames()) {
    SE3Tpl<S>& out = *pose++;
    if (F.joint < 0) {
      out = F.pose;
      continue;
    }
    const Motion& G = motion[std::size_t(F.joint)];
    operand_t<S, SE3Tpl<S>> F_pose = F.pose;
    const Matrix3<S>& R = F_pose.R;
    out.R.col(0) = G.rotate(R(0, 0), R(1, 0), R(2, 0)).template head<3>();
    out.R.col(1) = G.rotate(R(0, 1), R(1, 1), R(2, 1)).template head<3>();
    out.R.col(2) = G.rotate(R(0, 2), R(1, 2), R(2, 2)).template head<3>();
    out.p = G.apply(F_pose.p.x(), F_pose.p.y(), F_pose.p.z()).template head<3>();
  }
}
}  // namespace detail

// World motion of every joint's body, world axes and anchors, and frame poses at configuration q.
// Throws InvalidArgument if data was made for another model, or q has the wrong size or a
// non-finite entry.
template <class S, class D>
void fk(const ModelTpl<S>& model, DataTpl<S>& data, const Eigen::MatrixBase<D>& q) {
  detail::fk_joints(model, data, q);
  detail::fk_frames(model, data);
}

// ∂p/∂q (3 × n) of the world point p carried by joint `joint` (-1 = base), after fk().
// Columns of joints that do not move it are zero. Throws InvalidArgument if data was made for another
// model, joint is not in [-1, n) or J_out is not 3 × n.
template <class S, class D>
void point_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, int joint, const Vector3<S>& p,
                    const Eigen::MatrixBase<D>& J_out) {
  auto& J = const_cast<Eigen::MatrixBase<D>&>(J_out);
  detail::check_data(model, data, "point_jacobian");
  if (joint < -1 || joint >= model.num_joints())
    detail::throw_bad_index("point_jacobian", "joint index (-1 = the base)", joint, -1, model.num_joints());
  detail::check_jacobian_size(model, J, 3, "point_jacobian");
  detail::point_jacobian_unchecked(model, data, joint, p, J);
}

// ∂p/∂q (3 × n) of the origin of frame f, after fk(). Throws InvalidArgument if data was made for
// another model, f is not a frame index or J_out is not 3 × n.
template <class S, class D>
void frame_point_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, int f, const Eigen::MatrixBase<D>& J_out) {
  auto& J = const_cast<Eigen::MatrixBase<D>&>(J_out);
  detail::check_data(model, data, "frame_point_jacobian");
  detail::check_frame_index(model, f, "frame_point_jacobian");
  detail::check_jacobian_size(model, J, 3, "frame_point_jacobian");
  detail::point_jacobian_unchecked(model, data, model.frame(f).joint, data.frame_pose[std::size_t(f)].p, J);
}

// Space Jacobian (6 × n): column j is joint j's current unit twist [ω; v] in the world frame,
// so the world twist of the body joint k carries is the sum of the columns on k's path times q̇.
// Throws InvalidArgument if data was made for another model or J_out is not 6 × n.
template <class S, class D>
void space_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, const Eigen::MatrixBase<D>& J_out) {
  auto& J = const_cast<Eigen::MatrixBase<D>&>(J_out);
  detail::check_data(model, data, "space_jacobian");
  detail::check_jacobian_size(model, J, 6, "space_jacobian");
  detail::space_jacobian_unchecked(model, data, J);
}

// Space Jacobian of frame f (6 × n): space_jacobian() with the columns of joints that do not move f
// zeroed. Throws InvalidArgument if data was made for another model, f is not a frame index or J_out
// is not 6 × n.
template <class S, class D>
void frame_space_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, int f, const Eigen::MatrixBase<D>& J_out) {
  auto& J = const_cast<Eigen::MatrixBase<D>&>(J_out);
  detail::check_data(model, data, "frame_space_jacobian");
  detail::check_frame_index(model, f, "frame_space_jacobian");
  detail::check_jacobian_size(model, J, 6, "frame_space_jacobian");
  detail::space_jacobian_unchecked(model, data, J);
  const int carrier = model.frame(f).joint;
  for (int j = 0; j < model.num_joints(); ++j)
    if (carrier < 0 || !model.supports(j, carrier)) J.col(j).setZero();
}

}  // namespace lego::kinematics

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp): fk of
// a configuration vector, the joint pass of every IK iteration.
#define LEGO_FK_INSTANCES(prefix) prefix template void kinematics::detail::fk_joints(const kinematics::ModelTpl<double>&, kinematics::DataTpl<double>&, const Eigen::MatrixBase<Eigen::VectorXd>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_FK_INSTANCES(extern)
}  // namespace lego
#endif
