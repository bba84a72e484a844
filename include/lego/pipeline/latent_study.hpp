#pragma once
// The latent-space study of docs/latent.md: the paper's autoencoders trained on the committed features
// and measured (latent_analysis.hpp): families screw 2-D, screw 3-D and DH 2-D, each with iso weights
// 0 and 1e-7 (the paper's), the screw 2-D family also with the sweep weights (latent_study_weights);
// R seeds per setting, each trained with nn::train (Adam 1e-3, batch 10).
//
// Seeds: family k (0 screw 2-D, 1 screw 3-D, 2 DH 2-D), replicate r: Rng::derive_seed(S, k + 3 r), the
// same for every weight (so a sweep row differs from its neighbours only in the loss). Replicate 0 is
// train_latent_models' seeding, and its four models (screw IsoAE 2-D / AE 2-D / IsoAE 3-D, DH IsoAE
// 2-D) are taken from train_latent_models itself: the very models reproduce_paper searches.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/parallel.hpp"
#include "lego/core/rng.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/pipeline/latent_analysis.hpp"
#include "lego/pipeline/latent_models.hpp"
#include "lego/pipeline/protocol.hpp"

namespace lego::pipeline {

// The sweep's iso weights (screw, z = 2) with their labels; 0 and 1e-7 (the paper's) come first.
struct IsoWeight {
  double w;
  const char* label;
};
inline constexpr IsoWeight latent_study_weights[] = {{0.0, "0"},     {1e-7, "1e-7"}, {1e-5, "1e-5"}, {1e-4, "1e-4"}, {1e-3, "1e-3"},
                                                     {1e-2, "1e-2"}, {1e-1, "1e-1"}, {1.0, "1"},     {10.0, "10"}};
inline constexpr int num_study_weights = int(sizeof(latent_study_weights) / sizeof(latent_study_weights[0]));
inline constexpr int paper_weight_index = 1;  // 1e-7

// A family of models: which features, which latent size; its seed index is int(family).
enum class LatentFamily { screw_2d = 0, screw_3d = 1, dh_2d = 2 };
inline constexpr LatentFamily latent_families[] = {LatentFamily::screw_2d, LatentFamily::screw_3d, LatentFamily::dh_2d};
constexpr int family_latent(LatentFamily f) { return f == LatentFamily::screw_3d ? 3 : 2; }
constexpr const char* family_data(LatentFamily f) { return f == LatentFamily::dh_2d ? "dh" : "screw"; }

// One training: family, weight (index into latent_study_weights), replicate.
struct LatentJob {
  LatentFamily family;
  int weight;
  int replicate;
  double iso_weight() const { return latent_study_weights[weight].w; }
};

// The file-name stem of a model: screw_ae_2d, screw_isoae_2d (w = 1e-7), screw_w1e-3_2d, ...
inline std::string model_name(const LatentJob& j) {
  const std::string kind = j.weight == 0 ? "ae" : j.weight == paper_weight_index ? "isoae" : std::string("w") + latent_study_weights[j.weight].label;
  return std::string(family_data(j.family)) + "_" + kind + "_" + std::to_string(family_latent(j.family)) + "d";
}
// A model's label in tables and figures.
inline std::string model_label(const LatentJob& j) {
  const std::string kind = j.weight == 0 ? "AE" : "IsoAE";
  return std::string(j.family == LatentFamily::dh_2d ? "DH " : "screw ") + kind + " " + std::to_string(family_latent(j.family)) +
         "-D, w = " + latent_study_weights[j.weight].label + (j.weight == paper_weight_index ? " (paper)" : "");
}

struct LatentStudyOptions {
  int epochs = 1000;
  int seeds = 10;                                 // replicates R per setting
  std::uint64_t seed = LatentTrainOptions{}.seed;
  int grid_2d = 64, grid_3d = 16;                 // cells per axis of the region grid
  int threads = 2;                                // never changes a result
  // Called (serialised) after every trained model: the share of the models done and a line on it.
  std::function<void(double fraction, const std::string& message)> progress;
};

// Every job's metrics, and the four models of train_latent_models (replicate 0).
struct LatentStudy {
  LatentStudyOptions options;
  std::vector<LatentJob> jobs;
  std::vector<LatentMetrics> results;  // per job
  std::unique_ptr<LatentModels> paper;

  // The metrics of (family, weight, replicate); throws InvalidArgument when the study has no such job.
  const LatentMetrics& find(LatentFamily f, int w, int r) const {
    for (std::size_t i = 0; i < jobs.size(); ++i)
      if (jobs[i].family == f && jobs[i].weight == w && jobs[i].replicate == r) return results[i];
    throw InvalidArgument("LatentStudy::find: no such job");
  }
  // One metric of (family, weight) over the replicates.
  std::vector<double> over_seeds(LatentFamily f, int w, double LatentMetrics::*field) const {
    std::vector<double> v;
    for (int r = 0; r < options.seeds; ++r) v.push_back(find(f, w, r).*field);
    return v;
  }
};

namespace detail {
// Trains (unless `trained` is given) and measures one model with the seed streams of nn::train.
template <int In, int Latent, class D>
LatentMetrics study_model(const Eigen::MatrixBase<D>& X, double weight, std::uint64_t seed, int epochs, int n,
                          const PaperAutoencoder<In, Latent>* trained) {
  using AE = PaperAutoencoder<In, Latent>;
  auto init = std::make_unique<AE>();
  Rng init_rng(Rng::derive_seed(seed, 0));  // nn::train's initialisation stream
  init->init_torch_default(init_rng);
  auto ae = std::make_unique<AE>();
  if (trained) {
    *ae = *trained;
  } else {
    nn::TrainOptions opt;
    opt.epochs = epochs;
    opt.iso_weight = weight;
    opt.seed = seed;
    nn::train(*ae, X, opt);
  }
  LatentMetrics m = analyse_latent(*ae, X, n);
  m.grad_ratio_init = gradient_ratio(*init, X, Rng::derive_seed(seed, 3));
  m.grad_ratio_final = gradient_ratio(*ae, X, Rng::derive_seed(seed, 3));
  return m;
}
}  // namespace detail

// Runs the study on screw (120 × N) and dh (105 × N) feature columns (see the file comment). The
// results do not depend on options.threads. Throws what nn::train throws.
template <class DS, class DD>
LatentStudy run_latent_study(const Eigen::MatrixBase<DS>& screw, const Eigen::MatrixBase<DD>& dh, const LatentStudyOptions& options) {
  require(screw.rows() == design::screw_features && dh.rows() == design::dh_features, "run_latent_study: expected 120 × N and 105 × N");
  require(options.seeds >= 1 && options.epochs >= 0, "run_latent_study: seeds >= 1 and epochs >= 0 required");
  LatentStudy study;
  study.options = options;
  LatentTrainOptions lt;
  lt.epochs = options.epochs;
  lt.seed = options.seed;
  lt.threads = options.threads;
  study.paper = std::make_unique<LatentModels>(train_latent_models(screw, dh, lt));
  if (options.progress) options.progress(0, "train_latent_models done");
  for (LatentFamily f : latent_families)
    for (int w = 0; w < num_study_weights; ++w)
      if (f == LatentFamily::screw_2d || w <= paper_weight_index)
        for (int r = 0; r < options.seeds; ++r) study.jobs.push_back({f, w, r});
  study.results.resize(study.jobs.size());
  const LatentModels& paper = *study.paper;
  std::mutex progress_mutex;
  int done = 0;
  parallel_for(int(study.jobs.size()), options.threads, [&](int i, int) {
    const LatentJob& j = study.jobs[std::size_t(i)];
    const bool r0 = j.replicate == 0, paper_w = j.weight == paper_weight_index;
    const std::uint64_t seed = Rng::derive_seed(options.seed, std::uint64_t(int(j.family) + 3 * j.replicate));
    LatentMetrics& m = study.results[std::size_t(i)];
    switch (j.family) {
      case LatentFamily::screw_2d:
        m = detail::study_model<design::screw_features, 2>(screw, j.iso_weight(), seed, options.epochs, options.grid_2d,
                                                           !r0 ? nullptr : paper_w ? &paper.screw_isoae : j.weight == 0 ? &paper.screw_ae : nullptr);
        break;
      case LatentFamily::screw_3d:
        m = detail::study_model<design::screw_features, 3>(screw, j.iso_weight(), seed, options.epochs, options.grid_3d,
                                                           r0 && paper_w ? &paper.screw_isoae_3d : nullptr);
        break;
      case LatentFamily::dh_2d:
        m = detail::study_model<design::dh_features, 2>(dh, j.iso_weight(), seed, options.epochs, options.grid_2d,
                                                        r0 && paper_w ? &paper.dh_isoae : nullptr);
        break;
    }
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      char line[200];
      std::snprintf(line, sizeof line, "%d/%zu %s, seed %d: MSE %.3g, cond mean %.3g", ++done, study.jobs.size(),
                    model_label(j).c_str(), j.replicate, m.mse, m.cond_mean);
      options.progress(double(done) / double(study.jobs.size()), line);
    }
  });
  return study;
}

}  // namespace lego::pipeline
