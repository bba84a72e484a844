#pragma once
// Self-collision as a soft constraint of kinematics::ik: every checked capsule pair closer than a
// margin m adds ½ w (m − d)² to the IK cost, its gradient and Gauss–Newton term (w ∇d ∇dᵀ) to the
// damped least-squares step.
//
// Why a penalty and not a hard constraint: the IK step is a box-constrained least squares whose
// Levenberg–Marquardt acceptance (a step is kept only if it lowers the cost) then also guards the
// margin, warm starts carry over unchanged, and a pose the targets pull into collision degrades
// gracefully instead of making the step infeasible. With the margin above zero and w large against
// the targets' unit weights, the residual (m − d) that the targets can buy stays below m, so pairs end
// apart; what remains is counted, not hidden (retarget/, the objective's collision term).
#include "lego/geometry/self_collision.hpp"

namespace lego::geometry {

template <class S>
class CollisionPenaltyTpl {
 public:
  // For pairs of `cmodel`, state in `cdata`; margin m ≥ 0 and weight w > 0 in the model's units
  // (w per squared length, against the IK targets' weights). Throws InvalidArgument for bad values.
  CollisionPenaltyTpl(const CollisionModelTpl<S>& cmodel, CollisionDataTpl<S>& cdata, S margin, S weight)
      : cmodel_(&cmodel), cdata_(&cdata), margin_(margin), weight_(weight), row_(VectorX<S>::Zero(cmodel.num_joints())) {
    require(lego::is_finite(margin) && margin >= S(0), "CollisionPenalty: margin must be finite and >= 0");
    require(lego::is_finite(weight) && weight > S(0), "CollisionPenalty: weight must be finite and > 0");
  }

  // ½ w Σ (m − d)² over the pairs closer than m, at the configuration fk() last evaluated.
  S cost(const kinematics::ModelTpl<S>& model, const kinematics::DataTpl<S>& data) {
    (void)model;
    detail::self_collision_unchecked(*cmodel_, data, *cdata_, margin_);
    S sum(0);
    for (int k : cdata_->near) {
      const S r = margin_ - cdata_->distance[std::size_t(k)].distance;
      sum += r * r;
    }
    return S(0.5) * weight_ * sum;
  }

  // The penalty's terms of the damped least-squares step at the state of the last cost().
  void accumulate(const kinematics::ModelTpl<S>& model, const kinematics::DataTpl<S>& data, MatrixX<S>* H, VectorX<S>& g) {
    const int n = model.num_joints();
    for (int k : cdata_->near) {
      detail::pair_distance_gradient_unchecked(model, data, *cmodel_, *cdata_, k, row_);
      const S r = margin_ - cdata_->distance[std::size_t(k)].distance;
      // Descent direction of the cost: −w r ∇r = w r ∇d (r = m − d).
      g += (weight_ * r) * row_;
      if (!H) continue;
      for (int b = 0; b < n; ++b) {
        if (row_[b] == S(0)) continue;
        for (int a = 0; a <= b; ++a) (*H)(a, b) += weight_ * row_[a] * row_[b];
      }
    }
  }

  S margin() const { return margin_; }
  S weight() const { return weight_; }

 private:
  const CollisionModelTpl<S>* cmodel_;
  CollisionDataTpl<S>* cdata_;
  S margin_, weight_;
  VectorX<S> row_;
};
using CollisionPenalty = CollisionPenaltyTpl<double>;

}  // namespace lego::geometry
