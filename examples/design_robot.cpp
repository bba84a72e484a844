// design_robot: a user's motions in, the upper body that performs them best out (docs/design_robot.md).
//
//   design_robot --motion A.bvh [--motion B.bvh --weight 2 ...] [--skeleton auto|FAMILY|MAP.tsv]
//                [--units auto|m|cm|mm|inch|foot|cmu] [--fps 15] [--model screw_isoae|...]
//                [--method voo|cmaes|lego_plus] [--evaluations 46] [--seeds 10] [--latent FILE]
//                [--threads N] --out DIR
//
// Prepares the motions (a BVH of any naming family and unit, or the embedded wave | dance | swim),
// searches the latent space over the seeds and keeps the best design; writes into DIR best.xml
// (MJCF), best.urdf (the same robot), viewer.html, convergence.svg, evaluations.csv and report.md.
// The files are the same bytes for any --threads and, under `mpirun -np K`, any K. Progress on
// stderr; the last stdout line is "J=… PA-MPJPE_mm=… N_tot=… evaluations=… seconds=…".
// Exit code 0 on success, 1 on an error, 2 on bad arguments. The pipeline is the library's
// (pipeline/design_robot.hpp, report/design_robot_files.hpp); this file is its command line.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "lego/pipeline/design_robot.hpp"
#include "lego/report/design_robot_files.hpp"
#include "progress.hpp"
#ifdef LEGO_HAVE_MPI
#include "lego/core/mpi_map.hpp"
#endif

namespace {

using namespace lego;
using namespace lego::pipeline;

struct Options {
  DesignRobotOptions run;
  std::string source = LEGO_SOURCE_DIR, out, collisions = "off", torque = "off";
  bool quiet = false;
};

Options parse(int argc, char** argv) {
  Options o;
  DesignRobotOptions& r = o.run;
  // The command as report.md shows it: without the options that cannot change a result, so the files
  // are the same bytes whatever they were.
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quiet" || a.rfind("--threads=", 0) == 0 || a.rfind("--out=", 0) == 0) continue;
    if ((a == "--threads" || a == "--out") && i + 1 < argc) {
      ++i;
      continue;
    }
    r.command += (r.command.empty() ? "design_robot" : " " + a);
  }
  std::vector<std::string> models;
  for (Method m : design_robot_spaces) models.push_back(method_name(m));
  lego_examples::cli::Parser p("design_robot",
                               "A user's motions in, the upper body that performs them best out: searches the latent design\n"
                               "space and writes best.xml (MJCF), best.urdf, viewer.html, convergence.svg, evaluations.csv and\n"
                               "report.md into --out (docs/design_robot.md).",
                               "--motion FILE [--motion FILE --weight W ...] --out DIR [options]");
  p.each("--motion", "FILE", "a BVH file, an embedded motion (wave, dance, swim) or a motion CSV; repeat for a set (required)",
         [&](const std::string& v) { r.motions.push_back(v), r.weights.push_back(1.0); });
  p.each("--weight", "W", "the weight of the preceding --motion's PA-MPJPE in J", [&](const std::string& v) {
    if (r.motions.empty()) p.fail("--weight must follow a --motion");
    r.weights.back() = p.parse_double("--weight", v, 0, 1e6);
  }).defaults("1");
  p.out(o.out, "where the robot and the report go").required();
  p.value("--skeleton", r.read.skeleton, "auto|FAMILY|MAP", "the BVH joint names: detected, a family (motionbuilder, mixamo, daz, cmu_asf, smpl), or a two-column map file");
  p.value("--units", r.read.units, "auto|UNIT", "the BVH length unit: detected from the skeleton's height, or m, cm, mm, inch, foot, cmu");
  p.fps(r.read.fps, "15, the paper's rate; a file within 0.1 % of it keeps its frames");
  p.choice("--model", r.model, models, "the design space: a latent model of the paper or the 120-D screw vectors");
  p.choice("--method", r.method, std::vector<std::string>(std::begin(design_robot_searches), std::end(design_robot_searches)),
           "the search: the paper's VOO or CMA-ES over [-15, 15]^d, or lego_plus (CMA-ES in the robots' codes' box, docs/search.md)");
  p.choice("--collisions", o.collisions, {"on", "off"},
           "on: feasible designs (docs/feasibility.md): link volumes kept apart by the IK, the dataset's joint ranges, 1 mm per % of frames in collision in J");
  p.choice("--torque", o.torque, {"on", "off"}, "on: 20 mm per unit of peak joint torque / the dataset's budget in J, the robot at the performer's size (docs/dynamics.md)");
  p.value("--evaluations", r.evaluations, "N", "full objective evaluations per seed", 2, 100000);
  p.value("--seeds", r.seeds, "N", "independent searches; the best design over them is kept", 1, 10000);
  p.value("--master-seed", r.master_seed, "S", "the seed the searches' seeds derive from (the paper's experiments: 123456789)", 0, (1ll << 62));
  p.value("--latent", r.latent, "FILE", "the --model's weights from train_latent (model.txt) instead of the paper's").defaults("the paper's, trained at start");
  p.value("--source", o.source, "DIR", "the source tree (data/ is read from it)").defaults("this build's source tree");
  p.threads(r.threads);
  p.quiet(o.quiet);
  p.parse(argc, argv);
  if (r.motions.empty()) p.fail("--motion FILE is required");
  r.collisions = o.collisions == "on";
  r.torque = o.torque == "on";
  r.data_dir = o.source + "/data";
  return o;
}

using Clock = std::chrono::steady_clock;

int run(const Options& o, int rank, int ranks) {
  const auto t0 = Clock::now();
  const DesignRobotOptions& r = o.run;
  check_design_robot_options(r);
  lego_examples::Progress progress("design_robot", o.quiet || rank != 0);
  progress.plan({{"motions", 1}, {"latent models", 4}, {"search", 94}, {"files", 1}});

  progress.begin("motions");
  std::vector<UserMotion> motions = load_design_motions(r);
  for (const UserMotion& u : motions)
    progress.note(u.name + ": " + std::to_string(u.motion.num_frames()) + " frames, skeleton " + u.skeleton + ", units " + u.units +
                  (u.motion.tpose_dropped ? ", T-pose first frame dropped" : ""));
  progress.end();

  progress.begin("latent models");
  const LatentModels models = design_latent_models(r);
  progress.end();

  TaskRunnerTpl<double> runner;
#ifdef LEGO_HAVE_MPI
  if (ranks > 1)  // r.threads workers per rank, as the default runner has
    runner = [threads = r.threads](int n, const std::function<TaskScore(int, int)>& evaluate, std::vector<TaskScore>& out) {
      mpi_map(n, threads, MPI_COMM_WORLD, evaluate, pack_task_score<double>, unpack_task_score<double>, out);
    };
#endif
  progress.note("searching " + std::string(method_label(design_robot_space(r.model))) + " with " + r.method + ": " +
                std::to_string(r.seeds) + " seeds x " + std::to_string(r.evaluations) + " evaluations" +
                (ranks > 1 ? " over " + std::to_string(ranks) + " MPI ranks" : ""));
  progress.begin("search");
  const DesignRobotResult result = design_robot(
      r, std::move(motions), models, [&](double fraction, const std::string& line) { progress.update(fraction, line); }, runner);
  progress.end();
  progress.begin("files");
  if (rank == 0) report::write_design_robot_files(result, o.out);
  progress.end();
  if (rank == 0) {
    std::string list;
    for (const auto& f : report::design_robot_file_names()) list += (list.empty() ? "" : ", ") + f;
    progress.note("wrote " + o.out + " (" + list + ")");
    std::printf("J=%.4f PA-MPJPE_mm=%.4f N_tot=%d evaluations=%zu seconds=%.2f\n", result.J.value, result.J.pa_mpjpe_sum_mm,
                result.best.n_tot, result.study.evaluations.size(), std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int rank = 0, ranks = 1;
#ifdef LEGO_HAVE_MPI
  // Only under a launcher: a plain run never starts MPI (no singleton startup, no daemon).
  const bool mpi = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
  if (mpi) {
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  }
#endif
  const Options o = parse(argc, argv);
  int code = 1;
  try {
    code = run(o, rank, ranks);
  } catch (const std::exception& e) {
    std::cerr << "design_robot: " << e.what() << "\n";
#ifdef LEGO_HAVE_MPI
    if (mpi && ranks > 1) MPI_Abort(MPI_COMM_WORLD, 1);
#endif
  }
#ifdef LEGO_HAVE_MPI
  if (mpi) MPI_Finalize();
#endif
  return code;
}
