// retarget/ and pipeline/objective: a robot retargeted onto its own motion recovers it; the human
// side of the three CMU motions is in metres, z up, facing +x, in the pelvis frame; the objective is
// deterministic, thread-safe, allocation-free per frame and NaN-free on degenerate designs.
#define BOOST_TEST_MODULE retarget
#include "support/count_allocations.hpp"  // first: it configures Eigen

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <regex>
#include <sstream>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "lego/core/rng.hpp"
#include "lego/design/curation.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/io/bvh.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"
#include "lego/retarget/targets.hpp"
#include "support/random_models.hpp"

using namespace lego;

namespace {

const std::string motions_dir = std::string(LEGO_SHARED_DATA_DIR) + "/motions/";
const char* const motion_names[] = {"141_16", "18_15", "79_02"};

bool have_motions() {
  return bool(std::ifstream(motions_dir + "141_16.bvh"));
}

const std::vector<retarget::HumanMotion>& real_motions() {
  static const std::vector<retarget::HumanMotion> motions = [] {
    std::vector<retarget::HumanMotion> m;
    for (const char* name : motion_names) m.push_back(retarget::load_human_motion(motions_dir + name + ".bvh"));
    return m;
  }();
  return motions;
}

// Smooth joint trajectories from the neutral pose: q_j(t) = s_j a_j (1 - cos ω_j t), within limits
// (a_j is a quarter of the room towards the side with more room, at most 45°).
Eigen::MatrixXd smooth_trajectory(const kinematics::Model& model, Rng& rng, int frames, double fps,
                                  const std::vector<std::string>& frozen) {
  const int n = model.num_joints();
  Eigen::MatrixXd Q(n, frames);
  for (int j = 0; j < n; ++j) {
    const auto& J = model.joint(j);
    bool freeze = false;
    for (const auto& name : frozen) freeze = freeze || J.name == name;
    const double up = std::min(J.upper, 1.6), down = std::min(-J.lower, 1.6);
    const double sign = up >= down ? 1.0 : -1.0;
    const double amplitude = freeze ? 0.0 : 0.25 * std::max(up, down);
    const double omega = rng.uniform(0.6, 1.8);
    for (int f = 0; f < frames; ++f) Q(j, f) = sign * amplitude * (1 - std::cos(omega * f / fps));
  }
  return Q;
}

// The model's JOI along a joint trajectory, as a "human" motion (base = the model's base, the origin).
retarget::HumanMotion record(const kinematics::Model& model, const Eigen::MatrixXd& Q, double fps) {
  kinematics::Data data(model);
  const auto frames = retarget::find_joi_frames(model);
  retarget::HumanMotion h;
  h.frame_time = 1 / fps;
  h.joi.resize(3, 6 * Q.cols());
  h.neck.resize(3, Q.cols());
  for (int f = 0; f < Q.cols(); ++f) {
    kinematics::fk(model, data, Q.col(f));
    for (int k = 0; k < 6; ++k) h.joi.col(6 * f + k) = data.frame_pose[frames[k]].p;
    h.neck.col(f) = (h.joi.col(6 * f) + h.joi.col(6 * f + 3)) / 2;
  }
  return h;
}

// The decoded design (decode(encode(robot))) of every curated robot whose files are present.
std::vector<std::pair<std::string, design::DecodedDesign>> decoded_curated_robots() {
  std::vector<std::pair<std::string, design::DecodedDesign>> out;
  for (const design::CuratedRobot& r : design::load_curated_robots(std::string(LEGO_SOURCE_DIR) + "/data/curation",
                                                                   std::string(LEGO_SHARED_DATA_DIR) + "/robots"))
    out.emplace_back(r.curation.robot, design::decode_screw(design::half_vector(design::encode_screw(r))));
  return out;
}

// The joints whose motion keeps every chain segment (base → neck → shoulder → elbow → wrist) rigid,
// found numerically: moving the joint alone by ±0.7 rad changes no segment length.
std::vector<std::string> joints_breaking_segments(const kinematics::Model& model) {
  kinematics::Data data(model);
  std::vector<std::string> breaking;
  auto lengths = [&](const Eigen::VectorXd& q) {
    const auto seg = retarget::robot_segments(model, data, q);
    Eigen::VectorXd l(7);
    l << seg.base_neck, seg.arm[0][0], seg.arm[0][1], seg.arm[0][2], seg.arm[1][0], seg.arm[1][1], seg.arm[1][2];
    return l;
  };
  const Eigen::VectorXd q0 = model.reference_configuration(), l0 = lengths(q0);
  for (int j = 0; j < model.num_joints(); ++j) {
    for (double dq : {-0.7, 0.7}) {
      Eigen::VectorXd q = q0;
      q[j] += dq;
      if ((lengths(q) - l0).cwiseAbs().maxCoeff() > 1e-9) {
        breaking.push_back(model.joint(j).name);
        break;
      }
    }
  }
  return breaking;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(own_motion)

// Torso pitch sits between the base and the neck, the girdles between the neck and the shoulders, the
// wrist joints between the elbow and the wrist frame: they change the length of a chain segment, which
// scaled directions cannot express. With them frozen every segment is rigid, so the recorded JOI are
// reachable by the targets exactly.
BOOST_AUTO_TEST_CASE(humanoid_recovers_its_own_random_smooth_motion) {
  const kinematics::Model model = testing::humanoid_upper_body();
  const std::vector<std::string> frozen = {"torso_pitch", "l_girdle", "r_girdle", "l_wrist_pitch", "l_wrist_roll", "r_wrist_pitch", "r_wrist_roll"};
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    const Eigen::MatrixXd Q = smooth_trajectory(model, rng, 90, 15, frozen);
    for (int f = 0; f < Q.cols(); ++f)
      for (int j = 0; j < model.num_joints(); ++j) BOOST_REQUIRE(model.joint(j).within_limits(Q(j, f)));
    const retarget::HumanMotion human = record(model, Q, 15);
    retarget::RetargetWorkspace ws(model);
    retarget::RetargetResult r;
    retarget::retarget(model, ws, human, r);
    const auto e = metrics::pose_errors_mm(r.joi, human.joi, 6);
    BOOST_TEST_MESSAGE("seed " << seed << ": PA-MPJPE " << e.pa_mpjpe << " mm, MPJPE " << e.mpjpe << " mm, converged "
                               << r.ik.count(kinematics::IkStatus::converged) << "/" << r.ik.frames());
    BOOST_TEST(e.pa_mpjpe < 1.0);
    BOOST_TEST(e.mpjpe < 1.0);  // same base, same lengths: not even an alignment is needed
    BOOST_TEST(r.ik.frames() == 90);
    for (int f = 0; f < Q.cols(); ++f)
      for (int j = 0; j < model.num_joints(); ++j) BOOST_TEST(model.joint(j).within_limits(r.joints(j, f)));
  }
}

// Every curated robot, decoded from its 120-D vector, recovers its own motion over the joints that
// keep the segments rigid (the others frozen, as for the humanoid).
BOOST_AUTO_TEST_CASE(decoded_curated_robots_recover_their_own_motion) {
  const auto robots = decoded_curated_robots();
  if (robots.empty()) return;
  int driven_total = 0;
  for (const auto& [id, d] : robots) {
    const std::vector<std::string> frozen = joints_breaking_segments(d.model);
    const int driven = d.model.num_joints() - int(frozen.size());
    driven_total += driven;
    Rng rng(std::hash<std::string>{}(id));
    const Eigen::MatrixXd Q = smooth_trajectory(d.model, rng, 60, 15, frozen);
    const retarget::HumanMotion human = record(d.model, Q, 15);
    retarget::RetargetWorkspace ws(d.model);
    retarget::RetargetResult r;
    retarget::retarget(d.model, ws, human, r);
    // Decoded units are shoulder-to-base distances: 1 mm of a ~0.4 m robot is 2.5e-3.
    const double pa = metrics::pa_mpjpe(r.joi, human.joi, 6);
    BOOST_TEST_MESSAGE(id << ": " << driven << " of " << d.model.num_joints() << " joints driven, PA-MPJPE " << pa
                          << " shoulder-to-base units, converged " << r.ik.count(kinematics::IkStatus::converged) << "/60");
    BOOST_TEST(pa < 2.5e-3, id);
  }
  BOOST_TEST(driven_total > int(robots.size()) * 4);  // most robots drive shoulder and elbow joints
}

// The same in float: every template of retarget/ and the objective instantiated with Scalar = float.
BOOST_AUTO_TEST_CASE(float_humanoid_recovers_its_own_motion) {
  const kinematics::Model model_d = testing::humanoid_upper_body();
  const kinematics::ModelTpl<float> model = model_d.cast<float>();
  Rng rng(5);
  const Eigen::MatrixXd Q = smooth_trajectory(model_d, rng, 45, 15, {"torso_pitch", "l_girdle", "r_girdle", "l_wrist_pitch", "l_wrist_roll", "r_wrist_pitch", "r_wrist_roll"});
  const retarget::HumanMotion h = record(model_d, Q, 15);
  retarget::HumanMotionTpl<float> human;
  human.joi = h.joi.cast<float>();
  human.neck = h.neck.cast<float>();
  human.frame_time = float(h.frame_time);
  pipeline::ObjectiveWorkspaceTpl<float> ws;
  const auto J = pipeline::objective(model, 20, human, ws);
  BOOST_REQUIRE(J.ok());
  BOOST_TEST(J.motions[0].pa_mpjpe_mm < 1.0f);
  BOOST_TEST(J.value == J.motions[0].pa_mpjpe_mm + 3.5f * 20);
  if (!have_motions()) return;
  const auto wave = retarget::load_human_motion<float>(motions_dir + "141_16.bvh");
  BOOST_TEST(wave.num_frames() == 74);
  BOOST_TEST((wave.joi.cast<double>() - real_motions()[0].joi).cwiseAbs().maxCoeff() < 1e-5);
}

// A model driven away from its own motion is not recovered: the test above can fail.
BOOST_AUTO_TEST_CASE(another_motion_is_not_recovered) {
  const kinematics::Model model = testing::humanoid_upper_body();
  Rng rng(7);
  const Eigen::MatrixXd Q = smooth_trajectory(model, rng, 60, 15, {"torso_pitch"});
  retarget::HumanMotion human = record(model, Q, 15);
  // Swap the elbows' and wrists' roles on the left arm: a pose no rigid arm can take.
  for (int f = 0; f < 60; ++f) human.joi.col(6 * f + 2).swap(human.joi.col(6 * f + 1));
  retarget::RetargetWorkspace ws(model);
  retarget::RetargetResult r;
  retarget::retarget(model, ws, human, r);
  BOOST_TEST(metrics::pa_mpjpe_mm(r.joi, human.joi, 6) > 5.0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(targets)

BOOST_AUTO_TEST_CASE(segments_keep_robot_lengths_and_human_directions) {
  const kinematics::Model model = testing::humanoid_upper_body();
  kinematics::Data data(model);
  const auto seg = retarget::robot_segments(model, data, model.reference_configuration());
  BOOST_TEST(seg.base_neck == 0.40, boost::test_tools::tolerance(1e-12));  // shoulders at z = 0.4, y = ±0.2
  BOOST_TEST(seg.arm[0][0] == 0.20, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(seg.arm[1][1] == std::hypot(0.13, 0.24), boost::test_tools::tolerance(1e-12));
  // A "human" twice the robot's size with a bent pose.
  retarget::HumanMotion h;
  h.joi.resize(3, 6);
  h.neck.resize(3, 1);
  h.joi << 0.1, 0.5, 0.9, 0.1, 0.1, 0.1,
           0.4, 0.4, 0.4, -0.4, -0.4, -0.9,
           0.8, 0.8, 1.2, 0.8, 0.3, 0.3;
  h.neck.col(0) << 0, 0, 0.5;
  std::vector<kinematics::IkTarget> t;
  Eigen::Vector3d neck;
  retarget::scaled_direction_targets(seg, h, 0, t, retarget::HumanNeck::shoulder_midpoint, &neck);
  BOOST_REQUIRE(t.size() == 6u);
  const Eigen::Vector3d h_neck(0.1, 0, 0.8);
  BOOST_TEST((neck - 0.4 * h_neck.normalized()).norm() < 1e-12);
  for (int side = 0; side < 2; ++side) {
    Eigen::Vector3d parent = neck, h_parent = h_neck;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = t[3 * side + k].position - parent;
      const Eigen::Vector3d hd = h.joi.col(3 * side + k) - h_parent;
      BOOST_TEST(d.norm() == seg.arm[side][k], boost::test_tools::tolerance(1e-12));
      BOOST_TEST(d.normalized().dot(hd.normalized()) == 1.0, boost::test_tools::tolerance(1e-12));
      BOOST_TEST(t[3 * side + k].frame == seg.frames[3 * side + k]);
      parent = t[3 * side + k].position;
      h_parent = h.joi.col(3 * side + k);
    }
  }
  // The neck joint variant starts the shoulders at the human neck joint's direction instead.
  retarget::scaled_direction_targets(seg, h, 0, t, retarget::HumanNeck::joint, &neck);
  BOOST_TEST((neck - Eigen::Vector3d(0, 0, 0.4)).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(collapsed_human_segment_gives_finite_targets) {
  const kinematics::Model model = testing::humanoid_upper_body();
  kinematics::Data data(model);
  const auto seg = retarget::robot_segments(model, data, model.reference_configuration());
  retarget::HumanMotion h;
  h.joi = Eigen::Matrix3Xd::Zero(3, 6);  // every joint on the pelvis
  h.neck = Eigen::Matrix3Xd::Zero(3, 1);
  std::vector<kinematics::IkTarget> t;
  retarget::scaled_direction_targets(seg, h, 0, t);
  for (const auto& x : t) BOOST_TEST((x.position.allFinite() && x.position.norm() == 0.0));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(human_side)

BOOST_AUTO_TEST_CASE(frame_counts_after_dropping_the_tpose) {
  if (!have_motions()) return;
  const int source[] = {75, 193, 195};
  for (int m = 0; m < 3; ++m) {
    const auto& h = real_motions()[m];
    BOOST_TEST(h.source_frames == source[m]);
    BOOST_TEST(h.tpose_dropped);
    BOOST_TEST(h.num_frames() == source[m] - 1);
    BOOST_TEST(h.frame_time == 1.0 / 15, boost::test_tools::tolerance(1e-4));
    BOOST_TEST(h.joi.allFinite());
  }
  // Without dropping, frame 0 is the T-pose: both arms horizontal and straight within 15°.
  retarget::HumanOptions keep;
  keep.drop_tpose = false;
  const auto all = retarget::load_human_motion(motions_dir + "141_16.bvh", keep);
  BOOST_TEST(all.num_frames() == 75);
  BOOST_TEST(retarget::detail::is_tpose(all.frame(0), deg2rad(15.0)));
  BOOST_TEST(!retarget::detail::is_tpose(all.frame(1), deg2rad(15.0)));
  BOOST_TEST((all.frame(1) - real_motions()[0].frame(0)).norm() == 0.0);
}

// The CMU rest skeleton faces BVH +z with +x on its left: the map to robot axes is (z, x, y).
BOOST_AUTO_TEST_CASE(facing_found_from_the_rest_skeleton) {
  if (!have_motions()) return;
  Eigen::Matrix3d P;
  P << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  for (const auto& h : real_motions()) {
    BOOST_TEST((h.facing - P).norm() < 1e-3);  // CMU hips are level at rest: left is exactly +x
    BOOST_TEST(h.facing.determinant() == 1.0, boost::test_tools::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(metres_z_up_left_is_plus_y) {
  if (!have_motions()) return;
  for (int m = 0; m < 3; ++m) {
    const auto& h = real_motions()[m];
    const io::BvhMotion bvh = io::load_bvh(motions_dir + motion_names[m] + ".bvh");
    const double upper_arm = bvh.joints[bvh.find_joint("LeftForeArm")].offset.norm() * 0.056444;
    for (int f = 0; f < h.num_frames(); ++f) {
      const auto J = h.frame(f);
      BOOST_TEST(h.neck(2, f) > 0.15);  // CMU neck ≈ 0.21 m above the hip centre
      // The spine twists and bends over the pelvis (swimming), so the shoulders only keep their side.
      BOOST_TEST(J(2, 0) > 0.1);
      BOOST_TEST(J(2, 3) > 0.1);
      BOOST_TEST(J(1, 0) > 0.0);  // left shoulder on +y
      BOOST_TEST(J(1, 3) < 0.0);  // right shoulder on -y
      // Segment lengths are the skeleton's, in metres: shoulder width 0.3-0.45 m, the upper arm's offset.
      BOOST_TEST((J.col(0) - J.col(3)).norm() > 0.3);
      BOOST_TEST((J.col(0) - J.col(3)).norm() < 0.45);
      BOOST_TEST((J.col(1) - J.col(0)).norm() == upper_arm, boost::test_tools::tolerance(1e-9));
    }
  }
}

// Facing +x checked on the feet, which the JOI code never sees: mapped as "JOI", the toes are in
// front of the ankles (x larger) in nearly every frame of every motion.
BOOST_AUTO_TEST_CASE(feet_point_forward_so_the_subject_faces_plus_x) {
  if (!have_motions()) return;
  retarget::HumanOptions o;
  o.skeleton.joi = {"LeftFoot", "LeftToeBase", "LeftToeBase_end", "RightFoot", "RightToeBase", "RightToeBase_end"};
  for (const char* name : motion_names) {
    const auto h = retarget::load_human_motion(motions_dir + name + ".bvh", o);
    int forward = 0;
    for (int f = 0; f < h.num_frames(); ++f)
      forward += (h.frame(f)(0, 2) > h.frame(f)(0, 0)) + (h.frame(f)(0, 5) > h.frame(f)(0, 3));
    BOOST_TEST_MESSAGE(name << ": toes ahead of the ankles in " << forward << " of " << 2 * h.num_frames());
    BOOST_TEST(forward > 0.9 * 2 * h.num_frames());
  }
}

// Pelvis frame: wrapping the skeleton in an extra rotating, translating root changes nothing with
// full root removal; a rotation about the vertical changes nothing with yaw removal either.
BOOST_AUTO_TEST_CASE(pelvis_frame_is_invariant_to_the_world_placement) {
  if (!have_motions()) return;
  const io::BvhMotion motion = io::load_bvh(motions_dir + "18_15.bvh");
  auto wrapped = [&](std::vector<io::BvhChannel> channels, std::vector<double> values) {
    io::BvhMotion w = motion;
    io::BvhJoint root;
    root.name = "World";
    root.channels = channels;
    w.joints.insert(w.joints.begin(), root);
    for (std::size_t j = 1; j < w.joints.size(); ++j) {
      w.joints[j].parent += 1;
      w.joints[j].first_channel += channels.size();
    }
    w.num_channels += channels.size();
    w.values.resize(motion.values.rows(), motion.values.cols() + Eigen::Index(channels.size()));
    for (Eigen::Index f = 0; f < w.values.rows(); ++f) {
      for (std::size_t c = 0; c < channels.size(); ++c) w.values(f, Eigen::Index(c)) = values[c] + 3.0 * f;
      w.values.row(f).tail(motion.values.cols()) = motion.values.row(f);
    }
    return w;
  };
  using C = io::BvhChannel;
  for (auto mode : {retarget::RootRemoval::full, retarget::RootRemoval::yaw}) {
    retarget::HumanOptions o;
    o.root = mode;
    const auto ref = retarget::human_motion(motion, o);
    const auto yawed = retarget::human_motion(wrapped({C::x_position, C::z_position, C::y_rotation}, {40, -25, 33}), o);
    BOOST_TEST((yawed.joi - ref.joi).cwiseAbs().maxCoeff() < 1e-9);
    const auto tilted = retarget::human_motion(wrapped({C::x_position, C::x_rotation, C::z_rotation}, {40, 20, -12}), o);
    const double change = (tilted.joi - ref.joi).cwiseAbs().maxCoeff();
    if (mode == retarget::RootRemoval::full)
      BOOST_TEST(change < 1e-9);
    else
      BOOST_TEST(change > 0.01);  // tilt is kept in yaw mode: the check can tell the two apart
  }
}

BOOST_AUTO_TEST_CASE(resampling_interpolates_positions) {
  if (!have_motions()) return;
  retarget::HumanOptions o;
  o.fps = 30;
  const auto& h15 = real_motions()[0];
  const auto h30 = retarget::load_human_motion(motions_dir + "141_16.bvh", o);
  BOOST_TEST(h30.num_frames() == 2 * h15.num_frames() - 1);
  BOOST_TEST(h30.frame_time == 1.0 / 30, boost::test_tools::tolerance(1e-12));
  double worst_even = 0, worst_mid = 0;
  for (int f = 0; f + 1 < h15.num_frames(); ++f) {
    // Frame times are 0.0666668 s, not exactly 1/15: allow the drift of 74 frames (≈ 2e-5 frame).
    worst_even = std::max(worst_even, (h30.frame(2 * f) - h15.frame(f)).cwiseAbs().maxCoeff());
    worst_mid = std::max(worst_mid, (h30.frame(2 * f + 1) - (h15.frame(f) + h15.frame(f + 1)) / 2).cwiseAbs().maxCoeff());
  }
  BOOST_TEST(worst_even < 1e-4);
  BOOST_TEST(worst_mid < 1e-4);
}

BOOST_AUTO_TEST_CASE(missing_joint_is_named) {
  if (!have_motions()) return;
  retarget::HumanOptions o;
  o.skeleton.neck = "Collar";
  BOOST_CHECK_EXCEPTION(retarget::load_human_motion(motions_dir + "141_16.bvh", o), InvalidArgument,
                        [](const InvalidArgument& e) { return std::string(e.what()).find("'Collar'") != std::string::npos; });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(objective)

BOOST_AUTO_TEST_CASE(value_is_pa_sum_plus_joint_penalty) {
  if (!have_motions()) return;
  const kinematics::Model model = testing::humanoid_upper_body();
  pipeline::ObjectiveWorkspace ws;
  const auto J = pipeline::objective(model, 20, real_motions(), ws);
  BOOST_REQUIRE(J.ok());
  double sum = 0;
  for (const auto& m : J.motions) {
    BOOST_TEST(std::isfinite(m.pa_mpjpe_mm));
    BOOST_TEST(m.pa_mpjpe_mm > 0);
    BOOST_TEST(m.mpjpe_mm >= m.pa_mpjpe_mm);  // the alignment can only lower the error
    BOOST_TEST(m.ik.frames() == m.frames);
    sum += m.pa_mpjpe_mm;
  }
  BOOST_TEST(J.value == sum + 3.5 * 20);
  const auto J1 = pipeline::objective(model, 20, real_motions()[1], ws);
  BOOST_TEST(J1.value == J.motions[1].pa_mpjpe_mm + 3.5 * 20);
  // PA-MPJPE recomputed from the kept trajectories agrees.
  BOOST_TEST(J1.motions[0].pa_mpjpe_mm == metrics::pa_mpjpe_mm(ws.results[0].joi, real_motions()[1].joi, 6));
}

BOOST_AUTO_TEST_CASE(deterministic_and_identical_from_two_threads) {
  if (!have_motions()) return;
  // Several designs: the humanoid and variants with scaled arms.
  std::vector<kinematics::Model> designs;
  for (double s : {1.0, 0.8, 1.25, 0.6}) {
    const kinematics::Model h = testing::humanoid_upper_body();
    std::vector<kinematics::Joint> joints = h.joints();
    std::vector<kinematics::Frame> frames = h.frames();
    for (auto& j : joints) j.anchor.z() *= s;
    for (auto& f : frames) f.pose.p.z() *= s;
    designs.emplace_back(joints, frames);
  }
  std::vector<double> one(designs.size()), two(designs.size());
  {
    pipeline::ObjectiveWorkspace ws;
    for (std::size_t d = 0; d < designs.size(); ++d) one[d] = pipeline::objective(designs[d], 20, real_motions(), ws).value;
    BOOST_TEST(pipeline::objective(designs[0], 20, real_motions(), ws).value == one[0]);  // repeatable
  }
  auto worker = [&](std::size_t first) {
    pipeline::ObjectiveWorkspace ws;
    for (std::size_t d = first; d < designs.size(); d += 2) two[d] = pipeline::objective(designs[d], 20, real_motions(), ws).value;
  };
  std::thread t(worker, 1);
  worker(0);
  t.join();
  for (std::size_t d = 0; d < designs.size(); ++d) BOOST_TEST(one[d] == two[d]);
  BOOST_TEST(one[0] != one[1]);  // the designs differ, so equality above means something
}

BOOST_AUTO_TEST_CASE(no_allocation_per_frame) {
  const kinematics::Model model = testing::humanoid_upper_body();
  Rng rng(11);
  const Eigen::MatrixXd Q = smooth_trajectory(model, rng, 120, 15, {});
  const retarget::HumanMotion human = record(model, Q, 15);
  retarget::RetargetWorkspace ws(model);
  retarget::RetargetResult r;
  retarget::retarget(model, ws, human, r);  // sizes the result
  {
    testing::AllocationCounter counter;
    retarget::retarget(model, ws, human, r);
    BOOST_TEST(counter.count() == 0);
  }
  // The objective allocates per design, not per frame: the same count for 30 and 120 frames.
  retarget::HumanMotion short_motion = human;
  short_motion.joi = human.joi.leftCols(6 * 30);
  short_motion.neck = human.neck.leftCols(30);
  std::vector<retarget::HumanMotion> set_long = {human, human, human}, set_short = {short_motion, short_motion, short_motion};
  auto allocations = [&](const std::vector<retarget::HumanMotion>& set) {
    pipeline::ObjectiveWorkspace ows;
    pipeline::objective(model, 20, set, ows);
    testing::AllocationCounter counter;
    pipeline::objective(model, 20, set, ows);
    return counter.count();
  };
  const long long_count = allocations(set_long), short_count = allocations(set_short);
  BOOST_TEST(long_count == short_count);
  BOOST_TEST_MESSAGE("objective: " << long_count << " allocations per design (3 motions)");
}

BOOST_AUTO_TEST_CASE(design_vector_overload_reports_failures_as_infinity) {
  if (!have_motions()) return;
  pipeline::ObjectiveWorkspace ws;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(120);
  const auto zero = pipeline::objective(x, real_motions(), ws);  // no joints: JOI at the base
  BOOST_TEST(zero.ok());
  BOOST_TEST(zero.n_tot == 0);
  BOOST_TEST(std::isfinite(zero.value));
  x[3] = std::nan("");
  const auto bad = pipeline::objective(x, real_motions(), ws);
  BOOST_TEST(!bad.ok());
  BOOST_TEST(bad.value == std::numeric_limits<double>::infinity());
  BOOST_TEST(bad.failure.find("finite") != std::string::npos);
  const auto short_vector = pipeline::objective(Eigen::VectorXd::Zero(119), real_motions(), ws);
  BOOST_TEST(short_vector.value == std::numeric_limits<double>::infinity());
  BOOST_TEST(short_vector.failure.find("120") != std::string::npos);
  // A decoded curated robot scores like its decoded Model.
  const auto robots = decoded_curated_robots();
  if (robots.empty()) return;
  const auto& d = robots.front().second;
  const auto J = pipeline::objective(d.model, d.n_tot, real_motions(), ws);
  BOOST_TEST(J.ok());
  BOOST_TEST(J.n_tot == d.n_tot);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(degenerate_designs)

BOOST_AUTO_TEST_CASE(model_without_joints_is_scored_finitely) {
  if (!have_motions()) return;
  std::vector<kinematics::Frame> frames;
  for (auto name : design::joi_frames) {
    const double y = name[0] == 'l' ? 0.2 : -0.2;
    frames.push_back({std::string(name), -1, SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, y, 0.4))});
  }
  const kinematics::Model model({}, frames);
  pipeline::ObjectiveWorkspace ws;
  const auto J = pipeline::objective(model, 0, real_motions(), ws);
  BOOST_TEST(J.ok());
  BOOST_TEST(std::isfinite(J.value));
  for (const auto& m : J.motions) BOOST_TEST(m.ik.count(kinematics::IkStatus::unreachable) == m.frames);
}

BOOST_AUTO_TEST_CASE(zero_length_segments_are_scored_finitely) {
  if (!have_motions()) return;
  // Every JOI frame on one joint at the base: all segments have length 0.
  kinematics::Joint j;
  j.name = "yaw";
  j.limited = true;
  j.lower = -1;
  j.upper = 1;
  std::vector<kinematics::Frame> frames;
  for (auto name : design::joi_frames) frames.push_back({std::string(name), 0, SE3()});
  const kinematics::Model model({j}, frames);
  pipeline::ObjectiveWorkspace ws;
  const auto J = pipeline::objective(model, 1, real_motions(), ws);
  BOOST_TEST(J.ok());
  BOOST_TEST(std::isfinite(J.value));
  BOOST_TEST(ws.results[0].joi.allFinite());
  BOOST_TEST(ws.results[0].joints.allFinite());
}

BOOST_AUTO_TEST_CASE(model_without_joi_frames_is_refused) {
  const kinematics::Model model(std::vector<kinematics::Joint>{}, {});
  BOOST_CHECK_THROW(retarget::RetargetWorkspace{model}, InvalidArgument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(example)

// retarget_motion writes its files and ends with the documented summary line, whose numbers match
// metrics.txt; the viewer is one self-contained file (no network).
BOOST_AUTO_TEST_CASE(retarget_motion_humanoid_on_the_wave) {
  const std::string binary = std::string(LEGO_BINARY_DIR) + "/examples/retarget_motion";
  if (!have_motions() || !std::filesystem::exists(binary)) return;
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "lego_test_retarget_motion";
  std::filesystem::create_directories(out);
  const std::string command = binary + " --humanoid --motion " + motions_dir + "141_16.bvh --out " + out.string();
  FILE* pipe = popen(command.c_str(), "r");
  BOOST_REQUIRE(pipe);
  std::string text;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) text.append(buf, n);
  BOOST_TEST(pclose(pipe) == 0);
  std::string last = text.substr(0, text.size() - 1);
  last = last.substr(last.find_last_of('\n') + 1);
  std::smatch m;
  BOOST_REQUIRE(std::regex_match(last, m, std::regex(R"(PA-MPJPE_mm=([0-9.]+) MPJPE_mm=([0-9.]+) N_tot=20 frames=74)")));
  // Same PA-MPJPE as the library computes.
  pipeline::ObjectiveWorkspace ws;
  const auto J = pipeline::objective(testing::humanoid_upper_body(), 20, real_motions()[0], ws);
  BOOST_TEST(std::stod(m[1].str()) == J.motions[0].pa_mpjpe_mm, boost::test_tools::tolerance(1e-5));
  for (const char* f : {"joints.csv", "joi_human.csv", "joi_robot.csv", "metrics.txt", "viewer.html"})
    BOOST_TEST(std::filesystem::file_size(out / f) > 100u, f);
  std::ifstream html(out / "viewer.html");
  std::stringstream ss;
  ss << html.rdbuf();
  BOOST_TEST(ss.str().find("http") == std::string::npos);  // nothing fetched
  BOOST_TEST(ss.str().find("<canvas") != std::string::npos);
  // joints.csv: header + one row per frame.
  std::ifstream joints(out / "joints.csv");
  int rows = 0;
  for (std::string line; std::getline(joints, line);) ++rows;
  BOOST_TEST(rows == 75);
}

BOOST_AUTO_TEST_SUITE_END()
