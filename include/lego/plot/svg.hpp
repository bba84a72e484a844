#pragma once
// The few SVG primitives lego's figures are drawn with: escaped text, lines, "nice" tick steps and a
// categorical palette. Coordinates are pixels, written with printf formats ("%.1f"), so a figure's
// text is a pure function of its numbers (the C locale's decimal point; lego never calls setlocale).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace lego::plot {

// v formatted by the printf conversion `format` ("%.1f", "%g", ...).
inline std::string format(const char* printf_format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, printf_format, v);
  return b;
}

// s with &, <, > and " escaped (for text content and double-quoted attribute values).
inline std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// The opening <svg> element (white background) of a width × height figure.
inline std::string begin_svg(double width, double height) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + format("%.0f", width) + "\" height=\"" + format("%.0f", height) +
         "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

// A <text> at (x, y), `size` px, anchored start / middle / end, with extra attributes.
inline std::string text(double x, double y, const std::string& s, int size = 12, const char* anchor = "start",
                        const char* extra = "") {
  return "<text x=\"" + format("%.1f", x) + "\" y=\"" + format("%.1f", y) + "\" font-size=\"" + std::to_string(size) +
         "\" text-anchor=\"" + anchor + "\" " + extra + ">" + escape(s) + "</text>\n";
}

// A <line> from (x1, y1) to (x2, y2) with the given style attributes.
inline std::string line(double x1, double y1, double x2, double y2, const std::string& style) {
  return "<line x1=\"" + format("%.1f", x1) + "\" y1=\"" + format("%.1f", y1) + "\" x2=\"" + format("%.1f", x2) + "\" y2=\"" +
         format("%.1f", y2) + "\" " + style + "/>\n";
}

// An unfilled <rect> outline.
inline std::string frame(double x, double y, double width, double height, const char* stroke = "black") {
  return "<rect x=\"" + format("%.1f", x) + "\" y=\"" + format("%.1f", y) + "\" width=\"" + format("%.1f", width) +
         "\" height=\"" + format("%.1f", height) + "\" fill=\"none\" stroke=\"" + stroke + "\"/>\n";
}

// A tick step of 1, 2 or 5 times a power of ten giving about `target` ticks over `span` (> 0).
inline double tick_step(double span, int target = 6) {
  const double raw = span / target, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

// Colour i of a categorical palette of 8 (matplotlib's tab10 order, repeating).
inline const char* palette(int i) {
  static const char* c[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return c[((i % 8) + 8) % 8];
}

// A perceptually ordered colour at t ∈ [0, 1] (clamped): matplotlib's viridis, approximated linearly
// between 9 anchor colours (its two ends exact), mixed with white by `pale` ∈ [0, 1] (0: the colour
// itself, 1: white), as "#rrggbb".
inline std::string viridis(double t, double pale = 0) {
  static const double c[9][3] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},  {49, 104, 142}, {38, 130, 142},
                                 {31, 158, 137}, {53, 183, 121}, {110, 206, 88}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 8;
  const int i = std::min(7, int(t));
  const double f = t - i;
  int rgb[3];
  for (int k = 0; k < 3; ++k) {
    const double v = (1 - f) * c[i][k] + f * c[i + 1][k];
    rgb[k] = int(std::lround(v + pale * (255 - v)));
  }
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return b;
}

}  // namespace lego::plot
