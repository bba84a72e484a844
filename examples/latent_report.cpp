// latent_report: the latent-space report of docs/latent.md. Trains the paper's autoencoders on the
// committed features (data/robots_screw.csv, data/robots_dh.csv) and measures what each learned:
// reconstruction MSE, the relaxed distortion L_iso, and the condition number of the decoder's
// pullback metric G = JᵀJ over the region the data occupies; sweeps the iso weight at z = 2.
//
//   latent_report [--source DIR] [--out DIR] [--epochs 1000] [--seed S] [--seeds 10] [--threads 2] [--quick]
//
// Models (each trained with lego::nn::train, Adam 1e-3, batch 10): families screw 2-D, screw 3-D and
// DH 2-D, each with iso weights 0 and 1e-7, the screw 2-D family also with the sweep weights
// (kWeights); R seeds per setting. Seed of family k (0 screw 2-D, 1 screw 3-D, 2 DH 2-D), replicate r:
// Rng::derive_seed(S, k + 3 r), the same for every weight (so a sweep row differs from its neighbours
// only in the loss). Replicate 0 is pipeline::train_latent_models' seeding, and its four models
// (screw IsoAE 2-D / AE 2-D / IsoAE 3-D, DH IsoAE 2-D) are taken from train_latent_models itself:
// the very models reproduce_paper searches.
//
// Region: the latent grid is the codes' bounding box padded by 10 % of its extent on every side,
// then widened to a square (cube) about its centre so that both axes have the same scale, split into
// n^m cells (n = 64 for m = 2, 16 for m = 3); the region is the set of cells whose centre lies in the
// convex hull of the codes (where the training's latent augmentation puts its points).
//
// Writes into --out (default <source>/docs/latent): tables.md, latent_<model>.svg per 2-D model of
// replicate 0, models/<name>.txt (the four train_latent_models models, AutoencoderTpl text format).
// With the default --out it also rewrites the block between the latent_report markers of
// <source>/docs/latent.md with the tables. Output files do not depend on --threads. --quick (100
// epochs, 1 seed, 16² / 6³ cells) needs an explicit --out. Exit 0 / 1 (error) / 2 (bad arguments).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "doc_block.hpp"
#include "lego/core/error.hpp"
#include "lego/core/parallel.hpp"
#include "lego/core/rng.hpp"
#include "lego/nn/autoencoder.hpp"
#include "lego/pipeline/csv_table.hpp"
#include "lego/pipeline/figures.hpp"
#include "lego/pipeline/latent_models.hpp"
#include "lego/pipeline/stats.hpp"

namespace {

using namespace lego;
namespace fs = std::filesystem;
using pipeline::detail::fmt;

const char* kUsage =
    "usage: latent_report [--source DIR] [--out DIR] [--epochs 1000] [--seed S] [--seeds 10] [--threads 2] [--quick]\n";
const char* kBegin = "<!-- latent_report:begin -->";
const char* kEnd = "<!-- latent_report:end -->";

struct Options {
  std::string source = LEGO_SOURCE_DIR, out;
  int epochs = -1, seeds = -1, threads = 2;
  std::uint64_t seed = pipeline::LatentTrainOptions{}.seed;
  bool quick = false;
};

Options parse_arguments(int argc, char** argv) {
  Options o;
  lego_examples::cli::Arguments args(argc, argv, "latent_report", kUsage);
  while (args.next()) {
    const std::string& flag = args.flag();
    if (flag == "--quick") o.quick = true;
    else if (flag == "--source") o.source = args.value();
    else if (flag == "--out") o.out = args.value();
    else if (flag == "--epochs") o.epochs = int(args.int_value(1, 1000000));
    else if (flag == "--seeds") o.seeds = int(args.int_value(1, 100));
    else if (flag == "--threads") o.threads = int(args.int_value(1, 256));
    else if (flag == "--seed") o.seed = std::uint64_t(args.int_value(0, (1ll << 62)));
    else args.unknown();
  }
  if (o.quick && o.out.empty()) args.bad_argument("--quick needs --out DIR (it must not overwrite the committed docs/latent)");
  return o;
}

// The sweep's iso weights (screw, z = 2) with their labels; 0 and 1e-7 (the paper's) come first.
struct Weight {
  double w;
  const char* label;
};
const Weight kWeights[] = {{0.0, "0"},     {1e-7, "1e-7"}, {1e-5, "1e-5"}, {1e-4, "1e-4"}, {1e-3, "1e-3"},
                           {1e-2, "1e-2"}, {1e-1, "1e-1"}, {1.0, "1"},     {10.0, "10"}};
constexpr int kPaperWeight = 1;  // index of 1e-7 in kWeights

// A family of models: which features, which latent size, and its seed index k.
enum class Family { screw_2d, screw_3d, dh_2d };
const Family kFamilies[] = {Family::screw_2d, Family::screw_3d, Family::dh_2d};
int family_index(Family f) { return f == Family::screw_2d ? 0 : f == Family::screw_3d ? 1 : 2; }
int family_latent(Family f) { return f == Family::screw_3d ? 3 : 2; }
const char* family_data(Family f) { return f == Family::dh_2d ? "dh" : "screw"; }

// One training: family, weight (index into kWeights), replicate.
struct Job {
  Family family;
  int weight;
  int replicate;
};
double job_weight(const Job& j) { return kWeights[j.weight].w; }

// The file-name stem of a model: screw_ae_2d, screw_isoae_2d (w = 1e-7), screw_w1e-3_2d, ...
std::string model_name(const Job& j) {
  const std::string kind = j.weight == 0 ? "ae" : j.weight == kPaperWeight ? "isoae" : std::string("w") + kWeights[j.weight].label;
  return std::string(family_data(j.family)) + "_" + kind + "_" + std::to_string(family_latent(j.family)) + "d";
}
// A model's label in tables and figures.
std::string model_label(const Job& j) {
  const std::string kind = j.weight == 0 ? "AE" : "IsoAE";
  return std::string(j.family == Family::dh_2d ? "DH " : "screw ") + kind + " " + std::to_string(family_latent(j.family)) +
         "-D, w = " + kWeights[j.weight].label + (j.weight == kPaperWeight ? " (paper)" : "");
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Everything measured on one trained model (NaN where undefined, e.g. an empty region).
struct Metrics {
  double mse = kNaN;            // torch's MSE over every element of the whole data set
  double iso_codes = kNaN;      // L_iso at the codes (nn::isometric_loss)
  double iso_region = kNaN;     // L_iso at the region's cell centres
  double cond_mean = kNaN, cond_max = kNaN;  // cond(G) over the region
  double scale_ratio = kNaN;    // max / min of ‖J‖_F = √Tr G over the region
  double trace_codes = kNaN;    // mean Tr G at the codes
  double extent = kNaN;         // the longest side of the codes' bounding box
  double grad_ratio_init = kNaN;   // ‖∇L_iso‖ / ‖∇MSE‖ at the initial weights (full batch, unit weight)
  double grad_ratio_final = kNaN;  // the same at the trained weights
  long long region_cells = 0, cells = 0;
  // 2-D only, for the figure: the square box, per cell (row-major from the bottom-left, x fastest)
  // log10 cond(G) and whether the centre is in the hull, the codes and the hull's edges.
  int n = 0;
  Eigen::Vector2d lo = Eigen::Vector2d::Zero();
  double side = 0;
  std::vector<double> log_cond;
  std::vector<char> inside;
  Eigen::MatrixXd codes;
  std::vector<std::pair<int, int>> hull_edges;
};

// A facet of the convex hull of a point set: n·z ≤ c inside, with the point indices spanning it.
struct Facet {
  Eigen::VectorXd normal;
  double offset;
  std::vector<int> points;
};

// The facets of the convex hull of the columns of Z (m = 2 or 3 rows) by brute force over every
// m-subset: a subset spans a facet when all points lie on one side of its hyperplane (tolerance
// relative to the points' extent). Coplanar points give duplicate facets, which is harmless here.
std::vector<Facet> hull_facets(const Eigen::MatrixXd& Z) {
  const int m = int(Z.rows()), N = int(Z.cols());
  const double extent = (Z.rowwise().maxCoeff() - Z.rowwise().minCoeff()).maxCoeff();
  const double tol = 1e-9 * std::max(extent, 1e-300);
  std::vector<Facet> facets;
  auto consider = [&](std::vector<int> idx) {
    Eigen::VectorXd n(m);
    if (m == 2) {
      const Eigen::Vector2d d = Z.col(idx[1]) - Z.col(idx[0]);
      n << -d.y(), d.x();
    } else {
      const Eigen::Vector3d a = Z.col(idx[1]) - Z.col(idx[0]), b = Z.col(idx[2]) - Z.col(idx[0]);
      n = a.cross(b);
    }
    if (!(n.norm() > 1e-12 * extent * extent)) return;
    n.normalize();
    const double c = n.dot(Z.col(idx[0]));
    bool below = true, above = true;
    for (int l = 0; l < N; ++l) {
      const double s = n.dot(Z.col(l)) - c;
      below = below && s <= tol;
      above = above && s >= -tol;
    }
    if (below) facets.push_back({n, c, idx});
    else if (above) facets.push_back({-n, -c, idx});
  };
  for (int i = 0; i < N; ++i)
    for (int j = i + 1; j < N; ++j) {
      if (m == 2) consider({i, j});
      else
        for (int k = j + 1; k < N; ++k) consider({i, j, k});
    }
  return facets;
}

bool in_hull(const std::vector<Facet>& facets, const Eigen::VectorXd& z, double tol) {
  for (const auto& f : facets)
    if (f.normal.dot(z) > f.offset + tol) return false;
  return !facets.empty();
}

// ‖∇_θ L_iso‖ / ‖∇_θ MSE‖ of `ae` on the whole data set as one batch, augmentation drawn from aug_seed.
template <int In, int Latent>
double gradient_ratio(const nn::PaperAutoencoder<In, Latent>& ae, const Eigen::Matrix<double, In, Eigen::Dynamic>& X,
                      std::uint64_t aug_seed) {
  nn::AutoencoderWorkspaceTpl<double, In, 64, 32, Latent> ws(X.cols());
  Rng rng(aug_seed);
  ws.aug.draw(rng, X.cols());
  nn::loss_and_gradient(ae, ws, X, 1.0);
  Eigen::VectorXd total(ws.grad_enc.size() + ws.grad_dec.size());
  total << ws.grad_enc, ws.grad_dec;
  nn::loss_and_gradient(ae, ws, X, 0.0);
  Eigen::VectorXd recon(total.size());
  recon << ws.grad_enc, ws.grad_dec;
  return (total - recon).norm() / recon.norm();
}

// Trains (unless `trained` is given) and measures one model.
template <int In, int Latent>
Metrics run_job(const Eigen::Matrix<double, In, Eigen::Dynamic>& X, double weight, std::uint64_t seed, int epochs,
                int n, const nn::PaperAutoencoder<In, Latent>* trained) {
  using AE = nn::PaperAutoencoder<In, Latent>;
  auto ae = std::make_unique<AE>();
  nn::TrainOptions opt;
  opt.epochs = epochs;
  opt.iso_weight = weight;
  opt.seed = seed;
  auto init = std::make_unique<AE>();
  Rng init_rng(Rng::derive_seed(seed, 0));  // nn::train's initialisation stream
  init->init_torch_default(init_rng);
  Metrics m;
  m.grad_ratio_init = gradient_ratio(*init, X, Rng::derive_seed(seed, 3));
  if (trained) *ae = *trained;
  else nn::train(*ae, X, opt);
  m.grad_ratio_final = gradient_ratio(*ae, X, Rng::derive_seed(seed, 3));

  const Eigen::Index N = X.cols();
  const Eigen::MatrixXd Z = ae->encode_columns(X);
  double sq = 0;
  for (Eigen::Index i = 0; i < N; ++i) sq += (ae->decode(Z.col(i)) - X.col(i)).squaredNorm();
  m.mse = sq / double(N * In);
  using Iso = nn::IsometricDataTpl<double, Latent, 32, 64, In>;
  {
    Iso iso(N);
    m.iso_codes = nn::isometric_loss(ae->decoder, iso, Z);
    m.trace_codes = iso.tr_g.head(N).mean();
  }

  // The square (cubic) grid box and the hull.
  const Eigen::VectorXd zlo = Z.rowwise().minCoeff(), zhi = Z.rowwise().maxCoeff();
  m.extent = (zhi - zlo).maxCoeff();
  const double side = 1.2 * m.extent;
  const Eigen::VectorXd lo = 0.5 * (zlo + zhi) - Eigen::VectorXd::Constant(Latent, 0.5 * side);
  const std::vector<Facet> facets = hull_facets(Z);
  const double tol = 1e-9 * side;
  long long cells = 1;
  for (int k = 0; k < Latent; ++k) cells *= n;
  m.cells = cells;
  std::vector<Eigen::Index> region;
  Eigen::MatrixXd centres(Latent, cells);
  std::vector<double> cond(static_cast<std::size_t>(cells)), trace(static_cast<std::size_t>(cells));
  for (long long p = 0; p < cells; ++p) {
    long long rest = p;
    for (int k = 0; k < Latent; ++k, rest /= n) centres(k, p) = lo[k] + (double(rest % n) + 0.5) * side / n;
    const auto G = nn::pullback_metric(ae->decoder, centres.col(p));
    cond[std::size_t(p)] = nn::condition_number(G);
    trace[std::size_t(p)] = G.trace();
    if (in_hull(facets, centres.col(p), tol)) region.push_back(p);
  }
  m.region_cells = (long long)region.size();
  if (!region.empty()) {
    Eigen::MatrixXd R(Latent, Eigen::Index(region.size()));
    double sum = 0, worst = 0, tmin = std::numeric_limits<double>::infinity(), tmax = 0;
    for (std::size_t i = 0; i < region.size(); ++i) {
      R.col(Eigen::Index(i)) = centres.col(region[i]);
      const double c = cond[std::size_t(region[i])], t = trace[std::size_t(region[i])];
      sum += c, worst = std::max(worst, c), tmin = std::min(tmin, t), tmax = std::max(tmax, t);
    }
    m.cond_mean = sum / double(region.size());
    m.cond_max = worst;
    m.scale_ratio = std::sqrt(tmax / tmin);
    auto iso = std::make_unique<Iso>(R.cols());
    m.iso_region = nn::isometric_loss(ae->decoder, *iso, R);
  }
  if constexpr (Latent == 2) {
    m.n = n;
    m.lo = lo;
    m.side = side;
    m.codes = Z;
    m.log_cond.resize(std::size_t(cells));
    m.inside.assign(std::size_t(cells), 0);
    for (long long p = 0; p < cells; ++p) m.log_cond[std::size_t(p)] = std::log10(cond[std::size_t(p)]);
    for (Eigen::Index p : region) m.inside[std::size_t(p)] = 1;
    for (const auto& f : facets) m.hull_edges.emplace_back(f.points[0], f.points[1]);
  }
  return m;
}

// ---- figures ---------------------------------------------------------------------------------

// Viridis (matplotlib) at t ∈ [0, 1], linear between 9 anchors, mixed with white by `pale` ∈ [0, 1].
std::string viridis(double t, double pale) {
  static const double c[9][3] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},  {49, 104, 142}, {38, 130, 142},
                                 {31, 158, 137}, {53, 183, 121}, {110, 206, 88}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 8;
  const int i = std::min(7, int(t));
  const double f = t - i;
  char b[8];
  int rgb[3];
  for (int k = 0; k < 3; ++k) {
    const double v = (1 - f) * c[i][k] + f * c[i + 1][k];
    rgb[k] = int(std::lround(v + pale * (255 - v)));
  }
  std::snprintf(b, sizeof b, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return b;
}

constexpr double kLogCondMax = 3;  // the colour scale: cond(G) from 1 to 10^3 (clamped above)
constexpr int kLevels = 48;        // colour levels (cells of one level are merged into one rect)

// A label's box in pixels.
struct Box {
  double x0, y0, x1, y1;
  double overlap(const Box& o) const {
    return std::max(0.0, std::min(x1, o.x1) - std::max(x0, o.x0)) * std::max(0.0, std::min(y1, o.y1) - std::max(y0, o.y0));
  }
};

// The SVG of a 2-D model: log10 cond(G) per cell (pale outside the hull), the hull outline, the codes
// labelled by id (each label at the first of 8 places around its dot that overlaps no dot, no earlier
// label and not the frame, else where it overlaps least), a colour bar.
std::string latent_svg(const Metrics& m, const std::vector<std::string>& ids, const std::string& title,
                       const std::string& caption) {
  using pipeline::detail::svg_line;
  using pipeline::detail::svg_text;
  const double L = 60, T = 50, P = 512, W = 720, H = T + P + 100, cell = P / m.n;
  auto X = [&](double z) { return L + (z - m.lo.x()) / m.side * P; };
  auto Y = [&](double z) { return T + P - (z - m.lo.y()) / m.side * P; };
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt("%.0f", W) + "\" height=\"" + fmt("%.0f", H) +
                  "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += svg_text(W / 2, 24, title, 15, "middle");
  // Cells, row by row from the top: runs of equal colour in a row become one rectangle, and all
  // rectangles of one colour one path (keeps the file small).
  std::map<std::string, std::string> paths;
  for (int r = m.n - 1; r >= 0; --r) {
    int start = 0;
    std::string run;
    for (int c = 0; c <= m.n; ++c) {
      std::string col;
      if (c < m.n) {
        const std::size_t p = std::size_t(r) * std::size_t(m.n) + std::size_t(c);
        const double t = std::round(std::clamp(m.log_cond[p] / kLogCondMax, 0.0, 1.0) * (kLevels - 1)) / (kLevels - 1);
        col = viridis(t, m.inside[p] ? 0.0 : 0.6);
      }
      if (c > 0 && col != run) {
        paths[run] += "M" + fmt("%g", L + start * cell) + " " + fmt("%g", T + (m.n - 1 - r) * cell) + "h" + fmt("%g", (c - start) * cell) +
                      "v" + fmt("%g", cell) + "h-" + fmt("%g", (c - start) * cell) + "z";
        start = c;
      }
      if (c == 0 || col != run) run = col;
    }
  }
  s += "<g shape-rendering=\"crispEdges\">\n";
  for (const auto& [col, d] : paths) s += "<path fill=\"" + col + "\" d=\"" + d + "\"/>\n";
  s += "</g>\n";
  s += "<rect x=\"" + fmt("%.1f", L) + "\" y=\"" + fmt("%.1f", T) + "\" width=\"" + fmt("%.1f", P) + "\" height=\"" + fmt("%.1f", P) +
       "\" fill=\"none\" stroke=\"black\"/>\n";
  for (const auto& [i, j] : m.hull_edges)
    s += svg_line(X(m.codes(0, i)), Y(m.codes(1, i)), X(m.codes(0, j)), Y(m.codes(1, j)),
                  "stroke=\"black\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"");
  // Axes: ticks in latent units (both axes have the same scale).
  const double st = pipeline::detail::tick_step(m.side);
  for (double v = std::ceil(m.lo.x() / st) * st; v <= m.lo.x() + m.side; v += st) {
    s += svg_line(X(v), T + P, X(v), T + P + 4, "stroke=\"black\"");
    s += svg_text(X(v), T + P + 16, fmt("%g", std::abs(v) < 1e-9 * st ? 0.0 : v), 11, "middle");
  }
  for (double v = std::ceil(m.lo.y() / st) * st; v <= m.lo.y() + m.side; v += st) {
    s += svg_line(L - 4, Y(v), L, Y(v), "stroke=\"black\"");
    s += svg_text(L - 7, Y(v) + 4, fmt("%g", std::abs(v) < 1e-9 * st ? 0.0 : v), 11, "end");
  }
  s += svg_text(L + P / 2, T + P + 34, "z\u2081", 13, "middle");
  s += svg_text(18, T + P / 2, "z\u2082", 13, "middle");
  // Codes and labels.
  const double r = 3.5, font = 11, char_w = 6.7;  // DejaVu Sans at 11 px: ≈ 6.5 px a character
  std::vector<Box> taken;
  for (Eigen::Index i = 0; i < m.codes.cols(); ++i)
    taken.push_back({X(m.codes(0, i)) - r, Y(m.codes(1, i)) - r, X(m.codes(0, i)) + r, Y(m.codes(1, i)) + r});
  std::string dots, labels;
  for (Eigen::Index i = 0; i < m.codes.cols(); ++i) {
    const double x = X(m.codes(0, i)), y = Y(m.codes(1, i)), w = char_w * double(ids[std::size_t(i)].size());
    dots += "<circle cx=\"" + fmt("%.1f", x) + "\" cy=\"" + fmt("%.1f", y) + "\" r=\"" + fmt("%.1f", r) +
            "\" fill=\"white\" stroke=\"black\"/>\n";
    struct Candidate {
      double tx, ty;
      const char* anchor;
      Box box;
    };
    const Candidate cand[] = {
        {x + 6, y + 4, "start", {x + 6, y - 5, x + 6 + w, y + 6}},
        {x - 6, y + 4, "end", {x - 6 - w, y - 5, x - 6, y + 6}},
        {x, y - 7, "middle", {x - w / 2, y - 16, x + w / 2, y - 5}},
        {x, y + 15, "middle", {x - w / 2, y + 5, x + w / 2, y + 16}},
        {x + 4, y - 6, "start", {x + 4, y - 15, x + 4 + w, y - 4}},
        {x + 4, y + 14, "start", {x + 4, y + 4, x + 4 + w, y + 15}},
        {x - 4, y - 6, "end", {x - 4 - w, y - 15, x - 4, y - 4}},
        {x - 4, y + 14, "end", {x - 4 - w, y + 4, x - 4, y + 15}},
    };
    const Box plot{L, T, L + P, T + P};
    int best = 0;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 8; ++k) {
      double cost = 0;
      for (const Box& b : taken) cost += cand[k].box.overlap(b);
      const Box& b = cand[k].box;
      cost += (b.x1 - b.x0) * (b.y1 - b.y0) - b.overlap(plot);  // outside the plot counts as overlap
      if (cost < best_cost - 1e-9) best = k, best_cost = cost;
    }
    taken.push_back(cand[best].box);
    labels += svg_text(cand[best].tx, cand[best].ty, ids[std::size_t(i)], int(font), cand[best].anchor,
                       "stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\"");
  }
  s += labels + dots;  // dots on top: a label never hides a code
  // Colour bar.
  const double bx = L + P + 28, bw = 18;
  for (int k = 0; k < kLevels; ++k) {
    const double t = double(k) / (kLevels - 1), y0 = T + P - (k + 1) * P / kLevels;
    s += "<rect x=\"" + fmt("%.1f", bx) + "\" y=\"" + fmt("%.1f", y0) + "\" width=\"" + fmt("%.1f", bw) + "\" height=\"" +
         fmt("%.2f", P / kLevels + 0.5) + "\" fill=\"" + viridis(t, 0) + "\"/>\n";
  }
  s += "<rect x=\"" + fmt("%.1f", bx) + "\" y=\"" + fmt("%.1f", T) + "\" width=\"" + fmt("%.1f", bw) + "\" height=\"" + fmt("%.1f", P) +
       "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int e = 0; e <= int(kLogCondMax); ++e) {
    const double y = T + P - e / kLogCondMax * P;
    s += svg_line(bx + bw, y, bx + bw + 4, y, "stroke=\"black\"");
    const std::string label = e == int(kLogCondMax) ? "\u2265 1e" + std::to_string(e) : e == 0 ? "1" : "1e" + std::to_string(e);
    s += svg_text(bx + bw + 7, y + 4, label, 11);
  }
  s += svg_text(bx, T - 22, "cond(G)", 12);
  // Caption.
  s += svg_text(L, T + P + 56, "colour: cond(G) = \u03bb_max/\u03bb_min of G = J\u1d40J (log scale); pale: outside the convex hull "
                               "of the codes (dashed)",
                11);
  s += svg_text(L, T + P + 72, "dots: the robots' codes (ids from the CSV's first column)", 11);
  s += svg_text(L, T + P + 90, caption, 11);
  s += "</svg>\n";
  return s;
}

// ---- tables ----------------------------------------------------------------------------------

std::string num(double v, const char* f = "%.3g") { return std::isfinite(v) ? fmt(f, v) : std::isnan(v) ? "—" : "∞"; }

// "mean ± std" over seeds (sample std), or "mean" for one seed; "—" / "∞" when a value is not finite.
std::string mean_std(const std::vector<double>& v, const char* f = "%.3g") {
  for (double x : v)
    if (!std::isfinite(x)) return num(x, f);
  if (v.size() == 1) return num(v[0], f);
  return num(pipeline::mean(v), f) + " ± " + num(pipeline::sample_std(v), f);
}

// P(X ≥ k) for X ~ Binomial(n, 1/2): the one-sided sign test of k "wins" in n paired seeds.
double sign_test(int k, int n) {
  double p = 0, c = 1;  // c = C(n, i)
  for (int i = 0; i <= n; ++i) {
    if (i >= k) p += c;
    c = c * double(n - i) / double(i + 1);
  }
  return p / std::pow(2.0, n);
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  if (!out) throw Error("cannot open '" + p.string() + "' for writing");
  out << text;
  if (!out) throw Error("cannot write '" + p.string() + "'");
}

using Clock = std::chrono::steady_clock;

int run(const Options& o) {
  const auto t_start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t_start).count(); };
  const int epochs = o.epochs > 0 ? o.epochs : o.quick ? 100 : 1000;
  const int R = o.seeds > 0 ? o.seeds : o.quick ? 1 : 10;
  const int n2 = o.quick ? 16 : 64, n3 = o.quick ? 6 : 16;
  const fs::path source(o.source);
  const fs::path default_out = source / "docs" / "latent";
  const fs::path out = o.out.empty() ? default_out : fs::path(o.out);

  const pipeline::CsvTable screw_table = pipeline::load_csv_table((source / "data" / "robots_screw.csv").string());
  const pipeline::CsvTable dh_table = pipeline::load_csv_table((source / "data" / "robots_dh.csv").string());
  require(screw_table.values.cols() == design::screw_features && dh_table.values.cols() == design::dh_features,
          "robots_screw.csv must have 120 and robots_dh.csv 105 value columns");
  require(screw_table.ids == dh_table.ids, "robots_screw.csv and robots_dh.csv list different robots");
  const Eigen::Matrix<double, design::screw_features, Eigen::Dynamic> screw = screw_table.values.transpose();
  const Eigen::Matrix<double, design::dh_features, Eigen::Dynamic> dh = dh_table.values.transpose();
  const std::vector<std::string>& ids = screw_table.ids;
  const int N = int(ids.size());

  // The paper's four models, exactly as reproduce_paper trains them.
  pipeline::LatentTrainOptions lt;
  lt.epochs = epochs;
  lt.seed = o.seed;
  lt.threads = o.threads;
  std::fprintf(stderr, "latent_report: %d robots; training the 4 models of train_latent_models (%d epochs)\n", N, epochs);
  const auto paper = std::make_unique<pipeline::LatentModels>(pipeline::train_latent_models(screw, dh, lt));
  std::fprintf(stderr, "[%6.1f s] train_latent_models done\n", elapsed());

  std::vector<Job> jobs;
  for (Family f : kFamilies)
    for (int w = 0; w < int(std::size(kWeights)); ++w)
      if (f == Family::screw_2d || w <= kPaperWeight)
        for (int r = 0; r < R; ++r) jobs.push_back({f, w, r});
  auto seed_of = [&](const Job& j) { return Rng::derive_seed(o.seed, std::uint64_t(family_index(j.family) + 3 * j.replicate)); };

  std::vector<Metrics> results(jobs.size());
  std::atomic<int> done{0};
  auto work = [&](std::size_t i) {
    const Job& j = jobs[i];
    const bool r0 = j.replicate == 0;
    const double w = job_weight(j);
    const std::uint64_t seed = seed_of(j);
    switch (j.family) {
      case Family::screw_2d: {
        const auto* given = !r0 ? nullptr : j.weight == kPaperWeight ? &paper->screw_isoae : j.weight == 0 ? &paper->screw_ae : nullptr;
        results[i] = run_job<design::screw_features, 2>(screw, w, seed, epochs, n2, given);
        break;
      }
      case Family::screw_3d:
        results[i] = run_job<design::screw_features, 3>(screw, w, seed, epochs, n3,
                                                        r0 && j.weight == kPaperWeight ? &paper->screw_isoae_3d : nullptr);
        break;
      case Family::dh_2d:
        results[i] = run_job<design::dh_features, 2>(dh, w, seed, epochs, n2, r0 && j.weight == kPaperWeight ? &paper->dh_isoae : nullptr);
        break;
    }
    std::fprintf(stderr, "[%6.1f s] %3d/%zu %s, seed %d: MSE %.3g, cond mean %.3g\n", elapsed(), ++done, jobs.size(),
                 model_label(j).c_str(), j.replicate, results[i].mse, results[i].cond_mean);
  };
  // Every result depends only on its own job.
  parallel_for(int(jobs.size()), o.threads, [&](int i, int) { work(std::size_t(i)); });

  auto find = [&](Family f, int w, int r) -> const Metrics& {
    for (std::size_t i = 0; i < jobs.size(); ++i)
      if (jobs[i].family == f && jobs[i].weight == w && jobs[i].replicate == r) return results[i];
    throw Error("latent_report: no such job");
  };
  auto over_seeds = [&](Family f, int w, double Metrics::*field) {
    std::vector<double> v;
    for (int r = 0; r < R; ++r) v.push_back(find(f, w, r).*field);
    return v;
  };

  // Outputs.
  fs::create_directories(out / "models");
  paper->screw_isoae.save_file((out / "models" / "screw_isoae_2d.txt").string());
  paper->screw_ae.save_file((out / "models" / "screw_ae_2d.txt").string());
  paper->screw_isoae_3d.save_file((out / "models" / "screw_isoae_3d.txt").string());
  paper->dh_isoae.save_file((out / "models" / "dh_isoae_2d.txt").string());

  std::vector<std::string> figures;  // file names of the SVGs, in table order
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& j = jobs[i];
    if (j.replicate != 0 || family_latent(j.family) != 2) continue;
    const Metrics& m = results[i];
    const std::string file = "latent_" + model_name(j) + ".svg";
    const std::string caption = "recon MSE " + num(m.mse, "%.2e") + "; in the hull: cond(G) mean " + num(m.cond_mean) + ", max " +
                                num(m.cond_max) + ", \u2016J\u2016 max/min " + num(m.scale_ratio) + ", L_iso " + num(m.iso_region) +
                                " (min 0.5)";
    write_file(out / file, latent_svg(m, ids, model_label(j) + ", seed index " + std::to_string(family_index(j.family)), caption));
    figures.push_back(file);
  }

  // tables: the block that docs/latent.md embeds (image paths relative to `prefix`).
  const std::string region_rule = "cells of a " + std::to_string(n2) + "² (2-D) / " + std::to_string(n3) +
                                  "³ (3-D) grid over the codes' bounding box padded by 10 % and squared, whose centre lies in the "
                                  "codes' convex hull";
  auto block = [&](const std::string& prefix) {
    std::string t;
    t += "Generated by `latent_report" + std::string(o.quick ? " --quick" : "") + " --epochs " + std::to_string(epochs) +
         " --seeds " + std::to_string(R) + " --seed " + std::to_string(o.seed) + "` from data/robots_screw.csv and " +
         "data/robots_dh.csv (" + std::to_string(N) + " robots); do not edit by hand. Adam lr 1e-3, batch 10, " +
         std::to_string(epochs) + " epochs. Region: " + region_rule + ". MSE: mean over all " + std::to_string(N) +
         " × 120 (screw) or × 105 (DH) values. L_iso = E[Tr G²]/E[Tr G]² (minimum 1/m: 0.5 in 2-D, 0.333 in 3-D). " +
         "‖J‖ ratio: max/min of √Tr G over the region. Codes' extent: the longest side of their bounding box (reproduce_paper "
         "searches [−15, 15]²).\n\n";
    t += "### The paper's variants, seed index k (replicate 0)\n\n"
         "Rows marked ★ are the four models of `pipeline::train_latent_models` (what reproduce_paper searches), saved in "
         "`models/`; the AE 3-D and DH AE rows are trained the same way (same seed as their IsoAE).\n\n";
    t += "| model | k | recon MSE | L_iso (codes) | L_iso (region) | cond(G) mean | cond(G) max | ‖J‖ max/min | mean Tr G (codes) | "
         "w·L_iso / MSE | region cells |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (Family f : kFamilies)
      for (int w : {0, kPaperWeight}) {
        const Job j{f, w, 0};
        const Metrics& m = find(f, w, 0);
        const bool star = w == kPaperWeight || f == Family::screw_2d;
        t += "| " + model_label(j) + (star ? " ★" : "") + " | " + std::to_string(family_index(f)) + " | " + num(m.mse, "%.2e") + " | " +
             num(m.iso_codes) + " | " + num(m.iso_region) + " | " + num(m.cond_mean) + " | " + num(m.cond_max) + " | " +
             num(m.scale_ratio) + " | " + num(m.trace_codes) + " | " + (w == 0 ? "0" : num(job_weight(j) * m.iso_codes / m.mse, "%.1e")) + " | " +
             std::to_string(m.region_cells) + " / " + std::to_string(m.cells) + " |\n";
      }
    if (R > 1) {
      t += "\n### Across " + std::to_string(R) + " seeds (mean ± sample std; seed index k + 3r, r = 0.." + std::to_string(R - 1) +
           ")\n\n| model | recon MSE | L_iso (codes) | L_iso (region) | cond(G) mean | cond(G) max | ‖J‖ max/min |\n"
           "|---|---:|---:|---:|---:|---:|---:|\n";
      for (Family f : kFamilies)
        for (int w : {0, kPaperWeight})
          t += "| " + model_label({f, w, 0}) + " | " + mean_std(over_seeds(f, w, &Metrics::mse), "%.2e") + " | " +
               mean_std(over_seeds(f, w, &Metrics::iso_codes)) + " | " + mean_std(over_seeds(f, w, &Metrics::iso_region)) + " | " +
               mean_std(over_seeds(f, w, &Metrics::cond_mean)) + " | " + mean_std(over_seeds(f, w, &Metrics::cond_max)) + " | " +
               mean_std(over_seeds(f, w, &Metrics::scale_ratio)) + " |\n";
    }
    if (R > 1) {
      t += "\n### Per seed: recon MSE of the AE (w = 0) → the IsoAE (w = 1e-7), same seed\n\n| model |";
      for (int r = 0; r < R; ++r) t += " r = " + std::to_string(r) + " |";
      t += " IsoAE lower (one-sided sign test) |\n|---|";
      for (int r = 0; r <= R; ++r) t += "---:|";
      t += "\n";
      for (Family f : kFamilies) {
        int lower = 0;
        t += std::string("| ") + (f == Family::dh_2d ? "DH " : "screw ") + std::to_string(family_latent(f)) + "-D |";
        for (int r = 0; r < R; ++r) {
          const double a = find(f, 0, r).mse, b = find(f, kPaperWeight, r).mse;
          lower += b < a;
          t += " " + num(a, "%.2e") + " → " + num(b, "%.2e") + " |";
        }
        t += " " + std::to_string(lower) + " of " + std::to_string(R) + " (p = " + fmt("%.3f", sign_test(lower, R)) + ") |\n";
      }
    }
    t += "\n### Iso-weight sweep (screw, z = 2, " + std::to_string(R) + (R > 1 ? " seeds, mean ± std" : " seed") +
         "; every weight sees the same initialisations and batches)\n\n"
         "| w | recon MSE | L_iso (codes) | L_iso (region) | cond(G) mean | cond(G) max | ‖J‖ max/min | codes' extent | w·L_iso / MSE |\n"
         "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (int w = 0; w < int(std::size(kWeights)); ++w) {
      std::vector<double> share;
      for (int r = 0; r < R; ++r) share.push_back(kWeights[w].w * find(Family::screw_2d, w, r).iso_codes / find(Family::screw_2d, w, r).mse);
      t += std::string("| ") + kWeights[w].label + (w == kPaperWeight ? " (paper)" : "") + " | " +
           mean_std(over_seeds(Family::screw_2d, w, &Metrics::mse), "%.2e") + " | " +
           mean_std(over_seeds(Family::screw_2d, w, &Metrics::iso_codes)) + " | " +
           mean_std(over_seeds(Family::screw_2d, w, &Metrics::iso_region)) + " | " +
           mean_std(over_seeds(Family::screw_2d, w, &Metrics::cond_mean)) + " | " +
           mean_std(over_seeds(Family::screw_2d, w, &Metrics::cond_max)) + " | " +
           mean_std(over_seeds(Family::screw_2d, w, &Metrics::scale_ratio)) + " | " +
           mean_std(over_seeds(Family::screw_2d, w, &Metrics::extent)) + " | " + (w == 0 ? "0" : mean_std(share, "%.1e")) + " |\n";
    }
    t += "\nGradient of the isometric term against the reconstruction's, ‖∇θ L_iso‖ / ‖∇θ MSE‖ with unit weight, whole data "
         "set as one batch (one augmentation draw): at the initial weights " +
         mean_std(over_seeds(Family::screw_2d, 0, &Metrics::grad_ratio_init)) + " (screw 2-D), " +
         mean_std(over_seeds(Family::screw_3d, 0, &Metrics::grad_ratio_init)) + " (screw 3-D), " +
         mean_std(over_seeds(Family::dh_2d, 0, &Metrics::grad_ratio_init)) +
         " (DH 2-D); at the trained AEs (w = 0) " + mean_std(over_seeds(Family::screw_2d, 0, &Metrics::grad_ratio_final)) +
         " (screw 2-D), " + mean_std(over_seeds(Family::screw_3d, 0, &Metrics::grad_ratio_final)) + " (screw 3-D), " +
         mean_std(over_seeds(Family::dh_2d, 0, &Metrics::grad_ratio_final)) + " (DH 2-D). The weighted term's gradient is w times this.\n";
    t += "\n### Latent maps (replicate 0)\n\n";
    for (const auto& f : figures) t += "![" + f + "](" + prefix + f + ")\n";
    return t;
  };
  write_file(out / "tables.md", "# Latent spaces: reconstruction and distortion\n\n" + block(""));

  bool doc_updated = false;
  if (o.out.empty() || fs::weakly_canonical(out) == fs::weakly_canonical(default_out)) {
    const fs::path doc = source / "docs" / "latent.md";
    lego_examples::rewrite_doc_block(doc.string(), kBegin, kEnd, block("latent/"));
    doc_updated = true;
  }
  std::fprintf(stderr, "[%6.1f s] wrote %s (tables.md, %zu SVGs, models/)%s\n", elapsed(), out.string().c_str(), figures.size(),
               doc_updated ? " and the block of docs/latent.md" : "");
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
