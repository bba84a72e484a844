#define BOOST_TEST_MODULE nn
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <tuple>

#include <boost/mpl/list.hpp>

#include "lego/nn/adam.hpp"
#include "lego/nn/autoencoder.hpp"
#include "lego/nn/isometric.hpp"
#include "lego/nn/mlp.hpp"

using namespace lego;
using namespace lego::nn;

// Every class template once with float and once with double, so every member compiles.
template class lego::nn::MlpTpl<float, 120, 64, 32, 2>;
template class lego::nn::MlpTpl<double, 3, 32, 64, 105>;
template class lego::nn::AutoencoderTpl<float, 120, 64, 32, 3>;
template class lego::nn::AutoencoderTpl<double, 105, 64, 32, 2>;
template class lego::nn::AdamTpl<float>;
template struct lego::nn::LatentAugmentationTpl<float>;

namespace {

// The sizes the pipeline trains (the LEGO paper's, App. D; hidden 64 and 32): the screw IsoAE in 2-D
// and 3-D (120 inputs) and the DH IsoAE in 2-D (105 inputs).
template <int In, int Latent> using PaperAutoencoder = AutoencoderTpl<double, In, 64, 32, Latent>;
template <class Scalar, int Latent, int In = 120> using EncoderTpl = MlpTpl<Scalar, In, 64, 32, Latent>;
template <class Scalar, int Latent, int Out = 120> using DecoderTpl = MlpTpl<Scalar, Latent, 32, 64, Out>;
using PaperSizes = boost::mpl::list<PaperAutoencoder<120, 2>, PaperAutoencoder<120, 3>, PaperAutoencoder<105, 2>>;

// Fourth-order central difference of f along coordinate i of p (p is restored): error O(h⁴) + O(ε/h).
template <class F>
double central_difference(F&& f, Eigen::Ref<Eigen::VectorXd> p, Eigen::Index i, double h = 1e-4) {
  const double p0 = p[i];
  auto at = [&](double t) {
    p[i] = p0 + t;
    const double v = f();
    p[i] = p0;
    return v;
  };
  return (8.0 * (at(h) - at(-h)) - (at(2 * h) - at(-2 * h))) / (12.0 * h);
}

// Worst relative error of the analytic gradient `g` against central differences of f over the
// parameters of p, blockwise: for each [begin, end) block (a layer's W or b), `samples` random entries
// are checked and the error is max |fd − g| / max |g over the whole block| (absolute if g = 0 there).
template <class F>
double gradient_error(F&& f, Eigen::Ref<Eigen::VectorXd> p, const Eigen::VectorXd& g,
                      const std::vector<std::pair<Eigen::Index, Eigen::Index>>& blocks, int samples, Rng& rng) {
  double worst = 0;
  for (const auto& [begin, end] : blocks) {
    // A block the loss does not depend on (the decoder's output bias for L_iso) is checked absolutely.
    double scale = g.segment(begin, end - begin).cwiseAbs().maxCoeff();
    if (scale == 0) scale = 1;
    double err = 0;
    const Eigen::Index count = end - begin;
    for (int s = 0; s < std::min<Eigen::Index>(samples, count); ++s) {
      const Eigen::Index i = count <= samples ? begin + s : begin + Eigen::Index(rng.below(std::uint64_t(count)));
      err = std::max(err, std::abs(central_difference(f, p, i) - g[i]));
    }
    worst = std::max(worst, err / scale);
  }
  return worst;
}

// The [begin, end) of every W_l and b_l of an MLP type.
template <class Net, int L = 0>
void layer_blocks(std::vector<std::pair<Eigen::Index, Eigen::Index>>& out) {
  if constexpr (L < Net::kLayers) {
    out.emplace_back(Net::weight_offset(L), Net::bias_offset(L));
    out.emplace_back(Net::bias_offset(L), Net::weight_offset(L + 1));
    layer_blocks<Net, L + 1>(out);
  }
}
template <class Net>
std::vector<std::pair<Eigen::Index, Eigen::Index>> layer_blocks() {
  std::vector<std::pair<Eigen::Index, Eigen::Index>> out;
  layer_blocks<Net>(out);
  return out;
}

template <int Rows>
Eigen::Matrix<double, Rows, Eigen::Dynamic> uniform_matrix(Rng& rng, Eigen::Index cols, double lo = -1, double hi = 1) {
  Eigen::Matrix<double, Rows, Eigen::Dynamic> m(Rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = rng.uniform(lo, hi);
  return m;
}

// N samples of width `In` on a smooth 2-D manifold: x_k(u, v) = sin(a_k u + b_k v + c_k), (u, v) ∈ [−1, 1]².
template <int In>
Eigen::Matrix<double, In, Eigen::Dynamic> manifold_data(Rng& rng, Eigen::Index N) {
  Eigen::Matrix<double, In, 3> abc;
  for (Eigen::Index i = 0; i < abc.size(); ++i) abc.data()[i] = rng.uniform(-1.5, 1.5);
  Eigen::Matrix<double, In, Eigen::Dynamic> X(In, N);
  for (Eigen::Index j = 0; j < N; ++j) {
    const double u = rng.uniform(-1, 1), v = rng.uniform(-1, 1);
    X.col(j) = (abc.col(0) * u + abc.col(1) * v + abc.col(2)).array().sin().matrix();
  }
  return X;
}

}  // namespace

BOOST_AUTO_TEST_CASE_TEMPLATE(input_jacobian_matches_finite_differences, AE, PaperSizes) {
  auto ae = std::make_unique<AE>();
  Rng rng(11 + AE::kIn + AE::kLatent);
  ae->init_torch_default(rng);
  ae->decoder.init_xavier(rng);  // both initialisations exercised
  double worst = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = uniform_matrix<AE::kIn>(rng, 1).col(0);
    const Eigen::VectorXd z = uniform_matrix<AE::kLatent>(rng, 1, -2, 2).col(0);
    const auto je = ae->encoder.input_jacobian(x);  // kLatent × kIn (reverse accumulation)
    const auto jd = ae->decoder.input_jacobian(z);  // kIn × kLatent (forward accumulation)
    Eigen::MatrixXd fe(je.rows(), je.cols()), fd(jd.rows(), jd.cols());
    Eigen::VectorXd xp = x, zp = z;
    for (Eigen::Index k = 0; k < x.size(); ++k)
      for (Eigen::Index r = 0; r < je.rows(); ++r)
        fe(r, k) = central_difference([&] { return ae->encoder.forward(xp)[r]; }, xp, k);
    for (Eigen::Index k = 0; k < z.size(); ++k)
      for (Eigen::Index r = 0; r < jd.rows(); ++r)
        fd(r, k) = central_difference([&] { return ae->decoder.forward(zp)[r]; }, zp, k);
    worst = std::max(worst, (fe - je).cwiseAbs().maxCoeff() / je.cwiseAbs().maxCoeff());
    worst = std::max(worst, (fd - jd).cwiseAbs().maxCoeff() / jd.cwiseAbs().maxCoeff());
  }
  BOOST_TEST_MESSAGE("input Jacobian " << AE::kIn << "/" << AE::kLatent << ": max rel. error " << worst);
  BOOST_TEST(worst < 1e-6);
}

BOOST_AUTO_TEST_CASE(batched_forward_equals_single_sample_forward) {
  auto net = std::make_unique<EncoderTpl<double, 2>>();
  Rng rng(3);
  net->init_torch_default(rng);
  MlpDataTpl<double, 120, 64, 32, 2> data(10);
  const Eigen::Matrix<double, 120, Eigen::Dynamic> X = uniform_matrix<120>(rng, 7);
  forward(*net, data, X);
  BOOST_REQUIRE_EQUAL(data.output().cols(), 7);
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    BOOST_TEST((data.output().col(j) - net->forward(X.col(j))).cwiseAbs().maxCoeff() < 1e-14);
  BOOST_CHECK_THROW(forward(*net, data, uniform_matrix<120>(rng, 11)), InvalidArgument);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(reconstruction_gradient_matches_finite_differences, AE, PaperSizes) {
  auto ae = std::make_unique<AE>();
  Rng rng(21 + AE::kIn + AE::kLatent);
  ae->init_torch_default(rng);
  using WS = AutoencoderWorkspaceTpl<double, AE::kIn, 64, 32, AE::kLatent>;
  auto ws = std::make_unique<WS>(10);
  const Eigen::Matrix<double, AE::kIn, Eigen::Dynamic> X = uniform_matrix<AE::kIn>(rng, 10);
  loss_and_gradient(*ae, *ws, X, 0.0);
  const Eigen::VectorXd ge = ws->grad_enc, gd = ws->grad_dec;
  auto loss = [&] { return loss_and_gradient(*ae, *ws, X, 0.0).total; };
  const double err_enc = gradient_error(loss, ae->encoder.params(), ge, layer_blocks<typename AE::Encoder>(), 12, rng);
  const double err_dec = gradient_error(loss, ae->decoder.params(), gd, layer_blocks<typename AE::Decoder>(), 12, rng);
  BOOST_TEST_MESSAGE("reconstruction gradient " << AE::kIn << "/" << AE::kLatent << ": encoder " << err_enc
                                                << ", decoder " << err_dec);
  BOOST_TEST(err_enc < 1e-6);
  BOOST_TEST(err_dec < 1e-6);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(isometric_gradient_matches_finite_differences, AE, PaperSizes) {
  auto ae = std::make_unique<AE>();
  Rng rng(31 + AE::kIn + AE::kLatent);
  ae->init_torch_default(rng);
  using Dec = typename AE::Decoder;
  auto iso = std::make_unique<IsometricDataTpl<double, AE::kLatent, 32, 64, AE::kIn>>(10);
  Eigen::Matrix<double, AE::kLatent, Eigen::Dynamic> Z = uniform_matrix<AE::kLatent>(rng, 10, -1.5, 1.5);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(Dec::kNumParams);
  const double w = 0.7;  // the weight scales the gradient, not the value
  const double l0 = isometric_loss_and_gradient(ae->decoder, *iso, Z, w, g);
  const Eigen::MatrixXd dz = iso->dz.leftCols(10);
  BOOST_TEST(l0 == isometric_loss(ae->decoder, *iso, Z));
  BOOST_TEST(l0 >= 1.0 / AE::kLatent - 1e-12);  // E[Tr G²]/E[Tr G]² ≥ 1/m (Cauchy–Schwarz)
  auto loss = [&] { return w * isometric_loss(ae->decoder, *iso, Z); };
  const double err_p = gradient_error(loss, ae->decoder.params(), g, layer_blocks<Dec>(), 12, rng);
  double err_z = 0;
  Eigen::Map<Eigen::VectorXd> zflat(Z.data(), Z.size());
  const Eigen::Map<const Eigen::VectorXd> dzflat(dz.data(), dz.size());
  for (Eigen::Index i = 0; i < Z.size(); ++i)
    err_z = std::max(err_z, std::abs(central_difference(loss, zflat, i) - dzflat[i]));
  err_z /= dzflat.cwiseAbs().maxCoeff();
  BOOST_TEST_MESSAGE("isometric gradient " << AE::kIn << "/" << AE::kLatent << ": decoder params " << err_p
                                           << ", latent points " << err_z);
  BOOST_TEST(err_p < 1e-6);
  BOOST_TEST(err_z < 1e-6);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(full_isoae_gradient_through_augmentation_matches_finite_differences, AE, PaperSizes) {
  auto ae = std::make_unique<AE>();
  Rng rng(41 + AE::kIn + AE::kLatent);
  ae->init_torch_default(rng);
  using WS = AutoencoderWorkspaceTpl<double, AE::kIn, 64, 32, AE::kLatent>;
  auto ws = std::make_unique<WS>(10);
  const Eigen::Matrix<double, AE::kIn, Eigen::Dynamic> X = uniform_matrix<AE::kIn>(rng, 9);
  ws->aug.draw(rng, 9);
  const double w = 0.05;  // large enough that both terms matter in every block
  const LossTerms t = loss_and_gradient(*ae, *ws, X, w);
  BOOST_TEST(t.total == t.reconstruction + w * t.isometric);
  const Eigen::VectorXd ge = ws->grad_enc, gd = ws->grad_dec;
  auto loss = [&] { return loss_and_gradient(*ae, *ws, X, w).total; };
  const double err_enc = gradient_error(loss, ae->encoder.params(), ge, layer_blocks<typename AE::Encoder>(), 12, rng);
  const double err_dec = gradient_error(loss, ae->decoder.params(), gd, layer_blocks<typename AE::Decoder>(), 12, rng);
  BOOST_TEST_MESSAGE("MSE + w·L_iso gradient " << AE::kIn << "/" << AE::kLatent << ": encoder " << err_enc
                                               << ", decoder " << err_dec);
  BOOST_TEST(err_enc < 1e-6);
  BOOST_TEST(err_dec < 1e-6);
}

BOOST_AUTO_TEST_CASE(isometric_loss_is_scale_invariant_and_minimal_for_an_isometry) {
  // An affine decoder with orthonormal columns is an isometry: G = I, L_iso = 1/m exactly.
  MlpTpl<double, 2, 5> lin;
  Eigen::Matrix<double, 5, 2> q = Eigen::Matrix<double, 5, 5>::Identity().leftCols(2);
  q.col(0) = Eigen::Matrix<double, 5, 1>(1, 2, 0, -1, 3).normalized();
  q.col(1) -= q.col(0).dot(q.col(1)) * q.col(0);
  q.col(1).normalize();
  lin.weight<0>() = 3.0 * q;  // scaled: still L_iso = 1/2
  IsometricDataTpl<double, 2, 5> d(4);
  const Eigen::Matrix<double, 2, 4> Z = Eigen::Matrix<double, 2, 4>::Random();
  BOOST_TEST(std::abs(isometric_loss(lin, d, Z) - 0.5) < 1e-14);
  // A gradient at the minimum vanishes.
  Eigen::VectorXd g = Eigen::VectorXd::Zero(lin.kNumParams);
  isometric_loss_and_gradient(lin, d, Z, 1.0, g);
  BOOST_TEST(g.cwiseAbs().maxCoeff() < 1e-14);

  // Scaling the decoder's output layer scales J, not L_iso.
  auto dec = std::make_unique<DecoderTpl<double, 2>>();
  Rng rng(5);
  dec->init_torch_default(rng);
  IsometricDataTpl<double, 2, 32, 64, 120> d2(10);
  const Eigen::Matrix<double, 2, Eigen::Dynamic> Z2 = uniform_matrix<2>(rng, 10);
  const double l1 = isometric_loss(*dec, d2, Z2);
  dec->weight<2>() *= 7.5;
  BOOST_TEST(std::abs(isometric_loss(*dec, d2, Z2) - l1) < 1e-13);
  // All-zero decoder: J = 0, L_iso undefined → an exception, not a NaN.
  dec->params().setZero();
  BOOST_CHECK_THROW(isometric_loss(*dec, d2, Z2), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(augmentation_draws_a_permutation_and_its_gradient_is_the_adjoint) {
  Rng rng(7);
  LatentAugmentationTpl<double> aug(10);
  aug.draw(rng, 10);
  std::vector<Eigen::Index> sorted = aug.partner;
  std::sort(sorted.begin(), sorted.end());
  for (Eigen::Index i = 0; i < 10; ++i) BOOST_TEST(sorted[std::size_t(i)] == i);
  for (double a : aug.alpha) BOOST_TEST((a >= -0.2 && a < 1.2));
  // ⟨apply(Z), W⟩ = ⟨Z, scatter(W)⟩.
  const Eigen::MatrixXd Z = uniform_matrix<3>(rng, 10), W = uniform_matrix<3>(rng, 10);
  Eigen::MatrixXd AZ(3, 10), SW = Eigen::MatrixXd::Zero(3, 10);
  aug.apply(Z, AZ);
  aug.scatter_gradient(W, SW);
  BOOST_TEST(std::abs((AZ.array() * W.array()).sum() - (Z.array() * SW.array()).sum()) < 1e-12);
  // α is drawn over [−0.2, 1.2) as a whole: some extrapolation on both sides over many draws.
  double lo = 1, hi = 0;
  for (int k = 0; k < 100; ++k) {
    aug.draw(rng, 10);
    for (double a : aug.alpha) lo = std::min(lo, a), hi = std::max(hi, a);
  }
  BOOST_TEST(lo < -0.15);
  BOOST_TEST(hi > 1.15);
}

BOOST_AUTO_TEST_CASE(adam_first_steps_follow_the_closed_form) {
  // Step 1: m̂ = g, v̂ = g², so p₁ = p₀ − lr · g / (|g| + eps).
  AdamTpl<double> adam(3);
  Eigen::VectorXd p(3), g(3);
  p << 1, -2, 0.5;
  g << 0.3, -1e-3, 2;
  const Eigen::VectorXd p0 = p;
  adam.step(p, g);
  for (int i = 0; i < 3; ++i) BOOST_TEST(std::abs(p[i] - (p0[i] - 1e-3 * g[i] / (std::abs(g[i]) + 1e-8))) < 1e-16);
  // Step 2 with the same g: the moments stay g and g² after bias correction.
  const Eigen::VectorXd p1 = p;
  adam.step(p, g);
  for (int i = 0; i < 3; ++i) {
    const double m = (0.9 * 0.1 * g[i] + 0.1 * g[i]) / (1 - 0.81);
    const double v = (0.999 * 0.001 * g[i] * g[i] + 0.001 * g[i] * g[i]) / (1 - 0.999 * 0.999);
    BOOST_TEST(std::abs(p[i] - (p1[i] - 1e-3 * m / (std::sqrt(v) + 1e-8))) < 1e-15);
  }
  BOOST_TEST(adam.steps() == 2);
  BOOST_CHECK_THROW(adam.step(p, Eigen::VectorXd(4)), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(save_load_round_trip_is_exact) {
  auto ae = std::make_unique<PaperAutoencoder<120, 2>>();
  Rng rng(13);
  ae->init_torch_default(rng);
  std::stringstream ss;
  ae->save(ss);
  auto back = std::make_unique<PaperAutoencoder<120, 2>>();
  back->load(ss, "mem");
  BOOST_TEST(std::memcmp(back->encoder.params().data(), ae->encoder.params().data(),
                         sizeof(double) * std::size_t(ae->encoder.params().size())) == 0);
  BOOST_TEST(std::memcmp(back->decoder.params().data(), ae->decoder.params().data(),
                         sizeof(double) * std::size_t(ae->decoder.params().size())) == 0);

  // A file round trip, and float (written as exact doubles).
  const std::string path = std::string(LEGO_BINARY_DIR) + "/test_nn_roundtrip.txt";
  ae->save_file(path);
  back->decoder.params().setZero();
  back->load_file(path);
  BOOST_TEST((back->decoder.params().array() == ae->decoder.params().array()).all());
  MlpTpl<float, 5, 4, 3> f;
  f.init_xavier(rng);
  f.params()[0] = 0.1f;  // a float with a long decimal expansion
  std::stringstream fs;
  f.save(fs);
  MlpTpl<float, 5, 4, 3> f2;
  f2.load(fs);
  BOOST_TEST((f2.params().array() == f.params().array()).all());
}

BOOST_AUTO_TEST_CASE(bad_files_raise_parse_errors_with_locations) {
  MlpTpl<double, 3, 2, 1> net;
  Rng rng(1);
  net.init_torch_default(rng);
  std::stringstream good;
  net.save(good);
  const std::string text = good.str();
  auto expect = [&](const std::string& bad, std::size_t line, const char* what) {
    MlpTpl<double, 3, 2, 1> n2;
    const Eigen::VectorXd before = n2.params();
    std::stringstream ss(bad);
    try {
      n2.load(ss, "bad.txt");
      BOOST_ERROR("no ParseError for: " << what);
    } catch (const ParseError& e) {
      BOOST_TEST_MESSAGE(e.what());
      BOOST_TEST(e.file() == "bad.txt");
      BOOST_TEST(e.line() == line, what << ": " << e.what());
    }
    BOOST_TEST((n2.params().array() == before.array()).all());  // unchanged on error
  };
  expect("", 1, "empty file");
  expect("lego-mlp 2\n", 1, "wrong version");
  expect("# comment\nlego-mlp 1\nwidths 3 2 2\n", 3, "wrong width");
  expect("lego-mlp 1\nwidths 3 2 1 4\n", 2, "extra width");
  expect("lego-mlp 1\nwidths 3 2 1\nparams 12\n", 3, "wrong count");
  const std::size_t third = text.find('\n', text.find('\n', text.find('\n') + 1) + 1);
  const std::string head = text.substr(0, third + 1);  // header, widths, params lines
  expect(head + "0.5\n0,25\n", 5, "decimal comma");
  expect(head + "0.5\nnan\n", 5, "NaN");
  expect(head + "0.5\n1 2\n", 5, "two numbers on a line");
  expect(head + "0.5\n", 5, "truncated");
  // An autoencoder file must start with its own header.
  PaperAutoencoder<105, 2> ae;
  std::stringstream ss(text);
  BOOST_CHECK_THROW(ae.load(ss), ParseError);
  BOOST_CHECK_THROW(ae.load_file("/nonexistent/model.txt"), ParseError);
}

BOOST_AUTO_TEST_CASE(training_is_deterministic_and_reduces_the_loss) {
  Rng data_rng(2024);
  const Eigen::Matrix<double, 120, Eigen::Dynamic> X = manifold_data<120>(data_rng, 30);
  TrainOptions opt;
  opt.epochs = 300;
  opt.iso_weight = 1e-2;
  opt.seed = 99;
  auto a = std::make_unique<PaperAutoencoder<120, 2>>();
  auto b = std::make_unique<PaperAutoencoder<120, 2>>();
  const TrainHistory ha = train(*a, X, opt);
  const TrainHistory hb = train(*b, X, opt);
  BOOST_REQUIRE_EQUAL(ha.total.size(), 300u);
  BOOST_REQUIRE_EQUAL(ha.isometric.size(), 300u);
  BOOST_TEST(std::memcmp(a->decoder.params().data(), b->decoder.params().data(),
                         sizeof(double) * std::size_t(a->decoder.params().size())) == 0);
  BOOST_TEST(std::memcmp(a->encoder.params().data(), b->encoder.params().data(),
                         sizeof(double) * std::size_t(a->encoder.params().size())) == 0);
  BOOST_TEST(ha.total == hb.total);
  BOOST_TEST_MESSAGE("IsoAE synthetic: recon " << ha.reconstruction.front() << " → " << ha.reconstruction.back()
                                               << ", iso " << ha.isometric.front() << " → " << ha.isometric.back());
  BOOST_TEST(ha.reconstruction.back() < 0.25 * ha.reconstruction.front());
  BOOST_TEST(ha.isometric.back() < ha.isometric.front());

  // Another seed: other weights; the plain AE (w = 0) shares the initialisation of its seed.
  opt.seed = 100;
  const TrainHistory hc = train(*b, X, opt);
  BOOST_TEST(hc.total != ha.total);
  opt.iso_weight = 0;
  opt.epochs = 0;
  auto c = std::make_unique<PaperAutoencoder<120, 2>>();
  train(*c, X, opt);
  opt.seed = 99;
  train(*c, X, opt);
  Rng init(Rng::derive_seed(99, 0));
  auto d = std::make_unique<PaperAutoencoder<120, 2>>();
  d->init_torch_default(init);
  BOOST_TEST((c->decoder.params().array() == d->decoder.params().array()).all());
}

BOOST_AUTO_TEST_CASE(last_batch_smaller_and_dh_width_train) {
  Rng data_rng(7);
  const Eigen::Matrix<double, 105, Eigen::Dynamic> X = manifold_data<105>(data_rng, 23);  // batches 10, 10, 3
  TrainOptions opt;
  opt.epochs = 200;
  opt.iso_weight = 1e-7;
  opt.seed = 1;
  auto ae = std::make_unique<PaperAutoencoder<105, 2>>();
  const TrainHistory h = train(*ae, X, opt);
  BOOST_TEST(h.reconstruction.back() < 0.5 * h.reconstruction.front());
  const Eigen::Matrix<double, 2, Eigen::Dynamic> Z = ae->encode_columns(X);
  BOOST_TEST(Z.allFinite());
  BOOST_TEST(((ae->decode(Z.col(0)) - X.col(0)).squaredNorm() / 105) < h.reconstruction.front());
}

BOOST_AUTO_TEST_CASE(float_instantiation_trains) {
  Rng data_rng(3);
  const Eigen::Matrix<float, 120, Eigen::Dynamic> X = manifold_data<120>(data_rng, 30).cast<float>();
  TrainOptionsTpl<float> opt;
  opt.epochs = 100;
  opt.iso_weight = 1e-3f;
  auto ae = std::make_unique<AutoencoderTpl<float, 120, 64, 32, 2>>();
  const TrainHistoryTpl<float> h = train(*ae, X, opt);
  BOOST_TEST(std::isfinite(h.total.back()));
  BOOST_TEST(h.reconstruction.back() < 0.5f * h.reconstruction.front());
  const Eigen::Matrix<float, 2, 2> G = pullback_metric(ae->decoder, Eigen::Vector2f(0.1f, -0.2f));
  BOOST_TEST(condition_number(G) >= 1.0f);
}

BOOST_AUTO_TEST_CASE(training_rejects_bad_input) {
  auto ae = std::make_unique<PaperAutoencoder<120, 2>>();
  Eigen::Matrix<double, 120, Eigen::Dynamic> X = Eigen::MatrixXd::Zero(120, 5);
  TrainOptions opt;
  opt.epochs = 1;
  X(3, 2) = std::nan("");
  BOOST_CHECK_THROW(train(*ae, X, opt), InvalidArgument);
  X(3, 2) = 0;
  opt.batch_size = 0;
  BOOST_CHECK_THROW(train(*ae, X, opt), InvalidArgument);
  opt.batch_size = 10;
  BOOST_CHECK_THROW(train(*ae, Eigen::MatrixXd::Zero(120, 0), opt), InvalidArgument);
  BOOST_CHECK_THROW(train(*ae, Eigen::MatrixXd::Zero(119, 4), opt), InvalidArgument);
}
