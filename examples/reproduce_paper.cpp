// reproduce_paper: the main job. Trains the latent models on the embedded dataset, runs the paper's
// experiments (Table I, Fig. 3, Fig. 4; §V and App. E) and writes results/:
//   table1.md, table1.csv, convergence_dance.svg, latent_map.svg, best_<motion>.xml / .html, report.md
//
//   reproduce_paper [--quick] [--threads N] [--out DIR] [--iso-weight W] [--acceptance paper|exact]
//                   [--methods a,b,...] [--runs N] [--oracle N] [--embedded] [--shared DIR]
//   reproduce_paper --export-motions DIR     (writes DIR/<id>_joi.csv from the BVH files and exits)
//
// Motions: the BVH files of ../shared/data/motions when present (said on stderr), else the embedded
// data/motions/<id>_joi.csv (identical content: see the ctest motions_are_current). Results are
// bit-identical for every --threads. Exit code 0 on success, 1 on an error, 2 on bad arguments.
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
#include "lego/core/error.hpp"
#include "lego/core/number.hpp"
#include "lego/pipeline/csv_table.hpp"
#include "lego/pipeline/design_mjcf.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/figures.hpp"
#include "lego/pipeline/kmeans.hpp"
#include "lego/pipeline/motion_file.hpp"
#include "lego/pipeline/stats.hpp"
#include "lego/pipeline/viewer_html.hpp"

namespace {

using namespace lego;
using namespace lego::pipeline;
namespace fs = std::filesystem;

struct MotionSpec {
  const char* name;   // table id
  const char* id;     // CMU id
  const char* label;  // paper label
};
const MotionSpec kMotions[] = {{"wave", "141_16", "Wave (141_16)"}, {"dance", "18_15", "Dance (18_15)"}, {"swim", "79_02", "Swimming (79_02)"}};

// The paper's Table I (REFERENCE §5): mean, std per method and motion (wave, dance, swim, set).
struct PaperCell {
  double mean, std;
};
const std::map<std::string, std::vector<PaperCell>> kPaper = {
    {"baseline", {{152.2, 13.9}, {153.0, 10.2}, {154.8, 15.4}, {274.4, 33.9}}},
    {"dh_isoae", {{162.1, 17.4}, {148.8, 17.3}, {150.9, 20.9}, {315.8, 27.3}}},
    {"screw_isoae", {{97.5, 3.6}, {100.6, 5.0}, {101.3, 3.6}, {178.4, 10.8}}},
};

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
  if (!out) throw Error("cannot open '" + p.string() + "' for writing");
  out << text;
  if (!out) throw Error("cannot write '" + p.string() + "'");
}

std::string bvh_path(const std::string& shared, const MotionSpec& m) { return shared + "/motions/" + m.id + ".bvh"; }
std::string embedded_path(const std::string& source, const MotionSpec& m) { return source + "/data/motions/" + m.id + "_joi.csv"; }

// The three prepared motions: from the BVH files when all exist (and not --embedded), else embedded.
std::vector<retarget::HumanMotion> load_motions(const Options& o, std::string& where) {
  bool bvh = !o.embedded;
  for (const auto& m : kMotions) bvh = bvh && fs::exists(bvh_path(o.shared, m));
  std::vector<retarget::HumanMotion> out;
  for (const auto& m : kMotions)
    out.push_back(bvh ? retarget::load_human_motion(bvh_path(o.shared, m)) : load_motion_file(embedded_path(o.source, m)));
  where = bvh ? "the BVH files of " + o.shared + "/motions" : "the embedded files " + o.source + "/data/motions/<id>_joi.csv";
  return out;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// A p-value in the table: 3 significant digits, scientific below 1e-3.
std::string pfmt(double p) { return p < 1e-3 ? fmt("%.2e", p) : fmt("%.3f", p); }

// The union of runs of one motion into one viewer result (frames of the motions one after another).
retarget::RetargetResult concat(const std::vector<retarget::RetargetResult>& parts) {
  retarget::RetargetResult r;
  int F = 0;
  for (const auto& p : parts) F += p.num_frames();
  r.resize(int(parts.front().joints.rows()), F);
  int f0 = 0;
  for (const auto& p : parts) {
    const int n = p.num_frames();
    r.joints.middleCols(f0, n) = p.joints;
    r.joi.middleCols(Eigen::Index(retarget::num_joi) * f0, Eigen::Index(retarget::num_joi) * n) = p.joi;
    r.targets.middleCols(Eigen::Index(retarget::num_joi) * f0, Eigen::Index(retarget::num_joi) * n) = p.targets;
    for (int f = 0; f < n; ++f) r.status[std::size_t(f0 + f)] = p.status[std::size_t(f)];
    f0 += n;
  }
  return r;
}

int run(const Options& o) {
  const auto t_start = Clock::now();
  std::vector<std::pair<std::string, double>> stages;
  auto stage = [&](const std::string& name, Clock::time_point t0) {
    stages.emplace_back(name, since(t0));
    std::fprintf(stderr, "[%7.1f s] %s done in %.2f s\n", since(t_start), name.c_str(), stages.back().second);
  };

  if (!o.export_motions.empty()) {
    fs::create_directories(o.export_motions);
    for (const auto& m : kMotions) {
      const retarget::HumanMotion h = retarget::load_human_motion(bvh_path(o.shared, m));
      const fs::path p = fs::path(o.export_motions) / (std::string(m.id) + "_joi.csv");
      write_file(p, csv_table_text(motion_table(h, std::string(m.id) + ".bvh (CMU, Hahne's BVH conversion)")));
      std::fprintf(stderr, "reproduce_paper: wrote %s (%d frames)\n", p.string().c_str(), h.num_frames());
    }
    return 0;
  }

  const int runs = o.runs > 0 ? o.runs : o.quick ? 1 : 10;
  const int n_oracle = o.oracle > 0 ? o.oracle : o.quick ? 40 : 500;
  const int epochs = o.epochs >= 0 ? o.epochs : o.quick ? 200 : 1000;

  // Data.
  auto t0 = Clock::now();
  const CsvTable screw_table = load_csv_table(o.source + "/data/robots_screw.csv");
  const CsvTable dh_table = load_csv_table(o.source + "/data/robots_dh.csv");
  require(screw_table.ids == dh_table.ids, "robots_screw.csv and robots_dh.csv list different robots");
  const Eigen::MatrixXd screw = screw_table.values.transpose(), dh = dh_table.values.transpose();
  std::string where;
  const std::vector<retarget::HumanMotion> motions = load_motions(o, where);
  std::fprintf(stderr, "reproduce_paper: %zu robots; motions from %s (%d + %d + %d frames)\n", screw_table.ids.size(),
               where.c_str(), motions[0].num_frames(), motions[1].num_frames(), motions[2].num_frames());
  std::vector<MotionSet> sets;
  for (int k = 0; k < 3; ++k) sets.push_back({kMotions[k].name, {motions[std::size_t(k)]}});
  sets.push_back({"set", motions});
  stage("data", t0);

  // Latent models.
  t0 = Clock::now();
  LatentTrainOptions lt;
  lt.iso_weight = o.iso_weight;
  lt.epochs = epochs;
  lt.threads = o.threads;
  std::fprintf(stderr, "[%7.1f s] training 4 autoencoders (%d epochs, iso weight %g)\n", since(t_start), epochs, o.iso_weight);
  const LatentModels models = train_latent_models(screw, dh, lt);
  stage("training", t0);

  // Table I.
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

  // Oracle (Fig. 3 inset): screw IsoAE on dance.
  t0 = Clock::now();
  const std::vector<double> oracle =
      oracle_samples(models, Method::screw_isoae, sets[1], n_oracle, Rng::derive_seed(eo.master_seed, 1000), eo);
  stage("oracle", t0);

  auto cell_of = [&](Method m, const std::string& motion) -> const Cell* {
    for (const auto& c : cells)
      if (c.method == m && c.motion == motion) return &c;
    return nullptr;
  };
  auto finite = [](std::vector<double> v) {
    std::vector<double> f;
    for (double x : v)
      if (std::isfinite(x)) f.push_back(x);
    return f;
  };

  // Outputs.
  t0 = Clock::now();
  fs::create_directories(o.out);
  const fs::path out(o.out);
  std::string csv = "method,motion,mean,std,p_vs_ours,min,median,max,runs,failed_runs,paper_mean,paper_std\n";
  std::string md = "| method | Wave (141_16) | Dance (18_15) | Swimming (79_02) | Motion set |\n|---|---|---|---|---|\n";
  std::map<std::string, std::map<std::string, Summary>> summary;
  for (Method m : o.methods) {
    std::string row = std::string("| ") + method_label(m);
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const Cell* c = cell_of(m, sets[s].name);
      const std::vector<double> v = finite(c->bests());
      const int failed = int(c->runs.size() - v.size());
      Summary q;
      if (!v.empty()) q = summarize(v);
      summary[method_name(m)][sets[s].name] = q;
      std::string p = "", pcell = "";
      const Cell* ours = cell_of(Method::screw_isoae, sets[s].name);
      if (ours && m != Method::screw_isoae && !v.empty() && !finite(ours->bests()).empty()) {
        const MannWhitney t = mann_whitney_less(finite(ours->bests()), v);
        p = format_number(t.p);
        pcell = " (p = " + pfmt(t.p) + ")";
      }
      const auto paper = kPaper.find(method_name(m));
      csv += std::string(method_name(m)) + "," + sets[s].name + "," + (v.empty() ? "nan" : format_number(q.mean)) + "," +
             (v.empty() ? "nan" : format_number(q.std)) + "," + p + "," + format_number(q.min) + "," + format_number(q.median) +
             "," + format_number(q.max) + "," + std::to_string(c->runs.size()) + "," + std::to_string(failed) + "," +
             (paper != kPaper.end() ? format_number(paper->second[s].mean) + "," + format_number(paper->second[s].std) : ",") + "\n";
      row += " | " + (v.empty() ? std::string("—") : fmt("%.1f", q.mean) + " ± " + fmt("%.1f", q.std)) + pcell;
      if (paper != kPaper.end()) row += " [paper " + fmt("%.1f", paper->second[s].mean) + " ± " + fmt("%.1f", paper->second[s].std) + "]";
      if (failed) row += " (" + std::to_string(failed) + " runs failed)";
    }
    md += row + " |\n";
  }
  // Relative reductions of ours against Baseline and DH, ours vs the paper's.
  std::string red = "\n| reduction of Screw + IsoAE | Wave | Dance | Swimming | Motion set |\n|---|---|---|---|---|\n";
  for (const char* other : {"baseline", "dh_isoae"}) {
    if (!summary.count(other) || !summary.count("screw_isoae")) continue;
    std::string row = std::string("| vs ") + other + " (ours; paper)";
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const double a = summary["screw_isoae"][sets[s].name].mean, b = summary[other][sets[s].name].mean;
      const double pa = kPaper.at("screw_isoae")[s].mean, pb = kPaper.at(other)[s].mean;
      row += " | " + fmt("%.1f", 100 * (1 - a / b)) + " %; " + fmt("%.1f", 100 * (1 - pa / pb)) + " %";
    }
    red += row + " |\n";
  }
  const std::string runs_note = "Best-within-budget J = PA-MPJPE [mm] + 3.5 N_tot over " + std::to_string(runs) +
                                " runs (mean ± sample std), 46 VOO evaluations each (" +
                                (o.acceptance == opt::VooAcceptance::paper_radius ? "paper's radius rule" : "exact Voronoi acceptance") +
                                "); p: one-sided Mann–Whitney U that Screw + IsoAE is lower. Paper's numbers in brackets.\n\n";
  write_file(out / "table1.csv", csv);
  write_file(out / "table1.md", "# Table I (reproduced)\n\n" + runs_note + md + red);

  // Fig. 3.
  std::vector<ConvergenceSeries> series;
  for (Method m : {Method::screw_isoae, Method::screw_ae, Method::screw_isoae_3d, Method::baseline})
    if (const Cell* c = cell_of(m, "dance")) {
      ConvergenceSeries cs{method_label(m), {}};
      for (const auto& r : c->runs) cs.runs.push_back(r.best_so_far);
      series.push_back(cs);
    }
  write_file(out / "convergence_dance.svg",
             convergence_svg(series, oracle, "Dance (18_15): mean best-so-far J over " + std::to_string(runs) + " seeds"));

  // Best design per motion (ours): the lowest best over the runs.
  std::map<std::string, Eigen::VectorXd> best_z;
  for (const auto& s : sets) {
    const Cell* c = cell_of(Method::screw_isoae, s.name);
    if (!c) continue;  // --methods without screw_isoae
    int k = -1;
    for (std::size_t r = 0; r < c->runs.size(); ++r)
      if (std::isfinite(c->runs[r].best) && (k < 0 || c->runs[r].best < c->runs[std::size_t(k)].best)) k = int(r);
    if (k >= 0) best_z[s.name] = c->runs[std::size_t(k)].best_point;
  }

  // Fig. 4.
  const Eigen::MatrixXd codes = models.screw_isoae.encode_columns(screw);
  Rng km_rng(Rng::derive_seed(eo.master_seed, 2000));
  const KMeansResult km = kmeans(codes, 5, km_rng);
  std::vector<LatentStar> stars;
  for (const auto& s : sets)
    if (best_z.count(s.name)) stars.push_back({s.name, best_z[s.name]});
  std::vector<design::DecodedDesign> strip;
  std::vector<std::string> captions;
  int rby1 = -1;
  for (std::size_t i = 0; i < screw_table.ids.size(); ++i)
    if (screw_table.ids[i] == "rby1") rby1 = int(i);
  std::string strip_note;
  if (rby1 >= 0 && best_z.count("swim")) {
    const Eigen::Vector2d a = codes.col(rby1), b = best_z["swim"];
    for (int k = 0; k < 8; ++k) {
      const double t = k / 7.0;
      const Eigen::VectorXd z = (1 - t) * a + t * b;
      strip.push_back(method_design(models, Method::screw_isoae, z));
      captions.push_back("t=" + fmt("%.2f", t) + "  N=" + std::to_string(strip.back().n_tot));
      strip_note += (k ? ", " : "") + std::to_string(strip.back().n_tot);
    }
  }
  write_file(out / "latent_map.svg",
             latent_map_svg(codes, screw_table.ids, km.label, stars, strip, captions,
                            "Screw IsoAE latent space: 29 robots, k-means k = 5; strip: rby1 → best Swimming design"));

  // best_<motion>.xml / .html.
  ObjectiveWorkspace ws;
  std::string best_lines;
  for (const auto& s : sets) {
    if (!best_z.count(s.name)) continue;
    const design::DecodedDesign d = method_design(models, Method::screw_isoae, best_z[s.name]);
    const double scale = base_to_neck_scale(d.model, 0.124);
    write_file(out / ("best_" + s.name + ".xml"), design_mjcf(d.model, "best_" + s.name, scale));
    const ObjectiveValue J = objective(d.model, d.n_tot, s.motions, ws);
    const retarget::RetargetResult r = concat(ws.results);
    write_file(out / ("best_" + s.name + ".html"),
               viewer_html(d.model, r, s.motions.front().frame_time,
                           "best " + s.name + " design (Screw + IsoAE), N_tot = " + std::to_string(d.n_tot) + ", J = " +
                               fmt("%.1f", J.value) + (s.name == "set" ? " (wave, dance, swim in sequence)" : "")));
    std::string z;
    for (Eigen::Index i = 0; i < best_z[s.name].size(); ++i) z += (i ? ", " : "") + fmt("%.2f", best_z[s.name](i));
    best_lines += "| " + s.name + " | (" + z + ") | " + std::to_string(d.n_tot) + " | " + fmt("%.1f", J.pa_mpjpe_sum_mm) + " | " +
                  fmt("%.1f", J.value) + " | " + fmt("%.2f", 1000 * scale) + " |\n";
  }
  stage("figures and files", t0);

  // report.md.
  std::string rep = "# reproduce_paper report\n\n";
  rep += "Command: `reproduce_paper" + std::string(o.quick ? " --quick" : "") + " --threads " + std::to_string(o.threads) +
         (o.acceptance == opt::VooAcceptance::exact_voronoi ? " --acceptance exact" : "") + "`; motions from " + where +
         "; latent models: 4 autoencoders, " + std::to_string(epochs) + " epochs, Adam 1e-3, batch 10, iso weight " +
         fmt("%g", o.iso_weight) + ", training seed " + std::to_string(lt.seed) + "; master seed 123456789.\n\n";
  rep += "## Table I\n\n" + runs_note + md + red + "\n";
  rep += "## Figures\n\n- ![Fig. 3](convergence_dance.svg) `convergence_dance.svg`: mean best-so-far J on Dance, IQR (thick) and min–max (thin) bars; inset: J at " +
         std::to_string(oracle.size()) + " uniform samples of the screw IsoAE box [−15, 15]², mean " +
         (finite(oracle).empty() ? std::string("—") : fmt("%.1f", mean(finite(oracle)))) + " (" +
         std::to_string(oracle.size() - finite(oracle).size()) + " failed).\n";
  rep += "- ![Fig. 4](latent_map.svg) `latent_map.svg`: the 29 robots' codes, k-means (k = 5), best designs starred; strip N_tot along rby1 → best swim: " +
         strip_note + ".\n\n";
  Eigen::Vector2d clo = codes.rowwise().minCoeff(), chi = codes.rowwise().maxCoeff();
  rep += "Where the codes lie: z₁ ∈ [" + fmt("%.2f", clo.x()) + ", " + fmt("%.2f", chi.x()) + "], z₂ ∈ [" + fmt("%.2f", clo.y()) +
         ", " + fmt("%.2f", chi.y()) + "] — the search box is [−15, 15]², so " +
         fmt("%.1f", 100 * (chi.x() - clo.x()) * (chi.y() - clo.y()) / 900.0) + " % of its area is spanned by the data's bounding box.\n\n";
  rep += "## Best designs (Screw + IsoAE, lowest J over the runs)\n\n| motion | z | N_tot | Σ PA-MPJPE (mm) | J | mm per model unit in the MJCF |\n|---|---|---|---|---|---|\n" +
         best_lines + "\nFiles: `best_<motion>.xml` (MJCF, base-to-neck 124 mm), `best_<motion>.html` (retargeted motion viewer).\n\n";
  rep += "## Training\n\nFinal reconstruction MSE: screw IsoAE " + fmt("%.2e", models.final_mse[0]) + ", screw AE " +
         fmt("%.2e", models.final_mse[1]) + ", screw IsoAE 3-D " + fmt("%.2e", models.final_mse[2]) + ", DH IsoAE " +
         fmt("%.2e", models.final_mse[3]) + ".\n\n";
  rep += "## Stage times (wall, --threads " + std::to_string(o.threads) + ")\n\n| stage | s |\n|---|---:|\n";
  for (const auto& st : stages) rep += "| " + st.first + " | " + fmt("%.2f", st.second) + " |\n";
  rep += "| total | " + fmt("%.2f", since(t_start)) + " |\n\n";
  rep += "## What differs from the paper\n\n"
         "- Data: 29 curated robots (the paper has 30), our curation and A-poses (docs/curation.md).\n"
         "- Retargeter: ours (scaled-direction targets, DLS IK, docs/retargeting.md), not the authors' code; absolute J differ.\n"
         "- The paper's VOO radius rule compares a distance with a squared distance; in 120-D the first uniform candidate is "
         "accepted, so the Baseline is close to random search (`--acceptance exact` runs Kim et al.'s test).\n"
         "- Analysis of every claim: docs/reproduction.md.\n";
  write_file(out / "report.md", rep);
  std::fprintf(stderr, "[%7.1f s] wrote %s (table1.md/.csv, convergence_dance.svg, latent_map.svg, best_*.xml/.html, report.md)\n",
               since(t_start), out.string().c_str());
  std::cerr << md << red;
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
