#pragma once
// One motion onto one design, as retarget_motion scores it (docs/retargeting.md): the command
// (examples/retarget_motion) and the Python module's retarget both go through here.
//  - a robot file becomes the design decode(encode(robot)) of its curation, in metres (the robot's
//    own shoulder-to-base distance); a row of data/robots_screw.csv the decoded design of its 120-D
//    vector, in normalised units until given a scale; any other model (the test humanoid) counts
//    every joint as active;
//  - a motion is an embedded one of the paper (wave, dance, swim: data/motions/<id>_joi.csv) or a BVH
//    file read with retarget::HumanOptions' defaults (the CMU skeleton and unit), at the file's frame
//    rate unless an fps is given;
//  - the score is J with every frame's self-collision checked against the design's link volumes
//    (reported always; kept apart by the IK on request), plus the joint torques along the motion at
//    the design's size in metres.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/design/curation.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/link_volumes.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/dynamics/trajectory.hpp"
#include "lego/io/csv.hpp"
#include "lego/io/load_robot.hpp"
#include "lego/kinematics/model.hpp"
#include "lego/pipeline/motion_file.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/pipeline/protocol.hpp"
#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"

namespace lego::pipeline {

// A model to retarget onto, with its active joints and its size.
template <class Scalar>
struct RetargetDesignTpl {
  std::string name;
  kinematics::ModelTpl<Scalar> model;
  int n_tot = 0;
  Scalar scale = 1;        // metres per normalised unit applied to the model (1: the model is as decoded)
  bool in_metres = true;   // false: normalised units (a dataset row not given a scale)
};
using RetargetDesign = RetargetDesignTpl<double>;

// The model with every length multiplied by s (axes unchanged).
template <class S>
kinematics::ModelTpl<S> scaled_model(const kinematics::ModelTpl<S>& m, S s) {
  std::vector<kinematics::JointTpl<S>> joints = m.joints();
  std::vector<kinematics::FrameTpl<S>> frames = m.frames();
  for (auto& j : joints) j.anchor *= s;
  for (auto& f : frames) f.pose.p *= s;
  return kinematics::ModelTpl<S>(std::move(joints), std::move(frames));
}

// The design at `metres` per normalised unit (the decoded model is in normalised units,
// shoulder-to-base = 1). Throws InvalidArgument unless metres is finite and > 0.
template <class S>
RetargetDesignTpl<S> rescaled(RetargetDesignTpl<S> d, S metres) {
  require(std::isfinite(metres) && metres > S(0), "rescaled: the scale must be finite and > 0");
  d.model = scaled_model(d.model, S(metres / d.scale));
  d.scale = metres;
  d.in_metres = true;
  return d;
}

// The curation file of a robot file by default: data/curation/<the folder of the file>.xml.
inline std::string default_curation_file(const std::string& data_dir, const std::string& robot_file) {
  const std::size_t slash = robot_file.find_last_of('/');
  std::string folder = ".";
  if (slash != std::string::npos) {
    const std::string dir = robot_file.substr(0, slash);
    const std::size_t s2 = dir.find_last_of('/');
    folder = s2 == std::string::npos ? dir : dir.substr(s2 + 1);
  }
  return data_dir + "/curation/" + folder + ".xml";
}

// The design decode(encode(robot)) of a loaded robot under curation `c`, in metres.
template <class S>
RetargetDesignTpl<S> robot_design(const design::Curation& c, io::RobotTpl<S> robot) {
  const design::CuratedRobotTpl<S> r = design::resolve(c, std::move(robot));
  const design::ScrewFeaturesTpl<S> f = design::encode_screw(r);
  const design::DecodedDesignTpl<S> d = design::decode_screw(design::half_vector(f));
  return {c.robot, scaled_model(d.model, f.scale), d.n_tot, f.scale, true};
}

// robot_design of the robot file `file` under the curation file `curation_file`.
template <class S = double>
RetargetDesignTpl<S> robot_design(const std::string& file, const std::string& curation_file) {
  return robot_design(design::load_curation(curation_file), io::load_robot<S>(file));
}

// The decoded design of the row `id` of a feature table (data/robots_screw.csv), in normalised units.
// Throws Error naming `source` when there is no such row.
template <class S = double>
RetargetDesignTpl<S> dataset_row_design(const io::CsvTable& t, const std::string& id, const std::string& source) {
  for (std::size_t r = 0; r < t.ids.size(); ++r) {
    if (t.ids[r] != id) continue;
    const design::DecodedDesignTpl<S> d = design::decode_screw(t.values.row(Eigen::Index(r)).transpose().template cast<S>());
    return {id, d.model, d.n_tot, S(1), false};
  }
  throw Error(source + ": no row '" + id + "'");
}

// A model as it is (every joint active, its lengths in metres): it needs the JOI frames.
template <class S>
RetargetDesignTpl<S> model_design(std::string name, kinematics::ModelTpl<S> model) {
  const int n = model.num_joints();
  return {std::move(name), std::move(model), n, S(1), true};
}

// The human motion `spec` names: an embedded motion (wave, dance, swim, from `embedded_dir`), else a
// BVH file read with the CMU defaults, resampled to fps when fps > 0.
template <class S = double>
retarget::HumanMotionTpl<S> load_retarget_motion(const std::string& spec, S fps, const std::string& embedded_dir) {
  for (const PaperMotion& m : paper_motions)
    if (spec == m.name) return load_motion_file<S>(embedded_dir + "/" + m.id + "_joi.csv");
  retarget::HumanOptionsTpl<S> ho;
  ho.fps = fps;
  return retarget::load_human_motion<S>(spec, ho);
}

// A motion retargeted onto a design, scored.
template <class Scalar>
struct RetargetRunTpl {
  ObjectiveValueTpl<Scalar> J;                     // J.motions[0]: PA-MPJPE, MPJPE (mm when in metres), IK summary
  retarget::RetargetResultTpl<Scalar> result;      // the joint trajectory, the robot's JOI, the targets, clearances
  dynamics::TrajectoryTorquesTpl<Scalar> torques;  // at the interior frames, N·m (the design in metres)
  Scalar metres_per_unit = 1;                      // of the model: 1, or a normalised design at 124 mm base-to-neck
  Scalar peak_torque = 0;                          // the largest |τ| over joints and frames, N·m

  // The smallest clearance of the checked capsule pairs over the frames, mm (+∞ without pairs).
  Scalar min_clearance_mm() const { return Scalar(1000) * metres_per_unit * result.min_clearance(); }
};
using RetargetRun = RetargetRunTpl<double>;

// The objective options retarget_motion scores with: the paper's J, self-collision checked and
// reported, kept apart by the IK when avoid_collisions (docs/feasibility.md).
template <class S = double>
ObjectiveOptionsTpl<S> retarget_objective_options(bool avoid_collisions) {
  ObjectiveOptionsTpl<S> o;
  o.collisions = true;
  o.retarget.collision.enabled = avoid_collisions;
  return o;
}

// `human` retargeted onto `d` and scored (see the file comment); a normalised design's torques are
// taken at 124 mm base-to-neck, the size of the other exports. Throws Error when the design cannot
// be scored (the reason), InvalidArgument for a model without the JOI frames.
template <class S>
RetargetRunTpl<S> retarget_design(const RetargetDesignTpl<S>& d, const retarget::HumanMotionTpl<S>& human, bool avoid_collisions = false) {
  ObjectiveWorkspaceTpl<S> ws;
  RetargetRunTpl<S> run;
  run.J = objective(d.model, d.n_tot, human, ws, retarget_objective_options<S>(avoid_collisions));
  if (!run.J.ok()) throw Error("the design could not be scored: " + run.J.failure);
  run.result = std::move(ws.results[0]);
  run.metres_per_unit = d.in_metres ? S(1) : S(0.124) / design::base_to_neck_length(d.model);
  const kinematics::ModelTpl<S> body = design::design_dynamic_model(d.model, run.metres_per_unit);
  kinematics::DataTpl<S> body_data(body);
  dynamics::trajectory_torques(body, body_data, run.result.joints, human.frame_time, dynamics::standard_gravity<S>(), run.torques);
  run.peak_torque = d.model.num_joints() > 0 ? run.torques.peak.maxCoeff() : S(0);
  return run;
}

}  // namespace lego::pipeline
