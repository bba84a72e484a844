#pragma once
// lego: the generic toolkit — every public header of the lower floor (core, lie, kinematics, nn, opt,
// metrics, stats, geometry, io, plot). Nothing here is compiled until it is used: every function
// that does real work is a template. The LEGO paper's pipeline built on it (design, retarget,
// pipeline, report) is <lego/paper.hpp>.

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"
#include "lego/core/parallel.hpp"
#include "lego/core/rng.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/sincos.hpp"
#include "lego/core/types.hpp"
// lego/core/mpi_map.hpp (the parallel map over MPI ranks) needs <mpi.h>: include it where MPI is linked.

#include "lego/lie/screw.hpp"
#include "lego/lie/se3.hpp"
#include "lego/lie/so3.hpp"

#include "lego/dynamics/rnea.hpp"
#include "lego/dynamics/trajectory.hpp"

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
#include "lego/opt/cmaes.hpp"
#include "lego/opt/pareto.hpp"
#include "lego/opt/search.hpp"
#include "lego/opt/search_run.hpp"
#include "lego/opt/voo.hpp"

#include "lego/metrics/mpjpe.hpp"
#include "lego/metrics/procrustes.hpp"

#include "lego/stats/kmeans.hpp"
#include "lego/stats/rank_tests.hpp"
#include "lego/stats/summary.hpp"

#include "lego/geometry/capsule.hpp"
#include "lego/geometry/collision_penalty.hpp"
#include "lego/geometry/convex_hull.hpp"
#include "lego/geometry/self_collision.hpp"

#include "lego/io/bvh.hpp"
#include "lego/io/bvh_fk.hpp"
#include "lego/io/csv.hpp"
#include "lego/io/load_robot.hpp"
#include "lego/io/mjcf.hpp"
#include "lego/io/robot.hpp"
#include "lego/io/urdf.hpp"
#include "lego/io/write_file.hpp"
#include "lego/io/xml.hpp"

#include "lego/plot/labels.hpp"
#include "lego/plot/svg.hpp"
