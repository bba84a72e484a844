// latent_report: the latent-space report of docs/latent.md. Trains the paper's autoencoders on the
// committed features (data/robots_screw.csv, data/robots_dh.csv) and measures what each learned:
// reconstruction MSE, the relaxed distortion L_iso, and the condition number of the decoder's
// pullback metric G = JᵀJ over the region the data occupies; sweeps the iso weight at z = 2. The
// study (models, seeds, region) is pipeline/latent_study.hpp; the tables and maps report/latent_report.hpp.
//
//   latent_report [--source DIR] [--out DIR] [--epochs 1000] [--seed S] [--seeds 10] [--threads 2] [--quick]
//
// Writes into --out (default <source>/docs/latent): tables.md, latent_<model>.svg per 2-D model of
// replicate 0, models/<name>.txt (the four train_latent_models models, AutoencoderTpl text format).
// With the default --out it also rewrites the block between the latent_report markers of
// <source>/docs/latent.md with the tables. Output files do not depend on --threads. --quick (100
// epochs, 1 seed, 16² / 6³ cells) needs an explicit --out. Exit 0 / 1 (error) / 2 (bad arguments).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "doc_block.hpp"
#include "lego/paper.hpp"
#include "progress.hpp"

namespace {

using namespace lego;
namespace fs = std::filesystem;

struct Options {
  std::string source = LEGO_SOURCE_DIR, out;
  int epochs = 1000, seeds = 10, threads = 2;
  std::uint64_t seed = pipeline::LatentTrainOptions{}.seed;
  bool quick = false, quiet = false;
};

Options parse_arguments(int argc, char** argv) {
  Options o;
  lego_examples::cli::Parser p("latent_report",
                               "Trains the paper's autoencoders on the committed features and measures what each learned:\n"
                               "reconstruction, distortion and the decoder's conditioning (docs/latent.md).");
  p.value("--source", o.source, "DIR", "the source tree (data/robots_*.csv are read from it)").defaults("this build's source tree");
  p.out(o.out, "where tables.md, the maps and models/ go; the default also rewrites docs/latent.md's block")
      .defaults("<source>/docs/latent");
  p.value("--epochs", o.epochs, "N", "training epochs per model (--quick: 100)", 1, 1000000);
  p.value("--seeds", o.seeds, "N", "replicates per setting (--quick: 1)", 1, 100);
  p.seed(o.seed, "every model (each derives its own)");
  p.threads(o.threads);
  p.flag("--quick", o.quick, "a smoke run: 100 epochs, 1 seed, coarse grids; needs --out");
  p.quiet(o.quiet);
  p.parse(argc, argv);
  if (o.quick && o.out.empty()) p.fail("--quick needs --out DIR (it must not overwrite the committed docs/latent)");
  if (o.quick && !p.given("--epochs")) o.epochs = 100;
  if (o.quick && !p.given("--seeds")) o.seeds = 1;
  return o;
}

using lego_examples::cli::write_file;

int run(const Options& o) {
  lego_examples::Progress progress("latent_report", o.quiet);
  const fs::path source(o.source), default_out = source / "docs" / "latent";
  const fs::path out = o.out.empty() ? default_out : fs::path(o.out);

  const io::CsvTable screw_table = io::load_csv_table((source / "data" / "robots_screw.csv").string());
  const io::CsvTable dh_table = io::load_csv_table((source / "data" / "robots_dh.csv").string());
  require(screw_table.values.cols() == design::screw_features && dh_table.values.cols() == design::dh_features,
          "robots_screw.csv must have 120 and robots_dh.csv 105 value columns");
  require(screw_table.ids == dh_table.ids, "robots_screw.csv and robots_dh.csv list different robots");
  const Eigen::Matrix<double, design::screw_features, Eigen::Dynamic> screw = screw_table.values.transpose();
  const Eigen::Matrix<double, design::dh_features, Eigen::Dynamic> dh = dh_table.values.transpose();
  const std::vector<std::string>& ids = screw_table.ids;

  pipeline::LatentStudyOptions so;
  so.epochs = o.epochs;
  so.seeds = o.seeds;
  so.seed = o.seed;
  so.grid_2d = o.quick ? 16 : 64;
  so.grid_3d = o.quick ? 6 : 16;
  so.threads = o.threads;
  so.progress = [&](double fraction, const std::string& line) { progress.update(fraction, line); };
  progress.note(std::to_string(ids.size()) + " robots; " + std::to_string(so.epochs) + " epochs, " + std::to_string(so.seeds) +
                " seeds per setting");
  progress.begin("training");
  const pipeline::LatentStudy study = pipeline::run_latent_study(screw, dh, so);
  progress.end();

  lego_examples::cli::make_output_directory(out / "models");
  study.paper->screw_isoae.save_file((out / "models" / "screw_isoae_2d.txt").string());
  study.paper->screw_ae.save_file((out / "models" / "screw_ae_2d.txt").string());
  study.paper->screw_isoae_3d.save_file((out / "models" / "screw_isoae_3d.txt").string());
  study.paper->dh_isoae.save_file((out / "models" / "dh_isoae_2d.txt").string());

  std::vector<std::string> figures;  // the 2-D maps of replicate 0, in table order
  for (std::size_t i = 0; i < study.jobs.size(); ++i) {
    const pipeline::LatentJob& j = study.jobs[i];
    if (j.replicate != 0 || pipeline::family_latent(j.family) != 2) continue;
    const pipeline::LatentMetrics& m = study.results[i];
    using report::table_number;
    const std::string caption = "recon MSE " + table_number(m.mse, "%.2e") + "; in the hull: cond(G) mean " + table_number(m.cond_mean) +
                                ", max " + table_number(m.cond_max) + ", \u2016J\u2016 max/min " + table_number(m.scale_ratio) +
                                ", L_iso " + table_number(m.iso_region) + " (min 0.5)";
    const std::string file = "latent_" + pipeline::model_name(j) + ".svg";
    write_file(out / file, report::latent_condition_svg(m, ids, pipeline::model_label(j) + ", seed index " +
                                                                     std::to_string(int(j.family)), caption));
    figures.push_back(file);
  }

  const std::string command = "latent_report" + std::string(o.quick ? " --quick" : "") + " --epochs " + std::to_string(so.epochs) +
                              " --seeds " + std::to_string(so.seeds) + " --seed " + std::to_string(o.seed);
  const int robots = int(ids.size());
  write_file(out / "tables.md", "# Latent spaces: reconstruction and distortion\n\n" +
                                    report::latent_tables_md(study, command, robots, figures, ""));
  bool doc_updated = false;
  if (o.out.empty() || fs::weakly_canonical(out) == fs::weakly_canonical(default_out)) {
    lego_examples::rewrite_doc_block((source / "docs" / "latent.md").string(), "<!-- latent_report:begin -->",
                                     "<!-- latent_report:end -->", report::latent_tables_md(study, command, robots, figures, "latent/"));
    doc_updated = true;
  }
  progress.note("wrote " + out.string() + " (tables.md, " + std::to_string(figures.size()) + " SVGs, models/)" +
                (doc_updated ? " and the block of docs/latent.md" : ""));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_arguments(argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::cerr << "latent_report: error: " << e.what() << "\n";
    return 1;
  }
}
