#pragma once
// CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016) for minimisation over a box, with
// the tutorial's default strategy parameters: λ = 4 + ⌊3 ln d⌋, μ = ⌊λ/2⌋ log-weights, cumulation
// c_c, c_σ, rank-one c_1 and rank-μ c_μ learning rates, damping d_σ, and the h_σ stall of the
// rank-one path. Box: a sample outside the box is redrawn (up to max_redraws times), then projected
// onto it; the update uses the projected point (what was evaluated). A failed evaluation (+∞) ranks
// last. The same ask/tell shape as VooTpl, so any objective that VOO searches, CMA-ES searches.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "lego/core/error.hpp"
#include "lego/core/rng.hpp"
#include "lego/core/types.hpp"
#include "lego/opt/box.hpp"
#include "lego/opt/search.hpp"

namespace lego::opt {

struct CmaEsOptions {
  int population = 0;         // λ; 0 = 4 + ⌊3 ln d⌋ (the tutorial's default)
  double sigma0 = 0.3;        // initial step, as a fraction of the box's widest side
  int evaluations = 46;       // minimize_cmaes(): the budget; the last generation may be partial
  int max_redraws = 100;      // redraws of a sample outside the box before projecting it
  int threads = 1;            // minimize_cmaes(): evaluation threads; never changes the result

  // Throws InvalidArgument naming the first option out of range.
  void validate() const {
    require(population == 0 || population >= 2, "CmaEsOptions: population must be 0 (default) or >= 2");
    require(sigma0 > 0 && std::isfinite(sigma0), "CmaEsOptions: sigma0 must be finite and > 0");
    require(evaluations >= 1, "CmaEsOptions: evaluations must be >= 1");
    require(max_redraws >= 0, "CmaEsOptions: max_redraws must be >= 0");
    require(threads >= 1, "CmaEsOptions: threads must be >= 1");
  }
};

// The state of one CMA-ES run: mean, step size, covariance, evolution paths. Draws come only from the
// Rng passed to ask().
template <class Scalar>
class CmaEsTpl {
 public:
  using Vector = VectorX<Scalar>;
  using Matrix = MatrixX<Scalar>;

  // A run over `box` from `mean` (default: the box's centre). Throws InvalidArgument for bad options
  // or a mean of the wrong size.
  CmaEsTpl(BoxTpl<Scalar> box, CmaEsOptions options, Vector mean = {})
      : box_(std::move(box)), opt_((options.validate(), options)), n_(box_.dim()) {
    using std::log;
    using std::sqrt;
    mean_ = mean.size() ? std::move(mean) : Vector((box_.lower() + box_.upper()) / Scalar(2));
    require(mean_.size() == n_, "CmaEsTpl: the mean must have the box's dimension");
    const Scalar n = Scalar(n_);
    lambda_ = opt_.population > 0 ? opt_.population : 4 + int(std::floor(3 * std::log(double(n_))));
    mu_ = lambda_ / 2;
    weights_.resize(mu_);
    for (int i = 0; i < mu_; ++i) weights_(i) = log(Scalar(lambda_ + 1) / 2) - log(Scalar(i + 1));
    weights_ /= weights_.sum();
    mueff_ = Scalar(1) / weights_.squaredNorm();
    cc_ = (4 + mueff_ / n) / (n + 4 + 2 * mueff_ / n);
    cs_ = (mueff_ + 2) / (n + mueff_ + 5);
    c1_ = 2 / ((n + Scalar(1.3)) * (n + Scalar(1.3)) + mueff_);
    cmu_ = std::min(Scalar(1) - c1_, 2 * (mueff_ - 2 + 1 / mueff_) / ((n + 2) * (n + 2) + mueff_));
    damps_ = 1 + 2 * std::max(Scalar(0), sqrt((mueff_ - 1) / (n + 1)) - 1) + cs_;
    chi_n_ = sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
    sigma_ = Scalar(opt_.sigma0) * (box_.upper() - box_.lower()).maxCoeff();
    C_ = Matrix::Identity(n_, n_);
    B_ = Matrix::Identity(n_, n_);
    D_ = Vector::Ones(n_);
    pc_ = ps_ = Vector::Zero(n_);
    X_.resize(n_, lambda_);
    Y_.resize(n_, lambda_);
    z_.resize(n_);
  }

  int population() const { return lambda_; }
  const Vector& mean() const { return mean_; }
  Scalar sigma() const { return sigma_; }
  const Matrix& covariance() const { return C_; }
  int generation() const { return generation_; }
  // The last generation ask() drew.
  const Matrix& last_generation() const { return X_; }

  // Draws one generation: the columns of a d × λ matrix valid until the next ask().
  const Matrix& ask(Rng& rng) {
    require(!asked_, "CmaEsTpl::ask: the previous generation has not been told");
    for (int k = 0; k < lambda_; ++k) {
      for (int r = 0;; ++r) {
        for (Eigen::Index i = 0; i < n_; ++i) z_(i) = Scalar(rng.normal());
        X_.col(k) = mean_ + sigma_ * (B_ * D_.cwiseProduct(z_));
        if (box_.contains(X_.col(k)) || r >= opt_.max_redraws) break;
      }
      X_.col(k) = X_.col(k).cwiseMax(box_.lower()).cwiseMin(box_.upper());
    }
    asked_ = true;
    return X_;
  }

  // The values of the last generation's columns (NaN and ±∞ rank last): the tutorial's update.
  void tell(const Eigen::Ref<const Vector>& values) {
    require(asked_ && values.size() == lambda_, "CmaEsTpl::tell: expected one value per column of the last ask()");
    using std::exp;
    using std::sqrt;
    std::vector<int> order(static_cast<std::size_t>(lambda_));
    std::iota(order.begin(), order.end(), 0);
    auto key = [&](int k) { return std::isfinite(values(k)) ? values(k) : std::numeric_limits<Scalar>::infinity(); };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
    const Vector old = mean_;
    mean_.setZero();
    for (int i = 0; i < mu_; ++i) mean_ += weights_(i) * X_.col(order[std::size_t(i)]);
    const Vector step = (mean_ - old) / sigma_;
    // C^{-1/2} step = B D^{-1} Bᵀ step
    ps_ = (1 - cs_) * ps_ + sqrt(cs_ * (2 - cs_) * mueff_) * (B_ * (B_.transpose() * step).cwiseQuotient(D_));
    ++generation_;
    const Scalar ps_norm = ps_.norm() / sqrt(1 - std::pow(1 - cs_, Scalar(2 * generation_)));
    const bool hsig = ps_norm < (Scalar(1.4) + 2 / (Scalar(n_) + 1)) * chi_n_;
    pc_ = (1 - cc_) * pc_ + (hsig ? sqrt(cc_ * (2 - cc_) * mueff_) : Scalar(0)) * step;
    for (int i = 0; i < mu_; ++i) Y_.col(i) = (X_.col(order[std::size_t(i)]) - old) / sigma_;
    const Matrix rank_mu = Y_.leftCols(mu_) * weights_.asDiagonal() * Y_.leftCols(mu_).transpose();
    C_ = (1 - c1_ - cmu_) * C_ + c1_ * (pc_ * pc_.transpose() + (hsig ? Scalar(0) : cc_ * (2 - cc_)) * C_) + cmu_ * rank_mu;
    sigma_ *= exp((cs_ / damps_) * (ps_.norm() / chi_n_ - 1));
    // C = B D² Bᵀ, kept symmetric; eigenvalues floored so that a degenerate generation cannot stall.
    C_ = (C_ + C_.transpose()) / Scalar(2);
    const Eigen::SelfAdjointEigenSolver<Matrix> eig(C_);
    B_ = eig.eigenvectors();
    D_ = eig.eigenvalues().cwiseMax(Scalar(1e-20)).cwiseSqrt();
    asked_ = false;
  }

 private:
  BoxTpl<Scalar> box_;
  CmaEsOptions opt_;
  Eigen::Index n_;
  int lambda_ = 0, mu_ = 0, generation_ = 0;
  bool asked_ = false;
  Vector weights_, mean_, pc_, ps_, D_, z_;
  Scalar mueff_, cc_, cs_, c1_, cmu_, damps_, chi_n_, sigma_;
  Matrix C_, B_, X_, Y_;
};

using CmaEs = CmaEsTpl<double>;

// Minimises f over `box` with CMA-ES from the box's centre: generations of λ evaluated with
// options.threads threads (evaluate_batch) until options.evaluations (the last generation is cut to
// the budget and not told). f as for minimize() (VOO); the result is bit-identical for every thread
// count.
template <class Scalar, class F>
SearchResultTpl<Scalar> minimize_cmaes(F&& f, const BoxTpl<Scalar>& box, const CmaEsOptions& options, Rng& rng) {
  CmaEsTpl<Scalar> es(box, options);
  SearchResultTpl<Scalar> r;
  const Eigen::Index budget = options.evaluations, d = box.dim();
  r.points.resize(d, budget);
  r.values.resize(budget);
  r.best_so_far.resize(budget);
  VectorX<Scalar> values(es.population());
  for (Eigen::Index done = 0; done < budget;) {
    const MatrixX<Scalar>& X = es.ask(rng);
    const Eigen::Index k = std::min<Eigen::Index>(X.cols(), budget - done);
    detail::evaluate_recording<Scalar>(f, X.leftCols(k), options.threads, done, values.head(k), r.first_failure);
    detail::record_batch(r, done, X, values, k);
    if (k == X.cols()) es.tell(values);
  }
  if (r.best_index >= 0) r.best_point = r.points.col(r.best_index);
  return r;
}

}  // namespace lego::opt

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_CMAES_INSTANCES(prefix) prefix template class opt::CmaEsTpl<double>;
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_CMAES_INSTANCES(extern)
}  // namespace lego
#endif
