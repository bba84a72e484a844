#pragma once
// The LEGO paper's pipeline (ICRA 2026), on top of the generic toolkit <lego/lego.hpp>: the
// anatomical taxonomy and the screw / DH design features (design), motion retargeting (retarget),
// the objective, latent models and experiments (pipeline), and what they write: tables, figures,
// viewer pages, MJCF of designs (report). Every function is a template on the scalar, so including
// this header compiles nothing until a program calls it.

#include "lego/lego.hpp"

#include "lego/design/apose.hpp"
#include "lego/design/auto_curate.hpp"
#include "lego/design/curation.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/dh_features.hpp"
#include "lego/design/joint_ranges.hpp"
#include "lego/design/link_volumes.hpp"
#include "lego/design/mirror.hpp"
#include "lego/design/projection.hpp"
#include "lego/design/robot_limits.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/design/torque_budgets.hpp"

#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"
#include "lego/retarget/skeleton.hpp"
#include "lego/retarget/targets.hpp"

#include "lego/pipeline/design_robot.hpp"
#include "lego/pipeline/design_study.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/latent_analysis.hpp"
#include "lego/pipeline/latent_models.hpp"
#include "lego/pipeline/latent_study.hpp"
#include "lego/pipeline/motion_file.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/pipeline/protocol.hpp"
#include "lego/pipeline/retarget_design.hpp"
#include "lego/pipeline/user_motion.hpp"

#include "lego/report/design_mjcf.hpp"
#include "lego/report/design_report.hpp"
#include "lego/report/design_robot_files.hpp"
#include "lego/report/design_urdf.hpp"
#include "lego/report/figures.hpp"
#include "lego/report/latent_report.hpp"
#include "lego/report/paper_report.hpp"
#include "lego/report/pareto_svg.hpp"
#include "lego/report/robot_gallery.hpp"
#include "lego/report/run_files.hpp"
#include "lego/report/table1.hpp"
#include "lego/report/viewer_html.hpp"
