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
// Exit code 0 on success, 1 on an error, 2 on bad arguments.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "lego/paper.hpp"
#include "lego/pipeline/user_motion.hpp"
#include "lego/report/design_report.hpp"
#include "lego/report/design_urdf.hpp"
#include "progress.hpp"
#ifdef LEGO_HAVE_MPI
#include "lego/core/mpi_map.hpp"
#endif

namespace {

using namespace lego;
using namespace lego::pipeline;
namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> motions;
  std::vector<double> weights;
  UserMotionOptions read;
  std::string model = "screw_isoae", method = "voo", latent, out, source = LEGO_SOURCE_DIR, command, collisions = "off", torque = "off";
  int evaluations = 46, seeds = 10, threads = 2;
  std::uint64_t master_seed = paper_master_seed;
  bool quiet = false;
};

const Method spaces[] = {Method::screw_isoae, Method::screw_ae, Method::screw_isoae_3d, Method::dh_isoae, Method::baseline};

Options parse(int argc, char** argv) {
  Options o;
  // The command as report.md shows it: without the options that cannot change a result, so the files
  // are the same bytes whatever they were.
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quiet" || a.rfind("--threads=", 0) == 0 || a.rfind("--out=", 0) == 0) continue;
    if ((a == "--threads" || a == "--out") && i + 1 < argc) {
      ++i;
      continue;
    }
    o.command += (o.command.empty() ? "design_robot" : " " + a);
  }
  std::vector<std::string> models;
  for (Method m : spaces) models.push_back(method_name(m));
  lego_examples::cli::Parser p("design_robot",
                               "A user's motions in, the upper body that performs them best out: searches the latent design\n"
                               "space and writes best.xml (MJCF), best.urdf, viewer.html, convergence.svg, evaluations.csv and\n"
                               "report.md into --out (docs/design_robot.md).",
                               "--motion FILE [--motion FILE --weight W ...] --out DIR [options]");
  p.each("--motion", "FILE", "a BVH file, an embedded motion (wave, dance, swim) or a motion CSV; repeat for a set (required)",
         [&](const std::string& v) { o.motions.push_back(v), o.weights.push_back(1.0); });
  p.each("--weight", "W", "the weight of the preceding --motion's PA-MPJPE in J", [&](const std::string& v) {
    if (o.motions.empty()) p.fail("--weight must follow a --motion");
    o.weights.back() = p.parse_double("--weight", v, 0, 1e6);
  }).defaults("1");
  p.out(o.out, "where the robot and the report go").required();
  p.value("--skeleton", o.read.skeleton, "auto|FAMILY|MAP", "the BVH joint names: detected, a family (motionbuilder, mixamo, daz, cmu_asf, smpl), or a two-column map file");
  p.value("--units", o.read.units, "auto|UNIT", "the BVH length unit: detected from the skeleton's height, or m, cm, mm, inch, foot, cmu");
  p.fps(o.read.fps, "15, the paper's rate; a file within 0.1 % of it keeps its frames");
  p.choice("--model", o.model, models, "the design space: a latent model of the paper or the 120-D screw vectors");
  p.choice("--method", o.method, {"voo", "cmaes", "lego_plus"},
           "the search: the paper's VOO or CMA-ES over [-15, 15]^d, or lego_plus (CMA-ES in the robots' codes' box, docs/search.md)");
  p.choice("--collisions", o.collisions, {"on", "off"},
           "on: feasible designs (docs/feasibility.md): link volumes kept apart by the IK, the dataset's joint ranges, 1 mm per % of frames in collision in J");
  p.choice("--torque", o.torque, {"on", "off"}, "on: 1 mm per N·m of peak joint torque in J, the robot at the performer's size (docs/dynamics.md)");
  p.value("--evaluations", o.evaluations, "N", "full objective evaluations per seed", 2, 100000);
  p.value("--seeds", o.seeds, "N", "independent searches; the best design over them is kept", 1, 10000);
  p.value("--master-seed", o.master_seed, "S", "the seed the searches' seeds derive from (the paper's experiments: 123456789)", 0, (1ll << 62));
  p.value("--latent", o.latent, "FILE", "the --model's weights from train_latent (model.txt) instead of the paper's").defaults("the paper's, trained at start");
  p.value("--source", o.source, "DIR", "the source tree (data/ is read from it)").defaults("this build's source tree");
  p.threads(o.threads);
  p.quiet(o.quiet);
  p.parse(argc, argv);
  if (o.motions.empty()) p.fail("--motion FILE is required");
  return o;
}

using Clock = std::chrono::steady_clock;

// The paper's latent models (trained from the embedded dataset with the fixed seed, as the main job
// does), the --model's replaced by --latent when given.
LatentModels latent_models(const Options& o, Method space) {
  const io::CsvTable screw = io::load_csv_table(o.source + "/data/robots_screw.csv");
  const io::CsvTable dh = io::load_csv_table(o.source + "/data/robots_dh.csv");
  LatentTrainOptions lt;
  lt.threads = o.threads;
  lt.only = {space};
  if (!o.latent.empty()) lt.epochs = 0;  // replaced below
  LatentModels m = train_latent_models(screw.values.transpose(), dh.values.transpose(), lt);
  if (o.latent.empty()) return m;
  switch (space) {
    case Method::screw_isoae: m.screw_isoae.load_file(o.latent), m.codes[0] = m.screw_isoae.encode_columns(screw.values.transpose()); break;
    case Method::screw_ae: m.screw_ae.load_file(o.latent), m.codes[1] = m.screw_ae.encode_columns(screw.values.transpose()); break;
    case Method::screw_isoae_3d: m.screw_isoae_3d.load_file(o.latent), m.codes[2] = m.screw_isoae_3d.encode_columns(screw.values.transpose()); break;
    case Method::dh_isoae: m.dh_isoae.load_file(o.latent), m.codes[3] = m.dh_isoae.encode_columns(dh.values.transpose()); break;
    default: throw InvalidArgument("--latent: the baseline has no latent model");
  }
  return m;
}

int run(const Options& o, int rank, int ranks) {
  const auto t0 = Clock::now();
  lego_examples::Progress progress("design_robot", o.quiet || rank != 0);
  progress.plan({{"motions", 1}, {"latent models", 4}, {"search", 94}, {"files", 1}});
  Method space = Method::screw_isoae;
  for (Method m : spaces)
    if (o.model == method_name(m)) space = m;

  progress.begin("motions");
  std::vector<UserMotion> motions;
  std::vector<retarget::HumanMotion> prepared;
  std::vector<std::string> names;
  for (const std::string& spec : o.motions) {
    motions.push_back(load_user_motion(spec, o.read, o.source + "/data/motions"));
    const UserMotion& u = motions.back();
    prepared.push_back(u.motion);
    names.push_back(u.name);
    progress.note(u.name + ": " + std::to_string(u.motion.num_frames()) + " frames, skeleton " + u.skeleton + ", units " + u.units +
                  (u.motion.tpose_dropped ? ", T-pose first frame dropped" : ""));
  }
  progress.end();

  progress.begin("latent models");
  const LatentModels models = latent_models(o, space);
  progress.end();

  double neck = 0;  // the robot at the performer's size: base-to-neck as the mean pelvis-to-neck distance
  int frames = 0;
  for (const auto& m : prepared)
    for (int f = 0; f < m.num_frames(); ++f) neck += m.neck.col(f).norm(), ++frames;
  DesignStudyOptions so;
  so.method = space;
  so.evaluations = o.evaluations;
  ExperimentOptions& eo = so.experiment;
  eo.runs = o.seeds;
  eo.threads = o.threads;
  eo.master_seed = o.master_seed;
  eo.voo.n_init = std::min(eo.voo.n_init, o.evaluations);
  eo.search = o.method == "lego_plus" ? lego_plus_search() : SearchSpec{o.method == "cmaes" ? SearchAlgorithm::cmaes : SearchAlgorithm::voo};
  eo.objective.weights = o.weights;
  if (o.collisions == "on") enable_feasibility(eo.objective, design::load_joint_ranges(o.source + "/data/joint_ranges.csv"));
  if (o.torque == "on") eo.objective.torques = true, eo.objective.torque_base_to_neck = neck / frames, eo.objective.lambda_torque = 1;
  eo.progress = [&](double fraction, const std::string& line) { progress.update(fraction, line); };
#ifdef LEGO_HAVE_MPI
  if (ranks > 1)  // o.threads workers per rank, as the default runner has
    so.runner = [threads = o.threads](int n, const std::function<TaskScore(int, int)>& evaluate, std::vector<TaskScore>& out) {
      mpi_map(n, threads, MPI_COMM_WORLD, evaluate, pack_task_score<double>, unpack_task_score<double>, out);
    };
#endif
  progress.note("searching " + std::string(method_label(space)) + " with " + o.method + ": " + std::to_string(o.seeds) + " seeds x " +
                std::to_string(o.evaluations) + " evaluations" + (ranks > 1 ? " over " + std::to_string(ranks) + " MPI ranks" : ""));
  progress.begin("search");
  const DesignStudy study = design_study(models, prepared, so);
  progress.end();
  const StudyEvaluation* best = study.best();
  if (!best) throw Error("no design could be scored: " + (study.runs.empty() ? std::string() : study.runs.front().first_failure));
  progress.begin("files");
  auto d = method_design(models, space, best->z);
  prepare_design(d, eo.objective);
  const double scale = report::base_to_neck_scale(d.model, neck / frames);
  ObjectiveWorkspace ws;
  const ObjectiveValue J = objective(d.model, d.n_tot, prepared, ws, eo.objective);
  const fs::path out(o.out);
  const std::vector<std::string> files = {"best.xml", "best.urdf", "viewer.html", "convergence.svg", "pareto.svg", "evaluations.csv", "report.md"};
  if (rank == 0) {
    using lego_examples::cli::write_file;
    write_file(out / "best.xml", report::design_mjcf(d.model, "best", scale));
    write_file(out / "best.urdf", report::design_urdf(d.model, "best", scale));
    std::string title = "design_robot: ";
    for (std::size_t m = 0; m < names.size(); ++m) title += (m ? ", " : "") + names[m];
    write_file(out / "viewer.html", report::viewer_html(d.model, retarget::concatenate(prepared), retarget::concatenate(ws.results),
                                                        title + " (N_tot = " + std::to_string(d.n_tot) + ", J = " +
                                                            plot::format("%.1f", J.value) + ")"));
    std::vector<report::ConvergenceSeries> series{{std::string(method_label(space)) + ", " + o.method, {}}};
    for (const auto& r : study.runs) series.front().runs.push_back(r.best_so_far);
    write_file(out / "convergence.svg",
               report::convergence_svg(series, {}, title + ": mean best-so-far J over " + std::to_string(o.seeds) + " seeds"));
    write_file(out / "pareto.svg", report::study_pareto_svg(study, eo.objective.collisions, eo.objective.torques, title + ": evaluated designs"));
    write_file(out / "evaluations.csv", report::evaluations_csv(study, names));
    report::DesignReport rep;
    rep.command = o.command;
    rep.motions = motions;
    rep.weights = o.weights;
    rep.space = method_label(space);
    rep.search = o.method == "lego_plus" ? "lego_plus (CMA-ES in the codes' box)" : o.method == "cmaes" ? "CMA-ES over the paper's box" : "VOO over the paper's box";
    rep.study = &study;
    rep.robot = &d.model;
    rep.metres_per_unit = scale;
    rep.files = files;
    write_file(out / "report.md", report::design_report_md(rep));
  }
  progress.end();
  if (rank == 0) {
    std::string list;
    for (const auto& f : files) list += (list.empty() ? "" : ", ") + f;
    progress.note("wrote " + out.string() + " (" + list + ")");
    std::printf("J=%.4f PA-MPJPE_mm=%.4f N_tot=%d evaluations=%zu seconds=%.2f\n", J.value, J.pa_mpjpe_sum_mm, d.n_tot,
                study.evaluations.size(), std::chrono::duration<double>(Clock::now() - t0).count());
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
