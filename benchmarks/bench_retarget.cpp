// One objective evaluation J = Σ PA-MPJPE + 3.5·N_tot over the three CMU motions at 15 fps:
// the 20-joint test humanoid (a Model), and decoded designs (decode + retarget + PA-MPJPE) of curated
// robots; then a batch of designs on 1 and 2 threads (opt::evaluate_batch), which must give
// identical values — the run aborts otherwise. Target: ≤ 5 ms per motion on one core.
// BM_Evaluate_LatentUniform: the designs the search really evaluates — decoded from a fixed seeded set
// of uniform samples of the paper's latent box (Screw + IsoAE, trained as reproduce_paper trains it),
// and the Baseline's uniform 120-D samples — per retargeted frame, with the IK iterations per frame
// as a histogram and the IK statuses, so the cost is explained, not guessed.
// Feasibility (docs/feasibility.md), on the 20-joint humanoid dressed in its link volumes
// (design/link_volumes.hpp) over the frames of the CMU dance retargeted onto it:
// BM_SelfCollision, the check of one frame (every checked pair's exact distance where the bounding
// spheres allow it, after fk), target ≤ 2 µs, beside MuJoCo's mj_collision on design_mjcf's file of
// the same robot and frames (each frame's geom poses restored first, a 3 KB copy, counted);
// BM_RetargetFrame plain and with the collision-aware IK, per frame, target ≤ 2 × plain.
// BM_InverseDynamics: fk + RNEA from q, q̇, q̈ to τ of the same robot with its link volumes' mass,
// target ≤ 0.5 µs and ≥ 5 × MuJoCo's mj_kinematics + mj_comPos + mj_comVel + mj_rne on its file.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "../tests/support/random_models.hpp"
#include "lego/design/curation.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/dynamics/rnea.hpp"
#include "lego/io/csv.hpp"
#include "lego/opt/batch_evaluate.hpp"
#include "lego/opt/box.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/report/design_mjcf.hpp"

#ifdef LEGO_HAVE_MUJOCO
#include <cstring>
#include <filesystem>
#include <fstream>

#include <mujoco/mujoco.h>
#endif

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

void count_motions(benchmark::State& state, int evaluations_per_iteration) {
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
  count_motions(state, 1);
}
BENCHMARK(BM_Objective_Humanoid)->Unit(benchmark::kMillisecond);

// The same with the torque term: joint torques along every retargeted motion (target ≤ 1.2 × above).
void BM_Objective_Humanoid_Torques(benchmark::State& state) {
  const kinematics::Model model = testing::humanoid_upper_body();
  pipeline::ObjectiveWorkspace ws;
  pipeline::ObjectiveOptions options;
  options.torques = true;
  double T = 0;
  for (auto _ : state) {
    T = pipeline::objective(model, 20, motions(), ws, options).peak_torque;
    benchmark::DoNotOptimize(T);
  }
  state.SetLabel("sum of peak torques " + std::to_string(T) + " N m");
  count_motions(state, 1);
}
BENCHMARK(BM_Objective_Humanoid_Torques)->Unit(benchmark::kMillisecond);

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
  count_motions(state, int(X.cols()));
}
BENCHMARK(BM_Objective_Batch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The paper's latent models, trained once as reproduce_paper trains them (seeded: the same models).
const pipeline::LatentModels& latent_models() {
  static const pipeline::LatentModels models = [] {
    const std::string data = std::string(LEGO_SOURCE_DIR) + "/data/";
    const Eigen::MatrixXd screw = io::load_csv_table(data + "robots_screw.csv").values.transpose();
    const Eigen::MatrixXd dh = io::load_csv_table(data + "robots_dh.csv").values.transpose();
    return pipeline::train_latent_models(screw, dh, pipeline::LatentTrainOptions{});
  }();
  return models;
}

// J of 32 fixed uniform samples of method m's box on the motion set, each design timed on its own:
// counters us_per_frame (median over the designs; also the mean and the slowest), the share of frames
// by IK iterations (it_1, it_2_3, it_4_7, it_8_15, it_16_31, it_32_up) and by status, N_tot's mean.
void BM_Evaluate_LatentUniform(benchmark::State& state) {
  const pipeline::Method m = pipeline::Method(state.range(0));
  const int samples = 32, d = pipeline::method_dim(m);
  const opt::Box box = opt::Box::cube(d, -pipeline::paper_box_half_width, pipeline::paper_box_half_width);
  Eigen::MatrixXd Z(d, samples);
  Rng rng(20261217);
  for (int i = 0; i < samples; ++i) opt::sample_uniform(box, rng, Z.col(i));
  const pipeline::MotionSet set{"set", motions()};
  const pipeline::LatentModels& models = latent_models();
  pipeline::ObjectiveWorkspace ws;
  std::vector<double> us_per_frame(std::size_t(samples), 0);
  std::array<double, 6> bins{};
  std::array<double, retarget::num_ik_statuses> statuses{};
  double frames = 0, n_tot = 0, failed = 0;
  for (auto _ : state) {
    bins.fill(0);
    statuses.fill(0);
    frames = n_tot = failed = 0;
    for (int i = 0; i < samples; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const pipeline::ObjectiveValue J = pipeline::evaluate_method(models, m, Z.col(i), set, ws);
      const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      benchmark::DoNotOptimize(J.value);
      if (!J.ok()) {
        ++failed;
        continue;
      }
      n_tot += J.n_tot;
      int F = 0;
      for (const auto& r : ws.results) {
        F += r.num_frames();
        for (int f = 0; f < r.num_frames(); ++f) {
          const int it = r.iterations[std::size_t(f)];
          ++bins[std::size_t(it <= 1 ? 0 : it <= 3 ? 1 : it <= 7 ? 2 : it <= 15 ? 3 : it <= 31 ? 4 : 5)];
          ++statuses[std::size_t(r.status[std::size_t(f)])];
        }
      }
      frames += F;
      us_per_frame[std::size_t(i)] = us / F;
    }
  }
  std::vector<double> sorted = us_per_frame;
  std::sort(sorted.begin(), sorted.end());
  double mean = 0;
  for (double v : sorted) mean += v / samples;
  state.counters["us_per_frame"] = sorted[sorted.size() / 2];
  state.counters["us_per_frame_mean"] = mean;
  state.counters["us_per_frame_max"] = sorted.back();
  const char* bin_names[] = {"it_1", "it_2_3", "it_4_7", "it_8_15", "it_16_31", "it_32_up"};
  for (std::size_t b = 0; b < bins.size(); ++b) state.counters[bin_names[b]] = bins[b] / frames;
  const char* status_names[] = {"converged", "max_iterations", "stalled_at_limits", "unreachable"};
  for (std::size_t k = 0; k < statuses.size(); ++k) state.counters[status_names[k]] = statuses[k] / frames;
  state.counters["N_tot"] = n_tot / (samples - failed);
  state.SetLabel(std::string(pipeline::method_name(m)) + ", " + std::to_string(samples) + " uniform samples, " +
                 std::to_string(int(failed)) + " failed");
}
BENCHMARK(BM_Evaluate_LatentUniform)
    ->Arg(int(pipeline::Method::screw_isoae))
    ->Arg(int(pipeline::Method::baseline))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// ---- Feasibility: the humanoid in its link volumes, over the dance retargeted onto it ----
struct Dressed {
  kinematics::Model model = testing::humanoid_upper_body();
  geometry::CollisionModel collision = design::design_collision_model(model);
  retarget::RetargetResult dance;  // plain IK
  Dressed() {
    retarget::RetargetWorkspace ws(model, {}, collision);
    retarget::retarget(model, ws, motions()[1], dance);
  }
};
const Dressed& dressed() {
  static const Dressed d;
  return d;
}

void BM_SelfCollision(benchmark::State& state) {
  const Dressed& h = dressed();
  const int F = h.dance.num_frames();
  std::vector<kinematics::Data> poses(std::size_t(F), kinematics::Data(h.model));
  for (int f = 0; f < F; ++f) kinematics::fk(h.model, poses[std::size_t(f)], h.dance.joints.col(f));
  geometry::CollisionData cd(h.collision);
  int f = 0;
  long colliding = 0;
  for (auto _ : state) {
    const auto r = geometry::self_collision(h.model, poses[std::size_t(f)], h.collision, cd);
    colliding += r.colliding;
    benchmark::DoNotOptimize(r.min_distance);
    if (++f == F) f = 0;
  }
  state.SetLabel(std::to_string(h.collision.num_capsules()) + " capsules, " + std::to_string(h.collision.num_pairs()) + " pairs, " +
                 std::to_string(h.dance.collision_frames) + "/" + std::to_string(F) + " frames in collision");
  benchmark::DoNotOptimize(colliding);
}
BENCHMARK(BM_SelfCollision)->Unit(benchmark::kMicrosecond);

#ifdef LEGO_HAVE_MUJOCO
void BM_SelfCollision_MuJoCo(benchmark::State& state) {
  const Dressed& h = dressed();
  const auto path = std::filesystem::temp_directory_path() / "lego_bench_self_collision.xml";
  std::ofstream(path) << report::design_mjcf(h.model, "humanoid", 1.0);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.string().c_str(), nullptr, error, sizeof error);
  if (!m) {
    state.SkipWithError(error);
    return;
  }
  mjData* d = mj_makeData(m);
  const int F = h.dance.num_frames();
  std::vector<mjtNum> xpos(std::size_t(F) * 3 * std::size_t(m->ngeom)), xmat(std::size_t(F) * 9 * std::size_t(m->ngeom));
  for (int f = 0; f < F; ++f) {
    for (int j = 0; j < h.model.num_joints(); ++j)
      d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, h.model.joint(j).name.c_str())]] = h.dance.joints(j, f);
    mj_kinematics(m, d);
    std::memcpy(&xpos[std::size_t(f) * 3 * m->ngeom], d->geom_xpos, sizeof(mjtNum) * 3 * m->ngeom);
    std::memcpy(&xmat[std::size_t(f) * 9 * m->ngeom], d->geom_xmat, sizeof(mjtNum) * 9 * m->ngeom);
  }
  int f = 0;
  long contacts = 0;
  for (auto _ : state) {
    std::memcpy(d->geom_xpos, &xpos[std::size_t(f) * 3 * m->ngeom], sizeof(mjtNum) * 3 * m->ngeom);
    std::memcpy(d->geom_xmat, &xmat[std::size_t(f) * 9 * m->ngeom], sizeof(mjtNum) * 9 * m->ngeom);
    mj_collision(m, d);
    contacts += d->ncon;
    if (++f == F) f = 0;
  }
  benchmark::DoNotOptimize(contacts);
  state.SetLabel(std::to_string(m->ngeom) + " geoms (" + std::to_string(m->nexclude) + " excluded body pairs)");
  mj_deleteData(d);
  mj_deleteModel(m);
  std::filesystem::remove(path);
}
BENCHMARK(BM_SelfCollision_MuJoCo)->Unit(benchmark::kMicrosecond);
#endif

// Inverse dynamics of the humanoid's design model (its link volumes' mass, design_dynamic_model) at
// the dance's frames with central-difference velocities and accelerations: lego's fk + RNEA, and
// MuJoCo's mj_kinematics + mj_comPos + mj_comVel + mj_rne on design_mjcf's file of it (the same
// inertials), from q, q̇, q̈ to τ.
struct DanceDynamics {
  kinematics::Model model = design::design_dynamic_model(dressed().model, 1.0);
  Eigen::MatrixXd q, v, a;
  DanceDynamics() {
    const Eigen::MatrixXd& Q = dressed().dance.joints;
    const double h = motions()[1].frame_time;
    const Eigen::Index F = Q.cols() - 2;
    q = Q.middleCols(1, F);
    v = (Q.rightCols(F) - Q.leftCols(F)) / (2 * h);
    a = (Q.rightCols(F) - 2 * Q.middleCols(1, F) + Q.leftCols(F)) / (h * h);
  }
};
const DanceDynamics& dance_dynamics() {
  static const DanceDynamics d;
  return d;
}

void BM_InverseDynamics(benchmark::State& state) {
  const DanceDynamics& d = dance_dynamics();
  kinematics::Data data(d.model);
  Eigen::VectorXd tau(d.model.num_joints());
  const Eigen::Vector3d g = dynamics::standard_gravity();
  Eigen::Index f = 0;
  for (auto _ : state) {
    dynamics::rnea(d.model, data, d.q.col(f), d.v.col(f), d.a.col(f), g, tau);
    benchmark::DoNotOptimize(tau.data());
    if (++f == d.q.cols()) f = 0;
  }
}
BENCHMARK(BM_InverseDynamics)->Unit(benchmark::kMicrosecond);

#ifdef LEGO_HAVE_MUJOCO
void BM_InverseDynamics_MuJoCo(benchmark::State& state) {
  const DanceDynamics& d = dance_dynamics();
  const auto path = std::filesystem::temp_directory_path() / "lego_bench_rnea.xml";
  std::ofstream(path) << report::design_mjcf(dressed().model, "humanoid", 1.0);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.string().c_str(), nullptr, error, sizeof error);
  std::filesystem::remove(path);
  if (!m) {
    state.SkipWithError(error);
    return;
  }
  m->opt.gravity[2] = -9.81;
  mjData* md = mj_makeData(m);
  std::vector<int> adr(std::size_t(d.model.num_joints())), dof(adr.size());
  for (int j = 0; j < d.model.num_joints(); ++j) {
    const int id = mj_name2id(m, mjOBJ_JOINT, d.model.joint(j).name.c_str());
    adr[std::size_t(j)] = m->jnt_qposadr[id];
    dof[std::size_t(j)] = m->jnt_dofadr[id];
  }
  std::vector<mjtNum> tau(std::size_t(m->nv));
  Eigen::Index f = 0;
  for (auto _ : state) {
    for (int j = 0; j < d.model.num_joints(); ++j) {
      md->qpos[adr[std::size_t(j)]] = d.q(j, f);
      md->qvel[dof[std::size_t(j)]] = d.v(j, f);
      md->qacc[dof[std::size_t(j)]] = d.a(j, f);
    }
    mj_kinematics(m, md);
    mj_comPos(m, md);
    mj_comVel(m, md);
    mj_rne(m, md, 1, tau.data());
    benchmark::DoNotOptimize(tau.data());
    if (++f == d.q.cols()) f = 0;
  }
  mj_deleteData(md);
  mj_deleteModel(m);
}
BENCHMARK(BM_InverseDynamics_MuJoCo)->Unit(benchmark::kMicrosecond);
#endif

// Arg 0: the paper's IK; 1: collision-aware. Per frame of the dance.
void BM_RetargetFrame(benchmark::State& state) {
  const Dressed& h = dressed();
  retarget::RetargetWorkspace ws(h.model, {}, h.collision);
  retarget::RetargetOptions options;
  options.collision.enabled = state.range(0) == 1;
  retarget::RetargetResult r;
  for (auto _ : state) {
    retarget::retarget(h.model, ws, motions()[1], r, options);
    benchmark::DoNotOptimize(r.joints.data());
  }
  const int F = motions()[1].num_frames();
  state.counters["frame"] = benchmark::Counter(double(F) * double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["iterations_per_frame"] = double(r.ik.iterations) / F;
  state.SetLabel(std::to_string(r.collision_frames) + "/" + std::to_string(F) + " frames in collision");
}
BENCHMARK(BM_RetargetFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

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
                                   count_motions(s, 1);
                                 })
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
