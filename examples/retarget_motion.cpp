// retarget_motion (--robot FILE | --dataset-row ID | --humanoid) --motion FILE.bvh [--fps F]
//                 [--curation FILE] [--scale S] [--avoid-collisions] --out DIR
// Retargets a motion (a BVH, or wave / dance / swim, the embedded motions) onto a robot and writes, in
// DIR: joints.csv (the joint trajectory), joi_human.csv and joi_robot.csv (base, neck and the 6 JOI per
// frame, metres), metrics.txt, a self-contained viewer.html (report/viewer_html.hpp: a 3-D view of
// the human and the robot, orbit, play/scrub), robot.xml (the design's MJCF in metres with its link
// volumes as collision capsules), qpos.csv (MuJoCo's qpos of robot.xml per frame: `frame`, then its
// joints in file order, radians), collisions.csv (per frame the smallest clearance of the checked
// capsule pairs, mm; negative: penetration) and tau.csv (the joint torques robot.xml's bodies need,
// N·m, at the interior frames: central differences, gravity −9.81 along z; docs/dynamics.md).
//  --robot FILE       a robot file (MJCF/URDF) curated in data/curation/<folder of FILE>.xml (or
//                     --curation): scored as the design decode(encode(robot)), in metres
//  --dataset-row ID   the row ID of data/robots_screw.csv (normalised units; --scale to view in metres)
//  --humanoid         the 20-joint test humanoid of tests/support (no dataset needed)
//  --avoid-collisions the collision-aware IK (docs/feasibility.md)
// The design, the motion and the scoring are the library's (pipeline/retarget_design.hpp), shared with
// the Python module; this file writes them out.
// The last stdout line is "PA-MPJPE_mm=<v> MPJPE_mm=<v> N_tot=<n> frames=<n> collisions=<frames in
// collision> min_clearance_mm=<v> peak_torque_Nm=<v>".
#include <cstdio>
#include <string>
#include <vector>

#include "../tests/support/random_models.hpp"
#include "cli.hpp"
#include "lego/paper.hpp"

namespace {

using namespace lego;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

using lego_examples::cli::write_file;

}  // namespace

int main(int argc, char** argv) {
  std::string robot_file, row, motion_file, out_dir, curation_file;
  bool humanoid = false, avoid = false;
  double fps = 0, scale_override = 0;
  lego_examples::cli::Parser p("retarget_motion",
                               "Retargets a motion onto a robot and writes joints.csv, joi_human.csv, joi_robot.csv,\n"
                               "metrics.txt, viewer.html, robot.xml (MJCF with collision capsules), qpos.csv (its MuJoCo\n"
                               "qpos per frame), collisions.csv and tau.csv (joint torques, N·m) into --out; the last stdout\n"
                               "line is \"PA-MPJPE_mm=<v> MPJPE_mm=<v> N_tot=<n> frames=<n> collisions=<n> min_clearance_mm=<v>\n"
                               "peak_torque_Nm=<v>\".",
                               "(--robot FILE | --dataset-row ID | --humanoid) --motion FILE.bvh --out DIR [options]");
  p.value("--robot", robot_file, "FILE", "a robot file (MJCF/URDF), scored as the design decode(encode(robot)), in metres");
  p.value("--dataset-row", row, "ID", "the row ID of data/robots_screw.csv (normalised units; --scale for metres)");
  p.flag("--humanoid", humanoid, "the 20-joint test humanoid (no dataset needed)");
  p.value("--motion", motion_file, "FILE.bvh", "the human motion: a BVH, or wave | dance | swim (embedded)").required();
  p.out(out_dir, "where the files go").required();
  p.fps(fps, "the file's frame rate (the shared motions: 15, the paper's)");
  p.value("--curation", curation_file, "FILE", "the curation of --robot").defaults("data/curation/<folder of FILE>.xml");
  p.value("--scale", scale_override, "S", "metres per normalised unit of the design", 1e-6, 1e6).defaults("the robot's own");
  p.flag("--avoid-collisions", avoid, "keep the design's link volumes apart in the IK (docs/feasibility.md)");
  p.parse(argc, argv);
  if (int(!robot_file.empty()) + int(!row.empty()) + int(humanoid) != 1) p.fail("give exactly one of --robot, --dataset-row, --humanoid");

  try {
    const std::string data_dir = std::string(LEGO_SOURCE_DIR) + "/data";
    pipeline::RetargetDesign design;
    if (humanoid) design = pipeline::model_design("humanoid (test robot)", testing::humanoid_upper_body());
    else if (!robot_file.empty())
      design = pipeline::robot_design(robot_file, curation_file.empty() ? pipeline::default_curation_file(data_dir, robot_file) : curation_file);
    else design = pipeline::dataset_row_design(io::load_csv_table(data_dir + "/robots_screw.csv"), row, "data/robots_screw.csv");
    if (scale_override > 0) design = pipeline::rescaled(design, scale_override);
    const kinematics::Model& model = design.model;

    const retarget::HumanMotion human = pipeline::load_retarget_motion(motion_file, fps, data_dir + "/motions");
    const pipeline::RetargetRun run = pipeline::retarget_design(design, human, avoid);
    const pipeline::ObjectiveValue& J = run.J;
    const retarget::RetargetResult& r = run.result;
    const int F = human.num_frames(), n = model.num_joints();
    // MPJPE: meaningful in metres only when the model is (a curated robot, or a row given --scale).
    const double mpjpe = J.motions[0].mpjpe_mm;

    // joints.csv
    std::string csv = "frame,time";
    for (const auto& j : model.joints()) csv += "," + j.name;
    csv += "\n";
    for (int f = 0; f < F; ++f) {
      csv += std::to_string(f) + "," + number(f * human.frame_time);
      for (int j = 0; j < n; ++j) csv += "," + number(r.joints(j, f));
      csv += "\n";
    }
    lego_examples::cli::make_output_directory(out_dir);
    write_file(out_dir + "/joints.csv", csv);

    // JOI trajectories (metres): base, neck, then design::joi_frames; the robot's neck is the
    // midpoint of its shoulders, as the retargeter's.
    const char* names[] = {"base", "neck", "l_shoulder", "l_elbow", "l_wrist", "r_shoulder", "r_elbow", "r_wrist"};
    std::string hcsv = "frame,joint,x,y,z\n", rcsv = "frame,joint,x,y,z,target_x,target_y,target_z\n";
    auto xyz = [](const Eigen::Vector3d& p) { return number(p.x()) + "," + number(p.y()) + "," + number(p.z()); };
    for (int f = 0; f < F; ++f) {
      std::vector<Eigen::Vector3d> hp = {Eigen::Vector3d::Zero(), human.neck.col(f)};
      std::vector<Eigen::Vector3d> rp = {Eigen::Vector3d::Zero(), (r.joi.col(6 * f) + r.joi.col(6 * f + 3)) / 2};
      std::vector<Eigen::Vector3d> tp = {Eigen::Vector3d::Zero(), (r.targets.col(6 * f) + r.targets.col(6 * f + 3)) / 2};
      for (int k = 0; k < 6; ++k) {
        hp.push_back(human.joi.col(6 * f + k));
        rp.push_back(r.joi.col(6 * f + k));
        tp.push_back(r.targets.col(6 * f + k));
      }
      for (int k = 0; k < 8; ++k) {
        hcsv += std::to_string(f) + "," + names[k] + "," + xyz(hp[k]) + "\n";
        rcsv += std::to_string(f) + "," + names[k] + "," + xyz(rp[k]) + (k < 2 ? std::string(",,,") : "," + xyz(tp[k])) + "\n";
      }
    }
    write_file(out_dir + "/joi_human.csv", hcsv);
    write_file(out_dir + "/joi_robot.csv", rcsv);
    // robot.xml in metres (a dataset row without --scale at the 124 mm base-to-neck of the other
    // exports), its qpos per frame, and the clearance lego found per frame.
    const double to_metres = run.metres_per_unit;
    write_file(out_dir + "/robot.xml", report::design_mjcf(model, design.name, to_metres));
    const std::vector<int> order = report::design_mjcf_joint_order(model);
    std::string qcsv = "frame";
    for (int j : order) qcsv += "," + model.joint(j).name;
    qcsv += "\n";
    std::string ccsv = "frame,min_clearance_mm\n";
    for (int f = 0; f < F; ++f) {
      qcsv += std::to_string(f);
      for (int j : order) qcsv += "," + format_number(r.joints(j, f) - model.joint(j).reference);
      qcsv += "\n";
      ccsv += std::to_string(f) + "," + format_number(1000 * to_metres * r.clearance[std::size_t(f)]) + "\n";
    }
    write_file(out_dir + "/qpos.csv", qcsv);
    write_file(out_dir + "/collisions.csv", ccsv);
    const dynamics::TrajectoryTorques& torques = run.torques;
    std::string tcsv = "frame";
    for (int j : order) tcsv += "," + model.joint(j).name;
    tcsv += "\n";
    for (int k = 0; k < torques.num_samples(); ++k) {
      tcsv += std::to_string(k + 1);
      for (int j : order) tcsv += "," + format_number(torques.tau(j, k));
      tcsv += "\n";
    }
    write_file(out_dir + "/tau.csv", tcsv);
    const double peak_torque = run.peak_torque;
    const double min_clearance_mm = run.min_clearance_mm();
    const double out_fps = 1 / human.frame_time;
    write_file(out_dir + "/viewer.html",
               report::viewer_html(model, human, r, design.name + " ← " + motion_file.substr(motion_file.find_last_of('/') + 1) +
                                                        " (PA-MPJPE " + number(J.motions[0].pa_mpjpe_mm) + " mm, N_tot " +
                                                        std::to_string(design.n_tot) + ")"));

    const auto& ik = r.ik;
    std::string m;
    m += "design=" + design.name + "\nmotion=" + motion_file + "\n";
    m += "pa_mpjpe_mm=" + number(J.motions[0].pa_mpjpe_mm) + "\nmpjpe_mm=" + number(mpjpe) + "\n";
    m += "n_tot=" + std::to_string(design.n_tot) + "\nobjective=" + number(J.value) + "\nframes=" + std::to_string(F) + "\n";
    m += "fps=" + number(out_fps) + "\ntpose_dropped=" + std::to_string(int(human.tpose_dropped)) + "\n";
    m += "model_scale_m=" + number(design.scale) + "\n";
    // A dataset row without --scale stays in normalised units: its MPJPE is not in mm (PA-MPJPE is).
    m += std::string("mpjpe_in_mm=") + (design.in_metres ? "1" : "0 (normalised design; give --scale)") + "\n";
    m += "ik_converged=" + std::to_string(ik.count(kinematics::IkStatus::converged)) + "\n";
    m += "ik_max_iterations=" + std::to_string(ik.count(kinematics::IkStatus::max_iterations)) + "\n";
    m += "ik_stalled_at_limits=" + std::to_string(ik.count(kinematics::IkStatus::stalled_at_limits)) + "\n";
    m += "ik_unreachable=" + std::to_string(ik.count(kinematics::IkStatus::unreachable)) + "\n";
    m += "ik_iterations_per_frame=" + number(double(ik.iterations) / F) + "\n";
    m += std::string("avoid_collisions=") + (avoid ? "1" : "0") + "\ncollision_frames=" + std::to_string(r.collision_frames) +
         "\nmin_clearance_mm=" + number(min_clearance_mm) + "\npeak_torque_Nm=" + number(peak_torque) + "\n";
    if (design.in_metres)
      m += "ik_mean_max_target_error_mm=" + number(ik.mean_error * 1000) + "\n";
    else
      m += "ik_mean_max_target_error_normalised=" + number(ik.mean_error) + "\n";
    write_file(out_dir + "/metrics.txt", m);
    std::fputs(m.c_str(), stdout);
    std::printf("PA-MPJPE_mm=%s MPJPE_mm=%s N_tot=%d frames=%d collisions=%d min_clearance_mm=%s peak_torque_Nm=%s\n",
                number(J.motions[0].pa_mpjpe_mm).c_str(), number(mpjpe).c_str(), design.n_tot, F, r.collision_frames,
                number(min_clearance_mm).c_str(), number(peak_torque).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "retarget_motion: %s\n", e.what());
    return 1;
  }
  return 0;
}
