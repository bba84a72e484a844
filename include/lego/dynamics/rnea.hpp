#pragma once
// Inverse dynamics of a kinematics::Model whose bodies carry mass properties (Model::inertias): the
// recursive Newton–Euler algorithm in the world frame, as fk's space-frame screws. Spatial vectors
// are taken at the world origin (Featherstone's convention): a body's velocity is (ω, v) with v the
// velocity of the body point at the origin, so a joint's screw is (ω_j, p_j × ω_j) for a revolute
// joint through p_j and (0, u_j) for a prismatic one, both read from fk's world axes and anchors.
//
//   forward (parents first):  V_j = V_p + S_j q̇_j,  A_j = A_p + S_j q̈_j + V_j × S_j q̇_j,  A_base = −g
//   backward (children first): F_j = I_j A_j + V_j ×* I_j V_j + Σ F_children,  τ_j = S_jᵀ F_j
//
// I_j is the body's inertia placed by fk (mass m, centre c = R c₀ + p, rotational R I₀ Rᵀ), applied
// without forming the 6 × 6 matrix: I (α, a) = (I_c α + c × f, f) with f = m (a + α × c). Massless
// bodies pass their children's forces through. No friction, damping, armature or joint limits.
#include <cstddef>
#include <type_traits>

#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/model.hpp"

namespace lego::dynamics {

namespace detail {
template <class S, class D>
void check_joint_vector(const kinematics::ModelTpl<S>& model, const Eigen::MatrixBase<D>& x, const char* who, const char* what) {
  if (x.size() != model.num_joints())
    throw InvalidArgument(std::string(who) + ": " + what + " has " + std::to_string(x.size()) + " entries, the model " +
                          std::to_string(model.num_joints()) + " joints");
  if (!x.allFinite()) throw InvalidArgument(std::string(who) + ": " + what + " is not finite");
}

// rnea after fk(q), without the checks.
template <class S, class Dv, class Da, class Dt>
void rnea_unchecked(const kinematics::ModelTpl<S>& model, kinematics::DataTpl<S>& data, const Eigen::MatrixBase<Dv>& v,
                    const Eigen::MatrixBase<Da>& a, const Vector3<S>& gravity, Eigen::MatrixBase<Dt>& tau) {
  auto& w = data.scratch.dynamics;
  const auto& order = model.level_order();
  for (const int j : order) {
    const int p = model.joint(j).parent;
    const Vector3<S> axis = data.axis.col(j);
    const bool revolute = model.joint(j).type == kinematics::JointType::revolute;
    const Vector3<S> s_omega = revolute ? axis : Vector3<S>(Vector3<S>::Zero());
    const Vector3<S> s_v = revolute ? Vector3<S>(data.anchor.col(j).cross(axis)) : axis;
    const S qd = S(v[j]), qdd = S(a[j]);
    const Vector3<S> omega_p = p < 0 ? Vector3<S>(Vector3<S>::Zero()) : w.omega[std::size_t(p)];
    const Vector3<S> v_p = p < 0 ? Vector3<S>(Vector3<S>::Zero()) : w.velocity[std::size_t(p)];
    const Vector3<S> alpha_p = p < 0 ? Vector3<S>(Vector3<S>::Zero()) : w.alpha[std::size_t(p)];
    const Vector3<S> a_p = p < 0 ? Vector3<S>(-gravity) : w.acceleration[std::size_t(p)];
    const Vector3<S> omega = omega_p + qd * s_omega, vel = v_p + qd * s_v;
    w.omega[std::size_t(j)] = omega;
    w.velocity[std::size_t(j)] = vel;
    // V_j × (S_j q̇): the motion cross product (ω × m_ω, ω × m_v + v × m_ω).
    const Vector3<S> m_omega = qd * s_omega, m_v = qd * s_v;
    const Vector3<S> alpha = alpha_p + qdd * s_omega + omega.cross(m_omega);
    const Vector3<S> acc = a_p + qdd * s_v + omega.cross(m_v) + vel.cross(m_omega);
    w.alpha[std::size_t(j)] = alpha;
    w.acceleration[std::size_t(j)] = acc;
    const kinematics::InertiaTpl<S>& body = model.inertias()[std::size_t(j)];
    if (body.mass == S(0) && body.rotational.isZero()) {
      w.moment[std::size_t(j)].setZero();
      w.force[std::size_t(j)].setZero();
      continue;
    }
    // The body's placement g = (R, p) in fk's padded layout: c = R c₀ + p, and I_c x = R I₀ Rᵀ x.
    const kinematics::detail::PaddedMotion<S>& g = data.scratch.padded_motion[std::size_t(j)];
    const Vector3<S> c = g.apply(body.com.x(), body.com.y(), body.com.z()).template head<3>();
    auto rotational = [&](const Vector3<S>& x) {
      const Vector3<S> local(g.c0.template head<3>().dot(x), g.c1.template head<3>().dot(x), g.c2.template head<3>().dot(x));
      const Vector3<S> turned = body.rotational * local;
      return Vector3<S>(g.rotate(turned.x(), turned.y(), turned.z()).template head<3>());
    };
    const Vector3<S> f_a = body.mass * (acc + alpha.cross(c));
    const Vector3<S> n_a = rotational(alpha) + c.cross(f_a);
    const Vector3<S> h_lin = body.mass * (vel + omega.cross(c));
    const Vector3<S> h_ang = rotational(omega) + c.cross(h_lin);
    w.moment[std::size_t(j)] = n_a + omega.cross(h_ang) + vel.cross(h_lin);
    w.force[std::size_t(j)] = f_a + omega.cross(h_lin);
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int j = *it;
    const Vector3<S> axis = data.axis.col(j);
    const bool revolute = model.joint(j).type == kinematics::JointType::revolute;
    const Vector3<S>& n = w.moment[std::size_t(j)];
    const Vector3<S>& f = w.force[std::size_t(j)];
    tau[j] = revolute ? typename Dt::Scalar(axis.dot(n) + data.anchor.col(j).cross(axis).dot(f)) : typename Dt::Scalar(axis.dot(f));
    const int p = model.joint(j).parent;
    if (p >= 0) {
      w.moment[std::size_t(p)] += n;
      w.force[std::size_t(p)] += f;
    }
  }
}
}  // namespace detail

// The joint forces τ = M(q) q̈ + C(q, q̇) q̇ + G(q) (N·m for revolute, N for prismatic joints in SI
// units) that make the model's bodies follow q̇, q̈ at q under `gravity` (world, e.g. (0, 0, −9.81)),
// into tau_out (n entries). Runs fk(q) into data first, so data then holds q's kinematics. A massless
// model gives τ = 0. Allocates nothing. Throws InvalidArgument if data was made for another model or
// q, v, a or tau_out has the wrong size, or q, v, a or gravity is not finite.
template <class S, class Dq, class Dv, class Da, class Dt>
void rnea(const kinematics::ModelTpl<S>& model, kinematics::DataTpl<S>& data, const Eigen::MatrixBase<Dq>& q,
          const Eigen::MatrixBase<Dv>& v, const Eigen::MatrixBase<Da>& a, const std::common_type_t<Vector3<S>>& gravity,
          const Eigen::MatrixBase<Dt>& tau_out) {
  auto& tau = const_cast<Eigen::MatrixBase<Dt>&>(tau_out);
  kinematics::detail::check_data(model, data, "rnea");
  detail::check_joint_vector(model, v, "rnea", "the velocity");
  detail::check_joint_vector(model, a, "rnea", "the acceleration");
  if (tau.size() != model.num_joints()) detail::check_joint_vector(model, tau, "rnea", "tau_out");
  if (!gravity.allFinite()) throw InvalidArgument("rnea: gravity is not finite");
  kinematics::fk(model, data, q);
  if (!model.has_inertias()) {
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
