// What a search costs on its own, per proposal: a whole 46-evaluation run (the paper's budget) of VOO
// with the paper's settings and of CMA-ES with Hansen's defaults, in 2-D and in the Baseline's 120-D,
// on a function that costs nothing (a shifted sphere), so the time is the method's ask and tell. The
// counter us_per_proposal is the run's wall time / 46. docs/search.md: the budget is ≤ 1 ms.
#include <benchmark/benchmark.h>

#include <chrono>

#include "lego/core/rng.hpp"
#include "lego/opt/box.hpp"
#include "lego/opt/cmaes.hpp"
#include "lego/opt/voo.hpp"
#include "lego/pipeline/protocol.hpp"

using namespace lego;

namespace {

double sphere(const Eigen::Ref<const Eigen::VectorXd>& z) { return (z.array() - 1.0).square().sum(); }

// Runs `search` (one whole run from Rng(7), returning its best value) for the measured loop and reports
// the run's time per proposal in µs: seconds per run / evaluations.
template <class Search>
void measure(benchmark::State& state, int evaluations, Search&& search) {
  double best = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    Rng rng(7);
    best = search(rng);
    benchmark::DoNotOptimize(best);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["us_per_proposal"] = 1e6 * seconds / double(state.iterations()) / evaluations;
}

opt::Box paper_box(int d) { return opt::Box::cube(d, -pipeline::paper_box_half_width, pipeline::paper_box_half_width); }

void BM_Voo_Run46(benchmark::State& state) {
  const opt::Box box = paper_box(int(state.range(0)));
  const opt::VooOptions options = pipeline::paper_voo_options();
  measure(state, options.n_init + options.iterations, [&](Rng& rng) { return opt::minimize(sphere, box, options, rng).best_value; });
}
BENCHMARK(BM_Voo_Run46)->Arg(2)->Arg(120)->Unit(benchmark::kMicrosecond);

void BM_CmaEs_Run46(benchmark::State& state) {
  const opt::Box box = paper_box(int(state.range(0)));
  opt::CmaEsOptions options;
  options.evaluations = 46;
  measure(state, options.evaluations, [&](Rng& rng) { return opt::minimize_cmaes(sphere, box, options, rng).best_value; });
}
BENCHMARK(BM_CmaEs_Run46)->Arg(2)->Arg(120)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
