#pragma once
// What latent_report writes (docs/latent.md, docs/latent/): the map of a 2-D latent space coloured by
// the condition number of the decoder's pullback metric, and the tables of the latent study.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/pipeline/latent_analysis.hpp"
#include "lego/pipeline/latent_study.hpp"
#include "lego/plot/labels.hpp"
#include "lego/plot/svg.hpp"
#include "lego/stats/rank_tests.hpp"
#include "lego/stats/summary.hpp"

namespace lego::report {

namespace detail {
inline constexpr double log_cond_max = 3;  // the colour scale: cond(G) from 1 to 10^3 (clamped above)
inline constexpr int cond_levels = 48;     // colour levels (cells of one level are merged into one path)
}  // namespace detail

// The SVG of a 2-D model: log10 cond(G) per cell (pale outside the hull), the hull outline, the codes
// labelled by id (each label at the first of 8 places around its dot that overlaps no dot, no earlier
// label and not the frame, else where it overlaps least), a colour bar.
inline std::string latent_condition_svg(const pipeline::LatentMetrics& m, const std::vector<std::string>& ids,
                                        const std::string& title, const std::string& caption) {
  using plot::format;
  const double L = 60, T = 50, P = 512, W = 720, H = T + P + 100, cell = P / m.n;
  auto X = [&](double z) { return L + (z - m.lo.x()) / m.side * P; };
  auto Y = [&](double z) { return T + P - (z - m.lo.y()) / m.side * P; };
  std::string s = plot::begin_svg(W, H);
  s += plot::text(W / 2, 24, title, 15, "middle");
  // Cells, row by row from the top: runs of equal colour in a row become one rectangle, and all
  // rectangles of one colour one path (keeps the file small).
  std::map<std::string, std::string> paths;
  for (int r = m.n - 1; r >= 0; --r) {
    int start = 0;
    std::string run;
    for (int c = 0; c <= m.n; ++c) {
      std::string col;
      if (c < m.n) {
        const std::size_t p = std::size_t(r) * std::size_t(m.n) + std::size_t(c);
        const double t = std::round(std::clamp(m.log_cond[p] / detail::log_cond_max, 0.0, 1.0) * (detail::cond_levels - 1)) / (detail::cond_levels - 1);
        col = plot::viridis(t, m.inside[p] ? 0.0 : 0.6);
      }
      if (c > 0 && col != run) {
        paths[run] += "M" + format("%g", L + start * cell) + " " + format("%g", T + (m.n - 1 - r) * cell) + "h" + format("%g", (c - start) * cell) +
                      "v" + format("%g", cell) + "h-" + format("%g", (c - start) * cell) + "z";
        start = c;
      }
      if (c == 0 || col != run) run = col;
    }
  }
  s += "<g shape-rendering=\"crispEdges\">\n";
  for (const auto& [col, d] : paths) s += "<path fill=\"" + col + "\" d=\"" + d + "\"/>\n";
  s += "</g>\n";
  s += plot::frame(L, T, P, P);
  for (const auto& [i, j] : m.hull_edges)
    s += plot::line(X(m.codes(0, i)), Y(m.codes(1, i)), X(m.codes(0, j)), Y(m.codes(1, j)),
                  "stroke=\"black\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"");
  // Axes: ticks in latent units (both axes have the same scale).
  const double st = plot::tick_step(m.side);
  for (double v = std::ceil(m.lo.x() / st) * st; v <= m.lo.x() + m.side; v += st) {
    s += plot::line(X(v), T + P, X(v), T + P + 4, "stroke=\"black\"");
    s += plot::text(X(v), T + P + 16, format("%g", std::abs(v) < 1e-9 * st ? 0.0 : v), 11, "middle");
  }
  for (double v = std::ceil(m.lo.y() / st) * st; v <= m.lo.y() + m.side; v += st) {
    s += plot::line(L - 4, Y(v), L, Y(v), "stroke=\"black\"");
    s += plot::text(L - 7, Y(v) + 4, format("%g", std::abs(v) < 1e-9 * st ? 0.0 : v), 11, "end");
  }
  s += plot::text(L + P / 2, T + P + 34, "z\u2081", 13, "middle");
  s += plot::text(18, T + P / 2, "z\u2082", 13, "middle");
  // Codes and labels.
  const double r = 3.5, font = 11, char_w = 6.7;  // DejaVu Sans at 11 px: ≈ 6.5 px a character
  std::vector<plot::Box> taken;
  for (Eigen::Index i = 0; i < m.codes.cols(); ++i)
    taken.push_back({X(m.codes(0, i)) - r, Y(m.codes(1, i)) - r, X(m.codes(0, i)) + r, Y(m.codes(1, i)) + r});
  std::string dots, labels;
  const plot::Box plot_area{L, T, L + P, T + P};
  for (Eigen::Index i = 0; i < m.codes.cols(); ++i) {
    const double x = X(m.codes(0, i)), y = Y(m.codes(1, i)), w = char_w * double(ids[std::size_t(i)].size());
    dots += "<circle cx=\"" + format("%.1f", x) + "\" cy=\"" + format("%.1f", y) + "\" r=\"" + format("%.1f", r) +
            "\" fill=\"white\" stroke=\"black\"/>\n";
    const plot::LabelPlacement at = plot::place_label(x, y, w, taken, plot_area);
    labels += plot::text(at.x, at.y, ids[std::size_t(i)], int(font), at.anchor, "stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\"");
  }
  s += labels + dots;  // dots on top: a label never hides a code
  // Colour bar.
  const double bx = L + P + 28, bw = 18;
  for (int k = 0; k < detail::cond_levels; ++k) {
    const double t = double(k) / (detail::cond_levels - 1), y0 = T + P - (k + 1) * P / detail::cond_levels;
    s += "<rect x=\"" + format("%.1f", bx) + "\" y=\"" + format("%.1f", y0) + "\" width=\"" + format("%.1f", bw) + "\" height=\"" +
         format("%.2f", P / detail::cond_levels + 0.5) + "\" fill=\"" + plot::viridis(t, 0) + "\"/>\n";
  }
  s += plot::frame(bx, T, bw, P);
  for (int e = 0; e <= int(detail::log_cond_max); ++e) {
    const double y = T + P - e / detail::log_cond_max * P;
    s += plot::line(bx + bw, y, bx + bw + 4, y, "stroke=\"black\"");
    const std::string label = e == int(detail::log_cond_max) ? "\u2265 1e" + std::to_string(e) : e == 0 ? "1" : "1e" + std::to_string(e);
    s += plot::text(bx + bw + 7, y + 4, label, 11);
  }
  s += plot::text(bx, T - 22, "cond(G)", 12);
  // Caption.
  s += plot::text(L, T + P + 56, "colour: cond(G) = \u03bb_max/\u03bb_min of G = J\u1d40J (log scale); pale: outside the convex hull "
                               "of the codes (dashed)",
                11);
  s += plot::text(L, T + P + 72, "dots: the robots' codes (ids from the CSV's first column)", 11);
  s += plot::text(L, T + P + 90, caption, 11);
  s += "</svg>\n";
  return s;
}


// "v" by the printf format f, "—" for NaN, "∞" for infinity.
inline std::string table_number(double v, const char* f = "%.3g") {
  return std::isfinite(v) ? plot::format(f, v) : std::isnan(v) ? "—" : "∞";
}

// "mean ± std" over seeds (sample std), or "mean" for one seed; "—" / "∞" when a value is not finite.
inline std::string mean_std(const std::vector<double>& v, const char* f = "%.3g") {
  for (double x : v)
    if (!std::isfinite(x)) return table_number(x, f);
  if (v.size() == 1) return table_number(v[0], f);
  return table_number(stats::mean(v), f) + " ± " + table_number(stats::sample_std(v), f);
}

// The tables of the latent study (docs/latent/tables.md and the generated block of docs/latent.md):
// `command` is how the study was run, `robots` the number of data rows, `figures` the file names of
// the latent maps, linked relative to `prefix`.
inline std::string latent_tables_md(const pipeline::LatentStudy& study, const std::string& command, int robots,
                                    const std::vector<std::string>& figures, const std::string& prefix) {
  const int R = study.options.seeds, N = robots, epochs = study.options.epochs;
  const int n2 = study.options.grid_2d, n3 = study.options.grid_3d;
  const std::string region_rule = "cells of a " + std::to_string(n2) + "² (2-D) / " + std::to_string(n3) +
                                  "³ (3-D) grid over the codes' bounding box padded by 10 % and squared, whose centre lies in the "
                                  "codes' convex hull";
  std::string t;
  t += "Generated by `" + command + "` from data/robots_screw.csv and " +
       "data/robots_dh.csv (" + std::to_string(N) + " robots); do not edit by hand. Adam lr 1e-3, batch 10, " +
       std::to_string(epochs) + " epochs. Region: " + region_rule + ". MSE: mean over all " + std::to_string(N) +
       " × 120 (screw) or × 105 (DH) values. L_iso = E[Tr G²]/E[Tr G]² (minimum 1/m: 0.5 in 2-D, 0.333 in 3-D). " +
       "‖J‖ ratio: max/min of √Tr G over the region. Codes' extent: the longest side of their bounding box (reproduce_paper "
       "searches [−15, 15]²).\n\n";
  t += "### The paper's variants, seed index k (replicate 0)\n\n"
       "Rows marked ★ are the four models of `pipeline::train_latent_models` (what reproduce_paper searches), saved in "
       "`models/`; the AE 3-D and DH AE rows are trained the same way (same seed as their IsoAE).\n\n";
  t += "| model | k | recon MSE | L_iso (codes) | L_iso (region) | cond(G) mean | cond(G) max | ‖J‖ max/min | mean Tr G (codes) | "
       "w·L_iso / MSE | region cells |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (pipeline::LatentFamily f : pipeline::latent_families)
    for (int w : {0, pipeline::paper_weight_index}) {
      const pipeline::LatentJob j{f, w, 0};
      const pipeline::LatentMetrics& m = study.find(f, w, 0);
      const bool star = w == pipeline::paper_weight_index || f == pipeline::LatentFamily::screw_2d;
      t += "| " + pipeline::model_label(j) + (star ? " ★" : "") + " | " + std::to_string(int(f)) + " | " + table_number(m.mse, "%.2e") + " | " +
           table_number(m.iso_codes) + " | " + table_number(m.iso_region) + " | " + table_number(m.cond_mean) + " | " + table_number(m.cond_max) + " | " +
           table_number(m.scale_ratio) + " | " + table_number(m.trace_codes) + " | " + (w == 0 ? "0" : table_number(j.iso_weight() * m.iso_codes / m.mse, "%.1e")) + " | " +
           std::to_string(m.region_cells) + " / " + std::to_string(m.cells) + " |\n";
    }
  if (R > 1) {
    t += "\n### Across " + std::to_string(R) + " seeds (mean ± sample std; seed index k + 3r, r = 0.." + std::to_string(R - 1) +
         ")\n\n| model | recon MSE | L_iso (codes) | L_iso (region) | cond(G) mean | cond(G) max | ‖J‖ max/min |\n"
         "|---|---:|---:|---:|---:|---:|---:|\n";
    for (pipeline::LatentFamily f : pipeline::latent_families)
      for (int w : {0, pipeline::paper_weight_index})
        t += "| " + pipeline::model_label({f, w, 0}) + " | " + mean_std(study.over_seeds(f, w, &pipeline::LatentMetrics::mse), "%.2e") + " | " +
             mean_std(study.over_seeds(f, w, &pipeline::LatentMetrics::iso_codes)) + " | " + mean_std(study.over_seeds(f, w, &pipeline::LatentMetrics::iso_region)) + " | " +
             mean_std(study.over_seeds(f, w, &pipeline::LatentMetrics::cond_mean)) + " | " + mean_std(study.over_seeds(f, w, &pipeline::LatentMetrics::cond_max)) + " | " +
             mean_std(study.over_seeds(f, w, &pipeline::LatentMetrics::scale_ratio)) + " |\n";
  }
  if (R > 1) {
    t += "\n### Per seed: recon MSE of the AE (w = 0) → the IsoAE (w = 1e-7), same seed\n\n| model |";
    for (int r = 0; r < R; ++r) t += " r = " + std::to_string(r) + " |";
    t += " IsoAE lower (one-sided sign test) |\n|---|";
    for (int r = 0; r <= R; ++r) t += "---:|";
    t += "\n";
    for (pipeline::LatentFamily f : pipeline::latent_families) {
      int lower = 0;
      t += std::string("| ") + (f == pipeline::LatentFamily::dh_2d ? "DH " : "screw ") + std::to_string(pipeline::family_latent(f)) + "-D |";
      for (int r = 0; r < R; ++r) {
        const double a = study.find(f, 0, r).mse, b = study.find(f, pipeline::paper_weight_index, r).mse;
        lower += b < a;
        t += " " + table_number(a, "%.2e") + " → " + table_number(b, "%.2e") + " |";
      }
      t += " " + std::to_string(lower) + " of " + std::to_string(R) + " (p = " + plot::format("%.3f", stats::sign_test_at_least(lower, R)) + ") |\n";
    }
  }
  t += "\n### Iso-weight sweep (screw, z = 2, " + std::to_string(R) + (R > 1 ? " seeds, mean ± std" : " seed") +
       "; every weight sees the same initialisations and batches)\n\n"
       "| w | recon MSE | L_iso (codes) | L_iso (region) | cond(G) mean | cond(G) max | ‖J‖ max/min | codes' extent | w·L_iso / MSE |\n"
       "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int w = 0; w < pipeline::num_study_weights; ++w) {
    std::vector<double> share;
    for (int r = 0; r < R; ++r) share.push_back(pipeline::latent_study_weights[w].w * study.find(pipeline::LatentFamily::screw_2d, w, r).iso_codes / study.find(pipeline::LatentFamily::screw_2d, w, r).mse);
    t += std::string("| ") + pipeline::latent_study_weights[w].label + (w == pipeline::paper_weight_index ? " (paper)" : "") + " | " +
         mean_std(study.over_seeds(pipeline::LatentFamily::screw_2d, w, &pipeline::LatentMetrics::mse), "%.2e") + " | " +
         mean_std(study.over_seeds(pipeline::LatentFamily::screw_2d, w, &pipeline::LatentMetrics::iso_codes)) + " | " +
         mean_std(study.over_seeds(pipeline::LatentFamily::screw_2d, w, &pipeline::LatentMetrics::iso_region)) + " | " +
         mean_std(study.over_seeds(pipeline::LatentFamily::screw_2d, w, &pipeline::LatentMetrics::cond_mean)) + " | " +
         mean_std(study.over_seeds(pipeline::LatentFamily::screw_2d, w, &pipeline::LatentMetrics::cond_max)) + " | " +
         mean_std(study.over_seeds(pipeline::LatentFamily::screw_2d, w, &pipeline::LatentMetrics::scale_ratio)) + " | " +
         mean_std(study.over_seeds(pipeline::LatentFamily::screw_2d, w, &pipeline::LatentMetrics::extent)) + " | " + (w == 0 ? "0" : mean_std(share, "%.1e")) + " |\n";
  }
  t += "\nGradient of the isometric term against the reconstruction's, ‖∇θ L_iso‖ / ‖∇θ MSE‖ with unit weight, whole data "
       "set as one batch (one augmentation draw): at the initial weights " +
       mean_std(study.over_seeds(pipeline::LatentFamily::screw_2d, 0, &pipeline::LatentMetrics::grad_ratio_init)) + " (screw 2-D), " +
       mean_std(study.over_seeds(pipeline::LatentFamily::screw_3d, 0, &pipeline::LatentMetrics::grad_ratio_init)) + " (screw 3-D), " +
       mean_std(study.over_seeds(pipeline::LatentFamily::dh_2d, 0, &pipeline::LatentMetrics::grad_ratio_init)) +
       " (DH 2-D); at the trained AEs (w = 0) " + mean_std(study.over_seeds(pipeline::LatentFamily::screw_2d, 0, &pipeline::LatentMetrics::grad_ratio_final)) +
       " (screw 2-D), " + mean_std(study.over_seeds(pipeline::LatentFamily::screw_3d, 0, &pipeline::LatentMetrics::grad_ratio_final)) + " (screw 3-D), " +
       mean_std(study.over_seeds(pipeline::LatentFamily::dh_2d, 0, &pipeline::LatentMetrics::grad_ratio_final)) + " (DH 2-D). The weighted term's gradient is w times this.\n";
  t += "\n### Latent maps (replicate 0)\n\n";
  for (const auto& f : figures) t += "![" + f + "](" + prefix + f + ")\n";
  return t;
}

}  // namespace lego::report
