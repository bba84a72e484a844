#pragma once
// report.md of the main job (reproduce_paper): how it was run, Table I, the figures, where the codes
// lie in the searched box, the best designs, training, stage times and what differs from the paper.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/plot/svg.hpp"
#include "lego/report/table1.hpp"
#include "lego/stats/summary.hpp"

namespace lego::report {

// What the report says, gathered by the main job.
struct PaperReport {
  std::string command;        // the command line, without the program's directory
  std::string motions_from;   // where the motions were read
  int epochs = 0;
  double iso_weight = 0;
  std::uint64_t training_seed = 0;
  Table1 table;
  std::vector<double> oracle;  // J at uniform samples of the screw IsoAE box (Fig. 3's inset); +∞ = failed
  std::string strip;           // N_tot along Fig. 4's interpolation strip, comma separated
  Eigen::MatrixXd codes;       // 2 × N: the robots' codes in the screw IsoAE latent space
  std::string best_designs;    // the rows of the best-designs table
  std::vector<double> final_mse;  // screw IsoAE, screw AE, screw IsoAE 3-D, DH IsoAE
  std::string stages;          // the rows of the stage-time table, total included
};

// The Markdown of report.md.
inline std::string paper_report_md(const PaperReport& r) {
  using plot::format;
  std::vector<double> oracle;
  for (double v : r.oracle)
    if (std::isfinite(v)) oracle.push_back(v);
  std::string s = "# reproduce_paper report\n\nCommand: `" + r.command + "`; motions from " + r.motions_from +
                  "; latent models: 4 autoencoders, " + std::to_string(r.epochs) + " epochs, Adam 1e-3, batch 10, iso weight " +
                  format("%g", r.iso_weight) + ", training seed " + std::to_string(r.training_seed) + "; master seed 123456789.\n\n";
  s += "## Table I\n\n" + r.table.note + r.table.markdown + r.table.reductions + "\n";
  s += "## Figures\n\n- ![Fig. 3](convergence_dance.svg) `convergence_dance.svg`: mean best-so-far J on Dance, IQR (thick) and "
       "min–max (thin) bars; inset: J at " + std::to_string(r.oracle.size()) + " uniform samples of the screw IsoAE box [−15, 15]², mean " +
       (oracle.empty() ? std::string("—") : format("%.1f", stats::mean(oracle))) + " (" + std::to_string(r.oracle.size() - oracle.size()) +
       " failed).\n";
  s += "- ![Fig. 4](latent_map.svg) `latent_map.svg`: the 29 robots' codes, k-means (k = 5), best designs starred; strip N_tot along "
       "rby1 → best swim: " + r.strip + ".\n\n";
  if (r.codes.rows() == 2 && r.codes.cols() > 0) {
    const Eigen::Vector2d lo = r.codes.rowwise().minCoeff(), hi = r.codes.rowwise().maxCoeff();
    s += "Where the codes lie: z₁ ∈ [" + format("%.2f", lo.x()) + ", " + format("%.2f", hi.x()) + "], z₂ ∈ [" + format("%.2f", lo.y()) +
         ", " + format("%.2f", hi.y()) + "] — the search box is [−15, 15]², so " +
         format("%.1f", 100 * (hi.x() - lo.x()) * (hi.y() - lo.y()) / 900.0) + " % of its area is spanned by the data's bounding box.\n\n";
  }
  s += "## Best designs (Screw + IsoAE, lowest J over the runs)\n\n| motion | z | N_tot | Σ PA-MPJPE (mm) | J | mm per model unit in the "
       "MJCF |\n|---|---|---|---|---|---|\n" + r.best_designs +
       "\nFiles: `best_<motion>.xml` (MJCF, base-to-neck 124 mm), `best_<motion>.html` (retargeted motion viewer).\n\n";
  if (r.final_mse.size() == 4)
    s += "## Training\n\nFinal reconstruction MSE: screw IsoAE " + format("%.2e", r.final_mse[0]) + ", screw AE " +
         format("%.2e", r.final_mse[1]) + ", screw IsoAE 3-D " + format("%.2e", r.final_mse[2]) + ", DH IsoAE " +
         format("%.2e", r.final_mse[3]) + ".\n\n";
  s += "## Stage times (wall)\n\n| stage | s |\n|---|---:|\n" + r.stages + "\n";
  s += "## What differs from the paper\n\n"
       "- Data: 29 curated robots (the paper has 30), our curation and A-poses (docs/curation.md).\n"
       "- Retargeter: ours (scaled-direction targets, DLS IK, docs/retargeting.md), not the authors' code; absolute J differ.\n"
       "- The paper's VOO radius rule compares a distance with a squared distance; in 120-D the first uniform candidate is "
       "accepted, so the Baseline is close to random search (`--acceptance exact` runs Kim et al.'s test).\n"
       "- Analysis of every claim: docs/reproduction.md.\n";
  return s;
}

}  // namespace lego::report
