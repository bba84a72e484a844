#pragma once
// Placing point labels on a figure so they overlap as little as possible: each label tries 8 places
// around its point (right, left, above, below, then the four diagonals) and takes the first that
// overlaps no box taken so far and stays inside the plot, else the one that overlaps least.
#include <algorithm>
#include <limits>
#include <vector>

namespace lego::plot {

// An axis-aligned box in pixels (x0 ≤ x1, y0 ≤ y1).
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double area() const { return (x1 - x0) * (y1 - y0); }
  double overlap(const Box& o) const {
    return std::max(0.0, std::min(x1, o.x1) - std::max(x0, o.x0)) * std::max(0.0, std::min(y1, o.y1) - std::max(y0, o.y0));
  }
};

// Where a label's text goes: its anchor point and text-anchor, and the box it covers.
struct LabelPlacement {
  double x = 0, y = 0;
  const char* anchor = "start";
  Box box;
};

// The place for a label `width` px wide (11 px text) at the point (x, y), given the boxes already
// `taken` (points and earlier labels) and the plot area; the chosen box is appended to `taken`.
inline LabelPlacement place_label(double x, double y, double width, std::vector<Box>& taken, const Box& plot) {
  const double w = width;
  const LabelPlacement candidates[] = {
      {x + 6, y + 4, "start", {x + 6, y - 5, x + 6 + w, y + 6}},
      {x - 6, y + 4, "end", {x - 6 - w, y - 5, x - 6, y + 6}},
      {x, y - 7, "middle", {x - w / 2, y - 16, x + w / 2, y - 5}},
      {x, y + 15, "middle", {x - w / 2, y + 5, x + w / 2, y + 16}},
      {x + 4, y - 6, "start", {x + 4, y - 15, x + 4 + w, y - 4}},
      {x + 4, y + 14, "start", {x + 4, y + 4, x + 4 + w, y + 15}},
      {x - 4, y - 6, "end", {x - 4 - w, y - 15, x - 4, y - 4}},
      {x - 4, y + 14, "end", {x - 4 - w, y + 4, x - 4, y + 15}},
  };
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k) {
    const Box& b = candidates[k].box;
    double cost = 0;
    for (const Box& t : taken) cost += b.overlap(t);
    cost += b.area() - b.overlap(plot);  // outside the plot counts as overlap
    if (cost < best_cost - 1e-9) best = k, best_cost = cost;
  }
  taken.push_back(candidates[best].box);
  return candidates[best];
}

}  // namespace lego::plot
