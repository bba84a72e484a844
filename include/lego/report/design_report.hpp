#pragma once
// What a design study writes besides the robot files: evaluations.csv (every evaluated design with
// every term of its J) and report.md (how the motions were read, how the space was searched, the
// best design and its joints, the seeds' bests). Neither holds a time or a thread count, so a study
// writes the same bytes however it was run (docs/design_robot.md).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lego/core/number.hpp"
#include "lego/core/scalar.hpp"
#include "lego/kinematics/model.hpp"
#include "lego/pipeline/design_study.hpp"
#include "lego/pipeline/user_motion.hpp"
#include "lego/plot/svg.hpp"
#include "lego/report/pareto_svg.hpp"
#include "lego/stats/summary.hpp"

namespace lego::report {

// Column names of the motions: their names, made unique by a suffix _2, _3 … when repeated.
inline std::vector<std::string> unique_names(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& n : names) {
    std::string u = n;
    for (int k = 2; std::find(out.begin(), out.end(), u) != out.end(); ++k) u = n + "_" + std::to_string(k);
    out.push_back(u);
  }
  return out;
}

// seed,index,J, the point z1..zd, then J's terms: pa_mpjpe_sum_mm (weighted), n_tot, collision_percent
// peak_torque_Nm and peak_torque_ratio (weighted sums; 0 when not scored), per motion its PA-MPJPE,
// MPJPE and IK frames that did not converge, and the failure (empty when scored). One line per
// evaluation, run by run; numbers at 17 significant digits (they read back exactly).
template <class S>
std::string evaluations_csv(const pipeline::DesignStudyTpl<S>& study, const std::vector<std::string>& motion_names) {
  const std::vector<std::string> names = unique_names(motion_names);
  const Eigen::Index d = study.box.dim();
  std::string csv = "seed,index,J";
  for (Eigen::Index i = 1; i <= d; ++i) csv += ",z" + std::to_string(i);
  csv += ",pa_mpjpe_sum_mm,n_tot,collision_percent,peak_torque_Nm,peak_torque_ratio";
  for (const auto& n : names) csv += "," + n + "_pa_mpjpe_mm," + n + "_mpjpe_mm," + n + "_ik_not_converged";
  csv += ",failure\n";
  auto num = [](double v) { return plot::format("%.17g", v); };
  for (const auto& e : study.evaluations) {
    csv += std::to_string(study.runs[std::size_t(e.run)].seed) + "," + std::to_string(e.index) + "," + num(double(e.J.value));
    for (Eigen::Index i = 0; i < d; ++i) csv += "," + num(double(e.z(i)));
    csv += "," + num(double(e.J.pa_mpjpe_sum_mm)) + "," + std::to_string(e.J.n_tot) + "," + num(double(e.J.collision_percent)) + "," +
           num(double(e.J.peak_torque)) + "," + num(double(e.J.peak_torque_ratio));
    for (std::size_t m = 0; m < names.size(); ++m) {
      if (m < e.J.motions.size()) {
        const auto& s = e.J.motions[m];
        csv += "," + num(double(s.pa_mpjpe_mm)) + "," + num(double(s.mpjpe_mm)) + "," + std::to_string(s.ik.not_converged());
      } else {
        csv += ",,,";
      }
    }
    std::string why = e.J.failure;
    for (char& c : why)
      if (c == ',' || c == '\n' || c == '"') c = ' ';
    csv += "," + why + "\n";
  }
  return csv;
}

// Everything report.md says, gathered by the caller.
// The Pareto front of a study's evaluated designs (pipeline::study_terms: Σ PA-MPJPE, N_tot, and C
// and T when scored), drawn as Σ PA-MPJPE against N_tot, or against the peak torque when torques were
// scored; the best design by J ringed.
template <class S>
std::string study_pareto_svg(const pipeline::DesignStudyTpl<S>& study, bool collisions, bool torques, const std::string& title) {
  std::vector<std::string> labels;
  const MatrixX<S> terms = pipeline::study_terms(study, collisions, torques, &labels);
  const auto* best = study.best();
  const Eigen::Index chosen = best ? Eigen::Index(best - study.evaluations.data()) : -1;
  return pareto_svg(terms.template cast<double>(), labels, 0, torques ? int(terms.rows()) - 1 : 1, chosen, title);
}

template <class S>
struct DesignReportTpl {
  std::string command;                                  // the command line
  std::vector<pipeline::UserMotionTpl<S>> motions;      // as read
  std::vector<S> weights;                               // per motion
  std::string space, search;                            // e.g. "Screw + IsoAE (2-D)", "CMA-ES in the codes' box"
  const pipeline::DesignStudyTpl<S>* study = nullptr;
  const kinematics::ModelTpl<S>* robot = nullptr;       // the best design as decoded
  double metres_per_unit = 1;                           // the robot files' scale of it
  std::vector<std::string> files;                       // written next to report.md
};
using DesignReport = DesignReportTpl<double>;

template <class S>
std::string design_report_md(const DesignReportTpl<S>& r) {
  using plot::format;
  require(r.study && r.robot, "design_report_md: no study or robot");
  const pipeline::DesignStudyTpl<S>& st = *r.study;
  std::string md = "# design_robot report\n\n```\n" + r.command + "\n```\n\n## Motions\n\n";
  md += "| motion | file | skeleton | units (m per unit) | file fps | frames scored | T-pose dropped | weight |\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t m = 0; m < r.motions.size(); ++m) {
    const auto& u = r.motions[m];
    md += "| " + u.name + " | `" + u.source + "` | " + u.skeleton + " | " + u.units +
          (u.units == "embedded" ? "" : " (" + format_number(u.metres_per_unit) + ")") + " | " + format("%.4g", u.file_fps) +
          (u.resampled ? " → " + format("%.4g", 1.0 / double(u.motion.frame_time)) : "") + " | " + std::to_string(u.motion.num_frames()) +
          " | " + (u.motion.tpose_dropped ? "yes" : "no") + " | " + format_number(double(r.weights[m])) + " |\n";
  }
  std::vector<double> bests;
  for (const auto& run : st.runs) bests.push_back(double(run.best));
  md += "\n## Search\n\n" + r.space + ", " + r.search + ": box [" ;
  for (Eigen::Index i = 0; i < st.box.dim() && i < 4; ++i)
    md += (i ? ", " : "") + format("%.3g", double(st.box.lower()(i))) + ".." + format("%.3g", double(st.box.upper()(i)));
  md += st.box.dim() > 4 ? ", …]" : "]";
  md += "; " + std::to_string(st.runs.size()) + " seeds × " +
        std::to_string(st.runs.empty() ? 0 : st.runs.front().best_so_far.size()) + " evaluations. J = Σ weight × PA-MPJPE [mm] + 3.5 × N_tot.\n\n";
  md += "| seed | best J | failed evaluations |\n|---|---|---|\n";
  for (const auto& run : st.runs)
    md += "| " + std::to_string(run.seed) + " | " + format("%.2f", double(run.best)) + " | " + std::to_string(run.failures) + " |\n";
  md += "\nBest J over the seeds: mean ± std " + format("%.1f", stats::mean(bests)) + " ± " + format("%.1f", bests.size() > 1 ? stats::sample_std(bests) : 0.0) +
        " (the statistic of Table I, docs/reproduction.md).\n";
  const auto* best = st.best();
  md += "\n## Best design\n\n";
  if (!best) return md + "No design could be scored.\n";
  std::string z;
  for (Eigen::Index i = 0; i < best->z.size() && i < 8; ++i) z += (i ? ", " : "") + format("%.4f", double(best->z(i)));
  md += "Seed " + std::to_string(st.runs[std::size_t(best->run)].seed) + ", evaluation " + std::to_string(best->index) + ": J = " +
        format("%.2f", double(best->J.value)) + ", N_tot = " + std::to_string(best->J.n_tot) + ", z = (" + z +
        (best->z.size() > 8 ? ", …" : "") + ").\n\n| motion | PA-MPJPE (mm) | IK frames not converged |\n|---|---|---|\n";
  for (std::size_t m = 0; m < best->J.motions.size(); ++m) {
    const auto& s = best->J.motions[m];
    md += "| " + r.motions[m].name + " | " + format("%.2f", double(s.pa_mpjpe_mm)) + " | " + std::to_string(s.ik.not_converged()) +
          " / " + std::to_string(s.frames) + " |\n";
  }
  md += "\n## The robot\n\nBase-to-neck scale " + format("%.4g", r.metres_per_unit) +
        " m per design unit; bodies in world orientation at the A-pose (q = 0).\n\n"
        "| joint | parent | axis | anchor (m) | range (deg) |\n|---|---|---|---|---|\n";
  const auto& model = *r.robot;
  for (int j = 0; j < model.num_joints(); ++j) {
    const auto& J = model.joint(j);
    const auto v3 = [&](const Vector3<S>& v) { return format("%.3f", double(v.x())) + ", " + format("%.3f", double(v.y())) + ", " + format("%.3f", double(v.z())); };
    md += "| " + J.name + " | " + (J.parent < 0 ? std::string("base") : model.joint(J.parent).name) + " | " + v3(J.axis) + " | " +
          v3(Vector3<S>(S(r.metres_per_unit) * J.anchor)) + " | " +
          (J.limited ? format("%.0f", rad2deg(double(J.lower))) + " .. " + format("%.0f", rad2deg(double(J.upper))) : std::string("unlimited")) +
          " |\n";
  }
  md += "\n## Files\n\n";
  for (const auto& f : r.files) md += "- `" + f + "`\n";
  return md;
}

}  // namespace lego::report

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_DESIGN_REPORT_INSTANCES(prefix) prefix template std::string report::evaluations_csv(const pipeline::DesignStudyTpl<double>&, const std::vector<std::string>&); prefix template std::string report::design_report_md(const report::DesignReportTpl<double>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_DESIGN_REPORT_INSTANCES(extern)
}  // namespace lego
#endif
