// Latent models and searches: the paper's (isometric) autoencoders (lego.Autoencoder: train, encode,
// decode, save, load), the four latent models of the paper's experiments (lego.LatentModels), and a
// search run as ask/tell (lego.SearchRun: VOO or CMA-ES over a box, opt/search_run.hpp). Every
// training instantiation of the module is here, design_robot's included (latent_models_for).
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "common.hpp"
#include "lego/io/csv.hpp"
#include "lego/opt/search_run.hpp"
#include "lego/pipeline/design_robot.hpp"
#include "lego/pipeline/latent_models.hpp"
#include "lego/pipeline/protocol.hpp"

namespace lego_python {

using namespace pybind11::literals;
using lego::pipeline::LatentModels;
using lego::pipeline::Method;

namespace {

using Screw2 = lego::pipeline::PaperAutoencoder<120, 2>;
using Screw3 = lego::pipeline::PaperAutoencoder<120, 3>;
using Dh2 = lego::pipeline::PaperAutoencoder<105, 2>;

// One of the paper's autoencoder shapes (App. D: In -> 64 -> 32 -> z and back): the three the latent
// models use, 120 -> 2 and 120 -> 3 (screw) and 105 -> 2 (DH).
class Autoencoder {
 public:
  Autoencoder(int features, int latent) {
    if (features == 120 && latent == 2) ae_ = Screw2{};
    else if (features == 120 && latent == 3) ae_ = Screw3{};
    else if (features == 105 && latent == 2) ae_ = Dh2{};
    else
      throw lego::InvalidArgument("Autoencoder: the shapes are (features, latent) = (120, 2), (120, 3) or (105, 2); got (" +
                                  std::to_string(features) + ", " + std::to_string(latent) + ")");
  }
  template <class AE>
  explicit Autoencoder(const AE& ae) : ae_(ae) {}

  int features() const { return std::visit([](const auto& a) { return int(std::decay_t<decltype(a)>::kIn); }, ae_); }
  int latent() const { return std::visit([](const auto& a) { return int(std::decay_t<decltype(a)>::kLatent); }, ae_); }

  // X: samples x features (a sample per row), trained on as columns.
  py::dict train(const CArray& X, int epochs, int batch_size, double iso_weight, double lr, double eta, std::uint64_t seed) {
    const Eigen::MatrixXd data = samples(X, features(), "Autoencoder.train: X");
    lego::nn::TrainOptions o;
    o.epochs = epochs;
    o.batch_size = batch_size;
    o.iso_weight = iso_weight;
    o.adam.lr = lr;
    o.eta = eta;
    o.seed = seed;
    lego::nn::TrainHistory h;
    {
      py::gil_scoped_release release;
      h = std::visit([&](auto& a) { return lego::nn::train(a, data.transpose(), o); }, ae_);
    }
    py::dict d;
    d["total"] = h.total;
    d["reconstruction"] = h.reconstruction;
    d["isometric"] = h.isometric;
    return d;
  }
  RowMatrix encode(const CArray& X) const {
    const Eigen::MatrixXd data = samples(X, features(), "Autoencoder.encode: X");
    return std::visit([&](const auto& a) { return RowMatrix(a.encode_columns(data.transpose()).transpose()); }, ae_);
  }
  RowMatrix decode(const CArray& Z) const {
    const Eigen::MatrixXd codes = samples(Z, latent(), "Autoencoder.decode: Z");
    return std::visit([&](const auto& a) {
      using AE = std::decay_t<decltype(a)>;
      RowMatrix out(codes.rows(), AE::kIn);
      for (Eigen::Index i = 0; i < codes.rows(); ++i) out.row(i) = a.decode(typename AE::Latents(codes.row(i).transpose())).transpose();
      return out;
    }, ae_);
  }
  void save(const std::string& path) const {
    std::visit([&](const auto& a) { a.save_file(path); }, ae_);
  }
  void load(const std::string& path) {
    std::visit([&](auto& a) { a.load_file(path); }, ae_);
  }

  // samples x width as a MatrixXd (rows = samples); a 1-D array is one sample.
  static Eigen::MatrixXd samples(const CArray& X, int width, const char* what) {
    if (X.ndim() == 1 && X.shape(0) == width) return Eigen::Map<const RowMatrix>(X.data(), 1, width);
    if (X.ndim() != 2 || X.shape(1) != width)
      throw lego::InvalidArgument(std::string(what) + ": expected samples x " + std::to_string(width) + " (or one sample of " +
                                  std::to_string(width) + ")");
    return Eigen::Map<const RowMatrix>(X.data(), X.shape(0), width);
  }

 private:
  std::variant<Screw2, Screw3, Dh2> ae_;
};

Method method_of(const std::string& name) {
  for (Method m : lego::pipeline::all_methods)
    if (name == lego::pipeline::method_name(m)) return m;
  throw lego::InvalidArgument("unknown method '" + name + "' (expected baseline, dh_isoae, screw_isoae, screw_ae, screw_isoae_3d or lego_plus)");
}

lego::opt::SearchAlgorithm algorithm_of(const std::string& name) {
  if (name == "voo") return lego::opt::SearchAlgorithm::voo;
  if (name == "cmaes") return lego::opt::SearchAlgorithm::cmaes;
  throw lego::InvalidArgument("SearchRun: algorithm is 'voo' or 'cmaes', got '" + name + "'");
}

}  // namespace

LatentModels latent_models_for(const lego::pipeline::DesignRobotOptions& options) { return lego::pipeline::design_latent_models(options); }

void register_latent(py::module_& m) {
  py::class_<Autoencoder>(m, "Autoencoder",
                          "The paper's (isometric) autoencoder (App. D): features -> 64 -> 32 -> latent and back, tanh hidden "
                          "layers. Shapes: (120, 2), (120, 3) (screw features), (105, 2) (DH features).")
      .def(py::init<int, int>(), "features"_a = 120, "latent"_a = 2)
      .def_property_readonly("features", &Autoencoder::features)
      .def_property_readonly("latent", &Autoencoder::latent)
      .def("train", &Autoencoder::train, "X"_a, "epochs"_a = 1000, "batch_size"_a = 10, "iso_weight"_a = 1e-7, "lr"_a = 1e-3,
           "eta"_a = 0.2, "seed"_a = 0,
           "Trains on the rows of X (samples x features) with Adam: MSE + iso_weight x L_iso (0: a plain autoencoder). The "
           "same seed gives the same weights. Runs without the GIL. Returns the per-epoch losses (total, reconstruction, "
           "isometric).")
      .def("encode", &Autoencoder::encode, "X"_a, "The codes of the rows of X: samples x latent.")
      .def("decode", &Autoencoder::decode, "Z"_a, "The design vectors of the rows of Z: samples x features.")
      .def("save", &Autoencoder::save, "path"_a, "Writes the weights as text ('lego-autoencoder 1'; an exact round trip).")
      .def_static("load", [](const std::string& path, int features, int latent) {
        Autoencoder a(features, latent);
        a.load(path);
        return a;
      }, "path"_a, "features"_a = 120, "latent"_a = 2, "Reads what save() (or train_latent) wrote; lego.ParseError names the file.");

  py::class_<LatentModels>(m, "LatentModels",
                           "The latent design spaces of the paper's experiments, trained once with a fixed seed on the embedded "
                           "dataset: screw_isoae (2-D, the paper's), screw_ae, screw_isoae_3d, dh_isoae.")
      .def_property_readonly("screw_isoae", [](const LatentModels& l) { return Autoencoder(l.screw_isoae); })
      .def_property_readonly("screw_ae", [](const LatentModels& l) { return Autoencoder(l.screw_ae); })
      .def_property_readonly("screw_isoae_3d", [](const LatentModels& l) { return Autoencoder(l.screw_isoae_3d); })
      .def_property_readonly("dh_isoae", [](const LatentModels& l) { return Autoencoder(l.dh_isoae); })
      .def("codes", [](const LatentModels& l, const std::string& method) {
        return RowMatrix(lego::pipeline::method_codes(l, method_of(method)).transpose());
      }, "method"_a, "Where the training robots lie in the method's search space: robots x d.")
      .def("vector", [](const LatentModels& l, const std::string& method, const Eigen::VectorXd& z) {
        return lego::pipeline::method_vector(l, method_of(method), z);
      }, "method"_a, "z"_a, "The design vector (120-D screw, or 105-D DH for dh_isoae) at point z of the method's box.");
  m.def("train_latent_models", [](py::object methods, int epochs, double iso_weight, std::uint64_t seed, int threads, py::object data_dir) {
    lego::pipeline::LatentTrainOptions o;
    o.epochs = epochs;
    o.iso_weight = iso_weight;
    o.seed = seed;
    o.threads = threads;
    if (!methods.is_none())
      for (const auto& name : methods.cast<std::vector<std::string>>()) o.only.push_back(method_of(name));
    const std::string dir = data_dir_or_default(data_dir);
    const Eigen::MatrixXd screw = lego::io::load_csv_table(dir + "/robots_screw.csv").values.transpose();  // a robot per column
    const Eigen::MatrixXd dh = lego::io::load_csv_table(dir + "/robots_dh.csv").values.transpose();
    py::gil_scoped_release release;
    return lego::pipeline::train_latent_models(screw, dh, o);
  }, "methods"_a = py::none(), "epochs"_a = 1000, "iso_weight"_a = 1e-7, "seed"_a = 20260101, "threads"_a = 2, "data_dir"_a = py::none(),
        "Trains the paper's latent models on the embedded dataset (data/robots_screw.csv, robots_dh.csv); methods: only "
        "those the named methods search (default: all four). The weights do not depend on threads. Runs without the GIL.");

  py::class_<lego::Rng>(m, "Rng", "The seeded random generator every lego draw comes from (xoshiro256**).")
      .def(py::init<std::uint64_t>(), "seed"_a = 0)
      .def_static("derive_seed", &lego::Rng::derive_seed, "master"_a, "index"_a,
                  "The seed of stream `index` of a master seed (run k of an experiment: derive_seed(master, k)).")
      .def("uniform", py::overload_cast<>(&lego::Rng::uniform), "A double in [0, 1).");
  py::enum_<lego::opt::VooAcceptance>(m, "VooAcceptance")
      .value("exact_voronoi", lego::opt::VooAcceptance::exact_voronoi)
      .value("paper_radius", lego::opt::VooAcceptance::paper_radius);
  py::class_<lego::opt::VooOptions>(m, "VooOptions", "Voronoi Optimistic Optimization settings (opt/voo.hpp).")
      .def(py::init<>())
      .def_readwrite("n_init", &lego::opt::VooOptions::n_init)
      .def_readwrite("iterations", &lego::opt::VooOptions::iterations)
      .def_readwrite("p_global", &lego::opt::VooOptions::p_global)
      .def_readwrite("sigma_c", &lego::opt::VooOptions::sigma_c)
      .def_readwrite("n_switch", &lego::opt::VooOptions::n_switch)
      .def_readwrite("max_inner_tries", &lego::opt::VooOptions::max_inner_tries)
      .def_readwrite("acceptance", &lego::opt::VooOptions::acceptance)
      .def_readwrite("batch_size", &lego::opt::VooOptions::batch_size);
  m.def("paper_voo_options", &lego::pipeline::paper_voo_options, "The paper's VOO settings (App. E): 16 + 30 evaluations, ...");
  py::class_<lego::opt::CmaEsOptions>(m, "CmaEsOptions", "CMA-ES settings (opt/cmaes.hpp).")
      .def(py::init<>())
      .def_readwrite("population", &lego::opt::CmaEsOptions::population)
      .def_readwrite("sigma0", &lego::opt::CmaEsOptions::sigma0)
      .def_readwrite("max_redraws", &lego::opt::CmaEsOptions::max_redraws);
  using lego::opt::SearchResult;
  py::class_<SearchResult>(m, "SearchResult", "Everything a search evaluated, in evaluation order.")
      .def_property_readonly("points", [](const SearchResult& r) { return RowMatrix(r.points.transpose()); }, "evaluations x d")
      .def_readonly("values", &SearchResult::values, "+inf where an evaluation failed")
      .def_readonly("best_so_far", &SearchResult::best_so_far)
      .def_readonly("best_index", &SearchResult::best_index, "the earliest minimiser, -1 when nothing succeeded")
      .def_readonly("best_value", &SearchResult::best_value)
      .def_readonly("best_point", &SearchResult::best_point)
      .def_readonly("failures", &SearchResult::failures)
      .def_readonly("first_failure", &SearchResult::first_failure);
  using lego::opt::SearchRun;
  py::class_<SearchRun>(m, "SearchRun",
                        "One search of a fixed budget as ask/tell: VOO or CMA-ES over the box [lower, upper]. The batches are "
                        "those the C++ searches evaluate, drawn from the Rng given to ask(), so a run is a function of its seed.")
      .def(py::init([](const std::string& algorithm, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, long budget,
                       py::object voo, py::object cmaes) {
             const lego::opt::VooOptions v = voo.is_none() ? lego::pipeline::paper_voo_options() : voo.cast<lego::opt::VooOptions>();
             const lego::opt::CmaEsOptions c = cmaes.is_none() ? lego::opt::CmaEsOptions{} : cmaes.cast<lego::opt::CmaEsOptions>();
             return SearchRun(algorithm_of(algorithm), lego::opt::Box(lower, upper), v, c, budget);
           }),
           "algorithm"_a, "lower"_a, "upper"_a, "budget"_a, "voo"_a = py::none(), "cmaes"_a = py::none(),
           "algorithm 'voo' (default options: the paper's) or 'cmaes'; budget: evaluations (VOO: >= n_init).")
      .def_property_readonly("budget", &SearchRun::budget)
      .def_property_readonly("num_evaluated", &SearchRun::num_evaluated)
      .def_property_readonly("done", &SearchRun::done)
      .def("ask", [](SearchRun& r, lego::Rng& rng) { return RowMatrix(r.ask(rng).transpose()); }, "rng"_a,
           "The next batch: candidates x d (a copy). Evaluate every row, then tell() the values in row order.")
      .def("tell", [](SearchRun& r, const Eigen::VectorXd& values, const std::string& first_failure) { r.tell(values, first_failure); },
           "values"_a, "first_failure"_a = "", "The values of the last batch, in its row order (non-finite: a failure).")
      .def("result", &SearchRun::result, "Everything evaluated so far.");
}

}  // namespace lego_python
