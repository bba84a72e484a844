#pragma once
// Mean per-joint position error of a predicted joint trajectory against a target one, with and
// without per-frame Procrustes (similarity) alignment: PA-MPJPE in the SPIN/HMR convention.
//
// Trajectory layout: F frames of N joints are one 3 × (N·F) matrix, frame f occupying columns
// [f·N, (f+1)·N), the joints in the same order in every frame and in both trajectories. One matrix
// per trajectory means no allocation per frame and one contiguous block per frame.
//
// Units: pa_mpjpe / mpjpe / pose_errors return the units of their inputs; the *_mm variants take
// metres and return millimetres (the unit the paper reports).
#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/types.hpp"
#include "lego/metrics/procrustes.hpp"

namespace lego::metrics {

template <class Scalar>
constexpr Scalar millimetres_per_metre() { return Scalar(1000); }

// Both errors of one trajectory pair, in one unit.
template <class Scalar>
struct PoseErrorTpl {
  Scalar pa_mpjpe = Scalar(0);  // after per-frame similarity alignment of predicted onto target
  Scalar mpjpe = Scalar(0);     // raw, no alignment
};

using PoseError = PoseErrorTpl<double>;

namespace detail {
template <class DP, class DT>
Eigen::Index checked_frame_count(const Eigen::MatrixBase<DP>& predicted,
                                 const Eigen::MatrixBase<DT>& target, Eigen::Index joints) {
  require(joints >= 1, "mpjpe: joints per frame must be >= 1");
  require(predicted.rows() == 3 && target.rows() == 3, "mpjpe: trajectories must have 3 rows");
  require(predicted.cols() == target.cols(), "mpjpe: trajectories differ in column count");
  require(predicted.cols() >= joints && predicted.cols() % joints == 0,
          "mpjpe: column count is not a positive multiple of the joints per frame");
  require(predicted.allFinite() && target.allFinite(), "mpjpe: non-finite joint positions");
  return predicted.cols() / joints;
}
}  // namespace detail

// PA-MPJPE and MPJPE of `predicted` against `target` (layout above, `joints` = N per frame), in the
// input units: per frame, the mean over joints of ‖ŷᵢ − yᵢ‖ (ŷ = predicted after similarity_alignment() onto the
// target frame, or predicted itself for MPJPE), then the mean over frames. If `per_frame_pa` is
// given it is resized to F and receives each frame's PA error. Throws InvalidArgument on bad sizes
// or non-finite input.
template <class DP, class DT>
PoseErrorTpl<typename DP::Scalar> pose_errors(const Eigen::MatrixBase<DP>& predicted,
                                              const Eigen::MatrixBase<DT>& target, Eigen::Index joints,
                                              VectorX<typename DP::Scalar>* per_frame_pa = nullptr) {
  using S = typename DP::Scalar;
  const Eigen::Index frames = detail::checked_frame_count(predicted, target, joints);
  if (per_frame_pa) per_frame_pa->resize(frames);
  PoseErrorTpl<S> sum;
  for (Eigen::Index f = 0; f < frames; ++f) {
    const Eigen::Index first = f * joints;
    const SimilarityTpl<S> sim =
        similarity_alignment(predicted.middleCols(first, joints), target.middleCols(first, joints));
    const Matrix3<S> sR = sim.scale * sim.rotation;
    S pa(0), raw(0);
    for (Eigen::Index i = first; i < first + joints; ++i) {
      const Vector3<S> aligned = sR * predicted.col(i) + sim.translation;
      pa += (aligned - target.col(i)).norm();
      raw += (predicted.col(i) - target.col(i)).norm();
    }
    pa /= S(joints);
    if (per_frame_pa) (*per_frame_pa)(f) = pa;
    sum.pa_mpjpe += pa;
    sum.mpjpe += raw / S(joints);
  }
  sum.pa_mpjpe /= S(frames);
  sum.mpjpe /= S(frames);
  return sum;
}

// PA-MPJPE of `predicted` against `target` in the input units (see pose_errors).
template <class DP, class DT>
typename DP::Scalar pa_mpjpe(const Eigen::MatrixBase<DP>& predicted, const Eigen::MatrixBase<DT>& target,
                             Eigen::Index joints) {
  return pose_errors(predicted, target, joints).pa_mpjpe;
}

// MPJPE (no alignment) of `predicted` against `target` in the input units.
template <class DP, class DT>
typename DP::Scalar mpjpe(const Eigen::MatrixBase<DP>& predicted, const Eigen::MatrixBase<DT>& target,
                          Eigen::Index joints) {
  using S = typename DP::Scalar;
  const Eigen::Index frames = detail::checked_frame_count(predicted, target, joints);
  S sum(0);
  for (Eigen::Index i = 0; i < predicted.cols(); ++i) sum += (predicted.col(i) - target.col(i)).norm();
  // Equal joint counts per frame make the mean of frame means the mean over all columns.
  return sum / S(frames * joints);
}

// pose_errors() of trajectories given in metres, returned in millimetres (per_frame_pa too).
template <class DP, class DT>
PoseErrorTpl<typename DP::Scalar> pose_errors_mm(const Eigen::MatrixBase<DP>& predicted_m,
                                                 const Eigen::MatrixBase<DT>& target_m, Eigen::Index joints,
                                                 VectorX<typename DP::Scalar>* per_frame_pa_mm = nullptr) {
  using S = typename DP::Scalar;
  PoseErrorTpl<S> e = pose_errors(predicted_m, target_m, joints, per_frame_pa_mm);
  e.pa_mpjpe *= millimetres_per_metre<S>();
  e.mpjpe *= millimetres_per_metre<S>();
  if (per_frame_pa_mm) *per_frame_pa_mm *= millimetres_per_metre<S>();
  return e;
}

// PA-MPJPE in millimetres of trajectories given in metres.
template <class DP, class DT>
typename DP::Scalar pa_mpjpe_mm(const Eigen::MatrixBase<DP>& predicted_m,
                                const Eigen::MatrixBase<DT>& target_m, Eigen::Index joints) {
  return pose_errors_mm(predicted_m, target_m, joints).pa_mpjpe;
}

// MPJPE (no alignment) in millimetres of trajectories given in metres.
template <class DP, class DT>
typename DP::Scalar mpjpe_mm(const Eigen::MatrixBase<DP>& predicted_m, const Eigen::MatrixBase<DT>& target_m,
                             Eigen::Index joints) {
  return mpjpe(predicted_m, target_m, joints) * millimetres_per_metre<typename DP::Scalar>();
}

}  // namespace lego::metrics
