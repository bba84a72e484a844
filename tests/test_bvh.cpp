#define BOOST_TEST_MODULE bvh
#include "support/count_allocations.hpp"  // first: it configures Eigen

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lego/core/number.hpp"
#include "lego/core/rng.hpp"
#include "lego/io/bvh.hpp"
#include "lego/io/bvh_fk.hpp"

// Every member of the class templates compiles for both scalars.
template struct lego::io::BvhMotionTpl<float>;
template struct lego::io::BvhPoseTpl<float>;
template struct lego::io::BvhMotionTpl<double>;
template struct lego::io::BvhPoseTpl<double>;

namespace fs = std::filesystem;
using lego::io::BvhChannel;
using lego::io::BvhFkOptions;
using lego::io::BvhMotion;
using lego::io::BvhPose;
using lego::io::BvhPositionMode;
using lego::io::parse_bvh;
using Eigen::Vector3d;

namespace {

const std::string kShared = LEGO_SHARED_DATA_DIR;
const std::string kSource = LEGO_SOURCE_DIR;

// Positions of every joint at `frame`, by name.
std::map<std::string, Vector3d> positions_at(const BvhMotion& m, std::size_t frame,
                                             const BvhFkOptions& opt = {}) {
  BvhPose pose(m);
  lego::io::bvh_fk(m, frame, pose, opt);
  std::map<std::string, Vector3d> out;
  for (std::size_t j = 0; j < m.num_joints(); ++j) out[m.joints[j].name] = pose.positions.col(j);
  return out;
}

bool near(const Vector3d& a, const Vector3d& b, double tol = 1e-12) { return (a - b).norm() <= tol; }

// Runs `text` through the parser and returns the ParseError it must raise.
lego::ParseError error_of(const std::string& text, const std::string& file = "inline.bvh") {
  try {
    parse_bvh(text, file);
  } catch (const lego::ParseError& e) {
    return e;
  }
  BOOST_FAIL("no ParseError for:\n" + text);
  throw;  // unreachable
}

boost::test_tools::assertion_result have_shared(boost::unit_test::test_unit_id) {
  boost::test_tools::assertion_result r(fs::exists(kShared + "/motions/141_16.bvh"));
  r.message() << "skipped: " << kShared << "/motions (the shared data) is not available";
  return r;
}

// A two-joint arm with an End Site, rotation orders differing between the joints.
const char* const kArm =
    "HIERARCHY\n"
    "ROOT A\n"
    "{\n"
    "  OFFSET 1 2 3\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
    "  JOINT B\n"
    "  {\n"
    "    OFFSET 0 1 0\n"
    "    CHANNELS 3 Xrotation Yrotation Zrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 2 0 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 3\n"
    "Frame Time: 0.5\n"
    "10 20 30 90 0 0 0 0 0\n"
    "10 20 30 0 90 0 90 90 0\n"
    "0 0 0 0 0 0 0 0 0\n";

}  // namespace

BOOST_AUTO_TEST_CASE(skeleton_structure) {
  const BvhMotion m = parse_bvh(kArm, "arm.bvh");
  BOOST_TEST(m.num_joints() == 3u);
  BOOST_TEST(m.num_channels == 9u);
  BOOST_TEST(m.num_frames() == 3u);
  BOOST_TEST(m.frame_time == 0.5);
  BOOST_TEST(m.joints[0].name == "A");
  BOOST_TEST(m.joints[0].parent == -1);
  BOOST_TEST(m.joints[1].name == "B");
  BOOST_TEST(m.joints[1].parent == 0);
  BOOST_TEST(m.joints[1].first_channel == 6u);
  BOOST_TEST(m.joints[2].name == "B_end");
  BOOST_TEST(m.joints[2].end_site);
  BOOST_TEST(m.joints[2].parent == 1);
  BOOST_TEST(m.joints[2].channels.empty());
  BOOST_TEST((m.joints[0].channels[3] == BvhChannel::z_rotation));
  BOOST_TEST((m.joints[1].channels[0] == BvhChannel::x_rotation));
  BOOST_TEST(near(m.joints[0].offset, Vector3d(1, 2, 3)));
  BOOST_TEST(m.values(1, 7) == 90.0);
  BOOST_TEST(m.find_joint("B") == 1);
  BOOST_TEST(m.find_joint("C") == -1);
}

BOOST_AUTO_TEST_CASE(fk_hand_computed) {
  const BvhMotion m = parse_bvh(kArm, "arm.bvh");
  // Frame 0: the root position channels replace OFFSET (1,2,3); Rz(90°) maps y → −x, x → y.
  //   B = (10,20,30) + Rz90·(0,1,0) = (9,20,30); B_end = B + Rz90·(2,0,0) = (9,22,30).
  auto p = positions_at(m, 0);
  BOOST_TEST(near(p["A"], Vector3d(10, 20, 30)));
  BOOST_TEST(near(p["B"], Vector3d(9, 20, 30)));
  BOOST_TEST(near(p["B_end"], Vector3d(9, 22, 30)));
  // Frame 1: root Ry(90°) (x → −z, y → y): B = (10,21,30). B lists X then Y: R_B = Ry90·Rx90·Ry90;
  //   Ry90·(2,0,0) = (0,0,−2), Rx90·(0,0,−2) = (0,2,0), Ry90·(0,2,0) = (0,2,0) → B_end = (10,23,30).
  //   (Extrinsic order, Ry90·Ry90·Rx90·(2,0,0) = (−2,0,0), would give (8,21,30).)
  p = positions_at(m, 1);
  BOOST_TEST(near(p["B"], Vector3d(10, 21, 30)));
  BOOST_TEST(near(p["B_end"], Vector3d(10, 23, 30)));
  // Frame 2: all channels zero, the root at the origin: offsets only.
  p = positions_at(m, 2);
  BOOST_TEST(near(p["A"], Vector3d(0, 0, 0)));
  BOOST_TEST(near(p["B"], Vector3d(0, 1, 0)));
  BOOST_TEST(near(p["B_end"], Vector3d(2, 1, 0)));

  // World rotations: the root's is Rz90 at frame 0; the End Site carries its parent's.
  BvhPose pose(m);
  lego::io::bvh_fk(m, 0, pose);
  const Eigen::Matrix3d rz90 = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix();
  BOOST_TEST((pose.rotations[0] - rz90).norm() < 1e-15);
  BOOST_TEST((pose.rotations[2] - pose.rotations[1]).norm() == 0.0);

  // Scale multiplies every length, position channels included.
  BvhFkOptions opt;
  opt.scale = 0.056444;
  p = positions_at(m, 0, opt);
  BOOST_TEST(near(p["B_end"], 0.056444 * Vector3d(9, 22, 30), 1e-14));
}

BOOST_AUTO_TEST_CASE(position_channels_on_a_non_root_joint) {
  // S carries positions interleaved with rotations; the root has rotations only.
  const std::string text =
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
      " JOINT S\n {\n  OFFSET 5 0 0\n  CHANNELS 4 Yposition Xrotation Xposition Zrotation\n"
      "  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n90 0 0 2 90 1 90\n";
  const BvhMotion m = parse_bvh(text, "pos.bvh");
  // Replace (Blender): t_S = (1, 2, 0) (Z keeps the OFFSET's 0); S = Rz90·(1,2,0) = (−2,1,0).
  //   R_S = Rz90·Rx90·Rz90: (0,1,0) → Rz90 (−1,0,0) → Rx90 (−1,0,0) → Rz90 (0,−1,0); end = (−2,0,0).
  auto p = positions_at(m, 0);
  BOOST_TEST(near(p["S"], Vector3d(-2, 1, 0)));
  BOOST_TEST(near(p["S_end"], Vector3d(-2, 0, 0)));
  // Add (three.js): t_S = (5+1, 0+2, 0) → S = Rz90·(6,2,0) = (−2,6,0); end = (−2,5,0).
  BvhFkOptions add;
  add.position_mode = BvhPositionMode::add_to_offset;
  p = positions_at(m, 0, add);
  BOOST_TEST(near(p["S"], Vector3d(-2, 6, 0)));
  BOOST_TEST(near(p["S_end"], Vector3d(-2, 5, 0)));
}

BOOST_AUTO_TEST_CASE(every_channel_order_matches_a_transform_chain) {
  // Independent reference: 4×4 homogeneous transforms T_parent · Trans(t) · R_c1 · R_c2 · R_c3 with
  // Eigen::AngleAxis, for all 6 orders of the three rotations and random angles.
  const char* orders[6][3] = {{"X", "Y", "Z"}, {"X", "Z", "Y"}, {"Y", "X", "Z"},
                              {"Y", "Z", "X"}, {"Z", "X", "Y"}, {"Z", "Y", "X"}};
  std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0.5 -1 2\nCHANNELS 6 Xposition Yposition "
                     "Zposition Zrotation Xrotation Yrotation\n";
  for (int k = 0; k < 6; ++k) {
    text += "JOINT J" + std::to_string(k + 1) + "\n{\nOFFSET " + std::to_string(0.1 * k) + " 1 " +
            std::to_string(-0.2 * k) + "\nCHANNELS 3";
    for (int a = 0; a < 3; ++a) text += std::string(" ") + orders[k][a] + "rotation";
    text += "\n";
  }
  text += "End Site\n{\nOFFSET 0.3 0.7 -0.4\n}\n";
  for (int k = 0; k < 7; ++k) text += "}\n";
  lego::Rng rng(20260101);
  const int frames = 20;
  text += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.01\n";
  std::vector<double> values;
  for (int f = 0; f < frames; ++f) {
    for (int c = 0; c < 6 + 18; ++c) {
      const double v = c < 3 ? rng.uniform(-50, 50) : rng.uniform(-180, 180);
      lego::append_number(text, v);  // shortest round-trip form
      text += c + 1 < 24 ? " " : "\n";
      values.push_back(v);
    }
  }
  const BvhMotion m = parse_bvh(text, "orders.bvh");
  BOOST_TEST(m.num_joints() == 8u);
  BOOST_TEST(m.num_channels == 24u);
  BvhPose pose(m);
  auto axis = [](char c) {
    return c == 'X' ? Vector3d::UnitX() : c == 'Y' ? Vector3d::UnitY() : Vector3d::UnitZ();
  };
  const double deg = M_PI / 180;
  double worst = 0;
  for (int f = 0; f < frames; ++f) {
    lego::io::bvh_fk(m, std::size_t(f), pose);
    const double* v = &values[std::size_t(f) * 24];
    Eigen::Affine3d T = Eigen::Affine3d::Identity();
    T.translate(Vector3d(v[0], v[1], v[2]));
    T.rotate(Eigen::AngleAxisd(v[3] * deg, Vector3d::UnitZ()));
    T.rotate(Eigen::AngleAxisd(v[4] * deg, Vector3d::UnitX()));
    T.rotate(Eigen::AngleAxisd(v[5] * deg, Vector3d::UnitY()));
    worst = std::max(worst, (T.translation() - pose.positions.col(0)).norm());
    for (int k = 0; k < 6; ++k) {
      T.translate(Vector3d(0.1 * k, 1, -0.2 * k));
      for (int a = 0; a < 3; ++a)
        T.rotate(Eigen::AngleAxisd(v[6 + 3 * k + a] * deg, axis(orders[k][a][0])));
      worst = std::max(worst, (T.translation() - pose.positions.col(k + 1)).norm());
      worst = std::max(worst, (T.linear() - pose.rotations[std::size_t(k + 1)]).norm());
    }
    T.translate(Vector3d(0.3, 0.7, -0.4));
    worst = std::max(worst, (T.translation() - pose.positions.col(7)).norm());
  }
  BOOST_TEST(worst < 1e-12);
}

BOOST_AUTO_TEST_CASE(whitespace_crlf_tabs_and_inline_braces) {
  // The arm file again with CRLF, tabs, blank lines, runs of spaces, "ROOT A {" and "End Site {"
  // on one line, a lone-CR line end and trailing whitespace: the same motion must come out.
  std::string text;
  for (const char* c = kArm; *c; ++c) {
    if (*c == '\n')
      text += " \t\r\n";
    else if (*c == ' ')
      text += "\t  ";
    else
      text += *c;
  }
  auto replace = [&](const std::string& a, const std::string& b) {
    const auto at = text.find(a);
    BOOST_REQUIRE(at != std::string::npos);
    text.replace(at, a.size(), b);
  };
  replace("ROOT\t  A \t\r\n{", "ROOT\tA {");
  replace("End\t  Site \t\r\n\t  \t  \t  \t  {", "End Site\t{");
  replace("MOTION \t\r\n", "MOTION\r\r\n\r\n");  // a lone CR, then a blank CRLF line
  const BvhMotion a = parse_bvh(kArm, "arm.bvh");
  const BvhMotion b = parse_bvh("\xEF\xBB\xBF" + text, "arm_crlf.bvh");  // with a UTF-8 BOM
  BOOST_TEST(b.num_joints() == a.num_joints());
  BOOST_TEST(b.joints[0].name == "A");
  BOOST_TEST(b.joints[2].name == "B_end");
  BOOST_TEST(b.num_frames() == a.num_frames());
  BOOST_TEST((b.values == a.values));
  BOOST_TEST((lego::io::bvh_world_positions(b) - lego::io::bvh_world_positions(a)).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(no_allocation_per_frame_or_per_value) {
  // 2000 frames of 24 values: allocations may grow with the joints, never with the values.
  std::string text = "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition "
                     "Zrotation Yrotation Xrotation\n";
  for (int k = 0; k < 6; ++k)
    text += "JOINT J" + std::to_string(k) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  text += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int k = 0; k < 7; ++k) text += "}\n";
  text += "MOTION\nFrames: 2000\nFrame Time: 0.01\n";
  for (int f = 0; f < 2000; ++f)
    for (int c = 0; c < 24; ++c) text += std::to_string(f % 7 + c) + (c < 23 ? " " : "\n");
  const long before_parse = lego::testing::allocation_count.load();
  const BvhMotion m = parse_bvh(text, "many.bvh");
  const long parse_allocations = lego::testing::allocation_count.load() - before_parse;
  BOOST_TEST_MESSAGE("parse: " << parse_allocations << " allocations for " << m.values.size() << " values");
  BOOST_TEST(parse_allocations < 20 * long(m.num_joints()));
  BvhPose pose(m);
  lego::testing::AllocationCounter counter;
  for (std::size_t k = 0; k < m.num_frames(); ++k) lego::io::bvh_fk(m, k, pose);
  BOOST_TEST(counter.count() == 0);
}

BOOST_AUTO_TEST_CASE(several_roots_and_all_frames_buffer) {
  const std::string text =
      "HIERARCHY\nROOT P\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n}\n"
      "ROOT Q\n{\nOFFSET 1 0 0\nCHANNELS 1 Yrotation\nEnd Site\n{\nOFFSET 0 0 1\n}\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 1e-2\n1 2 3 0\n-1 -2 -3 90\n";
  const BvhMotion m = parse_bvh(text, "roots.bvh");
  BOOST_TEST(m.joints[1].parent == -1);
  const Eigen::Matrix3Xd all = lego::io::bvh_world_positions(m);
  BOOST_TEST(all.cols() == 6);
  BOOST_TEST(near(all.col(0), Vector3d(1, 2, 3)));
  BOOST_TEST(near(all.col(2), Vector3d(1, 0, 1)));
  BOOST_TEST(near(all.col(3), Vector3d(-1, -2, -3)));
  BOOST_TEST(near(all.col(5), Vector3d(2, 0, 0)));  // Ry90·(0,0,1) = (1,0,0)
}

BOOST_AUTO_TEST_CASE(float_scalar) {
  const auto m = parse_bvh<float>(kArm, "arm.bvh");
  lego::io::BvhPoseTpl<float> pose(m);
  lego::io::bvh_fk(m, 0, pose);
  BOOST_TEST((pose.positions.col(2) - Eigen::Vector3f(9, 22, 30)).norm() < 1e-5f);
  // 1e300 is a finite double but not a float: rejected, not stored as inf.
  std::string big = kArm;
  big.replace(big.find("10 20 30 90"), 2, "1e300");
  BOOST_CHECK_THROW(parse_bvh<float>(big, "big.bvh"), lego::ParseError);
  BOOST_CHECK_NO_THROW(parse_bvh<double>(big, "big.bvh"));
}

BOOST_AUTO_TEST_CASE(errors_carry_location_and_expectation) {
  struct Case {
    std::string text;
    std::size_t line, column;
    std::string says;
  };
  const std::string head = "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation Yrotation\n}\n";
  const std::vector<Case> cases = {
      {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation Wrotation\n}\n", 5, 22, "channel name"},
      {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation\n}\n", 5, 31, "lists 2"},
      {head, 7, 1, "expected ROOT or MOTION"},
      {head + "MOTION\nFrames: -3\nFrame Time: 0.1\n", 8, 9, "non-negative"},
      {head + "MOTION\nFrames: 1\nFrame Time: 0\n1 2\n", 9, 13, "positive frame time"},
      {head + "MOTION\nFrames: 2\nFrame Time: 0.1\n1 2\n3\n", 11, 2, "has 1 values, expected 2"},
      {head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n", 10, 5, "more than 2"},
      {head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 nan\n", 10, 3, "A.Yrotation"},
      {head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n1 2\n", 11, 1, "end of the file"},
      {head + "MOTION\nFrames: 2\nFrame Time: 0.1\n1.0000 2.0000\n", 11, 1, "expected frame 2 of 2"},
      {head + "MOTION\nFrames: 100000000000\nFrame Time: 0.1\n1 2\n", 8, 9, "bytes follow"},
      {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nJOINT B\n{\nOFFSET 1 0 0\n}\n", 9, 1,
       "closing ROOT 'A' (opened at line 2)"},
      {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nEnd Site\n{\nOFFSET 1 0 0\nCHANNELS 1 Xrotation\n}\n}\n",
       8, 1, "End Site has no CHANNELS"},
  };
  for (const Case& c : cases) {
    const lego::ParseError e = error_of(c.text);
    BOOST_TEST_INFO("message: " << e.what());
    BOOST_TEST(e.file() == "inline.bvh");
    BOOST_TEST(e.line() == c.line);
    BOOST_TEST(e.column() == c.column);
    BOOST_TEST(e.message().find(c.says) != std::string::npos);
  }
  // Deep nesting is bounded (and does not overflow the stack).
  std::string deep = "HIERARCHY\nROOT J\n{\nOFFSET 0 0 0\n";
  for (int i = 0; i < 1000; ++i) deep += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 0 0\n";
  const lego::ParseError e = error_of(deep);
  BOOST_TEST(e.message().find("nested deeper") != std::string::npos);
  BOOST_TEST(e.line() > 0u);
}

// Bad-input corpus: every tests/data/bad/*.bvh raises a ParseError naming the file at line > 0.
BOOST_AUTO_TEST_CASE(bad_corpus) {
  const fs::path dir = fs::path(kSource) / "tests/data/bad";
  int seen = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".bvh") continue;
    ++seen;
    const std::string path = entry.path().string();
    BOOST_TEST_CONTEXT(path) {
      bool raised = false;
      try {
        lego::io::load_bvh(path);
      } catch (const lego::ParseError& e) {
        raised = true;
        BOOST_TEST(e.file() == path);
        BOOST_TEST(e.line() > 0u);
        BOOST_TEST(std::string(e.what()).find(path) == 0);
      }
      BOOST_TEST(raised);
    }
  }
  BOOST_TEST(seen >= 12);
}

BOOST_AUTO_TEST_CASE(missing_file_is_a_parse_error) {
  BOOST_CHECK_THROW(lego::io::load_bvh("/nonexistent/motion.bvh"), lego::ParseError);
}

// ---- The three CMU motions of the shared data -------------------------------------------------------

namespace {
struct RealMotion {
  const char* id;
  std::size_t frames;
  double frame_time;
};
const RealMotion kMotions[] = {{"141_16", 75, 0.0666668}, {"18_15", 193, 0.0666664}, {"79_02", 195, 0.0666668}};

// three.js reference rows "frame,joint,x,y,z" of one frame.
std::vector<std::pair<std::string, Vector3d>> read_reference(const std::string& path) {
  std::ifstream in(path);
  BOOST_REQUIRE_MESSAGE(in, "cannot open " + path);
  std::string line;
  std::getline(in, line);
  BOOST_REQUIRE(line == "frame,joint,x,y,z");
  std::vector<std::pair<std::string, Vector3d>> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    BOOST_REQUIRE(f.size() == 5u);
    Vector3d p;
    for (int i = 0; i < 3; ++i) {
      const std::string& s = f[std::size_t(2 + i)];
      const auto r = std::from_chars(s.data(), s.data() + s.size(), p[i]);
      BOOST_REQUIRE(r.ec == std::errc());
    }
    rows.emplace_back(f[1], p);
  }
  return rows;
}
}  // namespace

BOOST_AUTO_TEST_CASE(cmu_motions_header_and_bone_lengths, *boost::unit_test::precondition(have_shared)) {
  for (const RealMotion& rm : kMotions) {
    BOOST_TEST_CONTEXT(rm.id) {
      const BvhMotion m = lego::io::load_bvh(kShared + "/motions/" + rm.id + ".bvh");
      BOOST_TEST(m.num_frames() == rm.frames);
      BOOST_TEST(m.frame_time == rm.frame_time);
      BOOST_TEST(m.num_joints() == 38u);  // 31 named joints + 7 End Sites
      BOOST_TEST(m.num_channels == 6u + 30u * 3u);
      BOOST_TEST(m.joints[0].name == "Hips");
      BOOST_TEST(m.joints[0].channels.size() == 6u);
      // Bone lengths stay constant: they are the OFFSET norms, every frame.
      const Eigen::Matrix3Xd all = lego::io::bvh_world_positions(m);
      const auto n = Eigen::Index(m.num_joints());
      double worst = 0;
      for (std::size_t k = 0; k < m.num_frames(); ++k)
        for (Eigen::Index j = 1; j < n; ++j) {
          const auto& joint = m.joints[std::size_t(j)];
          const double len =
              (all.col(Eigen::Index(k) * n + j) - all.col(Eigen::Index(k) * n + joint.parent)).norm();
          worst = std::max(worst, std::abs(len - joint.offset.norm()));
        }
      BOOST_TEST(worst < 1e-9);
      // Joints move (this is motion, not a rest pose).
      double moved = 0;
      for (Eigen::Index c = n; c < all.cols(); ++c)
        moved = std::max(moved, (all.col(c) - all.col(c % n)).norm());
      BOOST_TEST(moved > 1.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(cmu_motions_match_threejs, *boost::unit_test::precondition(have_shared)) {
  // three.js adds position channels to the OFFSET; the CMU root OFFSET is zero, so both modes agree
  // here: check that too. three.js drops End Sites (all named "ENDSITE") from its joint list.
  for (const RealMotion& rm : kMotions) {
    const BvhMotion m = lego::io::load_bvh(kShared + "/motions/" + rm.id + ".bvh");
    for (int frame : {0, 10, 40}) {
      const std::string ref =
          kShared + "/reference/bvh/" + rm.id + "_frame" + std::to_string(frame) + ".csv";
      BOOST_TEST_CONTEXT(ref) {
        const auto rows = read_reference(ref);
        std::vector<std::string> named;
        for (const auto& j : m.joints)
          if (!j.end_site) named.push_back(j.name);
        BOOST_REQUIRE(rows.size() == named.size());
        BvhFkOptions three;
        three.position_mode = BvhPositionMode::add_to_offset;
        const auto mine = positions_at(m, std::size_t(frame), three);
        const auto mine_replace = positions_at(m, std::size_t(frame));
        double worst = 0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
          BOOST_TEST(rows[i].first == named[i]);  // same names, same (file) order
          worst = std::max(worst, (mine.at(rows[i].first) - rows[i].second).norm());
          BOOST_TEST(near(mine.at(rows[i].first), mine_replace.at(rows[i].first), 0.0));
        }
        BOOST_TEST_MESSAGE(ref << ": max |lego - three.js| = " << worst);
        BOOST_TEST(worst < 2e-5);
      }
    }
  }
}
