#define BOOST_TEST_MODULE mujoco_models
#include <boost/test/unit_test.hpp>

// lego's MJCF/URDF readers against MuJoCo on the 29 robots of the shared data, the wild corpus of
// tests/data/wild (robot files from public repositories, PROVENANCE.md) and tests/data/synthetic:
//  1. the stored MuJoCo 2.2.2 tables (reference/mujoco/<id>.csv, xaxis/xanchor at qpos0);
//  2. (with MuJoCo) live: mj_loadXML on a MuJoCo-2.2.2-compatible copy (tests/mujoco_copy.hpp),
//     mj_kinematics at qpos0 and at 5 random configurations within limits, every joint's xaxis /
//     xanchor and every named body's xpos / xmat against lego's fk, to 1e-9; every hinge's and slide's
//     effort limit (JointSource::effort) against the bound of MuJoCo's compiled actuators on it (MJCF)
//     or against the file's <limit effort> read here (URDF: MuJoCo's importer makes no actuators).
// Joint matching: MuJoCo's joints in order against lego's, names equal. A MuJoCo free joint is
// lego's floating base (Robot::base_body, fixed at its file pose: the free joint stays at qpos0);
// a MuJoCo ball joint is lego's three hinges <name>, <name>_1, <name>_2 (same anchor; xaxis = the
// first hinge's axis; random ball quaternion = product of the three hinge rotations).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lego/core/rng.hpp"
#include "lego/io/load_robot.hpp"
#include "lego/kinematics/fk.hpp"

#include "mujoco_copy.hpp"
#include <cstdio>
#include <map>
#include "lego/dynamics/rnea.hpp"
#include "lego/lie/so3.hpp"
#include "support/random_models.hpp"

#ifdef LEGO_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace {

namespace fs = std::filesystem;
using lego::io::Robot;
const std::string data_dir = LEGO_SHARED_DATA_DIR;
constexpr double tolerance = 1e-9;

struct Entry {
  std::string id, file;
};

// The robots of a ROBOTS.tsv ("id<TAB>main file" lines) whose folders are dir/<id>/.
std::vector<Entry> robots(const std::string& tsv, const std::string& dir) {
  std::vector<Entry> out;
  std::ifstream in(tsv);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    std::string file = line.substr(tab + 1);
    file = file.substr(0, file.find('\t'));  // a third column (a frame rotation) is the curator's
    while (!file.empty() && (file.back() == '\r' || file.back() == ' ')) file.pop_back();
    out.push_back({line.substr(0, tab), dir + "/" + line.substr(0, tab) + "/" + file});
  }
  return out;
}
std::vector<Entry> robots() { return robots(data_dir + "/ROBOTS.tsv", data_dir + "/robots"); }

const std::string wild_dir = std::string(LEGO_SOURCE_DIR) + "/tests/data/wild";

// Wild files no reader loads (expected.tsv: "refused unreadable"): lego must reject them too.
std::vector<std::string> unreadable_wild() {
  std::vector<std::string> ids;
  std::ifstream in(wild_dir + "/expected.tsv");
  for (std::string line; std::getline(in, line);)
    if (line.find("\trefused\tunreadable:") != std::string::npos) ids.push_back(line.substr(0, line.find('\t')));
  return ids;
}

bool have_data() {
  if (fs::exists(data_dir + "/ROBOTS.tsv")) return true;
  std::cout << "SKIP: no shared data at " << data_dir << " (set LEGO_SHARED_DATA_DIR)\n";
  return false;
}

// lego's joints as MuJoCo sees them: one entry per hinge/slide, one per ball (its first hinge).
std::vector<int> logical_joints(const Robot& r) {
  std::vector<int> out;
  for (int j = 0; j < r.model.num_joints(); ++j)
    if (r.sources[j].ball_component <= 0) out.push_back(j);
  return out;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string x;
  while (std::getline(ss, x, ',')) f.push_back(x);
  return f;
}

// Differences between lego's and MuJoCo's joint limits that are a documented choice (docs/formats.md):
// MuJoCo's URDF importer keeps the <limit> of a continuous joint; URDF says it has none.
bool known_limit_difference(const std::string& id, const std::string& joint) {
  return id == "jaxon" && joint == "RANGE_JOINT";
}

}  // namespace

BOOST_AUTO_TEST_CASE(reference_tables_at_qpos0) {
  if (!have_data()) {
    BOOST_TEST(true);
    return;
  }
  const auto list = robots();
  BOOST_TEST(list.size() == 29u);
  for (const Entry& e : list) {
    BOOST_TEST_CONTEXT("robot " << e.id) {
      const Robot r = lego::io::load_robot(e.file);
      std::ifstream in(data_dir + "/reference/mujoco/" + e.id + ".csv");
      BOOST_TEST_REQUIRE(bool(in));
      std::string line;
      std::getline(in, line);
      BOOST_TEST(line == "joint,type,body,axis_x,axis_y,axis_z,anchor_x,anchor_y,anchor_z,limited,lower,upper");
      const std::vector<int> joints = logical_joints(r);
      std::size_t k = 0, free_rows = 0;
      double worst = 0;
      while (std::getline(in, line)) {
        const auto f = split(line);
        BOOST_TEST_REQUIRE(f.size() == 12u);
        const Eigen::Vector3d axis(std::stod(f[3]), std::stod(f[4]), std::stod(f[5]));
        const Eigen::Vector3d anchor(std::stod(f[6]), std::stod(f[7]), std::stod(f[8]));
        if (f[1] == "free") {
          ++free_rows;
          BOOST_TEST(r.floating_base);
          BOOST_TEST(r.free_joint == f[0]);
          BOOST_TEST(r.bodies[r.base_body].name == f[2]);
          const auto& pose = r.bodies[r.base_body].pose;
          worst = std::max({worst, (Eigen::Vector3d::UnitZ() - axis).norm(), (pose.p - anchor).norm()});
          continue;
        }
        BOOST_TEST_REQUIRE(k < joints.size());
        const int j = joints[k++];
        const auto& J = r.model.joint(j);
        BOOST_TEST_CONTEXT("joint " << f[0]) {
          BOOST_TEST(J.name == f[0]);
          BOOST_TEST(r.bodies[r.sources[j].body].name == f[2]);
          const bool ball = r.sources[j].ball_component == 0;
          BOOST_TEST((ball ? "ball" : J.type == lego::kinematics::JointType::revolute ? "hinge" : "slide") == f[1]);
          worst = std::max({worst, (J.axis - axis).norm(), (J.anchor - anchor).norm()});
          if (!ball && !known_limit_difference(e.id, J.name)) {
            BOOST_TEST(int(J.limited) == std::stoi(f[9]));
            if (J.limited) {
              BOOST_TEST(std::abs(J.lower - std::stod(f[10])) < tolerance);
              BOOST_TEST(std::abs(J.upper - std::stod(f[11])) < tolerance);
            }
          }
        }
      }
      BOOST_TEST(k == joints.size());
      BOOST_TEST(free_rows == (r.floating_base ? 1u : 0u));
      // The tables print 12 significant digits, so they agree to about 1e-12 m on these robots.
      BOOST_TEST(worst < tolerance);
      BOOST_TEST_MESSAGE(e.id << ": " << joints.size() << " joints, worst axis/anchor difference " << worst);
    }
  }
}

#ifdef LEGO_HAVE_MUJOCO
// Per MuJoCo joint, the largest |force| its compiled actuators can apply (0: none bounded): for each
// actuator on a hinge or slide, |gear[0]| × its force, which is clamped to forcerange when
// force-limited and, when it is gain · ctrl (fixed gain, no bias, no dynamics), spans gain × ctrlrange
// when ctrl-limited; the bounds of a joint's actuators add.
std::vector<double> mujoco_efforts(const mjModel* m) {
  std::vector<double> out(std::size_t(m->njnt), 0.0);
  for (int a = 0; a < m->nu; ++a) {
    const int j = m->actuator_trnid[2 * a];
    if ((m->actuator_trntype[a] != mjTRN_JOINT && m->actuator_trntype[a] != mjTRN_JOINTINPARENT) ||
        (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE))
      continue;
    const bool by_ctrl = m->actuator_ctrllimited[a] && m->actuator_gaintype[a] == mjGAIN_FIXED &&
                         m->actuator_biastype[a] == mjBIAS_NONE && m->actuator_dyntype[a] == mjDYN_NONE;
    const bool by_force = m->actuator_forcelimited[a];
    if (!by_ctrl && !by_force) continue;
    const double g = m->actuator_gainprm[mjNGAIN * a], *c = m->actuator_ctrlrange + 2 * a;
    const double *f = m->actuator_forcerange + 2 * a;
    double lo = by_ctrl ? std::min(g * c[0], g * c[1]) : f[0], hi = by_ctrl ? std::max(g * c[0], g * c[1]) : f[1];
    if (by_force) lo = std::min(std::max(lo, f[0]), f[1]), hi = std::min(std::max(hi, f[0]), f[1]);
    out[std::size_t(j)] += std::abs(m->actuator_gear[6 * a]) * std::max(std::abs(lo), std::abs(hi));
  }
  return out;
}

// The <limit effort> of every revolute, continuous and prismatic joint of a URDF document, by name (0 when
// not written), read with the XML layer alone.
std::map<std::string, double> urdf_efforts(const lego::io::xml::Document& doc) {
  std::map<std::string, double> out;
  for (const lego::io::xml::Element& j : lego::io::xml::children(doc.root())) {
    const std::string_view type = j.value_or("type", "");
    if (j.name() != "joint" || (type != "revolute" && type != "continuous" && type != "prismatic")) continue;
    const lego::io::xml::Element* limit = j.child("limit");
    out[std::string(j.value_or("name", ""))] = limit ? limit->number_or("effort", 0) : 0;
  }
  return out;
}

// Every model joint's JointSource::effort against MuJoCo's actuators (MJCF; `lego_of`: the model joint of
// each MuJoCo joint) or the file's <limit>s (URDF); returns how many joints state one.
int compare_efforts(const Entry& e, const Robot& r, const mjModel* m, const std::vector<int>& lego_of) {
  std::vector<double> expected(std::size_t(r.model.num_joints()), 0.0);
  const lego::io::xml::Document doc = lego::io::xml::load(e.file);
  if (doc.root().name() == "robot") {
    const std::map<std::string, double> file = urdf_efforts(doc);
    for (const auto& [name, effort] : file) {
      const int j = r.model.find_joint(name);
      BOOST_TEST_REQUIRE(j >= 0, "no lego joint " << name);
      expected[std::size_t(j)] = effort;
    }
  } else {
    const std::vector<double> bound = mujoco_efforts(m);
    for (int i = 0; i < m->njnt; ++i)
      if (lego_of[std::size_t(i)] >= 0) expected[std::size_t(lego_of[std::size_t(i)])] = bound[std::size_t(i)];
  }
  int stated = 0;
  for (int j = 0; j < r.model.num_joints(); ++j) {
    const double lego = r.sources[std::size_t(j)].effort, want = expected[std::size_t(j)];
    if (!(std::abs(lego - want) <= 1e-12 * std::abs(want)))
      BOOST_ERROR("joint " << r.model.joint(j).name << ": effort " << lego << ", expected " << want);
    stated += lego > 0;
  }
  return stated;
}

// Every robot of `list` against MuJoCo, live; the ids in `unreadable` must be rejected by both.
void compare_live(const std::vector<Entry>& list, const std::vector<std::string>& unreadable = {}) {
  const std::string tmp = std::string(LEGO_BINARY_DIR) + "/mujoco_copies";
  double overall = 0;
  int stated = 0, hinges_and_slides = 0;
  for (std::size_t index = 0; index < list.size(); ++index) {
    const Entry& e = list[index];
    BOOST_TEST_CONTEXT("robot " << e.id) {
      const std::string copy = lego_test::MujocoCopy::write(e.file, tmp + "/" + e.id + ".xml");
      char error[1024] = "";
      mjModel* m = mj_loadXML(copy.c_str(), nullptr, error, sizeof error);
      if (std::find(unreadable.begin(), unreadable.end(), e.id) != unreadable.end()) {
        BOOST_TEST(m == nullptr, "MuJoCo loads " << e.id << ", listed as unreadable");
        BOOST_CHECK_THROW(lego::io::load_robot(e.file), lego::ParseError);
        if (m) mj_deleteModel(m);
        continue;
      }
      const Robot r = lego::io::load_robot(e.file);
      BOOST_TEST_REQUIRE(m != nullptr, "MuJoCo rejected " << copy << ": " << error);
      mjData* d = mj_makeData(m);

      // Pair MuJoCo's joints with lego's.
      const std::vector<int> joints = logical_joints(r);
      std::vector<int> lego_of(m->njnt, -1);
      std::size_t k = 0;
      int free_joints = 0;
      for (int i = 0; i < m->njnt; ++i) {
        const char* name = mj_id2name(m, mjOBJ_JOINT, i);
        const std::string n = name ? name : "";
        if (m->jnt_type[i] == mjJNT_FREE) {
          ++free_joints;
          BOOST_TEST(n == r.free_joint);
          BOOST_TEST(std::string(mj_id2name(m, mjOBJ_BODY, m->jnt_bodyid[i])) == r.bodies[r.base_body].name);
          continue;
        }
        BOOST_TEST_REQUIRE(k < joints.size());
        lego_of[i] = joints[k++];
        BOOST_TEST(r.model.joint(lego_of[i]).name == n);
        BOOST_TEST((m->jnt_type[i] == mjJNT_BALL) == (r.sources[lego_of[i]].ball_component == 0));
        BOOST_TEST((m->jnt_type[i] == mjJNT_SLIDE) == (r.model.joint(lego_of[i]).type == lego::kinematics::JointType::prismatic));
      }
      BOOST_TEST(k == joints.size());
      BOOST_TEST(free_joints == (r.floating_base ? 1 : 0));
      const int efforts = compare_efforts(e, r, m, lego_of);
      int moving = 0;
      for (const lego::io::JointSource& s : r.sources) moving += s.ball_component < 0;
      stated += efforts;
      hinges_and_slides += moving;

      lego::kinematics::Data data(r.model);
      lego::Rng rng(lego::Rng::derive_seed(20260101, index));
      double worst = 0;
      for (int trial = 0; trial < 6; ++trial) {
        Eigen::VectorXd q = r.model.reference_configuration();
        if (trial > 0)
          for (int j = 0; j < r.model.num_joints(); ++j) {
            const auto& J = r.model.joint(j);
            const double span = J.type == lego::kinematics::JointType::revolute ? M_PI : 0.2;
            q[j] = J.limited ? rng.uniform(J.lower, J.upper) : rng.uniform(-span, span);
          }
        lego::kinematics::fk(r.model, data, q);
        mju_copy(d->qpos, m->qpos0, m->nq);
        for (int i = 0; i < m->njnt; ++i) {
          const int j = lego_of[i];
          if (j < 0) continue;
          const int adr = m->jnt_qposadr[i];
          if (m->jnt_type[i] != mjJNT_BALL) {
            d->qpos[adr] = q[j];
            continue;
          }
          // The three hinges about body-local axes l0, l1, l2 compose to R_ref·Rot(l0)Rot(l1)Rot(l2).
          const Eigen::Matrix3d Rb = r.bodies[r.sources[j].body].pose.R;
          Eigen::Quaterniond qb = Eigen::Quaterniond::Identity();
          for (int c = 0; c < 3; ++c)
            qb = qb * Eigen::Quaterniond(Eigen::AngleAxisd(q[j + c], Rb.transpose() * r.model.joint(j + c).axis));
          d->qpos[adr] = qb.w();
          d->qpos[adr + 1] = qb.x();
          d->qpos[adr + 2] = qb.y();
          d->qpos[adr + 3] = qb.z();
        }
        mj_kinematics(m, d);
        for (int i = 0; i < m->njnt; ++i) {
          const Eigen::Map<const Eigen::Vector3d> xaxis(d->xaxis + 3 * i), xanchor(d->xanchor + 3 * i);
          if (lego_of[i] < 0) {
            const auto& pose = r.bodies[r.base_body].pose;
            // MuJoCo's free joint: anchor at the body's origin, axis world z (its jnt_axis, unrotated).
            const double df = (Eigen::Vector3d::UnitZ() - xaxis).norm() + (pose.p - xanchor).norm();
            if (df > tolerance) BOOST_ERROR("trial " << trial << " free joint: off by " << df);
            worst = std::max(worst, df);
            continue;
          }
          const double da = (data.axis.col(lego_of[i]) - xaxis).norm();
          const double dp = (data.anchor.col(lego_of[i]) - xanchor).norm();
          if (da > tolerance || dp > tolerance)
            BOOST_ERROR("trial " << trial << " joint " << r.model.joint(lego_of[i]).name << ": axis off by " << da
                                 << ", anchor off by " << dp);
          worst = std::max({worst, da, dp});
        }
        int bodies = 0;
        for (int b = 1; b < m->nbody; ++b) {
          const char* name = mj_id2name(m, mjOBJ_BODY, b);
          if (!name || std::string(name).rfind("__frame_", 0) == 0) continue;
          const int f = r.model.find_frame(name);
          BOOST_TEST_REQUIRE(f >= 0, "no lego body " << name);
          ++bodies;
          const Eigen::Map<const Eigen::Vector3d> xpos(d->xpos + 3 * b);
          const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> xmat(d->xmat + 9 * b);
          const double dp = (data.frame_pose[f].p - xpos).norm();
          const double dR = (data.frame_pose[f].R - xmat).norm();
          if (dp > tolerance || dR > tolerance)
            BOOST_ERROR("trial " << trial << " body " << name << ": position off by " << dp << ", rotation by " << dR);
          worst = std::max({worst, dp, dR});
        }
        BOOST_TEST(bodies > 0);
      }
      BOOST_TEST_MESSAGE(e.id << ": " << m->njnt << " MuJoCo joints, " << r.model.num_joints()
                              << " lego joints, worst difference over 6 configurations " << worst << "; "
                              << efforts << " of " << moving << " hinges and slides state an effort");
      overall = std::max(overall, worst);
      mj_deleteData(d);
      mj_deleteModel(m);
    }
  }
  std::cout << "worst axis/anchor/body difference vs MuJoCo over " << list.size() << " robots: " << overall << "\n";
  std::cout << "joints stating an effort limit over " << list.size() << " robots: " << stated << " of "
            << hinges_and_slides << " hinges and slides\n";
}

BOOST_AUTO_TEST_CASE(live_mujoco_at_random_configurations) {
  if (!have_data()) {
    BOOST_TEST(true);
    return;
  }
  compare_live(robots());
}

// Robot files from public repositories that are not in the shared data (tests/data/wild).
BOOST_AUTO_TEST_CASE(live_mujoco_on_the_wild_corpus) {
  const std::vector<Entry> list = robots(wild_dir + "/ROBOTS.tsv", wild_dir);
  BOOST_TEST_REQUIRE(list.size() >= 15u);
  compare_live(list, unreadable_wild());
}

// The URDF joint types the wild corpus lacks: floating and planar (tests/data/synthetic).
BOOST_AUTO_TEST_CASE(live_mujoco_on_floating_and_planar_urdf_joints) {
  compare_live({{"planar_floating", std::string(LEGO_SOURCE_DIR) + "/tests/data/synthetic/planar_floating.urdf"}});
}
#else
BOOST_AUTO_TEST_CASE(live_mujoco_at_random_configurations) {
  std::cout << "SKIP: MuJoCo not found at configure time; live comparison not built\n";
  BOOST_TEST(true);
}
#endif

// ---- dynamics/rnea.hpp on the readers' masses, against MuJoCo ----
// dynamics::rnea on the mass properties lego's MJCF and URDF readers load, against MuJoCo 2.2.2's
// inverse dynamics (mj_inverse: qfrc_inverse = M q̈ + bias, with passive forces, constraints,
// armature, damping and friction loss off), gravity (0, 0, −9.81), at random q, q̇, q̈ (fixed seeds),
// to 1e-9 relative to max(1, |τ|∞):
//  1. random trees (tests/support/random_models.hpp) with random <inertial>s (diaginertia with a quat,
//     fullinertia), fixed children, bodies with two hinges, ball joints and a free root, written as
//     MJCF by this test: lego's reader against the inertias the test placed itself (no MuJoCo needed),
//     then MuJoCo on the file's copy;
//  2. a file whose masses come from primitive geoms (MuJoCo's inertiafromgeom; every primitive type,
//     fromto, default classes, groups, density and mass, a <frame>), with the compiler's default
//     settings and with inertiafromgeom="true", boundmass, boundinertia and settotalmass;
//  3. every robot of the shared data and of tests/data/wild, through a MuJoCo-compatible copy that
//     keeps the file's masses (tests/mujoco_copy.hpp, Masses::from_file; full tensors written in
//     principal axes, since MuJoCo 2.2.2's own diagonalisation is good to 1e-9 only). URDFs whose
//     masses MuJoCo's compiler refuses (A + B < C, massless moving links) are compiled relaxed and get
//     the file's values back in the compiled model (load_copy). Not compared: files lego refuses, and
//     robots whose masses come from meshes (said in Robot::warnings).
// Joints are paired by name (mj_name2id). A MuJoCo free joint is lego's fixed floating base: it stays
// at qpos0 with zero velocity and acceleration (the hinge torques of inverse dynamics do not depend on
// whether the base could move). A MuJoCo ball joint is lego's three hinges h0, h1, h2 through its
// centre (body-frame axes l0, l1, l2): MuJoCo's ball turns by R = Rot(l0, q0) Rot(l1, q1) Rot(l2, q2),
// with body-frame angular velocity ω = E q̇, E = [R2ᵀR1ᵀ l0, R2ᵀ l1, l2], and acceleration E q̈ + Ė q̇;
// its three torques are the body-frame components of the moment n at the centre, and lego's hinge k
// must give (world axis of h_k) · n.
namespace dynamics_cases {
namespace {

namespace fs = std::filesystem;
using lego::io::Robot;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string nums(std::initializer_list<double> v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + num(x);
  return s;
}
// ---- random trees as MJCF ----

// Principal moments that satisfy the triangle inequality (as MuJoCo requires).
Vector3d random_moments(lego::Rng& rng) {
  const double a = rng.uniform(0.005, 0.05), b = rng.uniform(0.005, 0.05);
  const double c = rng.uniform(std::abs(a - b) + 1e-3, a + b);
  return {a, b, c};
}

// A random robot written as MJCF, with the mass properties every Model joint must carry, computed
// here from the tree's own poses (independently of the reader).
struct RandomRobot {
  std::string text;
  std::map<std::string, lego::kinematics::Inertia> expected;  // by Model joint name
};

RandomRobot random_robot(lego::Rng& rng, int n, bool free_root) {
  const lego::testing::BodyTree tree = lego::testing::random_tree(rng, n, 0.15);
  const std::vector<lego::SE3> T = tree.world(VectorXd::Zero(n));
  RandomRobot out;
  const std::size_t count = std::size_t(n);
  std::vector<std::string> carrier(count);  // the last joint on the path from the base ("" = base)
  std::vector<std::string> xml(count);      // each body's opening tag and contents, children apart
  std::vector<std::vector<int>> kids(count);
  for (int b = 0; b < n; ++b)
    if (tree.bodies[std::size_t(b)].parent >= 0) kids[std::size_t(tree.bodies[std::size_t(b)].parent)].push_back(b);
  for (int b = 0; b < n; ++b) {
    const auto& B = tree.bodies[std::size_t(b)];
    const std::string name = "b" + std::to_string(b);
    const Eigen::Quaterniond q(B.local.R);
    std::string s = "<body name='" + name + "' pos='" + nums({B.local.p.x(), B.local.p.y(), B.local.p.z()}) + "' quat='" +
                    nums({q.w(), q.x(), q.y(), q.z()}) + "'>\n";
    // What moves the body: the tree's joint, or (at random) nothing, two hinges or a ball.
    const double kind = rng.uniform();
    std::string last = B.parent < 0 ? "" : carrier[std::size_t(B.parent)];
    const Vector3d at = 0.05 * lego::testing::random_unit(rng);
    if (b == 0 && free_root) {
      s += "<freejoint name='root'/>\n";
    } else if (kind < 0.15 && b > 0) {
      // fixed to its parent: lumped into the parent's carrier
    } else if (kind < 0.25) {
      const Vector3d a2 = lego::testing::random_unit(rng);
      s += "<joint name='" + name + "_h0' axis='" + nums({B.axis.x(), B.axis.y(), B.axis.z()}) + "' pos='" +
           nums({at.x(), at.y(), at.z()}) + "'/>\n";
      s += "<joint name='" + name + "_h1' axis='" + nums({a2.x(), a2.y(), a2.z()}) + "'/>\n";
      last = name + "_h1";
    } else if (kind < 0.35) {
      s += "<joint name='" + name + "_ball' type='ball' pos='" + nums({at.x(), at.y(), at.z()}) + "'/>\n";
      last = name + "_ball_2";
    } else {
      const bool slide = B.type == lego::kinematics::JointType::prismatic;
      s += "<joint name='" + name + "' type='" + (slide ? "slide" : "hinge") + "' axis='" +
           nums({B.axis.x(), B.axis.y(), B.axis.z()}) + "' pos='" + nums({at.x(), at.y(), at.z()}) + "'";
      if (B.limited) s += " range='" + nums({B.lower, B.upper}) + "'";
      s += "/>\n";
      last = name;
    }
    carrier[std::size_t(b)] = last;
    // Its inertial: diaginertia in a rotated frame, or fullinertia in the body frame.
    const double mass = rng.uniform(0.2, 2.0);
    const Vector3d c = 0.1 * lego::testing::random_unit(rng), m = random_moments(rng);
    const Matrix3d R = lego::testing::random_rotation(rng);
    const Matrix3d local = R * m.asDiagonal() * R.transpose();
    if (rng.uniform() < 0.5) {
      const Eigen::Quaterniond qi(R);
      s += "<inertial pos='" + nums({c.x(), c.y(), c.z()}) + "' quat='" + nums({qi.w(), qi.x(), qi.y(), qi.z()}) +
           "' mass='" + num(mass) + "' diaginertia='" + nums({m.x(), m.y(), m.z()}) + "'/>\n";
    } else {
      s += "<inertial pos='" + nums({c.x(), c.y(), c.z()}) + "' mass='" + num(mass) + "' fullinertia='" +
           nums({local(0, 0), local(1, 1), local(2, 2), local(0, 1), local(0, 2), local(1, 2)}) + "'/>\n";
    }
    if (!last.empty()) {
      lego::kinematics::Inertia I{mass, T[std::size_t(b)].act(c), T[std::size_t(b)].R * local * T[std::size_t(b)].R.transpose()};
      auto it = out.expected.find(last);
      if (it == out.expected.end()) out.expected.emplace(last, I);
      else it->second = it->second + I;
    }
    xml[std::size_t(b)] = s;
  }
  // Every body nested in its parent (children of b come after b in the tree).
  std::vector<std::string> closed(count);
  for (int b = n - 1; b >= 0; --b) {
    std::string s = xml[std::size_t(b)];
    for (int k : kids[std::size_t(b)]) s += closed[std::size_t(k)];
    closed[std::size_t(b)] = s + "</body>\n";
  }
  out.text = "<mujoco model='random'>\n<compiler angle='radian' autolimits='true'/>\n<worldbody>\n";
  for (int b = 0; b < n; ++b)
    if (tree.bodies[std::size_t(b)].parent < 0) out.text += closed[std::size_t(b)];
  out.text += "</worldbody>\n</mujoco>\n";
  return out;
}

}  // namespace

// The reader places and lumps what the file says: every Model joint carries the sum of the bodies
// it moves, in world coordinates, as the test computed them from the tree's poses.
BOOST_AUTO_TEST_CASE(random_trees_read_back_with_their_inertias) {
  lego::Rng rng(20261107);
  double worst = 0;
  for (int t = 0; t < 8; ++t) {
    const RandomRobot rr = random_robot(rng, 4 + 2 * t, t % 2 == 1);
    const Robot r = lego::io::parse_mjcf(rr.text, "random.xml");
    BOOST_TEST_REQUIRE(r.model.has_inertias());
    for (int j = 0; j < r.model.num_joints(); ++j) {
      const lego::kinematics::Inertia& got = r.model.inertia(j);
      const auto it = rr.expected.find(r.model.joint(j).name);
      BOOST_TEST_CONTEXT("tree " << t << " joint " << r.model.joint(j).name) {
        if (it == rr.expected.end()) {
          BOOST_TEST(got.mass == 0.0);  // a ball's first hinges and the first of two hinges: massless
          BOOST_TEST(got.rotational.isZero());
          continue;
        }
        const lego::kinematics::Inertia& want = it->second;
        const double d = std::max({std::abs(got.mass - want.mass), (got.com - want.com).norm(),
                                   (got.rotational - want.rotational).norm()});
        BOOST_TEST(d < 1e-12);
        worst = std::max(worst, d);
      }
    }
  }
  BOOST_TEST_MESSAGE("random trees: worst difference of the read inertias " << worst);
}

#ifdef LEGO_HAVE_MUJOCO
namespace {

const std::string data_dir = LEGO_SHARED_DATA_DIR;
const std::string work_dir = std::string(LEGO_BINARY_DIR) + "/dynamics_mujoco";
constexpr double tolerance = 1e-9;

std::string write_file(const std::string& name, const std::string& text) {
  fs::create_directories(work_dir);
  const std::string path = work_dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

struct Entry {
  std::string id, file;
};

// The robots of a ROBOTS.tsv ("id<TAB>main file" lines) whose folders are dir/<id>/.
std::vector<Entry> robots(const std::string& tsv, const std::string& dir) {
  std::vector<Entry> out;
  std::ifstream in(tsv);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    std::string file = line.substr(tab + 1);
    file = file.substr(0, file.find('\t'));
    while (!file.empty() && (file.back() == '\r' || file.back() == ' ')) file.pop_back();
    out.push_back({line.substr(0, tab), dir + "/" + line.substr(0, tab) + "/" + file});
  }
  return out;
}

// The inertiafromgeom file: masses from primitive geoms under `compiler`, with or without a <frame>
// (a file MuJoCo 2.2.2 reads only through the copy, where the frame is a body of its own: the
// compiler's bounds would then apply to it apart). Where a body has several geoms their centres lie on
// one of its axes and their principal axes are its axes, so that the sum is diagonal in the body frame:
// MuJoCo 2.2.2 diagonalises it with mju_eig3, which stops at an absolute off-diagonal of 1e-12 and
// would otherwise leave errors of 1e-9 relative (see tests/mujoco_copy.hpp). Bodies with one geom
// take its pose as it is (no diagonalisation): there every orientation form and fromto are arbitrary.
std::string geom_robot(const std::string& compiler, bool frame) {
  return R"(<mujoco model='geoms'>
)" + compiler + R"(
<default>
  <geom density='500'/>
  <default class='heavy'><geom density='2000' size='0.05 0.1'/></default>
  <default class='ghost'><geom group='4' type='box' size='0.1 0.1 0.1' pos='0.3 0.2 0.1' euler='0.1 0.2 0.3'/></default>
  <default class='limb'><geom type='capsule' size='0.03'/><joint axis='0 0 1'/></default>
</default>
<worldbody>
  <geom type='plane' size='1 1 0.1'/>
  <body name='a' pos='0 0 1' euler='0.1 0.2 0.3'>
    <joint name='ja' axis='0 1 0'/>
    <geom type='sphere' size='0.1' pos='0.2 0 0'/>
    <geom type='capsule' fromto='-0.1 0 0 0.3 0 0' size='0.04'/>
    <geom type='box' size='0.1 0.05 0.02' pos='-0.15 0 0' euler='0 0 1.5707963267948966'/>
    <geom class='ghost'/>
    <body name='b' pos='0.3 0.1 -0.2' childclass='limb'>
      <joint name='jb' axis='1 0 0' pos='0 0 0.05'/>
      <geom type='cylinder' size='0.03 0.15' mass='0.7'/>
      <geom type='ellipsoid' size='0.05 0.07 0.09' pos='0 0 -0.1' xyaxes='0 1 0 -1 0 0'/>
      <geom class='heavy' type='capsule' pos='0 0 0.12'/>
      <geom fromto='0 0 -0.3 0 0 -0.35'/>
      )" + (frame ? "<frame pos='0 0 -0.2' euler='0.5 0 0'>"
                    "<geom type='box' fromto='0 0 0 0 0.05 0.1' size='0.02'/></frame>" : "") + R"(
      <body name='c' pos='0 0 -0.3'>
        <geom type='sphere' size='0.05' density='3000' pos='0.01 0.02 0.03'/>
      </body>
      <body name='d' pos='0.1 0 -0.3'>
        <joint name='jd' type='slide' axis='0 0 1'/>
        <inertial pos='0 0 0.01' mass='0.3' diaginertia='0.001 0.002 0.0025'/>
        <geom type='box' size='0.05 0.05 0.05' pos='0.01 0 0'/>
        <body name='e' pos='0 0.1 0'>
          <joint name='je'/>
          <geom type='ellipsoid' fromto='0 0 0 0.1 0.1 0.05' size='0.02'/>
        </body>
        <body name='f' pos='0 -0.1 0' euler='0.4 -0.2 0.9'>
          <joint name='jf' axis='1 1 0'/>
          <geom type='cylinder' size='0.02 0.08' pos='0.01 0.02 -0.03' quat='0.9 0.1 -0.3 0.2'/>
          <body name='g' pos='0 0 -0.2'>
            <joint name='jg' axis='0 1 1'/>
            <geom type='box' size='0.02 0.03 0.05' pos='0.02 0 0' axisangle='1 2 3 0.7' mass='0.25'/>
          </body>
        </body>
      </body>
    </body>
  </body>
</worldbody>
</mujoco>
)";
}

// lego's joints paired with MuJoCo's by name: (model joint, MuJoCo joint) for every hinge, slide and
// ball (its first hinge). `problem` says why the two cannot be compared, if they cannot.
struct Pairing {
  std::vector<std::pair<int, int>> joints;
  std::string problem;
};

Pairing pair_joints(const Robot& r, const mjModel* m) {
  Pairing p;
  int free = 0;
  for (int i = 0; i < m->njnt; ++i) free += m->jnt_type[i] == mjJNT_FREE;
  for (int j = 0; j < r.model.num_joints(); ++j) {
    if (r.sources[std::size_t(j)].ball_component > 0) continue;
    const auto& J = r.model.joint(j);
    const int i = J.name.empty() ? -1 : mj_name2id(m, mjOBJ_JOINT, J.name.c_str());
    if (i < 0) {
      p.problem = "lego joint " + std::to_string(j) + " '" + J.name + "' has no MuJoCo joint of that name";
      return p;
    }
    const bool ball = r.sources[std::size_t(j)].ball_component == 0;
    const int want = ball ? mjJNT_BALL : J.type == lego::kinematics::JointType::revolute ? mjJNT_HINGE : mjJNT_SLIDE;
    if (m->jnt_type[i] != want) {
      p.problem = "joint '" + J.name + "' has another type in MuJoCo";
      return p;
    }
    p.joints.push_back({j, i});
  }
  if (int(p.joints.size()) + free != m->njnt) p.problem = "MuJoCo has joints lego does not";
  return p;
}

// Inverse dynamics only: no passive forces, constraints, armature, damping or friction loss; gravity
// (0, 0, −9.81).
void inverse_dynamics_only(mjModel* m) {
  m->opt.disableflags |= mjDSBL_PASSIVE | mjDSBL_CONSTRAINT | mjDSBL_ACTUATION;
  m->opt.gravity[0] = m->opt.gravity[1] = 0;
  m->opt.gravity[2] = -9.81;
  mju_zero(m->dof_armature, m->nv);
  mju_zero(m->dof_damping, m->nv);
  mju_zero(m->dof_frictionloss, m->nv);
  mju_zero(m->jnt_stiffness, m->njnt);
}

// Sets MuJoCo's qpos, qvel, qacc to lego's q, v, a (free joints at qpos0, at rest).
void set_state(const Robot& r, const mjModel* m, mjData* d, const Pairing& p, const VectorXd& q, const VectorXd& v,
               const VectorXd& a) {
  mju_copy(d->qpos, m->qpos0, m->nq);
  mju_zero(d->qvel, m->nv);
  mju_zero(d->qacc, m->nv);
  for (const auto& [j, i] : p.joints) {
    const int qa = m->jnt_qposadr[i], va = m->jnt_dofadr[i];
    if (m->jnt_type[i] != mjJNT_BALL) {
      d->qpos[qa] = q[j];
      d->qvel[va] = v[j];
      d->qacc[va] = a[j];
      continue;
    }
    const Matrix3d Rb = r.bodies[std::size_t(r.sources[std::size_t(j)].body)].pose.R;
    Vector3d l[3];
    Matrix3d A[3];
    for (int k = 0; k < 3; ++k) {
      l[k] = Rb.transpose() * r.model.joint(j + k).axis;
      A[k] = Eigen::AngleAxisd(q[j + k], l[k]).toRotationMatrix();
    }
    const Eigen::Quaterniond qb(A[0] * A[1] * A[2]);
    d->qpos[qa] = qb.w();
    d->qpos[qa + 1] = qb.x();
    d->qpos[qa + 2] = qb.y();
    d->qpos[qa + 3] = qb.z();
    const Vector3d c0 = A[2].transpose() * A[1].transpose() * l[0], c1 = A[2].transpose() * l[1], c2 = l[2];
    const Vector3d qd(v[j], v[j + 1], v[j + 2]), qdd(a[j], a[j + 1], a[j + 2]);
    const Vector3d omega = c0 * qd[0] + c1 * qd[1] + c2 * qd[2];
    const Vector3d dc0 = -qd[2] * l[2].cross(c0) - qd[1] * (A[2].transpose() * l[1].cross(A[1].transpose() * l[0]));
    const Vector3d dc1 = -qd[2] * l[2].cross(c1);
    const Vector3d alpha = c0 * qdd[0] + c1 * qdd[1] + c2 * qdd[2] + dc0 * qd[0] + dc1 * qd[1];
    for (int k = 0; k < 3; ++k) {
      d->qvel[va + k] = omega[k];
      d->qacc[va + k] = alpha[k];
    }
  }
}

// max |τ_lego − τ_MuJoCo| / max(1, |τ|∞) over the paired joints, after mj_inverse and rnea at the same
// state (data holds fk at q).
double relative_deviation(const Robot& r, const mjModel* m, const mjData* d, const Pairing& p,
                          const lego::kinematics::Data& data, const VectorXd& tau, std::string& worst_joint) {
  double diff = 0, scale = 1;
  for (const auto& [j, i] : p.joints) {
    const int va = m->jnt_dofadr[i];
    auto account = [&](int model_joint, double lego, double mujoco) {
      scale = std::max({scale, std::abs(lego), std::abs(mujoco)});
      if (std::abs(lego - mujoco) > diff) {
        diff = std::abs(lego - mujoco);
        worst_joint = r.model.joint(model_joint).name;
      }
    };
    if (m->jnt_type[i] != mjJNT_BALL) {
      account(j, tau[j], d->qfrc_inverse[va]);
      continue;
    }
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * m->jnt_bodyid[i]);
    const Vector3d n = R * Vector3d(d->qfrc_inverse[va], d->qfrc_inverse[va + 1], d->qfrc_inverse[va + 2]);
    for (int k = 0; k < 3; ++k) account(j + k, tau[j + k], data.axis.col(j + k).dot(n));
  }
  return diff / scale;
}

// rnea against mj_inverse at `trials` random states; returns the worst relative deviation.
double compare(const Robot& r, mjModel* m, std::uint64_t seed, int trials = 5) {
  inverse_dynamics_only(m);
  const Pairing p = pair_joints(r, m);
  BOOST_TEST_REQUIRE(p.problem.empty(), p.problem);
  mjData* d = mj_makeData(m);
  // Massless links (restored by load_copy) make M singular: MuJoCo says so on stdout; inverse
  // dynamics does not need M⁻¹.
  void (*warning)(const char*) = mju_user_warning;
  mju_user_warning = [](const char*) {};
  lego::kinematics::Data data(r.model);
  lego::Rng rng(seed);
  const int n = r.model.num_joints();
  VectorXd q(n), v(n), a(n), tau(n);
  double worst = 0;
  for (int trial = 0; trial < trials; ++trial) {
    for (int j = 0; j < n; ++j) {
      const auto& J = r.model.joint(j);
      const double span = J.type == lego::kinematics::JointType::revolute ? 3.14159 : 0.2;
      q[j] = J.limited ? rng.uniform(J.lower, J.upper) : J.reference + rng.uniform(-span, span);
      v[j] = rng.uniform(-1.5, 1.5);
      a[j] = rng.uniform(-3.0, 3.0);
    }
    set_state(r, m, d, p, q, v, a);
    mj_inverse(m, d);
    lego::dynamics::rnea(r.model, data, q, v, a, lego::dynamics::standard_gravity(), tau);
    std::string joint;
    const double dev = relative_deviation(r, m, d, p, data, tau, joint);
    if (dev > tolerance) BOOST_ERROR("trial " << trial << ": joint " << joint << " off by " << dev << " (relative)");
    worst = std::max(worst, dev);
  }
  mju_user_warning = warning;
  mj_deleteData(d);
  return worst;
}

mjModel* load_mujoco(const std::string& path, std::string& error) {
  char buf[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, buf, sizeof buf);
  error = buf;
  return m;
}

// MuJoCo 2.2.2's compiler refuses two things its dynamics runs with: principal moments that break
// A + B >= C, and a moving body without mass. A URDF copy refused for either is compiled with
// balanceinertia and tiny bounds on mass and inertia instead, then every link's mass, principal
// moments and principal axes are set back to what the copy says (its inertias are diagonal in their
// origin's axes: tests/mujoco_copy.hpp).
// `relaxed` says whether that was needed.
mjModel* load_copy(const std::string& copy, std::string& error, bool& relaxed) {
  relaxed = false;
  mjModel* m = load_mujoco(copy, error);
  std::stringstream buffer;
  buffer << std::ifstream(copy).rdbuf();
  std::string text = buffer.str();
  const std::string compiler = "<compiler fusestatic=";
  if (m || text.rfind("<robot", 0) != 0 || text.find(compiler) == std::string::npos ||
      (error.find("inertia must satisfy A + B >= C") == std::string::npos &&
       error.find("mass and inertia of moving bodies must be larger than mjMINVAL") == std::string::npos))
    return m;
  text.replace(text.find(compiler), compiler.size(),
               "<compiler balanceinertia=\"true\" boundmass=\"1e-9\" boundinertia=\"1e-9\" fusestatic=");
  std::string relaxed_error;
  m = load_mujoco(write_file(fs::path(copy).stem().string() + "_relaxed.xml", text), relaxed_error);
  if (!m) return m;
  relaxed = true;
  const lego::io::xml::Document doc = lego::io::xml::parse(text, copy);
  for (const lego::io::xml::Element& link : lego::io::xml::children(doc.root())) {
    if (link.name() != "link") continue;
    const int b = mj_name2id(m, mjOBJ_BODY, std::string(link.value_or("name", "")).c_str());
    BOOST_TEST_REQUIRE(b >= 0, "no MuJoCo body for link " << link.value_or("name", ""));
    if (b == 0) continue;  // a link called "world" is MuJoCo's world
    const lego::io::xml::Element* in = link.child("inertial");
    const lego::io::xml::Element* mass = in ? in->child("mass") : nullptr;
    const lego::io::xml::Element* inertia = in ? in->child("inertia") : nullptr;
    m->body_mass[b] = mass ? mass->number_or("value", 0) : 0;
    const char* moments[3] = {"ixx", "iyy", "izz"};
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] = inertia ? inertia->number_or(moments[k], 0) : 0;
    // MuJoCo's importer sorts the moments and turns the axes to match: put back the origin's own.
    double rpy[3] = {0, 0, 0};
    const lego::io::xml::Element* origin = in ? in->child("origin") : nullptr;
    if (const lego::io::xml::Attribute* a = origin ? origin->attribute("rpy") : nullptr) origin->numbers(*a, rpy, 3);
    const Eigen::Quaterniond q(lego::rotation_from_rpy(rpy[0], rpy[1], rpy[2]));
    m->body_iquat[4 * b] = q.w();
    m->body_iquat[4 * b + 1] = q.x();
    m->body_iquat[4 * b + 2] = q.y();
    m->body_iquat[4 * b + 3] = q.z();
  }
  return m;
}

// The robots of `list` against MuJoCo through their copies; returns the worst deviation. Not compared,
// with a message: files lego refuses (as test_mujoco_models expects of the wild corpus) and robots
// whose masses lego leaves out because they come from meshes (Robot::warnings).
double compare_robots(const std::vector<Entry>& list, std::uint64_t seed) {
  double overall = 0;
  for (std::size_t index = 0; index < list.size(); ++index) {
    const Entry& e = list[index];
    BOOST_TEST_CONTEXT("robot " << e.id) {
      Robot r;
      try {
        r = lego::io::load_robot(e.file);
      } catch (const lego::ParseError& err) {
        BOOST_TEST_MESSAGE(e.id << ": not compared: lego refuses the file (" << err.what() << ")");
        continue;
      }
      const auto mesh = std::find_if(r.warnings.begin(), r.warnings.end(),
                                     [](const std::string& w) { return w.find("mesh geoms") != std::string::npos; });
      if (mesh != r.warnings.end()) {
        BOOST_TEST_MESSAGE(e.id << ": not compared: masses from meshes (" << *mesh << ")");
        continue;
      }
      const std::string copy = lego_test::MujocoCopy::write(e.file, work_dir + "/" + e.id + ".xml",
                                                            lego_test::MujocoCopy::Masses::from_file);
      std::string error;
      bool relaxed = false;
      mjModel* m = load_copy(copy, error, relaxed);
      if (!m) {
        BOOST_ERROR("MuJoCo rejected " << copy << ": " << error);
        continue;
      }
      const double worst = compare(r, m, lego::Rng::derive_seed(seed, index));
      BOOST_TEST_MESSAGE(e.id << ": " << r.model.num_joints() << " joints, worst relative torque deviation " << worst
                              << (relaxed ? " (MuJoCo refuses the file's inertias: " + error.substr(0, error.find('\n')) +
                                                "; compared with them set after compiling)"
                                          : std::string()));
      overall = std::max(overall, worst);
      mj_deleteModel(m);
    }
  }
  return overall;
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_trees_against_mujoco) {
  lego::Rng rng(20261108);
  double overall = 0;
  for (int t = 0; t < 8; ++t) {
    const RandomRobot rr = random_robot(rng, 4 + 2 * t, t % 2 == 1);
    const std::string path = write_file("random_" + std::to_string(t) + ".xml", rr.text);
    const Robot r = lego::io::load_mjcf(path);
    // Through the copy, which writes the fullinertias in principal axes (see tests/mujoco_copy.hpp).
    const std::string copy = lego_test::MujocoCopy::write(path, work_dir + "/random_copy_" + std::to_string(t) + ".xml",
                                                          lego_test::MujocoCopy::Masses::from_file);
    std::string error;
    mjModel* m = load_mujoco(copy, error);
    BOOST_TEST_REQUIRE(m != nullptr, error);
    const double worst = compare(r, m, lego::Rng::derive_seed(77, std::uint64_t(t)));
    BOOST_TEST_MESSAGE("random tree " << t << ": " << r.model.num_joints() << " joints, worst relative deviation " << worst);
    overall = std::max(overall, worst);
    mj_deleteModel(m);
  }
  std::cout << "random trees vs MuJoCo: worst relative torque deviation " << overall << "\n";
}

BOOST_AUTO_TEST_CASE(masses_from_primitive_geoms_against_mujoco) {
  const std::string compilers[] = {
      "<compiler angle='radian' inertiagrouprange='0 3'/>",
      "<compiler angle='radian' inertiafromgeom='true' inertiagrouprange='0 3' boundmass='0.05' boundinertia='1e-4' "
      "settotalmass='12'/>"};
  for (int c = 0; c < 2; ++c) {
    BOOST_TEST_CONTEXT("compiler " << compilers[c]) {
      const std::string path = write_file("geoms_" + std::to_string(c) + ".xml", geom_robot(compilers[c], c == 0));
      const Robot r = lego::io::load_mjcf(path);
      const std::string copy = lego_test::MujocoCopy::write(path, work_dir + "/geoms_copy_" + std::to_string(c) + ".xml",
                                                            lego_test::MujocoCopy::Masses::from_file);
      std::string error;
      mjModel* m = load_mujoco(copy, error);
      BOOST_TEST_REQUIRE(m != nullptr, error);
      // The same moving mass (bodies welded to the world apart).
      double mujoco_mass = 0, lego_mass = 0;
      for (int b = 1; b < m->nbody; ++b)
        if (m->body_weldid[b] != 0) mujoco_mass += m->body_mass[b];
      for (const auto& I : r.model.inertias()) lego_mass += I.mass;
      BOOST_TEST(std::abs(lego_mass - mujoco_mass) < 1e-12 * mujoco_mass);
      const double worst = compare(r, m, 99 + std::uint64_t(c), 10);
      BOOST_TEST_MESSAGE("geoms, compiler " << c << ": moving mass " << lego_mass << ", worst relative deviation " << worst);
      mj_deleteModel(m);
    }
  }
}

BOOST_AUTO_TEST_CASE(shared_robots_against_mujoco) {
  if (!fs::exists(data_dir + "/ROBOTS.tsv")) {
    std::cout << "SKIP: no shared data at " << data_dir << " (set LEGO_SHARED_DATA_DIR)\n";
    BOOST_TEST(true);
    return;
  }
  const std::vector<Entry> list = robots(data_dir + "/ROBOTS.tsv", data_dir + "/robots");
  BOOST_TEST(list.size() == 29u);
  const double overall = compare_robots(list, 20261109);
  std::cout << "shared robots vs MuJoCo: worst relative torque deviation " << overall << "\n";
}

BOOST_AUTO_TEST_CASE(wild_robots_against_mujoco) {
  const std::string dir = std::string(LEGO_SOURCE_DIR) + "/tests/data/wild";
  const double overall = compare_robots(robots(dir + "/ROBOTS.tsv", dir), 20261110);
  std::cout << "wild robots vs MuJoCo: worst relative torque deviation " << overall << "\n";
}
#else
BOOST_AUTO_TEST_CASE(live_mujoco_dynamics) {
  std::cout << "SKIP: MuJoCo not found at configure time; the inverse-dynamics comparison is not built\n";
  BOOST_TEST(true);
}
#endif
}  // namespace dynamics_cases
