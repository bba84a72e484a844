// reproduce_paper: the main job. Trains the latent models on the embedded dataset, runs the paper's
// experiments (Table I, Fig. 3, Fig. 4; §V and App. E) and writes results/:
//   table1.md, table1.csv, convergence_dance.svg, latent_map.svg, best_<motion>.xml / .html, report.md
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

namespace {

using namespace lego;
using namespace lego::pipeline;
namespace fs = std::filesystem;
using plot::format;

struct Options {
  bool quick = false, embedded = false;
  int threads = 2, runs = -1, oracle = -1, epochs = -1;
  std::string out = "results", export_motions, shared = LEGO_SHARED_DATA_DIR, source = LEGO_SOURCE_DIR;
  double iso_weight = 1e-7;
  opt::VooAcceptance acceptance = opt::VooAcceptance::paper_radius;
  std::vector<Method> methods{std::begin(all_methods), std::end(all_methods)};
};

const char* kUsage =
    "usage: reproduce_paper [--quick] [--threads N] [--out DIR] [--iso-weight W] [--acceptance paper|exact]\n"
    "                       [--methods baseline,dh_isoae,screw_isoae,screw_ae,screw_isoae_3d] [--runs N]\n"
    "                       [--oracle N] [--epochs N] [--embedded] [--shared DIR] [--source DIR]\n"
    "       reproduce_paper --export-motions DIR [--shared DIR]\n";

Options parse(int argc, char** argv) {
  Options o;
  lego_examples::cli::Arguments args(argc, argv, "reproduce_paper", kUsage);
  while (args.next()) {
    const std::string& f = args.flag();
    if (f == "--quick") o.quick = true;
    else if (f == "--embedded") o.embedded = true;
    else if (f == "--threads") o.threads = int(args.int_value(1, 256));
    else if (f == "--out") o.out = args.value();
    else if (f == "--export-motions") o.export_motions = args.value();
    else if (f == "--shared") o.shared = args.value();
    else if (f == "--source") o.source = args.value();
    else if (f == "--runs") o.runs = int(args.int_value(1, 1000));
    else if (f == "--oracle") o.oracle = int(args.int_value(1, 1000000));
    else if (f == "--epochs") o.epochs = int(args.int_value(0, 1000000));
    else if (f == "--iso-weight") o.iso_weight = args.double_value(0, std::numeric_limits<double>::infinity());
    else if (f == "--acceptance") {
      const std::string v = args.value();
      if (v == "paper") o.acceptance = opt::VooAcceptance::paper_radius;
      else if (v == "exact") o.acceptance = opt::VooAcceptance::exact_voronoi;
      else args.bad_argument("--acceptance expects paper or exact, got '" + v + "'");
    } else if (f == "--methods") {
      o.methods.clear();
      std::stringstream ss(args.value());
      for (std::string m; std::getline(ss, m, ',');) {
        bool found = false;
        for (Method x : all_methods)
          if (m == method_name(x)) o.methods.push_back(x), found = true;
        if (!found) args.bad_argument("unknown method '" + m + "'");
      }
    } else args.unknown();
  }
  return o;
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw Error("cannot write '" + p.string() + "'");
}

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
  std::string stage_rows;
  auto stage = [&](const std::string& name, Clock::time_point t0) {
    stage_rows += "| " + name + " | " + format("%.2f", since(t0)) + " |\n";
    std::fprintf(stderr, "[%7.1f s] %s done in %.2f s\n", since(t_start), name.c_str(), since(t0));
  };
  if (!o.export_motions.empty()) {
    fs::create_directories(o.export_motions);
    for (const auto& m : paper_motions) {
      const retarget::HumanMotion h = retarget::load_human_motion(bvh_path(o, m));
      const fs::path p = fs::path(o.export_motions) / (std::string(m.id) + "_joi.csv");
      write_file(p, io::csv_table_text(motion_table(h, std::string(m.id) + ".bvh (CMU, Hahne's BVH conversion)")));
      std::fprintf(stderr, "reproduce_paper: wrote %s (%d frames)\n", p.string().c_str(), h.num_frames());
    }
    return 0;
  }
  const int runs = o.runs > 0 ? o.runs : o.quick ? 1 : paper_runs;
  const int n_oracle = o.oracle > 0 ? o.oracle : o.quick ? 40 : 500;
  const int epochs = o.epochs >= 0 ? o.epochs : o.quick ? 200 : 1000;

  auto t0 = Clock::now();
  const io::CsvTable screw_table = io::load_csv_table(o.source + "/data/robots_screw.csv");
  const io::CsvTable dh_table = io::load_csv_table(o.source + "/data/robots_dh.csv");
  require(screw_table.ids == dh_table.ids, "robots_screw.csv and robots_dh.csv list different robots");
  const Eigen::MatrixXd screw = screw_table.values.transpose(), dh = dh_table.values.transpose();
  std::string where;
  const std::vector<retarget::HumanMotion> motions = load_motions(o, where);
  std::fprintf(stderr, "reproduce_paper: %zu robots; motions from %s (%d + %d + %d frames)\n", screw_table.ids.size(),
               where.c_str(), motions[0].num_frames(), motions[1].num_frames(), motions[2].num_frames());
  std::vector<MotionSet> sets;
  std::vector<std::string> set_names;
  for (int k = 0; k < 3; ++k) sets.push_back({paper_motions[std::size_t(k)].name, {motions[std::size_t(k)]}});
  sets.push_back({"set", motions});
  for (const auto& s : sets) set_names.push_back(s.name);
  stage("data", t0);

  t0 = Clock::now();
  LatentTrainOptions lt;
  lt.iso_weight = o.iso_weight;
  lt.epochs = epochs;
  lt.threads = o.threads;
  std::fprintf(stderr, "[%7.1f s] training 4 autoencoders (%d epochs, iso weight %g)\n", since(t_start), epochs, o.iso_weight);
  const LatentModels models = train_latent_models(screw, dh, lt);
  stage("training", t0);

  ExperimentOptions eo;
  eo.runs = runs;
  eo.threads = o.threads;
  eo.voo.acceptance = o.acceptance;
  eo.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  t0 = Clock::now();
  std::fprintf(stderr, "[%7.1f s] experiments: %zu methods x 4 motion sets x %d runs x 46 evaluations\n", since(t_start),
               o.methods.size(), runs);
  const std::vector<Cell> cells = run_experiments(models, o.methods, sets, eo);
  stage("experiments", t0);

  t0 = Clock::now();  // Fig. 3's inset: J at uniform samples of the screw IsoAE box, on Dance
  const std::vector<double> oracle = oracle_samples(models, Method::screw_isoae, sets[1], n_oracle, Rng::derive_seed(eo.master_seed, 1000), eo);
  stage("oracle", t0);

  t0 = Clock::now();
  fs::create_directories(o.out);
  const fs::path out(o.out);
  const bool paper_rule = o.acceptance == opt::VooAcceptance::paper_radius;
  const report::Table1 table = report::table1(cells, o.methods, set_names, load_paper_table1(o.source + "/data/paper_table1.csv"),
                                              runs, paper_rule ? "paper's radius rule" : "exact Voronoi acceptance");
  write_file(out / "table1.csv", table.csv);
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
    const design::DecodedDesign d = method_design(models, Method::screw_isoae, best_z[s.name]);
    const double scale = report::base_to_neck_scale(d.model, 0.124);
    write_file(out / ("best_" + s.name + ".xml"), report::design_mjcf(d.model, "best_" + s.name, scale));
    const ObjectiveValue J = objective(d.model, d.n_tot, s.motions, ws);
    write_file(out / ("best_" + s.name + ".html"),
               report::viewer_html(d.model, retarget::concatenate(s.motions), retarget::concatenate(ws.results),
                                   "best " + s.name + " design (Screw + IsoAE), N_tot = " + std::to_string(d.n_tot) + ", J = " +
                                       format("%.1f", J.value) + (s.name == "set" ? " (wave, dance, swim in sequence)" : "")));
    std::string z;
    for (Eigen::Index i = 0; i < best_z[s.name].size(); ++i) z += (i ? ", " : "") + format("%.2f", best_z[s.name](i));
    best_lines += "| " + s.name + " | (" + z + ") | " + std::to_string(d.n_tot) + " | " + format("%.1f", J.pa_mpjpe_sum_mm) + " | " +
                  format("%.1f", J.value) + " | " + format("%.2f", 1000 * scale) + " |\n";
  }
  stage("figures and files", t0);

  const report::PaperReport pr{"reproduce_paper" + std::string(o.quick ? " --quick" : "") + " --threads " + std::to_string(o.threads) +
                                   (paper_rule ? "" : " --acceptance exact"),
                               where, epochs, o.iso_weight, lt.seed, table, oracle, strip_note, codes, best_lines,
                               {std::begin(models.final_mse), std::end(models.final_mse)},
                               stage_rows + "| total | " + format("%.2f", since(t_start)) + " |\n"};
  write_file(out / "report.md", report::paper_report_md(pr));
  std::fprintf(stderr, "[%7.1f s] wrote %s (table1.md/.csv, convergence_dance.svg, latent_map.svg, best_*.xml/.html, report.md)\n",
               since(t_start), out.string().c_str());
  std::cerr << table.markdown << table.reductions;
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
