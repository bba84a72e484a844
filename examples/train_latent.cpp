// train_latent: trains the paper's (isometric) autoencoder on a feature CSV and reports how well it
// reconstructs and how distorted its latent space is.
//
//   train_latent --out DIR [--features data/robots_screw.csv] [--latent 2] [--iso-weight 1e-7] [--seed 0]
//                [--epochs 1000] [--batch 10] [--grid 32]
//
// The CSV has a header line, then one robot per line: an id, then 120 (screw) or 105 (DH) numbers;
// the input width is taken from the file. Prints the reconstruction MSE (torch's mean over every
// element), L_iso = E[Tr G²]/E[Tr G]² at the data's codes and on a grid over the box the codes
// occupy, and the mean / max condition number of G = JᵀJ at both. Writes DIR/model.txt (the model in
// lego::nn::AutoencoderTpl's text format) and DIR/losses.csv (the losses per epoch). Exit code 0 on success, 1 on an error, 2 on bad arguments.
#include <cmath>
#include <cstdio>
#include <sstream>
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
  std::string features = std::string(LEGO_SOURCE_DIR) + "/data/robots_screw.csv", out;
  int latent = 2;
  double iso_weight = 1e-7;
  std::uint64_t seed = 0;
  int epochs = 1000, batch = 10, grid = 0;
};

struct Table {
  std::vector<std::string> ids;
  Eigen::MatrixXd x;  // width × N, one robot per column
};

Options parse_arguments(int argc, char** argv) {
  Options o;
  lego_examples::cli::Parser p("train_latent",
                               "Trains the paper's (isometric) autoencoder on a feature CSV, reports its reconstruction\n"
                               "and distortion, and writes DIR/model.txt and DIR/losses.csv.");
  p.out(o.out, "where model.txt and losses.csv go").required();
  p.value("--features", o.features, "FILE.csv", "an id column, then 120 (screw) or 105 (DH) values per robot")
      .defaults("data/robots_screw.csv");
  p.value("--latent", o.latent, "2|3", "the latent dimension", 2, 3);
  p.value("--iso-weight", o.iso_weight, "W", "weight of the isometric loss; 0 = a plain autoencoder (the paper: 1e-7)", 0,
          std::numeric_limits<double>::infinity());
  p.seed(o.seed, "the weights and the batches");
  p.value("--epochs", o.epochs, "N", "training epochs", 0, 10000000);
  p.value("--batch", o.batch, "N", "mini-batch size", 1, 100000);
  p.value("--grid", o.grid, "N", "grid cells per axis for the distortion over the codes' box", 2, 1000).defaults("32 in 2-D, 10 in 3-D");
  p.parse(argc, argv);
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
  lego_examples::cli::make_output_directory(o.out);
  const std::string model_file = o.out + "/model.txt";
  ae->save_file(model_file);
  std::ostringstream losses;
  losses << "epoch,total,reconstruction,isometric\n";
  for (std::size_t e = 0; e < h.total.size(); ++e) {
    losses << e + 1 << ',' << h.total[e] << ',' << h.reconstruction[e] << ',';
    if (!h.isometric.empty()) losses << h.isometric[e];
    losses << '\n';
  }
  lego_examples::cli::write_file(o.out + "/losses.csv", losses.str());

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
              o.iso_weight, (unsigned long long)o.seed, o.epochs, o.batch, model_file.c_str());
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
    std::cerr << "train_latent: " << e.what() << "\n";
    return 1;
  }
}
