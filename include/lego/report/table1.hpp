#pragma once
// Table I of the paper from the runs of run_experiments(): per method and motion set the mean ± sample
// std of the best-within-budget J over the seeds, the one-sided Mann–Whitney p that Screw + IsoAE is
// lower, and the paper's reported numbers beside ours; as CSV (table1.csv) and Markdown (table1.md),
// with the relative reductions of ours against the Baseline and DH + IsoAE.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "lego/core/number.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/protocol.hpp"
#include "lego/plot/svg.hpp"
#include "lego/stats/rank_tests.hpp"
#include "lego/stats/summary.hpp"

namespace lego::report {

// The texts of Table I.
struct Table1 {
  std::string csv;         // method,motion,mean,std,p_vs_ours,min,median,max,runs,failed_runs,paper_mean,paper_std
  std::string markdown;    // the table, one row per method, the paper's numbers in brackets
  std::string reductions;  // 1 − ours / theirs against baseline and dh_isoae, ours and the paper's
  std::string note;        // what the numbers are (runs, budget, acceptance rule, test)
};

namespace detail {
// The finite values of v as double (a run that scored nothing is +∞: reported as failed, not averaged).
template <class S>
std::vector<double> finite_values(const std::vector<S>& v) {
  std::vector<double> f;
  for (S x : v)
    if (std::isfinite(x)) f.push_back(double(x));
  return f;
}
// A p-value: 3 significant digits, scientific below 1e-3.
inline std::string p_value(double p) { return p < 1e-3 ? plot::format("%.2e", p) : plot::format("%.3f", p); }
}  // namespace detail

// Table I of `cells` for `methods` × `set_names` (in that order), with the paper's numbers `paper`
// (pipeline::load_paper_table1; methods it lacks get none) and the name of the VOO acceptance rule.
template <class S>
Table1 table1(const std::vector<pipeline::CellTpl<S>>& cells, const std::vector<pipeline::Method>& methods,
                     const std::vector<std::string>& set_names,
                     const std::map<std::string, std::map<std::string, pipeline::ReportedCell>>& paper, int runs,
                     const std::string& acceptance) {
  using pipeline::Method;
  Table1 t;
  t.csv = "method,motion,mean,std,p_vs_ours,min,median,max,runs,failed_runs,paper_mean,paper_std\n";
  t.markdown = "| method | Wave (141_16) | Dance (18_15) | Swimming (79_02) | Motion set |\n|---|---|---|---|---|\n";
  std::map<std::string, std::map<std::string, stats::Summary>> summary;
  for (Method m : methods) {
    const std::string id = pipeline::method_name(m);
    const auto reported = paper.find(id);
    std::string row = std::string("| ") + pipeline::method_label(m);
    for (const std::string& set : set_names) {
      const pipeline::CellTpl<S>* c = pipeline::find_cell(cells, m, set);
      require(c != nullptr, "table1: no runs of a listed method on a listed motion set");
      const std::vector<double> v = detail::finite_values(c->bests());
      const int failed = int(c->runs.size() - v.size());
      stats::Summary q;
      if (!v.empty()) q = stats::summarize(v);
      summary[id][set] = q;
      std::string p, pcell;
      const pipeline::CellTpl<S>* ours = pipeline::find_cell(cells, Method::screw_isoae, set);
      if (ours && m != Method::screw_isoae && !v.empty() && !detail::finite_values(ours->bests()).empty()) {
        // lego_plus is tested the other way round: that it is lower than Screw + IsoAE.
        const std::vector<double> o = detail::finite_values(ours->bests());
        const stats::MannWhitney test = m == Method::lego_plus ? stats::mann_whitney_less(v, o) : stats::mann_whitney_less(o, v);
        p = format_number(test.p);
        pcell = " (p = " + detail::p_value(test.p) + ")";
      }
      const pipeline::ReportedCell* r = nullptr;
      if (reported != paper.end() && reported->second.count(set)) r = &reported->second.at(set);
      t.csv += id + "," + set + "," + (v.empty() ? "nan" : format_number(q.mean)) + "," + (v.empty() ? "nan" : format_number(q.std)) +
               "," + p + "," + format_number(q.min) + "," + format_number(q.median) + "," + format_number(q.max) + "," +
               std::to_string(c->runs.size()) + "," + std::to_string(failed) + "," +
               (r ? format_number(r->mean) + "," + format_number(r->std) : ",") + "\n";
      row += " | " + (v.empty() ? std::string("—") : plot::format("%.1f", q.mean) + " ± " + plot::format("%.1f", q.std)) + pcell;
      if (r) row += " [paper " + plot::format("%.1f", r->mean) + " ± " + plot::format("%.1f", r->std) + "]";
      if (failed) row += " (" + std::to_string(failed) + " runs failed)";
    }
    t.markdown += row + " |\n";
  }
  t.reductions = "\n| reduction of Screw + IsoAE | Wave | Dance | Swimming | Motion set |\n|---|---|---|---|---|\n";
  for (const char* other : {"baseline", "dh_isoae"}) {
    if (!summary.count(other) || !summary.count("screw_isoae") || !paper.count(other) || !paper.count("screw_isoae")) continue;
    std::string row = std::string("| vs ") + other + " (ours; paper)";
    for (const std::string& set : set_names) {
      const double a = summary["screw_isoae"][set].mean, b = summary[other][set].mean;
      const double pa = paper.at("screw_isoae").at(set).mean, pb = paper.at(other).at(set).mean;
      row += " | " + plot::format("%.1f", 100 * (1 - a / b)) + " %; " + plot::format("%.1f", 100 * (1 - pa / pb)) + " %";
    }
    t.reductions += row + " |\n";
  }
  if (summary.count("lego_plus") && summary.count("screw_isoae")) {
    std::string row = "| lego_plus below Screw + IsoAE (ours)";
    for (const std::string& set : set_names)
      row += " | " + plot::format("%.1f", 100 * (1 - summary["lego_plus"][set].mean / summary["screw_isoae"][set].mean)) + " %";
    t.reductions += row + " |\n";
  }
  t.note = "Best-within-budget J = PA-MPJPE [mm] + 3.5 N_tot over " + std::to_string(runs) +
           " runs (mean ± sample std), 46 VOO evaluations each (" + acceptance +
           "); p: one-sided Mann–Whitney U that Screw + IsoAE is lower (for lego_plus: that lego_plus is lower; its search: "
           "docs/search.md). Paper's numbers in brackets.\n\n";
  return t;
}

}  // namespace lego::report
