#define BOOST_TEST_MODULE inspect_model
#include <boost/test/unit_test.hpp>

// examples/inspect_model --csv on every robot of the shared data against MuJoCo 2.2.2's own table
// (reference/mujoco/<id>.csv): same header, the same rows in the same order (a ball or free joint is
// one row, as the file declares it), same bodies and types, axes and anchors to 1e-9, same limits (one
// documented exception, see docs/formats.md). Also checks the usage and error exits.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string data_dir = LEGO_SHARED_DATA_DIR;
const std::string binary = std::string(LEGO_BINARY_DIR) + "/examples/inspect_model";

// Runs a command and returns its standard output and exit status.
std::string run(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  status = pclose(pipe);
  return out;
}

std::vector<std::vector<std::string>> rows(std::istream& in) {
  std::vector<std::vector<std::string>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    if (line.back() == ',') f.push_back("");
    out.push_back(f);
  }
  return out;
}

bool ready() {
  if (!std::filesystem::exists(data_dir + "/ROBOTS.tsv")) {
    std::cout << "SKIP: no shared data at " << data_dir << "\n";
    return false;
  }
  if (!std::filesystem::exists(binary)) {
    std::cout << "SKIP: " << binary << " not built (LEGO_BUILD_EXAMPLES=OFF?)\n";
    return false;
  }
  return true;
}

}  // namespace

BOOST_AUTO_TEST_CASE(csv_matches_mujoco_tables_for_every_robot) {
  if (!ready()) {
    BOOST_TEST(true);
    return;
  }
  std::ifstream tsv(data_dir + "/ROBOTS.tsv");
  std::string line;
  int robots = 0;
  while (std::getline(tsv, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::string id = line.substr(0, line.find('\t'));
    std::string file = line.substr(line.find('\t') + 1);
    while (!file.empty() && (file.back() == '\r' || file.back() == ' ')) file.pop_back();
    BOOST_TEST_CONTEXT("robot " << id) {
      ++robots;
      int status = -1;
      std::istringstream out(run("'" + binary + "' '" + data_dir + "/robots/" + id + "/" + file + "' --csv", status));
      BOOST_TEST_REQUIRE(status == 0);
      std::ifstream ref_file(data_dir + "/reference/mujoco/" + id + ".csv");
      const auto mine = rows(out);
      const auto ref = rows(ref_file);
      BOOST_TEST_REQUIRE(!mine.empty());
      BOOST_TEST(mine[0] == ref[0]);  // the header, exactly
      BOOST_TEST_REQUIRE(mine.size() == ref.size());
      for (std::size_t r = 1; r < ref.size(); ++r) {
        const auto& x = ref[r];
        const auto& y = mine[r];
        BOOST_TEST_REQUIRE(y.size() == 12u);
        BOOST_TEST_CONTEXT("joint '" << x[0] << "' (row " << r << ")") {
          BOOST_TEST(y[0] == x[0]);
          BOOST_TEST(y[1] == x[1]);
          BOOST_TEST(y[2] == x[2]);
          for (int c = 3; c < 9; ++c) BOOST_TEST(std::abs(std::stod(y[c]) - std::stod(x[c])) < 1e-9);
          const bool documented = id == "jaxon" && x[0] == "RANGE_JOINT";
          // Unlimited joints print the range the file writes, as MuJoCo's tables do.
          for (int c = documented ? 10 : 9; c < 12; ++c) BOOST_TEST(std::abs(std::stod(y[c]) - std::stod(x[c])) < 1e-9);
        }
      }
    }
  }
  BOOST_TEST(robots == 29);
}

BOOST_AUTO_TEST_CASE(usage_and_errors_exit_non_zero) {
  if (!ready()) {
    BOOST_TEST(true);
    return;
  }
  int status = 0;
  run("'" + binary + "' 2>/dev/null", status);
  BOOST_TEST(status != 0);
  const std::string bad = std::string(LEGO_SOURCE_DIR) + "/tests/data/bad/urdf_cycle.urdf";
  run("'" + binary + "' '" + bad + "' 2>/dev/null", status);
  BOOST_TEST(status != 0);
}
