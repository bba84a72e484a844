// train_latent: trains the paper's (isometric) autoencoder on a feature CSV and reports how well it
// reconstructs and how distorted its latent space is.
//
//   train_latent --features data/robots_screw.csv --latent 2 --iso-weight 1e-7 --seed 0 --out model.txt
//                [--epochs 1000] [--batch 10] [--grid 32] [--history losses.csv]
//
// The CSV has a header line, then one robot per line: an id, then 120 (screw) or 105 (DH) numbers;
// the input width is taken from the file. Prints the reconstruction MSE (torch's mean over every
// element), L_iso = E[Tr G²]/E[Tr G]² at the data's codes and on a grid over the box the codes
// occupy, and the mean / max condition number of G = JᵀJ at both. Writes the model in
// lego::nn::AutoencoderTpl's text format. Exit code 0 on success, 1 on an error, 2 on bad arguments.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "lego/core/error.hpp"
#include "lego/nn/autoencoder.hpp"
#include "lego/io/csv.hpp"
#include "lego/pipeline/protocol.hpp"

namespace {

using namespace lego;

struct Options {
  std::string features, out, history;
  int latent = 0;
  double iso_weight = -1;
  std::uint64_t seed = 0;
  bool have_seed = false;
  int epochs = 1000, batch = 10, grid = 0;
};

struct Table {
  std::vector<std::string> ids;
  Eigen::MatrixXd x;  // width × N, one robot per column
};

const char* kUsage =
    "usage: train_latent --features FILE.csv --latent 2|3 --iso-weight W --seed S --out FILE\n"
    "                    [--epochs 1000] [--batch 10] [--grid N] [--history FILE.csv]\n";

Options parse_arguments(int argc, char** argv) {
  Options o;
  lego_examples::cli::Arguments args(argc, argv, "train_latent", kUsage);
  while (args.next()) {
    const std::string& flag = args.flag();
    if (flag == "--features") o.features = args.value();
    else if (flag == "--out") o.out = args.value();
    else if (flag == "--history") o.history = args.value();
    else if (flag == "--latent") o.latent = int(args.int_value(2, 3));
    else if (flag == "--epochs") o.epochs = int(args.int_value(0, 10000000));
    else if (flag == "--batch") o.batch = int(args.int_value(1, 100000));
    else if (flag == "--grid") o.grid = int(args.int_value(2, 1000));
    else if (flag == "--seed") {
      o.seed = std::uint64_t(args.int_value(0, (1ll << 62)));
      o.have_seed = true;
    } else if (flag == "--iso-weight") {
      o.iso_weight = args.double_value(0, std::numeric_limits<double>::infinity());
    } else {
      args.unknown();
    }
  }
  if (o.features.empty()) args.bad_argument("--features is required");
  if (o.out.empty()) args.bad_argument("--out is required");
  if (o.latent == 0) args.bad_argument("--latent is required (2 or 3)");
  if (o.iso_weight < 0) args.bad_argument("--iso-weight is required (0 = plain autoencoder; the paper uses 1e-7)");
  if (!o.have_seed) args.bad_argument("--seed is required");
  return o;
}

// Reads the feature CSV (io::load_csv_table); throws ParseError naming the file unless it has
// at least one row of 120 (screw) or 105 (DH) numbers after the id.
Table read_features(const std::string& path) {
  const io::CsvTable csv = io::load_csv_table(path);
  const Eigen::Index width = csv.values.cols();
  if (width != 120 && width != 105)
    throw ParseError(path, 1, 1,
                     "expected 120 (screw) or 105 (DH) feature columns after the id, got " + std::to_string(width));
  if (csv.ids.empty()) throw ParseError(path, 0, 0, "expected at least one data row after the header");
  return {csv.ids, csv.values.transpose()};
}

// Mean and max condition number of G over the columns of Z.
template <class Decoder>
std::pair<double, double> condition_stats(const Decoder& dec, const Eigen::MatrixXd& Z) {
  double sum = 0, worst = 0;
  for (Eigen::Index i = 0; i < Z.cols(); ++i) {
    const double c = nn::condition_number(nn::pullback_metric(dec, Z.col(i)));
    sum += c;
    worst = std::max(worst, c);
  }
  return {sum / double(Z.cols()), worst};
}

template <int In, int Latent>
int run(const Options& o, const Table& t) {
  using AE = pipeline::PaperAutoencoder<In, Latent>;
  const Eigen::Matrix<double, In, Eigen::Dynamic> X = t.x;
  const Eigen::Index N = X.cols();
  auto ae = std::make_unique<AE>();
  nn::TrainOptions opt;
  opt.epochs = o.epochs;
  opt.batch_size = o.batch;
  opt.iso_weight = o.iso_weight;
  opt.seed = o.seed;
  const nn::TrainHistory h = nn::train(*ae, X, opt);
  ae->save_file(o.out);

  if (!o.history.empty()) {
    std::ofstream f(o.history);
    if (!f) throw Error("cannot open '" + o.history + "' for writing");
    f << "epoch,total,reconstruction,isometric\n";
    for (std::size_t e = 0; e < h.total.size(); ++e) {
      f << e + 1 << ',' << h.total[e] << ',' << h.reconstruction[e] << ',';
      if (!h.isometric.empty()) f << h.isometric[e];
      f << '\n';
    }
  }

  // Reconstruction error of the trained model on the whole data set.
  const Eigen::MatrixXd Z = ae->encode_columns(X);
  double sq = 0;
  for (Eigen::Index i = 0; i < N; ++i) sq += (ae->decode(Z.col(i)) - X.col(i)).squaredNorm();
  const double mse = sq / double(N * In);

  // Distortion at the codes and on a grid over the box the codes occupy.
  using Iso = nn::IsometricDataTpl<double, Latent, 32, 64, In>;
  auto iso_data = std::make_unique<Iso>(N);
  const double iso_codes = nn::isometric_loss(ae->decoder, *iso_data, Z);
  const int g = o.grid > 0 ? o.grid : (Latent == 2 ? 32 : 10);
  Eigen::Index grid_points = 1;
  for (int k = 0; k < Latent; ++k) grid_points *= g;
  const Eigen::VectorXd lo = Z.rowwise().minCoeff(), hi = Z.rowwise().maxCoeff();
  Eigen::MatrixXd grid(Latent, grid_points);
  for (Eigen::Index p = 0; p < grid_points; ++p) {
    Eigen::Index rest = p;
    for (int k = 0; k < Latent; ++k) {
      const double s = double(rest % g) / double(g - 1);
      rest /= g;
      grid(k, p) = lo[k] + s * (hi[k] - lo[k]);
    }
  }
  auto iso_grid = std::make_unique<Iso>(grid_points);
  const double iso_on_grid = nn::isometric_loss(ae->decoder, *iso_grid, grid);
  const auto [cond_codes_mean, cond_codes_max] = condition_stats(ae->decoder, Z);
  const auto [cond_grid_mean, cond_grid_max] = condition_stats(ae->decoder, grid);

  std::printf("features      %s (%lld robots x %d values)\n", o.features.c_str(), (long long)N, In);
  std::printf("model         %d-64-32-%d, iso weight %g, seed %llu, %d epochs, batch %d -> %s\n", In, Latent,
              o.iso_weight, (unsigned long long)o.seed, o.epochs, o.batch, o.out.c_str());
  if (!h.total.empty())
    std::printf("training loss %.6g (first epoch) -> %.6g (last epoch)\n", h.total.front(), h.total.back());
  std::printf("recon MSE     %.6g (mean over all %lld values)\n", mse, (long long)(N * In));
  std::printf("L_iso         %.6g at the %lld codes, %.6g on a %d^%d grid over their box (minimum 1/%d = %.4g)\n",
              iso_codes, (long long)N, iso_on_grid, g, Latent, Latent, 1.0 / Latent);
  std::printf("cond(G)       mean %.4g, max %.4g at the codes; mean %.4g, max %.4g on the grid\n", cond_codes_mean,
              cond_codes_max, cond_grid_mean, cond_grid_max);
  std::printf("latent box   ");
  for (int k = 0; k < Latent; ++k) std::printf(" z%d in [%.4g, %.4g]", k, lo[k], hi[k]);
  std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_arguments(argc, argv);
  try {
    const Table t = read_features(o.features);
    const bool screw = t.x.rows() == 120;
    if (screw) return o.latent == 2 ? run<120, 2>(o, t) : run<120, 3>(o, t);
    return o.latent == 2 ? run<105, 2>(o, t) : run<105, 3>(o, t);
  } catch (const std::exception& e) {
    std::cerr << "train_latent: error: " << e.what() << "\n";
    return 1;
  }
}
