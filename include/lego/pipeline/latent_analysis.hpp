#pragma once
// What a trained autoencoder learned (docs/latent.md): reconstruction MSE, the relaxed distortion
// L_iso at the codes and over the region the data occupies, the condition number of the decoder's
// pullback metric G = JᵀJ there, and how strongly the isometric term pulls on the weights.
//
// Region: the latent grid is the codes' bounding box padded by 10 % of its extent on every side, then
// widened to a square (cube) about its centre so that both axes have the same scale, split into n^m
// cells; the region is the set of cells whose centre lies in the convex hull of the codes (where the
// training's latent augmentation puts its points).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lego/core/rng.hpp"
#include "lego/geometry/convex_hull.hpp"
#include "lego/nn/autoencoder.hpp"
#include "lego/nn/isometric.hpp"

namespace lego::pipeline {

// Everything measured on one trained model (NaN where undefined, e.g. an empty region).
struct LatentMetrics {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double mse = nan;               // torch's MSE over every element of the whole data set
  double iso_codes = nan;         // L_iso at the codes (nn::isometric_loss)
  double iso_region = nan;        // L_iso at the region's cell centres
  double cond_mean = nan, cond_max = nan;  // cond(G) over the region
  double scale_ratio = nan;       // max / min of ‖J‖_F = √Tr G over the region
  double trace_codes = nan;       // mean Tr G at the codes
  double extent = nan;            // the longest side of the codes' bounding box
  double grad_ratio_init = nan;   // ‖∇L_iso‖ / ‖∇MSE‖ at the initial weights (full batch, unit weight)
  double grad_ratio_final = nan;  // the same at the trained weights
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

// ‖∇_θ L_iso‖ / ‖∇_θ MSE‖ of `ae` on the whole data set X as one batch, the augmentation drawn from
// aug_seed: how much the isometric term, at unit weight, pulls on the weights against reconstruction.
template <class S, int In, int H1, int H2, int Latent, class D>
double gradient_ratio(const nn::AutoencoderTpl<S, In, H1, H2, Latent>& ae, const Eigen::MatrixBase<D>& X, std::uint64_t aug_seed) {
  nn::AutoencoderWorkspaceTpl<S, In, H1, H2, Latent> ws(X.cols());
  Rng rng(aug_seed);
  ws.aug.draw(rng, X.cols());
  nn::loss_and_gradient(ae, ws, X, S(1));
  VectorX<S> total(ws.grad_enc.size() + ws.grad_dec.size());
  total << ws.grad_enc, ws.grad_dec;
  nn::loss_and_gradient(ae, ws, X, S(0));
  VectorX<S> recon(total.size());
  recon << ws.grad_enc, ws.grad_dec;
  return double((total - recon).norm() / recon.norm());
}

// The metrics of the trained `ae` on its data X (In × N) over an n^Latent grid (see the file comment);
// grad_ratio_* are left for the caller (they need the initial weights).
template <class S, int In, int H1, int H2, int Latent, class D>
LatentMetrics analyse_latent(const nn::AutoencoderTpl<S, In, H1, H2, Latent>& ae, const Eigen::MatrixBase<D>& X, int n) {
  require(X.rows() == In && X.cols() >= 1 && n >= 1, "analyse_latent: X must be In × N and the grid n ≥ 1");
  LatentMetrics m;
  const Eigen::Index N = X.cols();
  const Eigen::MatrixXd Z = ae.encode_columns(X).template cast<double>();
  double sq = 0;
  for (Eigen::Index i = 0; i < N; ++i) sq += double((ae.decode(Z.col(i).template cast<S>()) - X.col(i)).squaredNorm());
  m.mse = sq / double(N * In);
  using Iso = nn::IsometricDataTpl<S, Latent, H2, H1, In>;
  {
    Iso iso(N);
    m.iso_codes = double(nn::isometric_loss(ae.decoder, iso, Z.cast<S>()));
    m.trace_codes = double(iso.tr_g.head(N).mean());
  }
  // The square (cubic) grid box and the hull.
  const Eigen::VectorXd zlo = Z.rowwise().minCoeff(), zhi = Z.rowwise().maxCoeff();
  m.extent = (zhi - zlo).maxCoeff();
  const double side = 1.2 * m.extent;
  const Eigen::VectorXd lo = 0.5 * (zlo + zhi) - Eigen::VectorXd::Constant(Latent, 0.5 * side);
  const std::vector<geometry::HullFacet> facets = geometry::convex_hull_facets(Z);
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
    const auto G = nn::pullback_metric(ae.decoder, centres.col(p).template cast<S>().eval());
    cond[std::size_t(p)] = double(nn::condition_number(G));
    trace[std::size_t(p)] = double(G.trace());
    if (geometry::in_hull(facets, centres.col(p), tol)) region.push_back(p);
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
    m.iso_region = double(nn::isometric_loss(ae.decoder, *iso, R.cast<S>()));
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

}  // namespace lego::pipeline
