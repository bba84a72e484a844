#pragma once
// The (isometric) autoencoder of the paper (App. D): encoder In → H1 → H2 → z, decoder z → H2 → H1 → In,
// tanh hidden layers, trained with Adam on
//   loss = MSE(g(f(x)), x) + w · L_iso(g at z_aug),   MSE = torch's mean over every element,
// L_iso and z_aug as in isometric.hpp (the L_iso gradient reaches the encoder through z_aug, as in
// IRVAE). w = 0 is the plain autoencoder (the isometric term is then not evaluated at all).
//
// Training (train()): one seed drives three independent lego::Rng streams, derive_seed(seed, k):
// k = 0 initialisation (torch.nn.Linear default, encoder then decoder), k = 1 the shuffle of every
// epoch (a fresh Fisher–Yates permutation of 0..N−1, like a shuffling DataLoader; batches are its
// consecutive chunks, the last one smaller when N is not a multiple), k = 2 the augmentation. The
// same seed therefore gives bit-identical weights, and AE and IsoAE of one seed share init and batches.
//
// Text format (save/load): a line 'lego-autoencoder 1', then the encoder and the decoder, each in
// MlpTpl's format.
#include <cmath>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/core/rng.hpp"
#include "lego/nn/adam.hpp"
#include "lego/nn/isometric.hpp"
#include "lego/nn/mlp.hpp"

namespace lego::nn {

template <class Scalar, int In, int H1, int H2, int Latent>
class AutoencoderTpl {
 public:
  using Encoder = MlpTpl<Scalar, In, H1, H2, Latent>;
  using Decoder = MlpTpl<Scalar, Latent, H2, H1, In>;
  static constexpr int kIn = In;
  static constexpr int kLatent = Latent;
  using Input = Eigen::Matrix<Scalar, In, 1>;
  using Latents = Eigen::Matrix<Scalar, Latent, 1>;

  // Both networks initialised as torch.nn.Linear does, encoder first.
  void init_torch_default(Rng& rng) {
    encoder.init_torch_default(rng);
    decoder.init_torch_default(rng);
  }

  // f(x) for one sample.
  template <class D> Latents encode(const Eigen::MatrixBase<D>& x) const { return encoder.forward(x); }
  // g(z) for one latent point.
  template <class D> Input decode(const Eigen::MatrixBase<D>& z) const { return decoder.forward(z); }
  // f of every column of X (In × N) as a Latent × N matrix.
  template <class D>
  Eigen::Matrix<Scalar, Latent, Eigen::Dynamic> encode_columns(const Eigen::MatrixBase<D>& X) const {
    require(X.rows() == In, "encode_columns: X must have In rows");
    Eigen::Matrix<Scalar, Latent, Eigen::Dynamic> Z(Latent, X.cols());
    for (Eigen::Index i = 0; i < X.cols(); ++i) Z.col(i) = encoder.forward(X.col(i));
    return Z;
  }

  // Writes 'lego-autoencoder 1', the encoder and the decoder (exact round trip).
  void save(std::ostream& out) const {
    out << "lego-autoencoder 1\n";
    encoder.save(out);
    decoder.save(out);
  }
  // Reads what save() wrote; ParseError (file, line, column) otherwise; *this unchanged on error.
  void load(std::istream& in, const std::string& source = "<stream>") {
    detail::LineReader reader(in, source);
    const std::string_view text = reader.next("'lego-autoencoder 1'");
    std::size_t pos = 0;
    const std::string_view magic = lego::next_token(text, pos);
    const std::string_view version = lego::next_token(text, pos);
    if (magic != "lego-autoencoder" || version != "1")
      reader.fail_at(magic, "expected the header 'lego-autoencoder 1', got '" + std::string(text.substr(0, 40)) + "'");
    reader.expect_end(text, pos);
    Encoder e;
    Decoder d;
    e.load(reader);
    d.load(reader);
    encoder = std::move(e);
    decoder = std::move(d);
  }
  // save()/load() to and from a file; errors name the file.
  void save_file(const std::string& path) const { detail::save_to_file(*this, path); }
  void load_file(const std::string& path) { detail::load_from_file(*this, path); }

  Encoder encoder;
  Decoder decoder;
};


// Every buffer one training step needs, for batches of up to max_batch samples (allocated once).
template <class Scalar, int In, int H1, int H2, int Latent>
struct AutoencoderWorkspaceTpl {
  using AE = AutoencoderTpl<Scalar, In, H1, H2, Latent>;
  explicit AutoencoderWorkspaceTpl(Eigen::Index max_batch_)
      : max_batch(max_batch_), enc(max_batch_), dec(max_batch_), iso(max_batch_), aug(max_batch_),
        z_aug(Latent, max_batch_), dz(Latent, max_batch_), dy(In, max_batch_),
        grad_enc(AE::Encoder::kNumParams), grad_dec(AE::Decoder::kNumParams) {}

  Eigen::Index max_batch;
  MlpDataTpl<Scalar, In, H1, H2, Latent> enc;
  MlpDataTpl<Scalar, Latent, H2, H1, In> dec;
  IsometricDataTpl<Scalar, Latent, H2, H1, In> iso;
  LatentAugmentationTpl<Scalar> aug;  // the pairing used by the next loss_and_gradient (draw it first)
  Eigen::Matrix<Scalar, Latent, Eigen::Dynamic> z_aug, dz;
  Eigen::Matrix<Scalar, In, Eigen::Dynamic> dy;
  VectorX<Scalar> grad_enc, grad_dec;  // gradients of the last loss_and_gradient
};

// The terms of one batch loss.
template <class Scalar>
struct LossTermsTpl {
  Scalar total = 0, reconstruction = 0, isometric = 0;
};

// Loss of the batch X (In × n): MSE(g(f(X)), X) + iso_weight · L_iso(g at ws.aug applied to f(X)),
// with its gradient in ws.grad_enc / ws.grad_dec (overwritten). ws.aug must hold a pairing of size n
// when iso_weight ≠ 0 (LatentAugmentationTpl::draw).
template <class Scalar, int In, int H1, int H2, int Latent, class Derived>
LossTermsTpl<Scalar> loss_and_gradient(const AutoencoderTpl<Scalar, In, H1, H2, Latent>& ae,
                                       AutoencoderWorkspaceTpl<Scalar, In, H1, H2, Latent>& ws,
                                       const Eigen::MatrixBase<Derived>& X, Scalar iso_weight) {
  require(X.rows() == In && X.cols() >= 1 && X.cols() <= ws.max_batch,
          "loss_and_gradient: X must be In × n with 1 ≤ n ≤ max_batch");
  const Eigen::Index n = X.cols();
  LossTermsTpl<Scalar> terms;
  ws.grad_enc.setZero();
  ws.grad_dec.setZero();

  forward(ae.encoder, ws.enc, X);
  forward(ae.decoder, ws.dec, ws.enc.output());
  ws.dy.leftCols(n) = ws.dec.output() - X;
  terms.reconstruction = ws.dy.leftCols(n).squaredNorm() / Scalar(n * In);
  ws.dy.leftCols(n) *= Scalar(2) / Scalar(n * In);
  backward(ae.decoder, ws.dec, ws.dy.leftCols(n), ws.grad_dec, /*input_gradient=*/true);
  ws.dz.leftCols(n) = ws.dec.input_gradient();

  if (iso_weight != Scalar(0)) {
    require(ws.aug.size() == n, "loss_and_gradient: draw the augmentation for this batch size first");
    ws.aug.apply(ws.enc.output(), ws.z_aug.leftCols(n));
    terms.isometric = isometric_loss_and_gradient(ae.decoder, ws.iso, ws.z_aug.leftCols(n), iso_weight,
                                                  ws.grad_dec, /*want_dz=*/true);
    ws.aug.scatter_gradient(ws.iso.dz.leftCols(n), ws.dz.leftCols(n));
  }
  terms.total = terms.reconstruction + iso_weight * terms.isometric;
  backward(ae.encoder, ws.enc, ws.dz.leftCols(n), ws.grad_enc);
  return terms;
}

template <class Scalar>
struct TrainOptionsTpl {
  int epochs = 1000;
  int batch_size = 10;
  Scalar iso_weight = Scalar(0);  // the paper uses 1e-7; 0 = plain autoencoder
  Scalar eta = Scalar(0.2);       // α ~ U[−eta, 1 + eta)
  AdamOptionsTpl<Scalar> adam{};  // lr 1e-3 and torch's defaults
  std::uint64_t seed = 0;
  bool initialize = true;         // false: continue from the current weights
};

// Per-epoch means over the epoch's batches, weighted by batch size (the recon entry is the MSE of the
// whole data set under the changing weights); isometric is empty when iso_weight = 0.
template <class Scalar>
struct TrainHistoryTpl {
  std::vector<Scalar> total, reconstruction, isometric;
};

namespace detail {
// train() on data of one concrete type: one instantiation per network shape, whatever expression
// train() was given, so that a program can compile it once (an explicit instantiation elsewhere and
// `extern template` here, as pipeline/latent_models.hpp offers for the paper's shapes).
template <class Scalar, int In, int H1, int H2, int Latent>
TrainHistoryTpl<Scalar> train_columns(AutoencoderTpl<Scalar, In, H1, H2, Latent>& ae, const Eigen::Matrix<Scalar, In, Eigen::Dynamic>& data,
                                      const TrainOptionsTpl<Scalar>& options) {
  require(data.cols() >= 1, "train: no samples");
  require(options.epochs >= 0 && options.batch_size >= 1, "train: epochs ≥ 0 and batch_size ≥ 1 required");
  require(data.allFinite(), "train: data contains NaN or infinity");
  require(std::isfinite(double(options.iso_weight)) && options.eta >= 0, "train: bad iso_weight or eta");
  const Eigen::Index N = data.cols();
  const Eigen::Index max_batch = std::min<Eigen::Index>(options.batch_size, N);

  Rng init_rng(Rng::derive_seed(options.seed, 0));
  Rng shuffle_rng(Rng::derive_seed(options.seed, 1));
  Rng aug_rng(Rng::derive_seed(options.seed, 2));
  if (options.initialize) ae.init_torch_default(init_rng);

  AutoencoderWorkspaceTpl<Scalar, In, H1, H2, Latent> ws(max_batch);
  AdamTpl<Scalar> adam_enc(ae.encoder.params().size(), options.adam);
  AdamTpl<Scalar> adam_dec(ae.decoder.params().size(), options.adam);
  Eigen::Matrix<Scalar, In, Eigen::Dynamic> batch(In, max_batch);
  std::vector<Eigen::Index> order(std::size_t(N), 0);
  const bool iso = options.iso_weight != Scalar(0);

  TrainHistoryTpl<Scalar> history;
  history.total.reserve(std::size_t(options.epochs));
  history.reconstruction.reserve(std::size_t(options.epochs));
  if (iso) history.isometric.reserve(std::size_t(options.epochs));

  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    std::iota(order.begin(), order.end(), Eigen::Index(0));
    for (Eigen::Index i = N - 1; i > 0; --i)
      std::swap(order[std::size_t(i)], order[std::size_t(shuffle_rng.below(std::uint64_t(i + 1)))]);
    Scalar sum_total = 0, sum_recon = 0, sum_iso = 0;
    for (Eigen::Index start = 0; start < N; start += max_batch) {
      const Eigen::Index n = std::min(max_batch, N - start);
      for (Eigen::Index j = 0; j < n; ++j) batch.col(j) = data.col(order[std::size_t(start + j)]);
      if (iso) ws.aug.draw(aug_rng, n, options.eta);
      const LossTermsTpl<Scalar> terms = loss_and_gradient(ae, ws, batch.leftCols(n), options.iso_weight);
      if (!std::isfinite(double(terms.total)))
        throw Error("train: the loss is not finite at epoch " + std::to_string(epoch + 1) + " (diverged)");
      adam_enc.step(ae.encoder.params(), ws.grad_enc);
      adam_dec.step(ae.decoder.params(), ws.grad_dec);
      sum_total += terms.total * Scalar(n);
      sum_recon += terms.reconstruction * Scalar(n);
      sum_iso += terms.isometric * Scalar(n);
    }
    history.total.push_back(sum_total / Scalar(N));
    history.reconstruction.push_back(sum_recon / Scalar(N));
    if (iso) history.isometric.push_back(sum_iso / Scalar(N));
  }
  return history;
}
}  // namespace detail

// Trains ae on the columns of data (In × N, one sample per column) as described in the file comment.
// Throws InvalidArgument on bad options or non-finite data, Error if the loss stops being finite.
template <class Scalar, int In, int H1, int H2, int Latent, class Derived>
TrainHistoryTpl<Scalar> train(AutoencoderTpl<Scalar, In, H1, H2, Latent>& ae, const Eigen::MatrixBase<Derived>& data,
                              const TrainOptionsTpl<Scalar>& options) {
  using Columns = Eigen::Matrix<Scalar, In, Eigen::Dynamic>;
  require(data.rows() == In, "train: data must have In rows (one sample per column)");
  if constexpr (std::is_same_v<Derived, Columns>)
    return detail::train_columns(ae, data.derived(), options);
  else
    return detail::train_columns(ae, Columns(data), options);
}

using TrainOptions = TrainOptionsTpl<double>;
using TrainHistory = TrainHistoryTpl<double>;
using LossTerms = LossTermsTpl<double>;

}  // namespace lego::nn
