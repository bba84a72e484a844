#pragma once
// Evaluating an objective on a batch of candidates with a few std::threads, with a result that does
// not depend on the thread count: each value lands in its own slot, failures are merged by index.
#include <algorithm>
#include <exception>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/types.hpp"

namespace lego::opt {

// What went wrong in one batch: how many evaluations threw, and the lowest-index one's message.
struct BatchReport {
  Eigen::Index throws = 0;
  Eigen::Index first_throw_index = -1;
  std::string first_throw_message;
};

// Sets values(i) = f(X.col(i)) for every column of X (d × k), with up to `threads` threads (the
// caller's included; static stride, so f must be safe to call concurrently when threads > 1). f is
// called as f(const Eigen::Ref<const VectorX<Scalar>>&). An evaluation that throws gets NaN and is
// counted in the report; the report and the values are identical for every thread count.
template <class Scalar, class F, class DerivedV>
BatchReport evaluate_batch(F& f, const Eigen::Ref<const MatrixX<Scalar>>& X, int threads,
                           const Eigen::MatrixBase<DerivedV>& values_out) {
  auto& values = const_cast<Eigen::MatrixBase<DerivedV>&>(values_out);  // Eigen's writable-expression idiom
  require(threads >= 1, "evaluate_batch: threads must be >= 1");
  require(values.size() == X.cols(), "evaluate_batch: one value slot per candidate column");
  const Eigen::Index k = X.cols();
  const int workers = int(std::max<Eigen::Index>(1, std::min<Eigen::Index>(threads, k)));
  // One report per worker; the single-worker path (a batch of one) needs no heap at all.
  BatchReport single;
  std::vector<BatchReport> reports(workers > 1 ? workers : 0);

  auto run = [&](int w) {
    BatchReport& rep = workers > 1 ? reports[w] : single;
    for (Eigen::Index i = w; i < k; i += workers) {
      try {
        const Eigen::Ref<const VectorX<Scalar>> x(X.col(i));
        values(i) = Scalar(f(x));
      } catch (...) {
        values(i) = std::numeric_limits<Scalar>::quiet_NaN();
        if (rep.throws++ == 0) {
          rep.first_throw_index = i;
          try {
            throw;
          } catch (const std::exception& e) {
            rep.first_throw_message = e.what();
          } catch (...) {
            rep.first_throw_message = "unknown exception";
          }
        }
      }
    }
  };

  if (workers == 1) {
    run(0);
    return single;
  }
  std::vector<std::thread> pool;
  int started = 1;
  try {
    pool.reserve(workers - 1);
    for (; started < workers; ++started) pool.emplace_back(run, started);
  } catch (...) {
    // No thread to be had: the stripes nobody took are run here; the result is the same.
  }
  for (int w = started; w < workers; ++w) run(w);
  run(0);
  for (auto& t : pool) t.join();

  // Merge: the count is a sum, the message that of the lowest index (not the first in time).
  BatchReport merged;
  for (const BatchReport& r : reports) {
    merged.throws += r.throws;
    if (r.first_throw_index >= 0 &&
        (merged.first_throw_index < 0 || r.first_throw_index < merged.first_throw_index)) {
      merged.first_throw_index = r.first_throw_index;
      merged.first_throw_message = r.first_throw_message;
    }
  }
  return merged;
}

}  // namespace lego::opt
