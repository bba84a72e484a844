#pragma once
// The four latent design spaces of the paper's experiments (§V, App. D), each an autoencoder trained
// once with a fixed seed on the embedded dataset: screw IsoAE 2-D (ours), screw AE 2-D (iso weight 0),
// screw IsoAE 3-D, DH IsoAE 2-D; and the methods that search them, plus the 120-D baseline.
#include <cstdint>
#include <string>
#include <vector>
#include <algorithm>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/parallel.hpp"
#include "lego/core/rng.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/dh_features.hpp"
#include "lego/nn/autoencoder.hpp"

namespace lego::pipeline {

// The searched design spaces, in Table I order.
enum class Method { baseline, dh_isoae, screw_isoae, screw_ae, screw_isoae_3d };
inline constexpr Method all_methods[] = {Method::baseline, Method::dh_isoae, Method::screw_isoae, Method::screw_ae,
                                         Method::screw_isoae_3d};

// The method's id in table1.csv.
inline const char* method_name(Method m) {
  switch (m) {
    case Method::baseline: return "baseline";
    case Method::dh_isoae: return "dh_isoae";
    case Method::screw_isoae: return "screw_isoae";
    case Method::screw_ae: return "screw_ae";
    case Method::screw_isoae_3d: return "screw_isoae_3d";
  }
  return "?";
}

// The method's label in tables and figures.
inline const char* method_label(Method m) {
  switch (m) {
    case Method::baseline: return "Baseline (120-D screw)";
    case Method::dh_isoae: return "DH + IsoAE (2-D)";
    case Method::screw_isoae: return "Screw + IsoAE (2-D, ours)";
    case Method::screw_ae: return "Screw + AE (2-D)";
    case Method::screw_isoae_3d: return "Screw + IsoAE (3-D)";
  }
  return "?";
}

// The dimension of the box the method searches.
inline int method_dim(Method m) {
  return m == Method::baseline ? design::screw_features : m == Method::screw_isoae_3d ? 3 : 2;
}

// How the latent models are trained (paper App. D defaults; iso_weight kept an option, REFERENCE §2).
struct LatentTrainOptions {
  double iso_weight = 1e-7;
  int epochs = 1000;
  int batch_size = 10;
  double lr = 1e-3;
  std::uint64_t seed = 20260101;  // one fixed seed; each model gets derive_seed(seed, its index)
  int threads = 2;                // models are trained concurrently; never changes the weights
};

struct LatentModels {
  nn::PaperAutoencoder<design::screw_features, 2> screw_isoae, screw_ae;
  nn::PaperAutoencoder<design::screw_features, 3> screw_isoae_3d;
  nn::PaperAutoencoder<design::dh_features, 2> dh_isoae;
  LatentTrainOptions options;
  // Final training reconstruction MSE per model (screw_isoae, screw_ae, screw_isoae_3d, dh_isoae).
  double final_mse[4] = {0, 0, 0, 0};
};

// Trains the four models on screw (120 × N) and dh (105 × N) feature columns. The screw AE and
// IsoAE share one seed (nn::train: same initialisation and batches, only the loss differs), so the
// ablation isolates the isometric term. Throws what nn::train throws.
inline LatentModels train_latent_models(const Eigen::MatrixXd& screw, const Eigen::MatrixXd& dh,
                                        const LatentTrainOptions& options) {
  require(screw.rows() == design::screw_features && dh.rows() == design::dh_features && screw.cols() >= 2,
          "train_latent_models: expected 120 × N screw and 105 × N DH features");
  LatentModels m;
  m.options = options;
  auto opts = [&](double iso, std::uint64_t k) {
    nn::TrainOptions o;
    o.epochs = options.epochs;
    o.batch_size = options.batch_size;
    o.iso_weight = iso;
    o.adam.lr = options.lr;
    o.seed = Rng::derive_seed(options.seed, k);
    return o;
  };
  // The last epoch's reconstruction MSE (NaN-free 0 when epochs = 0: only the initialisation ran).
  auto last = [](const nn::TrainHistory& h) { return h.reconstruction.empty() ? 0.0 : h.reconstruction.back(); };
  auto job = [&](int i) {
    switch (i) {
      case 0: m.final_mse[0] = last(nn::train(m.screw_isoae, screw, opts(options.iso_weight, 0))); break;
      case 1: m.final_mse[1] = last(nn::train(m.screw_ae, screw, opts(0.0, 0))); break;
      case 2: m.final_mse[2] = last(nn::train(m.screw_isoae_3d, screw, opts(options.iso_weight, 1))); break;
      case 3: m.final_mse[3] = last(nn::train(m.dh_isoae, dh, opts(options.iso_weight, 2))); break;
    }
  };
  // Each model's weights depend only on its own seed, whichever thread trains it.
  parallel_for(4, options.threads, [&](int i, int) { job(i); });
  return m;
}

// The design vector of method m at point z of its box: g(z) for a latent method, z itself for the
// baseline (120-D screw or 105-D DH, see method_is_dh).
inline Eigen::VectorXd method_vector(const LatentModels& models, Method m, const Eigen::Ref<const Eigen::VectorXd>& z) {
  require(z.size() == method_dim(m), "method_vector: point of the wrong dimension");
  switch (m) {
    case Method::baseline: return z;
    case Method::dh_isoae: return models.dh_isoae.decode(z);
    case Method::screw_isoae: return models.screw_isoae.decode(z);
    case Method::screw_ae: return models.screw_ae.decode(z);
    case Method::screw_isoae_3d: return models.screw_isoae_3d.decode(z);
  }
  return z;
}

// Whether method m's vectors are DH (105-D) rather than screw (120-D) features.
inline bool method_is_dh(Method m) { return m == Method::dh_isoae; }

// The mirrored full upper body of method m at z (decode_screw or decode_dh of method_vector).
// Throws InvalidArgument when the decoded vector is not finite.
inline design::DecodedDesign method_design(const LatentModels& models, Method m, const Eigen::Ref<const Eigen::VectorXd>& z) {
  const Eigen::VectorXd x = method_vector(models, m, z);
  return method_is_dh(m) ? design::decode_dh(x) : design::decode_screw(x);
}

}  // namespace lego::pipeline
