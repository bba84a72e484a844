#pragma once
// The joint forces along a sampled trajectory q(t) (a retargeted motion at its frame rate): q̇ and q̈
// by central differences at the interior samples, v_t = (q_{t+1} − q_{t−1}) / 2h and
// a_t = (q_{t+1} − 2 q_t + q_{t−1}) / h², then τ_t by the recursive Newton–Euler algorithm; per joint
// the peak |τ| and the root mean square over those samples.
#include <algorithm>
#include <cmath>

#include "lego/dynamics/rnea.hpp"

namespace lego::dynamics {

template <class Scalar>
struct TrajectoryTorquesTpl {
  MatrixX<Scalar> tau;   // n × (F − 2): column k is sample k + 1 (the interior samples)
  VectorX<Scalar> peak;  // per joint, max |τ| over the interior samples (0 with fewer than 3 samples)
  VectorX<Scalar> rms;   // per joint, sqrt(mean τ²) over them
  VectorX<Scalar> v, a;  // scratch: one sample's q̇ and q̈

  int num_samples() const { return int(tau.cols()); }
};
using TrajectoryTorques = TrajectoryTorquesTpl<double>;

// τ along the samples Q (n × F, column t = q at time t h) under `gravity`, into `out` (sized here;
// no allocation when it already has the sizes). Throws InvalidArgument for a non-positive or
// non-finite h, a Q of the wrong height or with a non-finite entry, or data made for another model.
template <class S, class D>
void trajectory_torques(const kinematics::ModelTpl<S>& model, kinematics::DataTpl<S>& data, const Eigen::MatrixBase<D>& Q, S h,
                        const std::common_type_t<Vector3<S>>& gravity, TrajectoryTorquesTpl<S>& out) {
  using std::isfinite;
  using std::sqrt;
  require(h > S(0) && isfinite(h), "trajectory_torques: the sample period h must be positive and finite");
  if (Q.rows() != model.num_joints())
    throw InvalidArgument("trajectory_torques: Q has " + std::to_string(Q.rows()) + " rows, the model " +
                          std::to_string(model.num_joints()) + " joints");
  if (!Q.allFinite()) throw InvalidArgument("trajectory_torques: Q is not finite");
  const int n = model.num_joints(), F = int(Q.cols()), inner = std::max(0, F - 2);
  if (out.tau.rows() != n || out.tau.cols() != inner) out.tau.resize(n, inner);
  if (out.peak.size() != n) out.peak.resize(n), out.rms.resize(n), out.v.resize(n), out.a.resize(n);
  out.peak.setZero();
  out.rms.setZero();
  for (int k = 0; k < inner; ++k) {
    out.v = (Q.col(k + 2) - Q.col(k)) / (S(2) * h);
    out.a = (Q.col(k + 2) - S(2) * Q.col(k + 1) + Q.col(k)) / (h * h);
    rnea(model, data, Q.col(k + 1), out.v, out.a, gravity, out.tau.col(k));
    for (int j = 0; j < n; ++j) {
      using std::abs;
      out.peak[j] = std::max(out.peak[j], S(abs(out.tau(j, k))));
      out.rms[j] += out.tau(j, k) * out.tau(j, k);
    }
  }
  if (inner > 0)
    for (int j = 0; j < n; ++j) out.rms[j] = sqrt(out.rms[j] / S(inner));
}

}  // namespace lego::dynamics
