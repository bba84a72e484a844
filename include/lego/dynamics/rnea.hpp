#pragma once
// Inverse dynamics of a kinematics::Model whose bodies carry mass properties (Model::inertias): the
// recursive Newton–Euler algorithm in the world frame, as fk's space-frame screws. Spatial vectors
// are taken at the world origin (Featherstone's convention): a body's velocity is (ω, v) with v the
// velocity of the body point at the origin, so a joint's screw is (ω_j, p_j × ω_j) for a revolute
// joint through p_j and (0, u_j) for a prismatic one, from fk's motions of the joints.
//
//   forward (parents first):  V_j = V_p + S_j q̇_j,  A_j = A_p + S_j q̈_j + V_j × S_j q̇_j,  A_base = −g
//   backward (children first): F_j = I_j A_j + V_j ×* I_j V_j + Σ F_children,  τ_j = S_jᵀ F_j
//
// I_j is the body's inertia placed by fk (mass m, centre c = R c₀ + p, rotational I_c = R I₀ Rᵀ),
// applied without forming the 6 × 6 matrix: Newton and Euler at the centre of mass, F = m ä_c and
// N_c = I_c α + ω × I_c ω, passed on at the origin as (N_c + c × F, F). Massless bodies pass their
// children's forces through. No friction, damping, armature or joint limits.
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#ifdef __AVX2__
#include <immintrin.h>
#endif

#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/model.hpp"

namespace lego::dynamics {

namespace detail {
// The padded 4-vector kernels of the recursion: a × b, and M x for M given by its three columns.
// Eigen's cross3 of doubles is scalar code; with AVX2 a cross product is three lane permutations, a
// multiply and a fused multiply-subtract.
template <class C>
C cross4(const C& a, const C& b) {
  return a.cross3(b);
}
template <class C>
C columns_times(const C& m0, const C& m1, const C& m2, const C& x) {
  return m0 * x[0] + m1 * x[1] + m2 * x[2];
}
#if defined(__AVX2__) && defined(__FMA__)
inline Eigen::Vector4d cross4(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const __m256d A = _mm256_loadu_pd(a.data()), B = _mm256_loadu_pd(b.data());
  constexpr int yzx = _MM_SHUFFLE(3, 0, 2, 1);
  // (a × b) rotated by one lane is a ⊙ yzx(b) − yzx(a) ⊙ b; w stays 0 (a_w b_w − a_w b_w).
  const __m256d c = _mm256_fmsub_pd(A, _mm256_permute4x64_pd(B, yzx), _mm256_mul_pd(_mm256_permute4x64_pd(A, yzx), B));
  Eigen::Vector4d out;
  _mm256_storeu_pd(out.data(), _mm256_permute4x64_pd(c, yzx));
  return out;
}
inline Eigen::Vector4d columns_times(const Eigen::Vector4d& m0, const Eigen::Vector4d& m1, const Eigen::Vector4d& m2,
                                     const Eigen::Vector4d& x) {
  const __m256d X = _mm256_loadu_pd(x.data());
  __m256d r = _mm256_mul_pd(_mm256_loadu_pd(m0.data()), _mm256_permute4x64_pd(X, 0x00));
  r = _mm256_fmadd_pd(_mm256_loadu_pd(m1.data()), _mm256_permute4x64_pd(X, 0x55), r);
  r = _mm256_fmadd_pd(_mm256_loadu_pd(m2.data()), _mm256_permute4x64_pd(X, 0xaa), r);
  Eigen::Vector4d out;
  _mm256_storeu_pd(out.data(), r);
  return out;
}
#endif

[[noreturn]] [[gnu::cold, gnu::noinline]] inline void throw_not_finite(const char* what) {
  throw InvalidArgument(std::string("rnea: ") + what + " is not finite");
}

template <class S, class D>
void check_joint_vector(const kinematics::ModelTpl<S>& model, const Eigen::MatrixBase<D>& x, const char* who, const char* what) {
  if (x.size() != model.num_joints())
    throw InvalidArgument(std::string(who) + ": " + what + " has " + std::to_string(x.size()) + " entries, the model " +
                          std::to_string(model.num_joints()) + " joints");
  if (!x.allFinite()) throw InvalidArgument(std::string(who) + ": " + what + " is not finite");
}

// rnea after fk(q), without the size checks (the finiteness of v and a is tested on the way, before
// tau is written). Every vector is a padded 4-vector (w = 0), as fk's motions:
// a cross product or an axpy is then one SIMD operation or two. A body's force is formed at its
// centre of mass c: F = m ä_c with ä_c = a + α × c + ω × v_c and v_c = v + ω × c its point's
// velocity and acceleration, N_c = I_c α + ω × I_c ω; passed on at the origin as (N_c + c × F, F).
template <class S, class Dv, class Da, class Dt>
void rnea_unchecked(const kinematics::ModelTpl<S>& model, kinematics::DataTpl<S>& data, const Eigen::MatrixBase<Dv>& v,
                    const Eigen::MatrixBase<Da>& a, const Vector3<S>& gravity, Eigen::MatrixBase<Dt>& tau) {
  using Column = typename kinematics::detail::PaddedMotion<S>::Column;
  using Body = typename kinematics::detail::DynamicsScratch<S>::Body;
  Body* bodies = data.scratch.dynamics.bodies.data();
  const auto& order = model.level_order();
  Body base;  // the fixed base: at rest, accelerating upwards by −g (gravity without a force per body)
  base.omega = base.velocity = base.alpha = Column::Zero();
  base.acceleration << -gravity, S(0);
  int non_finite = 0;  // counted on the way: a separate pass over v and a would cost as much as a joint
  for (const int j : order) {
    const kinematics::JointTpl<S>& joint = model.joint(j);
    const kinematics::detail::PaddedMotion<S>& g = data.scratch.padded_motion[std::size_t(j)];
    Body& b = bodies[j];
    const Body& parent = joint.parent < 0 ? base : bodies[joint.parent];
    // The joint's world axis and anchor: its motion g leaves both where its parent's puts them.
    const Column axis = g.rotate(joint.axis.x(), joint.axis.y(), joint.axis.z());
    // The joint's screw S_j = (s_ω, s_v) at the world origin.
    if (joint.type == kinematics::JointType::revolute) {
      b.screw_omega = axis;
      b.screw_v = cross4(Column(g.apply(joint.anchor.x(), joint.anchor.y(), joint.anchor.z())), axis);
    } else {
      b.screw_omega.setZero();
      b.screw_v = axis;
    }
    const S qd = S(v[j]), qdd = S(a[j]);
    non_finite += !(std::abs(value_of(v[j])) <= std::numeric_limits<real_t<typename Dv::Scalar>>::max()) +
                  !(std::abs(value_of(a[j])) <= std::numeric_limits<real_t<typename Da::Scalar>>::max());
    const Column m_omega = qd * b.screw_omega, m_v = qd * b.screw_v;  // S_j q̇
    b.omega = parent.omega + m_omega;
    b.velocity = parent.velocity + m_v;
    // A_j = A_p + S_j q̈ + V_j × S_j q̇ (the motion cross product (ω × m_ω, ω × m_v + v × m_ω)).
    b.alpha = parent.alpha + qdd * b.screw_omega + cross4(b.omega, m_omega);
    b.acceleration = parent.acceleration + qdd * b.screw_v + cross4(b.omega, m_v) + cross4(b.velocity, m_omega);
    const kinematics::InertiaTpl<S>& body = model.inertias()[std::size_t(j)];
    if (body.mass == S(0) && body.rotational.isZero()) {
      b.moment.setZero();
      b.force.setZero();
      continue;
    }
    // The body placed by g = (R, p): c = R c₀ + p, I_c = R I₀ Rᵀ (column k: Σ_i (R I₀)_i R_ki).
    const Column c = g.apply(body.com.x(), body.com.y(), body.com.z());
    const Matrix3<S>& I0 = body.rotational;
    const Column r0 = g.rotate(I0(0, 0), I0(1, 0), I0(2, 0)), r1 = g.rotate(I0(0, 1), I0(1, 1), I0(2, 1)),
                 r2 = g.rotate(I0(0, 2), I0(1, 2), I0(2, 2));
    const Column i0 = r0 * g.c0[0] + r1 * g.c1[0] + r2 * g.c2[0], i1 = r0 * g.c0[1] + r1 * g.c1[1] + r2 * g.c2[1],
                 i2 = r0 * g.c0[2] + r1 * g.c1[2] + r2 * g.c2[2];
    const Column v_c = b.velocity + cross4(b.omega, c);
    b.force = body.mass * (b.acceleration + cross4(b.alpha, c) + cross4(b.omega, v_c));
    b.moment = columns_times(i0, i1, i2, b.alpha) + cross4(b.omega, columns_times(i0, i1, i2, b.omega)) + cross4(c, b.force);
  }
  if (non_finite) throw_not_finite(v.allFinite() ? "the acceleration" : "the velocity");
  // Children before parents, by index (a parent's is lower). Along a chain (j's parent is j − 1, the
  // next one done) the subtree's force stays in registers; at a branch it is added into the parent's
  // body, a memory round trip that would otherwise serialise every step of the pass.
  const auto& screws = model.screws();
  Column carry_moment = Column::Zero(), carry_force = Column::Zero();
  for (int j = model.num_joints() - 1; j >= 0; --j) {
    Body& b = bodies[j];
    const Column moment = b.moment + carry_moment, force = b.force + carry_force;
    tau[j] = typename Dt::Scalar((b.screw_omega.cwiseProduct(moment) + b.screw_v.cwiseProduct(force)).sum());  // S_jᵀ F_j
    const int p = screws[std::size_t(j)].parent;
    if (p == j - 1) {
      carry_moment = moment;
      carry_force = force;
      continue;
    }
    carry_moment.setZero();
    carry_force.setZero();
    if (p >= 0) {
      bodies[p].moment += moment;
      bodies[p].force += force;
    }
  }
}
}  // namespace detail

// The joint forces τ = M(q) q̈ + C(q, q̇) q̇ + G(q) (N·m for revolute, N for prismatic joints in SI
// units) that make the model's bodies follow q̇, q̈ at q under `gravity` (world, e.g. (0, 0, −9.81)),
// into tau_out (n entries). Runs fk(q)'s joint pass into data first, so data then holds q's joint
// motions, axes and anchors; the frame poses are left as they were (fk gives them). A massless model
// gives τ = 0. Allocates nothing. Throws InvalidArgument if data was made for another model or
// q, v, a or tau_out has the wrong size, or q, v, a or gravity is not finite.
template <class S, class Dq, class Dv, class Da, class Dt>
void rnea(const kinematics::ModelTpl<S>& model, kinematics::DataTpl<S>& data, const Eigen::MatrixBase<Dq>& q,
          const Eigen::MatrixBase<Dv>& v, const Eigen::MatrixBase<Da>& a, const std::common_type_t<Vector3<S>>& gravity,
          const Eigen::MatrixBase<Dt>& tau_out) {
  auto& tau = const_cast<Eigen::MatrixBase<Dt>&>(tau_out);
  kinematics::detail::check_data(model, data, "rnea");
  if (v.size() != model.num_joints()) detail::check_joint_vector(model, v, "rnea", "the velocity");
  if (a.size() != model.num_joints()) detail::check_joint_vector(model, a, "rnea", "the acceleration");
  if (tau.size() != model.num_joints()) detail::check_joint_vector(model, tau, "rnea", "tau_out");
  if (!gravity.allFinite()) throw InvalidArgument("rnea: gravity is not finite");
  kinematics::detail::fk_joints(model, data, q);
  if (!model.has_inertias()) {
    detail::check_joint_vector(model, v, "rnea", "the velocity");
    detail::check_joint_vector(model, a, "rnea", "the acceleration");
    tau.setZero();
    return;
  }
  detail::rnea_unchecked(model, data, v, a, gravity, tau);
}

// Standard gravity along −z (m/s²), the world of MuJoCo's default and of design_mjcf's files.
template <class S = double>
Vector3<S> standard_gravity() {
  return Vector3<S>(S(0), S(0), S(-9.81));
}

}  // namespace lego::dynamics
