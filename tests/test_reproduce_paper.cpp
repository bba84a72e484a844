#define BOOST_TEST_MODULE reproduce_paper
// The main job end to end: `reproduce_paper --quick` into a temporary directory, then every output
// file exists and parses — table1.csv's columns and rows, the SVGs with lego's XML reader, the
// MJCFs with lego's MJCF reader and with MuJoCo when present, the HTML viewers' structure — and
// `--export-motions` regenerates the committed data/motions/*_joi.csv byte for byte (when the BVH
// files of the shared data are there).
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lego/io/mjcf.hpp"
#include "lego/io/xml.hpp"
#include "lego/core/number.hpp"

#ifdef LEGO_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace fs = std::filesystem;
using namespace lego;

namespace {
const std::string kExe = std::string(LEGO_BINARY_DIR) + "/examples/reproduce_paper";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
// The fields of every line of a CSV text (no quoting: the program writes none).
std::vector<std::vector<std::string>> csv_rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> fields;
    std::istringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}
}  // namespace

BOOST_AUTO_TEST_CASE(quick_run_writes_every_output) {
  const fs::path work = fresh_dir("lego_reproduce_paper_quick"), out = work / "fresh" / "results";  // made by the program
  const std::string cmd = "\"" + kExe + "\" --quick --threads 2 --out \"" + out.string() + "\" 2> \"" +
                          (work / "stderr.txt").string() + "\"";
  BOOST_TEST_REQUIRE(std::system(cmd.c_str()) == 0, "failed: " << cmd << "\n" << slurp(work / "stderr.txt"));
  BOOST_TEST(slurp(work / "stderr.txt").find("motions from") != std::string::npos);

  // table1.csv: the columns, 6 methods × 4 motions, every row as wide as the header, numeric means.
  const std::string csv = slurp(out / "table1.csv");
  const std::vector<std::vector<std::string>> rows = csv_rows(csv);
  BOOST_TEST_REQUIRE(rows.size() == 25u);
  const std::vector<std::string> first = {"method", "motion", "mean", "std", "p_vs_ours"};
  BOOST_TEST_REQUIRE(rows[0].size() >= first.size());
  BOOST_TEST(std::vector<std::string>(rows[0].begin(), rows[0].begin() + 5) == first);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    BOOST_TEST_REQUIRE(rows[r].size() == rows[0].size(), "row " << r);
    double mean = 0;
    BOOST_TEST(!lego::parse_finite_double(rows[r][2], mean), "row " << r << " mean '" << rows[r][2] << "'");
    BOOST_TEST(mean > 0);
  }
  for (const char* m : {"baseline", "dh_isoae", "screw_isoae", "screw_ae", "screw_isoae_3d", "lego_plus"})
    for (const char* mo : {"wave", "dance", "swim", "set"})
      BOOST_TEST(csv.find(std::string("\n") + m + "," + mo + ",") != std::string::npos, m << " " << mo);

  // runs.csv: one row per run (--quick: 1 per cell), its best and the best-so-far after each of the
  // 46 evaluations, non-increasing and ending at the best.
  const std::vector<std::vector<std::string>> runs = csv_rows(slurp(out / "runs.csv"));
  BOOST_TEST_REQUIRE(runs.size() == 25u);
  BOOST_TEST_REQUIRE(runs[0].size() == 5u + 46u);
  for (std::size_t r = 1; r < runs.size(); ++r) {
    BOOST_TEST_REQUIRE(runs[r].size() == runs[0].size(), "run row " << r);
    double best = 0, previous = std::numeric_limits<double>::infinity(), v = 0;
    BOOST_TEST_REQUIRE(!lego::parse_finite_double(runs[r][4], best));
    for (std::size_t i = 5; i < runs[r].size(); ++i) {
      BOOST_TEST_REQUIRE(!lego::parse_finite_double(runs[r][i], v), "run row " << r << " column " << i);
      BOOST_TEST(v <= previous);
      previous = v;
    }
    BOOST_TEST(v == best);
  }
  // best_designs.csv: every run's best design scored again with self-collision checked: the same J
  // (checking changes nothing without --feasibility), its N_tot and a percentage of frames in collision.
  const std::vector<std::vector<std::string>> designs = csv_rows(slurp(out / "best_designs.csv"));
  BOOST_TEST_REQUIRE(designs.size() == runs.size());
  BOOST_TEST(designs[0] == (std::vector<std::string>{"method", "motion", "run", "J", "pa_mpjpe_sum_mm", "n_tot", "collision_percent",
                                                     "min_clearance_base_to_neck", "peak_torque_Nm", "peak_torque_ratio"}),
             boost::test_tools::per_element());
  for (std::size_t r = 1; r < designs.size(); ++r) {
    BOOST_TEST_REQUIRE(designs[r].size() == 10u, "design row " << r);
    BOOST_TEST((std::vector<std::string>(designs[r].begin(), designs[r].begin() + 3) ==
                std::vector<std::string>(runs[r].begin(), runs[r].begin() + 3)));
    BOOST_TEST(designs[r][3] == runs[r][4], "row " << r << ": J " << designs[r][3] << " against the run's best " << runs[r][4]);
    double percent = -1;
    BOOST_TEST_REQUIRE(!lego::parse_finite_double(designs[r][6], percent));
    BOOST_TEST((percent >= 0 && percent <= 400));  // the set sums three motions' percentages
    double ratio = -1;  // against the dataset's torque budgets, which reproduce_paper always loads
    BOOST_TEST_REQUIRE(!lego::parse_finite_double(designs[r][9], ratio));
    BOOST_TEST(ratio > 0);
  }

  for (const char* f : {"table1.md", "report.md"}) BOOST_TEST(slurp(out / f).find("| method |") != std::string::npos, f);
  for (const char* f : {"convergence_dance.svg", "latent_map.svg"}) {
    const io::xml::Document doc = io::xml::load((out / f).string());
    BOOST_TEST(std::string(doc.root().name()) == "svg", f);
  }
  for (const char* mo : {"wave", "dance", "swim", "set"}) {
    const fs::path xml = out / (std::string("best_") + mo + ".xml");
    const io::Robot r = io::load_mjcf(xml.string());
    BOOST_TEST(r.model.num_joints() >= 0);
    BOOST_TEST(r.model.num_frames() >= r.model.num_joints() + 1);  // base + one body per joint
#ifdef LEGO_HAVE_MUJOCO
    char error[1000] = "";
    mjModel* m = mj_loadXML(xml.string().c_str(), nullptr, error, sizeof error);
    BOOST_TEST_REQUIRE(m != nullptr, "mj_loadXML " << xml << ": " << error);
    BOOST_TEST(m->njnt == r.model.num_joints());
    BOOST_TEST(m->nsite == 6);
    mj_deleteModel(m);
#endif
    const std::string html = slurp(out / (std::string("best_") + mo + ".html"));
    BOOST_TEST(html.rfind("<!DOCTYPE html>", 0) == 0);
    BOOST_TEST(html.find("</html>") != std::string::npos);
    BOOST_TEST(html.find("const FPS=") != std::string::npos);
  }
  fs::remove_all(out);
}

BOOST_AUTO_TEST_CASE(embedded_motion_files_are_current) {
  const std::string shared = LEGO_SHARED_DATA_DIR;
  if (!fs::exists(shared + "/motions/18_15.bvh")) {
    BOOST_TEST_MESSAGE("skipped: no BVH files in " << shared << "/motions");
    return;
  }
  const fs::path out = fresh_dir("lego_reproduce_paper_motions");
  const std::string cmd = "\"" + kExe + "\" --export-motions \"" + out.string() + "\"";
  BOOST_TEST_REQUIRE(std::system(cmd.c_str()) == 0);
  for (const char* id : {"141_16", "18_15", "79_02"}) {
    const std::string name = std::string(id) + "_joi.csv";
    BOOST_TEST(slurp(out / name) == slurp(fs::path(LEGO_SOURCE_DIR) / "data" / "motions" / name),
               name << " differs from the BVH preparation: regenerate with reproduce_paper --export-motions data/motions");
  }
  fs::remove_all(out);
}
