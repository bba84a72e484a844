#pragma once
// The human side of retargeting: from a BVH motion, the joints of interest of every frame — neck,
// shoulders, elbows, wrists — in metres, in the robot world convention (x forward, y left, z up),
// expressed in the pelvis frame (the human's base), with the T-pose first frame of Hahne-converted
// CMU files detected and dropped, optionally resampled. Method and reasons: docs/retargeting.md.
//
// Facing is read from the skeleton, not assumed: up is the BVH up axis (+y), and at the rest pose
// (every rotation zero; the first frame when the skeleton does not stand at rest, as in LAFAN1) the
// pelvis's left axis is the direction from the right hip to the left hip (made orthogonal to up);
// forward = left × up. For the CMU files that is left = +x, forward = +z
// of the BVH frame, so the map to robot axes is the rotation (x, y, z)_robot = (z, x, y)_bvh:
// +90° about x (y up → z up), then +90° about z (facing +x).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/io/bvh.hpp"
#include "lego/io/bvh_fk.hpp"
#include "lego/core/types.hpp"

namespace lego::retarget {

// Joints of interest per frame, in the order of design::joi_frames.
inline constexpr int num_joi = 6;

// Which skeleton joints play which part. Defaults: the CMU skeleton (and its Hahne BVH conversion).
struct SkeletonMap {
  std::string base = "Hips";  // the pelvis: origin and orientation of the human's base frame
  std::string neck = "Neck";
  std::string left_hip = "LeftUpLeg", right_hip = "RightUpLeg";  // only used to find the facing
  // l_shoulder, l_elbow, l_wrist, r_shoulder, r_elbow, r_wrist (design::joi_frames order).
  std::array<std::string, num_joi> joi = {"LeftArm", "LeftForeArm", "LeftHand",
                                          "RightArm", "RightForeArm", "RightHand"};
};

// What is taken out of the pelvis motion before the joints are expressed in its frame.
enum class RootRemoval {
  full,  // translation and the whole rotation: the pelvis frame itself (default, see docs)
  yaw,   // translation and the heading only: pelvis tilt stays in the targets
};

template <class Scalar>
struct HumanOptionsTpl {
  SkeletonMap skeleton;
  Scalar scale = Scalar(0.056444);  // metres per file unit (CMU: 1/0.45 inch)
  Vector3<Scalar> bvh_up = Vector3<Scalar>::UnitY();  // the file's up axis (BVH convention: +y)
  RootRemoval root = RootRemoval::full;
  bool drop_tpose = true;
  // A frame is a T-pose when on both sides the upper arm and the forearm are within this angle of
  // horizontal, and of each other (straight elbow).
  Scalar tpose_tolerance = deg2rad(Scalar(15));
  // Output frame rate; 0 keeps the file's frames. Resampling interpolates joint positions (see docs).
  Scalar fps = Scalar(0);
};
using HumanOptions = HumanOptionsTpl<double>;

// A prepared human motion: immutable after preparation, shareable by every thread.
// The base (pelvis) is the origin of every frame by construction, so it is not stored.
template <class Scalar>
struct HumanMotionTpl {
  // 3 × (6·F): frame f in columns [6f, 6f + 6), design::joi_frames order (metrics/mpjpe.hpp layout).
  Matrix3X<Scalar> joi;
  // 3 × F: the mapped neck joint of every frame.
  Matrix3X<Scalar> neck;
  Scalar frame_time = Scalar(0);  // seconds between output frames
  bool tpose_dropped = false;
  int source_frames = 0;  // frames in the file
  // BVH axes → robot axes (rows: forward, left, up in BVH coordinates), found from the data.
  Matrix3<Scalar> facing = Matrix3<Scalar>::Identity();
  // Largest angle (rad) between the pelvis's up axis and the world up over the kept frames: how much
  // the choice between RootRemoval::full and ::yaw matters for this motion.
  Scalar max_pelvis_tilt = Scalar(0);

  int num_frames() const { return int(neck.cols()); }
  // The 3 × 6 block of frame f.
  auto frame(int f) const { return joi.middleCols(Eigen::Index(f) * num_joi, num_joi); }
};
using HumanMotion = HumanMotionTpl<double>;

namespace detail {

template <class S>
int required_joint(const io::BvhMotionTpl<S>& motion, const std::string& name, const char* role) {
  const int j = motion.find_joint(name);
  if (j < 0) throw InvalidArgument(std::string("human motion: no joint '") + name + "' (the " + role +
                                   ") in the BVH skeleton; name it in SkeletonMap");
  return j;
}

// Positions of every joint at the rest pose (all rotations zero): the sums of offsets.
template <class S>
Matrix3X<S> rest_positions(const io::BvhMotionTpl<S>& motion) {
  Matrix3X<S> p(3, Eigen::Index(motion.num_joints()));
  for (std::size_t j = 0; j < motion.num_joints(); ++j) {
    const auto& J = motion.joints[j];
    p.col(Eigen::Index(j)) = J.parent < 0 ? J.offset : Vector3<S>(p.col(J.parent) + J.offset);
  }
  return p;
}

// Whether the skeleton stands at `p` (joint positions): the neck above the base along `up` and the
// hips apart across it, by more than `tiny`.
template <class S>
bool stands(const Matrix3X<S>& p, int base, int neck, int lhip, int rhip, const Vector3<S>& up, S tiny) {
  const Vector3<S> hips = p.col(lhip) - p.col(rhip);
  return (p.col(neck) - p.col(base)).dot(up) > tiny && (hips - hips.dot(up) * up).norm() > tiny;
}

// The pose the facing and the size are read from: the rest pose (every rotation zero) when the
// skeleton stands in it, as in the CMU files; otherwise the first frame (files whose rest pose lies
// along an axis, e.g. LAFAN1's). `up` is unit length.
template <class S>
struct StandingPose {
  Matrix3X<S> positions;                                  // world, file units
  Matrix3<S> base_rotation = Matrix3<S>::Identity();      // the base joint's world rotation in that pose
  bool first_frame = false;
};
template <class S>
StandingPose<S> standing_pose(const io::BvhMotionTpl<S>& motion, int base, int neck, int lhip, int rhip, const Vector3<S>& up) {
  StandingPose<S> s{rest_positions(motion)};
  const S tiny = ScalarTraits<S>::dummy_precision() * (S(1) + s.positions.cwiseAbs().maxCoeff());
  if (stands(s.positions, base, neck, lhip, rhip, up, tiny) || motion.num_frames() == 0) return s;
  io::BvhPoseTpl<S> pose(motion);
  io::bvh_fk(motion, 0, pose, io::BvhFkOptionsTpl<S>{});
  s.positions = pose.positions;
  s.base_rotation = pose.rotations[std::size_t(base)];
  s.first_frame = true;
  return s;
}

// Whether the 3 × 6 JOI block of one frame (robot axes) is a T-pose: both arms horizontal and straight.
template <class S, class D>
bool is_tpose(const Eigen::MatrixBase<D>& joi, S tolerance) {
  const S sin_tol = std::sin(tolerance), cos_tol = std::cos(tolerance);
  for (int side = 0; side < 2; ++side) {
    const Vector3<S> upper = joi.col(3 * side + 1) - joi.col(3 * side);
    const Vector3<S> fore = joi.col(3 * side + 2) - joi.col(3 * side + 1);
    const S nu = upper.norm(), nf = fore.norm();
    if (!(nu > S(0)) || !(nf > S(0))) return false;
    if (std::abs(upper.z()) > sin_tol * nu || std::abs(fore.z()) > sin_tol * nf) return false;
    if (upper.dot(fore) < cos_tol * nu * nf) return false;
  }
  return true;
}

}  // namespace detail

// The JOI and neck of every frame of `motion`, in metres, robot axes, pelvis frame (see the header
// comment); drops a T-pose first frame when options.drop_tpose, resamples when options.fps > 0.
// Throws InvalidArgument if a mapped joint is missing, the rest skeleton gives no facing (hips on a
// vertical line, neck not above the base), no frame is left, or options are invalid.
template <class S>
HumanMotionTpl<S> human_motion(const io::BvhMotionTpl<S>& motion, const HumanOptionsTpl<S>& options = {}) {
  require(options.scale > S(0) && std::isfinite(options.scale), "human motion: scale must be positive");
  require(options.fps >= S(0) && std::isfinite(options.fps), "human motion: fps must be >= 0");
  require(motion.num_frames() >= 1, "human motion: the BVH motion has no frames");
  const SkeletonMap& map = options.skeleton;
  const int base = detail::required_joint(motion, map.base, "base");
  const int neck = detail::required_joint(motion, map.neck, "neck");
  const int lhip = detail::required_joint(motion, map.left_hip, "left hip");
  const int rhip = detail::required_joint(motion, map.right_hip, "right hip");
  std::array<int, num_joi> joi{};
  for (int k = 0; k < num_joi; ++k) joi[k] = detail::required_joint(motion, map.joi[k], "joint of interest");

  // Facing from the standing skeleton (the rest pose, else the first frame): the hips give left, the
  // file convention gives up.
  require(options.bvh_up.allFinite() && options.bvh_up.norm() > ScalarTraits<S>::dummy_precision(),
          "human motion: bvh_up must be a finite non-zero vector");
  const Vector3<S> world_up = options.bvh_up.normalized();
  const detail::StandingPose<S> standing = detail::standing_pose(motion, base, neck, lhip, rhip, world_up);
  const Matrix3X<S>& rest = standing.positions;
  const S tiny = ScalarTraits<S>::dummy_precision() * (S(1) + rest.cwiseAbs().maxCoeff());
  // Up and left in the base joint's own frame (its world frame at rest): C maps the base frame to the
  // robot's axes, Cw = C R0ᵀ the BVH world to them (the same at rest, R0 = I).
  const Matrix3<S>& R0 = standing.base_rotation;
  const Vector3<S> up = R0.transpose() * world_up;
  const Vector3<S> left_raw = R0.transpose() * (rest.col(lhip) - rest.col(rhip));
  const Vector3<S> left_orth = left_raw - left_raw.dot(up) * up;
  require(left_orth.norm() > tiny, "human motion: the hips' left-right axis is vertical or zero at rest and in the first frame: no facing");
  require((rest.col(neck) - rest.col(base)).dot(world_up) > tiny, "human motion: the neck is not above the base at rest nor in the first frame");
  const Vector3<S> left = left_orth.normalized();
  Matrix3<S> C;
  C.row(0) = left.cross(up).transpose();  // forward
  C.row(1) = left.transpose();
  C.row(2) = up.transpose();
  const Matrix3<S> Cw = standing.first_frame ? Matrix3<S>(C * R0.transpose()) : C;

  const int F_in = int(motion.num_frames());
  Matrix3X<S> joi_in(3, Eigen::Index(num_joi) * F_in), neck_in(3, F_in);
  io::BvhPoseTpl<S> pose(motion);
  io::BvhFkOptionsTpl<S> fk_options;
  fk_options.scale = options.scale;
  S max_tilt(0);
  std::vector<S> tilt(std::size_t(F_in), S(0));
  for (int f = 0; f < F_in; ++f) {
    io::bvh_fk(motion, std::size_t(f), pose, fk_options);
    const Vector3<S> origin = pose.positions.col(base);
    // The pelvis rotation in robot-world axes (BVH world → robot world is C).
    const Matrix3<S> Rw = Cw * pose.rotations[std::size_t(base)] * C.transpose();
    tilt[std::size_t(f)] = std::acos(std::clamp(Rw(2, 2), S(-1), S(1)));
    Matrix3<S> M;  // BVH world offset → output coordinates
    if (options.root == RootRemoval::full) {
      M = C * pose.rotations[std::size_t(base)].transpose();
    } else {
      // Heading of the pelvis's forward axis; its left axis when forward points (nearly) straight up or down.
      const Vector3<S> fwd = Rw.col(0), lft = Rw.col(1);
      const S heading = std::hypot(fwd.x(), fwd.y()) > ScalarTraits<S>::small_angle() ? std::atan2(fwd.y(), fwd.x())
                                                               : std::atan2(lft.y(), lft.x()) - ScalarTraits<S>::pi() / S(2);
      M = Eigen::AngleAxis<S>(-heading, Vector3<S>::UnitZ()).toRotationMatrix() * Cw;
    }
    for (int k = 0; k < num_joi; ++k)
      joi_in.col(Eigen::Index(num_joi) * f + k) = M * (pose.positions.col(joi[k]) - origin);
    neck_in.col(f) = M * (pose.positions.col(neck) - origin);
  }

  HumanMotionTpl<S> out;
  out.source_frames = F_in;
  out.facing = Cw;
  int first = 0;
  if (options.drop_tpose && detail::is_tpose(joi_in.leftCols(num_joi), options.tpose_tolerance)) {
    out.tpose_dropped = true;
    first = 1;
  }
  const int kept = F_in - first;
  require(kept >= 1, "human motion: no frame left after dropping the T-pose");
  for (int f = first; f < F_in; ++f) max_tilt = std::max(max_tilt, tilt[std::size_t(f)]);
  out.max_pelvis_tilt = max_tilt;

  if (options.fps == S(0)) {
    out.frame_time = motion.frame_time;
    out.joi = joi_in.rightCols(Eigen::Index(num_joi) * kept);
    out.neck = neck_in.rightCols(kept);
    return out;
  }
  // Linear interpolation of positions at t_k = k / fps over [t_first, t_last].
  const S dt_in = motion.frame_time, dt_out = S(1) / options.fps;
  const S duration = dt_in * S(kept - 1);
  const int F_out = int(std::floor(duration / dt_out + S(1e-6))) + 1;
  out.frame_time = dt_out;
  out.joi.resize(3, Eigen::Index(num_joi) * F_out);
  out.neck.resize(3, F_out);
  for (int k = 0; k < F_out; ++k) {
    const S u = S(k) * dt_out / dt_in;  // position in input frames (from `first`)
    const int i0 = std::min(int(std::floor(u)), kept - 1);
    const int i1 = std::min(i0 + 1, kept - 1);
    const S a = std::clamp(u - S(i0), S(0), S(1));
    const int f0 = first + i0, f1 = first + i1;
    out.joi.middleCols(Eigen::Index(num_joi) * k, num_joi) =
        (S(1) - a) * joi_in.middleCols(Eigen::Index(num_joi) * f0, num_joi) +
        a * joi_in.middleCols(Eigen::Index(num_joi) * f1, num_joi);
    out.neck.col(k) = (S(1) - a) * neck_in.col(f0) + a * neck_in.col(f1);
  }
  return out;
}

// Several prepared motions as one, frames one after another (for a viewer of a motion set); the
// scalars are the first motion's, except source_frames (summed) and max_pelvis_tilt (the largest).
// Throws InvalidArgument for an empty list.
template <class S>
HumanMotionTpl<S> concatenate(const std::vector<HumanMotionTpl<S>>& parts) {
  require(!parts.empty(), "concatenate: no motions");
  HumanMotionTpl<S> m = parts.front();
  int F = 0;
  for (const auto& p : parts) F += p.num_frames();
  m.joi.resize(3, Eigen::Index(num_joi) * F);
  m.neck.resize(3, F);
  m.source_frames = 0;
  int f0 = 0;
  for (const auto& p : parts) {
    m.joi.middleCols(Eigen::Index(num_joi) * f0, Eigen::Index(num_joi) * p.num_frames()) = p.joi;
    m.neck.middleCols(f0, p.num_frames()) = p.neck;
    m.source_frames += p.source_frames;
    m.max_pelvis_tilt = std::max(m.max_pelvis_tilt, p.max_pelvis_tilt);
    f0 += p.num_frames();
  }
  return m;
}

// human_motion() of the BVH file at `path` (io::load_bvh errors propagate).
template <class S = double>
HumanMotionTpl<S> load_human_motion(const std::string& path, const HumanOptionsTpl<S>& options = {}) {
  return human_motion(io::load_bvh<S>(path), options);
}

}  // namespace lego::retarget

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_HUMAN_INSTANCES(prefix) prefix template retarget::HumanMotionTpl<double> retarget::human_motion(const io::BvhMotionTpl<double>&, const retarget::HumanOptionsTpl<double>&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_HUMAN_INSTANCES(extern)
}  // namespace lego
#endif
