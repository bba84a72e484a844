#pragma once
// The files design_robot writes (docs/design_robot.md): best.xml (MJCF), best.urdf, viewer.html,
// convergence.svg, pareto.svg, evaluations.csv and report.md, from a pipeline::DesignRobotResult.
// None holds a time or a thread count, so the same options give the same bytes however the study
// was run (threads, MPI ranks, the command or the Python module).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "lego/io/write_file.hpp"
#include "lego/pipeline/design_robot.hpp"
#include "lego/plot/svg.hpp"
#include "lego/report/design_mjcf.hpp"
#include "lego/report/design_report.hpp"
#include "lego/report/design_urdf.hpp"
#include "lego/report/figures.hpp"
#include "lego/report/pareto_svg.hpp"
#include "lego/report/viewer_html.hpp"

namespace lego::report {

// The file names, in the order design_robot_files gives them.
inline const std::vector<std::string>& design_robot_file_names() {
  static const std::vector<std::string> names = {"best.xml",        "best.urdf",  "viewer.html", "convergence.svg",
                                                 "pareto.svg",      "evaluations.csv", "report.md"};
  return names;
}

// Every file of `r` as (name, text), in design_robot_file_names() order.
template <class S>
std::vector<std::pair<std::string, std::string>> design_robot_files(const pipeline::DesignRobotResultTpl<S>& r) {
  const auto& o = r.options;
  const kinematics::ModelTpl<S>& model = r.best.model;
  const double scale = double(r.metres_per_unit);
  std::vector<std::string> names;
  for (const auto& u : r.motions) names.push_back(u.name);
  std::string title = "design_robot: ";
  for (std::size_t m = 0; m < names.size(); ++m) title += (m ? ", " : "") + names[m];
  const auto human = r.human();
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("best.xml", design_mjcf(model, "best", scale));
  files.emplace_back("best.urdf", design_urdf(model, "best", scale));
  files.emplace_back("viewer.html", viewer_html(model, retarget::concatenate(human), retarget::concatenate(r.retargeted),
                                                title + " (N_tot = " + std::to_string(r.best.n_tot) + ", J = " +
                                                    plot::format("%.1f", double(r.J.value)) + ")"));
  std::vector<ConvergenceSeries> series{{std::string(pipeline::method_label(r.space)) + ", " + o.method, {}}};
  for (const auto& run : r.study.runs) series.front().runs.push_back(run.best_so_far);
  files.emplace_back("convergence.svg",
                     convergence_svg(series, {}, title + ": mean best-so-far J over " + std::to_string(o.seeds) + " seeds"));
  files.emplace_back("pareto.svg", study_pareto_svg(r.study, r.objective.collisions, r.objective.torques, title + ": evaluated designs"));
  files.emplace_back("evaluations.csv", evaluations_csv(r.study, names));
  DesignReportTpl<S> rep;
  rep.command = o.command;
  rep.motions = r.motions;
  rep.weights = r.objective.weights;
  rep.space = pipeline::method_label(r.space);
  rep.search = o.method == "lego_plus" ? "lego_plus (CMA-ES in the codes' box)" : o.method == "cmaes" ? "CMA-ES over the paper's box" : "VOO over the paper's box";
  rep.study = &r.study;
  rep.robot = &model;
  rep.metres_per_unit = scale;
  rep.files = design_robot_file_names();
  files.emplace_back("report.md", design_report_md(rep));
  return files;
}

// Writes every file of `r` into `dir` (created with its parents); returns their paths. Throws
// lego::Error naming a file that cannot be written.
template <class S>
std::vector<std::string> write_design_robot_files(const pipeline::DesignRobotResultTpl<S>& r, const std::filesystem::path& dir) {
  std::vector<std::string> paths;
  for (const auto& [name, text] : design_robot_files(r)) {
    io::write_file(dir / name, text);
    paths.push_back((dir / name).string());
  }
  return paths;
}

}  // namespace lego::report
