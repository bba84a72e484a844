#pragma once
// Forward kinematics of a BVH skeleton: world position and rotation of every joint (End Sites
// included) at a frame. The motion is the model, BvhPoseTpl the data: made once, no allocation per frame.
#include <cmath>
#include <cstddef>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/io/bvh.hpp"

namespace lego::io {

// What a position channel does to its joint's OFFSET component.
enum class BvhPositionMode {
  replace_offset,  // the channel value is the translation (Blender's importer; lego's default)
  add_to_offset,   // the channel value is added to the OFFSET (three.js BVHLoader)
};

template <class Scalar>
struct BvhFkOptionsTpl {
  // Length unit: world positions are file units times scale (CMU files: 0.056444 m per unit).
  Scalar scale = Scalar(1);
  BvhPositionMode position_mode = BvhPositionMode::replace_offset;
};
using BvhFkOptions = BvhFkOptionsTpl<double>;

// World pose of every joint of one skeleton at one frame.
template <class Scalar>
struct BvhPoseTpl {
  explicit BvhPoseTpl(const BvhMotionTpl<Scalar>& motion)
      : positions(3, Eigen::Index(motion.num_joints())), rotations(motion.num_joints()) {}

  // Column j: world position of joint j (file units × scale).
  Matrix3X<Scalar> positions;
  // World rotation of joint j's frame (an End Site has its parent's rotation).
  std::vector<Matrix3<Scalar>> rotations;
};
using BvhPose = BvhPoseTpl<double>;

namespace detail {
// R ← R · R_axis(angle): only two columns change, so no 3×3 product is formed.
template <class Scalar>
void rotate_intrinsic(Matrix3<Scalar>& R, int axis, Scalar angle) {
  const int b = (axis + 1) % 3, d = (axis + 2) % 3;
  const Scalar c = std::cos(angle), s = std::sin(angle);
  const Vector3<Scalar> cb = R.col(b), cd = R.col(d);
  R.col(b) = c * cb + s * cd;
  R.col(d) = c * cd - s * cb;
}
}  // namespace detail

// Fills `pose` with the world pose of every joint at `frame` (< motion.num_frames()); throws
// InvalidArgument for a frame out of range or a pose made for another skeleton.
template <class Scalar>
void bvh_fk(const BvhMotionTpl<Scalar>& motion, std::size_t frame, BvhPoseTpl<Scalar>& pose,
            const BvhFkOptionsTpl<Scalar>& options = {}) {
  require(frame < motion.num_frames(), "bvh_fk: frame index out of range");
  require(pose.positions.cols() == Eigen::Index(motion.num_joints()) &&
              pose.rotations.size() == motion.num_joints(),
          "bvh_fk: pose made for a skeleton with another joint count");
  const Scalar* row = motion.values.data() + frame * motion.num_channels;
  const bool replace = options.position_mode == BvhPositionMode::replace_offset;
  for (std::size_t j = 0; j < motion.num_joints(); ++j) {
    const BvhJointTpl<Scalar>& joint = motion.joints[j];
    Vector3<Scalar> t = joint.offset;
    Matrix3<Scalar> R = joint.parent < 0 ? Matrix3<Scalar>::Identity()
                                         : pose.rotations[std::size_t(joint.parent)];
    const Scalar* v = row + joint.first_channel;
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const BvhChannel ch = joint.channels[c];
      if (is_rotation(ch))
        detail::rotate_intrinsic(R, axis_of(ch), deg2rad(v[c]));
      else if (replace)
        t[axis_of(ch)] = v[c];
      else
        t[axis_of(ch)] += v[c];
    }
    t *= options.scale;
    // The translation lives in the parent's frame: it is applied before this joint's rotation.
    if (joint.parent < 0) {
      pose.positions.col(Eigen::Index(j)) = t;
    } else {
      const auto p = std::size_t(joint.parent);
      pose.positions.col(Eigen::Index(j)).noalias() =
          pose.rotations[p] * t + pose.positions.col(Eigen::Index(p));
    }
    pose.rotations[j] = R;
  }
}

// World positions of every joint at every frame: column k·n + j is joint j at frame k
// (n = motion.num_joints()), file units × scale.
template <class Scalar>
Matrix3X<Scalar> bvh_world_positions(const BvhMotionTpl<Scalar>& motion,
                                     const BvhFkOptionsTpl<Scalar>& options = {}) {
  const auto n = Eigen::Index(motion.num_joints());
  Matrix3X<Scalar> all(3, n * Eigen::Index(motion.num_frames()));
  BvhPoseTpl<Scalar> pose(motion);
  for (std::size_t k = 0; k < motion.num_frames(); ++k) {
    bvh_fk(motion, k, pose, options);
    all.middleCols(Eigen::Index(k) * n, n) = pose.positions;
  }
  return all;
}

}  // namespace lego::io
