// reproduce_paper: the main job. Trains the latent models on the embedded dataset, runs the paper's
// experiments (Table I, Fig. 3, Fig. 4; §V and App. E) and writes results/:
//   table1.md, table1.csv, runs.csv, best_designs.csv, convergence_dance.svg, latent_map.svg,
//   best_<motion>.xml / .html, report.md
// --feasibility runs the same protocol with the designs' feasibility on (docs/feasibility.md): link
// volumes and the collision-aware IK, the dataset's joint ranges, and λ_c · C in J.
//
//   reproduce_paper [--quick] [--threads N] [--out DIR] [--iso-weight W] [--acceptance paper|exact]
//                   [--methods a,b,...] [--runs N] [--oracle N] [--epochs N] [--embedded] [--shared DIR]
//   reproduce_paper --export-motions DIR     (writes DIR/<id>_joi.csv from the BVH files and exits)
//
// Motions: the shared data's BVH files when present (said on stderr), else the embedded
// data/motions/<id>_joi.csv (identical content: see the ctest motions_are_current). Results are
// bit-identical for every --threads. Exit code 0 on success, 1 on an error, 2 on bad arguments.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "lego/paper.hpp"
#include "progress.hpp"

namespace {

using namespace lego;
using namespace lego::pipeline;
namespace fs = std::filesystem;
using plot::format;

struct Options {
  bool quick = false, embedded = false, quiet = false, feasibility = false;
  double collision_weight = 1, torque_weight = 0;
  int threads = 2, runs = paper_runs, oracle = 500, epochs = 1000;
  std::string out = "results", export_motions, shared = LEGO_SHARED_DATA_DIR, source = LEGO_SOURCE_DIR;
  double iso_weight = 1e-7;
  opt::VooAcceptance acceptance = opt::VooAcceptance::paper_radius;
  SearchSpec search;
  std::uint64_t master_seed = paper_master_seed;
  std::vector<Method> methods{std::begin(all_methods), std::end(all_methods)};
};

Options parse(int argc, char** argv) {
  Options o;
  std::string methods, acceptance = "paper", search = "voo", region = "paper";
  for (Method m : all_methods) methods += (methods.empty() ? "" : ",") + std::string(method_name(m));
  lego_examples::cli::Parser p("reproduce_paper",
                               "The main job: trains the latent models on the embedded dataset, runs the paper's experiments\n"
                               "(Table I, Fig. 3, Fig. 4) and writes table1.md/.csv, runs.csv, convergence_dance.svg,\n"
                               "latent_map.svg, best_<motion>.xml/.html and report.md into --out (docs/reproduction.md).");
  p.out(o.out, "where the results go");
  p.threads(o.threads);
  p.flag("--quick", o.quick, "a smoke run: 1 run per cell, 40 oracle samples, 200 epochs");
  p.value("--methods", methods, "a,b,...", "the methods, comma-separated");
  p.value("--runs", o.runs, "N", "VOO runs (seeds) per method and motion set (--quick: 1)", 1, 1000);
  p.value("--oracle", o.oracle, "N", "uniform samples of Fig. 3's oracle (--quick: 40)", 1, 1000000);
  p.value("--epochs", o.epochs, "N", "training epochs per autoencoder (--quick: 200)", 0, 1000000);
  p.value("--iso-weight", o.iso_weight, "W", "weight of the isometric loss", 0, std::numeric_limits<double>::infinity());
  p.choice("--acceptance", acceptance, {"paper", "exact"}, "VOO's acceptance rule: the paper's radius rule or exact Voronoi cells");
  p.choice("--search", search, {"voo", "cmaes"}, "how every method but lego_plus searches (docs/search.md)");
  p.choice("--region", region, {"paper", "codes"}, "where they search: the paper's box or the robots' codes' box (10 % margin)");
  p.value("--master-seed", o.master_seed, "S", "the seed the runs' seeds derive from", 0, (1ll << 62));
  p.flag("--embedded", o.embedded, "use the embedded motions even when the shared BVH files exist");
  p.flag("--feasibility", o.feasibility, "link volumes, collision-aware IK, dataset joint ranges, λ_c·C in J (docs/feasibility.md)");
  p.value("--collision-weight", o.collision_weight, "L", "λ_c of --feasibility: mm per percent of frames in collision", 0, 1e6);
  p.value("--torque-weight", o.torque_weight, "L", "λ_τ: mm per unit of peak torque / budget (data/torque_budgets.csv; docs/dynamics.md)", 0, 1e6);
  p.value("--shared", o.shared, "DIR", "the shared data folder (motions/*.bvh)").defaults("../shared/data of the source tree");
  p.value("--source", o.source, "DIR", "the source tree (data/ is read from it)").defaults("this build's source tree");
  p.value("--export-motions", o.export_motions, "DIR", "only write DIR/<id>_joi.csv from the BVH files and exit");
  p.quiet(o.quiet);
  p.parse(argc, argv);
  if (o.quick && !p.given("--runs")) o.runs = 1;
  if (o.quick && !p.given("--oracle")) o.oracle = 40;
  if (o.quick && !p.given("--epochs")) o.epochs = 200;
  o.acceptance = acceptance == "exact" ? opt::VooAcceptance::exact_voronoi : opt::VooAcceptance::paper_radius;
  o.search.algorithm = search == "cmaes" ? SearchAlgorithm::cmaes : SearchAlgorithm::voo;
  o.search.region = region == "codes" ? SearchRegion::codes_box : SearchRegion::paper_box;
  o.methods.clear();
  std::stringstream ss(methods);
  for (std::string m; std::getline(ss, m, ',');) {
    bool found = false;
    for (Method x : all_methods)
      if (m == method_name(x)) o.methods.push_back(x), found = true;
    if (!found) p.fail("unknown method '" + m + "' (expected some of " + methods + ")");
  }
  return o;
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using lego_examples::cli::write_file;

std::string bvh_path(const Options& o, const PaperMotion& m) { return o.shared + "/motions/" + m.id + ".bvh"; }

// The three prepared motions: from the BVH files when all exist (and not --embedded), else embedded.
std::vector<retarget::HumanMotion> load_motions(const Options& o, std::string& where) {
  bool bvh = !o.embedded;
  for (const auto& m : paper_motions) bvh = bvh && fs::exists(bvh_path(o, m));
  std::vector<retarget::HumanMotion> out;
  for (const auto& m : paper_motions)
    out.push_back(bvh ? retarget::load_human_motion(bvh_path(o, m)) : load_motion_file(o.source + "/data/motions/" + m.id + "_joi.csv"));
  where = bvh ? "the BVH files of " + o.shared + "/motions" : "the embedded files " + o.source + "/data/motions/<id>_joi.csv";
  return out;
}

int run(const Options& o) {
  const auto t_start = Clock::now();
  lego_examples::Progress progress("reproduce_paper", o.quiet);
  // The stages' shares of the time, as measured (docs/benchmarks.md): the estimate of the time left.
  progress.plan({{"data", 0.5}, {"training", 1.5}, {"experiments", 96}, {"oracle", 2}, {"figures and files", 0.5}});
  std::string stage_rows;  // report.md's table of stage times
  Clock::time_point t0;
  auto begin = [&](const std::string& name) {
    t0 = Clock::now();
    progress.begin(name);
  };
  auto end = [&](const std::string& name) {
    stage_rows += "| " + name + " | " + format("%.2f", since(t0)) + " |\n";
    progress.end();
  };
  if (!o.export_motions.empty()) {
    for (const auto& m : paper_motions) {
      const retarget::HumanMotion h = retarget::load_human_motion(bvh_path(o, m));
      const fs::path p = fs::path(o.export_motions) / (std::string(m.id) + "_joi.csv");
      write_file(p, io::csv_table_text(motion_table(h, std::string(m.id) + ".bvh (CMU, Hahne's BVH conversion)")));
      progress.note("wrote " + p.string() + " (" + std::to_string(h.num_frames()) + " frames)");
    }
    return 0;
  }
  const int runs = o.runs, n_oracle = o.oracle, epochs = o.epochs;

  begin("data");
  const io::CsvTable screw_table = io::load_csv_table(o.source + "/data/robots_screw.csv");
  const io::CsvTable dh_table = io::load_csv_table(o.source + "/data/robots_dh.csv");
  require(screw_table.ids == dh_table.ids, "robots_screw.csv and robots_dh.csv list different robots");
  const Eigen::MatrixXd screw = screw_table.values.transpose(), dh = dh_table.values.transpose();
  std::string where;
  const std::vector<retarget::HumanMotion> motions = load_motions(o, where);
  progress.note(std::to_string(screw_table.ids.size()) + " robots; motions from " + where + " (" +
                std::to_string(motions[0].num_frames()) + " + " + std::to_string(motions[1].num_frames()) + " + " +
                std::to_string(motions[2].num_frames()) + " frames)");
  std::vector<MotionSet> sets;
  std::vector<std::string> set_names;
  for (int k = 0; k < 3; ++k) sets.push_back({paper_motions[std::size_t(k)].name, {motions[std::size_t(k)]}});
  sets.push_back({"set", motions});
  for (const auto& s : sets) set_names.push_back(s.name);
  end("data");

  LatentTrainOptions lt;
  lt.iso_weight = o.iso_weight;
  lt.epochs = epochs;
  lt.threads = o.threads;
  progress.note("training 4 autoencoders (" + std::to_string(epochs) + " epochs, iso weight " + format("%g", o.iso_weight) + ")");
  begin("training");
  const LatentModels models = train_latent_models(screw, dh, lt);
  end("training");

  ExperimentOptions eo;
  eo.runs = runs;
  eo.threads = o.threads;
  eo.voo.acceptance = o.acceptance;
  eo.search = o.search;
  eo.master_seed = o.master_seed;
  eo.objective.torque_budgets = design::load_torque_budgets(o.source + "/data/torque_budgets.csv");  // T as a ratio, when torques are on
  if (o.torque_weight > 0) eo.objective.torques = true, eo.objective.lambda_torque = o.torque_weight;
  if (o.feasibility) enable_feasibility(eo.objective, design::load_joint_ranges(o.source + "/data/joint_ranges.csv"), o.collision_weight);
  eo.progress = [&](double fraction, const std::string& line) { progress.update(fraction, line); };
  progress.note("experiments: " + std::to_string(o.methods.size()) + " methods x 4 motion sets x " + std::to_string(runs) +
                " runs x 46 evaluations");
  begin("experiments");
  const std::vector<Cell> cells = run_experiments(models, o.methods, sets, eo);
  end("experiments");

  begin("oracle");  // Fig. 3's inset: J at uniform samples of the screw IsoAE box, on Dance
  const std::vector<double> oracle = oracle_samples(models, Method::screw_isoae, sets[1], n_oracle, Rng::derive_seed(eo.master_seed, 1000), eo);
  end("oracle");

  begin("figures and files");
  lego_examples::cli::make_output_directory(o.out);
  const fs::path out(o.out);
  const bool paper_rule = o.acceptance == opt::VooAcceptance::paper_radius;
  const report::Table1 table = report::table1(cells, o.methods, set_names, load_paper_table1(o.source + "/data/paper_table1.csv"),
                                              runs, paper_rule ? "paper's radius rule" : "exact Voronoi acceptance");
  write_file(out / "table1.csv", table.csv);
  write_file(out / "runs.csv", report::runs_csv(cells));
  write_file(out / "best_designs.csv", report::best_designs_csv(cells, rescore_best_designs(models, cells, sets, eo.objective, o.threads)));
  write_file(out / "table1.md", "# Table I (reproduced)\n\n" + table.note + table.markdown + table.reductions);

  std::vector<report::ConvergenceSeries> series;  // Fig. 3
  for (Method m : {Method::screw_isoae, Method::screw_ae, Method::screw_isoae_3d, Method::baseline})
    if (const Cell* c = find_cell(cells, m, "dance")) {
      series.push_back({method_label(m), {}});
      for (const auto& r : c->runs) series.back().runs.push_back(r.best_so_far);
    }
  write_file(out / "convergence_dance.svg",
             report::convergence_svg(series, oracle, "Dance (18_15): mean best-so-far J over " + std::to_string(runs) + " seeds"));

  std::map<std::string, Eigen::VectorXd> best_z;  // the best design per motion set (ours)
  for (const auto& s : sets)
    if (Eigen::VectorXd z = best_point(cells, Method::screw_isoae, s.name); z.size()) best_z[s.name] = z;

  const Eigen::MatrixXd codes = models.screw_isoae.encode_columns(screw);  // Fig. 4
  Rng km_rng(Rng::derive_seed(eo.master_seed, 2000));
  const stats::KMeansResult km = stats::kmeans(codes, 5, km_rng);
  std::vector<report::LatentStar> stars;
  for (const auto& s : sets)
    if (best_z.count(s.name)) stars.push_back({s.name, best_z[s.name]});
  std::vector<design::DecodedDesign> strip;  // from rby1's code to the best Swimming design
  std::vector<std::string> captions;
  std::string strip_note;
  const auto rby1 = std::find(screw_table.ids.begin(), screw_table.ids.end(), "rby1");
  if (rby1 != screw_table.ids.end() && best_z.count("swim"))
    strip = designs_along(models, Method::screw_isoae, codes.col(rby1 - screw_table.ids.begin()), best_z["swim"], 8);
  for (std::size_t k = 0; k < strip.size(); ++k) {
    captions.push_back("t=" + format("%.2f", k / 7.0) + "  N=" + std::to_string(strip[k].n_tot));
    strip_note += (k ? ", " : "") + std::to_string(strip[k].n_tot);
  }
  write_file(out / "latent_map.svg", report::latent_map_svg(codes, screw_table.ids, km.label, stars, strip, captions,
                                                            "Screw IsoAE latent space: 29 robots, k-means k = 5; strip: rby1 → best Swimming design"));

  ObjectiveWorkspace ws;  // best_<motion>.xml / .html
  std::string best_lines;
  for (const auto& s : sets) {
    if (!best_z.count(s.name)) continue;
    design::DecodedDesign d = method_design(models, Method::screw_isoae, best_z[s.name]);
    prepare_design(d, eo.objective);
    const double scale = report::base_to_neck_scale(d.model, 0.124);
    write_file(out / ("best_" + s.name + ".xml"), report::design_mjcf(d.model, "best_" + s.name, scale));
    const ObjectiveValue J = objective(d.model, d.n_tot, s.motions, ws, eo.objective);
    write_file(out / ("best_" + s.name + ".html"),
               report::viewer_html(d.model, retarget::concatenate(s.motions), retarget::concatenate(ws.results),
                                   "best " + s.name + " design (Screw + IsoAE), N_tot = " + std::to_string(d.n_tot) + ", J = " +
                                       format("%.1f", J.value) + (s.name == "set" ? " (wave, dance, swim in sequence)" : "")));
    std::string z;
    for (Eigen::Index i = 0; i < best_z[s.name].size(); ++i) z += (i ? ", " : "") + format("%.2f", best_z[s.name](i));
    best_lines += "| " + s.name + " | (" + z + ") | " + std::to_string(d.n_tot) + " | " + format("%.1f", J.pa_mpjpe_sum_mm) + " | " +
                  format("%.1f", J.value) + " | " + format("%.2f", 1000 * scale) + " |\n";
  }
  end("figures and files");

  const report::PaperReport pr{"reproduce_paper" + std::string(o.quick ? " --quick" : "") + " --threads " + std::to_string(o.threads) +
                                   (paper_rule ? "" : " --acceptance exact") +
                                   (o.search.algorithm == SearchAlgorithm::cmaes ? " --search cmaes" : "") +
                                   (o.search.region == SearchRegion::codes_box ? " --region codes" : "") +
                                   (o.master_seed != paper_master_seed ? " --master-seed " + std::to_string(o.master_seed) : "") +
                                   (o.feasibility ? " --feasibility --collision-weight " + format("%g", o.collision_weight) : "") +
                                   (o.torque_weight > 0 ? " --torque-weight " + format("%g", o.torque_weight) : ""),
                               where, epochs, o.iso_weight, lt.seed, table, oracle, strip_note, codes, best_lines,
                               {std::begin(models.final_mse), std::end(models.final_mse)},
                               stage_rows + "| total | " + format("%.2f", since(t_start)) + " |\n"};
  write_file(out / "report.md", report::paper_report_md(pr));
  progress.note("wrote " + out.string() + " (table1.md/.csv, runs.csv, convergence_dance.svg, latent_map.svg, best_*.xml/.html, report.md)");
  if (!o.quiet) std::cerr << table.markdown << table.reductions;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::cerr << "reproduce_paper: " << e.what() << "\n";
    return 1;
  }
}
