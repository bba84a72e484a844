#pragma once
// Test and benchmark models: random trees built by an independent body-frame recursion, and the
// 20-joint humanoid upper body used by the benchmarks.
#include <vector>

#include "lego/core/rng.hpp"
#include "lego/kinematics/model.hpp"

namespace lego::testing {

// One draw a statement, or draws in a braced list (evaluated in the written order): function
// arguments and the operands of * are evaluated in an order each compiler picks, and the same seed
// must give the same model with g++ and clang++.
inline Eigen::Vector3d random_unit(Rng& rng) {
  Eigen::Vector3d v;
  do v = Eigen::Vector3d{rng.normal(), rng.normal(), rng.normal()};
  while (v.norm() < 1e-3);
  return v.normalized();
}

inline Eigen::Matrix3d random_rotation(Rng& rng) {
  return Eigen::Quaterniond{rng.normal(), rng.normal(), rng.normal(), rng.normal()}.normalized().toRotationMatrix();
}

// A tree described the classical way: each body has a parent body, a fixed transform from the parent
// body, and one joint about/along a unit axis in its own body frame. It is the independent reference
// the screw model is checked against.
struct BodyTree {
  struct Body {
    int parent;
    SE3 local;               // parent body frame → this body's frame at q = 0
    Eigen::Vector3d axis;    // joint axis in this body's frame
    kinematics::JointType type;
    double lower, upper;
    bool limited;
  };
  std::vector<Body> bodies;
  std::vector<std::pair<int, Eigen::Vector3d>> points;  // (body, point in body frame)

  // World pose of every body at q by recursion over the bodies (no screws involved).
  std::vector<SE3> world(const Eigen::VectorXd& q) const {
    std::vector<SE3> T(bodies.size());
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Body& B = bodies[b];
      SE3 joint;
      if (B.type == kinematics::JointType::revolute)
        joint.R = Eigen::AngleAxisd(q[b], B.axis).toRotationMatrix();
      else
        joint.p = q[b] * B.axis;
      const SE3 parent = B.parent < 0 ? SE3() : T[B.parent];
      T[b] = parent * B.local * joint;
    }
    return T;
  }

  // The same tree as a screw model: world axes and anchors at q = 0, one frame per point.
  kinematics::Model model() const {
    const std::vector<SE3> T = world(Eigen::VectorXd::Zero(bodies.size()));
    std::vector<kinematics::Joint> joints;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      kinematics::Joint J;
      J.name = "j" + std::to_string(b);
      J.type = bodies[b].type;
      J.parent = bodies[b].parent;
      J.axis = T[b].R * bodies[b].axis;
      J.anchor = T[b].p;
      J.limited = bodies[b].limited;
      J.lower = bodies[b].lower;
      J.upper = bodies[b].upper;
      joints.push_back(J);
    }
    std::vector<kinematics::Frame> frames;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& [b, x] = points[i];
      frames.push_back({"p" + std::to_string(i), b, SE3(T[b].R, T[b].act(x))});
    }
    return kinematics::Model(joints, frames);
  }
};

// A random tree of n joints (a fraction of them prismatic), links up to `reach` long, and one point on
// each leaf body plus `extra_points` random ones.
inline BodyTree random_tree(Rng& rng, int n, double prismatic_fraction = 0.1, double reach = 0.4) {
  BodyTree t;
  for (int b = 0; b < n; ++b) {
    BodyTree::Body B;
    // Mostly chains, with branches: the parent is the previous body or a random earlier one.
    B.parent = b == 0 ? -1 : (rng.uniform() < 0.7 ? b - 1 : int(rng.below(std::uint64_t(b))));
    const Eigen::Matrix3d R = random_rotation(rng);
    const double length = reach * rng.uniform();
    B.local = SE3(R, length * random_unit(rng));
    B.axis = random_unit(rng);
    B.type = rng.uniform() < prismatic_fraction ? kinematics::JointType::prismatic : kinematics::JointType::revolute;
    B.limited = rng.uniform() < 0.8;
    const double width = B.type == kinematics::JointType::revolute ? rng.uniform(0.5, 3.0) : rng.uniform(0.1, 0.5);
    B.lower = -width * rng.uniform(0.2, 1.0);
    B.upper = width * rng.uniform(0.2, 1.0);
    t.bodies.push_back(B);
  }
  std::vector<char> has_child(n, 0);
  for (const auto& B : t.bodies)
    if (B.parent >= 0) has_child[B.parent] = 1;
  for (int b = 0; b < n; ++b) {
    if (has_child[b]) continue;
    const double length = reach * rng.uniform();
    t.points.push_back({b, length * random_unit(rng)});
  }
  return t;
}

// The 20-joint humanoid upper body of the benchmarks: torso 2 (yaw, pitch), neck 2, and per side a
// shoulder-girdle joint and a 7-joint arm (torso 2, neck 2 and two 7-joint arms make 18; the girdles
// make the 20); points of interest (frames, in order): l_shoulder, l_elbow, l_wrist,
// r_shoulder, r_elbow, r_wrist.
inline kinematics::Model humanoid_upper_body() {
  using kinematics::Joint;
  using kinematics::JointType;
  std::vector<Joint> J;
  const double deg = 3.14159265358979323846 / 180;
  auto add = [&](const std::string& name, int parent, Eigen::Vector3d axis, Eigen::Vector3d anchor, double lo, double hi) {
    Joint j;
    j.name = name;
    j.type = JointType::revolute;
    j.parent = parent;
    j.axis = axis;
    j.anchor = anchor;
    j.limited = true;
    j.lower = lo * deg;
    j.upper = hi * deg;
    J.push_back(j);
    return int(J.size()) - 1;
  };
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  const int yaw = add("torso_yaw", -1, Z, {0, 0, 0}, -90, 90);
  const int pitch = add("torso_pitch", yaw, Y, {0, 0, 0.10}, -30, 60);
  const int neck_yaw = add("neck_yaw", pitch, Z, {0, 0, 0.45}, -80, 80);
  add("neck_pitch", neck_yaw, Y, {0, 0, 0.50}, -40, 40);
  std::vector<kinematics::Frame> F;
  int tips[2][3];
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;  // left is +y
    const std::string p = side == 0 ? "l_" : "r_";
    const Eigen::Vector3d shoulder(0, 0.20 * s, 0.40);
    const Eigen::Vector3d elbow = shoulder + Eigen::Vector3d(0, 0.13 * s, -0.24);
    const Eigen::Vector3d wrist = elbow + Eigen::Vector3d(0, 0.13 * s, -0.24);
    const Eigen::Vector3d down = (wrist - elbow).normalized();
    int j = add(p + "girdle", pitch, X, Eigen::Vector3d(0, 0.05 * s, 0.40), -15, 15);
    j = add(p + "shoulder_pitch", j, Y, shoulder, -180, 60);
    j = add(p + "shoulder_roll", j, X, shoulder, s > 0 ? -10 : -160, s > 0 ? 160 : 10);
    j = add(p + "shoulder_yaw", j, down, shoulder, -90, 90);
    tips[side][0] = j;
    j = add(p + "elbow", j, Y, elbow, -150, 0);
    j = add(p + "forearm_yaw", j, down, elbow + 0.4 * (wrist - elbow), -120, 120);
    tips[side][1] = j - 1;
    j = add(p + "wrist_pitch", j, Y, wrist, -80, 80);
    j = add(p + "wrist_roll", j, X, wrist, -60, 60);
    tips[side][2] = j;
    F.push_back({p + "shoulder", tips[side][0], SE3(Eigen::Matrix3d::Identity(), shoulder)});
    F.push_back({p + "elbow", tips[side][1], SE3(Eigen::Matrix3d::Identity(), elbow)});
    F.push_back({p + "wrist", tips[side][2], SE3(Eigen::Matrix3d::Identity(), wrist + 0.06 * down)});
  }
  return kinematics::Model(J, F);
}

}  // namespace lego::testing
