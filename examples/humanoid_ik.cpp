// A tour of lego's lower floor: build a small humanoid upper body as a screw tree, run forward
// kinematics and Jacobians, and follow a waving wrist trajectory with warm-started DLS IK within
// joint limits, frame by frame, as the retargeter does.
#include <chrono>
#include <cstdio>

#include <lego/lego.hpp>

#include "cli.hpp"

using namespace lego;
using namespace lego::kinematics;

namespace {

// Torso yaw, then a 4-joint right arm (shoulder pitch/roll/yaw, elbow); points at the elbow and wrist.
Model make_robot() {
  const double deg = ScalarTraits<double>::pi() / 180;
  auto hinge = [&](const char* name, int parent, Eigen::Vector3d axis, Eigen::Vector3d anchor, double lo, double hi) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.axis = axis;
    j.anchor = anchor;
    j.limited = true;
    j.lower = lo * deg;
    j.upper = hi * deg;
    return j;
  };
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d shoulder(0, -0.2, 0.4), elbow(0, -0.2, 0.12), wrist(0, -0.2, -0.14);
  std::vector<Joint> joints = {
      hinge("torso_yaw", -1, Z, {0, 0, 0}, -60, 60),
      hinge("r_shoulder_pitch", 0, Y, shoulder, -180, 60),
      hinge("r_shoulder_roll", 1, X, shoulder, -160, 10),
      hinge("r_shoulder_yaw", 2, Z, shoulder, -90, 90),
      hinge("r_elbow", 3, Y, elbow, -150, 0),
  };
  std::vector<Frame> frames = {{"r_elbow", 4, SE3(Eigen::Matrix3d::Identity(), elbow)},
                               {"r_wrist", 4, SE3(Eigen::Matrix3d::Identity(), wrist)}};
  return Model(joints, frames);
}

}  // namespace

int main(int argc, char** argv) {
  lego_examples::cli::Parser("humanoid_ik",
                             "A tour of lego's lower floor: a small humanoid upper body as a screw tree, forward kinematics,\n"
                             "Jacobians and warm-started DLS IK following a waving wrist (no input files).")
      .parse(argc, argv);
  const Model model = make_robot();
  Data data(model);
  Eigen::VectorXd q = model.reference_configuration();
  fk(model, data, q);
  std::printf("robot: %d joints, %d points of interest\n", model.num_joints(), model.num_frames());
  const int wrist = model.find_frame("r_wrist");
  std::printf("wrist at the reference: %+.3f %+.3f %+.3f m\n", data.frame_pose[wrist].p.x(), data.frame_pose[wrist].p.y(),
              data.frame_pose[wrist].p.z());

  Matrix3X<double> J(3, model.num_joints());
  frame_point_jacobian(model, data, wrist, J);
  std::printf("wrist position Jacobian (rows x, y, z; one column per joint):\n");
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < J.cols(); ++c) std::printf(" %+.3f", J(r, c));
    std::printf("\n");
  }

  // A wave, made by a reference joint trajectory (arm raised sideways, forearm up, swinging): its
  // elbow and wrist positions are the targets, so every frame is reachable.
  const int frames = 90;
  int converged = 0;
  double worst = 0;
  IkOptions options;
  options.tolerance = 1e-4;
  Data reference(model);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) {
    const double phase = 2 * ScalarTraits<double>::pi() * k / frames;
    Eigen::VectorXd q_wave(5);
    q_wave << 0.1 * std::sin(phase), 0.0, -1.4, 0.5 * std::sin(phase), -1.3 + 0.3 * std::cos(phase);
    fk(model, reference, q_wave);
    const std::vector<IkTarget> targets = {
        {wrist, reference.frame_pose[wrist].p, 1.0},
        {model.find_frame("r_elbow"), reference.frame_pose[model.find_frame("r_elbow")].p, 1.0},
    };
    const IkResult r = ik(model, data, targets, q, options);
    converged += r.status == IkStatus::converged;
    worst = std::max(worst, (data.frame_pose[wrist].p - targets[0].position).norm());
    if (k % 15 == 0)
      std::printf("frame %2d: q = [%+.2f %+.2f %+.2f %+.2f %+.2f] rad, %2d iterations, wrist error %.2e m\n", k, q[0], q[1],
                  q[2], q[3], q[4], r.iterations, (data.frame_pose[wrist].p - targets[0].position).norm());
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  std::printf("followed %d frames in %.0f us (%.1f us per frame); %d met every target to 0.1 mm; worst wrist error %.2e m\n",
              frames, us, us / frames, converged, worst);
  for (int j = 0; j < model.num_joints(); ++j)
    if (!model.joint(j).within_limits(q[j])) {
      std::printf("joint %s left its limits\n", model.joint(j).name.c_str());
      return 1;
    }
  return 0;
}
