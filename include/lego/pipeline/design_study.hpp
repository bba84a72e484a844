#pragma once
// A design study: the search of one method's space for the design that performs a user's motions
// best, over several seeds, every evaluation kept (examples/design_robot, docs/design_robot.md).
//
// The runs advance in lockstep: each step, every unfinished run asks its next batch (opt::SearchRun:
// the batches of run_search, so a run is the run run_experiments makes with the same seed), and
// the step's tasks — one per (run, candidate, motion) — are handed to a TaskRunner at once. A task
// is a pure function of its design and motion, and its score lands in its own slot, so any runner
// that evaluates every task (threads, MPI ranks) gives bit-identical studies; the candidates' J are
// then combined motion by motion in order and told to their runs. Parallelism therefore grows with
// runs × batch × motions: hundreds of clips keep many workers busy even with VOO's batches of one.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"
#include "lego/core/parallel.hpp"
#include "lego/core/rng.hpp"
#include "lego/opt/search_run.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/latent_models.hpp"
#include "lego/pipeline/objective.hpp"

namespace lego::pipeline {

// One task's outcome: a design (its n_tot) scored on one motion, or why it could not be.
template <class Scalar>
struct TaskScoreTpl {
  MotionScoreTpl<Scalar> score;
  int n_tot = 0;
  std::string failure;  // empty on success
};
using TaskScore = TaskScoreTpl<double>;

// Evaluates tasks 0 .. n − 1 with evaluate(task, worker) into out[task] (out has n slots); worker
// indexes per-worker workspaces, < the runner's worker count. Every slot must be filled, whoever
// computes it.
template <class Scalar>
using TaskRunnerTpl = std::function<void(int n, const std::function<TaskScoreTpl<Scalar>(int task, int worker)>& evaluate,
                                         std::vector<TaskScoreTpl<Scalar>>& out)>;

// The runner of `threads` threads on this process (lego::parallel_for).
template <class Scalar>
TaskRunnerTpl<Scalar> thread_runner(int threads) {
  return [threads](int n, const std::function<TaskScoreTpl<Scalar>(int, int)>& evaluate, std::vector<TaskScoreTpl<Scalar>>& out) {
    parallel_for(n, threads, [&](int t, int worker) { out[std::size_t(t)] = evaluate(t, worker); });
  };
}

// Byte form of a TaskScore, for runners that move scores between processes.
template <class S>
void pack_task_score(const TaskScoreTpl<S>& t, std::string& out) {
  auto put = [&](const auto& v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(t.score.pa_mpjpe_mm), put(t.score.mpjpe_mm), put(t.score.frames), put(t.n_tot);
  put(t.score.ik.status), put(t.score.ik.iterations), put(t.score.ik.max_error), put(t.score.ik.mean_error);
  put(std::uint32_t(t.failure.size()));
  out += t.failure;
}
// Reads one TaskScore at `at` (advanced past it); throws InvalidArgument on a truncated buffer.
template <class S>
TaskScoreTpl<S> unpack_task_score(const std::string& in, std::size_t& at) {
  TaskScoreTpl<S> t;
  auto get = [&](auto& v) {
    require(at + sizeof v <= in.size(), "unpack_task_score: truncated buffer");
    std::copy_n(in.data() + at, sizeof v, reinterpret_cast<char*>(&v));
    at += sizeof v;
  };
  std::uint32_t length = 0;
  get(t.score.pa_mpjpe_mm), get(t.score.mpjpe_mm), get(t.score.frames), get(t.n_tot);
  get(t.score.ik.status), get(t.score.ik.iterations), get(t.score.ik.max_error), get(t.score.ik.mean_error);
  get(length);
  require(at + length <= in.size(), "unpack_task_score: truncated buffer");
  t.failure.assign(in, at, length);
  at += length;
  return t;
}

template <class Scalar>
struct DesignStudyOptionsTpl {
  Method method = Method::screw_isoae;  // the space searched; lego_plus: Screw + IsoAE with lego_plus_search()
  // Seeds (options.runs), the master seed, the box, VOO's and CMA-ES's settings, the objective
  // (with its motion weights), the search of every method but lego_plus, progress: as in the
  // experiments. The budget is evaluations; options.threads sizes the default runner.
  ExperimentOptionsTpl<Scalar> experiment{};
  int evaluations = paper_voo_options().n_init + paper_voo_options().iterations;
  TaskRunnerTpl<Scalar> runner;  // empty: thread_runner(experiment.threads)
  int workers = 0;               // the runner's worker count (0: experiment.threads)
};
using DesignStudyOptions = DesignStudyOptionsTpl<double>;

// One evaluated design of a study.
template <class Scalar>
struct StudyEvaluationTpl {
  int run = 0, index = 0;  // the run (seed index) and the evaluation's place in it
  VectorX<Scalar> z;       // the point of the method's box
  ObjectiveValueTpl<Scalar> J;
};
using StudyEvaluation = StudyEvaluationTpl<double>;

template <class Scalar>
struct DesignStudyTpl {
  std::vector<RunResultTpl<Scalar>> runs;                // per seed, as run_experiments reports them
  std::vector<StudyEvaluationTpl<Scalar>> evaluations;   // run by run, each in evaluation order
  int best_run = -1;                                     // the run of the lowest finite best (the first of equal ones)
  opt::BoxTpl<Scalar> box;                               // the box that was searched
  bool torque_ratio = false;                             // J's torque term was the peak torque ratio (torque budgets)

  const StudyEvaluationTpl<Scalar>* best() const {
    if (best_run < 0) return nullptr;
    const RunResultTpl<Scalar>& r = runs[std::size_t(best_run)];
    for (const auto& e : evaluations)
      if (e.run == best_run && e.J.value == r.best) return &e;
    return nullptr;
  }
};
using DesignStudy = DesignStudyTpl<double>;

// The terms of J of every evaluated design, for a Pareto front (opt/pareto.hpp): one column per
// evaluation, rows Σ PA-MPJPE (mm), N_tot, and when asked the percentage of frames in collision C
// and the torque term T (the peak torque in N·m, or its ratio to the budgets when the study had them);
// +∞ in every row for a design that could not be scored. `labels` names the rows.
template <class S>
MatrixX<S> study_terms(const DesignStudyTpl<S>& study, bool collisions, bool torques, std::vector<std::string>* labels = nullptr) {
  const int m = 2 + int(collisions) + int(torques);
  if (labels) {
    *labels = {"Σ PA-MPJPE (mm)", "N_tot"};
    if (collisions) labels->push_back("frames in collision (%)");
    if (torques) labels->push_back(study.torque_ratio ? "peak torque / budget" : "peak torque (N·m)");
  }
  MatrixX<S> out(m, Eigen::Index(study.evaluations.size()));
  for (std::size_t i = 0; i < study.evaluations.size(); ++i) {
    const ObjectiveValueTpl<S>& J = study.evaluations[i].J;
    auto col = out.col(Eigen::Index(i));
    if (!J.ok()) {
      col.setConstant(ScalarTraits<S>::infinity());
      continue;
    }
    int r = 0;
    col[r++] = J.pa_mpjpe_sum_mm;
    col[r++] = S(J.n_tot);
    if (collisions) col[r++] = J.collision_percent;
    if (torques) col[r++] = study.torque_ratio ? J.peak_torque_ratio : J.peak_torque;
  }
  return out;
}

// Searches method options.method's space for the design with the lowest J over `motions`, one run
// per seed (run_seeds of the master seed), options.evaluations full evaluations each. Throws
// InvalidArgument for no motions, runs < 1, a budget below VOO's initial design, or weights that do
// not match the motions.
template <class S>
DesignStudyTpl<S> design_study(const LatentModelsTpl<S>& models, const std::vector<retarget::HumanMotionTpl<S>>& motions,
                               const DesignStudyOptionsTpl<S>& options) {
  const ExperimentOptionsTpl<S>& eo = options.experiment;
  detail::check_objective_options(eo.objective, motions.size());
  require(eo.runs >= 1, "design_study: runs must be >= 1");
  const Method m = options.method;
  const SearchSpec spec = method_search(m, eo);
  DesignStudyTpl<S> study{{}, {}, -1, search_box(models, m, spec, eo.box_half_width), eo.objective.torque_budgets.has_value()};
  const std::vector<std::uint64_t> seeds = run_seeds(eo.master_seed, eo.runs);
  std::vector<opt::SearchRunTpl<S>> runs;
  std::vector<Rng> rngs;
  for (std::uint64_t s : seeds) {
    runs.emplace_back(spec.algorithm, study.box, eo.voo, eo.cmaes, Eigen::Index(options.evaluations));
    rngs.emplace_back(s);
  }
  const int workers = options.workers > 0 ? options.workers : std::max(1, eo.threads);
  const TaskRunnerTpl<S> runner = options.runner ? options.runner : thread_runner<S>(workers);
  std::vector<ObjectiveWorkspaceTpl<S>> ws(static_cast<std::size_t>(workers));
  ObjectiveOptionsTpl<S> per_motion = eo.objective;  // a task scores one motion: its weight comes later
  per_motion.weights.clear();
  const int M = int(motions.size());
  std::vector<std::vector<StudyEvaluationTpl<S>>> per_run(runs.size());
  std::vector<TaskScoreTpl<S>> scores;
  struct Candidate {
    int run;
    Eigen::Index column;
  };
  const double total = double(eo.runs) * options.evaluations;
  double done = 0;
  S best = ScalarTraits<S>::infinity();
  for (;;) {
    // Ask every unfinished run; the batches stay valid until their runs are told.
    std::vector<Candidate> cands;
    std::vector<MatrixX<S>> batches(runs.size());
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (runs[r].done()) continue;
      batches[r] = runs[r].ask(rngs[r]);
      for (Eigen::Index c = 0; c < batches[r].cols(); ++c) cands.push_back({int(r), c});
    }
    if (cands.empty()) break;
    const int n = int(cands.size()) * M;
    scores.assign(std::size_t(n), {});
    runner(n, [&](int t, int worker) {
      const Candidate& c = cands[std::size_t(t / M)];
      TaskScoreTpl<S> out;
      try {
        auto d = method_design(models, m, batches[std::size_t(c.run)].col(c.column));
        prepare_design(d, per_motion);
        ObjectiveValueTpl<S> J =
            detail::objective(d.model, d.n_tot, &motions[std::size_t(t % M)], 1, ws[std::size_t(worker)], per_motion);
        out.score = J.motions.front();
        out.n_tot = d.n_tot;
        out.failure = J.failure;
      } catch (const Error& e) {
        out.failure = e.what();
      }
      return out;
    }, scores);
    // Combine and tell, run by run in candidate order.
    std::size_t at = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (batches[r].cols() == 0) continue;
      VectorX<S> values(batches[r].cols());
      std::string first_failure;
      for (Eigen::Index c = 0; c < batches[r].cols(); ++c, ++at) {
        StudyEvaluationTpl<S> e;
        e.run = int(r);
        e.index = int(runs[r].num_evaluated() + c);
        e.z = batches[r].col(c);
        e.J.n_tot = scores[at * std::size_t(M)].n_tot;
        for (int k = 0; k < M; ++k) {
          const TaskScoreTpl<S>& t = scores[at * std::size_t(M) + std::size_t(k)];
          e.J.motions.push_back(t.score);
          if (e.J.failure.empty() && !t.failure.empty()) e.J.failure = (M > 1 ? "motion " + std::to_string(k) + ": " : "") + t.failure;
        }
        if (e.J.ok()) detail::finish_objective(e.J, eo.objective);
        if (!e.J.ok()) e.J.value = ScalarTraits<S>::infinity();
        if (!e.J.ok() && first_failure.empty()) first_failure = "evaluation " + std::to_string(e.index) + ": " + e.J.failure;
        values(c) = e.J.value;
        best = std::min(best, e.J.value);
        per_run[r].push_back(std::move(e));
      }
      runs[r].tell(values, first_failure);
      done += double(values.size());
    }
    if (eo.progress)
      eo.progress(done / total, std::to_string(int(done)) + "/" + std::to_string(int(total)) + " evaluations, best J " +
                                    (std::isfinite(best) ? format_number(double(best)) : std::string("none yet")));
  }
  for (std::size_t r = 0; r < runs.size(); ++r) {
    study.runs.push_back(run_result(seeds[r], runs[r].result()));
    for (auto& e : per_run[r]) study.evaluations.push_back(std::move(e));
    const S b = study.runs.back().best;
    if (std::isfinite(b) && (study.best_run < 0 || b < study.runs[std::size_t(study.best_run)].best)) study.best_run = int(r);
  }
  return study;
}

}  // namespace lego::pipeline

// Compiled in cmake/instances/ for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_DESIGN_STUDY_INSTANCES(prefix) \
  prefix template pipeline::DesignStudyTpl<double> pipeline::design_study(                                             \
      const pipeline::LatentModelsTpl<double>&, const std::vector<retarget::HumanMotionTpl<double>>&,                    \
      const pipeline::DesignStudyOptionsTpl<double>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_DESIGN_STUDY_INSTANCES(extern)
}  // namespace lego
#endif
