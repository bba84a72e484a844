#pragma once
// The design objective (paper §IV-E): J = PA-MPJPE(human JOI, robot JOI) [mm] + λ_joint · N_tot,
// λ_joint = 3.5; over a motion set, the sum of the motions' PA-MPJPE terms plus one joint penalty.
// With feasibility on (ObjectiveOptions::collisions), every design is dressed in its link volumes
// (design/link_volumes.hpp), each frame's self-collision is checked, and J gains λ_c · C with C the
// percentage of frames in collision (summed over the motions like PA-MPJPE); λ_c = 0 and collisions
// off is the paper's J. With ObjectiveOptions::torques, every design is also given its link volumes'
// mass at a stated size and the joint torques along each retargeted motion are computed
// (dynamics/trajectory.hpp); J gains λ_τ · T with T the motions' peak torques, weighted and summed:
// in N·m, or with torque budgets (design/torque_budgets.hpp) as the largest ratio of a joint's peak
// torque to its budget, 1 = at the curated robots' limit (docs/dynamics.md).
//
// PA-MPJPE is taken over the 6 JOI (shoulders, elbows, wrists). The base and the neck are left out:
// the base is the origin of both the human (pelvis frame) and the robot, so it only adds a point the
// alignment gets nearly free, and the robot's neck is the midpoint of its shoulders, a function of two
// JOI that would weigh the shoulders twice. MPJPE (no alignment, same joints) is reported alongside.
//
// Threads: the model and the prepared motions are only read; everything written lives in the
// ObjectiveWorkspace, so several threads may evaluate at once with one workspace each.
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/joint_ranges.hpp"
#include "lego/design/link_volumes.hpp"
#include "lego/design/torque_budgets.hpp"
#include "lego/dynamics/trajectory.hpp"
#include "lego/kinematics/model.hpp"
#include "lego/metrics/mpjpe.hpp"
#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"

namespace lego::pipeline {

template <class Scalar>
struct ObjectiveOptionsTpl {
  Scalar lambda_joint = Scalar(3.5);  // mm per active joint (paper App. E)
  // Per motion of a set, the weight of its PA-MPJPE in J (a user's motions: one task may matter more
  // than another); empty = 1 for each, the paper's sum.
  std::vector<Scalar> weights;
  // Self-collision: check every frame against the design's link volumes (retarget.collision turns on
  // the collision-aware IK, which needs this), and add λ_c (mm per percent of frames in collision).
  bool collisions = false;
  design::LinkVolumeOptionsTpl<Scalar> volumes;
  Scalar lambda_collision = Scalar(0);
  // The dataset's joint ranges (design/joint_ranges.hpp) instead of ±150° for every design decoded
  // on the way to J (objective of a design vector, evaluate_method, design studies: prepare_design).
  std::optional<design::JointRangesTpl<Scalar>> ranges;
  // Joint torques: the design as a body of its link volumes (density volumes.density) with a
  // base-to-neck of torque_base_to_neck metres (the paper's hardware: 124 mm), gravity −9.81 along z;
  // λ_τ in mm per N·m of peak torque, or with torque_budgets per unit of the peak torque ratio (the
  // largest peak / budget of the joints that have a budget, the budgets at torque_base_to_neck;
  // unused with torques off).
  bool torques = false;
  Scalar torque_base_to_neck = Scalar(0.124);
  Scalar lambda_torque = Scalar(0);
  std::optional<design::TorqueBudgetsTpl<Scalar>> torque_budgets;
  retarget::RetargetOptionsTpl<Scalar> retarget;
};
using ObjectiveOptions = ObjectiveOptionsTpl<double>;

// One motion's terms.
template <class Scalar>
struct MotionScoreTpl {
  Scalar pa_mpjpe_mm = ScalarTraits<Scalar>::infinity();
  Scalar mpjpe_mm = ScalarTraits<Scalar>::infinity();
  int frames = 0;
  retarget::IkSummaryTpl<Scalar> ik;
  // With ObjectiveOptions::collisions: frames with a colliding pair, and the smallest clearance as a
  // fraction of the design's base-to-neck length (+∞ without pairs).
  int collision_frames = 0;
  Scalar min_clearance = ScalarTraits<Scalar>::infinity();
  // With ObjectiveOptions::torques: the largest |τ| of any joint over the interior frames (N·m), and
  // the joint that needs it (-1: none).
  Scalar peak_torque = 0;
  int peak_torque_joint = -1;
  // With torque budgets too: the largest peak |τ| / budget of the joints with a budget, and that joint.
  Scalar peak_torque_ratio = 0;
  int peak_ratio_joint = -1;

  // The percentage of frames in collision (the objective's C of this motion).
  Scalar collision_percent() const { return frames > 0 ? Scalar(100) * Scalar(collision_frames) / Scalar(frames) : Scalar(0); }
};
using MotionScore = MotionScoreTpl<double>;

// J with its parts; value = +∞ and a reason in `failure` when the design could not be scored.
template <class Scalar>
struct ObjectiveValueTpl {
  Scalar value = ScalarTraits<Scalar>::infinity();
  Scalar pa_mpjpe_sum_mm = ScalarTraits<Scalar>::infinity();
  Scalar collision_percent = 0;  // C: the motions' percentages of frames in collision, weighted and summed
  Scalar peak_torque = 0;        // the motions' peak torques (N·m), weighted and summed
  Scalar peak_torque_ratio = 0;  // with torque budgets: the motions' peak torque ratios, weighted and summed
  int n_tot = 0;
  std::vector<MotionScoreTpl<Scalar>> motions;  // in the order of the motion set
  std::string failure;                          // empty when value is finite

  bool ok() const { return failure.empty(); }
};
using ObjectiveValue = ObjectiveValueTpl<double>;

// Everything one thread writes while scoring designs: the retargeting workspace of the current model
// and one result per motion, reused from design to design.
template <class Scalar>
struct ObjectiveWorkspaceTpl {
  std::optional<retarget::RetargetWorkspaceTpl<Scalar>> retarget;
  std::vector<retarget::RetargetResultTpl<Scalar>> results;  // per motion, after objective()
  // With ObjectiveOptions::torques: the current design's body model, its Data, the last torques.
  std::optional<kinematics::ModelTpl<Scalar>> body;
  std::optional<kinematics::DataTpl<Scalar>> body_data;
  dynamics::TrajectoryTorquesTpl<Scalar> torques;
  VectorX<Scalar> budgets;  // with torque budgets: the current design's, per joint (0 = none)
};
using ObjectiveWorkspace = ObjectiveWorkspaceTpl<double>;

// The feasibility setting (docs/feasibility.md) on `options`: link volumes checked and kept apart
// by the IK, `ranges` on every decoded design, λ_c = lambda_collision (mm per percent of frames in
// collision).
template <class S>
void enable_feasibility(ObjectiveOptionsTpl<S>& options, design::JointRangesTpl<S> ranges, S lambda_collision = S(1)) {
  options.collisions = true;
  options.retarget.collision.enabled = true;
  options.lambda_collision = lambda_collision;
  options.ranges = std::move(ranges);
}

// A decoded design as `options` score it: with the dataset's joint ranges when options.ranges is set.
template <class S>
void prepare_design(design::DecodedDesignTpl<S>& d, const ObjectiveOptionsTpl<S>& options) {
  if (options.ranges) design::apply_joint_ranges(d, *options.ranges);
}

namespace detail {
// J from its motions' scores (J.motions, J.n_tot set, J.failure empty): the weighted PA-MPJPE sum,
// motion by motion in order, plus λ_joint · n_tot; +∞ with a reason when it is not finite.
template <class S>
void finish_objective(ObjectiveValueTpl<S>& J, const ObjectiveOptionsTpl<S>& options) {
  S sum(0), collisions(0), torque(0), ratio(0);
  for (std::size_t m = 0; m < J.motions.size(); ++m) {
    const S w = options.weights.empty() ? S(1) : options.weights[m];
    sum += w * J.motions[m].pa_mpjpe_mm;
    collisions += w * J.motions[m].collision_percent();
    torque += w * J.motions[m].peak_torque;
    ratio += w * J.motions[m].peak_torque_ratio;
  }
  J.pa_mpjpe_sum_mm = sum;
  J.collision_percent = collisions;
  J.peak_torque = torque;
  J.peak_torque_ratio = ratio;
  S value = sum + options.lambda_joint * S(J.n_tot);
  // Added only when weighted: exactly the paper's J at λ = 0.
  if (options.lambda_collision != S(0)) value += options.lambda_collision * collisions;
  if (options.lambda_torque != S(0)) value += options.lambda_torque * (options.torque_budgets ? ratio : torque);
  if (!std::isfinite(value)) {
    J.failure = "non-finite objective";
    return;
  }
  J.value = value;
}

// Throws InvalidArgument unless `options` suit a set of `count` motions.
template <class S>
void check_objective_options(const ObjectiveOptionsTpl<S>& options, std::size_t count) {
  require(count > 0, "objective: empty motion set");
  require(std::isfinite(options.lambda_joint), "objective: lambda_joint must be finite");
  require(std::isfinite(options.lambda_collision) && options.lambda_collision >= S(0), "objective: lambda_collision must be finite and >= 0");
  require(options.collisions || (!options.retarget.collision.enabled && options.lambda_collision == S(0)),
          "objective: collision avoidance and lambda_collision need collisions on");
  require(std::isfinite(options.lambda_torque) && options.lambda_torque >= S(0), "objective: lambda_torque must be finite and >= 0");
  require(options.torques || options.lambda_torque == S(0), "objective: lambda_torque needs torques on");
  require(!options.torques || (options.torque_base_to_neck > S(0) && std::isfinite(options.torque_base_to_neck)),
          "objective: torque_base_to_neck must be positive");
  require(options.weights.empty() || options.weights.size() == count, "objective: one weight per motion expected");
  for (S w : options.weights) require(w >= S(0) && std::isfinite(w), "objective: motion weights must be finite and >= 0");
}

// J over the `count` motions starting at `motions` (contiguous: a vector's storage or one motion).
template <class S>
ObjectiveValueTpl<S> objective(const kinematics::ModelTpl<S>& model, int n_tot, const retarget::HumanMotionTpl<S>* motions,
                               std::size_t count, ObjectiveWorkspaceTpl<S>& ws, const ObjectiveOptionsTpl<S>& options) {
  check_objective_options(options, count);
  require(n_tot >= 0, "objective: n_tot must be >= 0");
  ws.retarget.reset();
  if (options.collisions)
    ws.retarget.emplace(model, VectorX<S>(), design::design_collision_model(model, options.volumes));
  else
    ws.retarget.emplace(model);
  if (ws.results.size() != count) ws.results.resize(count);
  if (options.torques) {
    ws.body_data.reset();
    ws.body.emplace(design::design_dynamic_model(model, S(options.torque_base_to_neck / design::base_to_neck_length(model)), options.volumes));
    ws.body_data.emplace(*ws.body);
    if (options.torque_budgets) ws.budgets = design::joint_torque_budgets(model, *options.torque_budgets, S(options.torque_base_to_neck));
  }
  ObjectiveValueTpl<S> J;
  J.n_tot = n_tot;
  J.motions.resize(count);
  for (std::size_t m = 0; m < count; ++m) {
    retarget::RetargetResultTpl<S>& r = ws.results[m];
    retarget::retarget(model, *ws.retarget, motions[m], r, options.retarget);
    MotionScoreTpl<S>& score = J.motions[m];
    score.frames = motions[m].num_frames();
    score.ik = r.ik;
    if (!r.joi.allFinite()) {
      J.failure = "motion " + std::to_string(m) + ": non-finite robot joint positions";
      return J;
    }
    const metrics::PoseErrorTpl<S> e = metrics::pose_errors_mm(r.joi, motions[m].joi, retarget::num_joi);
    score.pa_mpjpe_mm = e.pa_mpjpe;
    score.mpjpe_mm = e.mpjpe;
    if (options.collisions) {
      score.collision_frames = r.collision_frames;
      score.min_clearance = r.min_clearance() / design::base_to_neck_length(model);
    }
    if (options.torques && model.num_joints() > 0) {
      dynamics::trajectory_torques(*ws.body, *ws.body_data, r.joints, motions[m].frame_time, dynamics::standard_gravity<S>(), ws.torques);
      if (ws.torques.num_samples() > 0) {
        Eigen::Index joint = 0;
        score.peak_torque = ws.torques.peak.maxCoeff(&joint);
        score.peak_torque_joint = int(joint);
        for (Eigen::Index j = 0; options.torque_budgets && j < ws.budgets.size(); ++j)
          if (ws.budgets[j] > S(0) && ws.torques.peak[j] / ws.budgets[j] > score.peak_torque_ratio)
            score.peak_torque_ratio = ws.torques.peak[j] / ws.budgets[j], score.peak_ratio_joint = int(j);
      }
    }
  }
  finish_objective(J, options);
  return J;
}
}  // namespace detail

// J of `model` (n_tot active joints, neutral pose = its reference configuration) over `motions`:
// every motion retargeted, its PA-MPJPE summed (weighted by options.weights), plus λ_joint · n_tot. Allocates per design (the
// workspace's Data), never per frame. Throws InvalidArgument for an empty motion set, n_tot < 0 or a
// model without the JOI frames; a non-finite score is returned as +∞ with the reason.
template <class S>
ObjectiveValueTpl<S> objective(const kinematics::ModelTpl<S>& model, int n_tot,
                               const std::vector<retarget::HumanMotionTpl<S>>& motions, ObjectiveWorkspaceTpl<S>& ws,
                               const ObjectiveOptionsTpl<S>& options = {}) {
  return detail::objective(model, n_tot, motions.data(), motions.size(), ws, options);
}

// J of `model` on one motion: PA-MPJPE + λ_joint · n_tot (see the motion-set overload).
template <class S>
ObjectiveValueTpl<S> objective(const kinematics::ModelTpl<S>& model, int n_tot, const retarget::HumanMotionTpl<S>& motion,
                               ObjectiveWorkspaceTpl<S>& ws, const ObjectiveOptionsTpl<S>& options = {}) {
  return detail::objective(model, n_tot, &motion, 1, ws, options);
}

// J of the 120-D screw design x (design::decode_screw → mirrored Model, N_tot its active joints)
// over `motions`. Never throws for a bad design: a vector that does not decode, or any failure while
// scoring it, gives value = +∞ with the reason in `failure`.
template <class D, class S = typename D::Scalar>
ObjectiveValueTpl<S> objective(const Eigen::MatrixBase<D>& x, const std::vector<retarget::HumanMotionTpl<S>>& motions,
                               ObjectiveWorkspaceTpl<S>& ws, const ObjectiveOptionsTpl<S>& options = {}) {
  ObjectiveValueTpl<S> J;
  try {
    auto d = design::decode_screw(x);
    prepare_design(d, options);
    J = objective(d.model, d.n_tot, motions, ws, options);
  } catch (const Error& e) {
    J = {};
    J.failure = e.what();
  }
  if (!J.ok()) J.value = ScalarTraits<S>::infinity();
  return J;
}

}  // namespace lego::pipeline

// Compiled in cmake/instances/ for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_OBJECTIVE_INSTANCES(prefix) \
  prefix template pipeline::ObjectiveValueTpl<double> pipeline::detail::objective(                                      \
      const kinematics::ModelTpl<double>&, int, const retarget::HumanMotionTpl<double>*, std::size_t,                     \
      pipeline::ObjectiveWorkspaceTpl<double>&, const pipeline::ObjectiveOptionsTpl<double>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_OBJECTIVE_INSTANCES(extern)
}  // namespace lego
#endif
