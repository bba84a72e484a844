#pragma once
// Adam (Kingma & Ba) exactly as torch.optim.Adam with its defaults (no weight decay, no amsgrad,
// maximize = False), step t = 1, 2, ...:
//   m ← β1 m + (1 − β1) g,   v ← β2 v + (1 − β2) g²,
//   p ← p − (lr / (1 − β1^t)) · m / (√v / √(1 − β2^t) + eps)
// (torch applies the bias corrections this way, eps outside the corrected square root).
#include <cmath>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/types.hpp"

namespace lego::nn {

template <class Scalar>
struct AdamOptionsTpl {
  Scalar lr = Scalar(1e-3);
  Scalar beta1 = Scalar(0.9);
  Scalar beta2 = Scalar(0.999);
  Scalar eps = Scalar(1e-8);
};

template <class Scalar>
class AdamTpl {
 public:
  using Options = AdamOptionsTpl<Scalar>;

  // Zero moments for `size` parameters.
  explicit AdamTpl(Eigen::Index size, const Options& options = Options())
      : options_(options), m_(VectorX<Scalar>::Zero(size)), v_(VectorX<Scalar>::Zero(size)) {
    require(options.lr > 0 && options.eps > 0, "Adam: lr and eps must be positive");
    require(options.beta1 >= 0 && options.beta1 < 1 && options.beta2 >= 0 && options.beta2 < 1,
            "Adam: betas must be in [0, 1)");
  }

  // One Adam update of params with the gradient grad (both of the size given at construction).
  void step(Eigen::Ref<VectorX<Scalar>> params, const Eigen::Ref<const VectorX<Scalar>>& grad) {
    require(params.size() == m_.size() && grad.size() == m_.size(), "Adam::step: size mismatch");
    ++t_;
    const Scalar b1 = options_.beta1, b2 = options_.beta2;
    // β^t as Python's float power (torch computes the corrections in Python floats).
    const Scalar bias1 = Scalar(1) - Scalar(std::pow(double(b1), double(t_)));
    const Scalar bias2_sqrt = Scalar(std::sqrt(1.0 - std::pow(double(b2), double(t_))));
    const Scalar step_size = options_.lr / bias1;
    m_.array() = b1 * m_.array() + (Scalar(1) - b1) * grad.array();
    v_.array() = b2 * v_.array() + (Scalar(1) - b2) * grad.array().square();
    params.array() -= step_size * m_.array() / (v_.array().sqrt() / bias2_sqrt + options_.eps);
  }

  // Number of steps taken.
  long steps() const { return t_; }
  const Options& options() const { return options_; }
  const VectorX<Scalar>& first_moment() const { return m_; }
  const VectorX<Scalar>& second_moment() const { return v_; }

 private:
  Options options_;
  VectorX<Scalar> m_, v_;
  long t_ = 0;
};

using AdamOptions = AdamOptionsTpl<double>;
using Adam = AdamTpl<double>;

}  // namespace lego::nn
