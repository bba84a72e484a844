#pragma once
// design_robot as a library call (docs/design_robot.md): a user's motions in, the upper body that
// performs them best out. The command (examples/design_robot) and the Python module both run this,
// so they give the same design, the same J and — through report/design_robot_files.hpp — the same
// files for the same options.
//
// Three steps (a caller reports progress between them, and may train or load the latent models once
// for several studies):
//   load_design_motions   the motions as read: any BVH (naming family and unit detected), an embedded
//                         motion of the paper (wave, dance, swim) or a motion CSV, at options.read.fps;
//   design_latent_models  the searched space's model: the paper's, trained from the embedded dataset
//                         with the fixed seed as the main job does, or the weights of options.latent;
//   design_robot          the study over options.seeds seeds (pipeline/design_study.hpp), the best
//                         design decoded and rescored on every motion, its size the performer's.
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/joint_ranges.hpp"
#include "lego/design/link_volumes.hpp"
#include "lego/design/torque_budgets.hpp"
#include "lego/io/csv.hpp"
#include "lego/pipeline/design_study.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/latent_models.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/pipeline/protocol.hpp"
#include "lego/pipeline/user_motion.hpp"

namespace lego::pipeline {

// With torque on: λ_τ in mm per unit of the peak torque ratio (the dataset's budgets at the
// performer's size): a design whose busiest joint needs its whole budget pays as much as 6 joints.
inline constexpr double design_robot_torque_weight = 20;

// The design spaces design_robot searches (its --model), and its searches (--method).
inline constexpr Method design_robot_spaces[] = {Method::screw_isoae, Method::screw_ae, Method::screw_isoae_3d, Method::dh_isoae,
                                                 Method::baseline};
inline constexpr const char* design_robot_searches[] = {"voo", "cmaes", "lego_plus"};

// What design_robot is asked; the defaults are the command's (the paper's settings).
struct DesignRobotOptions {
  std::vector<std::string> motions;  // BVH files, embedded motions (wave, dance, swim) or motion CSVs
  std::vector<double> weights;       // per motion, the weight of its PA-MPJPE in J (empty: 1 each)
  UserMotionOptions read;            // skeleton, units, frame rate
  std::string model = "screw_isoae";  // the space: a name of design_robot_spaces (method_name)
  std::string method = "voo";         // the search: voo, cmaes (both over [-15, 15]^d) or lego_plus
  bool collisions = false;            // feasible designs (docs/feasibility.md)
  bool torque = false;                // design_robot_torque_weight mm per unit of peak torque / budget in J (docs/dynamics.md)
  int evaluations = paper_voo_options().n_init + paper_voo_options().iterations;  // per seed
  int seeds = paper_runs;
  std::uint64_t master_seed = paper_master_seed;
  std::string latent;    // the space's weights from train_latent (model.txt); empty: the paper's, trained
  std::string data_dir;  // the data/ folder: robots_screw.csv, robots_dh.csv, joint_ranges.csv, motions/
  int threads = 2;       // workers; no result depends on it
  std::string command;   // report.md's command line; empty: design_robot_command(*this)
};

// The space options.model names; throws InvalidArgument for any other name.
inline Method design_robot_space(const std::string& name) {
  for (Method m : design_robot_spaces)
    if (name == method_name(m)) return m;
  throw InvalidArgument("design_robot: unknown model '" + name + "' (expected screw_isoae, screw_ae, screw_isoae_3d, dh_isoae or baseline)");
}

// Throws InvalidArgument unless `o` can be run: motions given, one finite weight >= 0 per motion (or
// none), a known model and search, evaluations >= 2, seeds >= 1, threads >= 1, fps > 0, a data folder,
// and no latent file for the baseline (it has no latent model).
inline void check_design_robot_options(const DesignRobotOptions& o) {
  require(!o.motions.empty(), "design_robot: no motion given");
  require(o.weights.empty() || o.weights.size() == o.motions.size(), "design_robot: give one weight per motion (or none)");
  for (double w : o.weights) require(std::isfinite(w) && w >= 0, "design_robot: motion weights must be finite and >= 0");
  const Method space = design_robot_space(o.model);
  bool known = false;
  for (const char* s : design_robot_searches) known = known || o.method == s;
  if (!known) throw InvalidArgument("design_robot: unknown method '" + o.method + "' (expected voo, cmaes or lego_plus)");
  require(o.evaluations >= 2 && o.seeds >= 1 && o.threads >= 1, "design_robot: evaluations >= 2, seeds >= 1 and threads >= 1 required");
  require(std::isfinite(o.read.fps) && o.read.fps > 0, "design_robot: fps must be positive");
  require(!o.data_dir.empty(), "design_robot: no data folder (data_dir)");
  if (!o.latent.empty() && space == Method::baseline) throw InvalidArgument("--latent: the baseline has no latent model");
}

// The command line that asks the command for `o` (report.md shows it): the motions with their
// weights, then every option that differs from its default, in the command's --help order.
// --threads and the output folder are left out: they change no result.
inline std::string design_robot_command(const DesignRobotOptions& o) {
  const DesignRobotOptions d;
  std::string c = "design_robot";
  for (std::size_t m = 0; m < o.motions.size(); ++m) {
    c += " --motion " + o.motions[m];
    if (m < o.weights.size() && o.weights[m] != 1) c += " --weight " + format_number(o.weights[m]);
  }
  if (o.read.skeleton != d.read.skeleton) c += " --skeleton " + o.read.skeleton;
  if (o.read.units != d.read.units) c += " --units " + o.read.units;
  if (o.read.fps != d.read.fps) c += " --fps " + format_number(o.read.fps);
  if (o.model != d.model) c += " --model " + o.model;
  if (o.method != d.method) c += " --method " + o.method;
  if (o.collisions) c += " --collisions on";
  if (o.torque) c += " --torque on";
  if (o.evaluations != d.evaluations) c += " --evaluations " + std::to_string(o.evaluations);
  if (o.seeds != d.seeds) c += " --seeds " + std::to_string(o.seeds);
  if (o.master_seed != d.master_seed) c += " --master-seed " + std::to_string(o.master_seed);
  if (!o.latent.empty()) c += " --latent " + o.latent;
  return c;
}

// The motions of `o`, as read (errors name the file).
template <class S = double>
std::vector<UserMotionTpl<S>> load_design_motions(const DesignRobotOptions& o) {
  std::vector<UserMotionTpl<S>> motions;
  for (const std::string& spec : o.motions) motions.push_back(load_user_motion<S>(spec, o.read, o.data_dir + "/motions"));
  return motions;
}

// The latent models for o.model: the paper's (trained from the embedded dataset with the fixed seed,
// as the main job does; only the searched one), the searched one replaced by o.latent when given.
// Throws ParseError for a weights file of another shape (naming it), InvalidArgument for the
// baseline with a latent file.
template <class S = double>
LatentModelsTpl<S> design_latent_models(const DesignRobotOptions& o) {
  const Method space = design_robot_space(o.model);
  // One robot per column, as the models train on them.
  const MatrixX<S> screw = io::load_csv_table(o.data_dir + "/robots_screw.csv").values.transpose().template cast<S>();
  const MatrixX<S> dh = io::load_csv_table(o.data_dir + "/robots_dh.csv").values.transpose().template cast<S>();
  LatentTrainOptions lt;
  lt.threads = o.threads;
  lt.only = {space};
  if (!o.latent.empty()) lt.epochs = 0;  // replaced below
  LatentModelsTpl<S> m = train_latent_models(screw, dh, lt);
  if (o.latent.empty()) return m;
  switch (space) {
    case Method::screw_isoae: m.screw_isoae.load_file(o.latent), m.codes[0] = m.screw_isoae.encode_columns(screw); break;
    case Method::screw_ae: m.screw_ae.load_file(o.latent), m.codes[1] = m.screw_ae.encode_columns(screw); break;
    case Method::screw_isoae_3d: m.screw_isoae_3d.load_file(o.latent), m.codes[2] = m.screw_isoae_3d.encode_columns(screw); break;
    case Method::dh_isoae: m.dh_isoae.load_file(o.latent), m.codes[3] = m.dh_isoae.encode_columns(dh); break;
    default: throw InvalidArgument("--latent: the baseline has no latent model");
  }
  return m;
}

// What design_robot found.
template <class Scalar>
struct DesignRobotResultTpl {
  DesignRobotOptions options;                       // as run, the command line filled in
  std::vector<UserMotionTpl<Scalar>> motions;       // as read
  Method space = Method::screw_isoae;
  ObjectiveOptionsTpl<Scalar> objective;            // what every design was scored with
  DesignStudyTpl<Scalar> study;                     // every evaluated design, run by run
  design::DecodedDesignTpl<Scalar> best;            // the best design (lowest J over the seeds), decoded
  ObjectiveValueTpl<Scalar> J;                      // its J, rescored on the motion set
  std::vector<retarget::RetargetResultTpl<Scalar>> retargeted;  // per motion, from that rescoring
  Scalar base_to_neck = 0;     // the performer's mean pelvis-to-neck distance over every frame (m)
  Scalar metres_per_unit = 1;  // the robot at the performer's size: base-to-neck = base_to_neck

  // The prepared motions, in order.
  std::vector<retarget::HumanMotionTpl<Scalar>> human() const {
    std::vector<retarget::HumanMotionTpl<Scalar>> h;
    for (const auto& u : motions) h.push_back(u.motion);
    return h;
  }
};
using DesignRobotResult = DesignRobotResultTpl<double>;

// The study of `o` over `motions` in the space of `models` (design_latent_models(o)), its best
// design rescored at the performer's size. progress(fraction of the search, message) after every
// step of the study; `runner` evaluates its tasks (empty: o.threads threads; the command passes an
// MPI runner). Throws InvalidArgument for bad options, Error when no design could be scored.
template <class S>
DesignRobotResultTpl<S> design_robot(const DesignRobotOptions& o, std::vector<UserMotionTpl<S>> motions,
                                     const LatentModelsTpl<S>& models,
                                     std::function<void(double, const std::string&)> progress = {},
                                     TaskRunnerTpl<S> runner = {}) {
  check_design_robot_options(o);
  require(motions.size() == o.motions.size(), "design_robot: one prepared motion per motion of the options");
  DesignRobotOptions run = o;
  if (run.command.empty()) run.command = design_robot_command(o);
  const Method space = design_robot_space(o.model);
  std::vector<retarget::HumanMotionTpl<S>> prepared;
  for (const auto& u : motions) prepared.push_back(u.motion);

  S neck(0);  // the robot at the performer's size: base-to-neck as the mean pelvis-to-neck distance
  int frames = 0;
  for (const auto& m : prepared)
    for (int f = 0; f < m.num_frames(); ++f) neck += m.neck.col(f).norm(), ++frames;
  const S base_to_neck = neck / S(frames);
  DesignStudyOptionsTpl<S> so;
  so.method = space;
  so.evaluations = o.evaluations;
  ExperimentOptionsTpl<S>& eo = so.experiment;
  eo.runs = o.seeds;
  eo.threads = o.threads;
  eo.master_seed = o.master_seed;
  eo.voo.n_init = std::min(eo.voo.n_init, o.evaluations);
  eo.search = o.method == "lego_plus" ? lego_plus_search() : SearchSpec{o.method == "cmaes" ? SearchAlgorithm::cmaes : SearchAlgorithm::voo};
  eo.objective.weights = o.weights.empty() ? std::vector<S>(o.motions.size(), S(1)) : std::vector<S>(o.weights.begin(), o.weights.end());
  if (o.collisions) enable_feasibility(eo.objective, design::load_joint_ranges<S>(o.data_dir + "/joint_ranges.csv"));
  if (o.torque) {
    eo.objective.torques = true;
    eo.objective.torque_base_to_neck = base_to_neck;
    eo.objective.torque_budgets = design::load_torque_budgets<S>(o.data_dir + "/torque_budgets.csv");
    eo.objective.lambda_torque = S(design_robot_torque_weight);
  }
  eo.progress = std::move(progress);
  so.runner = std::move(runner);
  DesignStudyTpl<S> study = design_study(models, prepared, so);
  const StudyEvaluationTpl<S>* found = study.best();
  if (!found) throw Error("no design could be scored: " + (study.runs.empty() ? std::string() : study.runs.front().first_failure));
  design::DecodedDesignTpl<S> best = method_design(models, space, found->z);
  prepare_design(best, eo.objective);
  // report::base_to_neck_scale of the robot files: the performer's base-to-neck over the design's.
  const S metres_per_unit = base_to_neck / design::base_to_neck_length(best.model);
  ObjectiveWorkspaceTpl<S> ws;
  ObjectiveValueTpl<S> J = objective(best.model, best.n_tot, prepared, ws, eo.objective);
  return {std::move(run),  std::move(motions), space, eo.objective, std::move(study), std::move(best), std::move(J),
          std::move(ws.results), base_to_neck, metres_per_unit};
}

}  // namespace lego::pipeline
