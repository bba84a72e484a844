#pragma once
// Voronoi Optimistic Optimization (Kim et al. 2020) for minimisation over a box, with the sampling
// scheme of the LEGO paper (App. E):
//   n_init uniform samples, then one candidate per iteration: with probability p_global a uniform
//   sample of the box, otherwise a sample in the best point's Voronoi cell: uniform candidates of the
//   box for the first n_switch tries, then a Gaussian at the best point b with σ = σ_c·sqrt(r/d),
//   r = squared distance from b to its nearest neighbour; the first accepted candidate is taken,
//   and after max_inner_tries the candidate closest to acceptance.
//
// Choices (documented in the contracts below):
//  - Acceptance: VooAcceptance::exact_voronoi (default) is Kim et al.'s test (c strictly nearer to b
//    than to every other point); VooAcceptance::paper_radius reads the LEGO paper literally,
//    ‖c − b‖ < r with r the squared distance (pipeline/protocol.hpp asks for it). σ uses the same r.
//  - Gaussian samples are truncated to the box by per-coordinate rejection (sample_truncated_gaussian),
//    which is the exact truncated Gaussian, never hangs, and does not pile mass on the faces as
//    clipping would.
//  - Batches: ask(rng, k) draws k candidates one after another by the rule above; candidates already
//    drawn but not yet told count as points of the geometry (nearest neighbour, Voronoi cells), not for
//    the best (they have no value). k = 1 is exactly the paper's sequential algorithm.
//  - Ties for the best go to the earliest point; with no finite value yet, candidates are global.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/rng.hpp"
#include "lego/core/types.hpp"
#include "lego/opt/batch_evaluate.hpp"
#include "lego/opt/box.hpp"
#include "lego/opt/search.hpp"

namespace lego::opt {

// How a local candidate c is accepted into the best point b's cell.
enum class VooAcceptance {
  paper_radius,   // ‖c − b‖ < r, r = squared nearest-neighbour distance of b (the paper, App. E, as written)
  exact_voronoi,  // ‖c − b‖ < ‖c − x‖ for every other point x (Kim et al.'s VOO)
};

// Where an evaluated point came from.
enum class VooSampleKind : std::uint8_t {
  initial,         // one of the n_init uniform samples
  global,          // a uniform sample taken with probability p_global
  local_uniform,   // an accepted uniform candidate (within the first n_switch tries)
  local_gaussian,  // an accepted Gaussian candidate
  local_fallback,  // none accepted in max_inner_tries: the candidate closest to acceptance
};

// Defaults: Kim et al.'s Voronoi acceptance with the sampling constants of the LEGO paper's App. E
// (they suit boxes of a few dimensions); pipeline::paper_voo_options() is the paper's full setting.
struct VooOptions {
  int n_init = 16;           // initial uniform samples (>= 2: the geometry needs two points)
  int iterations = 30;       // evaluations after the initial design (the paper's T); minimize() only
  double p_global = 0.55;    // probability of a global uniform sample, in [0, 1]
  double sigma_c = 0.6;      // Gaussian coefficient, >= 0
  int n_switch = 20;         // uniform tries before switching to the Gaussian, >= 0
  int max_inner_tries = 500; // tries per local sample (uniform + Gaussian), >= 1
  VooAcceptance acceptance = VooAcceptance::exact_voronoi;
  int batch_size = 1;        // candidates per ask() after the initial design; 1 = the paper
  int threads = 1;           // minimize(): evaluation threads; never changes the result

  // Throws InvalidArgument naming the first option out of range.
  void validate() const {
    require(n_init >= 2, "VooOptions: n_init must be >= 2");
    require(iterations >= 0, "VooOptions: iterations must be >= 0");
    require(p_global >= 0 && p_global <= 1, "VooOptions: p_global must lie in [0, 1]");
    require(sigma_c >= 0 && std::isfinite(sigma_c), "VooOptions: sigma_c must be finite and >= 0");
    require(n_switch >= 0, "VooOptions: n_switch must be >= 0");
    require(max_inner_tries >= 1, "VooOptions: max_inner_tries must be >= 1");
    require(batch_size >= 1, "VooOptions: batch_size must be >= 1");
    require(threads >= 1, "VooOptions: threads must be >= 1");
  }
};

// Everything a VOO run evaluated, in evaluation (ask) order.
template <class Scalar>
struct VooResultTpl : SearchResultTpl<Scalar> {
  std::vector<VooSampleKind> kinds;  // n
  std::vector<int> inner_tries;      // n: tries a local sample used (0 for initial/global)
};

using VooResult = VooResultTpl<double>;

// The ask/tell state of one VOO run: all evaluated and pending points, their values, the best.
// Draws come only from the Rng passed to ask(), so a run is a function of its seed.
template <class Scalar>
class VooTpl {
 public:
  using Vector = VectorX<Scalar>;
  using Matrix = MatrixX<Scalar>;

  // A run over `box` with `options` (validated; throws InvalidArgument). Storage for
  // n_init + iterations points is reserved, so a run of that length never reallocates.
  VooTpl(BoxTpl<Scalar> box, VooOptions options)
      : box_(std::move(box)), opt_((options.validate(), options)),
        points_(box_.dim(), std::max<Eigen::Index>(capacity_hint(), 1)),
        candidate_(box_.dim()), fallback_(box_.dim()) {
    values_.reserve(points_.cols());
    best_so_far_.reserve(points_.cols());
    kinds_.reserve(points_.cols());
    tries_.reserve(points_.cols());
  }

  const BoxTpl<Scalar>& box() const { return box_; }
  const VooOptions& options() const { return opt_; }
  Eigen::Index dim() const { return box_.dim(); }
  // Points told so far.
  Eigen::Index num_evaluated() const { return Eigen::Index(values_.size()); }
  // Points asked but not yet told.
  Eigen::Index num_pending() const { return count_ - num_evaluated(); }
  // Earliest point with the smallest told finite value; -1 while there is none.
  Eigen::Index best_index() const { return best_; }
  Scalar best_value() const { return best_value_; }
  Eigen::Index failures() const { return failures_; }

  // The default size of the next batch: what is left of the initial design, else batch_size.
  Eigen::Index default_batch() const {
    return count_ < opt_.n_init ? opt_.n_init - count_ : Eigen::Index(opt_.batch_size);
  }

  // Draws k ≥ 1 candidates from rng, one after another, and returns them as the columns of a
  // d × k view valid until the next ask(). Candidates whose sequence number is < n_init are the
  // uniform initial design; later ones follow the VOO rule (see the top of this file). Throws
  // InvalidArgument if k < 1 or the previous batch has not been told.
  Eigen::Ref<const Matrix> ask(Rng& rng, Eigen::Index k) {
    require(k >= 1, "Voo::ask: k must be >= 1");
    require(num_pending() == 0, "Voo::ask: tell() the previous batch first");
    reserve_columns(count_ + k);
    const Eigen::Index first = count_;
    for (Eigen::Index j = 0; j < k; ++j) {
      if (count_ < opt_.n_init) {
        sample_uniform(box_, rng, points_.col(count_));
        kinds_.push_back(VooSampleKind::initial);
        tries_.push_back(0);
      } else {
        draw_voo_candidate(rng);
      }
      ++count_;
    }
    return points_.middleCols(first, k);
  }

  // ask() with k = default_batch().
  Eigen::Ref<const Matrix> ask(Rng& rng) { return ask(rng, default_batch()); }

  // Records the values of the last ask()'s candidates, in column order. A non-finite value
  // (NaN, ±∞: a failed evaluation) is stored as +∞ and counted in failures(). Throws
  // InvalidArgument unless values has exactly num_pending() entries.
  template <class Derived>
  void tell(const Eigen::MatrixBase<Derived>& values) {
    require(values.size() == num_pending() && values.size() > 0,
            "Voo::tell: one value per pending candidate of the last ask()");
    for (Eigen::Index i = 0; i < values.size(); ++i) {
      Scalar v = Scalar(values(i));
      if (!std::isfinite(v)) {
        v = std::numeric_limits<Scalar>::infinity();
        ++failures_;
      }
      // Strict: the earliest of equal values stays the best.
      if (v < best_value_) {
        best_value_ = v;
        best_ = num_evaluated();
      }
      values_.push_back(v);
      best_so_far_.push_back(best_value_);
    }
  }

  // A copy of everything told so far (pending candidates are left out).
  VooResultTpl<Scalar> result() const {
    const Eigen::Index n = num_evaluated();
    VooResultTpl<Scalar> r;
    r.points = points_.leftCols(n);
    r.values = Eigen::Map<const Vector>(values_.data(), n);
    r.best_so_far = Eigen::Map<const Vector>(best_so_far_.data(), n);
    r.kinds.assign(kinds_.begin(), kinds_.begin() + n);
    r.inner_tries.assign(tries_.begin(), tries_.begin() + n);
    r.best_index = best_;
    r.best_value = best_value_;
    if (best_ >= 0) r.best_point = points_.col(best_);
    r.failures = failures_;
    return r;
  }

 private:
  Eigen::Index capacity_hint() const { return Eigen::Index(opt_.n_init) + opt_.iterations; }

  // Grows the point storage geometrically (amortised; never within a run of the reserved length).
  void reserve_columns(Eigen::Index n) {
    if (n <= points_.cols()) return;
    points_.conservativeResize(Eigen::NoChange, std::max(n, 2 * points_.cols()));
  }

  // Squared distance from x to the nearest stored point other than `skip`, over columns [0, count_).
  template <class Derived>
  Scalar nearest_other_squared(const Eigen::MatrixBase<Derived>& x, Eigen::Index skip) const {
    Scalar m = std::numeric_limits<Scalar>::infinity();
    for (Eigen::Index i = 0; i < count_; ++i)
      if (i != skip) m = std::min(m, (points_.col(i) - x).squaredNorm());
    return m;
  }

  // The exact-Voronoi margin ‖c − b‖ − min_{x ≠ b} ‖c − x‖ of candidate_ (to_best = ‖c − b‖), or
  // to_best (which is ≥ closest) as soon as some point proves the margin ≥ closest ≥ 0: such a
  // candidate is neither accepted nor a better fallback, so the scan may stop, which keeps far-away
  // candidates cheap in high dimension without changing any decision.
  Scalar exact_voronoi_margin(Scalar to_best, Scalar closest) const {
    const Scalar enough = to_best - closest;  // −∞ until a fallback exists
    const Scalar enough2 = enough >= Scalar(0) ? enough * enough : Scalar(-1);
    Scalar m = std::numeric_limits<Scalar>::infinity();
    for (Eigen::Index i = 0; i < count_; ++i) {
      if (i == best_) continue;
      m = std::min(m, (points_.col(i) - candidate_).squaredNorm());
      if (m <= enough2) return to_best;
    }
    return to_best - std::sqrt(m);
  }

  // Draws the VOO candidate number count_ into points_.col(count_) and records its kind and tries.
  void draw_voo_candidate(Rng& rng) {
    const bool global = rng.uniform() < opt_.p_global;
    if (global || best_ < 0) {
      sample_uniform(box_, rng, points_.col(count_));
      kinds_.push_back(VooSampleKind::global);
      tries_.push_back(0);
      return;
    }
    // A view of storage, which does not move within this call (ask() reserved the columns).
    const Eigen::Ref<const Vector> b(points_.col(best_));
    // The paper's Voronoi radius: the *squared* distance from b to its nearest neighbour.
    const Scalar r = nearest_other_squared(b, best_);
    const Scalar sigma = Scalar(opt_.sigma_c) * std::sqrt(r / Scalar(dim()));
    Scalar closest = std::numeric_limits<Scalar>::infinity();
    for (int t = 0; t < opt_.max_inner_tries; ++t) {
      const bool uniform = t < opt_.n_switch;
      if (uniform)
        sample_uniform(box_, rng, candidate_);
      else
        sample_truncated_gaussian(box_, rng, b, sigma, candidate_);
      // margin < 0 ⇔ accepted; the fallback is the candidate of smallest margin.
      const Scalar to_best = (candidate_ - b).norm();
      const Scalar margin = opt_.acceptance == VooAcceptance::paper_radius
                                ? to_best - r
                                : exact_voronoi_margin(to_best, closest);
      if (margin < Scalar(0)) {
        points_.col(count_) = candidate_;
        kinds_.push_back(uniform ? VooSampleKind::local_uniform : VooSampleKind::local_gaussian);
        tries_.push_back(t + 1);
        return;
      }
      if (margin < closest) {
        closest = margin;
        fallback_ = candidate_;
      }
    }
    points_.col(count_) = fallback_;
    kinds_.push_back(VooSampleKind::local_fallback);
    tries_.push_back(opt_.max_inner_tries);
  }

  BoxTpl<Scalar> box_;
  VooOptions opt_;
  Matrix points_;             // d × capacity; columns [0, count_) are told or pending points
  Vector candidate_, fallback_;
  Eigen::Index count_ = 0;
  std::vector<Scalar> values_, best_so_far_;
  std::vector<VooSampleKind> kinds_;
  std::vector<int> tries_;
  Eigen::Index best_ = -1;
  Scalar best_value_ = std::numeric_limits<Scalar>::infinity();
  Eigen::Index failures_ = 0;
};

using Voo = VooTpl<double>;

// Minimises f over `box` with VOO: the n_init initial samples as one batch, then batches of
// options.batch_size until n_init + iterations evaluations, each batch evaluated with
// options.threads threads (evaluate_batch). f is called as f(const Eigen::Ref<const VectorX<Scalar>>&)
// and must be safe to call concurrently when threads > 1. An evaluation that throws or returns a
// non-finite value counts as +∞ and in result.failures. The result is bit-identical for every thread
// count (candidates come sequentially from rng; values are told in candidate order).
template <class Scalar, class F>
VooResultTpl<Scalar> minimize(F&& f, const BoxTpl<Scalar>& box, const VooOptions& options, Rng& rng) {
  VooTpl<Scalar> voo(box, options);
  const Eigen::Index budget = Eigen::Index(options.n_init) + options.iterations;
  VectorX<Scalar> values(std::max(options.n_init, options.batch_size));
  std::string first_failure;
  while (voo.num_evaluated() < budget) {
    const Eigen::Index k = std::min(voo.default_batch(), budget - voo.num_evaluated());
    const Eigen::Index offset = voo.num_evaluated();
    const Eigen::Ref<const MatrixX<Scalar>> X = voo.ask(rng, k);
    detail::evaluate_recording<Scalar>(f, X, options.threads, offset, values.head(k), first_failure);
    voo.tell(values.head(k));
  }
  VooResultTpl<Scalar> result = voo.result();
  result.first_failure = std::move(first_failure);
  return result;
}

}  // namespace lego::opt
