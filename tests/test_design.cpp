// design/: screw features, mirroring, decoding, the DH baseline, joint ranges, the feasibility projection.
// The reference throughout is the original robot's own forward kinematics (kinematics::fk on the
// loaded model, only the curated joints moving), never the decoder: a decoded design must move its
// shoulders, elbows and wrists exactly as the robot it came from.
#define BOOST_TEST_MODULE design
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lego/core/rng.hpp"
#include "lego/design/curation.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/dh_features.hpp"
#include "lego/design/joint_ranges.hpp"
#include "lego/design/mirror.hpp"
#include "lego/design/projection.hpp"
#include "lego/design/robot_limits.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/design/torque_budgets.hpp"
#include "lego/io/load_robot.hpp"
#include "lego/kinematics/fk.hpp"
#include "support/random_models.hpp"

namespace fs = std::filesystem;
using namespace lego;
using namespace lego::design;
using Eigen::Vector3d;

namespace {

Vector3d random_unit(Rng& rng) {
  Vector3d v;
  do v = Vector3d{rng.normal(), rng.normal(), rng.normal()};
  while (v.norm() < 1e-3);
  return v.normalized();
}
Vector3d jitter(Rng& rng, double r) { return Vector3d{rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r)}; }

// ---------------------------------------------------------------------------------------------
// A synthetic humanoid: a leg branch (never curated), a torso chain, a neck, two arms with random
// joint counts per group, an uncurated joint frozen inside each arm and a finger after each hand.
// Joint axes are random; the left arm mirrors the right (axis sign flipped at random, as real
// robots do either way) unless `asymmetric`. The A-pose puts every curated joint at a random value.
struct SyntheticSpec {
  std::array<int, num_group_kinds> count{};  // joints per group (arm groups: per side)
  bool asymmetric = false;
  Eigen::Vector3d rotation_rpy = Eigen::Vector3d::Zero();
  Vector3d hand_point = Vector3d::Zero();
};

SyntheticSpec random_spec(Rng& rng) {
  SyntheticSpec s;
  for (int k = 0; k < num_group_kinds; ++k) s.count[k] = int(rng.below(std::uint64_t(slot_count(Group(k)) + 1)));
  s.count[int(Group::shoulder)] = std::max(1, s.count[int(Group::shoulder)]);  // robots have shoulders
  if (rng.uniform() < 0.3) s.rotation_rpy = Vector3d{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
  if (rng.uniform() < 0.3) s.hand_point = jitter(rng, 0.05);
  return s;
}

CuratedRobot synthetic_robot(const SyntheticSpec& spec, Rng& rng) {
  io::RobotBuilder b;
  const SE3 I;
  // The file's world is the canonical frame rotated by R⁻¹: build canonically, then rotate everything.
  const Eigen::Vector3d& e = spec.rotation_rpy;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(e.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(e.y(), Vector3d::UnitY()) *
                             Eigen::AngleAxisd(e.x(), Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Matrix3d Rt = R.transpose();
  auto at = [&](const Vector3d& p) { return SE3(Rt, Rt * p); };
  Curation c;
  c.robot = "synthetic";
  c.file = "synthetic.xml";
  c.rotation_rpy = spec.rotation_rpy;
  auto joint = [&](int body, const std::string& name, const Vector3d& axis, const Vector3d& anchor) {
    kinematics::Joint J;
    J.name = name;
    J.axis = Rt * axis;
    J.anchor = Rt * anchor;
    J.reference = rng.uniform(-0.3, 0.3);
    b.add_joint(body, J, io::JointSource{});
  };
  const Vector3d base_at(0.03, 0, 0.9);  // on the plane of symmetry, as a real robot's base
  const int pelvis = b.add_body("pelvis", -1, at(base_at), 1);
  c.base = "pelvis";
  const int leg = b.add_body("leg", pelvis, at(base_at + Vector3d(0, 0.1, -0.3)), 1);
  joint(leg, "hip", Vector3d::UnitY(), base_at + Vector3d(0, 0.1, -0.05));
  int top = pelvis;
  Vector3d p = base_at;
  for (int k = 0; k < spec.count[int(Group::torso)]; ++k) {
    p += Vector3d(0, 0, 0.06) + jitter(rng, 0.02);
    top = b.add_body("torso_b" + std::to_string(k), top, at(p), 1);
    joint(top, "t" + std::to_string(k), random_unit(rng), p);
    c.torso.push_back("t" + std::to_string(k));
  }
  const Vector3d chest = p;
  int head = top;
  Vector3d hp = chest + Vector3d(0, 0, 0.35);
  for (int k = 0; k < spec.count[int(Group::neck)]; ++k) {
    hp += jitter(rng, 0.03);
    head = b.add_body("neck_b" + std::to_string(k), head, at(hp), 1);
    joint(head, "n" + std::to_string(k), random_unit(rng), hp);
    c.neck.push_back("n" + std::to_string(k));
  }
  // The right arm's geometry, then its mirror image for the left.
  struct ArmJoint { Group g; Vector3d axis, anchor; };
  std::vector<ArmJoint> right;
  Vector3d a = chest + Vector3d(0.01, -0.12, 0.25);
  const std::array<Vector3d, 6> step = {Vector3d(0, -0.06, 0.01), Vector3d(0, -0.01, -0.01), Vector3d(0, 0, -0.12),
                                        Vector3d(0, 0, -0.12), Vector3d(0, 0, -0.1), Vector3d(0, 0, -0.03)};
  for (int k = int(Group::girdle); k <= int(Group::wrist); ++k)
    for (int i = 0; i < spec.count[k]; ++i) {
      a += step[k - int(Group::girdle)] + jitter(rng, 0.015);
      right.push_back({Group(k), random_unit(rng), a});
    }
  const Vector3d hand_at = a + Vector3d(0, 0, -0.08);
  auto reflect = [](const Vector3d& v) { return Vector3d(v.x(), -v.y(), v.z()); };
  for (Side side : {Side::left, Side::right}) {
    const std::string pre(side_prefix(side));
    int body = top;
    int frozen_after = int(rng.below(std::uint64_t(right.size() + 1)));  // where the uncurated arm joint goes
    for (std::size_t i = 0; i <= right.size(); ++i) {
      if (int(i) == frozen_after) {
        const Vector3d fa = (i < right.size() ? right[i].anchor : hand_at) + Vector3d(0, 0, 0.01);
        const Vector3d anchor = side == Side::left ? reflect(fa) : fa;
        body = b.add_body(pre + "frozen_b", body, at(anchor), 1);
        joint(body, pre + "frozen", random_unit(rng), anchor);
      }
      if (i == right.size()) break;
      ArmJoint J = right[i];
      if (side == Side::left) {
        J.anchor = reflect(J.anchor);
        J.axis = (rng.uniform() < 0.5 ? 1.0 : -1.0) * reflect(J.axis);
        if (spec.asymmetric) J.anchor += jitter(rng, 0.01), J.axis = (J.axis + jitter(rng, 0.1)).normalized();
      }
      const std::string name = pre + std::string(group_name(J.g)) + std::to_string(i);
      body = b.add_body(name + "_b", body, at(J.anchor), 1);
      joint(body, name, J.axis, J.anchor);
      c.arms[int(side)].group(J.g).push_back(name);
    }
    const Vector3d h = side == Side::left ? reflect(hand_at) : hand_at;
    const int hand = b.add_body(pre + "hand", body, at(h), 1);
    c.arms[int(side)].hand = pre + "hand";
    c.arms[int(side)].hand_point = spec.hand_point;
    const int finger = b.add_body(pre + "finger", hand, at(h + Vector3d(0, 0, -0.05)), 1);
    joint(finger, pre + "finger", Vector3d::UnitX(), h + Vector3d(0, 0, -0.04));
  }
  io::Robot robot = b.finish();
  robot.file = "synthetic.xml";
  // The A-pose: curated and frozen joints at random values (the leg and fingers stay at reference).
  for (const kinematics::Joint& J : robot.model.joints())
    if (J.name != "hip" && J.name.find("finger") == std::string::npos) c.pose.emplace_back(J.name, rng.uniform(-0.6, 0.6));
  return resolve(c, std::move(robot));
}

// ---------------------------------------------------------------------------------------------
// The original robot as the reference: FK of its own model, expressed normalised in the canonical frame.
struct Original {
  const CuratedRobot& robot;
  const ScrewFeatures& f;
  kinematics::Data apose, moved;

  Original(const CuratedRobot& r, const ScrewFeatures& features)
      : robot(r), f(features), apose(r.robot.model), moved(r.robot.model) {
    kinematics::fk(r.robot.model, apose, r.apose);
  }
  Vector3d normalise(const Vector3d& world) const { return (robot.rotation * world - f.base) / f.scale; }

  // The carrying joint of group g's point: the last curated joint at or before g in the chain.
  int carrier(Group g, Side side) const {
    int c = -1;
    for (int s = 0; s < half_offset(Group::neck); ++s)
      if (robot.slots[s] >= 0) c = robot.slots[s];
    if (!is_arm_group(g)) return c;
    for (int k = int(Group::girdle); k <= int(g); ++k)
      for (int i = 0; i < slot_count(Group(k)); ++i)
        if (robot.slots[full_offset(Group(k), side) + i] >= 0) c = robot.slots[full_offset(Group(k), side) + i];
    return c;
  }
  // Group g's point at the A-pose (world): the mean anchor of its joints, else the hand point for
  // the wrist, else its parent group's point, else the base. Written independently of screw_features.
  Vector3d point_world(Group g, Side side) const {
    Vector3d sum = Vector3d::Zero();
    int n = 0;
    for (int i = 0; i < slot_count(g); ++i) {
      const int j = robot.slots[full_offset(g, side) + i];
      if (j >= 0) sum += apose.anchor.col(j), ++n;
    }
    if (n > 0) return sum / n;
    if (g == Group::wrist) {
      const SE3& H = apose.frame_pose[robot.robot.bodies[robot.hand_body[int(side)]].frame];
      return H.act(robot.curation.arms[int(side)].hand_point);
    }
    if (g == Group::torso) return apose.frame_pose[robot.robot.bodies[robot.base_body].frame].p;
    return point_world(parent_group(g), side);
  }
  // Group g's point (normalised) with the curated centre and right joints moved by delta (per full slot).
  Vector3d point_moved(Group g, Side side, const Eigen::VectorXd& q) {
    kinematics::fk(robot.robot.model, moved, q);
    const int c = carrier(g, side);
    const Vector3d p = point_world(g, side);
    if (c < 0) return normalise(p);
    return normalise(moved.joint_motion(c).act(apose.joint_motion(c).inverse().act(p)));
  }
};

// The decoded model's world point of frame `name` at θ.
Vector3d frame_at(const DecodedDesign& d, kinematics::Data& data, const std::string& name) {
  const int f = d.model.find_frame(name);
  BOOST_REQUIRE_MESSAGE(f >= 0, "decoded model lacks frame " << name);
  return data.frame_pose[f].p;
}

struct RoundTripError {
  double apose = 0, moved = 0, mirrored = 0;
};

// decode(encode(robot)) against the robot's FK: curated joints (axes and anchors) and JOI, at the
// A-pose and at `configs` random configurations of the curated joints.
RoundTripError round_trip(const CuratedRobot& robot, const DecodedDesign& d, int configs, std::uint64_t seed) {
  const ScrewFeatures f = encode_screw(robot);
  Original o(robot, f);
  RoundTripError err;
  kinematics::Data dd(d.model);
  Rng rng(seed);
  for (int trial = 0; trial <= configs; ++trial) {
    Eigen::VectorXd q = robot.apose, theta = Eigen::VectorXd::Zero(d.model.num_joints());
    if (trial > 0)
      for (int s = 0; s < full_slots; ++s) {
        if (full_side(s) == Side::left && is_arm_group(full_group(s))) continue;
        if (robot.slots[s] < 0) continue;
        // Odd trials keep the centre at the A-pose: only then is the left arm the mirror of the right.
        const double delta = (trial % 2 == 1 && !is_arm_group(full_group(s))) ? 0.0 : rng.uniform(-1.2, 1.2);
        q[robot.slots[s]] += delta;
        BOOST_REQUIRE_MESSAGE(d.joint_of_slot[s] >= 0, "curated slot " << s << " decoded inactive");
        theta[d.joint_of_slot[s]] = delta;
        if (is_arm_group(full_group(s))) theta[d.joint_of_slot[s - 10]] = mirror_angle(delta);  // the left twin
      }
    kinematics::fk(d.model, dd, theta);
    kinematics::fk(robot.robot.model, o.moved, q);
    double& e = trial == 0 ? err.apose : err.moved;
    const bool mirror_check = trial % 2 == 1 || trial == 0;
    for (int s = 0; s < full_slots; ++s) {
      if (full_side(s) == Side::left && is_arm_group(full_group(s))) continue;
      const int j = robot.slots[s];
      if (j < 0) continue;
      const int k = d.joint_of_slot[s];
      e = std::max(e, (dd.anchor.col(k) - o.normalise(o.moved.anchor.col(j))).norm());
      e = std::max(e, (dd.axis.col(k) - robot.rotation * o.moved.axis.col(j)).norm());
      if (mirror_check && is_arm_group(full_group(s))) {  // the left twin is the mirror image of the right joint
        const int l = d.joint_of_slot[s - 10];
        err.mirrored = std::max(err.mirrored, (dd.anchor.col(l) - mirror_point(dd.anchor.col(k))).norm());
        err.mirrored = std::max(err.mirrored, (dd.axis.col(l) - mirror_point(dd.axis.col(k))).norm());
      }
    }
    for (Group g : {Group::shoulder, Group::elbow, Group::wrist}) {
      const Vector3d ref = o.point_moved(g, Side::right, q);
      const Vector3d right = frame_at(d, dd, std::string("r_") + std::string(group_name(g)));
      const Vector3d left = frame_at(d, dd, std::string("l_") + std::string(group_name(g)));
      e = std::max(e, (right - ref).norm());
      if (mirror_check) err.mirrored = std::max(err.mirrored, (left - mirror_point(ref)).norm());
    }
  }
  return err;
}

int expected_n_tot(const CuratedRobot& robot) {
  int n = 0;
  for (int s = 0; s < full_slots; ++s)
    if (robot.slots[s] >= 0 && !(is_arm_group(full_group(s)) && full_side(s) == Side::left)) n += is_arm_group(full_group(s)) ? 2 : 1;
  return n;
}

// The curated robots of the repository (empty when the shared data or the curation files are missing).
std::vector<CuratedRobot> curated_robots() {
  std::vector<CuratedRobot> out;
  const fs::path robots = fs::path(LEGO_SHARED_DATA_DIR) / "robots", curation = fs::path(LEGO_SOURCE_DIR) / "data" / "curation";
  if (!fs::is_directory(robots) || !fs::is_directory(curation)) return out;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(curation))
    if (entry.path().extension() == ".xml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const Curation c = load_curation(file.string());
    out.push_back(resolve(c, io::load_robot((robots / c.robot / c.file).string())));
  }
  return out;
}

const std::vector<CuratedRobot>& real_robots() {
  static const std::vector<CuratedRobot> robots = curated_robots();
  return robots;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(screw)

// Padding and imputation by hand on one robot: every expected number is computed here from the
// construction, not from the features.
BOOST_AUTO_TEST_CASE(imputation_follows_the_group_chain) {
  Rng rng(7);
  SyntheticSpec spec;
  spec.count[int(Group::torso)] = 2;
  spec.count[int(Group::neck)] = 0;      // → torso point
  spec.count[int(Group::girdle)] = 0;    // → torso point
  spec.count[int(Group::shoulder)] = 2;  // third slot → mean of two
  spec.count[int(Group::upper_arm)] = 0; // → shoulder point
  spec.count[int(Group::elbow)] = 0;     // → upper arm → shoulder point
  spec.count[int(Group::forearm)] = 1;
  spec.count[int(Group::wrist)] = 0;     // → the hand point (virtual wrist)
  spec.hand_point = Vector3d(0.01, 0.02, -0.03);
  const CuratedRobot r = synthetic_robot(spec, rng);
  const ScrewFeatures f = encode_screw(r);
  kinematics::Data d(r.robot.model);
  kinematics::fk(r.robot.model, d, r.apose);
  const Vector3d base = d.frame_pose[r.robot.find_body("pelvis")].p;
  auto anchor = [&](const std::string& n) { return Vector3d(d.anchor.col(r.robot.model.find_joint(n))); };
  const Vector3d torso = (anchor("t0") + anchor("t1")) / 2;
  const Vector3d rs = (anchor("r_shoulder0") + anchor("r_shoulder1")) / 2, ls = (anchor("l_shoulder0") + anchor("l_shoulder1")) / 2;
  const double scale = ((rs + ls) / 2 - base).norm();
  const SE3& H = d.frame_pose[r.robot.find_body("r_hand")];
  const Vector3d hand = H.act(spec.hand_point);
  auto q = [&](Group g, int i) { return Vector3d(f.slots.col(full_offset(g, Side::right) + i).tail<3>()); };
  auto n = [&](const Vector3d& w) { return Vector3d((w - base) / scale); };
  BOOST_TEST(std::abs(f.scale - scale) < 1e-14);
  BOOST_TEST((f.base - base).norm() < 1e-14);
  for (int i = 0; i < 6; ++i) BOOST_TEST((q(Group::torso, i) - n(i < 2 ? anchor("t" + std::to_string(i)) : torso)).norm() < 1e-12);
  for (int i = 0; i < 4; ++i) BOOST_TEST((q(Group::neck, i) - n(torso)).norm() < 1e-12);
  BOOST_TEST((q(Group::girdle, 0) - n(torso)).norm() < 1e-12);
  BOOST_TEST((q(Group::shoulder, 2) - n(rs)).norm() < 1e-12);
  BOOST_TEST((q(Group::upper_arm, 0) - n(rs)).norm() < 1e-12);
  BOOST_TEST((q(Group::elbow, 0) - n(rs)).norm() < 1e-12);
  for (int i = 0; i < 3; ++i) BOOST_TEST((q(Group::wrist, i) - n(hand)).norm() < 1e-12);
  // ω: unit for curated joints, zero for padding; valid flags agree.
  for (int s = 0; s < full_slots; ++s) {
    BOOST_TEST(f.valid[s] == (r.slots[s] >= 0));
    BOOST_TEST(std::abs(f.slots.col(s).head<3>().norm() - (f.valid[s] ? 1.0 : 0.0)) < 1e-12);
  }
  // The 120-D vector is torso, neck, right arm; the 180-D one every slot in order.
  const ScrewVector x = half_vector(f);
  const FullScrewVector full = full_vector(f);
  BOOST_TEST((x.segment<6>(6 * 11) - f.slots.col(21)).norm() == 0.0);
  BOOST_TEST((full.segment<6>(6 * 11) - f.slots.col(11)).norm() == 0.0);
  BOOST_TEST(denormalise(f, q(Group::wrist, 0)).isApprox(r.rotation * hand, 1e-12));
}

BOOST_AUTO_TEST_CASE(empty_torso_inherits_the_base) {
  Rng rng(8);
  SyntheticSpec spec;
  spec.count[int(Group::shoulder)] = 1;
  const CuratedRobot r = synthetic_robot(spec, rng);
  const ScrewFeatures f = encode_screw(r);
  for (int s = 0; s < half_offset(Group::girdle) + 1; ++s) BOOST_TEST(f.slots.col(s).norm() == 0.0);  // torso, neck, girdle
}

BOOST_AUTO_TEST_CASE(round_trip_on_random_robots) {
  Rng rng(2024);
  double worst = 0, worst_mirror = 0;
  for (int i = 0; i < 60; ++i) {
    SyntheticSpec spec = random_spec(rng);
    const CuratedRobot r = synthetic_robot(spec, rng);
    const DecodedDesign d = decode_screw(half_vector(encode_screw(r)));
    BOOST_TEST(d.n_tot == expected_n_tot(r));
    BOOST_TEST(screw_n_tot(half_vector(encode_screw(r))) == d.n_tot);
    const RoundTripError e = round_trip(r, d, 20, 100 + i);
    worst = std::max({worst, e.apose, e.moved});
    worst_mirror = std::max(worst_mirror, e.mirrored);
  }
  BOOST_TEST_MESSAGE("screw round trip on 60 synthetic robots: worst " << worst << ", mirror " << worst_mirror);
  BOOST_TEST(worst < 1e-9);
  BOOST_TEST(worst_mirror < 1e-9);
}

BOOST_AUTO_TEST_CASE(a_symmetric_robot_has_zero_asymmetry) {
  Rng rng(11);
  for (int i = 0; i < 10; ++i) {
    SyntheticSpec spec = random_spec(rng);
    const CuratedRobot sym = synthetic_robot(spec, rng);
    // A mirrored robot posed by mirrored angles: the synthetic A-pose is random per joint, so pose
    // the left joints as the mirror image of the right ones (sign by the axis convention).
    CuratedRobot r = sym;
    kinematics::Data d(r.robot.model);
    kinematics::fk(r.robot.model, d, r.robot.model.reference_configuration());
    for (int s = full_offset(Group::girdle, Side::right); s < full_slots; ++s) {
      const int jr = r.slots[s], jl = r.slots[s - 10];
      if (jr < 0) continue;
      const double sign = (r.rotation * d.axis.col(jl)).dot(mirror_point(r.rotation * d.axis.col(jr))) > 0 ? -1.0 : 1.0;
      r.apose[jl] = r.robot.model.joint(jl).reference + sign * (r.apose[jr] - r.robot.model.joint(jr).reference);
    }
    for (const char* side : {"l_frozen", "r_frozen"}) r.apose[r.robot.model.find_joint(side)] = r.robot.model.joint(r.robot.model.find_joint(side)).reference;
    // Symmetric only when the torso does not tilt the arms' common parent: keep the torso at reference.
    for (int s = 0; s < half_offset(Group::girdle); ++s)
      if (r.slots[s] >= 0) r.apose[r.slots[s]] = r.robot.model.joint(r.slots[s]).reference;
    const double a = arm_asymmetry(encode_screw(r));
    BOOST_TEST(a < 1e-12, "asymmetry " << a);
    // structural_asymmetry poses the left arm itself: zero from the unmirrored random A-pose too.
    CuratedRobot unposed = sym;
    for (int s = 0; s < half_offset(Group::girdle); ++s)
      if (unposed.slots[s] >= 0) unposed.apose[unposed.slots[s]] = unposed.robot.model.joint(unposed.slots[s]).reference;
    for (const char* side : {"l_frozen", "r_frozen"}) {  // uncurated joints are not mirrored: keep them symmetric
      const int j = unposed.robot.model.find_joint(side);
      unposed.apose[j] = unposed.robot.model.joint(j).reference;
    }
    BOOST_TEST(arm_asymmetry(encode_screw(unposed)) > 1e-4);
    BOOST_TEST(structural_asymmetry(unposed) < 1e-12);
  }
  Rng rng2(12);
  SyntheticSpec spec = random_spec(rng2);
  spec.asymmetric = true;
  const CuratedRobot lopsided = synthetic_robot(spec, rng2);
  BOOST_TEST(arm_asymmetry(encode_screw(lopsided)) > 1e-4);
  BOOST_TEST(structural_asymmetry(lopsided) > 1e-4);
}

BOOST_AUTO_TEST_CASE(activation_threshold_is_half) {
  ScrewVector x = ScrewVector::Zero();
  const int s = half_offset(Group::elbow);
  x.segment<3>(6 * s) = Vector3d(0, 0.4999999, 0);
  BOOST_TEST(screw_n_tot(x) == 0);
  BOOST_TEST(decode_screw(x).model.num_joints() == 0);
  x.segment<3>(6 * s) = Vector3d(0, 0.3, 0.4);  // norm 0.5 exactly: active (‖ω‖ ≥ ε)
  const DecodedDesign d = decode_screw(x);
  BOOST_TEST(d.n_tot == 2);
  BOOST_TEST(screw_n_tot(x) == 2);
  const int r = d.joint_of_slot[full_of_half(s)], l = d.joint_of_slot[full_of_half(s) - 10];
  BOOST_TEST(d.model.joint(r).axis.isApprox(Vector3d(0, 0.6, 0.8), 1e-15));
  BOOST_TEST(d.model.joint(l).axis.isApprox(Vector3d(0, -0.6, 0.8), 1e-15));
  BOOST_TEST(d.model.joint(r).name == "r_elbow_0");
  BOOST_TEST(d.model.joint(l).name == "l_elbow_0");
  BOOST_TEST(d.model.joint(r).limited);
  BOOST_TEST(std::abs(d.model.joint(r).upper - deg2rad(150.0)) < 1e-15);
  // A centre slot counts once.
  x.segment<3>(0) = Vector3d(0, 0, 2);
  BOOST_TEST(screw_n_tot(x) == 3);
  BOOST_TEST(decode_screw(x).model.joint(0).axis.isApprox(Vector3d::UnitZ(), 1e-15));
}

BOOST_AUTO_TEST_CASE(chain_is_rebuilt_from_the_taxonomy) {
  ScrewVector x = ScrewVector::Zero();
  for (int h : {1, 3, 7, 12, 15, 19}) x.segment<3>(6 * h) = Vector3d(1, 0, 0);  // torso 1, 3; neck 7; r.shoulder 12; elbow 15; wrist 19
  const DecodedDesign d = decode_screw(x);
  const kinematics::Model& m = d.model;
  BOOST_TEST(d.n_tot == 2 + 1 + 2 * 3);
  auto parent = [&](const char* n) { const int p = m.joint(m.find_joint(n)).parent; return p < 0 ? std::string("base") : m.joint(p).name; };
  BOOST_TEST(parent("torso_1") == "base");
  BOOST_TEST(parent("torso_3") == "torso_1");
  BOOST_TEST(parent("neck_1") == "torso_3");
  BOOST_TEST(parent("r_shoulder_1") == "torso_3");
  BOOST_TEST(parent("l_shoulder_1") == "torso_3");
  BOOST_TEST(parent("r_elbow_0") == "r_shoulder_1");
  BOOST_TEST(parent("r_wrist_2") == "r_elbow_0");
  auto carrier = [&](const char* n) { const int j = m.frame(m.find_frame(n)).joint; return j < 0 ? std::string("base") : m.joint(j).name; };
  BOOST_TEST(carrier("r_shoulder") == "r_shoulder_1");
  BOOST_TEST(carrier("l_elbow") == "l_elbow_0");
  BOOST_TEST(carrier("r_wrist") == "r_wrist_2");
  for (std::size_t i = 0; i < joi_frames.size(); ++i) BOOST_TEST(m.frame(int(i)).name == joi_frames[i]);
}

BOOST_AUTO_TEST_CASE(degenerate_vectors_decode_without_nan) {
  const DecodedDesign zero = decode_screw(ScrewVector::Zero());
  BOOST_TEST(zero.n_tot == 0);
  BOOST_TEST(zero.model.num_joints() == 0);
  BOOST_TEST(zero.model.num_frames() == 6);
  for (const auto& fr : zero.model.frames()) {
    BOOST_TEST(fr.joint == -1);
    BOOST_TEST(fr.pose.p.norm() == 0.0);
  }
  Rng rng(3);
  for (double big : {1e6, 1e100, 1e300}) {
    ScrewVector x;
    for (int i = 0; i < x.size(); ++i) x[i] = big * rng.uniform(-1, 1);
    const DecodedDesign d = decode_screw(x);
    BOOST_TEST(d.n_tot == 30);
    for (const auto& J : d.model.joints()) BOOST_TEST((J.axis.allFinite() && J.anchor.allFinite() && std::abs(J.axis.norm() - 1) < 1e-12));
    for (const auto& fr : d.model.frames()) BOOST_TEST(fr.pose.p.allFinite());
    if (big <= 1e100) {
      kinematics::Data data(d.model);
      kinematics::fk(d.model, data, Eigen::VectorXd::Constant(d.model.num_joints(), 0.7));
      for (const auto& p : data.frame_pose) BOOST_TEST(p.p.allFinite());
    }
  }
  ScrewVector bad = ScrewVector::Zero();
  bad[5] = std::nan("");
  BOOST_CHECK_THROW(decode_screw(bad), InvalidArgument);
  bad[5] = INFINITY;
  BOOST_CHECK_THROW(screw_n_tot(bad), InvalidArgument);
  BOOST_CHECK_THROW(decode_screw(Eigen::VectorXd::Zero(119)), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(mirror_is_an_involution) {
  Rng rng(5);
  Eigen::Matrix<double, 6, 1> s;
  for (int i = 0; i < 6; ++i) s[i] = rng.normal();
  BOOST_TEST((mirror_screw_slot(mirror_screw_slot(s)) - s).norm() == 0.0);
  BOOST_TEST(mirror_screw_slot(s)[1] == -s[1]);
  BOOST_TEST(mirror_screw_slot(s)[4] == -s[4]);
  DhSlot v;
  for (int i = 0; i < 5; ++i) v[i] = rng.normal();
  const DhSlot m = mirror_dh_slot(v);
  BOOST_TEST((m[0] == -v[0] && m[3] == -v[3] && m[1] == v[1] && m[2] == v[2] && m[4] == v[4]));
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(dh)

// Hand-derived DH parameters of simple axis pairs (standard DH, x along z_prev × z).
BOOST_AUTO_TEST_CASE(textbook_axis_pairs) {
  const SE3 base;
  // Parallel to the base z, 0.3 along x: a = 0.3, θ = 0, d = 0, α = 0, τ = anchor height.
  DhSlot v = lego::design::detail::dh_line(base, Vector3d::UnitZ(), Vector3d(0.3, 0, 0.2));
  BOOST_TEST((v - (DhSlot() << 0, 0, 0.3, 0, 0.2).finished()).norm() < 1e-15);
  // Along +y through (0, 0, 0.5): intersects the base z at height 0.5; x = z × y = −x: θ = π, α = π/2.
  v = lego::design::detail::dh_line(base, Vector3d::UnitY(), Vector3d(0, 0.7, 0.5));
  BOOST_TEST(std::abs(std::abs(v[0]) - M_PI) < 1e-15);
  BOOST_TEST(std::abs(v[1] - 0.5) < 1e-15);
  BOOST_TEST(std::abs(v[2]) < 1e-15);
  BOOST_TEST(std::abs(v[3] - M_PI / 2) < 1e-15);
  BOOST_TEST(std::abs(v[4] - 0.7) < 1e-15);
  // Along +x through (0, 0.2, 0.4): skew to z at distance 0.2; x = z × x = +y: θ = π/2, d = 0.4, a = 0.2, α = π/2... sign
  v = lego::design::detail::dh_line(base, Vector3d::UnitX(), Vector3d(0.1, 0.2, 0.4));
  BOOST_TEST(std::abs(v[0] - M_PI / 2) < 1e-15);
  BOOST_TEST(std::abs(v[1] - 0.4) < 1e-15);
  BOOST_TEST(std::abs(v[2] - 0.2) < 1e-15);
  BOOST_TEST(std::abs(v[3] - M_PI / 2) < 1e-15);  // z → x about y: +90°
  BOOST_TEST(std::abs(v[4] - 0.1) < 1e-15);
  // The frame rebuilt from the parameters carries the line.
  const SE3 F = lego::design::detail::dh_apply(base, v);
  BOOST_TEST(F.R.col(2).isApprox(Vector3d::UnitX(), 1e-15));
  BOOST_TEST((F.p + v[4] * F.R.col(2) - Vector3d(0.1, 0.2, 0.4)).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(round_trip_on_random_robots_without_clamp) {
  Rng rng(99);
  double worst = 0, worst_mirror = 0;
  int wrapped = 0;
  for (int i = 0; i < 60; ++i) {
    const CuratedRobot r = synthetic_robot(random_spec(rng), rng);
    const DhFeatures dh = encode_dh(encode_screw(r), DhOptions{0.0});
    wrapped += dh.wrapped;
    const DhVector x = dh_vector(dh);
    const DecodedDesign d = decode_dh(x, DhOptions{0.0});
    BOOST_TEST(d.n_tot == expected_n_tot(r));
    BOOST_TEST(dh_n_tot(x) == d.n_tot);
    const RoundTripError e = round_trip(r, d, 20, 500 + i);
    worst = std::max({worst, e.apose, e.moved});
    worst_mirror = std::max(worst_mirror, e.mirrored);
  }
  BOOST_TEST_MESSAGE("DH round trip on 60 synthetic robots: worst " << worst << ", mirror " << worst_mirror << ", wrapped " << wrapped);
  BOOST_TEST(worst < 1e-6);
  BOOST_TEST(worst_mirror < 1e-9);
}

// A joint on the base's z axis at the base origin has all-zero DH values: θ + 2π keeps it active.
BOOST_AUTO_TEST_CASE(a_joint_at_the_base_origin_stays_active) {
  ScrewFeatures f;
  f.valid[0] = true;
  f.slots.col(0) << 0, 0, 1, 0, 0, 0;
  f.valid[full_offset(Group::shoulder)] = true;
  f.slots.col(full_offset(Group::shoulder)) << 0, 1, 0, 0, -0.3, 0.9;
  f.hand[1] = Vector3d(0, -0.3, 0.3);
  const DhFeatures dh = encode_dh(f);
  BOOST_TEST(dh.wrapped == 1);
  const DecodedDesign d = decode_dh(dh_vector(dh));
  BOOST_TEST(d.n_tot == 3);
  BOOST_TEST(d.model.joint(0).axis.isApprox(Vector3d::UnitZ(), 1e-15));
  BOOST_TEST(d.model.joint(0).anchor.norm() < 1e-15);
  const int wrist = d.model.find_frame("r_wrist");
  BOOST_TEST((d.model.frame(wrist).pose.p - Vector3d(0, -0.3, 0.3)).norm() < 1e-14);
}

BOOST_AUTO_TEST_CASE(clamp_zeroes_short_links_and_bounds_the_error) {
  Rng rng(123);
  double worst = 0;
  for (int i = 0; i < 30; ++i) {
    const CuratedRobot r = synthetic_robot(random_spec(rng), rng);
    const DhFeatures dh = encode_dh(encode_screw(r));
    for (int s = 0; s < dh_slots; ++s)
      for (int k : {1, 2}) BOOST_TEST((dh.slots(k, s) == 0.0 || std::abs(dh.slots(k, s)) > 0.01));
    const DecodedDesign d = decode_dh(dh_vector(dh));
    BOOST_TEST(d.n_tot == expected_n_tot(r));
    const RoundTripError e = round_trip(r, d, 0, 0);
    worst = std::max(worst, e.apose);
    // Decoding a clamped vector again changes nothing (the clamp is idempotent).
    const DecodedDesign again = decode_dh(dh_vector(dh), DhOptions{0.0});
    for (int j = 0; j < d.model.num_joints(); ++j) BOOST_TEST((again.model.joint(j).anchor - d.model.joint(j).anchor).norm() < 1e-15);
  }
  BOOST_TEST_MESSAGE("DH clamp 0.01: worst A-pose deviation " << worst << " (normalised)");
  // Each joint's own clamp moves its line by at most √2 · 0.01; clamps never accumulate.
  BOOST_TEST(worst < 0.03);
}

BOOST_AUTO_TEST_CASE(decoded_left_arm_is_the_reflection_of_the_right) {
  Rng rng(77);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    DhVector x;
    for (int i = 0; i < x.size(); ++i) x[i] = rng.uniform(-2, 2);
    const DecodedDesign d = decode_dh(x);
    for (int s = full_offset(Group::girdle, Side::right); s < full_slots; ++s) {
      const int r = d.joint_of_slot[s], l = d.joint_of_slot[s - 10];
      BOOST_TEST((r < 0) == (l < 0));
      if (r < 0) continue;
      worst = std::max(worst, (d.model.joint(l).anchor - mirror_point(d.model.joint(r).anchor)).norm());
      worst = std::max(worst, (d.model.joint(l).axis - mirror_point(d.model.joint(r).axis)).norm());
    }
    for (const char* g : {"shoulder", "elbow", "wrist"})
      worst = std::max(worst, (d.model.frame(d.model.find_frame(std::string("l_") + g)).pose.p -
                               mirror_point(d.model.frame(d.model.find_frame(std::string("r_") + g)).pose.p)).norm());
  }
  BOOST_TEST(worst < 1e-12);
}

BOOST_AUTO_TEST_CASE(degenerate_vectors_decode_without_nan) {
  const DecodedDesign zero = decode_dh(DhVector::Zero());
  BOOST_TEST(zero.n_tot == 0);
  for (const auto& fr : zero.model.frames()) BOOST_TEST(fr.pose.p.norm() == 0.0);
  Rng rng(4);
  for (double big : {1e6, 1e100}) {
    DhVector x;
    for (int i = 0; i < x.size(); ++i) x[i] = big * rng.uniform(-1, 1);
    const DecodedDesign d = decode_dh(x);
    BOOST_TEST(d.n_tot == 30);
    for (const auto& J : d.model.joints()) BOOST_TEST((J.axis.allFinite() && J.anchor.allFinite()));
    for (const auto& fr : d.model.frames()) BOOST_TEST(fr.pose.p.allFinite());
  }
  DhVector bad = DhVector::Zero();
  bad[3] = std::nan("");
  BOOST_CHECK_THROW(decode_dh(bad), InvalidArgument);
  BOOST_CHECK_THROW(dh_n_tot(Eigen::VectorXd::Zero(104)), InvalidArgument);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(robots)

BOOST_AUTO_TEST_CASE(round_trip_of_every_curated_robot) {
  if (real_robots().empty()) {
    BOOST_TEST_MESSAGE("skipped: no shared robots folder or no data/curation/*.xml");
    return;
  }
  for (const CuratedRobot& r : real_robots()) {
    BOOST_TEST_CONTEXT(r.curation.robot) {
      const ScrewFeatures f = encode_screw(r);
      const DecodedDesign screw = decode_screw(half_vector(f));
      BOOST_TEST(screw.n_tot == expected_n_tot(r));
      const RoundTripError es = round_trip(r, screw, 20, 1);
      BOOST_TEST(es.apose < 1e-9);
      BOOST_TEST(es.moved < 1e-9);
      BOOST_TEST(es.mirrored < 1e-9);
      const DhFeatures exact = encode_dh(f, DhOptions{0.0});
      const DecodedDesign dh = decode_dh(dh_vector(exact), DhOptions{0.0});
      BOOST_TEST(dh.n_tot == expected_n_tot(r));
      const RoundTripError ed = round_trip(r, dh, 20, 2);
      // Exact to 1e-6, but for the near-parallel snap the encoder reports (x1, robonaut2: ~1e-5 rad),
      // carried through lever arms of at most a few shoulder-to-base distances.
      BOOST_TEST(exact.axis_error < 1e-4);
      const double tolerance = 1e-6 + 4 * (exact.anchor_error + exact.axis_error);
      BOOST_TEST(ed.apose < tolerance);
      BOOST_TEST(ed.moved < tolerance);
      BOOST_TEST(ed.mirrored < tolerance);
      if (exact.axis_error > 1e-12)
        BOOST_TEST_MESSAGE(r.curation.robot << ": DH snaps a near-parallel pair: axis moved " << exact.axis_error << " rad, anchor "
                                            << exact.anchor_error << "; round trip " << std::max(ed.apose, ed.moved));
      const DecodedDesign clamped = decode_dh(dh_vector(encode_dh(f)));
      const RoundTripError ec = round_trip(r, clamped, 0, 3);
      BOOST_TEST_MESSAGE(r.curation.robot << ": screw " << std::max(es.apose, es.moved) << ", DH " << std::max(ed.apose, ed.moved)
                                          << ", DH clamped (A-pose) " << ec.apose * f.scale * 1e3 << " mm, N_tot " << screw.n_tot);
    }
  }
}

// The asymmetry columns of docs/robots.md are what the robots say: "asymmetry at the A-pose"
// recomputed here from the robot's FK, "asymmetry, mirrored angles" from the library.
BOOST_AUTO_TEST_CASE(asymmetry_report_matches_the_robots) {
  if (real_robots().empty()) return;
  std::ifstream md(fs::path(LEGO_SOURCE_DIR) / "docs" / "robots.md");
  BOOST_REQUIRE_MESSAGE(md, "docs/robots.md is missing (run curate_dataset)");
  std::map<std::string, std::pair<std::string, std::string>> reported;  // id → (mirrored angles, A-pose)
  std::string line;
  int structural = -1, pose = -1;
  while (std::getline(md, line)) {
    if (line.empty() || line[0] != '|') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) {
      const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    if (structural < 0) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].rfind("asymmetry, mirrored angles", 0) == 0) structural = int(i);
        if (cells[i].rfind("asymmetry at the A-pose", 0) == 0) pose = int(i);
      }
      continue;
    }
    if (cells.size() > std::size_t(std::max(structural, pose)) && cells[1].find("---") == std::string::npos)
      reported[cells[1]] = {cells[structural], cells[pose]};
  }
  BOOST_REQUIRE(structural >= 0);
  BOOST_REQUIRE(pose >= 0);
  int below_1mm = 0, structural_below_1mm = 0;
  for (const CuratedRobot& r : real_robots()) {
    // Independent of arm_asymmetry(): the JOI straight from the robot's FK at the A-pose.
    const ScrewFeatures f = encode_screw(r);
    Original o(r, f);
    double worst = 0;
    for (Group g : {Group::shoulder, Group::elbow, Group::wrist}) {
      const Vector3d left = r.rotation * o.point_world(g, Side::left) - f.base;
      const Vector3d right = r.rotation * o.point_world(g, Side::right) - f.base;
      worst = std::max(worst, (left - mirror_point(right)).norm());  // metres: not normalised here
    }
    worst /= f.scale;  // back to the normalised units of the features, as below
    char expect_pose[32], expect_structural[32];
    std::snprintf(expect_pose, sizeof expect_pose, "%.2f", worst * f.scale * 1e3);
    const double s = structural_asymmetry(r);
    if (s < 0) std::snprintf(expect_structural, sizeof expect_structural, "n/a");
    else std::snprintf(expect_structural, sizeof expect_structural, "%.2f", s * 1e3);
    structural_below_1mm += s >= 0 && s < 1e-3;
    below_1mm += worst * f.scale < 1e-3;
    BOOST_TEST_CONTEXT(r.curation.robot) {
      BOOST_TEST(reported.count(r.curation.robot) == 1u);
      BOOST_TEST(reported[r.curation.robot].first == std::string(expect_structural));
      BOOST_TEST(reported[r.curation.robot].second == std::string(expect_pose));
    }
    BOOST_TEST_MESSAGE(r.curation.robot << ": asymmetry at the A-pose " << expect_pose << " mm, mirrored angles " << expect_structural << " mm");
  }
  BOOST_TEST_MESSAGE(below_1mm << " of " << real_robots().size() << " robots are mirror-symmetric to < 1 mm at the A-pose, "
                                << structural_below_1mm << " with the left arm at the mirrored angles");
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
// The layer is generic on the scalar: every template compiles for float, a robot encoded and decoded
// in float agrees with double to a few hundred float epsilons, and the decoder differentiates with
// Eigen::AutoDiffScalar.
namespace lego::design {
template struct CuratedRobotTpl<float>;
template struct ScrewFeaturesTpl<float>;
template struct DhFeaturesTpl<float>;
template struct DecodedDesignTpl<float>;
template struct BodySlotsTpl<float>;
template ScrewFeaturesTpl<float> encode_screw(const CuratedRobotTpl<float>&);
template DecodedDesignTpl<float> decode_screw(const Eigen::MatrixBase<ScrewVectorTpl<float>>&);
template int screw_n_tot(const Eigen::MatrixBase<ScrewVectorTpl<float>>&);
template DhFeaturesTpl<float> encode_dh(const ScrewFeaturesTpl<float>&, const DhOptionsTpl<float>&);
template DecodedDesignTpl<float> decode_dh(const Eigen::MatrixBase<DhVectorTpl<float>>&, const DhOptionsTpl<float>&);
template int dh_n_tot(const Eigen::MatrixBase<DhVectorTpl<float>>&);
template float arm_asymmetry(const ScrewFeaturesTpl<float>&);
template float structural_asymmetry(const CuratedRobotTpl<float>&);
template std::vector<CuratedRobotTpl<float>> load_curated_robots<float>(const std::string&, const std::string&);
}  // namespace lego::design

namespace {
// A curated robot in another scalar: its model and bodies cast, then resolved again (the design layer
// reads neither the joints' sources nor mimics, so those stay empty).
template <class T>
CuratedRobotTpl<T> cast_robot(const CuratedRobot& r) {
  io::RobotTpl<T> robot;
  robot.name = r.robot.name;
  robot.file = r.robot.file;
  robot.model = r.robot.model.cast<T>();
  for (const io::Body& b : r.robot.bodies)
    robot.bodies.push_back({b.name, b.parent, b.pose.cast<T>(), b.joints, b.carrier, b.frame, b.line});
  robot.base_body = r.robot.base_body;
  return resolve(r.curation, std::move(robot));
}

template <class A, class B>
double max_difference(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a.template cast<double>() - b.template cast<double>()).cwiseAbs().maxCoeff();
}
}  // namespace

BOOST_AUTO_TEST_SUITE(scalar)

BOOST_AUTO_TEST_CASE(float_encodes_and_decodes_as_double) {
  const double tolerance = 200 * double(ScalarTraits<float>::epsilon());
  Rng rng(31);
  double worst_features = 0, worst_model = 0;
  for (int i = 0; i < 30; ++i) {
    const CuratedRobot r = synthetic_robot(random_spec(rng), rng);
    const CuratedRobotTpl<float> rf = cast_robot<float>(r);
    BOOST_TEST(max_difference(rf.apose, r.apose) < tolerance);
    const ScrewFeatures f = encode_screw(r);
    const ScrewFeaturesTpl<float> ff = encode_screw(rf);
    BOOST_TEST((ff.valid == f.valid));
    BOOST_TEST(std::abs(double(ff.scale) - f.scale) < tolerance * f.scale);
    worst_features = std::max({worst_features, max_difference(ff.slots, f.slots), max_difference(ff.hand[0], f.hand[0]),
                               max_difference(ff.hand[1], f.hand[1])});
    const DecodedDesign d = decode_screw(half_vector(f));
    const DecodedDesignTpl<float> df = decode_screw(half_vector(ff));
    BOOST_TEST(df.n_tot == d.n_tot);
    BOOST_TEST((df.joint_of_slot == d.joint_of_slot));
    BOOST_REQUIRE(df.model.num_joints() == d.model.num_joints());
    BOOST_REQUIRE(df.model.num_frames() == d.model.num_frames());
    // The decoded models move alike: forward kinematics at a random configuration.
    Eigen::VectorXd theta(d.model.num_joints());
    for (int j = 0; j < theta.size(); ++j) theta[j] = rng.uniform(-1, 1);
    kinematics::Data data(d.model);
    kinematics::DataTpl<float> data_f(df.model);
    kinematics::fk(d.model, data, theta);
    kinematics::fk(df.model, data_f, theta.cast<float>());
    worst_model = std::max({worst_model, max_difference(data_f.axis, data.axis), max_difference(data_f.anchor, data.anchor)});
    for (int k = 0; k < d.model.num_frames(); ++k) {
      BOOST_TEST(df.model.frame(k).name == d.model.frame(k).name);
      worst_model = std::max(worst_model, max_difference(data_f.frame_pose[k].p, data.frame_pose[k].p));
    }
  }
  BOOST_TEST_MESSAGE("float against double on 30 synthetic robots: features " << worst_features << ", decoded FK " << worst_model);
  BOOST_TEST(worst_features < tolerance);
  BOOST_TEST(worst_model < tolerance);
}

// The point of generic code: the gradient of a decoded design's motion with respect to the design
// vector, by automatic differentiation through decode_screw and forward kinematics, equals central
// differences of the double decoder.
BOOST_AUTO_TEST_CASE(autodiff_differentiates_the_decoder) {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  Rng rng(41);
  const CuratedRobot r = synthetic_robot(random_spec(rng), rng);
  const ScrewVector x = half_vector(encode_screw(r));
  ScrewVectorTpl<AD> xa;
  for (int i = 0; i < screw_features; ++i) xa[i] = AD(x[i], screw_features, i);
  const DecodedDesign d = decode_screw(x);
  const DecodedDesignTpl<AD> da = decode_screw(xa);
  BOOST_REQUIRE(da.n_tot == d.n_tot);
  Eigen::VectorXd theta(d.model.num_joints());
  for (int j = 0; j < theta.size(); ++j) theta[j] = rng.uniform(-1, 1);
  kinematics::DataTpl<AD> data_a(da.model);
  kinematics::fk(da.model, data_a, theta.cast<AD>());
  // Every JOI frame's position at theta, as a function of x.
  auto joi = [&](const ScrewVector& v) {
    const DecodedDesign dv = decode_screw(v);
    kinematics::Data data(dv.model);
    kinematics::fk(dv.model, data, theta);
    Eigen::Matrix<double, 18, 1> p;
    for (int k = 0; k < 6; ++k) p.segment<3>(3 * k) = data.frame_pose[dv.model.find_frame(std::string(joi_frames[k]))].p;
    return p;
  };
  const Eigen::Matrix<double, 18, 1> p0 = joi(x);
  double worst_value = 0, worst_gradient = 0;
  const double h = 1e-6;
  for (int i = 0; i < screw_features; ++i) {
    ScrewVector plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    const Eigen::Matrix<double, 18, 1> fd = (joi(plus) - joi(minus)) / (2 * h);
    for (int k = 0; k < 6; ++k) {
      const Vector3<AD>& p = data_a.frame_pose[da.model.find_frame(std::string(joi_frames[k]))].p;
      for (int c = 0; c < 3; ++c) {
        if (i == 0) worst_value = std::max(worst_value, std::abs(p[c].value() - p0[3 * k + c]));
        worst_gradient = std::max(worst_gradient, std::abs(p[c].derivatives()[i] - fd[3 * k + c]));
      }
    }
  }
  BOOST_TEST_MESSAGE("autodiff through decode_screw and fk: value " << worst_value << ", gradient vs central differences " << worst_gradient);
  BOOST_TEST(worst_value < 1e-12);
  BOOST_TEST(worst_gradient < 1e-6);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
// design/joint_ranges.hpp: the dataset's joint ranges, their file, and decoded designs limited by them.
namespace ranges_cases {

// A synthetic robot (shoulder and elbow per arm) whose right elbow turns about sign·ŷ, limited to
// [lower, upper] (unlimited when lower > upper), with the A-pose at every joint's reference except the
// right elbow at `apose`: its encoded ω is exactly sign·ŷ and its offsets are the limits minus `apose`.
CuratedRobot elbow_robot(Rng& rng, double sign, double lower, double upper, double apose) {
  SyntheticSpec spec;
  spec.count[int(Group::shoulder)] = 1;
  spec.count[int(Group::elbow)] = 1;
  CuratedRobot r = synthetic_robot(spec, rng);
  const int j = r.slots[full_offset(Group::elbow, Side::right)];
  std::vector<kinematics::Joint> joints = r.robot.model.joints();
  joints[std::size_t(j)].axis = Vector3d(0, sign, 0);
  joints[std::size_t(j)].limited = lower <= upper;
  joints[std::size_t(j)].lower = lower;
  joints[std::size_t(j)].upper = upper;
  r.robot.model = kinematics::Model(joints, r.robot.model.frames());
  r.apose = r.robot.model.reference_configuration();
  r.apose[j] = apose;
  return r;
}

constexpr int elbow_half = half_offset(Group::elbow);

// The limits of decoded joint `name`.
std::array<double, 2> limits(const DecodedDesign& d, const std::string& name) {
  const int j = d.model.find_joint(name);
  BOOST_REQUIRE_MESSAGE(j >= 0, "decoded model lacks joint " << name);
  BOOST_REQUIRE(d.model.joint(j).limited);
  return {d.model.joint(j).lower, d.model.joint(j).upper};
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

BOOST_AUTO_TEST_SUITE(joint_ranges_table)

// Medians by hand: robots A and B flex about +ŷ, C about −ŷ (its range counts reversed); an unlimited
// and a zero-width elbow do not count. Offsets: A [−2.3, 0.2], B [−0.8, 1.2], C [−0.5, 2.4] → [−2.4, 0.5].
BOOST_AUTO_TEST_CASE(median_of_three_robots_by_hand) {
  Rng rng(301);
  const std::vector<CuratedRobot> robots = {elbow_robot(rng, 1, -2.0, 0.5, 0.3), elbow_robot(rng, 1, -1.0, 1.0, -0.2),
                                            elbow_robot(rng, -1, -0.4, 2.5, 0.1), elbow_robot(rng, 1, 1, -1, 0.0),
                                            elbow_robot(rng, 1, 0.7, 0.7, 0.7)};
  const JointRanges t = joint_ranges(robots);
  const SlotRange& e = t.slots[elbow_half];
  BOOST_TEST(e.robots == 3);
  BOOST_TEST(std::abs(e.lower - -2.3) < 1e-15);
  BOOST_TEST(std::abs(e.upper - 0.5) < 1e-15);
  BOOST_TEST((e.axis - Vector3d::UnitY()).norm() < 1e-15);
  // Even counts take the mean of the middle two: A and B alone.
  const JointRanges two = joint_ranges(std::vector<CuratedRobot>{robots[0], robots[1]});
  BOOST_TEST(std::abs(two.slots[elbow_half].lower - -1.55) < 1e-15);
  BOOST_TEST(std::abs(two.slots[elbow_half].upper - 0.7) < 1e-15);
  // Slots no limited robot fills keep the default (the synthetic shoulders are unlimited).
  for (int h : {0, half_offset(Group::neck), half_offset(Group::shoulder), half_offset(Group::wrist)}) {
    BOOST_TEST(t.slots[std::size_t(h)].robots == 0);
    BOOST_TEST(t.slots[std::size_t(h)].lower == -default_joint_range());
    BOOST_TEST(t.slots[std::size_t(h)].upper == default_joint_range());
  }
  // A decoded design gets the range in its own axis sense; the left twin gets it mirrored.
  DecodedDesign a = decode_screw(half_vector(encode_screw(robots[0])));
  DecodedDesign c = decode_screw(half_vector(encode_screw(robots[2])));
  apply_joint_ranges(a, t);
  apply_joint_ranges(c, t);
  const auto ar = limits(a, "r_elbow_0"), al = limits(a, "l_elbow_0"), cr = limits(c, "r_elbow_0"), cl = limits(c, "l_elbow_0");
  BOOST_TEST(ar[0] == e.lower);
  BOOST_TEST(ar[1] == e.upper);
  BOOST_TEST(al[0] == -e.upper);
  BOOST_TEST(al[1] == -e.lower);
  BOOST_TEST(cr[0] == -e.upper);  // C's axis is reversed: it flexes the other way round
  BOOST_TEST(cr[1] == -e.lower);
  BOOST_TEST(cl[0] == e.lower);
  BOOST_TEST(cl[1] == e.upper);
  BOOST_TEST((limits(a, "r_shoulder_0") == std::array<double, 2>{-default_joint_range(), default_joint_range()}));
  // Without apply_joint_ranges a decoded design keeps ±150° (the paper's protocol).
  const DecodedDesign plain = decode_screw(half_vector(encode_screw(robots[0])));
  BOOST_TEST((limits(plain, "r_elbow_0") == std::array<double, 2>{-default_joint_range(), default_joint_range()}));
}

// The committed data/joint_ranges.csv is the table of the curated robots, byte for byte.
BOOST_AUTO_TEST_CASE(table_of_the_curated_robots_is_the_committed_file) {
  if (real_robots().empty()) {
    BOOST_TEST_MESSAGE("skipped: no shared robots folder (" << LEGO_SHARED_DATA_DIR << "/robots) or no data/curation/*.xml");
    return;
  }
  const fs::path file = fs::path(LEGO_SOURCE_DIR) / "data" / "joint_ranges.csv";
  const JointRanges t = joint_ranges(real_robots());
  BOOST_TEST(joint_ranges_csv(t) == read_text(file));
  const JointRanges read = load_joint_ranges(file.string());
  int filled = 0;
  for (int h = 0; h < half_slots; ++h) {
    const SlotRange &a = t.slots[std::size_t(h)], &b = read.slots[std::size_t(h)];
    BOOST_TEST(a.robots == b.robots);
    BOOST_TEST(std::abs(a.lower - b.lower) < 1e-15);
    BOOST_TEST(std::abs(a.upper - b.upper) < 1e-15);
    BOOST_TEST((a.axis - b.axis).norm() < 1e-15);
    // The A-pose (θ = 0) is feasible in every slot: retargeting starts there.
    BOOST_TEST(a.lower <= 0.0);
    BOOST_TEST(a.upper >= 0.0);
    filled += a.robots > 0;
  }
  BOOST_TEST(filled == half_slots);  // every slot is held by some limited joint of the dataset
  // The elbow, sense aligned: flexion one way (≈ 130°), a little hyperextension the other.
  BOOST_TEST(t.slots[elbow_half].lower < deg2rad(-120.0));
  BOOST_TEST(t.slots[elbow_half].upper < deg2rad(20.0));
}

// The real check of the mirror: with ranges applied, the right arm at its range bounds and the left
// arm at the mirrored angles is feasible on both sides and is the exact mirror image in FK.
void check_mirrored_bounds(const ScrewVector& x, const JointRanges& t, Rng& rng, double& worst) {
  DecodedDesign d = decode_screw(x);
  apply_joint_ranges(d, t);
  constexpr int shift = half_slots - half_offset(Group::girdle);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(d.model.num_joints());
  for (int s = full_offset(Group::girdle, Side::right); s < full_slots; ++s) {
    const int r = d.joint_of_slot[s], l = d.joint_of_slot[s - shift];
    if (r < 0) continue;
    const kinematics::Joint &R = d.model.joint(r), &L = d.model.joint(l);
    BOOST_TEST(L.lower == -R.upper);
    BOOST_TEST(L.upper == -R.lower);
    theta[r] = rng.uniform() < 0.5 ? R.lower : R.upper;
    theta[l] = mirror_angle(theta[r]);
    BOOST_TEST(R.within_limits(theta[r]));
    BOOST_TEST(L.within_limits(theta[l]));
  }
  kinematics::Data data(d.model);
  kinematics::fk(d.model, data, theta);
  for (int s = full_offset(Group::girdle, Side::right); s < full_slots; ++s) {
    const int r = d.joint_of_slot[s], l = d.joint_of_slot[s - shift];
    if (r < 0) continue;
    worst = std::max(worst, (data.anchor.col(l) - mirror_point(data.anchor.col(r))).norm());
    worst = std::max(worst, (data.axis.col(l) - mirror_point(data.axis.col(r))).norm());
  }
  for (Group g : {Group::shoulder, Group::elbow, Group::wrist}) {
    const std::string name(group_name(g));
    worst = std::max(worst, (frame_at(d, data, "l_" + name) - mirror_point(frame_at(d, data, "r_" + name))).norm());
  }
}

BOOST_AUTO_TEST_CASE(left_arm_at_mirrored_bounds_is_the_mirror_image) {
  Rng rng(303);
  // Asymmetric ranges about random reference axes, so that both senses of every axis occur.
  JointRanges t;
  for (SlotRange& r : t.slots) r = {-rng.uniform(0.1, 2.5), rng.uniform(0.1, 2.5), random_unit(rng), 1};
  double worst = 0;
  for (int i = 0; i < 40; ++i) check_mirrored_bounds(half_vector(encode_screw(synthetic_robot(random_spec(rng), rng))), t, rng, worst);
  BOOST_TEST_MESSAGE("left arm at the mirrored range bounds against the mirrored right arm, 40 synthetic designs: " << worst);
  BOOST_TEST(worst < 1e-12);
  if (real_robots().empty()) return;
  const JointRanges real = joint_ranges(real_robots());
  worst = 0;
  for (const CuratedRobot& r : real_robots()) check_mirrored_bounds(half_vector(encode_screw(r)), real, rng, worst);
  BOOST_TEST_MESSAGE("the same on the curated robots with the dataset's ranges: " << worst);
  BOOST_TEST(worst < 1e-12);
}

// Malformed files are refused with the file and the line of the fault.
BOOST_AUTO_TEST_CASE(reader_rejects_malformed_files_with_file_and_line) {
  JointRanges t;
  t.slots[3] = {-0.5, 1.25, Vector3d(0, 0.6, 0.8), 4};
  const std::string good = joint_ranges_csv(t);
  // Round trip: the text reads back to the table.
  const JointRanges back = parse_joint_ranges(good, "good.csv");
  for (int h = 0; h < half_slots; ++h) {
    BOOST_TEST(back.slots[std::size_t(h)].robots == t.slots[std::size_t(h)].robots);
    BOOST_TEST(std::abs(back.slots[std::size_t(h)].lower - t.slots[std::size_t(h)].lower) < 1e-15);
    BOOST_TEST(std::abs(back.slots[std::size_t(h)].upper - t.slots[std::size_t(h)].upper) < 1e-15);
    BOOST_TEST((back.slots[std::size_t(h)].axis - t.slots[std::size_t(h)].axis).norm() < 1e-15);
  }
  std::vector<std::string> lines;
  for (std::istringstream in(good); ;) {
    std::string l;
    if (!std::getline(in, l)) break;
    lines.push_back(l);
  }
  BOOST_REQUIRE(lines.size() == 2 + half_slots);  // comment, header, 20 rows
  struct Bad { std::size_t line; std::string text; const char* says; };
  const std::vector<Bad> bad = {
      {2, "slot,robots,lower,upper,axis_x,axis_y,axis_z", "header"},
      {6, "torso_4,4,-28.6,71.6,0,0.6,0.8", "expected slot 'torso_3'"},  // torso_3's row names another slot
      {6, "torso_4,0,-150,150,0,0", "7 fields"},
      {7, "torso_4,0,150,-150,0,0,0", "lower_deg <= upper_deg"},
      {8, "torso_5,0,-150,abc,0,0,0", "upper_deg"},
      {9, "neck_0,-1,-150,150,0,0,0", "robots"},
      {10, "neck_1,2.5,-150,150,0,0,0", "robots"},
      {11, "neck_2,1,-150,150,0,0.5,0", "unit"},
      {12, "neck_3,1,-150,nan,0,0,0", "finite"},
  };
  const fs::path dir = fs::temp_directory_path() / "lego_test_joint_ranges";
  fs::create_directories(dir);
  auto expect_error = [&](const std::string& text, std::size_t line, const std::string& says) {
    const fs::path file = dir / "bad.csv";
    std::ofstream(file, std::ios::binary) << text;
    try {
      load_joint_ranges(file.string());
      BOOST_ERROR("accepted a malformed file (expected '" << says << "' at line " << line << ")");
    } catch (const ParseError& e) {
      BOOST_TEST(e.file() == file.string());
      BOOST_TEST(e.line() == line, "line " << e.line() << " for '" << says << "': " << e.what());
      BOOST_TEST(e.message().find(says) != std::string::npos, e.what());
    }
  };
  auto join = [](const std::vector<std::string>& ls) {
    std::string out;
    for (const std::string& l : ls) out += l + "\n";
    return out;
  };
  for (const Bad& b : bad) {
    std::vector<std::string> ls = lines;
    ls[b.line - 1] = b.text;
    expect_error(join(ls), b.line, b.says);
  }
  std::vector<std::string> missing(lines.begin(), lines.end() - 1), extra = lines;
  extra.push_back(lines.back());
  expect_error(join(missing), missing.size(), "expected 20 slots, got 19");
  expect_error(join(extra), extra.size(), "end of the table");
  expect_error("# only a comment\n", 1, "header");
  try {
    load_joint_ranges((dir / "absent.csv").string());
    BOOST_ERROR("read a file that does not exist");
  } catch (const ParseError& e) {
    BOOST_TEST(e.file() == (dir / "absent.csv").string());
  }
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace ranges_cases

// ---------------------------------------------------------------------------------------------
// design/torque_budgets.hpp: per-slot torque budgets from the robots' effort limits, their file.
namespace budgets_cases {

using ranges_cases::elbow_robot;
using ranges_cases::elbow_half;
using ranges_cases::read_text;

// elbow_robot with its right elbow's stated effort (N·m; 0 = none).
CuratedRobot elbow_with_effort(Rng& rng, double effort) {
  CuratedRobot r = elbow_robot(rng, 1, -1, 1, 0);
  r.robot.sources[std::size_t(r.slots[full_offset(Group::elbow, Side::right)])].effort = effort;
  return r;
}

BOOST_AUTO_TEST_SUITE(torque_budgets_table)

// Medians by hand of limit / L⁴, L each robot's base-to-neck (encode_screw's scale); a robot without
// a stated effort, or with a placeholder (1e9), does not count, and the other slots have no budget.
BOOST_AUTO_TEST_CASE(median_of_limits_per_fourth_power_of_size) {
  Rng rng(302);
  const std::vector<CuratedRobot> robots = {elbow_with_effort(rng, 40), elbow_with_effort(rng, 10), elbow_with_effort(rng, 25),
                                            elbow_with_effort(rng, 0), elbow_with_effort(rng, 1e9)};
  BOOST_TEST(robot_torque_budgets(robots[4]).robots[elbow_half] == 0);
  BOOST_TEST(robot_torque_budgets(robots[0]).robots[elbow_half] == 1);
  BOOST_TEST(robot_torque_budgets(robots[0]).budget(elbow_half, encode_screw(robots[0]).scale) == 40.0, boost::test_tools::tolerance(1e-14));
  std::vector<double> expected;
  for (int i = 0; i < 3; ++i) expected.push_back(robots[std::size_t(i)].robot.sources[std::size_t(robots[std::size_t(i)].slots[full_offset(Group::elbow, Side::right)])].effort /
                                                 std::pow(encode_screw(robots[std::size_t(i)]).scale, 4));
  std::sort(expected.begin(), expected.end());
  BOOST_TEST(expected.front() < expected.back());  // the synthetic robots differ in size
  const TorqueBudgets t = torque_budgets(robots);
  BOOST_TEST(t.robots[elbow_half] == 3);
  BOOST_TEST(t.coefficient[elbow_half] == expected[1]);
  for (int h = 0; h < half_slots; ++h)
    if (h != elbow_half) BOOST_TEST((t.robots[std::size_t(h)] == 0 && t.coefficient[std::size_t(h)] == 0.0));
  const TorqueBudgets two = torque_budgets(std::vector<CuratedRobot>{robots[0], robots[1]});
  const auto scale4 = [&](int i) { return std::pow(encode_screw(robots[std::size_t(i)]).scale, 4); };
  BOOST_TEST(two.coefficient[elbow_half] == (40 / scale4(0) + 10 / scale4(1)) / 2, boost::test_tools::tolerance(1e-15));
}

// A decoded design's joints get their slot's budget at its size, both arms alike, growing as L⁴;
// joints without a slot name or a budget get 0.
BOOST_AUTO_TEST_CASE(a_design_gets_its_slots_budgets_at_its_size) {
  Rng rng(303);
  TorqueBudgets t;
  for (int h = 0; h < half_slots; ++h) t.coefficient[std::size_t(h)] = 100 + h, t.robots[std::size_t(h)] = 1;
  t.coefficient[elbow_half] = 0, t.robots[elbow_half] = 0;  // a slot no robot states a limit for
  const CuratedRobot r = elbow_with_effort(rng, 1);
  const DecodedDesign d = decode_screw(half_vector(encode_screw(r)));
  const Eigen::VectorXd b = joint_torque_budgets(d.model, t, 0.5), b2 = joint_torque_budgets(d.model, t, 1.0);
  const int sr = d.model.find_joint("r_shoulder_0"), sl = d.model.find_joint("l_shoulder_0"), er = d.model.find_joint("r_elbow_0");
  BOOST_REQUIRE((sr >= 0 && sl >= 0 && er >= 0));
  const double shoulder = t.coefficient[half_offset(Group::shoulder)];
  BOOST_TEST(b[sr] == shoulder * 0.0625);
  BOOST_TEST(b[sl] == b[sr]);
  BOOST_TEST(b2[sr] == 16 * b[sr]);
  BOOST_TEST(b[er] == 0.0);
  for (int j = 0; j < d.model.num_joints(); ++j) BOOST_TEST((b[j] > 0.0 || j == er || d.model.joint(j).name == "l_elbow_0"));
  kinematics::Model unnamed = lego::testing::humanoid_upper_body();
  BOOST_TEST(joint_torque_budgets(unnamed, t, 0.5).isZero());
  BOOST_CHECK_THROW(joint_torque_budgets(d.model, t, 0.0), InvalidArgument);
}

// The committed data/torque_budgets.csv is the table of the curated robots, byte for byte; and the
// budgets decrease down the arm, as the loads their joints carry do.
BOOST_AUTO_TEST_CASE(table_of_the_curated_robots_is_the_committed_file) {
  if (real_robots().empty()) {
    BOOST_TEST_MESSAGE("skipped: no shared robots folder (" << LEGO_SHARED_DATA_DIR << "/robots) or no data/curation/*.xml");
    return;
  }
  const fs::path file = fs::path(LEGO_SOURCE_DIR) / "data" / "torque_budgets.csv";
  const TorqueBudgets t = torque_budgets(real_robots());
  BOOST_TEST(torque_budgets_csv(t) == read_text(file));
  const TorqueBudgets read = load_torque_budgets(file.string());
  BOOST_TEST((read.coefficient == t.coefficient));
  BOOST_TEST((read.robots == t.robots));
  // The arm's main slots rest on most of the robots that state limits at all.
  for (Group g : {Group::shoulder, Group::elbow, Group::wrist}) BOOST_TEST(t.robots[std::size_t(half_offset(g))] >= 12);
  const double shoulder = t.coefficient[half_offset(Group::shoulder)], elbow = t.coefficient[elbow_half],
               wrist = t.coefficient[half_offset(Group::wrist)];
  BOOST_TEST(shoulder > elbow);
  BOOST_TEST(elbow > wrist);
}

BOOST_AUTO_TEST_CASE(reader_rejects_malformed_files_with_file_and_line) {
  TorqueBudgets t;
  t.coefficient[4] = 1234.5, t.robots[4] = 7;
  const std::string good = torque_budgets_csv(t);
  const TorqueBudgets back = parse_torque_budgets(good, "good.csv");
  BOOST_TEST((back.coefficient == t.coefficient && back.robots == t.robots));
  std::vector<std::string> lines;
  for (std::istringstream in(good);;) {
    std::string l;
    if (!std::getline(in, l)) break;
    lines.push_back(l);
  }
  BOOST_REQUIRE(lines.size() == 2 + half_slots);  // comment, header, 20 rows
  auto join = [](const std::vector<std::string>& ls) {
    std::string out;
    for (const std::string& l : ls) out += l + "\n";
    return out;
  };
  auto expect_error = [&](const std::string& text, std::size_t line, const std::string& says) {
    try {
      parse_torque_budgets(text, "bad.csv");
      BOOST_ERROR("accepted a malformed file (expected '" << says << "' at line " << line << ")");
    } catch (const ParseError& e) {
      BOOST_TEST(e.file() == "bad.csv");
      BOOST_TEST(e.line() == line, "line " << e.line() << " for '" << says << "': " << e.what());
      BOOST_TEST(e.message().find(says) != std::string::npos, e.what());
    }
  };
  struct Bad { std::size_t line; std::string text; const char* says; };
  for (const Bad& b : std::vector<Bad>{{2, "slot,robots,coefficient", "header"},
                                       {3, "torso_1,0,0", "expected slot 'torso_0'"},
                                       {4, "torso_1,-1,0", "robots"},
                                       {5, "torso_2,1.5,0", "robots"},
                                       {6, "torso_3,1,-2", "coefficient >= 0"},
                                       {7, "torso_4,1,inf", "finite"},
                                       {8, "torso_5,1", "3 fields"}}) {
    std::vector<std::string> ls = lines;
    ls[b.line - 1] = b.text;
    expect_error(join(ls), b.line, b.says);
  }
  std::vector<std::string> missing(lines.begin(), lines.end() - 1), extra = lines;
  extra.push_back(lines.back());
  expect_error(join(missing), missing.size(), "expected 20 slots, got 19");
  expect_error(join(extra), extra.size(), "end of the table");
  BOOST_CHECK_THROW(load_torque_budgets((fs::temp_directory_path() / "lego_absent_budgets.csv").string()), ParseError);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace budgets_cases

// ---------------------------------------------------------------------------------------------
// design/projection.hpp: snapping axes, merging anchors.
namespace projection_cases {

// The unit axis at `angle` from ±principal direction k, tilted towards a random perpendicular.
Vector3d tilted(Rng& rng, int k, double sign, double angle) {
  const Vector3d e = sign * Vector3d::Unit(k);
  const Vector3d p = random_unit(rng).cross(e).normalized();
  return std::cos(angle) * e + std::sin(angle) * p;
}

// A random design with exactly principal, near (< tolerance), far (> tolerance) and inactive axes.
enum class Kind { principal, near, far, inactive };
ScrewVector random_design(Rng& rng, std::array<Kind, half_slots>& kinds) {
  ScrewVector x;
  for (int h = 0; h < half_slots; ++h) {
    kinds[std::size_t(h)] = Kind(rng.below(4));
    const int k = int(rng.below(3));
    const double sign = rng.uniform() < 0.5 ? -1 : 1;
    Vector3d w;
    switch (kinds[std::size_t(h)]) {
      case Kind::principal: w = sign * Vector3d::Unit(k); break;
      case Kind::near: w = rng.uniform(0.5, 2) * tilted(rng, k, sign, deg2rad(rng.uniform(0.01, 9.9))); break;
      case Kind::far: w = rng.uniform(0.5, 2) * tilted(rng, k, sign, deg2rad(rng.uniform(10.1, 44.0))); break;
      case Kind::inactive: w = rng.uniform(0, 0.49) * tilted(rng, k, sign, deg2rad(rng.uniform(0, 5))); break;
    }
    x.segment<3>(6 * h) = w;
    x.segment<3>(6 * h + 3) = jitter(rng, 1.0);  // anchors far apart: merging is tested below
  }
  return x;
}

BOOST_AUTO_TEST_SUITE(projection)

BOOST_AUTO_TEST_CASE(axes_within_the_tolerance_snap_exactly_and_others_stay) {
  Rng rng(401);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<Kind, half_slots> kinds;
    const ScrewVector x = random_design(rng, kinds);
    ProjectionOptions o;
    o.anchor_tolerance = 0;  // axes only
    const ProjectedDesign p = project_design(x, o);
    int near = 0;
    for (int h = 0; h < half_slots; ++h) {
      const Vector3d w = x.segment<3>(6 * h), v = p.x.segment<3>(6 * h);
      BOOST_TEST((p.x.segment<3>(6 * h + 3) == x.segment<3>(6 * h + 3)));
      switch (kinds[std::size_t(h)]) {
        case Kind::principal:
        case Kind::near: {
          int k = 0;
          w.cwiseAbs().maxCoeff(&k);
          Vector3d e = Vector3d::Zero();
          e[k] = w[k] > 0 ? 1 : -1;
          BOOST_TEST((v == e), "slot " << h << ": " << v.transpose() << " is not " << e.transpose());
          near += kinds[std::size_t(h)] == Kind::near;
          break;
        }
        case Kind::far:
        case Kind::inactive: BOOST_TEST((v == w), "slot " << h << " moved"); break;
      }
    }
    BOOST_TEST(p.snapped == near);
    BOOST_TEST(p.merged == 0);
    BOOST_TEST(screw_n_tot(p.x) == screw_n_tot(x));  // activity, hence N_tot, is unchanged
  }
}

BOOST_AUTO_TEST_CASE(close_anchors_of_one_group_merge_to_their_mean) {
  ScrewVector x = ScrewVector::Zero();
  auto set = [&](int h, const Vector3d& w, const Vector3d& q) {
    x.segment<3>(6 * h) = w;
    x.segment<3>(6 * h + 3) = q;
  };
  const int sh = half_offset(Group::shoulder), wr = half_offset(Group::wrist), ua = half_offset(Group::upper_arm);
  const Vector3d p(0.1, -0.9, 0.4), d = Vector3d(1, 2, -2) / 3;
  // Shoulder: 0 and 1 are 0.02 apart, 2 is far: 0 and 1 merge, 2 stays.
  set(sh, Vector3d::UnitY(), p);
  set(sh + 1, Vector3d::UnitX(), p + 0.02 * d);
  set(sh + 2, Vector3d::UnitZ(), p + 0.3 * d);
  // The upper arm's anchor is 0.01 from shoulder 2, but in another group: it stays.
  set(ua, Vector3d::UnitZ(), p + 0.31 * d);
  // Wrist: a chain 0.03 + 0.03 apart; once 0 and 1 merge, their mean is 0.045 from 2: all three merge.
  const Vector3d w0 = p + Vector3d(0, 0, -0.8);
  set(wr, Vector3d::UnitX(), w0);
  set(wr + 1, Vector3d::UnitY(), w0 + 0.03 * d);
  set(wr + 2, Vector3d::UnitZ(), w0 + 0.0601 * d);
  // Torso: slots 0 and 2 active, 1 inactive between them (dropped by the decoder, so 0 and 2 are
  // neighbours): 0 and 2 merge, the inactive anchor stays.
  set(0, Vector3d::UnitZ(), Vector3d(0, 0, 0.2));
  set(1, Vector3d(0.1, 0, 0), Vector3d(0, 0, 0.21));
  set(2, Vector3d::UnitY(), Vector3d(0.01, 0, 0.22));
  const ProjectedDesign p1 = project_design(x);
  auto q = [&](int h) { return Vector3d(p1.x.segment<3>(6 * h + 3)); };
  auto q0 = [&](int h) { return Vector3d(x.segment<3>(6 * h + 3)); };
  BOOST_TEST((q(sh) == q(sh + 1)));
  BOOST_TEST((q(sh) - (q0(sh) + q0(sh + 1)) / 2).norm() < 1e-15);
  BOOST_TEST((q(sh + 2) == q0(sh + 2)));
  BOOST_TEST((q(ua) == q0(ua)));
  BOOST_TEST((q(wr) == q(wr + 1)));
  BOOST_TEST((q(wr + 1) == q(wr + 2)));
  BOOST_TEST((q(wr) - (q0(wr) + q0(wr + 1) + q0(wr + 2)) / 3).norm() < 1e-15);
  BOOST_TEST((q(0) == q(2)));
  BOOST_TEST((q(1) == q0(1)));
  BOOST_TEST(p1.merged == 2 + 3 + 2);
  BOOST_TEST(p1.snapped == 0);
  // Every group keeps its point of interest (the mean of all its slots' anchors).
  for (int g = 0; g < num_group_kinds; ++g) {
    Vector3d before = Vector3d::Zero(), after = Vector3d::Zero();
    for (int h = half_offset(Group(g)); h < half_offset(Group(g)) + slot_count(Group(g)); ++h) before += q0(h), after += q(h);
    BOOST_TEST((before - after).norm() < 1e-14);
  }
  // The decoded JOI do not move.
  const DecodedDesign a = decode_screw(x), b = decode_screw(p1.x);
  for (int f = 0; f < a.model.num_frames(); ++f) BOOST_TEST((a.model.frame(f).pose.p - b.model.frame(f).pose.p).norm() < 1e-14);
}

BOOST_AUTO_TEST_CASE(projection_is_idempotent) {
  Rng rng(403);
  int snapped = 0, merged = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::array<Kind, half_slots> kinds;
    ScrewVector x = trial % 2 ? random_design(rng, kinds) : ScrewVector(half_vector(encode_screw(synthetic_robot(random_spec(rng), rng))));
    // Crowd the anchors so that merges, and chains of merges, happen.
    for (int h = 0; h < half_slots; ++h) x.segment<3>(6 * h + 3) = x.segment<3>(6 * h + 3) * 0.1 + jitter(rng, 0.03);
    const ProjectedDesign once = project_design(x), twice = project_design(once.x);
    BOOST_TEST((twice.x == once.x));
    BOOST_TEST(twice.snapped == 0);
    BOOST_TEST(twice.merged == 0);
    snapped += once.snapped, merged += once.merged;
  }
  BOOST_TEST_MESSAGE("300 random designs: " << snapped << " axes snapped, " << merged << " anchors merged, all fixed points");
  BOOST_TEST(snapped > 0);
  BOOST_TEST(merged > 0);
}

BOOST_AUTO_TEST_CASE(an_already_projected_design_is_unchanged) {
  ScrewVector x = ScrewVector::Zero();
  BOOST_TEST((project_design(x).x == x));  // no joints at all
  Rng rng(404);
  for (int h = 0; h < half_slots; ++h) {
    Vector3d w = Vector3d::Zero();
    w[int(rng.below(3))] = rng.uniform() < 0.5 ? -1 : 1;
    x.segment<3>(6 * h) = w;
    x.segment<3>(6 * h + 3) = Vector3d(0.1 * h, -0.2 * h, 0.05);  // neighbours ≥ 0.22 apart
  }
  const ProjectedDesign p = project_design(x);
  BOOST_TEST((p.x == x));
  BOOST_TEST(p.snapped == 0);
  BOOST_TEST(p.merged == 0);
  // Bad input is an InvalidArgument.
  ProjectionOptions wide;
  wide.axis_tolerance = deg2rad(45.0);
  BOOST_CHECK_THROW(project_design(x, wide), InvalidArgument);
  ProjectionOptions negative;
  negative.anchor_tolerance = -1;
  BOOST_CHECK_THROW(project_design(x, negative), InvalidArgument);
  ScrewVector nan = x;
  nan[7] = std::nan("");
  BOOST_CHECK_THROW(project_design(nan), InvalidArgument);
  BOOST_CHECK_THROW(project_design(Eigen::VectorXd::Zero(119)), InvalidArgument);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace projection_cases

// Every template of the two headers compiles for float.
template struct lego::design::JointRangesTpl<float>;
template lego::design::JointRangesTpl<float> lego::design::joint_ranges(const std::vector<lego::design::CuratedRobotTpl<float>>&);
template void lego::design::apply_joint_ranges(lego::design::DecodedDesignTpl<float>&, const lego::design::JointRangesTpl<float>&);
template std::string lego::design::joint_ranges_csv(const lego::design::JointRangesTpl<float>&);
template lego::design::JointRangesTpl<float> lego::design::parse_joint_ranges<float>(std::string_view, const std::string&);
template lego::design::ProjectedDesignTpl<float> lego::design::project_design(
    const Eigen::MatrixBase<lego::design::ScrewVectorTpl<float>>&, const lego::design::ProjectionOptionsTpl<float>&);
