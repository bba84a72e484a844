// One objective evaluation J = Σ PA-MPJPE + 3.5·N_tot over the three CMU motions at 15 fps:
// the 20-joint test humanoid (a Model), and decoded designs (decode + retarget + PA-MPJPE) of curated
// robots; then a batch of designs on 1 and 2 threads (opt::evaluate_batch), which must give
// identical values — the run aborts otherwise. Target: ≤ 5 ms per motion on one core.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "../tests/support/random_models.hpp"
#include "lego/design/curation.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/opt/batch_evaluate.hpp"
#include "lego/pipeline/objective.hpp"

using namespace lego;

namespace {

const std::vector<retarget::HumanMotion>& motions() {
  static const std::vector<retarget::HumanMotion> m = [] {
    std::vector<retarget::HumanMotion> v;
    for (const char* name : {"141_16", "18_15", "79_02"})
      v.push_back(retarget::load_human_motion(std::string(LEGO_SHARED_DATA_DIR) + "/motions/" + name + ".bvh"));
    return v;
  }();
  return m;
}

int total_frames() {
  int n = 0;
  for (const auto& m : motions()) n += m.num_frames();
  return n;
}

// The 120-D screw vectors of the curated robots (data/curation × the shared robots), by id.
const std::vector<std::pair<std::string, Eigen::VectorXd>>& curated() {
  static const std::vector<std::pair<std::string, Eigen::VectorXd>> designs = [] {
    std::vector<std::pair<std::string, Eigen::VectorXd>> v;
    for (const design::CuratedRobot& r : design::load_curated_robots(std::string(LEGO_SOURCE_DIR) + "/data/curation",
                                                                     std::string(LEGO_SHARED_DATA_DIR) + "/robots"))
      v.emplace_back(r.curation.robot, Eigen::VectorXd(design::half_vector(design::encode_screw(r))));
    return v;
  }();
  return designs;
}

void report(benchmark::State& state, int evaluations_per_iteration) {
  const double motions_per_iteration = 3.0 * evaluations_per_iteration;
  state.counters["motions"] = benchmark::Counter(motions_per_iteration * double(state.iterations()), benchmark::Counter::kIsRate |
                                                                                                   benchmark::Counter::kInvert);
  state.counters["frames"] = benchmark::Counter(double(total_frames()) * evaluations_per_iteration * double(state.iterations()),
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The test humanoid: a Model, nothing to decode.
void BM_Objective_Humanoid(benchmark::State& state) {
  const kinematics::Model model = testing::humanoid_upper_body();
  pipeline::ObjectiveWorkspace ws;
  double J = 0;
  for (auto _ : state) {
    J = pipeline::objective(model, 20, motions(), ws).value;
    benchmark::DoNotOptimize(J);
  }
  state.SetLabel("J=" + std::to_string(J));
  report(state, 1);
}
BENCHMARK(BM_Objective_Humanoid)->Unit(benchmark::kMillisecond);

// Every curated robot's design, one batch, on `threads` threads: each thread's calls make their own
// workspace (allocation per design, never per frame). Values must not depend on the thread count.
void BM_Objective_Batch(benchmark::State& state) {
  if (curated().empty()) {
    state.SkipWithError("no curated robots");
    return;
  }
  const int threads = int(state.range(0));
  Eigen::MatrixXd X(design::screw_features, Eigen::Index(curated().size()));
  for (std::size_t k = 0; k < curated().size(); ++k) X.col(Eigen::Index(k)) = curated()[k].second;
  auto f = [](const Eigen::Ref<const Eigen::VectorXd>& x) {
    pipeline::ObjectiveWorkspace ws;
    return pipeline::objective(x, motions(), ws).value;
  };
  static Eigen::VectorXd reference;  // the 1-thread values
  Eigen::VectorXd values(X.cols());
  for (auto _ : state) {
    opt::evaluate_batch<double>(f, X, threads, values);
    benchmark::DoNotOptimize(values.data());
  }
  if (threads == 1) reference = values;
  if (reference.size() == values.size() && !(reference.array() == values.array()).all()) {
    state.SkipWithError("values differ between 1 and 2 threads");
    return;
  }
  state.SetLabel(std::to_string(X.cols()) + " designs" + (threads > 1 && reference.size() ? ", identical to 1 thread" : ""));
  report(state, int(X.cols()));
}
BENCHMARK(BM_Objective_Batch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // One decoded-design benchmark per curated robot, named by id.
  for (std::size_t k = 0; k < curated().size(); ++k)
    benchmark::RegisterBenchmark(("BM_Objective_Decoded/" + curated()[k].first).c_str(),
                                 [k](benchmark::State& s) {
                                   const auto& [id, x] = curated()[k];
                                   pipeline::ObjectiveWorkspace ws;
                                   double J = 0;
                                   for (auto _ : s) {
                                     J = pipeline::objective(x, motions(), ws).value;
                                     benchmark::DoNotOptimize(J);
                                   }
                                   s.SetLabel("N_tot=" + std::to_string(design::screw_n_tot(x)) + " J=" + std::to_string(J));
                                   report(s, 1);
                                 })
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
