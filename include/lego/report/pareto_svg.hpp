#pragma once
// The Pareto front of evaluated designs as a standalone SVG, drawn in two chosen objectives: every
// design a small grey dot, the front (non-dominated in all m objectives, opt::pareto_front) highlighted,
// the front points that are also non-dominated in the two drawn objectives joined in x order, the
// chosen design ringed and labelled, and a legend. A design that could not be scored in a drawn
// objective (+inf) sits in an "∞" band at the far end of that axis, so every design is drawn.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/opt/pareto.hpp"
#include "lego/plot/labels.hpp"
#include "lego/plot/svg.hpp"

namespace lego::report {

namespace detail {

// A <circle> at (x, y) of radius r with a class (what tests and stylesheets find it by) and a style.
inline std::string pareto_circle(double x, double y, double r, const char* cls, const std::string& style) {
  return "<circle class=\"" + std::string(cls) + "\" cx=\"" + plot::format("%.1f", x) + "\" cy=\"" + plot::format("%.1f", y) +
         "\" r=\"" + plot::format("%.1f", r) + "\" " + style + "/>\n";
}

// One axis of the Pareto figure: the finite values' padded range mapped onto [0, length] pixels,
// with the last `band` pixels kept for +inf when some value is infinite.
struct ParetoAxis {
  double lo = 0, hi = 1, length = 1, band = 0;
  ParetoAxis(const Eigen::RowVectorXd& v, double pixels) : length(pixels) {
    bool any = false, infinite = false;
    for (Eigen::Index j = 0; j < v.size(); ++j) {
      if (!std::isfinite(v(j))) {
        infinite = true;
        continue;
      }
      lo = any ? std::min(lo, v(j)) : v(j), hi = any ? std::max(hi, v(j)) : v(j), any = true;
    }
    if (!any) lo = 0, hi = 1;
    // One distinct value still needs a span: widen by a unit relative to its size.
    if (!(hi > lo)) lo -= 0.5 * std::max(1.0, std::abs(lo)), hi += 0.5 * std::max(1.0, std::abs(hi));
    const double pad = 0.06 * (hi - lo);
    lo -= pad, hi += pad;
    band = infinite ? 28 : 0;
  }
  // Pixels from the axis origin of a value (finite, or +inf into the band).
  double at(double v) const { return std::isfinite(v) ? (v - lo) / (hi - lo) * (length - band) : length - band / 2; }
};

// "v" with 3 significant digits, "∞" when infinite.
inline std::string pareto_number(double v) { return std::isfinite(v) ? plot::format("%.3g", v) : "\u221e"; }

}  // namespace detail

// The SVG of the designs `points` (m × N, column j the m minimised objectives of design j, finite or
// +inf) in objectives x_objective (horizontal) and y_objective (vertical), named by
// `objective_labels` (m of them). `chosen_index` is the design to ring and label (-1: none). Throws
// InvalidArgument on sizes or indices that disagree, NaN or -inf.
template <class Derived>
std::string pareto_svg(const Eigen::MatrixBase<Derived>& points, const std::vector<std::string>& objective_labels,
                       int x_objective, int y_objective, Eigen::Index chosen_index, const std::string& title) {
  using plot::format;
  const Eigen::MatrixXd P = points.template cast<double>();
  const Eigen::Index m = P.rows(), n = P.cols();
  require(m >= 2, "pareto_svg: points must have m >= 2 objectives (rows), one column per design");
  require(objective_labels.size() == std::size_t(m), "pareto_svg: one label per objective (row of points) is needed");
  require(x_objective >= 0 && x_objective < m && y_objective >= 0 && y_objective < m && x_objective != y_objective,
          "pareto_svg: x_objective and y_objective must be two different objectives in [0, m)");
  require(chosen_index >= -1 && chosen_index < n, "pareto_svg: chosen_index must be a design in [0, N) or -1 for none");
  const std::vector<Eigen::Index> front = opt::pareto_front(P);  // also rejects NaN and -inf

  const double W = 900, H = 520, L = 72, T = 44, PW = 540, PH = 400;
  const detail::ParetoAxis ax(P.row(x_objective), PW), ay(P.row(y_objective), PH);
  auto X = [&](double v) { return L + ax.at(v); };
  auto Y = [&](double v) { return T + PH - ay.at(v); };
  std::string s = plot::begin_svg(W, H);
  s += plot::text(L + PW / 2, 26, title, 15, "middle");
  s += plot::frame(L, T, PW, PH);
  // Ticks and grid over the finite part of each axis; a dashed line and "∞" mark the band of +inf.
  for (int a = 0; a < 2; ++a) {
    const detail::ParetoAxis& A = a ? ay : ax;
    const double st = plot::tick_step(A.hi - A.lo);
    for (double v = std::ceil(A.lo / st) * st; v <= A.hi; v += st) {
      const std::string label = format("%g", std::abs(v) < 1e-9 * st ? 0.0 : v);
      if (a == 0) {
        s += plot::line(X(v), T, X(v), T + PH + 4, "stroke=\"#eee\"") + plot::line(X(v), T + PH, X(v), T + PH + 4, "stroke=\"black\"");
        s += plot::text(X(v), T + PH + 16, label, 11, "middle");
      } else {
        s += plot::line(L - 4, Y(v), L + PW, Y(v), "stroke=\"#eee\"") + plot::line(L - 4, Y(v), L, Y(v), "stroke=\"black\"");
        s += plot::text(L - 7, Y(v) + 4, label, 11, "end");
      }
    }
    if (A.band > 0) {
      const double edge = A.length - A.band, inf = std::numeric_limits<double>::infinity();
      if (a == 0) {
        s += plot::line(L + edge, T, L + edge, T + PH, "stroke=\"#999\" stroke-dasharray=\"4 3\"");
        s += plot::text(X(inf), T + PH + 16, "\u221e", 12, "middle");
      } else {
        s += plot::line(L, T + PH - edge, L + PW, T + PH - edge, "stroke=\"#999\" stroke-dasharray=\"4 3\"");
        s += plot::text(L - 7, Y(inf) + 4, "\u221e", 12, "end");
      }
    }
  }
  s += plot::text(L + PW / 2, T + PH + 38, objective_labels[std::size_t(x_objective)], 13, "middle");
  const std::string yx = format("%.1f", L - 48), yy = format("%.1f", T + PH / 2);
  s += plot::text(L - 48, T + PH / 2, objective_labels[std::size_t(y_objective)], 13, "middle",
                  ("transform=\"rotate(-90 " + yx + " " + yy + ")\"").c_str());

  // Every design, then the front on top.
  const double dot = 2.5, mark = 4.5;
  for (Eigen::Index j = 0; j < n; ++j) s += detail::pareto_circle(X(P(x_objective, j)), Y(P(y_objective, j)), dot, "point", "fill=\"#9e9e9e\"");
  // The front points non-dominated also in the two drawn objectives trace the 2-D front; the others
  // are on the front only through the objectives not drawn.
  Eigen::MatrixXd F2(2, Eigen::Index(front.size()));
  for (std::size_t k = 0; k < front.size(); ++k)
    F2.col(Eigen::Index(k)) << P(x_objective, front[k]), P(y_objective, front[k]);
  std::vector<char> traced(front.size(), 0);
  if (!front.empty())
    for (Eigen::Index k : opt::pareto_front(F2)) traced[std::size_t(k)] = 1;
  std::vector<std::size_t> line;
  for (std::size_t k = 0; k < front.size(); ++k)
    if (traced[k] && F2.col(Eigen::Index(k)).allFinite()) line.push_back(k);
  std::sort(line.begin(), line.end(), [&](std::size_t a, std::size_t b) {
    const Eigen::Index i = Eigen::Index(a), j = Eigen::Index(b);
    return F2(0, i) != F2(0, j) ? F2(0, i) < F2(0, j) : F2(1, i) != F2(1, j) ? F2(1, i) < F2(1, j) : a < b;
  });
  const char* blue = plot::palette(0);
  if (line.size() >= 2) {
    std::string pts;
    for (std::size_t k : line) pts += format("%.1f", X(F2(0, Eigen::Index(k)))) + "," + format("%.1f", Y(F2(1, Eigen::Index(k)))) + " ";
    pts.pop_back();
    s += "<polyline class=\"front-line\" points=\"" + pts + "\" fill=\"none\" stroke=\"" + blue + "\" stroke-width=\"1.5\"/>\n";
  }
  bool hidden = false;
  for (std::size_t k = 0; k < front.size(); ++k) {
    hidden = hidden || !traced[k];
    s += detail::pareto_circle(X(F2(0, Eigen::Index(k))), Y(F2(1, Eigen::Index(k))), mark, "front",
                               traced[k] ? std::string("fill=\"") + blue + "\" stroke=\"white\""
                                         : std::string("fill=\"white\" stroke=\"") + blue + "\" stroke-width=\"1.5\"");
  }

  // The chosen design: a ring, and a label placed clear of the dots and inside the frame.
  const char* red = plot::palette(1);
  std::string chosen_label;
  if (chosen_index >= 0) {
    const double x = X(P(x_objective, chosen_index)), y = Y(P(y_objective, chosen_index));
    s += detail::pareto_circle(x, y, 8, "chosen", std::string("fill=\"none\" stroke=\"") + red + "\" stroke-width=\"2\"");
    chosen_label = "design " + std::to_string(chosen_index) + " (" + detail::pareto_number(P(x_objective, chosen_index)) + ", " +
                   detail::pareto_number(P(y_objective, chosen_index)) + ")";
    std::vector<plot::Box> taken;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double px = X(P(x_objective, j)), py = Y(P(y_objective, j));
      taken.push_back({px - dot, py - dot, px + dot, py + dot});
    }
    plot::LabelPlacement at = plot::place_label(x, y, 6.7 * double(chosen_label.size()), taken, {L, T, L + PW, T + PH});
    // place_label sits 6 px off a dot; the ring is 8 px wide, so move the label clear of it.
    const std::string anchor = at.anchor;
    if (anchor == "start") at.x += 4;
    else if (anchor == "end") at.x -= 4;
    else at.y += at.y < y ? -4 : 4;
    const std::string style = std::string("class=\"chosen-label\" fill=\"") + red +
                              "\" font-weight=\"bold\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\"";
    s += plot::text(at.x, at.y, chosen_label, 11, at.anchor, style.c_str());
  }

  // Legend, right of the plot.
  const double lx = L + PW + 24;
  double ly = T + 12;
  auto entry = [&](const std::string& symbol, const std::string& what) {
    s += symbol + plot::text(lx + 22, ly + 4, what, 12);
    ly += 22;
  };
  entry(detail::pareto_circle(lx + 8, ly, dot, "legend", "fill=\"#9e9e9e\""), std::to_string(n) + " evaluated designs");
  entry(detail::pareto_circle(lx + 8, ly, mark, "legend", std::string("fill=\"") + blue + "\" stroke=\"white\""),
        (m == 2 ? "Pareto front (" : "Pareto front in all " + std::to_string(m) + " objectives (") + std::to_string(front.size()) + ")");
  if (line.size() >= 2) entry(plot::line(lx, ly, lx + 16, ly, std::string("stroke=\"") + blue + "\" stroke-width=\"1.5\""), "front in these two objectives");
  if (hidden)
    entry(detail::pareto_circle(lx + 8, ly, mark, "legend", std::string("fill=\"white\" stroke=\"") + blue + "\" stroke-width=\"1.5\""),
          "on the front by objectives not drawn");
  if (chosen_index >= 0)
    entry(detail::pareto_circle(lx + 8, ly, 8, "legend", std::string("fill=\"none\" stroke=\"") + red + "\" stroke-width=\"2\""),
          "chosen: design " + std::to_string(chosen_index));
  if (ax.band > 0 || ay.band > 0) entry(plot::text(lx + 8, ly + 4, "\u221e", 12, "middle"), "could not be scored");
  s += plot::text(lx, ly + 8, "all objectives minimised", 11, "start", "fill=\"#555\"");
  s += "</svg>\n";
  return s;
}

}  // namespace lego::report

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_PARETO_SVG_INSTANCES(prefix) prefix template std::string report::pareto_svg(const Eigen::MatrixBase<Eigen::MatrixXd>&, const std::vector<std::string>&, int, int, Eigen::Index, const std::string&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_PARETO_SVG_INSTANCES(extern)
}  // namespace lego
#endif
