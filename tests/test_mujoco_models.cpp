#define BOOST_TEST_MODULE mujoco_models
#include <boost/test/unit_test.hpp>

// lego's MJCF/URDF readers against MuJoCo on the 29 robots of the shared data, the wild corpus of
// tests/data/wild (robot files from public repositories, PROVENANCE.md) and tests/data/synthetic:
//  1. the stored MuJoCo 2.2.2 tables (reference/mujoco/<id>.csv, xaxis/xanchor at qpos0);
//  2. (with MuJoCo) live: mj_loadXML on a MuJoCo-2.2.2-compatible copy (tests/mujoco_copy.hpp),
//     mj_kinematics at qpos0 and at 5 random configurations within limits, every joint's xaxis /
//     xanchor and every named body's xpos / xmat against lego's fk, to 1e-9.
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
// Every robot of `list` against MuJoCo, live; the ids in `unreadable` must be rejected by both.
void compare_live(const std::vector<Entry>& list, const std::vector<std::string>& unreadable = {}) {
  const std::string tmp = std::string(LEGO_BINARY_DIR) + "/mujoco_copies";
  double overall = 0;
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
                              << " lego joints, worst difference over 6 configurations " << worst);
      overall = std::max(overall, worst);
      mj_deleteData(d);
      mj_deleteModel(m);
    }
  }
  std::cout << "worst axis/anchor/body difference vs MuJoCo over " << list.size() << " robots: " << overall << "\n";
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
