#pragma once
// The automatic curator: proposes a Curation from an io::Robot alone (docs/curation.md), or refuses
// the robot with a reason (CurationRefused: no arms, one arm, a group needing more slots than the
// taxonomy has, or arms it cannot tell apart) — it never truncates a group or guesses silently.
//  1. Candidate joints: revolute, not a mimic follower, and not named as a finger, gripper, hand
//     closure, wheel, leg, sensor or eye joint; then legs by geometry: the chain to a tip whose
//     carried bodies reach the lowest tenth of the robot's height, a quarter of it below the base, and
//     that leaves the other chains no higher than the base (a hip, not a shoulder) is a leg.
//  2. Base: the root body (the free joint's body for a floating robot, the body a planar base's yaw
//     turns), past roots whose only child is welded to them; "world" (the file's origin) when the
//     file has several root bodies.
//  3. Limbs: the tips of the candidate-joint tree with at least 3 joints on their chain, the head
//     (a tip named head/neck) aside. None: no_arms; limbs on one side of the base only, or one
//     chain: one_arm. The left (right) arm is the limb whose joints lie, on average, at y > 0 (< 0)
//     in the canonical frame, the longest chain if several; its hand body is a body rigidly attached
//     after the tip named hand/palm/gripper/ee/tool/tcp/wrist, else the tip's body.
//  4. Torso: the joints both hands' chains share; neck: the chain to the head (a tip named head/neck,
//     else the highest remaining tip above both shoulders) minus the torso.
//  5. Each arm's remaining chain is split by joint names (clavicle/scapula/collar, shoulder, upper arm,
//     elbow, forearm/prosup, wrist) refined by geometry at the reference: the elbow is the elbow-named
//     (else any) joint whose axis is perpendicular to both the upper arm and the forearm (else the
//     most perpendicular elbow-named, else the most perpendicular of all); before
//     it, a joint turning about the upper arm that is not named shoulder is the upper arm; after it,
//     the first joint turning about the forearm that is not named wrist is the forearm; the rest fill
//     the shoulder and wrist groups in order, extra joints spilling into girdle / forearm.
//  6. Both arms take the same split when their chains have equal length (mirror consistency).
//  7. More joints than a group's slots (torso 6, neck 4, girdle 1, shoulder 3, wrist 3 after the
//     spills) is a refusal (too_many), never a truncation.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "lego/design/apose.hpp"
#include "lego/design/detail/curated_robot.hpp"
#include "lego/design/detail/curation_file.hpp"

namespace lego::design {

// Why a robot cannot be curated into the taxonomy (docs/curation.md).
enum class RefusalReason { no_arms, one_arm, too_many, other };

constexpr const char* refusal_name(RefusalReason r) {
  return r == RefusalReason::no_arms ? "no_arms" : r == RefusalReason::one_arm ? "one_arm"
       : r == RefusalReason::too_many ? "too_many" : "other";
}

// Thrown by propose_curation / auto_curate: the robot is refused, with the reason and a sentence.
class CurationRefused : public InvalidArgument {
 public:
  CurationRefused(RefusalReason reason, const std::string& message) : InvalidArgument(message), reason_(reason) {}
  RefusalReason reason() const { return reason_; }

 private:
  RefusalReason reason_;
};

namespace detail {

inline std::string lower(std::string s) {
  for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

inline bool contains_any(const std::string& s, std::initializer_list<const char*> words) {
  for (const char* w : words)
    if (s.find(w) != std::string::npos) return true;
  return false;
}

inline bool ends_with_any(const std::string& s, std::initializer_list<const char*> words) {
  for (const char* w : words) {
    const std::string t(w);
    if (s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0) return true;
  }
  return false;
}

// Joints that are never curated, by name.
inline bool excluded_joint_name(const std::string& name) {
  const std::string s = lower(name);
  // The spine's names win over a finger word ("middle_lumbar_Z" is on the midline, not a finger).
  if (contains_any(s, {"lumbar", "thoracic", "cervical", "spine", "vertebra"})) return false;
  return contains_any(s, {"finger", "thumb", "index", "middle", "ring", "pinky", "pinkie", "little", "grip", "hand",
                          "mcp", "pip", "dip", "cmc",  // the finger joints of anatomy (metacarpophalangeal, ...)
                          "palm", "wheel", "caster", "laser", "hokuyo", "camera", "range", "hip", "knee", "ankle",
                          "ank_", "toe", "foot", "leg", "tarsus", "shin", "heel", "crank", "rod", "achilles", "eye",
                          "jaw", "f_joint", "_prox", "_dist", "world", "lidar", "kinect", "sensor", "mimic"});
}

enum class NameClass { none, girdle, shoulder, upper_arm, elbow, forearm, wrist };

inline NameClass name_class(const std::string& name) {
  const std::string s = lower(name);
  if (contains_any(s, {"clavicle", "scapula", "girdle", "collar"})) return NameClass::girdle;
  if (contains_any(s, {"forearm", "prosup", "pronat"})) return NameClass::forearm;
  if (contains_any(s, {"upper_arm", "upperarm", "humer", "arm_z"})) return NameClass::upper_arm;
  if (contains_any(s, {"shoulder", "sho_"}) || ends_with_any(s, {"_s0", "_s1", "_s2"})) return NameClass::shoulder;
  if (contains_any(s, {"elbow"}) || ends_with_any(s, {"_e0", "_e1", "_el"})) return NameClass::elbow;
  if (contains_any(s, {"wrist"}) || ends_with_any(s, {"_w0", "_w1", "_w2"})) return NameClass::wrist;
  return NameClass::none;
}

// Names that mark a head or neck joint.
inline bool head_joint_name(const std::string& name) { return contains_any(lower(name), {"head", "neck"}); }

inline bool hand_like_body(const std::string& name) {
  const std::string s = lower(name);
  return contains_any(s, {"hand", "palm", "gripper", "_ee", "ee_", "tool", "tcp", "wrist", "end_effector"});
}

template <class S>
S abs_cos(const Vector3<S>& a, const Vector3<S>& b) {
  using std::abs;
  const S n = a.norm() * b.norm();
  return n > S(0) ? S(abs(a.dot(b)) / n) : S(0);
}

// Splits one arm chain (model joint indices, root first) into the six arm groups.
// `who` starts the refusal message (too_many) naming the robot and the arm.
template <class S>
std::array<std::vector<int>, 6> split_arm(const io::RobotTpl<S>& robot, const std::vector<int>& chain,
                                          const Vector3<S>& hand, const std::string& who) {
  const kinematics::ModelTpl<S>& m = robot.model;
  std::array<std::vector<int>, 6> groups;
  auto at = [&](Group g) -> std::vector<int>& { return groups[int(g) - int(Group::girdle)]; };
  if (chain.empty()) return groups;
  std::vector<NameClass> cls;
  for (int j : chain) cls.push_back(name_class(m.joint(j).name));
  // Shoulder point estimate: mean anchor of the shoulder-named joints, else the first non-girdle joint.
  Vector3<S> shoulder = Vector3<S>::Zero();
  int ns = 0;
  for (std::size_t i = 0; i < chain.size(); ++i)
    if (cls[i] == NameClass::shoulder) shoulder += m.joint(chain[i]).anchor, ++ns;
  if (ns) shoulder /= S(ns);
  else shoulder = m.joint(chain[cls[0] == NameClass::girdle && chain.size() > 1 ? 1 : 0]).anchor;

  // The elbow: among joints whose axis is perpendicular (|cos| < 0.5) to the arm segments on both
  // sides of it (from the nearest distinct anchor before it to the nearest distinct anchor or the hand
  // after it), the one farthest from both the first arm anchor and the hand; elbow-named joints first.
  std::vector<Vector3<S>> points;
  for (int j : chain) points.push_back(m.joint(j).anchor);
  points.push_back(hand);
  const S distinct = S(1e-2) * std::max(S((hand - points.front()).norm()), S(1e-9));
  auto perpendicularity = [&](std::size_t i) {
    const Vector3<S>& a = points[i];
    S worst = 0;
    for (std::size_t k = i; k-- > 0;)
      if ((points[k] - a).norm() > distinct) {
        const Vector3<S> segment = a - points[k];
        worst = std::max(worst, abs_cos(m.joint(chain[i]).axis, segment));
        break;
      }
    for (std::size_t k = i + 1; k < points.size(); ++k)
      if ((points[k] - a).norm() > distinct) {
        const Vector3<S> segment = points[k] - a;
        worst = std::max(worst, abs_cos(m.joint(chain[i]).axis, segment));
        break;
      }
    return worst;
  };
  // Passes: elbow-named and perpendicular (the farthest); elbow-named (the most perpendicular: the
  // file's name beats a bent reference pose); not wrist-named and perpendicular; the most perpendicular.
  int elbow = -1;
  S best = -1;
  for (int pass = 0; pass < 4 && elbow < 0; ++pass) {
    best = -ScalarTraits<S>::infinity();
    for (std::size_t i = 1; i < chain.size(); ++i) {
      if (pass < 2 && cls[i] != NameClass::elbow) continue;
      if (pass == 2 && cls[i] == NameClass::wrist) continue;
      if ((pass == 0 || pass == 2) && perpendicularity(i) >= S(0.5)) continue;
      const S reach = std::min(S((points[i] - points.front()).norm()), S((hand - points[i]).norm()));
      const S score = pass == 0 || pass == 2 ? reach : S(-perpendicularity(i));
      if (score > best) best = score, elbow = int(i);
    }
  }
  if (elbow < 0) elbow = std::min<int>(3, int(chain.size()) - 1);
  at(Group::elbow).push_back(chain[elbow]);
  const Vector3<S> E = m.joint(chain[elbow]).anchor;

  // Before the elbow.
  std::vector<int> pre;
  for (int i = 0; i < elbow; ++i) {
    const int j = chain[i];
    const Vector3<S> upper_arm = E - shoulder;
    const bool along = abs_cos(m.joint(j).axis, upper_arm) > S(0.8);
    if (cls[i] == NameClass::girdle && at(Group::girdle).empty()) at(Group::girdle).push_back(j);
    else if (cls[i] == NameClass::upper_arm && at(Group::upper_arm).empty()) at(Group::upper_arm).push_back(j);
    else if (cls[i] == NameClass::elbow && along && at(Group::upper_arm).empty()) at(Group::upper_arm).push_back(j);
    else if (cls[i] == NameClass::none && i == elbow - 1 && along && i >= 2 &&
             (m.joint(j).anchor - shoulder).norm() > S(0.15) * (E - shoulder).norm() &&
             at(Group::upper_arm).empty())
      at(Group::upper_arm).push_back(j);
    else pre.push_back(j);
  }
  // Extra shoulder-region joints: the first spills into the girdle, the last into the upper arm.
  if (pre.size() > 3 && at(Group::girdle).empty()) {
    at(Group::girdle).push_back(pre.front());
    pre.erase(pre.begin());
  }
  if (pre.size() > 3 && at(Group::upper_arm).empty()) {
    at(Group::upper_arm).push_back(pre.back());
    pre.pop_back();
  }
  auto names = [&](const std::vector<int>& js) {
    std::string out;
    for (int j : js) out += (out.empty() ? "" : " ") + m.joint(j).name;
    return out;
  };
  if (pre.size() > 3)
    throw CurationRefused(RefusalReason::too_many, who + "the shoulder region has " + std::to_string(pre.size() + at(Group::girdle).size() + at(Group::upper_arm).size()) +
                                                       " joints (" + names(pre) + " after girdle and upper arm), more than girdle 1 + shoulder 3 + upper arm 1");
  at(Group::shoulder) = pre;

  // After the elbow.
  std::vector<int> post;
  for (std::size_t i = elbow + 1; i < chain.size(); ++i) {
    const int j = chain[i];
    const Vector3<S> forearm = hand - E;
    const bool along = abs_cos(m.joint(j).axis, forearm) > S(0.8);
    if (at(Group::forearm).empty() && post.empty() &&
        (cls[i] == NameClass::forearm || (along && cls[i] != NameClass::wrist && chain.size() - i >= 2)))
      at(Group::forearm).push_back(j);
    else post.push_back(j);
  }
  if (post.size() > 3 && at(Group::forearm).empty()) {
    at(Group::forearm).push_back(post.front());
    post.erase(post.begin());
  }
  if (post.size() > 3)
    throw CurationRefused(RefusalReason::too_many, who + "after the elbow and the forearm there are " + std::to_string(post.size()) +
                                                       " joints (" + names(post) + "), more than the wrist's 3 slots");
  at(Group::wrist) = post;
  return groups;
}

}  // namespace detail

// A proposed curation of `robot` (id and file as given), without a pose; `rotation_rpy` takes the
// file's world to the canonical frame. Throws InvalidArgument when no two arms can be found.
template <class S>
Curation propose_curation(const io::RobotTpl<S>& robot, const std::string& id, const std::string& file,
                          const Eigen::Vector3d& rotation_rpy = Eigen::Vector3d::Zero()) {
  using std::abs;
  const kinematics::ModelTpl<S>& m = robot.model;
  const int n = m.num_joints();
  const std::string who = "automatic curation of '" + id + "' (" + robot.file + "): ";
  const Matrix3<S> R = curation_rotation<S>(rotation_rpy);
  std::vector<char> kept(n, 0), follower(n, 0);
  for (const io::MimicTpl<S>& mm : robot.mimics)
    if (mm.joint >= 0) follower[mm.joint] = 1;
  for (int j = 0; j < n; ++j)
    kept[j] = m.joint(j).type == kinematics::JointType::revolute && !follower[j] && !detail::excluded_joint_name(m.joint(j).name);

  int planar_base = -1;
  // A planar mobile base (two orthogonal horizontal slides, then a yaw about the vertical, nothing
  // else before them: MJCF planar_x/y/theta, URDF planar joints) moves the whole robot: its yaw is
  // not a waist, and the base is the body it turns.
  for (int j = 0; j < n; ++j) {
    if (m.joint(j).type != kinematics::JointType::revolute || abs(S((R * m.joint(j).axis).z())) < S(0.99)) continue;
    std::vector<Vector3<S>> slides;
    bool only_slides = true;
    for (int a = m.joint(j).parent; a >= 0; a = m.joint(a).parent) {
      if (m.joint(a).type != kinematics::JointType::prismatic) only_slides = false;
      else slides.push_back(R * m.joint(a).axis);
    }
    bool planar = false;
    for (std::size_t a = 0; a < slides.size(); ++a)
      for (std::size_t b = a + 1; b < slides.size(); ++b)
        planar = planar || (abs(slides[a].z()) < S(0.01) && abs(slides[b].z()) < S(0.01) && abs(slides[a].dot(slides[b])) < S(0.01));
    if (only_slides && planar) {
      kept[j] = 0;
      planar_base = robot.sources[j].body;
    }
  }
  // Base body: the root (the free joint's body, the planar base's body), past roots whose only child
  // is welded to them (world, footprint and dummy links: everything hangs from the child); the file's
  // origin ("world") when the file has several roots (two arms on a table).
  int roots = 0;
  for (const auto& b : robot.bodies) roots += b.parent < 0;
  int base = planar_base >= 0 ? planar_base : robot.base_body;
  for (;;) {
    std::vector<int> children;
    for (std::size_t b = 0; b < robot.bodies.size(); ++b)
      if (robot.bodies[b].parent == base) children.push_back(int(b));
    if (children.size() == 1 && robot.bodies[children[0]].joints.empty()) base = children[0];
    else break;
  }
  const bool world_base = roots > 1 && !robot.floating_base && planar_base < 0;
  const Vector3<S> base_p = world_base ? Vector3<S>::Zero() : Vector3<S>(R * robot.bodies[base].pose.p);

  auto chain_of = [&](int j) {
    std::vector<int> c;
    if (j < 0) return c;
    const auto [first, last] = m.path(j);
    for (const int* it = first; it != last; ++it)
      if (kept[*it]) c.push_back(*it);
    return c;
  };
  // Tips: kept joints with no kept descendant.
  auto find_tips = [&] {
    std::vector<char> has_kept_child(n, 0);
    for (int j = 0; j < n; ++j)
      if (kept[j])
        for (int a = m.joint(j).parent; a >= 0; a = m.joint(a).parent)
          if (kept[a]) has_kept_child[a] = 1;
    std::vector<int> out;
    for (int j = 0; j < n; ++j)
      if (kept[j] && !has_kept_child[j]) out.push_back(j);
    return out;
  };
  std::vector<int> tips = find_tips();

  // Legs by geometry: a chain that leaves the others near the base's height or below (a hip, not a
  // shoulder) and whose carried bodies reach the lowest tenth of the robot's height, a quarter of it
  // below the base. Their joints leave the candidates (up to a joint another limb shares).
  auto z_of = [&](const io::BodyTpl<S>& b) { return S((R * b.pose.p).z()); };
  S zmin = ScalarTraits<S>::infinity(), zmax = -zmin;
  for (const auto& b : robot.bodies) zmin = std::min(zmin, z_of(b)), zmax = std::max(zmax, z_of(b));
  std::vector<int> tips_through(n, 0);  // how many tips' chains pass through each joint
  for (int t : tips)
    for (int j : chain_of(t)) ++tips_through[j];
  std::vector<char> leg(n, 0), limb(n, 0);
  const S height = zmax - zmin;
  for (int t : tips) {
    S low = ScalarTraits<S>::infinity();
    for (const auto& b : robot.bodies)
      if (b.carrier >= 0 && m.supports(t, b.carrier)) low = std::min(low, z_of(b));
    S root_z = base_p.z();  // where the chain leaves the others (a hip, a shoulder)
    for (int j : chain_of(t))
      if (tips_through[j] == 1) {
        root_z = S((R * m.joint(j).anchor).z());
        break;
      }
    const bool is_leg = root_z < base_p.z() + S(0.1) * height && low - zmin < S(0.1) * height &&
                        low < base_p.z() - S(0.25) * height;
    for (int j : chain_of(t)) (is_leg ? leg : limb)[j] = 1;
  }
  for (int j = 0; j < n; ++j)
    if (leg[j] && !limb[j]) kept[j] = 0;
  tips = find_tips();

  // Limbs: tips with at least 3 joints on their chain, the head aside.
  auto head_named = [&](int t) {
    for (int j : chain_of(t))
      if (detail::head_joint_name(m.joint(j).name)) return true;
    return false;
  };
  std::vector<int> limbs;
  for (int t : tips)
    if (chain_of(t).size() >= 3 && !head_named(t)) limbs.push_back(t);
  if (limbs.empty())
    throw CurationRefused(RefusalReason::no_arms, who + "no arms: no chain of 3 or more arm joints " +
                                                      "(legs, wheels, fingers and grippers are not arm joints)");
  // A limb's side: the mean lateral position of its joints (where the arm is, not where its hand
  // happens to be at the reference: YuMi's hands cross in front of it).
  S scale = 0;
  for (int t : tips) scale = std::max(scale, S((R * m.joint(t).anchor - base_p).norm()));
  const S eps = S(0.05) * scale;
  auto lateral = [&](int t) {
    S y = 0;
    const std::vector<int> ch = chain_of(t);
    for (int j : ch) y += S((R * m.joint(j).anchor - base_p).y());
    return S(y / S(ch.size()));
  };
  int tip[2] = {-1, -1};
  for (int t : limbs) {
    const S y = lateral(t);
    const int side = y > eps ? 0 : y < -eps ? 1 : -1;
    if (side < 0) continue;
    const std::size_t len = chain_of(t).size();
    if (tip[side] < 0 || len > chain_of(tip[side]).size() || (len == chain_of(tip[side]).size() && abs(y) > abs(lateral(tip[side]))))
      tip[side] = t;
  }
  if (tip[0] < 0 || tip[1] < 0) {
    // One chain (with its branches), or every limb on one side: a single arm. Otherwise the limbs
    // are there but not to the left and right of the base: the file's frame is not x forward, z up.
    bool one_chain = true;
    for (int t : limbs) one_chain = one_chain && chain_of(t).front() == chain_of(limbs[0]).front();
    if (one_chain || tip[0] >= 0 || tip[1] >= 0)
      throw CurationRefused(RefusalReason::one_arm, who + "one arm (" + std::to_string(chain_of(limbs[0]).size()) +
                                                        " joints to " + m.joint(limbs[0]).name + "); the taxonomy has a left and a right arm");
    throw CurationRefused(RefusalReason::other, who + std::to_string(limbs.size()) + " limbs, but none has its end " +
                                                    "left (y > 0) or right (y < 0) of the base: give the rotation of the file's world to x forward, y left, z up");
  }

  Curation c;
  c.robot = id;
  c.file = file;
  c.base = world_base ? std::string(world_body) : robot.bodies[base].name;
  c.rotation_rpy = rotation_rpy;
  const std::vector<int> chains[2] = {chain_of(tip[0]), chain_of(tip[1])};
  std::size_t common = 0;
  while (common < chains[0].size() && common < chains[1].size() && chains[0][common] == chains[1][common]) ++common;
  std::vector<int> torso(chains[0].begin(), chains[0].begin() + common);
  if (torso.size() > std::size_t(slot_count(Group::torso)))
    throw CurationRefused(RefusalReason::too_many, who + "the torso (the joints both arms share) has " + std::to_string(torso.size()) +
                                                       " joints, more than its 6 slots");
  for (int j : torso) {
    if (detail::head_joint_name(m.joint(j).name))
      throw CurationRefused(RefusalReason::other, who + "both arms hang from the neck joint '" + m.joint(j).name +
                                                      "': the taxonomy puts the neck after the torso, off the arms");
    c.torso.push_back(m.joint(j).name);
  }

  // Hand bodies.
  Vector3<S> hand_p[2];
  for (int s = 0; s < 2; ++s) {
    const int tb = robot.sources[tip[s]].body;
    int hand = tb;
    for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
      if (robot.bodies[b].carrier != tip[s] || !detail::hand_like_body(robot.bodies[b].name)) continue;
      hand = int(b);
      break;
    }
    c.arms[s].hand = robot.bodies[hand].name;
    hand_p[s] = robot.bodies[hand].pose.p;
  }

  // Neck.
  const int arm_root[2] = {common < chains[0].size() ? chains[0][common] : chains[0].back(),
                           common < chains[1].size() ? chains[1][common] : chains[1].back()};
  int head = -1;
  S head_z = -ScalarTraits<S>::infinity();
  for (int t : tips) {
    if (t == tip[0] || t == tip[1]) continue;
    const std::vector<int> ch = chain_of(t);
    if (ch.size() < common || !std::equal(torso.begin(), torso.end(), ch.begin() + (common - torso.size()))) continue;
    const bool named = head_named(t);
    // An unnamed head must sit above both shoulders (a wheel's steering chain is not a neck).
    const S shoulders = std::min(S((R * m.joint(arm_root[0]).anchor).z()), S((R * m.joint(arm_root[1]).anchor).z()));
    if (!named && !(S((R * m.joint(t).anchor).z()) > shoulders)) continue;
    const S z = S((R * m.joint(t).anchor).z()) + (named ? S(1e6) : S(0));
    if (z > head_z) head_z = z, head = t;
  }
  if (head >= 0) {
    for (int j : chain_of(head))
      if (std::find(torso.begin(), torso.end(), j) == torso.end() &&
          std::find(chains[0].begin(), chains[0].end(), j) == chains[0].end() &&
          std::find(chains[1].begin(), chains[1].end(), j) == chains[1].end())
        c.neck.push_back(m.joint(j).name);
    if (c.neck.size() > std::size_t(slot_count(Group::neck)))
      throw CurationRefused(RefusalReason::too_many, who + "the neck has " + std::to_string(c.neck.size()) + " joints, more than its 4 slots");
  }

  // Arms.
  std::array<std::vector<int>, 6> split[2];
  std::vector<int> arm[2];
  for (int s = 0; s < 2; ++s) {
    arm[s].assign(chains[s].begin() + common, chains[s].end());
    split[s] = detail::split_arm(robot, arm[s], hand_p[s], who + (s == 0 ? "left arm: " : "right arm: "));
  }
  if (arm[0].size() == arm[1].size()) {
    // Mirror consistency: the right arm takes the left arm's split by chain position.
    for (int g = 0; g < 6; ++g) {
      split[1][g].clear();
      for (int j : split[0][g]) {
        const std::size_t i = std::find(arm[0].begin(), arm[0].end(), j) - arm[0].begin();
        split[1][g].push_back(arm[1][i]);
      }
    }
  }
  for (int s = 0; s < 2; ++s)
    for (int g = 0; g < 6; ++g)
      for (int j : split[s][g]) c.arms[s].groups[g].push_back(m.joint(j).name);
  c.note = "automatic curation";
  return c;
}

// The proposed curation with its A-pose solved (the <pose> entries filled).
template <class S>
Curation auto_curate(const io::RobotTpl<S>& robot, const std::string& id, const std::string& file,
                     const Eigen::Vector3d& rotation_rpy = Eigen::Vector3d::Zero()) {
  Curation c = propose_curation(robot, id, file, rotation_rpy);
  const CuratedRobotTpl<S> r = resolve(c, robot);
  c.pose = apose_entries(r, solve_apose(r).q);
  return c;
}

// Per-group agreement of two curations of one robot: for every full-layout group (torso, neck, then
// girdle .. wrist of the left and of the right arm), whether both list the same joints in the same order.
inline std::array<bool, 14> group_agreement(const Curation& a, const Curation& b) {
  std::array<bool, 14> same{};
  int k = 0;
  same[k++] = a.torso == b.torso;
  same[k++] = a.neck == b.neck;
  for (Side s : {Side::left, Side::right})
    for (int g = int(Group::girdle); g <= int(Group::wrist); ++g) same[k++] = a.group(Group(g), s) == b.group(Group(g), s);
  return same;
}

}  // namespace lego::design

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_AUTO_CURATE_INSTANCES(prefix) prefix template design::Curation design::propose_curation(const io::RobotTpl<double>&, const std::string&, const std::string&, const Eigen::Vector3d&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_AUTO_CURATE_INSTANCES(extern)
}  // namespace lego
#endif
