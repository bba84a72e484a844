// retarget/ and pipeline/objective: a robot retargeted onto its own motion recovers it; the human
// side of the three CMU motions is in metres, z up, facing +x, in the pelvis frame; the objective is
// deterministic, thread-safe, allocation-free per frame and NaN-free on degenerate designs; BVH
// naming families and units (retarget/skeleton.hpp, below).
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
#include "lego/pipeline/motion_file.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"
#include "lego/retarget/targets.hpp"
#include "support/random_models.hpp"
#include <array>
#include <iterator>
#include <string_view>
#include "lego/core/number.hpp"
#include "lego/io/csv.hpp"
#include "lego/retarget/skeleton.hpp"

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

// The torque term: computing torques leaves J as it was at λ_τ = 0 (bit for bit), each motion's peak
// is the largest |τ| of trajectory_torques on the design's body at the stated size, and λ_τ adds
// λ_τ · Σ peaks; a bigger robot needs more torque (mass ∝ L³, lever ∝ L).
BOOST_AUTO_TEST_CASE(torque_term) {
  std::vector<retarget::HumanMotion> motions;
  for (const char* id : {"141_16", "18_15"})
    motions.push_back(pipeline::load_motion_file(std::string(LEGO_SOURCE_DIR) + "/data/motions/" + id + "_joi.csv"));
  const kinematics::Model model = testing::humanoid_upper_body();
  pipeline::ObjectiveWorkspace ws;
  const auto plain = pipeline::objective(model, 20, motions, ws);
  pipeline::ObjectiveOptions o;
  o.torques = true;
  const auto with = pipeline::objective(model, 20, motions, ws, o);
  BOOST_TEST(with.value == plain.value);
  BOOST_TEST(with.peak_torque > 0.0);
  double sum = 0;
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const kinematics::Model body = design::design_dynamic_model(model, 0.124 / design::base_to_neck_length(model));
    kinematics::Data data(body);
    dynamics::TrajectoryTorques t;
    dynamics::trajectory_torques(body, data, ws.results[m].joints, motions[m].frame_time, dynamics::standard_gravity(), t);
    BOOST_TEST(with.motions[m].peak_torque == t.peak.maxCoeff());
    BOOST_TEST(with.motions[m].peak_torque == t.tau.row(with.motions[m].peak_torque_joint).cwiseAbs().maxCoeff());
    sum += t.peak.maxCoeff();
  }
  BOOST_TEST(with.peak_torque == sum, boost::test_tools::tolerance(1e-14));
  o.lambda_torque = 10;
  const auto weighted = pipeline::objective(model, 20, motions, ws, o);
  BOOST_TEST(weighted.value == plain.value + 10 * sum, boost::test_tools::tolerance(1e-12));
  o.lambda_torque = 0;
  o.torque_base_to_neck = 0.5;
  BOOST_TEST(pipeline::objective(model, 20, motions, ws, o).peak_torque > 10 * with.peak_torque);  // (0.5 / 0.124)^4 ≈ 264
  pipeline::ObjectiveOptions bad;
  bad.lambda_torque = 1;  // without torques
  BOOST_CHECK_THROW(pipeline::objective(model, 20, motions, ws, bad), InvalidArgument);
}

// With torque budgets the torque term is the peak torque ratio: per motion the largest peak / budget
// of the joints with a budget (the dataset's, at the stated size), and λ_τ weighs that. The ratio
// hardly depends on the size the design is given (gravity torques and budgets both grow as L⁴, the
// inertial ones as L⁵), the torques in N·m do.
BOOST_AUTO_TEST_CASE(torque_budget_ratio) {
  std::vector<retarget::HumanMotion> motions;
  for (const char* id : {"141_16", "18_15"})
    motions.push_back(pipeline::load_motion_file(std::string(LEGO_SOURCE_DIR) + "/data/motions/" + id + "_joi.csv"));
  const io::CsvTable screw = io::load_csv_table(std::string(LEGO_SOURCE_DIR) + "/data/robots_screw.csv");
  const design::DecodedDesign d = design::decode_screw(screw.values.row(0).transpose());
  const design::TorqueBudgets budgets = design::load_torque_budgets(std::string(LEGO_SOURCE_DIR) + "/data/torque_budgets.csv");
  pipeline::ObjectiveWorkspace ws;
  const auto plain = pipeline::objective(d.model, d.n_tot, motions, ws);
  pipeline::ObjectiveOptions o;
  o.torques = true;
  o.torque_budgets = budgets;
  const auto J = pipeline::objective(d.model, d.n_tot, motions, ws, o);
  BOOST_REQUIRE(J.ok());
  BOOST_TEST(J.value == plain.value);
  const Eigen::VectorXd b = design::joint_torque_budgets(d.model, budgets, 0.124);
  BOOST_TEST((b.array() > 0).all());  // every slot of the dataset has a budget
  const kinematics::Model body = design::design_dynamic_model(d.model, 0.124 / design::base_to_neck_length(d.model));
  kinematics::Data data(body);
  double sum = 0;
  for (std::size_t m = 0; m < motions.size(); ++m) {
    dynamics::TrajectoryTorques t;
    dynamics::trajectory_torques(body, data, ws.results[m].joints, motions[m].frame_time, dynamics::standard_gravity(), t);
    Eigen::Index j = 0;
    const double ratio = (t.peak.array() / b.array()).maxCoeff(&j);
    BOOST_TEST(J.motions[m].peak_torque_ratio == ratio);
    BOOST_TEST(J.motions[m].peak_ratio_joint == int(j));
    BOOST_TEST(J.motions[m].peak_torque == t.peak.maxCoeff());
    sum += ratio;
  }
  BOOST_TEST(J.peak_torque_ratio == sum, boost::test_tools::tolerance(1e-14));
  o.lambda_torque = 10;
  BOOST_TEST(pipeline::objective(d.model, d.n_tot, motions, ws, o).value == plain.value + 10 * sum, boost::test_tools::tolerance(1e-12));
  o.lambda_torque = 0;
  o.torque_base_to_neck = 0.5;
  const auto big = pipeline::objective(d.model, d.n_tot, motions, ws, o);
  BOOST_TEST(big.peak_torque > 100 * J.peak_torque);
  BOOST_TEST(big.peak_torque_ratio > J.peak_torque_ratio * 0.124 / 0.5);
  BOOST_TEST(big.peak_torque_ratio < J.peak_torque_ratio * 0.5 / 0.124);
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
  BOOST_REQUIRE(std::regex_match(last, m, std::regex(R"(PA-MPJPE_mm=([0-9.]+) MPJPE_mm=([0-9.]+) N_tot=20 frames=74 collisions=[0-9]+ min_clearance_mm=-?[0-9.e+-]+ peak_torque_Nm=[0-9.e+-]+)")));
  // Same PA-MPJPE as the library computes.
  pipeline::ObjectiveWorkspace ws;
  const auto J = pipeline::objective(testing::humanoid_upper_body(), 20, real_motions()[0], ws);
  BOOST_TEST(std::stod(m[1].str()) == J.motions[0].pa_mpjpe_mm, boost::test_tools::tolerance(1e-5));
  for (const char* f : {"joints.csv", "joi_human.csv", "joi_robot.csv", "metrics.txt", "viewer.html", "robot.xml", "qpos.csv", "collisions.csv", "tau.csv"})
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

// ---- retarget/skeleton.hpp ----
// retarget/skeleton.hpp: a BVH of any known naming family and length unit gives the same human motion
// and the same objective J as the CMU file it was converted from; unknown skeletons fail with the
// closest family, the missing roles and the nearest joint names, and are served by a map file.
// Every member of the class templates compiles for both scalars.
template struct lego::retarget::DetectedUnitTpl<float>;
template struct lego::retarget::DetectedUnitTpl<double>;

namespace skeleton_cases {

using namespace lego;
namespace fs = std::filesystem;

namespace {

const std::string motions_dir = std::string(LEGO_SHARED_DATA_DIR) + "/motions/";
const char* const motion_names[] = {"141_16", "18_15", "79_02"};

bool have_motions() { return bool(std::ifstream(motions_dir + "141_16.bvh")); }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Synthetic skeletons: 17 joints (19 with hands) in a y-up, +x-left T-pose 1.77 m tall, written in
// any unit, named by slot.
enum Slot { base, spine, chest, neck, head, l_collar, l_shoulder, l_elbow, l_wrist, r_collar, r_shoulder, r_elbow, r_wrist,
            l_hip, l_knee, r_hip, r_knee, l_hand, r_hand, num_slots };
using Names = std::array<std::string, num_slots>;

Names names(std::initializer_list<const char*> first17, const char* lhand = "", const char* rhand = "") {
  Names n;
  std::size_t i = 0;
  for (const char* s : first17) n[i++] = s;
  n[l_hand] = lhand;
  n[r_hand] = rhand;
  return n;
}

Names prefixed(const std::string& prefix, Names n) {
  for (auto& s : n)
    if (!s.empty()) s = prefix + s;
  return n;
}

const Names motionbuilder_names = names({"Hips", "Spine", "Spine1", "Neck", "Head", "LeftShoulder", "LeftArm", "LeftForeArm",
                                         "LeftHand", "RightShoulder", "RightArm", "RightForeArm", "RightHand", "LeftUpLeg",
                                         "LeftLeg", "RightUpLeg", "RightLeg"});
const Names daz_names = names({"hip", "abdomen", "chest", "neck", "head", "lCollar", "lShldr", "lForeArm", "lHand", "rCollar",
                               "rShldr", "rForeArm", "rHand", "lThigh", "lShin", "rThigh", "rShin"});
const Names genesis_names = names({"hip", "abdomenLower", "chestUpper", "neckLower", "head", "lCollar", "lShldrBend",
                                   "lForearmBend", "lHand", "rCollar", "rShldrBend", "rForearmBend", "rHand", "lThighBend",
                                   "lShin", "rThighBend", "rShin"});
const Names asf_names = names({"root", "lowerback", "thorax", "lowerneck", "head", "lclavicle", "lhumerus", "lradius", "lwrist",
                               "rclavicle", "rhumerus", "rradius", "rwrist", "lfemur", "ltibia", "rfemur", "rtibia"},
                              "lhand", "rhand");
const Names smpl_names = names({"Pelvis", "Spine1", "Spine3", "Neck", "Head", "L_Collar", "L_Shoulder", "L_Elbow", "L_Wrist",
                                "R_Collar", "R_Shoulder", "R_Elbow", "R_Wrist", "L_Hip", "L_Knee", "R_Hip", "R_Knee"});
const Names smplx_names = names({"pelvis", "spine1", "spine3", "neck", "head", "left_collar", "left_shoulder", "left_elbow",
                                 "left_wrist", "right_collar", "right_shoulder", "right_elbow", "right_wrist", "left_hip",
                                 "left_knee", "right_hip", "right_knee"});
const Names biped_names = names({"Bip01 Pelvis", "Bip01 Spine", "Bip01 Spine1", "Bip01 Neck", "Bip01 Head", "Bip01 L Clavicle",
                                 "Bip01 L UpperArm", "Bip01 L Forearm", "Bip01 L Hand", "Bip01 R Clavicle", "Bip01 R UpperArm",
                                 "Bip01 R Forearm", "Bip01 R Hand", "Bip01 L Thigh", "Bip01 L Calf", "Bip01 R Thigh",
                                 "Bip01 R Calf"});

// BVH text of the synthetic skeleton, offsets in units of `unit_m` metres; two frames, both the rest
// pose. With `x_up` the rest skeleton stands along +x (y → x, x → -y).
std::string synthetic_bvh(const Names& n, double unit_m = 0.01, bool x_up = false) {
  std::string s = "HIERARCHY\n";
  int depth = 0;
  auto indent = [&] { s.append(std::size_t(2 * depth), ' '); };
  auto offset = [&](double x, double y, double z) {
    return x_up ? format_number(y / unit_m) + " " + format_number(-x / unit_m) + " " + format_number(z / unit_m)
                : format_number(x / unit_m) + " " + format_number(y / unit_m) + " " + format_number(z / unit_m);
  };
  auto open = [&](const std::string& kw, const std::string& name, double x, double y, double z, bool root = false) {
    indent();
    s += kw + " " + name + "\n";
    indent();
    s += "{\n";
    ++depth;
    indent();
    s += "OFFSET " + offset(x, y, z) + "\n";
    indent();
    s += root ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
              : "CHANNELS 3 Zrotation Xrotation Yrotation\n";
  };
  auto end_site = [&](double x, double y, double z) {
    indent();
    s += "End Site\n";
    indent();
    s += "{\n";
    indent();
    s += "  OFFSET " + offset(x, y, z) + "\n";
    indent();
    s += "}\n";
  };
  auto close = [&] {
    --depth;
    indent();
    s += "}\n";
  };
  int channels = 6;
  open("ROOT", n[base], 0, 0, 0, true);
  for (int side : {0, 1}) {
    const double x = side == 0 ? 1 : -1;
    open("JOINT", n[side == 0 ? l_hip : r_hip], 0.1 * x, -0.05, 0);
    open("JOINT", n[side == 0 ? l_knee : r_knee], 0, -0.42, 0);
    end_site(0, -0.45, 0);
    close();
    close();
    channels += 6;
  }
  open("JOINT", n[spine], 0, 0.1, 0);
  open("JOINT", n[chest], 0, 0.25, 0);
  open("JOINT", n[neck], 0, 0.2, 0);
  open("JOINT", n[head], 0, 0.1, 0);
  end_site(0, 0.2, 0);
  close();
  close();
  channels += 12;
  for (int side : {0, 1}) {
    const double x = side == 0 ? 1 : -1;
    open("JOINT", n[side == 0 ? l_collar : r_collar], 0.05 * x, 0.15, 0);
    open("JOINT", n[side == 0 ? l_shoulder : r_shoulder], 0.12 * x, 0, 0);
    open("JOINT", n[side == 0 ? l_elbow : r_elbow], 0.28 * x, 0, 0);
    open("JOINT", n[side == 0 ? l_wrist : r_wrist], 0.25 * x, 0, 0);
    channels += 12;
    const std::string& hand = n[side == 0 ? l_hand : r_hand];
    if (!hand.empty()) {
      open("JOINT", hand, 0.02 * x, 0, 0);
      channels += 3;
    }
    end_site(0.08 * x, 0, 0);
    if (!hand.empty()) close();
    close();
    close();
    close();
    close();
  }
  close();  // chest
  close();  // spine
  close();  // root
  s += "MOTION\nFrames: 2\nFrame Time: 0.0333333\n";
  for (int f = 0; f < 2; ++f) {
    for (int c = 0; c < channels; ++c) s += c == 1 ? format_number(0.95 / unit_m) + " " : "0 ";
    s.back() = '\n';
  }
  return s;
}

// The map the synthetic skeleton `n` should give.
retarget::SkeletonMap expected_map(const Names& n) {
  retarget::SkeletonMap m;
  m.base = n[base];
  m.neck = n[neck];
  m.left_hip = n[l_hip];
  m.right_hip = n[r_hip];
  m.joi = {n[l_shoulder], n[l_elbow], n[l_wrist], n[r_shoulder], n[r_elbow], n[r_wrist]};
  return m;
}

void check_map(const retarget::SkeletonMap& got, const retarget::SkeletonMap& want) {
  for (int r = 0; r < retarget::num_roles; ++r)
    BOOST_TEST(retarget::role_joint(got, r) == retarget::role_joint(want, r), "role " << retarget::skeleton_roles[std::size_t(r)]);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  BOOST_ERROR("expected an exception");
  return {};
}

// ---------------------------------------------------------------------------------------------
// Conversions of the shared CMU files (Hahne's MotionBuilder names, CMU unit), done on the text.
const char* const hahne_joints[] = {
    "Hips",         "LHipJoint",   "LeftUpLeg",  "LeftLeg",        "LeftFoot",   "LeftToeBase",     "RHipJoint",  "RightUpLeg",
    "RightLeg",     "RightFoot",   "RightToeBase", "LowerBack",    "Spine",      "Spine1",          "Neck",       "Neck1",
    "Head",         "LeftShoulder", "LeftArm",   "LeftForeArm",    "LeftHand",   "LeftFingerBase",  "LeftHandIndex1", "LThumb",
    "RightShoulder", "RightArm",   "RightForeArm", "RightHand",    "RightFingerBase", "RightHandIndex1", "RThumb"};
constexpr std::size_t num_hahne = sizeof hahne_joints / sizeof hahne_joints[0];

// The same 31 joints in another family's spelling.
struct Renaming {
  const char* family;  // what detect_skeleton must answer
  const char* label;
  std::array<const char*, num_hahne> names;
  const char* prefix = "";
};
const Renaming renamings[] = {
    {"motionbuilder", "motionbuilder", {}, ""},
    {"mixamo", "mixamo", {}, "mixamorig:"},
    {"daz", "daz",
     {"hip", "lButtock", "lThigh", "lShin", "lFoot", "lToe", "rButtock", "rThigh", "rShin", "rFoot", "rToe", "abdomen",
      "abdomen2", "chest", "neck", "neckUpper", "head", "lCollar", "lShldr", "lForeArm", "lHand", "lMid1", "lIndex1", "lThumb1",
      "rCollar", "rShldr", "rForeArm", "rHand", "rMid1", "rIndex1", "rThumb1"}},
    {"cmu_asf", "cmu_asf",
     {"root", "lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes", "rhipjoint", "rfemur", "rtibia", "rfoot", "rtoes",
      "lowerback", "upperback", "thorax", "lowerneck", "upperneck", "head", "lclavicle", "lhumerus", "lradius", "lwrist",
      "lhand", "lfingers", "lthumb", "rclavicle", "rhumerus", "rradius", "rwrist", "rhand", "rfingers", "rthumb"}},
    {"smpl", "smpl",
     {"Pelvis", "L_HipJoint", "L_Hip", "L_Knee", "L_Ankle", "L_Foot", "R_HipJoint", "R_Hip", "R_Knee", "R_Ankle", "R_Foot",
      "Spine1", "Spine2", "Spine3", "Neck", "Neck1", "Head", "L_Collar", "L_Shoulder", "L_Elbow", "L_Wrist", "L_Hand",
      "L_Index1", "L_Thumb1", "R_Collar", "R_Shoulder", "R_Elbow", "R_Wrist", "R_Hand", "R_Index1", "R_Thumb1"}},
    // Variants checked in the original unit only.
    {"mixamo", "mixamo1", {}, "mixamorig1:"},
    {"smpl", "smpl_m_avg",
     {"Pelvis", "L_HipJoint", "L_Hip", "L_Knee", "L_Ankle", "L_Foot", "R_HipJoint", "R_Hip", "R_Knee", "R_Ankle", "R_Foot",
      "Spine1", "Spine2", "Spine3", "Neck", "Neck1", "Head", "L_Collar", "L_Shoulder", "L_Elbow", "L_Wrist", "L_Hand",
      "L_Index1", "L_Thumb1", "R_Collar", "R_Shoulder", "R_Elbow", "R_Wrist", "R_Hand", "R_Index1", "R_Thumb1"},
     "m_avg_"},
    {"smpl", "smplx",
     {"pelvis", "left_hipjoint", "left_hip", "left_knee", "left_ankle", "left_foot", "right_hipjoint", "right_hip",
      "right_knee", "right_ankle", "right_foot", "spine1", "spine2", "spine3", "neck", "neck1", "head", "left_collar",
      "left_shoulder", "left_elbow", "left_wrist", "left_hand", "left_index1", "left_thumb1", "right_collar", "right_shoulder",
      "right_elbow", "right_wrist", "right_hand", "right_index1", "right_thumb1"}},
};
constexpr std::size_t num_main_renamings = 5;

std::string renamed(const Renaming& r, std::string_view hahne) {
  for (std::size_t i = 0; i < num_hahne; ++i)
    if (hahne == hahne_joints[i]) return std::string(r.prefix) + (r.names[0] ? r.names[i] : hahne_joints[i]);
  BOOST_FAIL("unexpected joint '" << hahne << "' in a shared motion");
  return {};
}

// A BVH text split into its hierarchy (through "MOTION"), frame time and frame lines.
struct BvhText {
  std::vector<std::string> hierarchy, frames;
  double frame_time = 0;
};

BvhText split(const std::string& text) {
  BvhText t;
  std::istringstream in(text);
  std::string line;
  bool motion = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!motion) {
      t.hierarchy.push_back(line);
      motion = line.find("MOTION") != std::string::npos;
    } else if (line.rfind("Frames:", 0) == 0) {
    } else if (line.rfind("Frame Time:", 0) == 0) {
      std::size_t p = 11;
      BOOST_REQUIRE(!parse_finite_double(next_token(line, p), t.frame_time));
    } else if (line.find_first_not_of(" \t") != std::string::npos) {
      t.frames.push_back(line);
    }
  }
  return t;
}

std::string join(const BvhText& t) {
  std::string s;
  for (const auto& l : t.hierarchy) s += l + "\n";
  s += "Frames: " + std::to_string(t.frames.size()) + "\nFrame Time: " + format_number(t.frame_time) + "\n";
  for (const auto& l : t.frames) s += l + "\n";
  return s;
}

std::vector<double> numbers(std::string_view line) {
  std::vector<double> v;
  std::size_t p = 0;
  for (std::string_view tok = next_token(line, p); !tok.empty(); tok = next_token(line, p)) {
    double x = 0;
    BOOST_REQUIRE(!parse_finite_double(tok, x));
    v.push_back(x);
  }
  return v;
}

std::string line_of(const std::vector<double>& v) {
  std::string s;
  for (double x : v) {
    append_number(s, x);
    s += ' ';
  }
  if (!s.empty()) s.pop_back();
  return s;
}

// `text` renamed into `r` and with every OFFSET and position channel multiplied by `factor`.
std::string convert(const std::string& text, const Renaming& r, double factor) {
  const io::BvhMotion m = io::parse_bvh(text, "original");
  std::vector<bool> position(m.num_channels, false);
  for (const auto& j : m.joints)
    for (std::size_t k = 0; k < j.channels.size(); ++k) position[j.first_channel + k] = !io::is_rotation(j.channels[k]);
  BvhText t = split(text);
  for (auto& line : t.hierarchy) {
    const std::size_t a = line.find_first_not_of(" \t");
    if (a == std::string::npos) continue;
    const std::string_view rest = std::string_view(line).substr(a);
    std::string replaced;
    for (const char* kw : {"ROOT ", "JOINT "})
      if (rest.rfind(kw, 0) == 0) {
        const std::string_view name = rest.substr(std::string_view(kw).size());
        replaced = line.substr(0, a) + kw + renamed(r, name.substr(0, name.find_last_not_of(" \t") + 1));
      }
    if (rest.rfind("OFFSET", 0) == 0) {
      std::vector<double> v = numbers(rest.substr(6));
      for (double& x : v) x *= factor;
      replaced = line.substr(0, a) + "OFFSET " + line_of(v);
    }
    if (!replaced.empty()) line = replaced;
  }
  for (auto& line : t.frames) {
    std::vector<double> v = numbers(line);
    BOOST_REQUIRE(v.size() == m.num_channels);
    for (std::size_t c = 0; c < v.size(); ++c)
      if (position[c]) v[c] *= factor;
    line = line_of(v);
  }
  return join(t);
}

const std::vector<std::string>& shared_texts() {
  static const std::vector<std::string> texts = [] {
    std::vector<std::string> t;
    for (const char* n : motion_names) t.push_back(read_text(motions_dir + n + ".bvh"));
    return t;
  }();
  return texts;
}

// The human motion of BVH text, skeleton and unit detected.
struct Prepared {
  std::string family, unit;
  double extent = 0;
  retarget::HumanMotion human;
};

Prepared prepare(const std::string& text, const std::string& source, double fps = 0) {
  const io::BvhMotion m = io::parse_bvh(text, source);
  const retarget::DetectedSkeleton skeleton = retarget::detect_skeleton(m, source);
  const retarget::DetectedUnit unit = retarget::detect_units(m, skeleton.map, Eigen::Vector3d::UnitY(), source);
  retarget::HumanOptions options;
  options.skeleton = skeleton.map;
  options.scale = unit.metres_per_unit;
  options.fps = fps;
  return {skeleton.family, unit.name, unit.extent, retarget::human_motion(m, options)};
}

retarget::HumanMotion first_frames(retarget::HumanMotion h, int frames) {
  frames = std::min(frames, h.num_frames());
  h.joi = Eigen::Matrix3Xd(h.joi.leftCols(Eigen::Index(retarget::num_joi) * frames));
  h.neck = Eigen::Matrix3Xd(h.neck.leftCols(frames));
  return h;
}

double relative_difference(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  if (a.cols() != b.cols()) return std::numeric_limits<double>::infinity();
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

// The design scored in the conversion tests: the first robot of the embedded dataset.
const Eigen::VectorXd& first_robot() {
  static const Eigen::VectorXd x =
      io::load_csv_table(std::string(LEGO_SOURCE_DIR) + "/data/robots_screw.csv").values.row(0).transpose();
  return x;
}

constexpr int scored_frames = 150;  // per motion, to keep the test short

double objective_of(const std::vector<retarget::HumanMotion>& humans) {
  std::vector<retarget::HumanMotion> set;
  for (const auto& h : humans) set.push_back(first_frames(h, scored_frames));
  pipeline::ObjectiveWorkspace ws;
  const pipeline::ObjectiveValue J = pipeline::objective(first_robot(), set, ws);
  BOOST_REQUIRE_MESSAGE(J.ok(), J.failure);
  return J.value;
}

std::string temp_dir() {
#ifdef LEGO_BINARY_DIR
  const fs::path d = fs::path(LEGO_BINARY_DIR) / "test_skeleton_files";
#else
  const fs::path d = fs::temp_directory_path() / "lego_test_skeleton";
#endif
  fs::create_directories(d);
  return d.string();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(families)

BOOST_AUTO_TEST_CASE(every_family_is_detected_on_a_synthetic_skeleton) {
  struct Case {
    Names names;
    const char* family;
  };
  Names asf_without_wrist = asf_names;  // a converter that keeps lhand but not lwrist
  asf_without_wrist[l_wrist] = "lhand";
  asf_without_wrist[r_wrist] = "rhand";
  asf_without_wrist[l_hand] = asf_without_wrist[r_hand] = "";
  const Case cases[] = {
      {motionbuilder_names, "motionbuilder"},
      {prefixed("mixamorig:", motionbuilder_names), "mixamo"},
      {prefixed("mixamorig1:", motionbuilder_names), "mixamo"},
      {prefixed("mixamorig", motionbuilder_names), "mixamo"},   // ':' dropped by an importer
      {prefixed("mixamorig_", motionbuilder_names), "mixamo"},
      {prefixed("Character1:", motionbuilder_names), "motionbuilder"},  // a namespace is not Mixamo's mark
      {daz_names, "daz"},
      {genesis_names, "daz"},
      {asf_names, "cmu_asf"},  // lwrist before lhand
      {asf_without_wrist, "cmu_asf"},
      {smpl_names, "smpl"},
      {smplx_names, "smpl"},
      {prefixed("m_avg_", smpl_names), "smpl"},
      {prefixed("f_avg_", smpl_names), "smpl"},
  };
  for (const Case& c : cases) {
    const io::BvhMotion m = io::parse_bvh(synthetic_bvh(c.names), "synthetic.bvh");
    const retarget::DetectedSkeleton d = retarget::detect_skeleton(m, "synthetic.bvh");
    BOOST_TEST_CONTEXT(c.names[base]) {
      BOOST_TEST(d.family == c.family);
      check_map(d.map, expected_map(c.names));
      // The map drives human_motion as it is: the shoulder is the upper arm's start, not the clavicle.
      retarget::HumanOptions o;
      o.skeleton = d.map;
      o.scale = 0.01;
      const retarget::HumanMotion h = retarget::human_motion(m, o);
      BOOST_TEST(h.frame(0).col(0).y() == 0.17, boost::test_tools::tolerance(1e-12));  // l_shoulder, robot +y = left
    }
  }
}

BOOST_AUTO_TEST_CASE(matching_ignores_case_and_namespaces_and_returns_exact_names) {
  Names n = motionbuilder_names;
  n[base] = "HIPS";
  n[l_shoulder] = "leftarm";
  n[r_wrist] = "Take 001:RightHand";
  const io::BvhMotion m = io::parse_bvh(synthetic_bvh(n), "case.bvh");
  const retarget::DetectedSkeleton d = retarget::detect_skeleton(m, "case.bvh");
  BOOST_TEST(d.family == "motionbuilder");
  check_map(d.map, expected_map(n));
  // A Mixamo joint among plain MotionBuilder ones does not make the file Mixamo.
  n[l_elbow] = "mixamorig:LeftForeArm";
  BOOST_TEST(retarget::detect_skeleton(io::parse_bvh(synthetic_bvh(n), "mixed.bvh"), "mixed.bvh").family == "motionbuilder");
}

BOOST_AUTO_TEST_CASE(families_are_data_and_can_be_asked_for_by_name) {
  BOOST_TEST(std::size(retarget::skeleton_families) >= 5u);
  BOOST_TEST(retarget::skeleton_family("DAZ").name == "daz");
  const std::string unknown = message_of<InvalidArgument>([] { retarget::skeleton_family("biped"); });
  BOOST_TEST(contains(unknown, "'biped'"));
  BOOST_TEST(contains(unknown, "mixamo, motionbuilder, daz, cmu_asf, smpl"));
  const io::BvhMotion m = io::parse_bvh(synthetic_bvh(daz_names), "daz.bvh");
  check_map(retarget::match_skeleton(m, retarget::skeleton_family("daz"), "daz.bvh"), expected_map(daz_names));
  const std::string wrong = message_of<InvalidArgument>(
      [&] { retarget::match_skeleton(m, retarget::skeleton_family("smpl"), "daz.bvh"); });
  BOOST_TEST(contains(wrong, "daz.bvh: not a 'smpl' skeleton"));
  BOOST_TEST(contains(wrong, "l_shoulder (expected L_Shoulder or left_shoulder; closest joints:"));
}

BOOST_AUTO_TEST_CASE(a_near_miss_names_the_closest_family_its_missing_roles_and_the_nearest_joints) {
  Names n = daz_names;  // typos a hand-edited file might have
  n[l_shoulder] = "lShoulder";
  n[r_shoulder] = "rShoulder";
  n[l_wrist] = "lHnd";
  n[r_wrist] = "rHnd";
  const io::BvhMotion m = io::parse_bvh(synthetic_bvh(n), "typos.bvh");
  const std::string e = message_of<InvalidArgument>([&] { retarget::detect_skeleton(m, "typos.bvh"); });
  BOOST_TEST_MESSAGE(e);
  BOOST_TEST(contains(e, "typos.bvh: the joint names match no known skeleton family"));
  BOOST_TEST(contains(e, "closest is 'daz' with 6 of 10 roles"));
  BOOST_TEST(contains(e, "l_shoulder (expected lShldr or lShldrBend; closest joints: 'lShoulder', "));
  BOOST_TEST(contains(e, "l_wrist (expected lHand; closest joints: 'lHnd', "));
  BOOST_TEST(contains(e, "r_wrist (expected rHand; closest joints: 'rHnd', "));
  BOOST_TEST(!contains(e, "l_elbow ("));  // found roles are not listed
  BOOST_TEST(contains(e, "map file"));
  BOOST_TEST(contains(e, "load_skeleton_map"));

  // Nothing in common with any family: still the closest one, 3 names per missing role.
  const io::BvhMotion biped = io::parse_bvh(synthetic_bvh(biped_names), "biped.bvh");
  const std::string b = message_of<InvalidArgument>([&] { retarget::detect_skeleton(biped, "biped.bvh"); });
  BOOST_TEST_MESSAGE(b);
  BOOST_TEST(contains(b, "biped.bvh: "));
  BOOST_TEST(contains(b, "with 0 of 10 roles"));
  const std::size_t at = b.find("l_elbow (");
  BOOST_REQUIRE(at != std::string::npos);
  const std::string entry = b.substr(at, b.find(')', at) - at);
  BOOST_TEST(std::count(entry.begin(), entry.end(), '\'') == 6);  // three quoted names
  BOOST_TEST(contains(entry, "'Bip01 L Forearm'"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(map_files)

const char* const biped_map =
    "# 3ds Max Biped: role, then the joint name (spaces allowed)\r\n"
    "base\tBip01 Pelvis\r\n"
    "neck    Bip01 Neck   # the neck's lower end\r\n"
    "\r\n"
    "left_hip   Bip01 L Thigh\r\n"
    "right_hip  Bip01 R Thigh\r\n"
    "l_shoulder bip01 l upperarm\r\n"  // case is forgiven by resolve_skeleton
    "l_elbow    Bip01 L Forearm\r\n"
    "l_wrist    Bip01 L Hand\r\n"
    "r_shoulder Bip01 R UpperArm\r\n"
    "r_elbow    Bip01 R Forearm\r\n"
    "r_wrist\t\tBip01 R Hand";

BOOST_AUTO_TEST_CASE(a_map_file_serves_an_unknown_skeleton) {
  const retarget::SkeletonMap map = retarget::parse_skeleton_map(biped_map, "biped.map");
  BOOST_TEST(map.neck == "Bip01 Neck");
  BOOST_TEST(map.joi[0] == "bip01 l upperarm");
  BOOST_TEST(map.joi[5] == "Bip01 R Hand");
  const io::BvhMotion m = io::parse_bvh(synthetic_bvh(biped_names, 0.0254), "biped.bvh");
  const retarget::SkeletonMap resolved = retarget::resolve_skeleton(m, map, "biped.bvh");
  check_map(resolved, expected_map(biped_names));
  const retarget::DetectedUnit unit = retarget::detect_units(m, resolved, Eigen::Vector3d::UnitY(), "biped.bvh");
  BOOST_TEST(unit.name == "inch");
  retarget::HumanOptions o;
  o.skeleton = resolved;
  o.scale = unit.metres_per_unit;
  const retarget::HumanMotion h = retarget::human_motion(m, o);
  BOOST_TEST(h.tpose_dropped);
  BOOST_TEST(h.frame(0).col(2).y() == 0.17 + 0.28 + 0.25, boost::test_tools::tolerance(1e-12));  // l_wrist

  // The same from a file on disk.
  const std::string path = temp_dir() + "/biped.map";
  std::ofstream(path, std::ios::binary) << biped_map;
  check_map(retarget::load_skeleton_map(path), map);
  const ParseError missing = [] {
    try {
      retarget::load_skeleton_map("/nonexistent/skeleton.map");
    } catch (const ParseError& e) {
      return e;
    }
    return ParseError("", 0, 0, "no error");
  }();
  BOOST_TEST(missing.file() == "/nonexistent/skeleton.map");
  BOOST_TEST(missing.line() == 0u);
}

BOOST_AUTO_TEST_CASE(map_file_errors_say_where_and_what_was_expected) {
  struct Case {
    std::string text;
    std::size_t line, column;
    std::string part;
  };
  const std::string full =
      "base Hips\nneck Neck\nleft_hip LeftUpLeg\nright_hip RightUpLeg\nl_shoulder LeftArm\nl_elbow LeftForeArm\n"
      "l_wrist LeftHand\nr_shoulder RightArm\nr_elbow RightForeArm\nr_wrist RightHand\n";
  BOOST_TEST(retarget::parse_skeleton_map(full, "full.map").joi[5] == "RightHand");
  const Case cases[] = {
      {"base Hips\n  shoulder LeftArm\n", 2, 3, "unknown role 'shoulder': expected 'role joint_name' with a role of base neck"},
      {"base=Hips\n", 1, 1, "unknown role 'base=Hips'"},
      {"base Hips\n# note\nl_elbow   \n", 3, 8, "expected a joint name after the role 'l_elbow'"},
      {"base Hips\nneck Neck\nneck Neck1\n", 3, 1, "role 'neck' given twice (first at line 2): expected every role once"},
      {full.substr(0, full.find("r_wrist")), 10, 1, "missing role r_wrist: expected one 'role joint_name' line for each of"},
      {"# nothing yet", 1, 14, "missing role base, neck, left_hip"},
  };
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT(c.text) {
      try {
        retarget::parse_skeleton_map(c.text, "my.map");
        BOOST_ERROR("expected a ParseError");
      } catch (const ParseError& e) {
        BOOST_TEST(e.file() == "my.map");
        BOOST_TEST(e.line() == c.line);
        BOOST_TEST(e.column() == c.column);
        BOOST_TEST(contains(e.message(), c.part), e.what());
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(resolving_a_map_names_the_missing_joints_and_the_closest_ones) {
  const io::BvhMotion m = io::parse_bvh(synthetic_bvh(motionbuilder_names), "mb.bvh");
  retarget::SkeletonMap map;  // the defaults are the Hahne names, all present
  check_map(retarget::resolve_skeleton(m, map, "mb.bvh"), map);
  map.joi[2] = "Take 001:lefthand";
  BOOST_TEST(retarget::resolve_skeleton(m, map, "mb.bvh").joi[2] == "LeftHand");
  map.joi[2] = "LeftHandd";
  map.neck = "Neck1";
  const std::string e = message_of<InvalidArgument>([&] { retarget::resolve_skeleton(m, map, "mb.bvh"); });
  BOOST_TEST(contains(e, "mb.bvh: the skeleton map names joints the BVH file does not have: neck 'Neck1' (closest joints: 'Neck'"));
  BOOST_TEST(contains(e, "l_wrist 'LeftHandd' (closest joints: 'LeftHand', "));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(units)

BOOST_AUTO_TEST_CASE(each_unit_is_told_from_the_rest_height) {
  for (const retarget::LengthUnit& u : retarget::length_units) {
    const io::BvhMotion m = io::parse_bvh(synthetic_bvh(motionbuilder_names, u.metres), "units.bvh");
    const retarget::DetectedUnit d = retarget::detect_units(m, retarget::SkeletonMap{}, Eigen::Vector3d::UnitY(), "units.bvh");
    BOOST_TEST_CONTEXT(u.name) {
      BOOST_TEST(d.name == u.name);
      BOOST_TEST(d.metres_per_unit == u.metres);
      BOOST_TEST(d.height() == 1.77, boost::test_tools::tolerance(1e-9));  // toe End Site to head End Site
    }
    // float motions too
    const io::BvhMotionTpl<float> mf = io::parse_bvh<float>(synthetic_bvh(motionbuilder_names, u.metres), "units.bvh");
    const retarget::DetectedSkeleton sf = retarget::detect_skeleton(mf, "units.bvh");
    BOOST_TEST(retarget::detect_units(mf, sf.map, Eigen::Vector3f::UnitY(), "units.bvh").name == u.name);
  }
}

BOOST_AUTO_TEST_CASE(implausible_skeletons_and_wrong_up_axes_are_refused) {
  const retarget::SkeletonMap map;
  const io::BvhMotion tiny = io::parse_bvh(synthetic_bvh(motionbuilder_names, 1e6), "tiny.bvh");
  const std::string t = message_of<InvalidArgument>([&] { retarget::detect_units(tiny, map, Eigen::Vector3d::UnitY(), "tiny.bvh"); });
  BOOST_TEST(contains(t, "tiny.bvh: the rest skeleton is 1.77e-06 file units tall; no length unit (m, cm, mm, inch, foot, cmu)"));
  std::string flat_text = synthetic_bvh(motionbuilder_names);  // every OFFSET zero
  for (std::size_t p = flat_text.find("OFFSET"); p != std::string::npos; p = flat_text.find("OFFSET", p + 1))
    flat_text.replace(p, flat_text.find('\n', p) - p, "OFFSET 0 0 0");
  const io::BvhMotion flat = io::parse_bvh(flat_text, "flat.bvh");
  BOOST_TEST(contains(message_of<InvalidArgument>([&] { retarget::detect_units(flat, map, Eigen::Vector3d::UnitY(), "flat.bvh"); }),
                      "flat.bvh: the neck 'Neck' is not above the base 'Hips'"));
  const io::BvhMotion m = io::parse_bvh(synthetic_bvh(motionbuilder_names), "y_up.bvh");
  BOOST_TEST(contains(message_of<InvalidArgument>([&] { retarget::detect_units(m, map, Eigen::Vector3d::UnitZ(), "y_up.bvh"); }),
                      "y_up.bvh: the neck 'Neck' is not above the base 'Hips' along the up axis, at rest nor in the first frame: pass the file's up axis"));
  BOOST_TEST(contains(message_of<InvalidArgument>([&] { retarget::detect_units(m, map, Eigen::Vector3d::Zero(), "y_up.bvh"); }),
                      "y_up.bvh: detect_units needs a finite non-zero 3-vector"));
  retarget::SkeletonMap wrong;
  wrong.neck = "Nek";
  BOOST_TEST(contains(message_of<InvalidArgument>([&] { retarget::detect_units(m, wrong, Eigen::Vector3d::UnitY(), "y_up.bvh"); }),
                      "y_up.bvh: no joint 'Nek' (the neck)"));
  BOOST_TEST(retarget::detect_units(m, map, Eigen::Vector3d(0, 2, 0), "y_up.bvh").name == "cm");
  // A rest skeleton lying along +x (as LAFAN1's does) is refused with +y and measured with +x.
  const io::BvhMotion lying = io::parse_bvh(synthetic_bvh(motionbuilder_names, 0.01, true), "x_up.bvh");
  BOOST_TEST(contains(message_of<InvalidArgument>([&] { retarget::detect_units(lying, map, Eigen::Vector3d::UnitY(), "x_up.bvh"); }),
                      "x_up.bvh: the neck 'Neck' is not above the base 'Hips'"));
  const retarget::DetectedUnit x = retarget::detect_units(lying, map, Eigen::Vector3d::UnitX(), "x_up.bvh");
  BOOST_TEST(x.name == "cm");
  BOOST_TEST(x.height() == 1.77, boost::test_tools::tolerance(1e-9));
}

// LAFAN1's files: the rest skeleton lies along +x and the frames' root rotation stands it up. The
// facing and the size come from the first frame, the JOI are those of the skeleton standing at rest.
BOOST_AUTO_TEST_CASE(a_skeleton_lying_at_rest_is_read_standing_from_its_first_frame) {
  const retarget::SkeletonMap map;
  std::string text = synthetic_bvh(motionbuilder_names, 0.01, true);
  // Root channels: X Y Z position, then Zrotation: +90° about z takes the lying skeleton (y → x, x → −y)
  // back to standing, in both frames.
  const std::size_t motion = text.find("Frame Time");
  for (std::size_t line = text.find('\n', motion) + 1; line < text.size(); line = text.find('\n', line) + 1) {
    std::size_t at = line;
    for (int c = 0; c < 3; ++c) at = text.find(' ', at) + 1;
    text.replace(at, 1, "90");
  }
  const io::BvhMotion lying = io::parse_bvh(text, "lafan_like.bvh");
  const io::BvhMotion standing = io::parse_bvh(synthetic_bvh(motionbuilder_names, 0.01), "standing.bvh");
  const retarget::DetectedUnit u = retarget::detect_units(lying, map, Eigen::Vector3d::UnitY(), "lafan_like.bvh");
  BOOST_TEST(u.name == "cm");
  BOOST_TEST(u.height() == 1.77, boost::test_tools::tolerance(1e-9));
  retarget::HumanOptions h;
  h.scale = 0.01;
  for (retarget::RootRemoval root : {retarget::RootRemoval::full, retarget::RootRemoval::yaw}) {
    h.root = root;
    const retarget::HumanMotion a = retarget::human_motion(lying, h), b = retarget::human_motion(standing, h);
    BOOST_TEST((a.joi - b.joi).cwiseAbs().maxCoeff() < 1e-12);
    BOOST_TEST(a.max_pelvis_tilt < 1e-7);
    BOOST_TEST((a.facing * Eigen::Vector3d::UnitY() - b.facing * Eigen::Vector3d::UnitY()).norm() < 1e-12);  // up → up
  }
}

BOOST_AUTO_TEST_CASE(the_shared_cmu_motions_are_in_the_cmu_unit) {
  if (!have_motions()) {
    BOOST_TEST_MESSAGE("skipped: no shared motions in " << motions_dir);
    return;
  }
  for (std::size_t i = 0; i < std::size(motion_names); ++i) {
    const io::BvhMotion m = io::parse_bvh(shared_texts()[i], motion_names[i]);
    const retarget::DetectedSkeleton s = retarget::detect_skeleton(m, motion_names[i]);
    const retarget::DetectedUnit u = retarget::detect_units(m, s.map, Eigen::Vector3d::UnitY(), motion_names[i]);
    BOOST_TEST_MESSAGE(motion_names[i] << ": " << s.family << ", rest extent " << u.extent << " file units = " << u.height()
                                       << " m in " << u.name);
    BOOST_TEST(s.family == "motionbuilder");
    check_map(s.map, retarget::SkeletonMap{});  // human.hpp's defaults are these files' names
    BOOST_TEST(u.name == "cmu");
    BOOST_TEST(u.metres_per_unit == 0.056444);  // REFERENCE's CMU constant, HumanOptions' default
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(conversions)

// Every family × {CMU unit, cm, inch}: the text of each shared motion renamed and rescaled gives the
// same human motion (1e-9 relative) and the same J of one design (1e-9 relative) as the original.
BOOST_AUTO_TEST_CASE(renamed_and_rescaled_motions_give_the_same_human_motion_and_objective) {
  if (!have_motions()) {
    BOOST_TEST_MESSAGE("skipped: no shared motions in " << motions_dir);
    return;
  }
  const double cmu = retarget::length_unit("cmu").metres;
  struct Unit {
    const char* name;
    double factor;  // file units per CMU unit
  };
  const Unit units[] = {{"cmu", 1.0}, {"cm", cmu / 0.01}, {"inch", cmu / 0.0254}};
  std::vector<retarget::HumanMotion> reference;
  for (std::size_t i = 0; i < std::size(motion_names); ++i) reference.push_back(prepare(shared_texts()[i], motion_names[i]).human);
  const double J0 = objective_of(reference);
  BOOST_TEST_MESSAGE("J of the first dataset robot on the original motions (" << scored_frames << " frames each): " << J0);
  double worst_joi = 0, worst_J = 0;
  for (std::size_t k = 0; k < std::size(renamings); ++k) {
    const Renaming& r = renamings[k];
    for (const Unit& unit : units) {
      if (k >= num_main_renamings && unit.factor != 1.0) continue;
      std::vector<retarget::HumanMotion> humans;
      for (std::size_t i = 0; i < std::size(motion_names); ++i) {
        const std::string source = std::string(motion_names[i]) + "." + r.label + "." + unit.name + ".bvh";
        const Prepared p = prepare(convert(shared_texts()[i], r, unit.factor), source);
        BOOST_TEST_CONTEXT(source) {
          BOOST_TEST(p.family == r.family);
          BOOST_TEST(p.unit == unit.name);
          BOOST_TEST(p.human.tpose_dropped == reference[i].tpose_dropped);
          BOOST_TEST(p.human.num_frames() == reference[i].num_frames());
          const double d = relative_difference(p.human.joi, reference[i].joi);
          BOOST_TEST(d < 1e-9);
          BOOST_TEST(relative_difference(p.human.neck, reference[i].neck) < 1e-9);
          worst_joi = std::max(worst_joi, d);
        }
        humans.push_back(p.human);
      }
      if (k >= num_main_renamings) continue;
      const double J = objective_of(humans);
      const double dJ = std::abs(J - J0) / std::abs(J0);
      BOOST_TEST(dJ < 1e-9, r.label << " in " << unit.name << ": J " << J << " vs " << J0);
      worst_J = std::max(worst_J, dJ);
    }
  }
  BOOST_TEST_MESSAGE("largest relative difference: JOI " << worst_joi << ", J " << worst_J);
}

// A 30 fps copy of a motion (a linearly interpolated frame between each two), prepared at 15 fps,
// scores like the 15 fps original; and a T-pose first frame is dropped when present, kept when absent.
BOOST_AUTO_TEST_CASE(frame_rate_and_tpose_of_a_converted_motion) {
  if (!have_motions()) {
    BOOST_TEST_MESSAGE("skipped: no shared motions in " << motions_dir);
    return;
  }
  const Renaming& smpl = renamings[4];
  const double inch = retarget::length_unit("cmu").metres / 0.0254;
  std::vector<retarget::HumanMotion> at15, at30_kept, at30_resampled;
  for (std::size_t i = 0; i < std::size(motion_names); ++i) {
    const std::string text15 = convert(shared_texts()[i], smpl, inch);
    const io::BvhMotion m15 = io::parse_bvh(text15, "15fps");
    BvhText t = split(text15);
    BvhText t30 = t;
    t30.frame_time = t.frame_time / 2;
    t30.frames = {t.frames[0], t.frames[1]};  // the T-pose, then the motion, doubled
    for (std::size_t f = 2; f < t.frames.size(); ++f) {
      const std::vector<double> a = numbers(t.frames[f - 1]), b = numbers(t.frames[f]);
      std::vector<double> mid(a.size());
      for (const auto& j : m15.joints)
        for (std::size_t c = 0; c < j.channels.size(); ++c) {
          const std::size_t col = j.first_channel + c;
          mid[col] = io::is_rotation(j.channels[c]) ? a[col] + std::remainder(b[col] - a[col], 360.0) / 2 : (a[col] + b[col]) / 2;
        }
      t30.frames.push_back(line_of(mid));
      t30.frames.push_back(t.frames[f]);
    }
    const std::string name = motion_names[i];
    const Prepared p15 = prepare(text15, name + ".smpl.inch.15fps.bvh");
    const Prepared p30 = prepare(join(t30), name + ".smpl.inch.30fps.bvh");
    const Prepared p30_15 = prepare(join(t30), name + ".smpl.inch.30fps.bvh", 15);
    BOOST_TEST(p15.human.tpose_dropped);
    BOOST_TEST(p30_15.human.tpose_dropped);
    BOOST_TEST(p30.human.num_frames() == 2 * p15.human.num_frames() - 1);
    // 18_15's frame time is 0.0666664 s, a little under 1/15 s: its 15 fps copy ends a frame earlier.
    BOOST_TEST(std::abs(p30_15.human.num_frames() - p15.human.num_frames()) <= 1);
    BOOST_TEST(p30_15.human.frame_time == 1.0 / 15);
    at15.push_back(p15.human);
    at30_kept.push_back(p30.human);
    at30_resampled.push_back(p30_15.human);

    // Without its T-pose frame the same file keeps every frame, and they are the frames kept above.
    BvhText no_tpose = t;
    no_tpose.frames.erase(no_tpose.frames.begin());
    const Prepared p = prepare(join(no_tpose), name + ".smpl.inch.no_tpose.bvh");
    BOOST_TEST(!p.human.tpose_dropped);
    BOOST_TEST(p.human.num_frames() == p15.human.num_frames());
    BOOST_TEST(relative_difference(p.human.joi, p15.human.joi) == 0.0);
  }
  const double J15 = objective_of(at15), J30 = objective_of(at30_resampled);
  std::vector<retarget::HumanMotion> kept_half;  // the 30 fps motion unresampled over the same duration
  for (const auto& h : at30_kept) kept_half.push_back(first_frames(h, 2 * scored_frames - 1));
  const double J30_kept = [&] {
    pipeline::ObjectiveWorkspace ws;
    return pipeline::objective(first_robot(), kept_half, ws).value;
  }();
  const double d = std::abs(J30 - J15) / J15;
  BOOST_TEST_MESSAGE("J at 15 fps " << J15 << ", 30 fps resampled to 15 fps " << J30 << " (relative difference " << d
                                    << "), 30 fps kept " << J30_kept);
  BOOST_TEST(d < 1e-4);  // measured: 8e-6
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace skeleton_cases
