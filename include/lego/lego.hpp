#pragma once
// lego: the umbrella header. Includes every public module; the lower floor (core, lie, kinematics,
// nn, opt, metrics, io) first, then the design pipeline built on it (design, retarget, pipeline).

#include "lego/core/error.hpp"
#include "lego/core/parallel.hpp"
#include "lego/core/rng.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/sincos.hpp"

#include "lego/core/types.hpp"
#include "lego/lie/screw.hpp"
#include "lego/lie/se3.hpp"
#include "lego/lie/so3.hpp"

#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/ik.hpp"
#include "lego/kinematics/model.hpp"

#include "lego/nn/adam.hpp"
#include "lego/nn/autoencoder.hpp"
#include "lego/nn/isometric.hpp"
#include "lego/nn/mlp.hpp"

#include "lego/opt/batch_evaluate.hpp"
#include "lego/opt/box.hpp"
#include "lego/opt/voo.hpp"

#include "lego/metrics/mpjpe.hpp"
#include "lego/metrics/procrustes.hpp"

#include "lego/io/bvh.hpp"
#include "lego/io/bvh_fk.hpp"
#include "lego/io/load_robot.hpp"
#include "lego/io/mjcf.hpp"
#include "lego/core/number.hpp"
#include "lego/io/robot.hpp"
#include "lego/io/urdf.hpp"
#include "lego/io/xml.hpp"

#include "lego/design/apose.hpp"
#include "lego/design/auto_curate.hpp"
#include "lego/design/curation.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/dh_features.hpp"
#include "lego/design/mirror.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/design/taxonomy.hpp"

// retarget/ (issue 6): human JOI from BVH, scaled-direction targets, per-frame IK.
#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"
#include "lego/retarget/targets.hpp"

// pipeline/ experiments (issue 7); objective.hpp and the retarget/ headers are listed by their owner.
#include "lego/pipeline/csv_table.hpp"
#include "lego/pipeline/design_mjcf.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/figures.hpp"
#include "lego/pipeline/kmeans.hpp"
#include "lego/pipeline/latent_models.hpp"
#include "lego/pipeline/motion_file.hpp"
#include "lego/pipeline/objective.hpp"  // issue 6
#include "lego/pipeline/stats.hpp"
#include "lego/pipeline/viewer_html.hpp"
