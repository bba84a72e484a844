#define BOOST_TEST_MODULE cli
// The examples' shared command line (examples/cli.hpp) and progress reporter (examples/progress.hpp):
// parsing, the --help text, writing files, and what progress looks like on a terminal and in a pipe.
// The exit paths (--help, --version, misuse → 2) are run on every real program by check_cli.cmake.
#include <boost/test/unit_test.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../examples/cli.hpp"
#include "../examples/progress.hpp"

namespace fs = std::filesystem;
using lego_examples::Progress;
using lego_examples::cli::Parser;

namespace {

struct Argv {
  explicit Argv(std::vector<std::string> a) : args(std::move(a)) {
    for (auto& s : args) ptrs.push_back(s.data());
  }
  int argc() { return int(ptrs.size()); }
  char** argv() { return ptrs.data(); }
  std::vector<std::string> args;
  std::vector<char*> ptrs;
};

struct Options {
  std::string file, out = "results", mode = "paper";
  int threads = 2;
  double fps = 0;
  std::uint64_t seed = 7;
  bool quiet = false;
};

Parser make_parser(Options& o) {
  Parser p("prog", "Does things.");
  p.positional("FILE", o.file, "the input").required();
  p.out(o.out, "where results go");
  p.threads(o.threads);
  p.fps(o.fps, "the file's rate");
  p.seed(o.seed, "everything");
  p.choice("--mode", o.mode, {"paper", "exact"}, "the rule");
  p.quiet(o.quiet);
  return p;
}

std::string slurp(std::FILE* f) {
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += char(c);
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(parses_values_switches_positionals_and_equals_forms) {
  Options o;
  Parser p = make_parser(o);
  Argv a({"prog", "--threads", "1", "in.bvh", "--fps=30", "--quiet", "--mode", "exact", "--seed=12", "--out", "x/y"});
  p.parse(a.argc(), a.argv());
  BOOST_TEST(o.file == "in.bvh");
  BOOST_TEST(o.threads == 1);
  BOOST_TEST(o.fps == 30.0);
  BOOST_TEST(o.quiet);
  BOOST_TEST(o.mode == "exact");
  BOOST_TEST(o.seed == 12u);
  BOOST_TEST(o.out == "x/y");
  BOOST_TEST(p.given("--fps"));
  BOOST_TEST(!Parser("q", "").given("--fps"));
}

BOOST_AUTO_TEST_CASE(double_dash_ends_the_options) {
  Options o;
  Parser p = make_parser(o);
  Argv a({"prog", "--", "--weird-file-name"});
  p.parse(a.argc(), a.argv());
  BOOST_TEST(o.file == "--weird-file-name");
}

BOOST_AUTO_TEST_CASE(help_lists_every_option_with_its_meaning_and_default) {
  Options o;
  const std::string h = make_parser(o).help();
  BOOST_TEST(h.rfind("usage: prog FILE [options]\n\nDoes things.\n\n", 0) == 0);
  for (const char* needle :
       {"  FILE ", "the input (required)", "  --out DIR ", "(default: results)", "  --threads N ", "(default: 2)",
        "  --fps F ", "(default: the file's rate)", "  --seed S ", "(default: 7)", "  --mode paper|exact ", "(default: paper)",
        "  --quiet ", "  -h, --help ", "  --version "})
    BOOST_TEST(h.find(needle) != std::string::npos, "missing '" << needle << "' in\n" << h);
  // Columns are aligned: every description starts at the same offset.
  std::istringstream lines(h.substr(h.find("  FILE")));
  std::size_t column = 0;
  for (std::string line; std::getline(lines, line);) {
    const std::size_t c = line.find_first_not_of(' ', line.find("  ", 2));
    if (column == 0) column = c;
    BOOST_TEST(c == column, line);
  }
}

BOOST_AUTO_TEST_CASE(numeric_defaults_print_short) {
  double w = 1e-7, x = 0.5;
  Parser p("prog", "");
  p.value("--w", w, "W", "a weight", 0, 1);
  p.value("--x", x, "X", "a share", 0, 1);
  const std::string h = p.help();
  BOOST_TEST(h.find("(default: 1e-7)") != std::string::npos, h);
  BOOST_TEST(h.find("(default: 0.5)") != std::string::npos, h);
}

BOOST_AUTO_TEST_CASE(write_file_creates_parents_and_names_what_failed) {
  const fs::path root = fs::temp_directory_path() / "lego_test_cli_write";
  fs::remove_all(root);
  lego_examples::cli::write_file(root / "a" / "b" / "c.txt", "hello");
  std::ifstream in(root / "a" / "b" / "c.txt");
  std::string got;
  std::getline(in, got);
  BOOST_TEST(got == "hello");

  auto message = [](auto&& f) {
    try {
      f();
    } catch (const lego::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // A directory in the way of a file; a file in the way of a directory (and it stays as it was).
  fs::create_directories(root / "dir");
  BOOST_TEST(message([&] { lego_examples::cli::write_file(root / "dir", "x"); }).find("dir: cannot write: it is a directory") !=
             std::string::npos);
  BOOST_TEST(message([&] { lego_examples::cli::write_file(root / "a" / "b" / "c.txt" / "d.txt", "x"); })
                 .find("c.txt: cannot create the directory") != std::string::npos);
  BOOST_TEST(message([&] { lego_examples::cli::make_output_directory(root / "a" / "b" / "c.txt"); })
                 .find("c.txt: cannot create the directory") != std::string::npos);
  std::ifstream again(root / "a" / "b" / "c.txt");
  std::getline(again, got);
  BOOST_TEST(got == "hello");
  fs::remove_all(root);
}

BOOST_AUTO_TEST_CASE(progress_in_a_pipe_is_plain_lines) {
  std::FILE* f = std::tmpfile();
  {
    Progress p("prog", false, f);
    BOOST_TEST(!p.terminal());
    p.begin("work");
    p.update(0.5, "half");
    p.note("a note");
    p.end();
  }
  const std::string s = slurp(f);
  std::fclose(f);
  BOOST_TEST(s.find('\r') == std::string::npos, s);
  BOOST_TEST(s.find("prog: [") == 0, s);
  BOOST_TEST(s.find("] work 50%  half  - about ") != std::string::npos, s);
  BOOST_TEST(s.find("\nprog: a note\n") != std::string::npos, s);
  BOOST_TEST(s.find("] work done in ") != std::string::npos, s);
}

BOOST_AUTO_TEST_CASE(progress_on_a_terminal_rewrites_one_line) {
  std::FILE* f = std::tmpfile();
  {
    Progress p("prog", false, f);
    p.force_terminal(true);
    p.begin("work");
    p.update(0.25, "a");
    p.update(0.5, "b");
    p.note("kept");
    p.update(0.75, "c");
    p.end();
  }
  const std::string s = slurp(f);
  std::fclose(f);
  // Updates overwrite each other (carriage return, erase to the end of the line); notes and the
  // end of the stage are cleared first and stay; nothing is left drawn at the end.
  BOOST_TEST(s.find("\r") == 0, s);
  BOOST_TEST(s.find("work 25%  a") != std::string::npos, s);
  BOOST_TEST(s.find("\033[K\r\033[Kprog: kept\n") != std::string::npos, s);
  BOOST_TEST(s.find("work 75%  c") < s.find("work done in"), s);
  BOOST_TEST(s.find("work 50%  b") < s.find("kept"), s);
  BOOST_TEST(s.find('\n', s.find("work 25%")) > s.find("work 50%"), "updates are not separate lines:\n" << s);
  BOOST_TEST(s.back() == '\n');
}

BOOST_AUTO_TEST_CASE(quiet_progress_prints_only_warnings) {
  std::FILE* f = std::tmpfile();
  {
    Progress p("prog", true, f);
    p.begin("work");
    p.update(0.5, "x");
    p.note("n");
    p.warn("a failure");
    p.end();
  }
  BOOST_TEST(slurp(f) == "prog: a failure\n");
  std::fclose(f);
}

BOOST_AUTO_TEST_CASE(time_left_follows_the_plan) {
  Progress p("prog", true, stderr);
  p.plan({{"a", 1}, {"b", 3}});
  p.begin("a");
  BOOST_TEST(p.left() == "estimating time left");
  p.update(1.0, "");
  p.end();
  p.begin("b");
  p.update(0.0, "");
  // A quarter of the plan is done: past the 2 % threshold, so an estimate (3 × the elapsed time).
  const std::string left = p.left();
  BOOST_TEST(left.rfind("about ", 0) == 0, left);
  BOOST_TEST(Progress::duration(42) == "42 s");
  BOOST_TEST(Progress::duration(65) == "1 min 05 s");
  BOOST_TEST(Progress::duration(3725) == "1 h 02 min");
}
