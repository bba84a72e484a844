// Compiled instances (pipeline/protocol.hpp) in double, once for the programs of this project's build:
// the report writers (MJCF, URDF, viewer, design reports, Pareto plots), curation and CMA-ES.
// LEGO_COMPILED_INSTANCES is defined here too, so that this file takes the other groups' from their
// own files (an explicit instantiation may follow its extern declaration).
#define LEGO_COMPILED_INSTANCES
#include "lego/design/auto_curate.hpp"
#include "lego/design/joint_ranges.hpp"
#include "lego/opt/cmaes.hpp"
#include "lego/report/design_mjcf.hpp"
#include "lego/report/design_report.hpp"
#include "lego/report/design_urdf.hpp"
#include "lego/report/pareto_svg.hpp"
#include "lego/report/viewer_html.hpp"

namespace lego {
LEGO_DESIGN_MJCF_INSTANCES()
LEGO_DESIGN_URDF_INSTANCES()
LEGO_VIEWER_HTML_INSTANCES()
LEGO_DESIGN_REPORT_INSTANCES()
LEGO_PARETO_SVG_INSTANCES()
LEGO_JOINT_RANGES_INSTANCES()
LEGO_AUTO_CURATE_INSTANCES()
LEGO_CMAES_INSTANCES()
}  // namespace lego
