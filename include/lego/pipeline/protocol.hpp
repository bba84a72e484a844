#pragma once
// The LEGO paper's constants in one place (§V, App. D, App. E): the network shape, the optimiser's
// settings, the seeds, the searched box, the motions and the numbers the paper reports. The generic
// floor (nn/, opt/) takes all of these as options; the pipeline asks for the paper's values here.
#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "lego/core/error.hpp"
#include "lego/io/csv.hpp"
#include "lego/nn/autoencoder.hpp"
#include "lego/opt/voo.hpp"

namespace lego::pipeline {

// App. D: encoder In → 64 → 32 → z, decoder z → 32 → 64 → In; In = 120 (screw) or 105 (DH), z = 2 or 3.
inline constexpr int paper_hidden_1 = 64, paper_hidden_2 = 32;
template <class Scalar, int In, int Latent>
using PaperAutoencoderTpl = nn::AutoencoderTpl<Scalar, In, paper_hidden_1, paper_hidden_2, Latent>;
template <int In, int Latent> using PaperAutoencoder = PaperAutoencoderTpl<double, In, Latent>;

}  // namespace lego::pipeline

// Compiled instances. The templates costliest to compile, or compiled by most programs, are declared
// in double as LEGO_<NAME>_INSTANCES(prefix) at the end of their headers (here the training of the
// paper's three shapes, 120 → 2, 120 → 3, 105 → 2, whatever expression is trained on; elsewhere
// models, fk, the readers, decoding, curation, retargeting, the objective, experiments, design
// studies, CMA-ES and the report writers): `extern` in a program built with LEGO_COMPILED_INSTANCES,
// which takes them from the lego_instances library of this project's build instead (cmake/instances/);
// nothing otherwise, so the library stays header-only.
#define LEGO_TRAINING_INSTANCE(prefix, In, Latent)                                                                     \
  prefix template nn::TrainHistoryTpl<double> nn::detail::train_columns(pipeline::PaperAutoencoderTpl<double, In, Latent>&, \
                                                                        const Eigen::Matrix<double, In, Eigen::Dynamic>&,   \
                                                                        const nn::TrainOptionsTpl<double>&);
#define LEGO_TRAINING_INSTANCES(prefix) \
  LEGO_TRAINING_INSTANCE(prefix, 120, 2) LEGO_TRAINING_INSTANCE(prefix, 120, 3) LEGO_TRAINING_INSTANCE(prefix, 105, 2)
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_TRAINING_INSTANCES(extern)
}  // namespace lego
#endif

namespace lego::pipeline {

// App. E: 10 runs per model from the master seed 123456789 over the box [−15, 15]^d.
inline constexpr std::uint64_t paper_master_seed = 123456789;
inline constexpr int paper_runs = 10;
inline constexpr double paper_box_half_width = 15;

// App. E, Table "VOO hyperparameters": 16 uniform initial samples, 30 iterations (46 evaluations),
// p_global 0.55, σ_c 0.6, n_switch 20, at most 500 inner tries, and the acceptance rule as the paper
// writes it (a distance compared with a squared distance; docs/reproduction.md).
inline opt::VooOptions paper_voo_options() {
  opt::VooOptions o;
  o.n_init = 16;
  o.iterations = 30;
  o.p_global = 0.55;
  o.sigma_c = 0.6;
  o.n_switch = 20;
  o.max_inner_tries = 500;
  o.acceptance = opt::VooAcceptance::paper_radius;
  o.batch_size = 1;
  return o;
}

// The paper's three CMU trials (§V-A), in Table I order.
struct PaperMotion {
  const char* name;   // the table id: wave, dance, swim
  const char* id;     // the CMU subject_trial
  const char* label;  // the paper's column title
};
inline constexpr std::array<PaperMotion, 3> paper_motions = {{
    {"wave", "141_16", "Wave (141_16)"}, {"dance", "18_15", "Dance (18_15)"}, {"swim", "79_02", "Swimming (79_02)"}}};

// One cell of the paper's Table I: mean ± std over its 10 seeds.
struct ReportedCell {
  double mean = 0, std = 0;
};

// The paper's Table I (data/paper_table1.csv: per method id, `<set>_mean,<set>_std` for wave, dance,
// swim and set), by method id and then motion-set name. Throws ParseError for a malformed file.
inline std::map<std::string, std::map<std::string, ReportedCell>> load_paper_table1(const std::string& path) {
  const io::CsvTable t = io::load_csv_table(path);
  if (t.header.size() % 2 != 1) throw ParseError(path, 0, 0, "expected an id column and pairs of mean and std columns");
  std::map<std::string, std::map<std::string, ReportedCell>> out;
  for (std::size_t c = 1; c + 1 < t.header.size(); c += 2) {
    const std::string& h = t.header[c];
    const std::size_t cut = h.rfind("_mean");
    if (cut == std::string::npos || cut + 5 != h.size() || t.header[c + 1] != h.substr(0, cut) + "_std")
      throw ParseError(path, 0, 0, "expected column pairs '<set>_mean,<set>_std', got '" + h + "'");
    for (std::size_t r = 0; r < t.ids.size(); ++r)
      out[t.ids[r]][h.substr(0, cut)] = {t.values(Eigen::Index(r), Eigen::Index(c - 1)), t.values(Eigen::Index(r), Eigen::Index(c))};
  }
  return out;
}

}  // namespace lego::pipeline
