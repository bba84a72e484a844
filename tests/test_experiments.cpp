#define BOOST_TEST_MODULE experiments
// pipeline/: statistics against numpy / scipy values, k-means on separable clusters, the exact round
// trip of the embedded motion files (and their equality with the BVH preparation when ../shared is
// there), the MJCF of a decoded design (lego's reader and MuJoCo), and thread-count independence of
// a small experiment.
#include <boost/test/unit_test.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lego/core/rng.hpp"
#include "lego/io/mjcf.hpp"
#include "lego/pipeline/csv_table.hpp"
#include "lego/pipeline/design_mjcf.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/kmeans.hpp"
#include "lego/pipeline/motion_file.hpp"
#include "lego/pipeline/stats.hpp"

#ifdef LEGO_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

using namespace lego;
using namespace lego::pipeline;
namespace fs = std::filesystem;

namespace {
const char* kIds[] = {"141_16", "18_15", "79_02"};
std::string embedded(const char* id) { return std::string(LEGO_SOURCE_DIR) + "/data/motions/" + id + "_joi.csv"; }
std::string bvh(const char* id) { return std::string(LEGO_SHARED_DATA_DIR) + "/motions/" + id + ".bvh"; }
}  // namespace

BOOST_AUTO_TEST_CASE(summary_statistics_match_numpy) {
  // numpy: mean, std(ddof=1), quantile 0.25 / 0.5 / 0.75 ('linear').
  const std::vector<double> v = {3.0, 1.0, 4.0, 1.5, 9.0, 2.6};
  const Summary s = summarize(v);
  BOOST_TEST(s.mean == 3.516666666666667, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.std == 2.891654658956817, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.q25 == 1.775, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.median == 2.8, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.q75 == 3.75, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s.min == 1.0);
  BOOST_TEST(s.max == 9.0);
  BOOST_TEST(sample_std({5.0}) == 0.0);
  BOOST_CHECK_THROW(mean({}), InvalidArgument);
  BOOST_CHECK_THROW(mean({1.0, std::nan("")}), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(mann_whitney_matches_scipy) {
  // scipy.stats.mannwhitneyu(x, y, alternative='less', method=...) (scipy 1.10.1).
  auto check = [](const std::vector<double>& x, const std::vector<double>& y, double u, double p, bool exact) {
    const MannWhitney r = mann_whitney_less(x, y);
    BOOST_TEST(r.u == u);
    BOOST_TEST(r.exact == exact);
    BOOST_TEST(r.p == p, boost::test_tools::tolerance(1e-12));
  };
  // No ties: exact (scipy method='exact').
  check({1.1, 2.3, 0.7, 4.2, 3.3}, {5.1, 6.2, 2.9, 7.7, 4.8, 8.0}, 2.0, 0.008658008658008658, true);
  check({97.5, 99.1, 101.2, 95.0, 102.3, 98.8, 100.1, 96.4, 103.0, 97.9},
        {150.2, 140.1, 160.3, 99.5, 155.0, 148.7, 162.1, 139.9, 151.2, 145.5}, 4.0, 6.495052934681418e-05, true);
  check({3, 1, 4, 1.5, 5, 9, 2.6}, {2.7, 1.8, 2.8, 1.9}, 18.0, 0.793939393939394, true);
  // Ties: normal approximation with tie and continuity correction (scipy method='asymptotic').
  check({1, 2, 2, 3, 3, 3, 4}, {2, 3, 4, 4, 5, 5}, 8.5, 0.03913121473857309, false);
  // Ten of each, fully separated: the smallest exact p, 1 / C(20, 10).
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) a.push_back(i), b.push_back(100 + i);
  BOOST_TEST(mann_whitney_less(a, b).p == 1.0 / 184756.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(mann_whitney_less(b, a).p == 1.0);
  BOOST_TEST(mann_whitney_less({1, 1}, {1, 1}).p == 1.0);
}

BOOST_AUTO_TEST_CASE(kmeans_recovers_separable_clusters) {
  Rng data_rng(7);
  const Eigen::Vector2d centre[3] = {{0, 0}, {10, 0}, {0, 10}};
  Eigen::MatrixXd X(2, 60);
  for (int i = 0; i < 60; ++i) X.col(i) = centre[i % 3] + 0.5 * Eigen::Vector2d(data_rng.normal(), data_rng.normal());
  Rng rng(1);
  const KMeansResult r = kmeans(X, 3, rng);
  for (int i = 3; i < 60; ++i) BOOST_TEST(r.label[std::size_t(i)] == r.label[std::size_t(i % 3)]);
  BOOST_TEST(r.label[0] != r.label[1]);
  BOOST_TEST(r.label[1] != r.label[2]);
  BOOST_TEST(r.label[0] != r.label[2]);
  Rng rng2(1);
  BOOST_TEST(kmeans(X, 3, rng2).label == r.label);  // a function of the seed
  Rng rng3(1);
  BOOST_CHECK_THROW(kmeans(X, 61, rng3), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(motion_file_round_trip_is_exact) {
  retarget::HumanMotion m;
  Rng rng(3);
  m.joi.resize(3, 6 * 5);
  m.neck.resize(3, 5);
  for (Eigen::Index i = 0; i < m.joi.size(); ++i) m.joi.data()[i] = rng.normal() / 3;
  for (Eigen::Index i = 0; i < m.neck.size(); ++i) m.neck.data()[i] = rng.normal() * 1e-7;
  m.frame_time = 1.0 / 120;
  m.tpose_dropped = true;
  m.source_frames = 6;
  m.max_pelvis_tilt = 0.1234567890123;
  m.facing << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  const std::string text = csv_table_text(motion_table(m, "synthetic"));
  const retarget::HumanMotion r = motion_from_table(parse_csv_table(text, "mem"), "mem");
  BOOST_TEST((r.joi.array() == m.joi.array()).all());
  BOOST_TEST((r.neck.array() == m.neck.array()).all());
  BOOST_TEST((r.facing.array() == m.facing.array()).all());
  BOOST_TEST(r.frame_time == m.frame_time);
  BOOST_TEST(r.max_pelvis_tilt == m.max_pelvis_tilt);
  BOOST_TEST(r.source_frames == 6);
  BOOST_TEST(r.tpose_dropped);
  BOOST_CHECK_THROW(parse_csv_table("id,a\nx,1,2\n", "mem"), ParseError);
  BOOST_CHECK_THROW(parse_csv_table("id,a\nx,nan\n", "mem"), ParseError);
  BOOST_CHECK_THROW(motion_from_table(parse_csv_table("id,a\nx,1\n", "mem"), "mem"), ParseError);
}

// The committed motion files hold exactly what the BVH preparation gives (so the main job's results
// do not depend on whether ../shared is there), and they read back on their own.
BOOST_AUTO_TEST_CASE(embedded_motions_equal_the_bvh_preparation) {
  for (const char* id : kIds) {
    const retarget::HumanMotion e = load_motion_file(embedded(id));
    BOOST_TEST(e.num_frames() > 50);
    if (!fs::exists(bvh(id))) {
      BOOST_TEST_MESSAGE("skipped: no " << bvh(id));
      continue;
    }
    const retarget::HumanMotion h = retarget::load_human_motion(bvh(id));
    BOOST_TEST_REQUIRE(h.num_frames() == e.num_frames());
    BOOST_TEST((h.joi.array() == e.joi.array()).all());
    BOOST_TEST((h.neck.array() == e.neck.array()).all());
    BOOST_TEST((h.facing.array() == e.facing.array()).all());
    BOOST_TEST(h.frame_time == e.frame_time);
    BOOST_TEST(h.max_pelvis_tilt == e.max_pelvis_tilt);
    BOOST_TEST(h.tpose_dropped == e.tpose_dropped);
    BOOST_TEST(h.source_frames == e.source_frames);
  }
}

BOOST_AUTO_TEST_CASE(design_mjcf_loads_and_keeps_the_kinematics) {
  const CsvTable t = load_csv_table(std::string(LEGO_SOURCE_DIR) + "/data/robots_screw.csv");
  for (Eigen::Index row : {Eigen::Index(0), t.values.rows() - 1}) {
    const design::DecodedDesign d = design::decode_screw(Eigen::VectorXd(t.values.row(row).transpose()));
    const double scale = base_to_neck_scale(d.model, 0.124);
    const std::string text = design_mjcf(d.model, t.ids[std::size_t(row)], scale);
    const fs::path path = fs::temp_directory_path() / ("lego_test_design_" + t.ids[std::size_t(row)] + ".xml");
    std::ofstream(path) << text;
    const io::Robot robot = io::load_mjcf(path.string());
    BOOST_TEST_REQUIRE(robot.model.num_joints() == d.n_tot);
    for (int j = 0; j < d.n_tot; ++j) {
      const auto& a = robot.model.joints()[std::size_t(j)];
      const auto& b = d.model.joints()[std::size_t(j)];
      BOOST_TEST(a.name == b.name);
      BOOST_TEST((a.axis - b.axis).norm() < 1e-12);
      BOOST_TEST((a.anchor - scale * b.anchor).norm() < 1e-12);
      BOOST_TEST(a.limited);
      BOOST_TEST(a.upper == b.upper, boost::test_tools::tolerance(1e-12));
    }
    // Base-to-neck distance: 124 mm.
    Eigen::Vector3d ls = Eigen::Vector3d::Zero(), rs = Eigen::Vector3d::Zero();
    for (const auto& f : d.model.frames()) {
      if (f.name == "l_shoulder") ls = scale * f.pose.p;
      if (f.name == "r_shoulder") rs = scale * f.pose.p;
    }
    BOOST_TEST((0.5 * (ls + rs)).norm() == 0.124, boost::test_tools::tolerance(1e-12));
#ifdef LEGO_HAVE_MUJOCO
    char error[1000] = "";
    mjModel* m = mj_loadXML(path.string().c_str(), nullptr, error, sizeof error);
    BOOST_TEST_REQUIRE(m != nullptr, "mj_loadXML: " << error);
    BOOST_TEST(m->njnt == d.n_tot);
    BOOST_TEST(m->nq == d.n_tot);
    mj_deleteModel(m);
#else
    BOOST_TEST_MESSAGE("MuJoCo not found: only lego's MJCF reader checked");
#endif
    fs::remove(path);
  }
}

// A small experiment (every method, short VOO, two runs, briefly trained models) gives bit-identical
// results for one and for two threads.
BOOST_AUTO_TEST_CASE(experiments_do_not_depend_on_the_thread_count) {
  const CsvTable s = load_csv_table(std::string(LEGO_SOURCE_DIR) + "/data/robots_screw.csv");
  const CsvTable d = load_csv_table(std::string(LEGO_SOURCE_DIR) + "/data/robots_dh.csv");
  LatentTrainOptions lt;
  lt.epochs = 5;
  lt.threads = 1;
  const LatentModels m1 = train_latent_models(s.values.transpose(), d.values.transpose(), lt);
  lt.threads = 2;
  const LatentModels m2 = train_latent_models(s.values.transpose(), d.values.transpose(), lt);
  BOOST_TEST((m1.screw_isoae.decoder.params().array() == m2.screw_isoae.decoder.params().array()).all());
  BOOST_TEST((m1.dh_isoae.decoder.params().array() == m2.dh_isoae.decoder.params().array()).all());

  retarget::HumanMotion wave = load_motion_file(embedded("141_16"));
  wave.joi = Eigen::Matrix3Xd(wave.joi.leftCols(6 * 8));
  wave.neck = Eigen::Matrix3Xd(wave.neck.leftCols(8));
  const std::vector<MotionSet> sets = {{"wave8", {wave}}, {"set", {wave, wave}}};
  ExperimentOptions o;
  o.runs = 2;
  o.voo.n_init = 4;
  o.voo.iterations = 4;
  std::vector<Method> methods(std::begin(all_methods), std::end(all_methods));
  o.threads = 1;
  const std::vector<Cell> a = run_experiments(m1, methods, sets, o);
  o.threads = 2;
  const std::vector<Cell> b = run_experiments(m1, methods, sets, o);
  BOOST_TEST_REQUIRE(a.size() == methods.size() * sets.size());
  for (std::size_t c = 0; c < a.size(); ++c)
    for (std::size_t r = 0; r < a[c].runs.size(); ++r) {
      BOOST_TEST(a[c].runs[r].seed == Rng::derive_seed(paper_master_seed, r));
      BOOST_TEST(a[c].runs[r].best_so_far.size() == 8);
      BOOST_TEST(a[c].runs[r].best == b[c].runs[r].best);
      BOOST_TEST((a[c].runs[r].best_so_far.array() == b[c].runs[r].best_so_far.array()).all());
      BOOST_TEST(std::isfinite(a[c].runs[r].best));
    }
  o.threads = 1;
  const std::vector<double> oa = oracle_samples(m1, Method::screw_isoae, sets[0], 6, 11, o);
  o.threads = 2;
  const std::vector<double> ob = oracle_samples(m1, Method::screw_isoae, sets[0], 6, 11, o);
  BOOST_TEST(oa == ob);
}
