#pragma once
// The paper's experimental protocol (§V, App. E): every method searches its box [−15, 15]^d with VOO
// (16 initial + 30 iterations = 46 evaluations) on each motion and on the motion set, in 10 runs
// whose seeds derive from the master seed 123456789 (run k: Rng::derive_seed(master, k), shared by
// all methods and motions, "ten shared seeds"); a run reports its best-within-budget J and its
// best-so-far curve. The oracle of Fig. 3's inset is J at uniform samples of a method's box.
//
// Parallelism: runs are independent jobs handed to `threads` workers, each with its own objective
// workspace; a run's result depends only on its seed and lands in its own slot, so the tables are
// bit-identical for every thread count (VOO itself runs sequentially inside a job).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/parallel.hpp"
#include "lego/core/rng.hpp"
#include "lego/opt/box.hpp"
#include "lego/opt/voo.hpp"
#include "lego/pipeline/latent_models.hpp"
#include "lego/pipeline/objective.hpp"

namespace lego::pipeline {

inline constexpr std::uint64_t paper_master_seed = 123456789;

// A named motion or motion set (J sums the PA-MPJPE of its motions plus one joint penalty).
struct MotionSet {
  std::string name;  // wave, dance, swim, set
  std::vector<retarget::HumanMotion> motions;
};

struct ExperimentOptions {
  std::uint64_t master_seed = paper_master_seed;
  int runs = 10;
  double box_half_width = 15;  // the box [−15, 15]^d of every method (App. E)
  opt::VooOptions voo{};       // the paper's constants; voo.threads is ignored (runs are the jobs)
  ObjectiveOptions objective{};
  int threads = 2;
  // Called (serialised) after every finished run with a one-line progress message.
  std::function<void(const std::string&)> progress;
};

// One VOO run.
struct RunResult {
  std::uint64_t seed = 0;
  double best = 0;                // best-within-budget J (+∞ if nothing could be scored)
  Eigen::VectorXd best_point;     // where (box coordinates)
  Eigen::VectorXd best_so_far;    // per evaluation
  Eigen::Index failures = 0;
  std::string first_failure;
};

// All runs of one method on one motion set.
struct Cell {
  Method method{};
  std::string motion;
  std::vector<RunResult> runs;

  std::vector<double> bests() const {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(r.best);
    return v;
  }
};

// J of method m at z on `set` (+∞ and the reason in `failure` for a design that cannot be scored).
inline ObjectiveValue evaluate_method(const LatentModels& models, Method m, const Eigen::Ref<const Eigen::VectorXd>& z,
                                      const MotionSet& set, ObjectiveWorkspace& ws, const ObjectiveOptions& options = {}) {
  if (m == Method::baseline) return objective(z, set.motions, ws, options);
  ObjectiveValue J;
  try {
    const design::DecodedDesign d = method_design(models, m, z);
    J = objective(d.model, d.n_tot, set.motions, ws, options);
  } catch (const Error& e) {
    J = {};
    J.failure = e.what();
  }
  if (!J.ok()) J.value = ScalarTraits<double>::infinity();
  return J;
}

namespace detail {
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace detail

// The run seeds of the protocol: derive_seed(master, k), k = 0 .. runs − 1.
inline std::vector<std::uint64_t> run_seeds(std::uint64_t master, int runs) {
  std::vector<std::uint64_t> s;
  for (int k = 0; k < runs; ++k) s.push_back(Rng::derive_seed(master, std::uint64_t(k)));
  return s;
}

// Every (method, motion set) cell with options.runs VOO runs each, cells in the order methods ×
// sets. Throws InvalidArgument for an empty method or set list or runs < 1.
inline std::vector<Cell> run_experiments(const LatentModels& models, const std::vector<Method>& methods,
                                         const std::vector<MotionSet>& sets, const ExperimentOptions& options) {
  require(!methods.empty() && !sets.empty() && options.runs >= 1, "run_experiments: need methods, motion sets and runs >= 1");
  const std::vector<std::uint64_t> seeds = run_seeds(options.master_seed, options.runs);
  std::vector<Cell> cells;
  for (Method m : methods)
    for (const MotionSet& s : sets) cells.push_back({m, s.name, std::vector<RunResult>(std::size_t(options.runs))});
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
  std::vector<ObjectiveWorkspace> ws(std::size_t(std::max(1, options.threads)));
  std::mutex progress_mutex;
  std::atomic<int> done{0};
  const auto t0 = std::chrono::steady_clock::now();
  opt::VooOptions voo = options.voo;
  voo.threads = 1;
  parallel_for(int(jobs.size()), options.threads, [&](int j, int worker) {
    const Job& job = jobs[std::size_t(j)];
    Cell& cell = cells[std::size_t(job.cell)];
    const MotionSet& set = sets[std::size_t(job.set)];
    const int d = method_dim(cell.method);
    const opt::Box box = opt::Box::cube(d, -options.box_half_width, options.box_half_width);
    RunResult& out = cell.runs[std::size_t(job.run)];
    out.seed = seeds[std::size_t(job.run)];
    Rng rng(out.seed);
    ObjectiveWorkspace& w = ws[std::size_t(worker)];
    auto f = [&](const Eigen::Ref<const Eigen::VectorXd>& z) {
      return evaluate_method(models, cell.method, z, set, w, options.objective).value;
    };
    const opt::VooResult r = opt::minimize(f, box, voo, rng);
    out.best = r.best_value;
    out.best_point = r.has_best() ? r.best_point : Eigen::VectorXd();
    out.best_so_far = r.best_so_far;
    out.failures = r.failures;
    out.first_failure = r.first_failure;
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      char line[256];
      std::snprintf(line, sizeof line, "[%7.1f s] run %4d/%zu  %-15s %-6s seed %d: %zd evaluations, best J %.1f, %zd failed",
                    detail::seconds_since(t0), ++done, jobs.size(), method_name(cell.method), set.name.c_str(), job.run,
                    std::ptrdiff_t(r.size()), r.best_value, std::ptrdiff_t(r.failures));
      options.progress(line);
    }
  });
  return cells;
}

// J of method m at n uniform samples of its box (Fig. 3's oracle distribution), drawn in order from
// Rng(seed) and evaluated on `threads` workers; failed designs are +∞.
inline std::vector<double> oracle_samples(const LatentModels& models, Method m, const MotionSet& set, int n,
                                          std::uint64_t seed, const ExperimentOptions& options) {
  require(n >= 1, "oracle_samples: n must be >= 1");
  const int d = method_dim(m);
  const opt::Box box = opt::Box::cube(d, -options.box_half_width, options.box_half_width);
  Eigen::MatrixXd Z(d, n);
  Rng rng(seed);
  for (int i = 0; i < n; ++i) opt::sample_uniform(box, rng, Z.col(i));
  std::vector<double> values(static_cast<std::size_t>(n));
  std::vector<ObjectiveWorkspace> ws(std::size_t(std::max(1, options.threads)));
  parallel_for(n, options.threads, [&](int i, int worker) {
    values[std::size_t(i)] = evaluate_method(models, m, Z.col(i), set, ws[std::size_t(worker)], options.objective).value;
  });
  return values;
}

}  // namespace lego::pipeline
