#pragma once
// Evaluating an objective on a batch of candidates over threads, with a result that does not depend
// on the thread count: each value lands in its own slot, failures are merged by index.
#include <exception>
#include <limits>
#include <mutex>
#include <string>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/parallel.hpp"
#include "lego/core/types.hpp"

namespace lego::opt {

// What went wrong in one batch: how many evaluations threw, and the lowest-index one's message.
struct BatchReport {
  Eigen::Index throws = 0;
  Eigen::Index first_throw_index = -1;
  std::string first_throw_message;
};

// Sets values(i) = f(X.col(i)) for every column of X (d × k), with up to `threads` threads
// (lego::parallel_for; f must be safe to call concurrently when threads > 1). f is called as
// f(const Eigen::Ref<const VectorX<Scalar>>&). An evaluation that throws gets NaN and is counted in
// the report; the report and the values are identical for every thread count.
template <class Scalar, class F, class DerivedV>
BatchReport evaluate_batch(F& f, const Eigen::Ref<const MatrixX<Scalar>>& X, int threads,
                           const Eigen::MatrixBase<DerivedV>& values_out) {
  auto& values = const_cast<Eigen::MatrixBase<DerivedV>&>(values_out);  // Eigen's writable-expression idiom
  require(threads >= 1, "evaluate_batch: threads must be >= 1");
  require(values.size() == X.cols(), "evaluate_batch: one value slot per candidate column");
  BatchReport report;
  std::mutex report_mutex;
  // Failures are caught per evaluation (they are results, not errors); the report keeps the count and
  // the message of the lowest index, whichever thread saw it first.
  parallel_for(int(X.cols()), threads, [&](int i, int) {
    try {
      const Eigen::Ref<const VectorX<Scalar>> x(X.col(i));
      values(i) = Scalar(f(x));
    } catch (...) {
      values(i) = std::numeric_limits<Scalar>::quiet_NaN();
      std::string message = "unknown exception";
      try {
        throw;
      } catch (const std::exception& e) {
        message = e.what();
      } catch (...) {
      }
      std::lock_guard<std::mutex> lock(report_mutex);
      ++report.throws;
      if (report.first_throw_index < 0 || i < report.first_throw_index) {
        report.first_throw_index = i;
        report.first_throw_message = std::move(message);
      }
    }
  });
  return report;
}

}  // namespace lego::opt
