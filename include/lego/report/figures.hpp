#pragma once
// The paper's figures as standalone SVG: Fig. 3 (mean best-so-far J over the evaluation budget with
// IQR (thick) and min–max (thin) bars per method, and the oracle histogram inset with its dashed
// mean) and Fig. 4 (robots' codes in the 2-D latent space coloured by k-means cluster, the best
// design per motion starred, and a strip of decoded designs along a latent line drawn as front-view
// stick figures, so joints appearing and disappearing along the line can be seen).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/design/taxonomy.hpp"
#include "lego/plot/svg.hpp"
#include "lego/stats/summary.hpp"

namespace lego::report {


// One curve of the convergence figure: the best-so-far J of every run (each of the same length).
struct ConvergenceSeries {
  std::string label;
  std::vector<Eigen::VectorXd> runs;
};

// Fig. 3 as SVG: per series the mean best-so-far per evaluation, with IQR / min–max bars every
// `bar_every` evaluations (series offset sideways), and the histogram of the finite `oracle` values
// with its mean as a dashed line, in an inset and on the main axis. Non-finite values are left out.
inline std::string convergence_svg(const std::vector<ConvergenceSeries>& series, const std::vector<double>& oracle,
                                   const std::string& title, int bar_every = 5) {
  const double W = 860, H = 520, L = 70, R = 20, T = 40, B = 60;
  std::size_t len = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : series)
    for (const auto& r : s.runs) {
      len = std::max<std::size_t>(len, std::size_t(r.size()));
      for (Eigen::Index i = 0; i < r.size(); ++i)
        if (std::isfinite(r(i))) lo = std::min(lo, r(i)), hi = std::max(hi, r(i));
    }
  std::vector<double> orc;
  for (double v : oracle)
    if (std::isfinite(v)) orc.push_back(v);
  const double oracle_mean = orc.empty() ? std::numeric_limits<double>::quiet_NaN() : stats::mean(orc);
  if (std::isfinite(oracle_mean)) lo = std::min(lo, oracle_mean), hi = std::max(hi, oracle_mean);
  if (!(hi > lo)) lo = 0, hi = 1;
  const double pad = 0.05 * (hi - lo);
  lo -= pad, hi += pad;
  const double n = double(std::max<std::size_t>(len, 2));
  auto X = [&](double e) { return L + (e - 1) / (n - 1) * (W - L - R); };
  auto Y = [&](double v) { return T + (hi - v) / (hi - lo) * (H - T - B); };
  std::string s = plot::begin_svg(W, H);
  s += plot::text(W / 2, 24, title, 15, "middle");
  // Axes and ticks.
  s += plot::line(L, H - B, W - R, H - B, "stroke=\"black\"") + plot::line(L, T, L, H - B, "stroke=\"black\"");
  const double st = plot::tick_step(hi - lo);
  for (double v = std::ceil(lo / st) * st; v <= hi; v += st) {
    s += plot::line(L - 4, Y(v), W - R, Y(v), "stroke=\"#eee\"");
    s += plot::text(L - 8, Y(v) + 4, plot::format("%g", v), 11, "end");
  }
  for (int e = 1; e <= int(n); e += (e == 1 ? 4 : 5)) s += plot::text(X(e), H - B + 16, std::to_string(e), 11, "middle");
  s += plot::text((L + W - R) / 2, H - 18, "evaluation", 13, "middle");
  s += plot::text(18, (T + H - B) / 2, "best-so-far J (mm)", 13, "middle", "transform=\"rotate(-90 18 260)\"");
  if (std::isfinite(oracle_mean)) {
    s += plot::line(L, Y(oracle_mean), W - R, Y(oracle_mean), "stroke=\"#555\" stroke-dasharray=\"6 4\"");
    s += plot::text(W - R - 4, Y(oracle_mean) - 5, "oracle mean \u03bc = " + plot::format("%.1f", oracle_mean), 11, "end");
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const char* col = plot::palette(int(k));
    std::string path;
    const double off = (double(k) - 0.5 * double(series.size() - 1)) * 3.5;
    for (std::size_t e = 0; e < len; ++e) {
      std::vector<double> v;
      for (const auto& r : series[k].runs)
        if (Eigen::Index(e) < r.size() && std::isfinite(r(Eigen::Index(e)))) v.push_back(r(Eigen::Index(e)));
      if (v.empty()) continue;
      const stats::Summary q = stats::summarize(v);
      path += (path.empty() ? "M" : " L") + plot::format("%.1f", X(double(e + 1))) + "," + plot::format("%.1f", Y(q.mean));
      if (e % std::size_t(bar_every) == 0 || e + 1 == len) {
        const double x = X(double(e + 1)) + off;
        s += plot::line(x, Y(q.min), x, Y(q.max), std::string("stroke=\"") + col + "\" stroke-width=\"1\"");
        s += plot::line(x, Y(q.q25), x, Y(q.q75), std::string("stroke=\"") + col + "\" stroke-width=\"4\"");
      }
    }
    s += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + col + "\" stroke-width=\"2\"/>\n";
    s += plot::line(W - 250, T + 18 + 18 * double(k), W - 225, T + 18 + 18 * double(k),
                          std::string("stroke=\"") + col + "\" stroke-width=\"3\"");
    s += plot::text(W - 220, T + 22 + 18 * double(k), series[k].label, 12);
  }
  // Inset: oracle histogram.
  if (!orc.empty()) {
    // Top right, under the legend: where the curves are not (they start high on the left and end low).
    const double iw = 220, ih = 130, ix = W - R - iw - 10, iy = T + 30 + 18 * double(series.size());
    const double olo = *std::min_element(orc.begin(), orc.end()), ohi = *std::max_element(orc.begin(), orc.end());
    const int bins = 20;
    std::vector<int> count(bins, 0);
    for (double v : orc) ++count[std::size_t(std::min(bins - 1, int((v - olo) / std::max(ohi - olo, 1e-12) * bins)))];
    const int cmax = *std::max_element(count.begin(), count.end());
    s += "<rect x=\"" + plot::format("%.1f", ix) + "\" y=\"" + plot::format("%.1f", iy) + "\" width=\"" + plot::format("%.1f", iw) +
         "\" height=\"" + plot::format("%.1f", ih) + "\" fill=\"white\" stroke=\"#999\"/>\n";
    for (int b = 0; b < bins; ++b) {
      const double bh = (ih - 30) * count[std::size_t(b)] / double(std::max(cmax, 1));
      s += "<rect x=\"" + plot::format("%.1f", ix + 5 + (iw - 10) * b / bins) + "\" y=\"" + plot::format("%.1f", iy + ih - 15 - bh) +
           "\" width=\"" + plot::format("%.1f", (iw - 10) / bins - 1) + "\" height=\"" + plot::format("%.1f", bh) + "\" fill=\"#bbb\"/>\n";
    }
    const double mx = ix + 5 + (iw - 10) * (oracle_mean - olo) / std::max(ohi - olo, 1e-12);
    s += plot::line(mx, iy + 14, mx, iy + ih - 15, "stroke=\"black\" stroke-dasharray=\"4 3\"");
    s += plot::text(ix + 5, iy + 12, "oracle: J at " + std::to_string(orc.size()) + " uniform latent samples", 10);
    s += plot::text(ix + 5, iy + ih - 3, plot::format("%.0f", olo), 10);
    s += plot::text(ix + iw - 5, iy + ih - 3, plot::format("%.0f", ohi), 10, "end");
  }
  s += "</svg>\n";
  return s;
}

// Front-view stick figure (robot's left on the viewer's right, up up) of a decoded design at its
// A-pose, centred at (cx, base_y), `scale` pixels per model unit: links to parents, joints coloured
// by group, JOI as red dots. Design: a design::DecodedDesignTpl (any scalar).
template <class Design>
std::string stick_figure_svg(const Design& d, double cx, double base_y, double scale) {
  const auto& M = d.model;
  auto P = [&](const auto& p) { return Eigen::Vector2d(cx + scale * double(p.y()), base_y - scale * double(p.z())); };
  auto anchor = [&](int j) { return j < 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(M.joints()[std::size_t(j)].anchor.template cast<double>()); };
  std::string s;
  for (int j = 0; j < M.num_joints(); ++j) {
    const Eigen::Vector2d a = P(anchor(M.joints()[std::size_t(j)].parent)), b = P(anchor(j));
    s += plot::line(a.x(), a.y(), b.x(), b.y(), "stroke=\"#777\" stroke-width=\"2\"");
  }
  for (int f = 0; f < M.num_frames(); ++f) {
    const Eigen::Vector2d a = P(anchor(M.frames()[std::size_t(f)].joint)), b = P(M.frames()[std::size_t(f)].pose.p);
    s += plot::line(a.x(), a.y(), b.x(), b.y(), "stroke=\"#777\" stroke-width=\"2\"");
  }
  for (int j = 0; j < M.num_joints(); ++j) {
    const Eigen::Vector2d b = P(anchor(j));
    const std::string& name = M.joints()[std::size_t(j)].name;
    const int g = name.rfind("torso", 0) == 0 ? 0 : name.rfind("neck", 0) == 0 ? 1
                : name.find("shoulder") != std::string::npos || name.find("girdle") != std::string::npos ? 2
                : name.find("wrist") != std::string::npos ? 4 : 3;
    s += "<circle cx=\"" + plot::format("%.1f", b.x()) + "\" cy=\"" + plot::format("%.1f", b.y()) + "\" r=\"3\" fill=\"" +
         plot::palette(g) + "\"/>\n";
  }
  for (int f = 0; f < M.num_frames(); ++f) {
    const Eigen::Vector2d b = P(M.frames()[std::size_t(f)].pose.p);
    s += "<circle cx=\"" + plot::format("%.1f", b.x()) + "\" cy=\"" + plot::format("%.1f", b.y()) + "\" r=\"2\" fill=\"#d00\"/>\n";
  }
  return s;
}

// A marked latent point of the map (a motion's best design).
struct LatentStar {
  std::string label;
  Eigen::Vector2d z;
};

// Fig. 4 as SVG: the 2-D codes (2 × N) labelled by `ids` and coloured by `cluster`, the stars, and
// under the map the strip of decoded designs `strip` (with captions) drawn as stick figures.
template <class Design>
std::string latent_map_svg(const Eigen::MatrixXd& codes, const std::vector<std::string>& ids, const std::vector<int>& cluster,
                           const std::vector<LatentStar>& stars, const std::vector<Design>& strip,
                           const std::vector<std::string>& captions, const std::string& title) {
  require(codes.rows() == 2 && std::size_t(codes.cols()) == ids.size() && ids.size() == cluster.size() &&
              strip.size() == captions.size(),
          "latent_map_svg: sizes disagree");
  const double W = 900, MH = 560, SH = strip.empty() ? 0 : 250, H = MH + SH, L = 60, R = 20, T = 40, B = 50;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (Eigen::Index i = 0; i < codes.cols(); ++i) lo = lo.cwiseMin(codes.col(i)), hi = hi.cwiseMax(codes.col(i));
  for (const auto& st : stars) lo = lo.cwiseMin(st.z), hi = hi.cwiseMax(st.z);
  Eigen::Vector2d span = (hi - lo).cwiseMax(1e-6);
  lo -= 0.08 * span, hi += 0.08 * span, span = hi - lo;
  auto X = [&](double v) { return L + (v - lo.x()) / span.x() * (W - L - R); };
  auto Y = [&](double v) { return T + (hi.y() - v) / span.y() * (MH - T - B); };
  std::string s = plot::begin_svg(W, H);
  s += plot::text(W / 2, 24, title, 15, "middle");
  s += "<rect x=\"" + plot::format("%.1f", L) + "\" y=\"" + plot::format("%.1f", T) + "\" width=\"" + plot::format("%.1f", W - L - R) +
       "\" height=\"" + plot::format("%.1f", MH - T - B) + "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int a = 0; a < 2; ++a) {
    const double l = a ? lo.y() : lo.x(), h = a ? hi.y() : hi.x(), st = plot::tick_step(h - l);
    for (double v = std::ceil(l / st) * st; v <= h; v += st) {
      if (a == 0) s += plot::text(X(v), MH - B + 16, plot::format("%g", v), 11, "middle");
      else s += plot::text(L - 6, Y(v) + 4, plot::format("%g", v), 11, "end");
    }
  }
  s += plot::text((L + W - R) / 2, MH - 14, "z\u2081", 13, "middle") + plot::text(20, (T + MH - B) / 2, "z\u2082", 13, "middle");
  for (Eigen::Index i = 0; i < codes.cols(); ++i) {
    const double x = X(codes(0, i)), y = Y(codes(1, i));
    s += "<circle cx=\"" + plot::format("%.1f", x) + "\" cy=\"" + plot::format("%.1f", y) + "\" r=\"5\" fill=\"" +
         plot::palette(cluster[std::size_t(i)]) + "\"/>\n";
    s += plot::text(x + 7, y - 4, ids[std::size_t(i)], 10);
  }
  for (std::size_t k = 0; k < stars.size(); ++k) {
    const double x = X(stars[k].z.x()), y = Y(stars[k].z.y());
    std::string pts;
    for (int p = 0; p < 10; ++p) {
      const double pi = 3.14159265358979323846, a = -pi / 2 + p * pi / 5, r = p % 2 ? 4.5 : 11;
      pts += plot::format("%.1f", x + r * std::cos(a)) + "," + plot::format("%.1f", y + r * std::sin(a)) + " ";
    }
    s += "<polygon points=\"" + pts + "\" fill=\"gold\" stroke=\"black\"/>\n";
    // Labels stacked by star index: the best designs of different motions often nearly coincide.
    s += plot::text(x + 12, y + 14 + 13 * double(k), "best " + stars[k].label, 11, "start", "font-weight=\"bold\"");
  }
  if (!strip.empty()) {
    const double cell = (W - 40) / double(strip.size());
    s += plot::text(20, MH + 20, "interpolation strip (front view of each decoded design, each scaled to fit; joints: blue torso, red neck, green shoulder, orange arm, purple wrist; small red: JOI)", 11);
    for (std::size_t k = 0; k < strip.size(); ++k) {
      // Each figure scaled to its own extent: decoded designs far from the data can be several times larger.
      double reach = 1e-6;
      for (const auto& J : strip[k].model.joints())
        reach = std::max({reach, std::abs(double(J.anchor.y())), std::abs(double(J.anchor.z()))});
      for (const auto& F : strip[k].model.frames())
        reach = std::max({reach, std::abs(double(F.pose.p.y())), std::abs(double(F.pose.p.z()))});
      const double scale = std::min(cell * 0.45, 90.0) / reach;
      const double cx = 20 + cell * (double(k) + 0.5);
      s += stick_figure_svg(strip[k], cx, MH + 125, scale);
      s += plot::text(cx, MH + SH - 20, captions[k], 11, "middle");
    }
  }
  s += "</svg>\n";
  return s;
}

}  // namespace lego::report
