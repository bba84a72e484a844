// Forward kinematics, point Jacobians and warm-started IK on a 20-joint humanoid upper body, against
// MuJoCo (mj_kinematics + mj_comPos + mj_jacSite on an MJCF of the same tree, written here) and Orocos
// KDL (one arm chain) in the same binary, so the ratios can be read from one run.
// Every peer is first checked to compute the same numbers as lego; the run aborts otherwise.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "lego/kinematics/ik.hpp"
#include "../tests/support/random_models.hpp"

#ifdef LEGO_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif
#ifdef LEGO_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#endif

using namespace lego;
using namespace lego::kinematics;

namespace {

const Model& humanoid() {
  static const Model model = lego::testing::humanoid_upper_body();
  return model;
}

// A seeded pool of configurations within the limits; each iteration takes the next one.
const std::vector<Eigen::VectorXd>& configuration_pool() {
  static const std::vector<Eigen::VectorXd> pool = [] {
    Rng rng(2024);
    std::vector<Eigen::VectorXd> qs;
    for (int k = 0; k < 256; ++k) {
      Eigen::VectorXd q(humanoid().num_joints());
      for (int j = 0; j < q.size(); ++j) q[j] = rng.uniform(humanoid().joint(j).lower, humanoid().joint(j).upper);
      qs.push_back(q);
    }
    return qs;
  }();
  return pool;
}

// A smooth seeded joint trajectory (15 fps-like steps), for warm-started IK frame after frame.
const std::vector<Eigen::VectorXd>& trajectory() {
  static const std::vector<Eigen::VectorXd> traj = [] {
    Rng rng(99);
    const Model& m = humanoid();
    const int n = m.num_joints();
    Eigen::VectorXd phase(n), amp(n), mid(n);
    for (int j = 0; j < n; ++j) {
      phase[j] = rng.uniform(0, 6.28);
      mid[j] = 0.5 * (m.joint(j).lower + m.joint(j).upper);
      amp[j] = 0.4 * (m.joint(j).upper - m.joint(j).lower) * rng.uniform(0.3, 1.0);
    }
    std::vector<Eigen::VectorXd> qs;
    for (int k = 0; k < 240; ++k) {
      Eigen::VectorXd q(n);
      for (int j = 0; j < n; ++j) q[j] = mid[j] + amp[j] * std::sin(phase[j] + 0.12 * k);
      qs.push_back(q);
    }
    return qs;
  }();
  return traj;
}

void BM_FK_lego(benchmark::State& state) {
  const Model& model = humanoid();
  Data data(model);
  const auto& pool = configuration_pool();
  std::size_t k = 0;
  for (auto _ : state) {
    fk(model, data, pool[k++ & 255]);
    benchmark::DoNotOptimize(data.frame_pose.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FK_lego);

// The same FK in float (libm's sinf / cosf instead of the vectorised double kernel).
void BM_FK_float_lego(benchmark::State& state) {
  const ModelTpl<float> model = humanoid().cast<float>();
  DataTpl<float> data(model);
  std::vector<Eigen::VectorXf> pool;
  for (const auto& q : configuration_pool()) pool.push_back(q.cast<float>());
  std::size_t k = 0;
  for (auto _ : state) {
    fk(model, data, pool[k++ & 255]);
    benchmark::DoNotOptimize(data.frame_pose.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FK_float_lego);

// FK with Eigen::AutoDiffScalar<VectorXd> seeded with all 20 joints: every frame pose with its 20
// derivatives (a forward-mode Jacobian; each operation allocates, so it is the generic path's cost).
void BM_FK_AutoDiff20_lego(benchmark::State& state) {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const ModelTpl<AD> model = humanoid().cast<AD>();
  DataTpl<AD> data(model);
  const int n = model.num_joints();
  std::vector<VectorX<AD>> pool;
  for (const auto& q : configuration_pool()) {
    VectorX<AD> x(n);
    for (int j = 0; j < n; ++j) x[j] = AD(q[j], n, j);
    pool.push_back(x);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    fk(model, data, pool[k++ & 255]);
    benchmark::DoNotOptimize(data.frame_pose.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FK_AutoDiff20_lego);

void BM_FK_PointJacobians6_lego(benchmark::State& state) {
  const Model& model = humanoid();
  Data data(model);
  Matrix3X<double> J[6];
  for (auto& Ji : J) Ji.resize(3, model.num_joints());
  const auto& pool = configuration_pool();
  std::size_t k = 0;
  for (auto _ : state) {
    fk(model, data, pool[k++ & 255]);
    for (int f = 0; f < 6; ++f) frame_point_jacobian(model, data, f, J[f]);
    benchmark::DoNotOptimize(J[5].data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FK_PointJacobians6_lego);

// One motion frame: reach the six JOI of the next trajectory frame from the previous solution.
void BM_IK_WarmStartedFrame6_lego(benchmark::State& state) {
  const Model& model = humanoid();
  Data data(model);
  const auto& traj = trajectory();
  std::vector<std::vector<IkTarget>> targets;
  for (const auto& q : traj) {
    fk(model, data, q);
    std::vector<IkTarget> t;
    for (int f = 0; f < 6; ++f) t.push_back({f, data.frame_pose[f].p, 1.0});
    targets.push_back(t);
  }
  IkOptions options;
  options.tolerance = 1e-4;  // 0.1 mm, the retargeting tolerance
  Eigen::VectorXd q = traj[0];
  std::size_t k = 1;
  long iterations = 0, converged = 0, solves = 0;
  for (auto _ : state) {
    const IkResult r = ik(model, data, targets[k], q, options);
    iterations += r.iterations;
    converged += r.status == IkStatus::converged;
    ++solves;
    if (++k == traj.size()) {
      k = 1;
      state.PauseTiming();
      q = traj[0];
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["iterations"] = double(iterations) / double(solves);
  state.counters["converged"] = double(converged) / double(solves);
}
BENCHMARK(BM_IK_WarmStartedFrame6_lego);

// --- One arm chain (torso yaw, torso pitch, 7 arm joints → left wrist) for the KDL comparison -------
struct ArmChain {
  Model model;
  std::vector<int> joints;  // indices into the humanoid
};

const ArmChain& arm() {
  static const ArmChain chain = [] {
    const Model& h = humanoid();
    const int wrist_frame = h.find_frame("l_wrist");
    const auto [first, last] = h.path(h.frame(wrist_frame).joint);
    std::vector<Joint> joints;
    std::vector<int> ids(first, last);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      Joint J = h.joint(ids[i]);
      J.parent = int(i) - 1;
      joints.push_back(J);
    }
    return ArmChain{Model(joints, {{"wrist", int(ids.size()) - 1, h.frame(wrist_frame).pose}}), ids};
  }();
  return chain;
}

void BM_FK_Arm_lego(benchmark::State& state) {
  const Model& model = arm().model;
  Data data(model);
  const auto& pool = configuration_pool();
  Eigen::VectorXd q(model.num_joints());
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& full = pool[k++ & 255];
    for (int i = 0; i < q.size(); ++i) q[i] = full[arm().joints[i]];
    fk(model, data, q);
    benchmark::DoNotOptimize(data.frame_pose.data());
  }
}
BENCHMARK(BM_FK_Arm_lego);

void BM_Jacobian_Arm_lego(benchmark::State& state) {
  const Model& model = arm().model;
  Data data(model);
  Matrix6X<double> J(6, model.num_joints());
  const auto& pool = configuration_pool();
  Eigen::VectorXd q(model.num_joints());
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& full = pool[k++ & 255];
    for (int i = 0; i < q.size(); ++i) q[i] = full[arm().joints[i]];
    fk(model, data, q);
    frame_space_jacobian(model, data, 0, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_Jacobian_Arm_lego);

// Position IK of the wrist from a configuration 0.2 rad away (same targets as BM_IK_Arm_KDL_LMA).
void BM_IK_Arm_lego(benchmark::State& state) {
  const Model& model = arm().model;
  Data data(model);
  const auto& pool = configuration_pool();
  Eigen::VectorXd q(model.num_joints()), q_goal(model.num_joints());
  std::size_t k = 0;
  IkOptions options;
  options.tolerance = 1e-5;
  options.max_iterations = 500;
  for (auto _ : state) {
    state.PauseTiming();
    const auto& full = pool[k++ & 255];
    for (int i = 0; i < q.size(); ++i) q_goal[i] = full[arm().joints[i]];
    fk(model, data, q_goal);
    const std::vector<IkTarget> target{{0, data.frame_pose[0].p, 1.0}};
    q = q_goal + Eigen::VectorXd::Constant(q.size(), 0.2);
    state.ResumeTiming();
    ik(model, data, target, q, options);
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_IK_Arm_lego);

#ifdef LEGO_HAVE_MUJOCO
// The humanoid as MJCF: one body per joint at its anchor (identity orientation at the reference), the
// joint at the body origin, one site per point of interest.
std::string humanoid_mjcf() {
  const Model& m = humanoid();
  std::vector<std::vector<int>> children(m.num_joints() + 1);
  for (int j = 0; j < m.num_joints(); ++j) children[m.joint(j).parent + 1].push_back(j);
  std::string xml = "<mujoco model='lego_humanoid'><compiler angle='radian' autolimits='true'/><worldbody>\n";
  char buf[512];
  std::function<void(int, Eigen::Vector3d)> body = [&](int j, const Eigen::Vector3d& parent_origin) {
    const Joint& J = m.joint(j);
    const Eigen::Vector3d pos = J.anchor - parent_origin;
    std::snprintf(buf, sizeof buf, "<body name='b%d' pos='%.17g %.17g %.17g'><inertial pos='0 0 0' mass='1' diaginertia='0.01 0.01 0.01'/>"
                  "<joint name='%s' type='hinge' pos='0 0 0' axis='%.17g %.17g %.17g' range='%.17g %.17g'/>\n",
                  j, pos.x(), pos.y(), pos.z(), J.name.c_str(), J.axis.x(), J.axis.y(), J.axis.z(), J.lower, J.upper);
    xml += buf;
    for (int f = 0; f < m.num_frames(); ++f)
      if (m.frame(f).joint == j) {
        const Eigen::Vector3d s = m.frame(f).pose.p - J.anchor;
        std::snprintf(buf, sizeof buf, "<site name='%s' pos='%.17g %.17g %.17g'/>\n", m.frame(f).name.c_str(), s.x(), s.y(), s.z());
        xml += buf;
      }
    for (int c : children[j + 1]) body(c, J.anchor);
    xml += "</body>\n";
  };
  for (int c : children[0]) body(c, Eigen::Vector3d::Zero());
  return xml + "</worldbody></mujoco>\n";
}

struct MuJoCoHumanoid {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int sites[6];
  MuJoCoHumanoid() {
    const std::string path = "/tmp/lego_bench_humanoid.xml";
    std::ofstream(path) << humanoid_mjcf();
    char error[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (!m) throw std::runtime_error(std::string("MuJoCo could not load the benchmark model: ") + error);
    d = mj_makeData(m);
    for (int f = 0; f < 6; ++f) sites[f] = mj_name2id(m, mjOBJ_SITE, humanoid().frame(f).name.c_str());
    check();
  }
  // MuJoCo must agree with lego on every point and Jacobian, or the comparison means nothing.
  void check() {
    const Model& model = humanoid();
    Data data(model);
    Matrix3X<double> J(3, model.num_joints());
    std::vector<mjtNum> jacp(3 * m->nv);
    for (const auto& q : configuration_pool()) {
      fk(model, data, q);
      for (int j = 0; j < model.num_joints(); ++j) d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, model.joint(j).name.c_str())]] = q[j];
      mj_kinematics(m, d);
      mj_comPos(m, d);
      for (int f = 0; f < 6; ++f) {
        const Eigen::Map<const Eigen::Vector3d> p(d->site_xpos + 3 * sites[f]);
        if ((p - data.frame_pose[f].p).norm() > 1e-12) throw std::runtime_error("MuJoCo and lego disagree on a site position");
        mj_jacSite(m, d, jacp.data(), nullptr, sites[f]);
        frame_point_jacobian(model, data, f, J);
        for (int j = 0; j < model.num_joints(); ++j) {
          const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, model.joint(j).name.c_str())];
          for (int r = 0; r < 3; ++r)
            if (std::abs(jacp[r * m->nv + dof] - J(r, j)) > 1e-12) throw std::runtime_error("MuJoCo and lego disagree on a Jacobian");
        }
      }
    }
  }
  ~MuJoCoHumanoid() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
};

MuJoCoHumanoid& mujoco_humanoid() {
  static MuJoCoHumanoid h;
  return h;
}

void BM_FK_MuJoCo(benchmark::State& state) {
  auto& h = mujoco_humanoid();
  const auto& pool = configuration_pool();
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = pool[k++ & 255];
    for (int j = 0; j < q.size(); ++j) h.d->qpos[j] = q[j];  // bodies are written in joint order
    mj_kinematics(h.m, h.d);
    benchmark::DoNotOptimize(h.d->site_xpos);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FK_MuJoCo);

// mj_jac needs the com-based quantities of mj_comPos, so that is part of MuJoCo's Jacobian cost.
void BM_FK_PointJacobians6_MuJoCo(benchmark::State& state) {
  auto& h = mujoco_humanoid();
  std::vector<mjtNum> jacp(6 * 3 * h.m->nv);
  const auto& pool = configuration_pool();
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = pool[k++ & 255];
    for (int j = 0; j < q.size(); ++j) h.d->qpos[j] = q[j];
    mj_kinematics(h.m, h.d);
    mj_comPos(h.m, h.d);
    for (int f = 0; f < 6; ++f) mj_jacSite(h.m, h.d, jacp.data() + 3 * h.m->nv * f, nullptr, h.sites[f]);
    benchmark::DoNotOptimize(jacp.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FK_PointJacobians6_MuJoCo);
#endif

#ifdef LEGO_HAVE_KDL
// The arm as a KDL chain: segment i is rooted at the previous anchor (world-aligned), carries joint i
// about its world axis through its anchor, and ends at anchor i; the last segment ends at the wrist point.
KDL::Chain kdl_arm() {
  const Model& m = arm().model;
  KDL::Chain chain;
  Eigen::Vector3d root = Eigen::Vector3d::Zero();
  for (int j = 0; j < m.num_joints(); ++j) {
    const Joint& J = m.joint(j);
    const Eigen::Vector3d o = J.anchor - root;
    const Eigen::Vector3d tip = (j + 1 < m.num_joints() ? m.joint(j + 1).anchor : Eigen::Vector3d(m.frame(0).pose.p)) - root;
    chain.addSegment(KDL::Segment(KDL::Joint(J.name, KDL::Vector(o.x(), o.y(), o.z()), KDL::Vector(J.axis.x(), J.axis.y(), J.axis.z()),
                                             KDL::Joint::RotAxis),
                                  KDL::Frame(KDL::Vector(tip.x(), tip.y(), tip.z()))));
    root = j + 1 < m.num_joints() ? Eigen::Vector3d(m.joint(j + 1).anchor) : root;
  }
  return chain;
}

struct KdlArm {
  KDL::Chain chain = kdl_arm();
  KDL::ChainFkSolverPos_recursive fk{chain};
  KDL::ChainJntToJacSolver jac{chain};
  KdlArm() {
    // KDL must agree with lego on the wrist position for the pool, or the comparison means nothing.
    const Model& model = arm().model;
    Data data(model);
    KDL::JntArray q(chain.getNrOfJoints());
    KDL::Frame T;
    for (const auto& full : configuration_pool()) {
      Eigen::VectorXd qa(model.num_joints());
      for (int i = 0; i < qa.size(); ++i) q(i) = qa[i] = full[arm().joints[i]];
      lego::kinematics::fk(model, data, qa);
      fk.JntToCart(q, T);
      const Eigen::Vector3d p(T.p.x(), T.p.y(), T.p.z());
      if ((p - data.frame_pose[0].p).norm() > 1e-12) throw std::runtime_error("KDL and lego disagree on the wrist position");
    }
  }
};

KdlArm& kdl() {
  static KdlArm a;
  return a;
}

void BM_FK_Arm_KDL(benchmark::State& state) {
  auto& a = kdl();
  KDL::JntArray q(a.chain.getNrOfJoints());
  KDL::Frame T;
  const auto& pool = configuration_pool();
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& full = pool[k++ & 255];
    for (unsigned i = 0; i < q.rows(); ++i) q(i) = full[arm().joints[i]];
    a.fk.JntToCart(q, T);
    benchmark::DoNotOptimize(T.p.data);
  }
}
BENCHMARK(BM_FK_Arm_KDL);

void BM_Jacobian_Arm_KDL(benchmark::State& state) {
  auto& a = kdl();
  KDL::JntArray q(a.chain.getNrOfJoints());
  KDL::Jacobian J(a.chain.getNrOfJoints());
  const auto& pool = configuration_pool();
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& full = pool[k++ & 255];
    for (unsigned i = 0; i < q.rows(); ++i) q(i) = full[arm().joints[i]];
    a.jac.JntToJac(q, J);
    benchmark::DoNotOptimize(J.data.data());
  }
}
BENCHMARK(BM_Jacobian_Arm_KDL);

// KDL's Levenberg–Marquardt IK, position only (orientation weights 0), same tolerance and start as lego.
void BM_IK_Arm_KDL_LMA(benchmark::State& state) {
  auto& a = kdl();
  Eigen::Matrix<double, 6, 1> L;
  L << 1, 1, 1, 0, 0, 0;
  KDL::ChainIkSolverPos_LMA solver(a.chain, L, 1e-5, 500);
  KDL::JntArray q_init(a.chain.getNrOfJoints()), q_goal(a.chain.getNrOfJoints()), q_out(a.chain.getNrOfJoints());
  KDL::Frame goal;
  const auto& pool = configuration_pool();
  std::size_t k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto& full = pool[k++ & 255];
    for (unsigned i = 0; i < q_goal.rows(); ++i) {
      q_goal(i) = full[arm().joints[i]];
      q_init(i) = q_goal(i) + 0.2;
    }
    a.fk.JntToCart(q_goal, goal);
    state.ResumeTiming();
    solver.CartToJnt(q_init, goal, q_out);
    benchmark::DoNotOptimize(q_out.data.data());
  }
}
BENCHMARK(BM_IK_Arm_KDL_LMA);
#endif

}  // namespace

BENCHMARK_MAIN();
