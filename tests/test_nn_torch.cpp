#define BOOST_TEST_MODULE nn_torch
#include <boost/test/unit_test.hpp>

// lego's autoencoder losses, gradients and Adam steps against PyTorch (tests/torch_reference.py,
// float64, torch.autograd with the exact decoder Jacobian). Skipped, with a message, when no python3
// with torch is found.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "lego/core/number.hpp"
#include "lego/nn/adam.hpp"
#include "lego/nn/autoencoder.hpp"

using namespace lego;
using namespace lego::nn;

#ifndef LEGO_TORCH_PYTHON
#define LEGO_TORCH_PYTHON ""  // CMake passes the python3 that imports torch, or ""
#endif

namespace {

// The python3 that imports torch, found when configuring (lego_find_python), or "".
std::string torch_python() { return LEGO_TORCH_PYTHON; }

void put(std::ostream& out, const std::string& key, const double* v, Eigen::Index n) {
  out << key;
  for (Eigen::Index i = 0; i < n; ++i) {
    out << ' ';
    lego::write_number(out, v[i]);
  }
  out << '\n';
}

std::map<std::string, Eigen::VectorXd> read_results(const std::string& path) {
  std::ifstream in(path);
  BOOST_REQUIRE_MESSAGE(in, "no torch output " << path);
  std::map<std::string, Eigen::VectorXd> out;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::size_t pos = 0;
    const std::string key(lego::next_token(line, pos));
    if (key.empty()) continue;
    std::vector<double> values;
    const lego::TextLocation where{&path, line_no, 0};
    for (std::string_view tok = lego::next_token(line, pos); !tok.empty(); tok = lego::next_token(line, pos))
      values.push_back(lego::to_finite_double(tok, where, key));
    out[key] = Eigen::Map<Eigen::VectorXd>(values.data(), Eigen::Index(values.size()));
  }
  return out;
}

// max |a − b| / max(1, max |b|).
double rel_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

template <int In, int H1, int H2, int Latent>
void compare_with_torch(const std::string& python, std::uint64_t seed, Eigen::Index n, double iso_weight) {
  using AE = AutoencoderTpl<double, In, H1, H2, Latent>;
  auto ae = std::make_unique<AE>();
  Rng rng(seed);
  ae->init_torch_default(rng);
  Eigen::Matrix<double, In, Eigen::Dynamic> X(In, n);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = rng.uniform(-1, 1);
  constexpr int kAdamSteps = 3;
  std::vector<LatentAugmentationTpl<double>> augs(kAdamSteps + 1, LatentAugmentationTpl<double>(n));
  for (auto& a : augs) a.draw(rng, n);

  const std::string stem = std::string(LEGO_BINARY_DIR) + "/test_nn_torch_" + std::to_string(In) + "_" +
                           std::to_string(Latent) + "_" + std::to_string(seed);
  {
    std::ofstream f(stem + ".in");
    f << "sizes " << In << ' ' << H1 << ' ' << H2 << ' ' << Latent << '\n';
    const Eigen::MatrixXd rows = X.transpose();  // one sample per row, as torch sees it
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = rows;
    put(f, "x", rm.data(), rm.size());
    const double w[1] = {iso_weight};
    put(f, "iso_weight", w, 1);
    put(f, "enc", ae->encoder.params().data(), ae->encoder.params().size());
    put(f, "dec", ae->decoder.params().data(), ae->decoder.params().size());
    for (const auto& a : augs) {
      f << "perm";
      for (Eigen::Index p : a.partner) f << ' ' << p;
      f << '\n';
      put(f, "alpha", a.alpha.data(), Eigen::Index(a.alpha.size()));
    }
  }
  const std::string cmd = "'" + python + "' '" + LEGO_SOURCE_DIR + "/tests/torch_reference.py' check '" + stem +
                          ".in' '" + stem + ".out'";
  BOOST_REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, "torch_reference.py failed: " << cmd);
  auto torch = read_results(stem + ".out");

  using WS = AutoencoderWorkspaceTpl<double, In, H1, H2, Latent>;
  auto ws = std::make_unique<WS>(n);
  ws->aug = augs[0];
  const double tol = 1e-10;
  auto check = [&](const char* name, double loss, const Eigen::VectorXd& ge, const Eigen::VectorXd& gd) {
    const double dl = std::abs(loss - torch[std::string("loss_") + name][0]) / std::max(1.0, std::abs(loss));
    const double de = rel_diff(ge, torch[std::string("grad_") + name + "_enc"]);
    const double dd = rel_diff(gd, torch[std::string("grad_") + name + "_dec"]);
    BOOST_TEST_MESSAGE(In << "-" << H1 << "-" << H2 << "-" << Latent << " " << name << ": loss " << dl
                          << ", encoder grad " << de << ", decoder grad " << dd);
    BOOST_TEST(dl < tol);
    BOOST_TEST(de < tol);
    BOOST_TEST(dd < tol);
  };

  // Reconstruction term alone.
  const LossTerms rec = loss_and_gradient(*ae, *ws, X, 0.0);
  check("recon", rec.reconstruction, ws->grad_enc, ws->grad_dec);

  // Isometric term alone, assembled from the building blocks: encoder → augmentation → L_iso →
  // scatter the latent gradient → encoder backward.
  {
    MlpDataTpl<double, In, H1, H2, Latent> enc(n);
    IsometricDataTpl<double, Latent, H2, H1, In> iso(n);
    forward(ae->encoder, enc, X);
    Eigen::Matrix<double, Latent, Eigen::Dynamic> z_aug(Latent, n), dz = Eigen::MatrixXd::Zero(Latent, n);
    augs[0].apply(enc.output(), z_aug);
    Eigen::VectorXd gd = Eigen::VectorXd::Zero(AE::Decoder::kNumParams), ge = Eigen::VectorXd::Zero(AE::Encoder::kNumParams);
    const double l = isometric_loss_and_gradient(ae->decoder, iso, z_aug, 1.0, gd);
    augs[0].scatter_gradient(iso.dz.leftCols(n), dz);
    backward(ae->encoder, enc, dz, ge);
    check("iso", l, ge, gd);
  }

  // The training loss MSE + w·L_iso.
  const LossTerms tot = loss_and_gradient(*ae, *ws, X, iso_weight);
  check("total", tot.total, ws->grad_enc, ws->grad_dec);

  // A few Adam steps on the whole batch, each with its own augmentation.
  AdamTpl<double> adam_enc(AE::Encoder::kNumParams), adam_dec(AE::Decoder::kNumParams);
  for (int k = 1; k <= kAdamSteps; ++k) {
    ws->aug = augs[std::size_t(k)];
    const LossTerms t = loss_and_gradient(*ae, *ws, X, iso_weight);
    BOOST_TEST(std::abs(t.total - torch["adam_loss"][k - 1]) < tol * std::max(1.0, t.total));
    adam_enc.step(ae->encoder.params(), ws->grad_enc);
    adam_dec.step(ae->decoder.params(), ws->grad_dec);
  }
  const double pe = rel_diff(ae->encoder.params(), torch["adam_enc"]);
  const double pd = rel_diff(ae->decoder.params(), torch["adam_dec"]);
  BOOST_TEST_MESSAGE(In << "-" << H1 << "-" << H2 << "-" << Latent << " after " << kAdamSteps
                        << " Adam steps: encoder params " << pe << ", decoder params " << pd);
  BOOST_TEST(pe < tol);
  BOOST_TEST(pd < tol);
}

}  // namespace

BOOST_AUTO_TEST_CASE(losses_gradients_and_adam_match_pytorch) {
  const std::string py = torch_python();
  if (py.empty()) {
    BOOST_TEST_MESSAGE("SKIPPED: configuring found no python3 that imports torch (python3-torch)");
    std::printf("test_nn_torch: skipped, no python3 with torch\n");
    return;
  }
  // A fixed small network (both latent sizes), then the paper's sizes with a few samples.
  compare_with_torch<9, 7, 5, 2>(py, 1, 6, 0.3);
  compare_with_torch<9, 7, 5, 3>(py, 2, 5, 0.3);
  compare_with_torch<120, 64, 32, 2>(py, 3, 10, 1e-2);
  compare_with_torch<105, 64, 32, 3>(py, 4, 7, 1e-2);
}
