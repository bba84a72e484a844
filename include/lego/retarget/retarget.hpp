#pragma once
// Per-frame retargeting of a prepared human motion onto a robot: scaled-direction targets for the
// 6 JOI, then damped-least-squares IK over all the model's joints within their limits, warm-started
// from the previous frame's solution (the first frame from the neutral pose). A workspace holds every
// buffer for one model, so the frame loop never allocates. Given the model's link volumes (a
// geometry::CollisionModel), every frame's self-collision is checked and reported, and the IK can keep
// the checked pairs a margin apart (RetargetOptions::collision, geometry/collision_penalty.hpp).
#include <algorithm>
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/geometry/collision_penalty.hpp"
#include "lego/geometry/self_collision.hpp"
#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/ik.hpp"
#include "lego/retarget/human.hpp"
#include "lego/retarget/targets.hpp"

namespace lego::retarget {

// Collision-aware IK: the checked pairs of the workspace's link volumes are kept `margin_fraction` ×
// the largest capsule radius apart by a penalty of weight `weight` (geometry/collision_penalty.hpp;
// the targets weigh 1, and both costs scale alike with the model, so the weight has no unit).
// Measured: docs/feasibility.md.
template <class Scalar>
struct CollisionAvoidanceTpl {
  bool enabled = false;
  Scalar margin_fraction = Scalar(0.25);
  Scalar weight = Scalar(1e3);
};
using CollisionAvoidance = CollisionAvoidanceTpl<double>;

template <class Scalar>
struct RetargetOptionsTpl {
  // The settings of the authors' lab code (docs/retargeting.md): λ² = 1e-2 initially, |dq_i| ≤ 10°
  // per step, ≤ 100 iterations. Targets are rarely reachable exactly, so the stop that binds is the relative improvement: at 1e-3 a
  // frame takes ~6 iterations instead of ~32 for full convergence, and the PA-MPJPE of the curated
  // robots moves by 0.8 mm on average (path dependence, not bias: the mean stays within 0.5 mm).
  // Measured by `retarget_table --ik-sweep` (docs/retargeting.md). The tolerance is in model units
  // (metres, or shoulder-to-base distances for decoded designs).
  kinematics::IkOptionsTpl<Scalar> ik = default_ik();
  HumanNeck neck = HumanNeck::shoulder_midpoint;
  // Off by default (the paper's retargeting); needs a workspace made with link volumes.
  CollisionAvoidanceTpl<Scalar> collision;

  static kinematics::IkOptionsTpl<Scalar> default_ik() {
    kinematics::IkOptionsTpl<Scalar> o;
    o.max_iterations = 100;
    o.damping = Scalar(1e-2);
    o.max_step = deg2rad(Scalar(10));
    o.tolerance = Scalar(5e-4);
    o.min_relative_improvement = Scalar(1e-3);
    o.max_active_set_passes = 4;
    o.backtracking_halvings = 3;
    return o;
  }
};
using RetargetOptions = RetargetOptionsTpl<double>;

inline constexpr int num_ik_statuses = 4;  // kinematics::IkStatus values

// How the per-frame IK went over one motion.
template <class Scalar>
struct IkSummaryTpl {
  std::array<int, num_ik_statuses> status{};  // frames per kinematics::IkStatus
  long iterations = 0;                        // summed over frames
  Scalar max_error = Scalar(0);               // largest target distance of any frame (m)
  Scalar mean_error = Scalar(0);              // mean over frames of the largest target distance (m)

  int count(kinematics::IkStatus s) const { return status[std::size_t(s)]; }
  int frames() const { return status[0] + status[1] + status[2] + status[3]; }
  // Frames that did not reach every target within tolerance (reported, never hidden).
  int not_converged() const { return frames() - count(kinematics::IkStatus::converged); }
};
using IkSummary = IkSummaryTpl<double>;

// The buffers of retargeting onto one model: made once, reused for every motion and frame.
template <class Scalar>
struct RetargetWorkspaceTpl {
  // For `model` with neutral pose `q_neutral` (the reference configuration when empty) and, if given,
  // its link volumes (then every frame's self-collision is checked). Throws InvalidArgument if the
  // model lacks a JOI frame, q_neutral has the wrong size or is not finite, or the collision model
  // was made for another model.
  explicit RetargetWorkspaceTpl(const kinematics::ModelTpl<Scalar>& model, VectorX<Scalar> neutral = {},
                                std::optional<geometry::CollisionModelTpl<Scalar>> link_volumes = std::nullopt)
      : data(model),
        q_neutral(neutral.size() == 0 ? model.reference_configuration() : std::move(neutral)),
        q(model.num_joints()),
        targets(num_joi),
        collision(std::move(link_volumes)) {
    segments = robot_segments(model, data, q_neutral);
    if (collision) {
      require(collision->num_joints() == model.num_joints(), "RetargetWorkspace: link volumes made for another model");
      collision_data.emplace(*collision);
      for (const auto& c : collision->capsules()) largest_radius = std::max(largest_radius, c.capsule.radius);
    }
  }

  kinematics::DataTpl<Scalar> data;
  VectorX<Scalar> q_neutral, q;
  RobotSegmentsTpl<Scalar> segments;
  std::vector<kinematics::IkTargetTpl<Scalar>> targets;
  std::optional<geometry::CollisionModelTpl<Scalar>> collision;
  std::optional<geometry::CollisionDataTpl<Scalar>> collision_data;
  Scalar largest_radius = Scalar(0);
};
using RetargetWorkspace = RetargetWorkspaceTpl<double>;

// One motion retargeted onto one model.
template <class Scalar>
struct RetargetResultTpl {
  MatrixX<Scalar> joints;   // n × F: column f is the configuration of frame f
  Matrix3X<Scalar> joi;     // 3 × 6F: the robot's JOI (design::joi_frames order, metrics layout)
  Matrix3X<Scalar> targets;  // 3 × 6F: the IK targets
  std::vector<kinematics::IkStatus> status;  // per frame
  std::vector<int> iterations;               // IK iterations per frame
  IkSummaryTpl<Scalar> ik;
  // With link volumes (else empty / 0): per frame, the smallest signed distance of the checked pairs
  // (model units; +∞ without pairs), and the frames with a pair below 0.
  std::vector<Scalar> clearance;
  int collision_frames = 0;

  int num_frames() const { return int(status.size()); }
  // The smallest clearance over the frames (+∞ without link volumes or pairs).
  Scalar min_clearance() const {
    Scalar m = ScalarTraits<Scalar>::infinity();
    for (Scalar c : clearance) m = std::min(m, c);
    return m;
  }
  // Sizes every buffer for n joints and F frames (allocates only if the sizes change).
  void resize(int n, int F) {
    if (joints.rows() != n || joints.cols() != F) joints.resize(n, F);
    if (joi.cols() != Eigen::Index(num_joi) * F) joi.resize(3, Eigen::Index(num_joi) * F);
    if (targets.cols() != Eigen::Index(num_joi) * F) targets.resize(3, Eigen::Index(num_joi) * F);
    if (int(status.size()) != F) status.resize(std::size_t(F));
    if (int(iterations.size()) != F) iterations.resize(std::size_t(F));
  }
};
using RetargetResult = RetargetResultTpl<double>;

// Retargets `human` onto `model` (the model `ws` was made for) into `result`, frame by frame; does
// not allocate when `result` already has the sizes (model joints × human frames). A model without
// joints keeps its fixed JOI (status: converged only if within tolerance, else unreachable). Throws
// InvalidArgument when options ask for collision avoidance and ws has no link volumes.
template <class S>
void retarget(const kinematics::ModelTpl<S>& model, RetargetWorkspaceTpl<S>& ws, const HumanMotionTpl<S>& human,
              RetargetResultTpl<S>& result, const RetargetOptionsTpl<S>& options = {}) {
  require(ws.q.size() == model.num_joints() && ws.data.frame_pose.size() == std::size_t(model.num_frames()),
          "retarget: workspace made for another model");
  require(!options.collision.enabled || ws.collision, "retarget: collision avoidance needs a workspace made with link volumes");
  const int F = human.num_frames();
  const int n = model.num_joints();
  result.resize(n, F);
  result.ik = {};
  result.collision_frames = 0;
  result.clearance.resize(ws.collision ? std::size_t(F) : 0);
  std::optional<geometry::CollisionPenaltyTpl<S>> penalty;
  if (options.collision.enabled)
    penalty.emplace(*ws.collision, *ws.collision_data, S(options.collision.margin_fraction * ws.largest_radius), options.collision.weight);
  ws.q = ws.q_neutral;
  S error_sum(0);
  for (int f = 0; f < F; ++f) {
    scaled_direction_targets(ws.segments, human, f, ws.targets, options.neck);
    kinematics::IkResultTpl<S> r;
    if (n > 0 && penalty) {
      r = kinematics::ik(model, ws.data, ws.targets.data(), ws.targets.size(), ws.q, options.ik, *penalty);
    } else if (n > 0) {
      r = kinematics::ik(model, ws.data, ws.targets, ws.q, options.ik);
    } else {
      // Nothing to move: the ik() loop needs at least one joint to take a step.
      kinematics::fk(model, ws.data, ws.q);
      for (const auto& t : ws.targets)
        r.max_error = std::max(r.max_error, (t.position - ws.data.frame_pose[t.frame].p).norm());
      r.status = r.max_error <= options.ik.tolerance ? kinematics::IkStatus::converged : kinematics::IkStatus::unreachable;
    }
    result.joints.col(f) = ws.q;
    for (int k = 0; k < num_joi; ++k) {
      const Eigen::Index c = Eigen::Index(num_joi) * f + k;
      result.joi.col(c) = ws.data.frame_pose[ws.segments.frames[std::size_t(k)]].p;
      result.targets.col(c) = ws.targets[std::size_t(k)].position;
    }
    if (ws.collision) {
      // The penalty left its check at the returned q; otherwise check here.
      const S clearance = penalty ? ws.collision_data->min_distance
                                  : geometry::detail::self_collision_unchecked(*ws.collision, ws.data, *ws.collision_data, S(0)).min_distance;
      result.clearance[std::size_t(f)] = clearance;
      if (clearance < S(0)) ++result.collision_frames;
    }
    result.status[std::size_t(f)] = r.status;
    result.iterations[std::size_t(f)] = r.iterations;
    ++result.ik.status[std::size_t(r.status)];
    result.ik.iterations += r.iterations;
    result.ik.max_error = std::max(result.ik.max_error, r.max_error);
    error_sum += r.max_error;
  }
  result.ik.mean_error = F > 0 ? error_sum / S(F) : S(0);
}

// The results of several motions retargeted onto one model, frames one after another (for a viewer
// of a motion set); the IK summaries are summed (the mean error weighted by frames). Throws
// InvalidArgument for an empty list or results of different models.
template <class S>
RetargetResultTpl<S> concatenate(const std::vector<RetargetResultTpl<S>>& parts) {
  require(!parts.empty(), "concatenate: no results");
  RetargetResultTpl<S> r;
  int F = 0;
  for (const auto& p : parts) {
    require(p.joints.rows() == parts.front().joints.rows(), "concatenate: results of different models");
    F += p.num_frames();
  }
  r.resize(int(parts.front().joints.rows()), F);
  int f0 = 0;
  S error_sum(0);
  for (const auto& p : parts) {
    const int n = p.num_frames();
    const Eigen::Index J = num_joi;
    r.joints.middleCols(f0, n) = p.joints;
    r.joi.middleCols(J * f0, J * n) = p.joi;
    r.targets.middleCols(J * f0, J * n) = p.targets;
    std::copy(p.status.begin(), p.status.end(), r.status.begin() + f0);
    std::copy(p.iterations.begin(), p.iterations.end(), r.iterations.begin() + f0);
    r.clearance.insert(r.clearance.end(), p.clearance.begin(), p.clearance.end());
    r.collision_frames += p.collision_frames;
    for (std::size_t k = 0; k < r.ik.status.size(); ++k) r.ik.status[k] += p.ik.status[k];
    r.ik.iterations += p.ik.iterations;
    r.ik.max_error = std::max(r.ik.max_error, p.ik.max_error);
    error_sum += p.ik.mean_error * S(n);
    f0 += n;
  }
  r.ik.mean_error = F > 0 ? error_sum / S(F) : S(0);
  return r;
}

}  // namespace lego::retarget

// Compiled in cmake/instances/ for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_RETARGET_INSTANCES(prefix) \
  prefix template void retarget::retarget(const kinematics::ModelTpl<double>&, retarget::RetargetWorkspaceTpl<double>&,   \
                                          const retarget::HumanMotionTpl<double>&, retarget::RetargetResultTpl<double>&, \
                                          const retarget::RetargetOptionsTpl<double>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_RETARGET_INSTANCES(extern)
}  // namespace lego
#endif
