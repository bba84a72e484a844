// Curation files (design/curation.hpp), the A-pose rule (design/apose.hpp) and the automatic curator
// (design/auto_curate.hpp): format round trip and errors on a small in-memory robot, then every
// committed data/curation/<id>.xml against its robot in the shared data (skipped when absent).
#define BOOST_TEST_MODULE curation
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "lego/design/auto_curate.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/io/load_robot.hpp"

using namespace lego::design;
namespace fs = std::filesystem;

namespace {

double deg(double rad) { return rad * 180.0 / lego::ScalarTraits<double>::pi(); }

// A two-armed toy: base → l/r shoulder pitch (y), roll (x) → elbow (y) → hand; arms hanging at q = 0.
const char* toy_urdf = R"(<robot name="toy">
  <link name="base"/><link name="l_up"/><link name="l_up2"/><link name="l_fore"/><link name="l_hand"/>
  <link name="r_up"/><link name="r_up2"/><link name="r_fore"/><link name="r_hand"/>
  <joint name="l_shoulder_pitch" type="revolute"><parent link="base"/><child link="l_up"/><origin xyz="0 0.2 1"/><axis xyz="0 1 0"/><limit lower="-3" upper="3"/></joint>
  <joint name="l_shoulder_roll" type="revolute"><parent link="l_up"/><child link="l_up2"/><axis xyz="1 0 0"/><limit lower="-3" upper="3"/></joint>
  <joint name="l_elbow" type="revolute"><parent link="l_up2"/><child link="l_fore"/><origin xyz="0 0 -0.3"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="0"/></joint>
  <joint name="l_hand_fixed" type="fixed"><parent link="l_fore"/><child link="l_hand"/><origin xyz="0 0 -0.25"/></joint>
  <joint name="r_shoulder_pitch" type="revolute"><parent link="base"/><child link="r_up"/><origin xyz="0 -0.2 1"/><axis xyz="0 1 0"/><limit lower="-3" upper="3"/></joint>
  <joint name="r_shoulder_roll" type="revolute"><parent link="r_up"/><child link="r_up2"/><axis xyz="1 0 0"/><limit lower="-3" upper="3"/></joint>
  <joint name="r_elbow" type="revolute"><parent link="r_up2"/><child link="r_fore"/><origin xyz="0 0 -0.3"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="0"/></joint>
  <joint name="r_hand_fixed" type="fixed"><parent link="r_fore"/><child link="r_hand"/><origin xyz="0 0 -0.25"/></joint>
</robot>)";

lego::io::Robot toy() { return lego::io::parse_urdf(toy_urdf, "toy.urdf"); }

const char* toy_curation = R"(<curation robot="toy" file="toy.urdf" base="base" rotation="0 0 0.25">
  <note>a &lt;note&gt; with &amp; escapes</note>
  <group name="torso"/>
  <arm side="left" hand="l_hand" hand_point="0.01 0 -0.02">
    <group name="shoulder"><joint name="l_shoulder_pitch"/><joint name="l_shoulder_roll"/></group>
    <group name="elbow"><joint name="l_elbow"/></group>
  </arm>
  <arm side="right" hand="r_hand">
    <group name="shoulder"><joint name="r_shoulder_pitch"/><joint name="r_shoulder_roll"/></group>
    <group name="elbow"><joint name="r_elbow"/></group>
  </arm>
  <pose joint="l_elbow" q="-0.5"/>
</curation>)";

Curation parse_text(const std::string& text) { return parse_curation(lego::io::xml::parse(text, "test.xml")); }

template <class E>
void expect_error(const std::string& text, const std::string& fragment, bool resolve_it) {
  try {
    const Curation c = parse_text(text);
    if (resolve_it) resolve(c, toy());
  } catch (const E& e) {
    BOOST_TEST_INFO("message: " << e.what());
    BOOST_CHECK(std::string(e.what()).find(fragment) != std::string::npos);
    return;
  }
  BOOST_ERROR("expected an error containing '" << fragment << "'");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  BOOST_REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

BOOST_AUTO_TEST_CASE(round_trip_keeps_every_field) {
  const Curation a = parse_text(toy_curation);
  const Curation b = parse_text(write_curation(a));
  BOOST_TEST(b.robot == "toy");
  BOOST_TEST(b.note == "a <note> with & escapes");
  BOOST_TEST(b.rotation_rpy.isApprox(Eigen::Vector3d(0, 0, 0.25)));
  BOOST_TEST(b.arms[0].hand_point.isApprox(Eigen::Vector3d(0.01, 0, -0.02)));
  BOOST_TEST(b.arms[1].hand_point.isZero());
  for (Side s : {Side::left, Side::right}) {
    BOOST_TEST(b.arms[int(s)].hand == a.arms[int(s)].hand);
    for (int g = 0; g < num_group_kinds; ++g) BOOST_TEST(b.group(Group(g), s) == a.group(Group(g), s));
  }
  BOOST_REQUIRE_EQUAL(b.pose.size(), 1u);
  BOOST_TEST(b.pose[0].first == "l_elbow");
  BOOST_TEST(b.pose[0].second == -0.5);
  BOOST_TEST(write_curation(b) == write_curation(a));  // the writer is a fixed point
  // Quotes and apostrophes in text and in attribute values survive the round trip.
  Curation q = a;
  q.note = "the robot's \"arm\" & <hand>";
  q.base = "base \"1\"'s";
  const Curation r = parse_text(write_curation(q));
  BOOST_TEST(r.note == q.note);
  BOOST_TEST(r.base == q.base);
}

BOOST_AUTO_TEST_CASE(bad_curations_say_what_is_wrong) {
  using lego::InvalidArgument;
  using lego::ParseError;
  expect_error<ParseError>(replace(toy_curation, "name=\"elbow\"><joint name=\"l_elbow\"", "name=\"knee\"><joint name=\"l_elbow\""),
                           "unknown anatomical group 'knee'", false);
  expect_error<InvalidArgument>(
      replace(toy_curation, "<group name=\"elbow\"><joint name=\"l_elbow\"/>", "<group name=\"elbow\"><joint name=\"l_elbow\"/><joint name=\"l_shoulder_roll\"/>"),
      "l_elbow has 2 joints, more than its 1 slots", true);
  expect_error<InvalidArgument>(replace(toy_curation, "<joint name=\"r_elbow\"/>", "<joint name=\"r_wrist\"/>"), "no joint 'r_wrist'", true);
  expect_error<InvalidArgument>(replace(toy_curation, "<joint name=\"r_elbow\"/>", "<joint name=\"l_elbow\"/>"),
                                "joint 'l_elbow' is curated twice", true);
  std::string one_arm = toy_curation;
  one_arm.erase(one_arm.find("  <arm side=\"right\""), one_arm.find("  <pose") - one_arm.find("  <arm side=\"right\""));
  expect_error<ParseError>(one_arm, "expected an <arm side=\"left\"> and an <arm side=\"right\">", false);
  expect_error<InvalidArgument>(replace(toy_curation, "hand=\"r_hand\"", "hand=\"r_palm\""), "no body 'r_palm'", true);
  expect_error<ParseError>(replace(toy_curation, "<group name=\"torso\"/>", "<group name=\"wrist\"/>"), "expected torso or neck outside <arm>",
                           false);
  // The taxonomy's order along the chain: a wrist proximal to the elbow, an arm joint of the other
  // arm, a hand the arm does not carry, a neck that carries an arm.
  const std::string wrist_first = replace(replace(toy_curation, "<group name=\"shoulder\"><joint name=\"l_shoulder_pitch\"/><joint name=\"l_shoulder_roll\"/></group>",
                                                  "<group name=\"shoulder\"><joint name=\"l_shoulder_pitch\"/></group>"),
                                          "<group name=\"elbow\"><joint name=\"l_elbow\"/></group>",
                                          "<group name=\"elbow\"><joint name=\"l_elbow\"/></group><group name=\"wrist\"><joint name=\"l_shoulder_roll\"/></group>");
  expect_error<InvalidArgument>(wrist_first, "l_wrist: joint 'l_shoulder_roll' does not follow 'l_elbow' along one chain", true);
  const std::string swapped = replace(replace(replace(toy_curation, "<joint name=\"l_elbow\"/>", "@"), "<joint name=\"r_elbow\"/>",
                                                     "<joint name=\"l_elbow\"/>"),
                                             "@", "<joint name=\"r_elbow\"/>");  // each arm's elbow on the other arm
  expect_error<InvalidArgument>(swapped, "l_elbow: joint 'r_elbow' does not follow 'l_shoulder_roll'", true);
  expect_error<InvalidArgument>(replace(toy_curation, "hand=\"r_hand\"", "hand=\"l_hand\""), "r_hand 'l_hand' is not carried by the arm's last joint 'r_elbow'",
                                true);
  expect_error<InvalidArgument>(replace(replace(toy_curation, "<group name=\"torso\"/>", "<group name=\"neck\"><joint name=\"l_shoulder_pitch\"/></group>"),
                                        "<group name=\"shoulder\"><joint name=\"l_shoulder_pitch\"/><joint name=\"l_shoulder_roll\"/></group>",
                                        "<group name=\"shoulder\"><joint name=\"l_shoulder_roll\"/></group>"),
                                "neck joint 'l_shoulder_pitch' carries the l_arm", true);
}

// On the toy the A-pose is known in closed form: roll ±30° about x, pitch 0, elbow straight (0).
BOOST_AUTO_TEST_CASE(apose_of_the_toy_is_the_closed_form) {
  Curation c = parse_text(toy_curation);
  c.rotation_rpy.setZero();
  c.arms[0].hand_point.setZero();
  c.pose.clear();
  const CuratedRobot r = resolve(c, toy());
  const Apose a = solve_apose(r);
  const lego::kinematics::Model& m = r.robot.model;
  // Left: rotating the hanging arm about +x by +30° swings it to +y (R_x(θ)(0,0,−1) = (0, sin θ, −cos θ)).
  BOOST_TEST(a.q[m.find_joint("l_shoulder_roll")] == lego::deg2rad(30.0), boost::test_tools::tolerance(1e-6));
  BOOST_TEST(a.q[m.find_joint("r_shoulder_roll")] == -lego::deg2rad(30.0), boost::test_tools::tolerance(1e-6));
  BOOST_TEST(std::abs(a.q[m.find_joint("l_shoulder_pitch")]) < 1e-6);
  BOOST_TEST(std::abs(a.q[m.find_joint("l_elbow")]) < 1e-6);
  for (const AposeArmResidual& e : a.arms) BOOST_TEST(e.worst() < 1e-6);
  BOOST_TEST(a.points[0].wrist.isApprox(Eigen::Vector3d(0, 0.2 + 0.55 * 0.5, 1 - 0.55 * std::sqrt(3.0) / 2), 1e-6));
}

// The A-pose rule and the automatic curator are generic on the scalar: the toy read in float curates
// as in double and reaches the closed form to float precision.
BOOST_AUTO_TEST_CASE(apose_of_the_toy_in_float) {
  const lego::io::RobotTpl<float> robot = lego::io::parse_urdf<float>(toy_urdf, "toy.urdf");
  BOOST_TEST(write_curation(propose_curation(robot, "toy", "toy.urdf")) == write_curation(propose_curation(toy(), "toy", "toy.urdf")));
  Curation c = parse_text(toy_curation);
  c.rotation_rpy.setZero();
  c.arms[0].hand_point.setZero();
  c.pose.clear();
  const CuratedRobotTpl<float> r = resolve(c, robot);
  AposeOptionsTpl<float> options;
  options.tolerance = 1e-5f;  // metres: float FK carries ~1e-7
  const AposeTpl<float> a = solve_apose(r, options);
  const lego::kinematics::ModelTpl<float>& m = r.robot.model;
  BOOST_TEST(double(a.q[m.find_joint("l_shoulder_roll")]) == lego::deg2rad(30.0), boost::test_tools::tolerance(1e-4));
  BOOST_TEST(double(a.q[m.find_joint("r_shoulder_roll")]) == -lego::deg2rad(30.0), boost::test_tools::tolerance(1e-4));
  BOOST_TEST(std::abs(a.q[m.find_joint("l_shoulder_pitch")]) < 1e-4f);
  BOOST_TEST(std::abs(a.q[m.find_joint("l_elbow")]) < 1e-4f);
  for (const AposeArmResidualTpl<float>& e : a.arms) BOOST_TEST(e.worst() < 1e-4f);
  BOOST_TEST(apose_entries(r, a.q).size() == 6u);
}

// ---- every committed robot ----

namespace {

const fs::path shared_robots = fs::path(LEGO_SHARED_DATA_DIR) / "robots";
const fs::path curation_dir = fs::path(LEGO_SOURCE_DIR) / "data" / "curation";

// Rule tolerances (degrees) and the robots documented in docs/curation.md as out of range, with the
// bounds documented there (each a little above the measured residual).
struct Bounds {
  double direction = 10, bend = 15, flexion = 12;  // upper arm / forearm direction, elbow bend, palm rule
  double asymmetry = 0.006;                        // m, mirrored right JOI against left JOI at the A-pose
  double shoulder_x = 0.5;                         // |shoulder x − base x| / shoulder-to-base distance
};
std::map<std::string, Bounds> documented_bounds() {
  std::map<std::string, Bounds> b;
  b["alex"] = {14, 17.5, 12, 0.006};
  b["baxter"] = {14.5, 25, 21.5, 0.026};
  b["digit"] = {18, 31.5, 12, 0.013};
  b["icub"] = {16.5, 24, 12, 0.009};
  b["jaxon"] = {10, 15, 12, 0.05};
  b["nextage"] = {20, 30, 78, 0.103};
  b["op3"] = {12, 20, 89, 0.037};
  b["x1"] = {16.5, 29, 12, 0.012};
  b["romeo"] = {10, 15, 12, 0.007};
  b["themis"] = {10, 15, 12, 0.006, 0.75};  // BASE_LINK's origin lies 10 cm ahead of the body
  return b;
}

// The per-robot group agreement that docs/curation.md reports: rows "| id | n/14 | ...".
std::map<std::string, int> reported_agreement() {
  std::map<std::string, int> out;
  std::ifstream in(fs::path(LEGO_SOURCE_DIR) / "docs" / "curation.md");
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("## Automatic curation", 0) == 0) in_table = true;
    else if (line.rfind("## ", 0) == 0) in_table = false;
    if (!in_table || line.size() < 2 || line[0] != '|') continue;
    std::istringstream cells(line.substr(1));
    std::string id, agree;
    std::getline(cells, id, '|');
    std::getline(cells, agree, '|');
    auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(' '));
      s.erase(s.find_last_not_of(' ') + 1);
      return s;
    };
    id = trim(id);
    agree = trim(agree);
    const std::size_t slash = agree.find("/14");
    if (slash != std::string::npos && !id.empty() && std::isdigit(static_cast<unsigned char>(agree[0])))
      out[id] = std::stoi(agree.substr(0, slash));
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_committed_robot_is_curated_and_in_its_apose) {
  if (!fs::exists(shared_robots)) {
    BOOST_TEST_MESSAGE("shared robots folder absent: skipped");
    return;
  }
  const std::map<std::string, Bounds> bounds = documented_bounds();
  const std::map<std::string, int> reported = reported_agreement();
  int robots = 0, agree_total = 0, reported_total = 0;
  for (const fs::directory_entry& dir : fs::directory_iterator(shared_robots)) {
    if (!dir.is_directory()) continue;
    const std::string id = dir.path().filename().string();
    BOOST_TEST_CONTEXT("robot " << id) {
      const fs::path file = curation_dir / (id + ".xml");
      BOOST_REQUIRE_MESSAGE(fs::exists(file), "no committed curation for " << id);
      const Curation c = load_curation(file.string());
      BOOST_TEST(c.robot == id);
      const lego::io::Robot robot = lego::io::load_robot((dir.path() / c.file).string());
      const CuratedRobot r = resolve(c, robot);
      ++robots;
      const Bounds b = bounds.count(id) ? bounds.at(id) : Bounds{};
      const Apose a = evaluate_apose(r, r.apose);
      BOOST_TEST(a.within_limits);
      lego::kinematics::Data data(robot.model);
      lego::kinematics::fk(robot.model, data, r.apose);
      const Eigen::Vector3d base = r.base_point(data);
      const double shoulder_to_base = ((a.points[0].shoulder + a.points[1].shoulder) / 2 - base).norm();
      for (Side s : {Side::left, Side::right}) {
        const AposeArmResidual& e = a.arms[int(s)];
        const ArmPoints& p = a.points[int(s)];
        BOOST_TEST_CONTEXT((s == Side::left ? "left" : "right") << " arm") {
          BOOST_TEST(deg(e.upper_arm) <= b.direction);
          BOOST_TEST(deg(e.forearm) <= b.direction);
          BOOST_TEST(deg(e.elbow_bend) <= b.bend);
          BOOST_TEST(deg(e.flexion_axis) <= b.flexion);
          const double sign = s == Side::left ? 1 : -1;
          BOOST_TEST(sign * (p.shoulder - base).y() > 0);
          BOOST_TEST(sign * (p.elbow - base).y() > 0);
          BOOST_TEST(sign * (p.wrist - base).y() > 0);
          BOOST_TEST(p.wrist.z() < p.elbow.z());
          BOOST_TEST(p.elbow.z() < p.shoulder.z());
          // Shoulders beside the base, not in front of or behind it.
          BOOST_TEST(std::abs((p.shoulder - base).x()) < b.shoulder_x * shoulder_to_base);
        }
      }
      if (!c.neck.empty()) {
        Eigen::Vector3d head = Eigen::Vector3d::Zero();
        for (const std::string& n : c.neck) head += data.anchor.col(robot.model.find_joint(n));
        head = r.rotation * head / double(c.neck.size());
        BOOST_TEST(head.z() > std::min(a.points[0].shoulder.z(), a.points[1].shoulder.z()));
      }
      // Mirror images: the right arm's JOI mirrored across the sagittal plane meet the left's.
      double asymmetry = 0;
      const ArmPoints &L = a.points[0], &R = a.points[1];
      for (const auto& [l, rr] : {std::pair{L.shoulder, R.shoulder}, std::pair{L.elbow, R.elbow}, std::pair{L.wrist, R.wrist}}) {
        Eigen::Vector3d m = rr - base;
        m.y() = -m.y();
        asymmetry = std::max(asymmetry, (m - (l - base)).norm());
      }
      BOOST_TEST(asymmetry <= b.asymmetry);
      // The committed pose is what the solver gives: the files regenerate.
      const Apose again = solve_apose(r);
      // (To 1e-6 rad, and modulo 2π on unlimited joints: a continuous joint near ±π may come out on
      // either branch from rounding-level differences in the solve.)
      for (const auto& [name, q] : c.pose) {
        const int j = robot.model.find_joint(name);
        double d = again.q[j] - q;
        if (!robot.model.joint(j).limited) d = std::remainder(d, 2 * lego::ScalarTraits<double>::pi());
        BOOST_TEST(std::abs(d) <= 1e-6, name << ": solved " << again.q[j] << ", committed " << q);
      }
      // The automatic curator agrees at least as often as docs/curation.md says.
      const Curation automatic = propose_curation(robot, id, c.file, c.rotation_rpy);
      const std::array<bool, 14> same = group_agreement(automatic, c);
      const int agree = int(std::count(same.begin(), same.end(), true));
      BOOST_REQUIRE_MESSAGE(reported.count(id), "docs/curation.md reports no agreement for " << id);
      BOOST_TEST(agree >= reported.at(id));
      agree_total += agree;
      reported_total += reported.at(id);
    }
  }
  BOOST_TEST(robots == 29);
  BOOST_TEST_MESSAGE("automatic curation agrees on " << agree_total << "/" << 14 * robots << " groups (reported " << reported_total << ")");
}

// Robot files from the wild (tests/data/wild: public models not in the shared data, answers written
// by hand before the curator ran on them, expected.tsv): every robot is curated joint by joint as the
// answer says — the base and the 14 groups exactly — or refused
// for the answer's reason; a file no reader loads is a ParseError.
namespace {

struct WildAnswer {
  std::string base, refusal;  // refusal: no_arms / one_arm / too_many / other / unreadable, or empty
  std::map<std::string, std::vector<std::string>> groups;  // "torso", "neck", "left.elbow", ...
};

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::map<std::string, WildAnswer> wild_answers(const std::string& path) {
  std::map<std::string, WildAnswer> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
    BOOST_REQUIRE_MESSAGE(f.size() == 4u, path << ": expected 4 tab-separated fields in '" << line << "'");
    WildAnswer& a = out[f[0]];
    if (f[2] == "base") a.base = f[3];
    else if (f[2] == "refused") a.refusal = f[3].substr(0, f[3].find(':'));
    else {
      const std::string key = f[1] == "-" ? f[2] : f[1] + "." + f[2];
      a.groups[key] = f[3] == "-" ? std::vector<std::string>{} : words(f[3]);
    }
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(wild_robots_are_curated_as_a_person_would_or_refused_with_the_reason) {
  const std::string dir = std::string(LEGO_SOURCE_DIR) + "/tests/data/wild";
  const std::map<std::string, WildAnswer> answers = wild_answers(dir + "/expected.tsv");
  std::ifstream list(dir + "/ROBOTS.tsv");
  int robots = 0, curated = 0, refused = 0;
  for (std::string line; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
    const std::string &id = f.at(0), &file = f.at(1);
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero();  // the file's frame as a person reads it
    if (f.size() > 2) {
      const auto v = words(f[2]);
      BOOST_REQUIRE(v.size() == 3u);
      for (int k = 0; k < 3; ++k) rotation[k] = std::stod(v[std::size_t(k)]);
    }
    BOOST_TEST_CONTEXT("wild robot " << id) {
      ++robots;
      BOOST_REQUIRE_MESSAGE(answers.count(id), "expected.tsv has no answer for " << id);
      const WildAnswer& a = answers.at(id);
      const std::string path = dir + "/" + id + "/" + file;
      if (a.refusal == "unreadable") {
        BOOST_CHECK_THROW(lego::io::load_robot(path), lego::ParseError);
        ++refused;
        continue;
      }
      const lego::io::Robot robot = lego::io::load_robot(path);
      if (!a.refusal.empty()) {
        try {
          propose_curation(robot, id, file, rotation);
          BOOST_ERROR("curated, but the answer is: refused " << a.refusal);
        } catch (const CurationRefused& e) {
          BOOST_TEST(refusal_name(e.reason()) == a.refusal, e.what());
          BOOST_TEST(std::string(e.what()).find(id) != std::string::npos, e.what());
        }
        ++refused;
        continue;
      }
      const Curation c = auto_curate(robot, id, file, rotation);
      BOOST_TEST(c.base == a.base);
      BOOST_TEST(a.groups.size() == 14u);
      BOOST_TEST(c.torso == a.groups.at("torso"));
      BOOST_TEST(c.neck == a.groups.at("neck"));
      for (Side s : {Side::left, Side::right})
        for (int g = int(Group::girdle); g <= int(Group::wrist); ++g) {
          const std::string key = std::string(s == Side::left ? "left." : "right.") + std::string(group_name(Group(g)));
          BOOST_TEST(c.group(Group(g), s) == a.groups.at(key), key);
        }
      // The curation is usable: it resolves and encodes (a scale, every slot finite).
      const ScrewFeatures f = encode_screw(resolve(c, robot));
      BOOST_TEST(f.scale > 0.0);
      BOOST_TEST(f.slots.allFinite());
      ++curated;
    }
  }
  BOOST_TEST(robots >= 15);
  BOOST_TEST_MESSAGE(robots << " wild robots: " << curated << " curated, " << refused << " refused");
}
