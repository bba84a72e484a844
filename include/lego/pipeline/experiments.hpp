#pragma once
// The paper's experimental protocol (§V, App. E; constants in protocol.hpp): every method searches its
// box [−15, 15]^d with VOO (16 initial + 30 iterations = 46 evaluations; other searches: SearchSpec,
// docs/search.md) on each motion and on the motion set, in 10 runs whose seeds derive from the master seed 123456789 (run k:
// Rng::derive_seed(master, k), shared by all methods and motions, "ten shared seeds"); a run reports
// its best-within-budget J and its best-so-far curve. The oracle of Fig. 3's inset is J at uniform
// samples of a method's box.
//
// Parallelism: runs are independent jobs handed to `threads` workers, each with its own objective
// workspace; a run's result depends only on its seed and lands in its own slot, so the tables are
// bit-identical for every thread count (VOO itself runs sequentially inside a job).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <utility>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/parallel.hpp"
#include "lego/core/rng.hpp"
#include "lego/opt/box.hpp"
#include "lego/opt/cmaes.hpp"
#include "lego/opt/search_run.hpp"
#include "lego/opt/voo.hpp"
#include "lego/pipeline/latent_models.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/pipeline/protocol.hpp"

namespace lego::pipeline {

// A named motion or motion set (J sums the PA-MPJPE of its motions plus one joint penalty).
template <class Scalar>
struct MotionSetTpl {
  std::string name;  // wave, dance, swim, set
  std::vector<retarget::HumanMotionTpl<Scalar>> motions;
};
using MotionSet = MotionSetTpl<double>;

// How a method's runs search its space (docs/search.md): the algorithm, with the same budget of
// full objective evaluations (VOO's n_init + iterations), and the region.
using opt::SearchAlgorithm;
enum class SearchRegion {
  paper_box,  // [−w, w]^d (the paper)
  codes_box,  // the training robots' codes' range widened by `margin` of its extent, clipped to the paper box
};
struct SearchSpec {
  SearchAlgorithm algorithm = SearchAlgorithm::voo;
  SearchRegion region = SearchRegion::paper_box;
  double margin = 0.1;
};

// lego_plus's search, chosen by the rule of docs/search.md on validation seeds before its Table I run.
inline SearchSpec lego_plus_search() {
  SearchSpec s;
  s.algorithm = SearchAlgorithm::cmaes;
  s.region = SearchRegion::codes_box;
  return s;
}

template <class Scalar>
struct ExperimentOptionsTpl {
  std::uint64_t master_seed = paper_master_seed;
  int runs = paper_runs;
  double box_half_width = paper_box_half_width;  // the box [−w, w]^d of every method
  opt::VooOptions voo = paper_voo_options();     // voo.threads is ignored (runs are the jobs)
  SearchSpec search{};                           // every method's but lego_plus's (lego_plus_search)
  opt::CmaEsOptions cmaes{};                     // for SearchAlgorithm::cmaes; its budget is VOO's
  ObjectiveOptionsTpl<Scalar> objective{};
  int threads = 2;
  // Called (serialised) after every finished run: the share of the work done (runs weighted by their
  // frames and dimension) and a one-line message on the run.
  std::function<void(double fraction, const std::string& message)> progress;
};
using ExperimentOptions = ExperimentOptionsTpl<double>;

// One VOO run.
template <class Scalar>
struct RunResultTpl {
  std::uint64_t seed = 0;
  Scalar best = 0;              // best-within-budget J (+∞ if nothing could be scored)
  VectorX<Scalar> best_point;   // where (box coordinates)
  VectorX<Scalar> best_so_far;  // per evaluation
  Eigen::Index failures = 0;
  std::string first_failure;
};
using RunResult = RunResultTpl<double>;

// All runs of one method on one motion set.
template <class Scalar>
struct CellTpl {
  Method method{};
  std::string motion;
  std::vector<RunResultTpl<Scalar>> runs;

  std::vector<Scalar> bests() const {
    std::vector<Scalar> v;
    for (const auto& r : runs) v.push_back(r.best);
    return v;
  }
};
using Cell = CellTpl<double>;

// A run's record from what its search evaluated.
template <class S>
RunResultTpl<S> run_result(std::uint64_t seed, const opt::SearchResultTpl<S>& r) {
  RunResultTpl<S> out;
  out.seed = seed;
  out.best = r.best_value;
  out.best_point = r.has_best() ? r.best_point : VectorX<S>();
  out.best_so_far = r.best_so_far;
  out.failures = r.failures;
  out.first_failure = r.first_failure;
  return out;
}

// J of method m at z on `set` (+∞ and the reason in `failure` for a design that cannot be scored).
template <class S, class D>
ObjectiveValueTpl<S> evaluate_method(const LatentModelsTpl<S>& models, Method m, const Eigen::MatrixBase<D>& z,
                                     const MotionSetTpl<S>& set, ObjectiveWorkspaceTpl<S>& ws,
                                     const ObjectiveOptionsTpl<S>& options = {}) {
  if (m == Method::baseline) return objective(z, set.motions, ws, options);
  ObjectiveValueTpl<S> J;
  try {
    auto d = method_design(models, m, z);
    prepare_design(d, options);
    J = objective(d.model, d.n_tot, set.motions, ws, options);
  } catch (const Error& e) {
    J = {};
    J.failure = e.what();
  }
  if (!J.ok()) J.value = ScalarTraits<S>::infinity();
  return J;
}

// The search of method m's runs: lego_plus_search() for lego_plus, options.search otherwise.
template <class S>
SearchSpec method_search(Method m, const ExperimentOptionsTpl<S>& options) {
  return m == Method::lego_plus ? lego_plus_search() : options.search;
}

// The box method m's runs search: the paper's [−w, w]^d, or the box of its training robots' codes.
template <class S>
opt::BoxTpl<S> search_box(const LatentModelsTpl<S>& models, Method m, const SearchSpec& search, double half_width) {
  const opt::BoxTpl<S> paper = opt::BoxTpl<S>::cube(method_dim(m), S(-half_width), S(half_width));
  if (search.region == SearchRegion::paper_box) return paper;
  return opt::data_box(method_codes(models, m), S(search.margin), paper);
}

// One run of `search` on f over `box` with the budget of `options.voo` (n_init + iterations full
// evaluations), sequential, drawing only from rng.
template <class S, class F>
opt::SearchResultTpl<S> run_search(F&& f, const opt::BoxTpl<S>& box, const SearchSpec& search,
                                   const ExperimentOptionsTpl<S>& options, Rng& rng) {
  if (search.algorithm == SearchAlgorithm::cmaes) {
    opt::CmaEsOptions c = options.cmaes;
    c.evaluations = options.voo.n_init + options.voo.iterations;
    c.threads = 1;
    return opt::minimize_cmaes(f, box, c, rng);
  }
  opt::VooOptions voo = options.voo;
  voo.threads = 1;
  return opt::minimize(f, box, voo, rng);
}

// The run seeds of the protocol: derive_seed(master, k), k = 0 .. runs − 1.
inline std::vector<std::uint64_t> run_seeds(std::uint64_t master, int runs) {
  std::vector<std::uint64_t> s;
  for (int k = 0; k < runs; ++k) s.push_back(Rng::derive_seed(master, std::uint64_t(k)));
  return s;
}

// Every (method, motion set) cell with options.runs VOO runs each, cells in the order methods ×
// sets. Throws InvalidArgument for an empty method or set list or runs < 1.
template <class S>
std::vector<CellTpl<S>> run_experiments(const LatentModelsTpl<S>& models, const std::vector<Method>& methods,
                                        const std::vector<MotionSetTpl<S>>& sets, const ExperimentOptionsTpl<S>& options) {
  require(!methods.empty() && !sets.empty() && options.runs >= 1, "run_experiments: need methods, motion sets and runs >= 1");
  const std::vector<std::uint64_t> seeds = run_seeds(options.master_seed, options.runs);
  std::vector<CellTpl<S>> cells;
  for (Method m : methods)
    for (const MotionSetTpl<S>& s : sets) cells.push_back({m, s.name, std::vector<RunResultTpl<S>>(std::size_t(options.runs))});
  // Jobs, the costliest (most frames, highest dimension) first so the workers finish together.
  struct Job {
    int cell, set, run;
    double cost;
  };
  std::vector<Job> jobs;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const int set = int(c % sets.size());
    double frames = 0;
    for (const auto& mo : sets[std::size_t(set)].motions) frames += mo.num_frames();
    const double cost = frames * (cells[c].method == Method::baseline ? 2.0 : 1.0);
    for (int r = 0; r < options.runs; ++r) jobs.push_back({int(c), set, r, cost});
  }
  std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.cost > b.cost; });
  std::vector<ObjectiveWorkspaceTpl<S>> ws(std::size_t(std::max(1, options.threads)));
  std::mutex progress_mutex;
  int done = 0;
  double cost_done = 0, cost_total = 0;
  for (const Job& job : jobs) cost_total += job.cost;
  std::vector<opt::BoxTpl<S>> boxes;  // per cell
  for (const CellTpl<S>& c : cells) boxes.push_back(search_box(models, c.method, method_search(c.method, options), options.box_half_width));
  parallel_for(int(jobs.size()), options.threads, [&](int j, int worker) {
    const Job& job = jobs[std::size_t(j)];
    CellTpl<S>& cell = cells[std::size_t(job.cell)];
    const MotionSetTpl<S>& set = sets[std::size_t(job.set)];
    RunResultTpl<S>& out = cell.runs[std::size_t(job.run)];
    Rng rng(seeds[std::size_t(job.run)]);
    ObjectiveWorkspaceTpl<S>& w = ws[std::size_t(worker)];
    auto f = [&](const Eigen::Ref<const VectorX<S>>& z) {
      return evaluate_method(models, cell.method, z, set, w, options.objective).value;
    };
    const opt::SearchResultTpl<S> r = run_search(f, boxes[std::size_t(job.cell)], method_search(cell.method, options), options, rng);
    out = run_result(seeds[std::size_t(job.run)], r);
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      char line[256];
      std::snprintf(line, sizeof line, "run %d/%zu %s %s seed %d: %zd evaluations, best J %.1f, %zd failed", ++done,
                    jobs.size(), method_name(cell.method), set.name.c_str(), job.run, std::ptrdiff_t(r.size()),
                    double(r.best_value), std::ptrdiff_t(r.failures));
      cost_done += job.cost;
      options.progress(cost_done / cost_total, line);
    }
  });
  return cells;
}

// J of method m at n uniform samples of its box (Fig. 3's oracle distribution), drawn in order from
// Rng(seed) and evaluated on `threads` workers; failed designs are +∞.
template <class S>
std::vector<S> oracle_samples(const LatentModelsTpl<S>& models, Method m, const MotionSetTpl<S>& set, int n,
                              std::uint64_t seed, const ExperimentOptionsTpl<S>& options) {
  require(n >= 1, "oracle_samples: n must be >= 1");
  const int d = method_dim(m);
  const opt::BoxTpl<S> box = opt::BoxTpl<S>::cube(d, S(-options.box_half_width), S(options.box_half_width));
  MatrixX<S> Z(d, n);
  Rng rng(seed);
  for (int i = 0; i < n; ++i) opt::sample_uniform(box, rng, Z.col(i));
  std::vector<S> values(static_cast<std::size_t>(n));
  std::vector<ObjectiveWorkspaceTpl<S>> ws(std::size_t(std::max(1, options.threads)));
  parallel_for(n, options.threads, [&](int i, int worker) {
    values[std::size_t(i)] = evaluate_method(models, m, Z.col(i), set, ws[std::size_t(worker)], options.objective).value;
  });
  return values;
}

// The cell of `cells` for method m on motion set `motion`, or nullptr.
// Every run's best design scored again with `options`, self-collision checked and torques computed
// (collisions and torques on): per cell, per run, its J and parts (value +∞ for a run that scored
// nothing). Checking and computing change nothing at λ_c = λ_τ = 0: value is the run's best exactly
// when the runs had them off. Deterministic for any thread count.
template <class S>
std::vector<std::vector<ObjectiveValueTpl<S>>> rescore_best_designs(const LatentModelsTpl<S>& models,
                                                                   const std::vector<CellTpl<S>>& cells,
                                                                   const std::vector<MotionSetTpl<S>>& sets,
                                                                   const ObjectiveOptionsTpl<S>& options, int threads) {
  ObjectiveOptionsTpl<S> checked = options;
  checked.collisions = true;
  checked.torques = true;
  std::vector<std::vector<ObjectiveValueTpl<S>>> out(cells.size());
  std::vector<std::pair<std::size_t, std::size_t>> jobs;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    out[c].resize(cells[c].runs.size());
    for (std::size_t k = 0; k < cells[c].runs.size(); ++k) jobs.push_back({c, k});
  }
  parallel_for(int(jobs.size()), threads, [&](int i, int) {
    const std::size_t c = jobs[std::size_t(i)].first, k = jobs[std::size_t(i)].second;  // not bindings: a lambda uses c
    const RunResultTpl<S>& r = cells[c].runs[k];
    const auto set = std::find_if(sets.begin(), sets.end(), [&](const MotionSetTpl<S>& m) { return m.name == cells[c].motion; });
    if (set == sets.end()) throw InvalidArgument("rescore_best_designs: no motion set '" + cells[c].motion + "'");
    if (r.best_point.size() == 0) return;  // nothing scored: +∞
    ObjectiveWorkspaceTpl<S> ws;
    out[c][k] = evaluate_method(models, cells[c].method, r.best_point, *set, ws, checked);
  });
  return out;
}

template <class S>
const CellTpl<S>* find_cell(const std::vector<CellTpl<S>>& cells, Method m, const std::string& motion) {
  for (const CellTpl<S>& c : cells)
    if (c.method == m && c.motion == motion) return &c;
  return nullptr;
}

// Where the best of method m's runs on `motion` was found: the run with the lowest finite best (the
// first of equal ones); empty when no run scored or there is no such cell.
template <class S>
VectorX<S> best_point(const std::vector<CellTpl<S>>& cells, Method m, const std::string& motion) {
  const CellTpl<S>* c = find_cell(cells, m, motion);
  if (!c) return {};
  int k = -1;
  for (std::size_t r = 0; r < c->runs.size(); ++r)
    if (std::isfinite(c->runs[r].best) && (k < 0 || c->runs[r].best < c->runs[std::size_t(k)].best)) k = int(r);
  return k < 0 ? VectorX<S>() : c->runs[std::size_t(k)].best_point;
}

}  // namespace lego::pipeline

// Compiled in cmake/instances/ for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_EXPERIMENTS_INSTANCES(prefix) \
  prefix template std::vector<pipeline::CellTpl<double>> pipeline::run_experiments(                                   \
      const pipeline::LatentModelsTpl<double>&, const std::vector<pipeline::Method>&,                                    \
      const std::vector<pipeline::MotionSetTpl<double>>&, const pipeline::ExperimentOptionsTpl<double>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_EXPERIMENTS_INSTANCES(extern)
}  // namespace lego
#endif
