#pragma once
// Damped-least-squares inverse kinematics for several weighted point targets at once, within joint
// limits: the retargeting case (shoulders, elbows, wrists of both arms).
//
// Each iteration solves (H + λ² I) dq = g with H = Σ wᵢ Jᵢᵀ Jᵢ and g = Σ wᵢ Jᵢᵀ eᵢ, as a box-constrained
// step: joints whose step would cross a limit are pinned at that limit and the step is re-solved for
// the others (so the step saturates at the limits instead of being clamped afterwards). Steps are
// scaled so no joint moves more than max_step; λ² adapts as in Levenberg–Marquardt (smaller after a
// step that lowers the cost, larger after one that does not). The best iterate is returned. For speed
// the active-set solve may be cut short and a rejected step halved before the damping rises
// (IkOptions::max_active_set_passes, backtracking_halvings; the retargeting settings use both).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <tuple>
#include <utility>
#include <type_traits>
#include <vector>

#include "lego/kinematics/fk.hpp"

namespace lego::kinematics {

// A world position that the origin of frame `frame` should reach, with a weight ≥ 0.
template <class Scalar>
struct IkTargetTpl {
  int frame = -1;
  Vector3<Scalar> position = Vector3<Scalar>::Zero();
  Scalar weight = 1;
};

template <class Scalar>
struct IkOptionsTpl {
  int max_iterations = 100;
  // Converged when every target is within this distance (model length units).
  Scalar tolerance = Scalar(1e-6);
  // Initial λ² (squared length units); adapted within [min_damping, max_damping].
  Scalar damping = Scalar(1e-2);
  Scalar min_damping = Scalar(1e-12);
  Scalar max_damping = Scalar(1e6);
  // Largest |dq_i| of one step (rad for revolute, length for prismatic joints).
  Scalar max_step = Scalar(10) * ScalarTraits<Scalar>::pi() / Scalar(180);
  // The search stops when a step changes the cost by less than this fraction of the cost.
  Scalar min_relative_improvement = Scalar(1e3) * ScalarTraits<Scalar>::epsilon();
  // Passes of the active-set solve of one step (each a k × k factorisation, k the free joints); 0:
  // until the step is the minimiser of the damped quadratic within the limits (at most 2n + 2). A
  // step cut short is clamped into the limits: still feasible, and only kept if it lowers the cost.
  int max_active_set_passes = 0;
  // After a step that does not lower the cost, try it halved up to this many times (one fk() each,
  // each counted as an iteration) before raising the damping and solving again.
  int backtracking_halvings = 0;
};

enum class IkStatus : unsigned char {
  converged,        // every target within tolerance
  max_iterations,   // still improving when the iteration budget ran out
  stalled_at_limits,  // no further progress, with joint limits blocking the descent direction
  unreachable,      // no further progress away from the limits: a local minimum (target out of reach)
};

template <class Scalar>
struct IkResultTpl {
  IkStatus status = IkStatus::max_iterations;
  int iterations = 0;
  Scalar max_error = 0;  // largest target distance at the returned configuration
  Scalar cost = 0;       // Σ wᵢ |eᵢ|² / 2 at the returned configuration
};

// The IK objective of a set of targets at one configuration.
template <class Scalar>
struct IkCostTpl {
  Scalar cost = 0;       // Σ wᵢ |eᵢ|² / 2, eᵢ = targetᵢ − pᵢ
  Scalar max_error = 0;  // maxᵢ |eᵢ| (0 without targets)
};

// ik without an extra cost (see the penalty overload of ik).
struct NoIkPenalty {};

namespace detail {

// Whether std::data(T) points to const IkTargetTpl<S> and std::size(T) exists (std::vector, std::array,
// C arrays, spans of targets).
template <class T, class S, class = void>
struct is_target_range : std::false_type {};
template <class T, class S>
struct is_target_range<T, S, std::void_t<decltype(std::data(std::declval<const T&>())), decltype(std::size(std::declval<const T&>()))>>
    : std::is_convertible<decltype(std::data(std::declval<const T&>())), const IkTargetTpl<S>*> {};

// ik_cost without the checks, after fk().
template <class S>
IkCostTpl<S> ik_cost_unchecked(const DataTpl<S>& data, const IkTargetTpl<S>* targets, std::size_t count) {
  using std::sqrt;
  IkCostTpl<S> r;
  for (std::size_t i = 0; i < count; ++i) {
    operand_t<S, IkTargetTpl<S>> t = targets[i];
    const S d2 = (t.position - data.frame_pose[std::size_t(t.frame)].p).squaredNorm();
    const S d = sqrt(d2);
    // d·d keeps the built-in types' rounding as it always was (the dataset's A-poses come from ik);
    // other scalars take |e|², whose derivative exists at e = 0. Named before the sum: Eigen's
    // AutoDiffScalar cannot add an expression of constants only (a target on the base) to others.
    const S term = std::is_floating_point_v<S> ? S(t.weight * d * d / S(2)) : S(t.weight * d2 / S(2));
    r.cost += term;
    if (d > r.max_error) r.max_error = d;
  }
  return r;
}

// Throws InvalidArgument, naming `who`, unless every target names a frame of model and has a finite
// position and a finite weight >= 0.
template <class S>
void check_targets(const ModelTpl<S>& model, const IkTargetTpl<S>* targets, std::size_t count, const char* who) {
  if (count > 0 && targets == nullptr) throw InvalidArgument(std::string(who) + ": targets is null but count is " + std::to_string(count));
  for (std::size_t i = 0; i < count; ++i) {
    const IkTargetTpl<S>& t = targets[i];
    if (t.frame < 0 || t.frame >= model.num_frames())
      throw InvalidArgument(std::string(who) + ": target " + std::to_string(i) + " has frame index " + std::to_string(t.frame) +
                            ", out of range [0, " + std::to_string(model.num_frames()) + ")");
    if (!t.position.allFinite()) throw InvalidArgument(std::string(who) + ": target " + std::to_string(i) + " has a non-finite position");
    if (!lego::is_finite(t.weight) || t.weight < S(0))
      throw InvalidArgument(std::string(who) + ": target " + std::to_string(i) + " has weight " +
                            std::to_string(double(lego::value_of(t.weight))) + "; a weight must be finite and >= 0");
  }
}

}  // namespace detail

// Σ wᵢ |targetᵢ − pᵢ|² / 2 and maxᵢ |targetᵢ − pᵢ| of the `count` targets from `targets`, with pᵢ the
// origin of target i's frame at the configuration fk() last evaluated in data (the objective ik
// lowers). Throws InvalidArgument if data was made for another model or a target is invalid (as ik).
template <class S>
IkCostTpl<S> ik_cost(const ModelTpl<S>& model, const DataTpl<S>& data, const IkTargetTpl<S>* targets, std::size_t count) {
  detail::check_data(model, data, "ik_cost");
  detail::check_targets(model, targets, count, "ik_cost");
  return detail::ik_cost_unchecked(data, targets, count);
}

// ik_cost of a contiguous range of targets (std::vector, std::array, C array).
template <class S, class Targets, std::enable_if_t<detail::is_target_range<Targets, S>::value, int> = 0>
IkCostTpl<S> ik_cost(const ModelTpl<S>& model, const DataTpl<S>& data, const Targets& targets) {
  return ik_cost(model, data, static_cast<const IkTargetTpl<S>*>(std::data(targets)), std::size_t(std::size(targets)));
}

namespace detail {

// H = Σ wᵢ Jᵢᵀ Jᵢ and g = Σ wᵢ Jᵢᵀ eᵢ at the configuration fk() last evaluated, plus the penalty's
// terms; g alone without `hessian` (the status test after the last step).
template <class S, class Penalty = NoIkPenalty>
void ik_normal_equations(const ModelTpl<S>& model, DataTpl<S>& data, const IkTargetTpl<S>* targets, std::size_t count,
                         bool hessian = true, Penalty* penalty = nullptr) {
  auto& w = data.scratch.ik;
  if (hessian) w.H.setZero();
  w.g.setZero();
  for (std::size_t i = 0; i < count; ++i) {
    operand_t<S, IkTargetTpl<S>> t = targets[i];
    const std::size_t f = std::size_t(t.frame);
    point_jacobian_unchecked(model, data, model.frame(t.frame).joint, data.frame_pose[f].p, w.J);
    const Vector3<S> e = t.position - data.frame_pose[f].p;
    // Only the target's path has non-zero columns: accumulate over it.
    const int carrier = model.frame(t.frame).joint;
    if (carrier < 0) continue;
    const auto [first, last] = model.path(carrier);
    for (const int* a = first; a != last; ++a) {
      w.g[*a] += t.weight * w.J.col(*a).dot(e);
      if (hessian)  // one triangle: the dot product is symmetric to the bit
        for (const int* b = a; b != last; ++b) w.H(*a, *b) += t.weight * w.J.col(*a).dot(w.J.col(*b));
    }
  }
  if constexpr (!std::is_same_v<Penalty, NoIkPenalty>) penalty->accumulate(model, data, hessian ? &w.H : nullptr, w.g);
  // Paths list joints in increasing order (a parent before its children), so the sums landed in the
  // upper triangle; mirror it.
  if (hessian)
    for (Eigen::Index j = 0; j < w.H.cols(); ++j)
      for (Eigen::Index i = 0; i < j; ++i) w.H(j, i) = w.H(i, j);
}

// Cholesky factorisation A = L Lᵀ in place of the n × n column-major A at `a` (L in the lower
// triangle, 1 / L_kk into inverse_diagonal[k]), for the small dense systems of one IK step: plain
// loops beat a general blocked factorisation at these sizes. False unless A is numerically positive
// definite.
template <class S>
bool cholesky_in_place(S* a, int n, S* inverse_diagonal) {
  // Right-looking: each step updates the trailing columns with contiguous axpys (vectorisable).
  for (int k = 0; k < n; ++k) {
    S* const column_k = a + std::ptrdiff_t(k) * n;
    const S d = column_k[k];
    if (!(d > S(0))) return false;
    using std::sqrt;
    const S root = sqrt(d), inverse = S(1) / root;
    column_k[k] = root;
    inverse_diagonal[k] = inverse;
    for (int i = k + 1; i < n; ++i) column_k[i] *= inverse;
    for (int j = k + 1; j < n; ++j) {
      const S a_jk = column_k[j];
      S* const column_j = a + std::ptrdiff_t(j) * n;
      for (int i = j; i < n; ++i) column_j[i] -= a_jk * column_k[i];
    }
  }
  return true;
}

// Solves L Lᵀ x = b in place for the factor of cholesky_in_place, multiplying by the stored
// reciprocals (no division on the dependency chain).
template <class S>
void cholesky_solve_in_place(const S* L, const S* inverse_diagonal, int n, S* b) {
  for (int k = 0; k < n; ++k) {
    const S* const column_k = L + std::ptrdiff_t(k) * n;
    const S x = b[k] * inverse_diagonal[k];
    b[k] = x;
    for (int i = k + 1; i < n; ++i) b[i] -= column_k[i] * x;
  }
  // Lᵀ x = y down L's columns. (Along L's rows as axpys it is 7 % faster in retargeting, but sums in
  // another order, and that rounding moves a curated robot's A-pose onto another IK branch.)
  for (int i = n - 1; i >= 0; --i) {
    const S* const column_i = L + std::ptrdiff_t(i) * n;
    S v = b[i];
    for (int k = i + 1; k < n; ++k) v -= column_i[k] * b[k];
    b[i] = v * inverse_diagonal[i];
  }
}

// Row j of the symmetric H times v, read down column j (contiguous), summed in index order.
template <class S>
S row_dot(const MatrixX<S>& H, int j, const VectorX<S>& v) {
  const S* const column = &H(0, j);
  S sum = column[0] * v[0];
  for (Eigen::Index i = 1; i < v.size(); ++i) sum += column[i] * v[i];
  return sum;
}

// The damped step into w.dq for the current w.q, within the joint limits: the box-constrained
// quadratic min ½ dqᵀ(H + λ²I)dq - gᵀdq over q + dq ∈ [lower, upper], by a primal active set.
// Joints sitting at a limit that the gradient pushes against start pinned; every joint whose step
// would cross a limit is pinned at it and the rest re-solved; once no step crosses, the pinned joint
// whose multiplier has the wrong sign the most (moving it back inside would lower the quadratic) is
// released and the loop goes on. Passes are bounded (2n + 2, or max_passes), so it cannot cycle for
// ever; the step is always feasible. Returns false if a solve failed.
//
// Each pass solves for the free joints only, gathered into a dense k × k system: pinned joints move
// to the right-hand side, and joints that move no target (H_jj = 0, so their row of H and g_j are 0)
// take no step.
template <class S>
bool ik_constrained_step(const ModelTpl<S>& model, IkScratch<S>& w, S lambda2, int max_passes) {
  const int n = model.num_joints();
  const int passes = max_passes > 0 ? std::min(max_passes, 2 * n + 2) : 2 * n + 2;
  const S slack = ScalarTraits<S>::dummy_precision();
  for (int j = 0; j < n; ++j) {
    const JointTpl<S>& J = model.joint(j);
    const bool pushed_up = J.limited && w.q[j] >= J.upper - slack && w.g[j] > S(0);
    const bool pushed_down = J.limited && w.q[j] <= J.lower + slack && w.g[j] < S(0);
    w.clamped[j] = pushed_up ? 1 : pushed_down ? -1 : 0;  // +1 pinned at upper, -1 at lower
    w.dq[j] = w.clamped[j] ? (pushed_up ? J.upper : J.lower) - w.q[j] : S(0);
  }
  S* const A = w.A.data();  // the gathered system, k × k with leading dimension k
  S* const rhs = w.rhs.data();
  int* const free = w.free.data();
  for (int pass = 0; pass < passes; ++pass) {
    int k = 0;
    for (int j = 0; j < n; ++j)
      if (!w.clamped[j] && w.H(j, j) != S(0)) free[k++] = j;
    for (int b = 0; b < k; ++b) {
      const S* const column = &w.H(0, free[b]);
      S* const out = A + std::ptrdiff_t(b) * k;
      for (int a = 0; a < k; ++a) out[a] = column[free[a]];
      out[b] += lambda2;
    }
    for (int a = 0; a < k; ++a) rhs[a] = w.g[free[a]];
    for (int j = 0; j < n; ++j) {
      if (!w.clamped[j]) continue;
      const S* const column = &w.H(0, j);
      for (int a = 0; a < k; ++a) rhs[a] -= column[free[a]] * w.dq[j];
    }
    if (!cholesky_in_place(A, k, w.inverse_diagonal.data())) return false;
    cholesky_solve_in_place(A, w.inverse_diagonal.data(), k, rhs);
    for (int a = 0; a < k; ++a) {
      if (!lego::is_finite(rhs[a])) return false;
      w.dq[free[a]] = rhs[a];
    }
    bool pinned = false;
    for (int a = 0; a < k; ++a) {
      const int j = free[a];
      const JointTpl<S>& J = model.joint(j);
      if (!J.limited) continue;
      const S next = w.q[j] + w.dq[j];
      if (next > J.upper || next < J.lower) {
        w.clamped[j] = next > J.upper ? 1 : -1;
        w.dq[j] = (next > J.upper ? J.upper : J.lower) - w.q[j];
        pinned = true;
      }
    }
    if (pinned) continue;
    // Feasible: release the pin with the most wrong-signed multiplier, if any. The quadratic's slope
    // along j is r_j; at an upper pin r_j > 0 (or < 0 at a lower pin) means j wants back inside.
    int worst = -1;
    S worst_slope = 0;
    for (int j = 0; j < n; ++j) {
      if (!w.clamped[j]) continue;
      const S r = (row_dot(w.H, j, w.dq) + lambda2 * w.dq[j] - w.g[j]) * S(w.clamped[j]);
      if (r > worst_slope) {
        worst_slope = r;
        worst = j;
      }
    }
    if (worst < 0) return true;
    w.clamped[worst] = 0;
  }
  // Pass budget spent: clamped, the last step is feasible.
  for (int j = 0; j < n; ++j) {
    const JointTpl<S>& J = model.joint(j);
    if (J.limited) w.dq[j] = std::clamp(S(w.q[j] + w.dq[j]), J.lower, J.upper) - w.q[j];
  }
  return true;
}

// Whether some limited joint sits at a limit while the cost gradient pushes it outwards.
template <class S>
bool ik_blocked_by_limits(const ModelTpl<S>& model, const IkScratch<S>& w) {
  const S slack = ScalarTraits<S>::dummy_precision();
  for (int j = 0; j < model.num_joints(); ++j) {
    const JointTpl<S>& J = model.joint(j);
    if (!J.limited) continue;
    // g is the descent direction of the cost (Jᵀ e).
    if ((w.q[j] >= J.upper - slack && w.g[j] > S(0)) || (w.q[j] <= J.lower + slack && w.g[j] < S(0))) return true;
  }
  return false;
}

}  // namespace detail

namespace detail {
// ik with an optional penalty (see the overloads below).
template <class S, class D, class Penalty>
IkResultTpl<S> ik_solve(const ModelTpl<S>& model, DataTpl<S>& data, const IkTargetTpl<S>* targets, std::size_t count,
                        const Eigen::MatrixBase<D>& q_inout, const IkOptionsTpl<S>& options, Penalty* penalty) {
  auto& q_out = const_cast<Eigen::MatrixBase<D>&>(q_inout);
  constexpr bool penalised = !std::is_same_v<Penalty, NoIkPenalty>;
  detail::check_data(model, data, "ik");
  detail::check_configuration(model, q_out, "ik");
  detail::check_targets(model, targets, count, "ik");
  const int n = model.num_joints();
  auto& w = data.scratch.ik;
  for (int j = 0; j < n; ++j) {
    const JointTpl<S>& J = model.joint(j);
    w.q[j] = J.limited ? std::clamp(S(q_out[j]), J.lower, J.upper) : S(q_out[j]);
  }

  // The cost of the configuration fk() last evaluated: the targets' (and max error), plus the penalty.
  auto evaluate = [&]() {
    IkCostTpl<S> c = detail::ik_cost_unchecked(data, targets, count);
    S extra(0);
    if constexpr (penalised) {
      extra = penalty->cost(model, data);
      c.cost += extra;
    }
    return std::make_pair(c, extra);
  };
  IkResultTpl<S> result;
  fk(model, data, w.q);
  auto [start, penalty_cost] = evaluate();
  S cost = start.cost, max_error = start.max_error;
  S lambda2 = std::clamp(options.damping, options.min_damping, options.max_damping);
  bool need_equations = true;
  result.status = IkStatus::max_iterations;
  int it = 0;
  for (; it < options.max_iterations && (max_error > options.tolerance || penalty_cost > S(0)); ++it) {
    if (need_equations) detail::ik_normal_equations(model, data, targets, count, true, penalty);
    if (!detail::ik_constrained_step(model, w, lambda2, options.max_active_set_passes)) {
      lambda2 = std::min(S(lambda2 * S(10)), options.max_damping);
      need_equations = false;
      continue;
    }
    // Keep each step within max_step: scaling keeps q inside the box, since q and q + dq are.
    const S largest = w.dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) w.dq *= options.max_step / largest;
    if (largest <= ScalarTraits<S>::epsilon() * (S(1) + w.q.cwiseAbs().maxCoeff())) {
      result.status = detail::ik_blocked_by_limits(model, w) ? IkStatus::stalled_at_limits : IkStatus::unreachable;
      break;
    }
    // The step, then (if it does not lower the cost) its halves: each trial is one fk() and one
    // iteration; halves of a feasible step stay within the limits.
    w.q_trial = w.q + w.dq;
    fk(model, data, w.q_trial);
    auto [trial, trial_penalty] = evaluate();
    int halvings = 0;
    for (; !(trial.cost < cost) && halvings < options.backtracking_halvings && it + 1 < options.max_iterations; ++halvings) {
      ++it;
      w.dq *= S(0.5);
      w.q_trial = w.q + w.dq;
      fk(model, data, w.q_trial);
      std::tie(trial, trial_penalty) = evaluate();
    }
    if (trial.cost < cost) {
      const bool tiny = cost - trial.cost <= options.min_relative_improvement * cost;
      w.q = w.q_trial;
      cost = trial.cost;
      max_error = trial.max_error;
      penalty_cost = trial_penalty;
      // A full step lowers the damping; a halved one means the step was too long: raise it a little.
      lambda2 = halvings == 0 ? std::max(S(lambda2 / S(3)), options.min_damping) : std::min(S(lambda2 * S(2)), options.max_damping);
      need_equations = true;
      if (tiny && (max_error > options.tolerance || penalty_cost > S(0))) {
        detail::ik_normal_equations(model, data, targets, count, /*hessian=*/false, penalty);
        result.status = detail::ik_blocked_by_limits(model, w) ? IkStatus::stalled_at_limits : IkStatus::unreachable;
        ++it;
        break;
      }
    } else {
      lambda2 = std::min(S(lambda2 * S(4)), options.max_damping);
      need_equations = false;
      if (lambda2 >= options.max_damping) {
        result.status = detail::ik_blocked_by_limits(model, w) ? IkStatus::stalled_at_limits : IkStatus::unreachable;
        ++it;
        break;
      }
    }
  }
  if (max_error <= options.tolerance && !(penalty_cost > S(0))) result.status = IkStatus::converged;
  q_out = w.q.template cast<typename D::Scalar>();
  fk(model, data, w.q);
  if constexpr (penalised) penalty->cost(model, data);  // leave the penalty's state at the result too
  result.iterations = it;
  result.max_error = max_error;
  result.cost = cost;
  return result;
}
}  // namespace detail

// Moves q (warm start, clamped into the limits first) towards the `count` targets from `targets` and
// leaves the best iterate in q, with fk() evaluated there in data. Never produces a non-finite q.
// Throws InvalidArgument if data was made for another model, q has the wrong size or a non-finite
// entry, or a target has a bad frame index, a non-finite position or a non-finite or negative weight.
template <class S, class D>
IkResultTpl<S> ik(const ModelTpl<S>& model, DataTpl<S>& data, const IkTargetTpl<S>* targets, std::size_t count,
                  const Eigen::MatrixBase<D>& q_inout, const IkOptionsTpl<S>& options = {}) {
  return detail::ik_solve(model, data, targets, count, q_inout, options, static_cast<NoIkPenalty*>(nullptr));
}

// ik with an extra cost P(q) = ½ Σₖ wₖ rₖ(q)² added to the targets' (a soft constraint: e.g. the
// self-collision margin of geometry/collision_penalty.hpp). Penalty must provide
//   S cost(const ModelTpl<S>&, const DataTpl<S>&)   P at the configuration fk() last evaluated;
//   void accumulate(const ModelTpl<S>&, const DataTpl<S>&, MatrixX<S>* H, VectorX<S>& g)
//       adds Σ wₖ ∇rₖ ∇rₖᵀ to the upper triangle of H (when H is not null) and −Σ wₖ rₖ ∇rₖ to g, at
//       the configuration of the last cost() call.
// The search goes on while P > 0 even with every target reached; `converged` also needs P = 0, and
// IkResult::cost includes P. The penalty is left evaluated at the returned q.
template <class S, class D, class Penalty, std::enable_if_t<!std::is_same_v<Penalty, IkOptionsTpl<S>>, int> = 0>
IkResultTpl<S> ik(const ModelTpl<S>& model, DataTpl<S>& data, const IkTargetTpl<S>* targets, std::size_t count,
                  const Eigen::MatrixBase<D>& q_inout, const IkOptionsTpl<S>& options, Penalty& penalty) {
  return detail::ik_solve(model, data, targets, count, q_inout, options, &penalty);
}

// ik over a contiguous range of targets: std::vector, std::array, a C array (anything whose
// std::data is a const IkTargetTpl<S>*).
template <class S, class Targets, class D, std::enable_if_t<detail::is_target_range<Targets, S>::value, int> = 0>
IkResultTpl<S> ik(const ModelTpl<S>& model, DataTpl<S>& data, const Targets& targets, const Eigen::MatrixBase<D>& q_inout,
                  const IkOptionsTpl<S>& options = {}) {
  return ik(model, data, static_cast<const IkTargetTpl<S>*>(std::data(targets)), std::size_t(std::size(targets)), q_inout,
            options);
}

// ik over a braced list of targets, e.g. ik(model, data, {{frame, position, weight}}, q).
template <class S, class D>
IkResultTpl<S> ik(const ModelTpl<S>& model, DataTpl<S>& data, std::initializer_list<IkTargetTpl<S>> targets,
                  const Eigen::MatrixBase<D>& q_inout, const IkOptionsTpl<S>& options = {}) {
  return ik(model, data, targets.begin(), targets.size(), q_inout, options);
}

using IkTarget = IkTargetTpl<double>;
using IkOptions = IkOptionsTpl<double>;
using IkResult = IkResultTpl<double>;
using IkCost = IkCostTpl<double>;

}  // namespace lego::kinematics
