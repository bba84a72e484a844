#pragma once
// IK targets by scaled direction vectors (paper §III-C, docs/retargeting.md): along base → neck → shoulder → elbow → wrist
// on each side, the human's unit direction of each segment times the robot's own length of that
// segment (measured once at its neutral pose), chained from the robot base. The targets keep the
// human's pose and the robot's proportions, so a robot of any size can follow a human of any size.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/ik.hpp"
#include "lego/retarget/human.hpp"

namespace lego::retarget {

// Which human point starts the shoulder segments.
enum class HumanNeck {
  shoulder_midpoint,  // the midpoint of the human shoulders, as the robot's neck (default, see docs)
  joint,              // the mapped neck joint (CMU "Neck" sits about 8 cm below the shoulders)
};

// The robot's segment lengths at its neutral pose and the model frames of its joints of interest.
template <class Scalar>
struct RobotSegmentsTpl {
  std::array<int, num_joi> frames{};  // model frame index of each design::joi_frames name
  Vector3<Scalar> base = Vector3<Scalar>::Zero();  // the robot base: the world origin
  Scalar base_neck = Scalar(0);                    // base → neck (the midpoint of the shoulders)
  // By side (0 = left, 1 = right): neck → shoulder, shoulder → elbow, elbow → wrist.
  std::array<std::array<Scalar, 3>, 2> arm{};
};
using RobotSegments = RobotSegmentsTpl<double>;

// The model frame index of every design::joi_frames name; throws InvalidArgument naming a missing one.
template <class S>
std::array<int, num_joi> find_joi_frames(const kinematics::ModelTpl<S>& model) {
  std::array<int, num_joi> frames{};
  for (int k = 0; k < num_joi; ++k) {
    const std::string name(design::joi_frames[std::size_t(k)]);
    frames[std::size_t(k)] = model.find_frame(name);
    if (frames[std::size_t(k)] < 0)
      throw InvalidArgument("retarget: the model has no frame '" + name + "' (every lego upper body carries the 6 JOI frames)");
  }
  return frames;
}

// The robot's segments at configuration q_neutral (fk() is evaluated in data). Throws as
// find_joi_frames() and fk() do.
template <class S, class D>
RobotSegmentsTpl<S> robot_segments(const kinematics::ModelTpl<S>& model, kinematics::DataTpl<S>& data,
                                   const Eigen::MatrixBase<D>& q_neutral) {
  RobotSegmentsTpl<S> seg;
  seg.frames = find_joi_frames(model);
  kinematics::fk(model, data, q_neutral);
  auto p = [&](int k) -> const Vector3<S>& { return data.frame_pose[seg.frames[std::size_t(k)]].p; };
  const Vector3<S> neck = (p(0) + p(3)) / S(2);
  seg.base_neck = (neck - seg.base).norm();
  for (int side = 0; side < 2; ++side) {
    seg.arm[side][0] = (p(3 * side) - neck).norm();
    seg.arm[side][1] = (p(3 * side + 1) - p(3 * side)).norm();
    seg.arm[side][2] = (p(3 * side + 2) - p(3 * side + 1)).norm();
  }
  return seg;
}

namespace detail {
// The unit vector along v, or zero when v is shorter than the scalar's dummy precision (metres): a
// collapsed human segment keeps the child on its parent instead of producing NaN.
template <class S>
Vector3<S> unit_or_zero(const Vector3<S>& v) {
  const S n = v.norm();
  return n > ScalarTraits<S>::dummy_precision() ? Vector3<S>(v / n) : Vector3<S>::Zero();
}
}  // namespace detail

// Writes the 6 JOI targets of human frame f into `targets` (resized to 6 only if its size differs,
// frames and unit weights set; positions overwritten), the robot-neck target into *neck_out if given.
template <class S>
void scaled_direction_targets(const RobotSegmentsTpl<S>& seg, const HumanMotionTpl<S>& human, int f,
                              std::vector<kinematics::IkTargetTpl<S>>& targets, HumanNeck neck_mode = HumanNeck::shoulder_midpoint,
                              Vector3<S>* neck_out = nullptr) {
  require(f >= 0 && f < human.num_frames(), "scaled_direction_targets: frame index out of range");
  if (targets.size() != std::size_t(num_joi)) targets.resize(num_joi);
  const auto h = human.frame(f);
  // The human base is the origin of its pelvis frame.
  const Vector3<S> h_neck = neck_mode == HumanNeck::shoulder_midpoint ? Vector3<S>((h.col(0) + h.col(3)) / S(2))
                                                                      : Vector3<S>(human.neck.col(f));
  const Vector3<S> neck = seg.base + seg.base_neck * detail::unit_or_zero<S>(h_neck);
  if (neck_out) *neck_out = neck;
  for (int side = 0; side < 2; ++side) {
    Vector3<S> parent = neck, h_parent = h_neck;
    for (int k = 0; k < 3; ++k) {
      const int i = 3 * side + k;
      const Vector3<S> h_child = h.col(i);
      const Vector3<S> child = parent + seg.arm[side][k] * detail::unit_or_zero<S>(h_child - h_parent);
      targets[std::size_t(i)].frame = seg.frames[std::size_t(i)];
      targets[std::size_t(i)].position = child;
      targets[std::size_t(i)].weight = S(1);
      parent = child;
      h_parent = h_child;
    }
  }
}

}  // namespace lego::retarget
