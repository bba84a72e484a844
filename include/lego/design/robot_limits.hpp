#pragma once
// What the curated robots' files say their joints may do, per half-layout slot: the dataset's joint
// ranges (design/joint_ranges.hpp: the medians of the limited robots' offsets from their A-pose, in
// the sense of the slot's reference direction; data/joint_ranges.csv, docs/feasibility.md) and
// torque budgets (design/torque_budgets.hpp: the median effort limit per fourth power of size;
// data/torque_budgets.csv, docs/dynamics.md). curate_dataset writes both files.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "lego/design/detail/curated_robot.hpp"
#include "lego/design/joint_ranges.hpp"
#include "lego/design/torque_budgets.hpp"
#include "lego/design/screw_features.hpp"

namespace lego::design {

namespace detail {
template <class S>
S median(std::vector<S> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / S(2);
}
}  // namespace detail

// The table of `robots`: per half-layout slot, the median lower and upper offsets from the A-pose
// over the robots whose slot holds a limited joint, each in the sense of the slot's reference
// direction. A zero-width range (lower = upper: THEMIS's exporter writes 0 0) is a placeholder, not
// a limit, and counts as unlimited, as in design/apose.hpp. Throws what encode_screw throws.
template <class S>
JointRangesTpl<S> joint_ranges(const std::vector<CuratedRobotTpl<S>>& robots) {
  struct Sample { Vector3<S> axis; S lower, upper; };
  std::array<std::vector<Sample>, half_slots> samples;
  for (const CuratedRobotTpl<S>& r : robots) {
    const ScrewFeaturesTpl<S> f = encode_screw(r);
    for (int h = 0; h < half_slots; ++h) {
      const int s = full_of_half(h), j = r.slots[s];
      if (j < 0 || !f.valid[s]) continue;
      const kinematics::JointTpl<S>& J = r.robot.model.joint(j);
      if (!J.limited || !(J.lower < J.upper)) continue;
      samples[h].push_back({f.slots.col(s).template head<3>(), J.lower - r.apose[j], J.upper - r.apose[j]});
    }
  }
  JointRangesTpl<S> out;
  for (int h = 0; h < half_slots; ++h) {
    if (samples[h].empty()) continue;
    // e: the axis the robots' ω cluster around whatever their sense (the top eigenvector of Σ ω ωᵀ),
    // signed so that its largest component is positive.
    Matrix3<S> scatter = Matrix3<S>::Zero();
    for (const Sample& x : samples[h]) scatter += x.axis * x.axis.transpose();
    Vector3<S> e = Eigen::SelfAdjointEigenSolver<Matrix3<S>>(scatter).eigenvectors().col(2);
    int k = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(e[c]) > std::abs(e[k])) k = c;
    if (e[k] < S(0)) e = -e;
    std::vector<S> lower, upper;
    for (const Sample& x : samples[h]) {
      const bool along = x.axis.dot(e) >= S(0);
      lower.push_back(along ? x.lower : -x.upper);
      upper.push_back(along ? x.upper : -x.lower);
    }
    SlotRangeTpl<S>& r = out.slots[std::size_t(h)];
    r.lower = detail::median(lower);  // ≤ median(upper), since every lower ≤ its upper
    r.upper = detail::median(upper);
    r.axis = e;
    r.robots = int(samples[h].size());
  }
  return out;
}

// One robot's own torque budgets: per half-layout slot whose hinge states an effort limit
// (io::JointSource::effort; placeholders ≥ placeholder_effort left out), limit / L⁴ with L its
// base-to-neck length in metres (encode_screw's scale), so that joint_torque_budgets at L gives its
// design exactly the robot's limits; robots = 1 there, 0 elsewhere. Throws what encode_screw throws.
template <class S>
TorqueBudgetsTpl<S> robot_torque_budgets(const CuratedRobotTpl<S>& r) {
  const S size = encode_screw(r).scale;
  TorqueBudgetsTpl<S> out;
  for (int h = 0; h < half_slots; ++h) {
    const int j = r.slots[full_of_half(h)];
    // Decoded joints are hinges: a slide's limit (N, e.g. a torso lift's) is no torque budget.
    if (j < 0 || r.robot.model.joint(j).type != kinematics::JointType::revolute) continue;
    const S effort = r.robot.sources[std::size_t(j)].effort;
    if (!(effort > S(0)) || !(effort < S(placeholder_effort))) continue;
    out.coefficient[std::size_t(h)] = effort / S(std::pow(size, torque_size_exponent));
    out.robots[std::size_t(h)] = 1;
  }
  return out;
}

// The dataset's torque budgets: per half-layout slot, the median of robot_torque_budgets over the
// robots that state a limit for it.
template <class S>
TorqueBudgetsTpl<S> torque_budgets(const std::vector<CuratedRobotTpl<S>>& robots) {
  std::array<std::vector<S>, half_slots> samples;
  for (const CuratedRobotTpl<S>& r : robots) {
    const TorqueBudgetsTpl<S> own = robot_torque_budgets(r);
    for (int h = 0; h < half_slots; ++h)
      if (own.robots[std::size_t(h)]) samples[h].push_back(own.coefficient[std::size_t(h)]);
  }
  TorqueBudgetsTpl<S> out;
  for (int h = 0; h < half_slots; ++h) {
    out.robots[std::size_t(h)] = int(samples[h].size());
    if (!samples[h].empty()) out.coefficient[std::size_t(h)] = detail::median(samples[h]);
  }
  return out;
}

}  // namespace lego::design
