// bench_nn: one whole isometric-autoencoder training run of the paper's size (30 samples, batch 10,
// 1000 epochs = 3000 Adam steps, 120-64-32-2, MSE + 1e-7·L_iso) in lego, and the same training in
// PyTorch (CPU, torch.set_num_threads(1), float64 and float32, tests/torch_reference.py bench) in the
// same binary on the same data. The torch rows are skipped when no python3 with torch is found.
//
// Counters: flops = the arithmetic of one run (the matrix products of forward, backward, the exact
// Jacobian tangents and their adjoints, 2 per multiply-add, plus 12 per parameter per Adam step);
// BM_GemmPeak measures what this machine sustains on a large Eigen GEMM with the project's flags, and
// floor_ms = flops / that rate, the arithmetic floor of the run.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

#include <unistd.h>

#include <Eigen/Core>

#include "lego/nn/autoencoder.hpp"

#ifndef LEGO_TORCH_PYTHON
#define LEGO_TORCH_PYTHON ""  // CMake passes the python3 that imports torch, or ""
#endif

namespace {

using namespace lego;
using namespace lego::nn;

constexpr int kSamples = 30, kBatch = 10, kEpochs = 1000;
constexpr double kIsoWeight = 1e-7;

// 30 samples × 120 on a smooth 2-D manifold (the shape of data/robots_screw.csv).
const Eigen::Matrix<double, 120, Eigen::Dynamic>& bench_data() {
  static const Eigen::Matrix<double, 120, Eigen::Dynamic> X = [] {
    Rng rng(20260);
    Eigen::Matrix<double, 120, 3> abc;
    for (Eigen::Index i = 0; i < abc.size(); ++i) abc.data()[i] = rng.uniform(-1.5, 1.5);
    Eigen::Matrix<double, 120, Eigen::Dynamic> x(120, kSamples);
    for (int j = 0; j < kSamples; ++j) {
      const double u = rng.uniform(-1, 1), v = rng.uniform(-1, 1);
      x.col(j) = (abc.col(0) * u + abc.col(1) * v + abc.col(2)).array().sin().matrix();
    }
    return x;
  }();
  return X;
}

// Multiply-add count (×2) of one step of lego's algorithm for widths 120-64-32-m, batch n.
double flops_per_step(int m, int n, bool iso) {
  const double e01 = 120 * 64, e12 = 64 * 32, e23 = 32.0 * m;  // encoder; the decoder mirrors it
  const double sum = e01 + e12 + e23;
  double f = 2.0 * n * (sum + sum + (e12 + e23));   // encoder: forward, weight grads, input grads above layer 0
  f += 2.0 * n * (sum + sum + sum);                  // decoder on the batch: forward, weight grads, input grads
  if (iso) {
    const double c = n * (1.0 + m), t = double(n) * m;  // primal + tangent columns; tangent columns
    f += 2.0 * (c * (e23 + e12) + t * e01);             // forward through the hidden layers, J
    f += 2.0 * (t * e01 + t * e01);                     // output layer: weight grads, tangent adjoints
    f += 2.0 * (c * e12 + c * e12 + c * e23 + n * e23);  // hidden layers: weight grads, adjoints, dz
  }
  const double params = (sum + 64 + 32 + m) + (sum + 32 + 64 + 120);  // encoder + decoder
  return f + 12.0 * params;                                            // + Adam on every parameter
}

template <int Latent, class Scalar = double>
void train_once(Scalar iso_weight, benchmark::State& state) {
  using AE = AutoencoderTpl<Scalar, 120, 64, 32, Latent>;
  const Eigen::Matrix<Scalar, 120, Eigen::Dynamic> X = bench_data().cast<Scalar>();
  auto ae = std::make_unique<AE>();
  TrainOptionsTpl<Scalar> opt;
  opt.epochs = kEpochs;
  opt.batch_size = kBatch;
  opt.iso_weight = iso_weight;
  std::uint64_t seed = 0;
  Scalar last = 0;
  for (auto _ : state) {
    opt.seed = seed++;
    const TrainHistoryTpl<Scalar> h = train(*ae, X, opt);
    last = h.total.back();
    benchmark::DoNotOptimize(ae->decoder.params().data());
    benchmark::ClobberMemory();
  }
  const double steps = double(kEpochs) * ((kSamples + kBatch - 1) / kBatch);
  state.counters["steps"] = steps;
  state.counters["flops"] = steps * flops_per_step(Latent, kBatch, iso_weight != Scalar(0));
  state.counters["GFLOP/s"] = benchmark::Counter(steps * flops_per_step(Latent, kBatch, iso_weight != Scalar(0)) * 1e-9,
                                                 benchmark::Counter::kIsIterationInvariantRate);
  state.counters["final_loss"] = double(last);
}

// The paper's run: 120-64-32-2, w = 1e-7, 3000 steps (time of one whole run).
void BM_TrainIsoAE(benchmark::State& state) { train_once<2>(kIsoWeight, state); }
BENCHMARK(BM_TrainIsoAE)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same with latent 3, and the plain autoencoder (w = 0: no Jacobian term).
void BM_TrainIsoAE_Latent3(benchmark::State& state) { train_once<3>(kIsoWeight, state); }
BENCHMARK(BM_TrainIsoAE_Latent3)->Unit(benchmark::kMillisecond)->Iterations(3);
void BM_TrainAE(benchmark::State& state) { train_once<2>(0.0, state); }
BENCHMARK(BM_TrainAE)->Unit(benchmark::kMillisecond)->Iterations(3);
void BM_TrainIsoAE_f32(benchmark::State& state) { train_once<2, float>(float(kIsoWeight), state); }
BENCHMARK(BM_TrainIsoAE_f32)->Unit(benchmark::kMillisecond)->Iterations(3);

// What the machine sustains with these flags: a 384³ double GEMM in Eigen (single thread).
void BM_GemmPeak(benchmark::State& state) {
  const int n = 384;
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n), b = Eigen::MatrixXd::Random(n, n);
  Eigen::MatrixXd c(n, n);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * n * n * n * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_GemmPeak)->Unit(benchmark::kMillisecond);

// The python3 that imports torch, found when configuring (lego_find_python), or "".
std::string torch_python() { return LEGO_TORCH_PYTHON; }

// Runs tests/torch_reference.py bench on the benchmark data; reports its own loop's CPU time (python
// and torch start-up excluded) as manual time.
void torch_run(benchmark::State& state, const char* dtype, const char* jacobian) {
  static const std::string py = torch_python();
  if (py.empty()) {
    state.SkipWithError("no python3 with torch: PyTorch row skipped");
    for (auto _ : state) {}
    return;
  }
  const std::string data = "/tmp/lego_bench_nn_data_" + std::to_string(::getpid()) + ".txt";
  {
    std::ofstream f(data);
    const Eigen::IOFormat fmt(Eigen::FullPrecision, Eigen::DontAlignCols, " ", "\n");
    f << bench_data().transpose().format(fmt) << '\n';
  }
  const std::string cmd = "'" + py + "' '" + std::string(LEGO_SOURCE_DIR) + "/tests/torch_reference.py' bench '" +
                          data + "' --dtype " + dtype + " --jacobian " + jacobian + " --epochs " +
                          std::to_string(kEpochs) + " --batch " + std::to_string(kBatch) + " --iso-weight 1e-7";
  for (auto _ : state) {
    FILE* p = popen(cmd.c_str(), "r");
    double wall = -1, cpu = -1, loss = 0;
    long steps = 0;
    if (p) {
      if (std::fscanf(p, "seconds %lf steps %ld final_loss %lf cpu_seconds %lf", &wall, &steps, &loss, &cpu) != 4)
        cpu = -1;
      pclose(p);
    }
    if (cpu <= 0) {
      state.SkipWithError(("torch_reference.py bench failed: " + cmd).c_str());
      break;
    }
    // The loop's process CPU time (one thread): its wall time on an idle machine, and comparable with
    // the CPU column of the lego rows when other builds share the cores.
    state.SetIterationTime(cpu);
    state.counters["wall_s"] = wall;
    state.counters["steps"] = double(steps);
    state.counters["final_loss"] = loss;
  }
  std::remove(data.c_str());
}

// IRVAE's way to the exact Jacobian (jvp with the identity basis), float64 and float32.
void BM_TrainIsoAE_PyTorch_f64(benchmark::State& state) { torch_run(state, "float64", "jvp"); }
BENCHMARK(BM_TrainIsoAE_PyTorch_f64)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
void BM_TrainIsoAE_PyTorch_f32(benchmark::State& state) { torch_run(state, "float32", "jvp"); }
BENCHMARK(BM_TrainIsoAE_PyTorch_f32)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
// lego's algorithm written in torch (tangent columns pushed through the layers, autograd backward).
void BM_TrainIsoAE_PyTorch_f64_tangent(benchmark::State& state) { torch_run(state, "float64", "tangent"); }
BENCHMARK(BM_TrainIsoAE_PyTorch_f64_tangent)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
