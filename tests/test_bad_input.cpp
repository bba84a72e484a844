#define BOOST_TEST_MODULE bad_input
#include <boost/test/unit_test.hpp>

// Every malformed file under tests/data/bad/ must raise a lego::ParseError naming that file and a
// line > 0 — never a crash, a hang, another exception or a silent default. Dispatch by extension:
// .bvh → io::load_bvh, anything else → io::load_robot (XML, MJCF or URDF by root element).
// An optional sidecar <file>.expect pins the outcome: "line N", "says TEXT" (a substring of the
// message), "file NAME" (when the error belongs to another file, e.g. a broken included file).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lego/io/bvh.hpp"
#include "lego/io/load_robot.hpp"

namespace fs = std::filesystem;

namespace {
struct Expectation {
  std::size_t line = 0;
  std::string says, file;
};

Expectation read_expectation(const fs::path& p) {
  Expectation e;
  std::ifstream in(p.string() + ".expect");
  std::string row;
  while (std::getline(in, row)) {
    if (row.rfind("line ", 0) == 0) e.line = std::stoul(row.substr(5));
    else if (row.rfind("says ", 0) == 0) e.says = row.substr(5);
    else if (row.rfind("file ", 0) == 0) e.file = row.substr(5);
  }
  return e;
}
}  // namespace

BOOST_AUTO_TEST_CASE(every_bad_file_is_a_parse_error_with_a_location) {
  const fs::path dir = fs::path(LEGO_SOURCE_DIR) / "tests" / "data" / "bad";
  BOOST_TEST_REQUIRE(fs::is_directory(dir));
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() != ".expect") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  BOOST_TEST(files.size() >= 40u);
  std::size_t model_files = 0, motion_files = 0;
  for (const fs::path& p : files) {
    BOOST_TEST_CONTEXT(p.filename().string()) {
      const bool bvh = p.extension() == ".bvh";
      (bvh ? motion_files : model_files) += 1;
      bool raised = false;
      try {
        if (bvh) lego::io::load_bvh(p.string());
        else lego::io::load_robot(p.string());
      } catch (const lego::ParseError& e) {
        raised = true;
        const Expectation x = read_expectation(p);
        const fs::path expected_file = x.file.empty() ? p : dir / x.file;
        BOOST_TEST(fs::path(e.file()).lexically_normal() == expected_file.lexically_normal(), e.what());
        BOOST_TEST(e.line() > 0u, e.what());
        if (x.line) BOOST_TEST(e.line() == x.line, e.what());
        if (!x.says.empty()) BOOST_TEST(e.message().find(x.says) != std::string::npos, e.what());
        BOOST_TEST_MESSAGE(p.filename().string() << " -> " << e.what());
      } catch (const std::exception& e) {
        BOOST_ERROR("not a ParseError: " << e.what());
        raised = true;
      }
      BOOST_TEST(raised, "no error raised: a silent default");
    }
  }
  BOOST_TEST(model_files >= 30u);
  BOOST_TEST_MESSAGE(model_files << " model files, " << motion_files << " motion files");
}
