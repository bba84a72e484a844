#pragma once
// The per-run files of an experiment (reproduce_paper): runs.csv, every run's best-so-far J after each
// evaluation (docs/search.md's curves and tests are computed from it), and best_designs.csv, every
// run's best design scored again with self-collision checked (pipeline::rescore_best_designs;
// docs/feasibility.md's tables).
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "lego/pipeline/experiments.hpp"
#include "lego/plot/svg.hpp"

namespace lego::report {

// method,motion,run,seed,best,e1…en: one row per run, best-so-far after each evaluation (%.17g).
template <class S>
std::string runs_csv(const std::vector<pipeline::CellTpl<S>>& cells) {
  Eigen::Index n = 0;
  for (const auto& c : cells)
    for (const auto& r : c.runs) n = std::max(n, r.best_so_far.size());
  std::string csv = "method,motion,run,seed,best";
  for (Eigen::Index i = 1; i <= n; ++i) csv += ",e" + std::to_string(i);
  csv += "\n";
  for (const auto& c : cells)
    for (std::size_t k = 0; k < c.runs.size(); ++k) {
      const auto& r = c.runs[k];
      csv += std::string(pipeline::method_name(c.method)) + "," + c.motion + "," + std::to_string(k) + "," + std::to_string(r.seed) +
             "," + plot::format("%.17g", double(r.best));
      for (Eigen::Index i = 0; i < n; ++i) csv += "," + (i < r.best_so_far.size() ? plot::format("%.17g", double(r.best_so_far(i))) : std::string());
      csv += "\n";
    }
  return csv;
}

// method,motion,run,J,pa_mpjpe_sum_mm,n_tot,collision_percent,min_clearance_base_to_neck,peak_torque_Nm,peak_torque_ratio: one row per
// run of `cells` from its rescored best design `scores` (rescore_best_designs); a run that scored
// nothing has J inf and empty parts.
template <class S>
std::string best_designs_csv(const std::vector<pipeline::CellTpl<S>>& cells,
                             const std::vector<std::vector<pipeline::ObjectiveValueTpl<S>>>& scores) {
  require(scores.size() == cells.size(), "best_designs_csv: one score list per cell expected");
  std::string csv = "method,motion,run,J,pa_mpjpe_sum_mm,n_tot,collision_percent,min_clearance_base_to_neck,peak_torque_Nm,peak_torque_ratio\n";
  for (std::size_t c = 0; c < cells.size(); ++c) {
    require(scores[c].size() == cells[c].runs.size(), "best_designs_csv: one score per run expected");
    for (std::size_t k = 0; k < cells[c].runs.size(); ++k) {
      const auto& J = scores[c][k];
      csv += std::string(pipeline::method_name(cells[c].method)) + "," + cells[c].motion + "," + std::to_string(k) + ",";
      if (!J.ok()) {
        csv += "inf,,,,,,\n";
        continue;
      }
      double clearance = std::numeric_limits<double>::infinity();
      for (const auto& m : J.motions) clearance = std::min(clearance, double(m.min_clearance));
      csv += plot::format("%.17g", double(J.value)) + "," + plot::format("%.17g", double(J.pa_mpjpe_sum_mm)) + "," +
             std::to_string(J.n_tot) + "," + plot::format("%.17g", double(J.collision_percent)) + "," +
             plot::format("%.17g", clearance) + "," + plot::format("%.17g", double(J.peak_torque)) + "," +
             plot::format("%.17g", double(J.peak_torque_ratio)) + "\n";
    }
  }
  return csv;
}

}  // namespace lego::report
