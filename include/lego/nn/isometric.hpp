#pragma once
// The relaxed distortion measure of a decoder g (Lee et al., "Regularized Autoencoders for Isometric
// Representation Learning", IRVAE), with the exact decoder Jacobian instead of IRVAE's one-direction
// Hutchinson estimate (the latent size m is 2 or 3, so the m tangent columns are cheap), and its exact
// gradient with respect to every decoder parameter and to the latent points.
//
//   G_b = J_bᵀ J_b,  J_b = ∂g/∂z (z_b),   T1_b = Tr G_b = ‖J_b‖²_F,   T2_b = Tr G_b² = ‖G_b‖²_F
//   L_iso = E2 / E1²,   E1 = (1/n) Σ_b T1_b,   E2 = (1/n) Σ_b T2_b          (minimum 1/m at G = c I)
//
// Derivation of the gradient (written out because it goes through tanh″).
// Layers l = 0..L−1: a_l = W_l h_l + b_l, h_{l+1} = σ(a_l) with σ = tanh for l < L−1, h_L = a_{L−1}
// (linear output), h_0 = z. Forward-mode tangents H_l = ∂h_l/∂z (width_l × m): H_0 = I,
//   A_l = W_l H_l,   H_{l+1} = diag(σ′(a_l)) A_l  (hidden),   J = A_{L−1}.
// Each batch sample b thus carries 1 primal column and m tangent columns; all n(1+m) columns go
// through each layer as one matrix product X_{l+1} = W_l X_l (bias on the primal columns only).
// Loss adjoint: ∂L/∂T2_b = 1/(n E1²), ∂L/∂T1_b = −2 E2/(n E1³), ∂T1/∂J = 2J, ∂T2/∂J = 4 J G, so
//   J̄_b = (4 / (n E1²)) · J_b (G_b − (E2/E1) I).
// Reverse through layer l with adjoints h̄_{l+1} (primal) and H̄_{l+1} (tangent):
//   output layer (l = L−1): Ā = J̄, ā = 0 (the output value does not enter L_iso).
//   hidden layer, s = σ′(a_l) = 1 − h², σ″(a_l) = −2 h s:
//     Ā_l = s ⊙ H̄_{l+1}                     (per tangent column)
//     s̄   = Σ_k H̄_{l+1,k} ⊙ A_{l,k}        (how the tangents depend on σ′)
//     ā_l = s ⊙ h̄_{l+1} + σ″(a_l) ⊙ s̄ = s ⊙ (h̄_{l+1} − 2 h ⊙ s̄)
//   then with Ȳ_l = [ā_l | Ā_l] and X_l = [h_l | H_l]:
//     W̄_l += Ȳ_l X_lᵀ,   b̄_l += Σ_b ā_{l,b},   [h̄_l | H̄_l] = W_lᵀ Ȳ_l,
//   and z̄ = h̄_0 (H_0 = I is constant). Checked against finite differences and torch.autograd.
//
// Latent augmentation (paper App. D, docs/latent.md; matched to IRVAE's relaxed_distortion_measure): a uniform
// random permutation π of the batch (torch.randperm) and α_b ~ U[−η, 1 + η) per sample, η = 0.2,
//   z_aug,b = α_b z_b + (1 − α_b) z_π(b).
// In IRVAE the encoder output is not detached, so the L_iso gradient flows through z_aug into the
// encoder; lego does the same (LatentAugmentationTpl::scatter_gradient maps z̄_aug back onto z).
#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include <Eigen/Eigenvalues>

#include "lego/core/error.hpp"
#include "lego/core/rng.hpp"
#include "lego/core/scalar.hpp"
#include "lego/nn/mlp.hpp"

namespace lego::nn {

// Buffers of isometric_loss() for a decoder MlpTpl<Scalar, Widths...> and up to max_batch latent points.
template <class Scalar, int... Widths>
struct IsometricDataTpl {
  using Net = MlpTpl<Scalar, Widths...>;
  static constexpr int kLatent = Net::kIn;

  explicit IsometricDataTpl(Eigen::Index max_batch_)
      : max_batch(max_batch_), dz(kLatent, max_batch_), tr_g(max_batch_), tr_g2(max_batch_) {
    require(max_batch_ > 0, "IsometricData: max_batch must be positive");
    const Eigen::Index cols = max_batch_ * (1 + kLatent);
    std::apply([&](auto&... m) { (m.setZero(m.RowsAtCompileTime, cols), ...); }, x);
    std::apply([&](auto&... m) { (m.setZero(m.RowsAtCompileTime, cols), ...); }, xbar);
    std::apply([&](auto&... m) { (m.setZero(m.RowsAtCompileTime, max_batch_ * kLatent), ...); }, a);
    dz.setZero();
  }

  Eigen::Index max_batch;
  Eigen::Index batch = 0;
  // x<l> = [h_l | H_l]: n primal columns, then sample b's m tangent columns at n + b·m.
  std::tuple<Eigen::Matrix<Scalar, Widths, Eigen::Dynamic>...> x;
  // a<l+1> = A_l = W_l H_l, the tangents before the σ′ scaling (hidden layers only).
  std::tuple<Eigen::Matrix<Scalar, Widths, Eigen::Dynamic>...> a;
  // xbar<l> = adjoints of x<l>.
  std::tuple<Eigen::Matrix<Scalar, Widths, Eigen::Dynamic>...> xbar;
  // weight · ∂L_iso/∂z of the last call with a gradient (kLatent × batch).
  Eigen::Matrix<Scalar, kLatent, Eigen::Dynamic> dz;
  // Tr G and Tr G² per latent point of the last call.
  VectorX<Scalar> tr_g, tr_g2;
};

namespace detail {

template <int L, class Scalar, int... W>
void iso_forward(const MlpTpl<Scalar, W...>& net, IsometricDataTpl<Scalar, W...>& d) {
  using Net = MlpTpl<Scalar, W...>;
  constexpr int m = Net::kIn;
  const Eigen::Index n = d.batch;
  if constexpr (L + 1 < Net::kLayers) {
    auto& out = std::get<L + 1>(d.x);
    auto& tangent = std::get<L + 1>(d.a);
    mul<Scalar>(out.leftCols(n * (1 + m)), net.template weight<L>(), std::get<L>(d.x).leftCols(n * (1 + m)));
    out.leftCols(n).colwise() += net.template bias<L>();
    tanh_in_place(out.leftCols(n));
    tangent.leftCols(n * m) = out.middleCols(n, n * m);
    for (Eigen::Index b = 0; b < n; ++b)
      for (int k = 0; k < m; ++k)
        out.col(n + b * m + k).array() *= Scalar(1) - out.col(b).array().square();
    iso_forward<L + 1>(net, d);
  } else {
    // Output layer: only the tangent columns (J) are needed.
    mul<Scalar>(std::get<L + 1>(d.x).middleCols(n, n * m), net.template weight<L>(), std::get<L>(d.x).middleCols(n, n * m));
  }
}

template <int L, class Scalar, int... W>
void iso_backward(const MlpTpl<Scalar, W...>& net, IsometricDataTpl<Scalar, W...>& d, Scalar* grad,
                  bool want_dz) {
  using Net = MlpTpl<Scalar, W...>;
  constexpr int m = Net::kIn;
  const Eigen::Index n = d.batch;
  auto& ybar = std::get<L + 1>(d.xbar);
  const auto& xin = std::get<L>(d.x);
  if constexpr (L + 1 < Net::kLayers) {
    // Hidden layer: turn [h̄ | H̄] of its output into [ā | Ā] in place (derivation in the file comment).
    const auto& h = std::get<L + 1>(d.x);
    const auto& tangent = std::get<L + 1>(d.a);
    for (Eigen::Index b = 0; b < n; ++b) {
      const Eigen::Array<Scalar, Net::kWidths[L + 1], 1> s = Scalar(1) - h.col(b).array().square();
      Eigen::Array<Scalar, Net::kWidths[L + 1], 1> sbar = ybar.col(n + b * m).array() * tangent.col(b * m).array();
      for (int k = 1; k < m; ++k) sbar += ybar.col(n + b * m + k).array() * tangent.col(b * m + k).array();
      for (int k = 0; k < m; ++k) ybar.col(n + b * m + k).array() *= s;
      ybar.col(b).array() = s * (ybar.col(b).array() - Scalar(2) * h.col(b).array() * sbar);
    }
    add_mul_nt<Scalar>(Net::template weight_in<L>(grad), ybar.leftCols(n * (1 + m)), xin.leftCols(n * (1 + m)));
    Net::template bias_in<L>(grad) += ybar.leftCols(n).rowwise().sum();
  } else {
    add_mul_nt<Scalar>(Net::template weight_in<L>(grad), ybar.middleCols(n, n * m), xin.middleCols(n, n * m));
    ybar.leftCols(n).setZero();  // ā of the output layer is 0: its value does not enter L_iso
  }
  if constexpr (L > 0) {
    auto& below = std::get<L>(d.xbar);
    if constexpr (L + 1 < Net::kLayers) {
      mul_tn<Scalar>(below.leftCols(n * (1 + m)), net.template weight<L>(), ybar.leftCols(n * (1 + m)));
    } else {  // the output layer's primal adjoint is zero: skip its product
      mul_tn<Scalar>(below.middleCols(n, n * m), net.template weight<L>(), ybar.middleCols(n, n * m));
      below.leftCols(n).setZero();
    }
    iso_backward<L - 1>(net, d, grad, want_dz);
  } else if (want_dz) {
    mul_tn<Scalar>(d.dz.leftCols(n), net.template weight<0>(), ybar.leftCols(n));
  }
}

}  // namespace detail

namespace detail {

// isometric_loss / isometric_loss_and_gradient; grad == nullptr skips the backward pass.
template <class Scalar, int... W, class Derived>
Scalar isometric_impl(const MlpTpl<Scalar, W...>& decoder, IsometricDataTpl<Scalar, W...>& d,
                      const Eigen::MatrixBase<Derived>& Z, Scalar weight, Scalar* grad, bool want_dz) {
  using Net = MlpTpl<Scalar, W...>;
  constexpr int m = Net::kIn;
  require(Z.rows() == m, "isometric_loss: Z must have kLatent rows");
  require(Z.cols() >= 1 && Z.cols() <= d.max_batch, "isometric_loss: batch size must be in [1, max_batch]");
  const Eigen::Index n = Z.cols();
  d.batch = n;
  auto& x0 = std::get<0>(d.x);
  x0.leftCols(n) = Z;
  for (Eigen::Index b = 0; b < n; ++b) x0.middleCols(n + b * m, m).setIdentity();
  iso_forward<0>(decoder, d);

  const auto& jac = std::get<Net::kLayers>(d.x);
  Scalar e1 = 0, e2 = 0;
  for (Eigen::Index b = 0; b < n; ++b) {
    Eigen::Matrix<Scalar, m, m> g;
    g.noalias() = jac.middleCols(n + b * m, m).transpose() * jac.middleCols(n + b * m, m);
    d.tr_g[b] = g.trace();
    d.tr_g2[b] = g.squaredNorm();
    e1 += d.tr_g[b];
    e2 += d.tr_g2[b];
  }
  e1 /= Scalar(n);
  e2 /= Scalar(n);
  if (!(e1 > 0) || !std::isfinite(e2))
    throw InvalidArgument("isometric_loss: the decoder Jacobian vanishes (or is not finite) at every latent point");
  const Scalar loss = e2 / (e1 * e1);
  if (grad == nullptr) return loss;

  auto& jbar = std::get<Net::kLayers>(d.xbar);
  const Scalar c = weight * Scalar(4) / (Scalar(n) * e1 * e1);
  for (Eigen::Index b = 0; b < n; ++b) {
    Eigen::Matrix<Scalar, m, m> g;
    g.noalias() = jac.middleCols(n + b * m, m).transpose() * jac.middleCols(n + b * m, m);
    g.diagonal().array() -= e2 / e1;
    jbar.middleCols(n + b * m, m).noalias() = c * jac.middleCols(n + b * m, m) * g;
  }
  iso_backward<Net::kLayers - 1>(decoder, d, grad, want_dz);
  return loss;
}

}  // namespace detail

// L_iso = E[Tr G²] / E[Tr G]² of the decoder at the columns of Z (kLatent × n, 1 ≤ n ≤ max_batch).
// Throws InvalidArgument if the Jacobian vanishes at every point (L_iso is then undefined).
template <class Scalar, int... W, class Derived>
Scalar isometric_loss(const MlpTpl<Scalar, W...>& decoder, IsometricDataTpl<Scalar, W...>& d,
                      const Eigen::MatrixBase<Derived>& Z) {
  return detail::isometric_impl(decoder, d, Z, Scalar(1), static_cast<Scalar*>(nullptr), false);
}

// As isometric_loss, and adds weight · ∂L_iso/∂params to grad (size kNumParams); with want_dz, also
// leaves weight · ∂L_iso/∂Z in d.dz (kLatent × n).
template <class Scalar, int... W, class Derived>
Scalar isometric_loss_and_gradient(const MlpTpl<Scalar, W...>& decoder, IsometricDataTpl<Scalar, W...>& d,
                                   const Eigen::MatrixBase<Derived>& Z, typename MlpTpl<Scalar, W...>::value_type weight,
                                   Eigen::Ref<typename MlpTpl<Scalar, W...>::ParamVector> grad,
                                   bool want_dz = true) {
  require(grad.size() == MlpTpl<Scalar, W...>::kNumParams, "isometric_loss_and_gradient: grad must have kNumParams");
  return detail::isometric_impl(decoder, d, Z, weight, grad.data(), want_dz);
}

// A random pairing and mixing coefficients for a batch (IRVAE's augmentation, file comment).
template <class Scalar>
struct LatentAugmentationTpl {
  explicit LatentAugmentationTpl(Eigen::Index max_batch = 0) {
    partner.reserve(std::size_t(max_batch));
    alpha.reserve(std::size_t(max_batch));
  }

  // Draws π (Fisher–Yates from the identity, i = n−1 … 1 swapping with rng.below(i + 1)), then
  // α_0 … α_{n−1} ~ U[−eta, 1 + eta), in that order.
  void draw(Rng& rng, Eigen::Index n, Scalar eta = Scalar(0.2)) {
    require(n >= 1, "LatentAugmentation: n must be positive");
    partner.resize(std::size_t(n));
    alpha.resize(std::size_t(n));
    for (Eigen::Index i = 0; i < n; ++i) partner[std::size_t(i)] = i;
    for (Eigen::Index i = n - 1; i > 0; --i)
      std::swap(partner[std::size_t(i)], partner[std::size_t(rng.below(std::uint64_t(i + 1)))]);
    for (auto& a : alpha) a = Scalar(rng.uniform(-double(eta), 1.0 + double(eta)));
  }
  Eigen::Index size() const { return Eigen::Index(partner.size()); }

  // Zaug.col(b) = α_b Z.col(b) + (1 − α_b) Z.col(π(b)); Zaug must already have Z's size.
  template <class DZ, class DA>
  void apply(const Eigen::MatrixBase<DZ>& Z, const Eigen::MatrixBase<DA>& Zaug_) const {
    auto& Zaug = const_cast<Eigen::MatrixBase<DA>&>(Zaug_);
    require(Z.cols() == size() && Zaug.cols() == size() && Zaug.rows() == Z.rows(),
            "LatentAugmentation::apply: sizes do not match the drawn batch");
    for (Eigen::Index b = 0; b < size(); ++b) {
      const Scalar a = alpha[std::size_t(b)];
      Zaug.col(b) = a * Z.col(b) + (Scalar(1) - a) * Z.col(partner[std::size_t(b)]);
    }
  }
  // The chain rule of apply(): dZ.col(b) += α_b dZaug.col(b), dZ.col(π(b)) += (1 − α_b) dZaug.col(b).
  template <class DA, class DZ>
  void scatter_gradient(const Eigen::MatrixBase<DA>& dZaug, const Eigen::MatrixBase<DZ>& dZ_) const {
    auto& dZ = const_cast<Eigen::MatrixBase<DZ>&>(dZ_);
    require(dZaug.cols() == size() && dZ.cols() == size(), "LatentAugmentation::scatter_gradient: sizes");
    for (Eigen::Index b = 0; b < size(); ++b) {
      const Scalar a = alpha[std::size_t(b)];
      dZ.col(b) += a * dZaug.col(b);
      dZ.col(partner[std::size_t(b)]) += (Scalar(1) - a) * dZaug.col(b);
    }
  }

  std::vector<Eigen::Index> partner;  // π(b)
  std::vector<Scalar> alpha;          // α_b
};

// The pullback metric G = JᵀJ of the decoder at one latent point z.
template <class Scalar, int... W, class Derived>
Eigen::Matrix<Scalar, MlpTpl<Scalar, W...>::kIn, MlpTpl<Scalar, W...>::kIn> pullback_metric(
    const MlpTpl<Scalar, W...>& decoder, const Eigen::MatrixBase<Derived>& z) {
  const auto jac = decoder.input_jacobian(z);  // a concrete matrix, not an expression
  Eigen::Matrix<Scalar, MlpTpl<Scalar, W...>::kIn, MlpTpl<Scalar, W...>::kIn> g;
  g.noalias() = jac.transpose() * jac;
  return g;
}

// λ_max / λ_min of a symmetric positive semi-definite G (+∞ when G is singular).
template <class Derived>
typename Derived::Scalar condition_number(const Eigen::MatrixBase<Derived>& G) {
  using Scalar = typename Derived::Scalar;
  using Matrix = Eigen::Matrix<Scalar, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime>;
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(G, Eigen::EigenvaluesOnly);
  const Scalar lo = eig.eigenvalues().minCoeff(), hi = eig.eigenvalues().maxCoeff();
  if (!(lo > ScalarTraits<Scalar>::epsilon() * hi)) return ScalarTraits<Scalar>::infinity();
  return hi / lo;
}

}  // namespace lego::nn
