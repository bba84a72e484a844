#pragma once
// The command line every example shares (docs/cli.md is generated from their --help):
//  - options are declared once, with their meaning and default, and --help is made from them:
//    a usage line, what the program does, one line per option; exit 0;
//  - --version prints the project version (CMake's PROJECT_VERSION); exit 0;
//  - '--name value' and '--name=value'; '--' ends the options; positionals fill in order;
//  - misuse (unknown option, missing or bad value, missing required option) prints
//    "PROGRAM: message", the usage line and a pointer to --help on stderr; exit 2;
//  - the options every program may have mean the same everywhere: --out DIR, --threads N,
//    --seed S, --fps F, --quiet (Parser::out, threads, seed, fps, quiet).
// Numbers are parsed with std::from_chars (the same in every locale). Also here: write_file, which
// creates the parent directories and says why a write failed.
//
//   lego_examples::cli::Parser p("train_latent", "Trains the paper's autoencoder on a feature CSV.");
//   p.value("--epochs", o.epochs, "N", "training epochs", 0, 1000000);
//   p.out(o.out, "where model.txt and losses.csv go").required();
//   p.parse(argc, argv);
#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"
#include "lego/io/write_file.hpp"

#ifndef LEGO_VERSION
#define LEGO_VERSION "unknown"
#endif

namespace lego_examples::cli {

class Parser;

// One declared option (or positional argument).
struct Option {
  std::string name;       // "--fps", or the metavariable of a positional ("FILE")
  std::string metavar;    // "F" (empty: a switch)
  std::string help;       // what it means
  std::string default_text;  // printed as "(default: …)"; empty: none
  bool positional = false, is_required = false, seen = false;
  std::function<void(const Parser&, const std::string&)> set;  // parses and stores the value ("" for a switch)

  // Builder calls on a declared option.
  Option& required() { is_required = true; return *this; }
  Option& defaults(std::string text) { default_text = std::move(text); return *this; }
};

class Parser {
 public:
  // program: the name messages start with; about: one or two sentences on what the program does.
  // synopsis: the usage line after "usage: PROGRAM " (default: made from the options).
  Parser(std::string program, std::string about, std::string synopsis = "")
      : program_(std::move(program)), about_(std::move(about)), synopsis_(std::move(synopsis)) {}

  // A switch: present → target = true.
  Option& flag(const std::string& name, bool& target, std::string help) {
    return add(name, "", std::move(help), "", [&target](const Parser&, const std::string&) { target = true; });
  }
  // A text value.
  Option& value(const std::string& name, std::string& target, std::string metavar, std::string help) {
    return add(name, std::move(metavar), std::move(help), target, [&target](const Parser&, const std::string& v) { target = v; });
  }
  // An integer in [lo, hi].
  template <class Int, class = std::enable_if_t<std::is_integral_v<Int>>>
  Option& value(const std::string& name, Int& target, std::string metavar, std::string help, long long lo, long long hi) {
    return add(name, std::move(metavar), std::move(help), std::to_string(target),
               [name, &target, lo, hi](const Parser& p, const std::string& v) { target = Int(p.parse_int(name, v, lo, hi)); });
  }
  // A finite number in [lo, hi] (hi may be +infinity).
  Option& value(const std::string& name, double& target, std::string metavar, std::string help, double lo, double hi) {
    return add(name, std::move(metavar), std::move(help), short_number(target),
               [name, &target, lo, hi](const Parser& p, const std::string& v) { target = p.parse_double(name, v, lo, hi); });
  }
  // One of `choices`.
  Option& choice(const std::string& name, std::string& target, std::vector<std::string> choices, std::string help) {
    std::string meta;
    for (const auto& c : choices) meta += (meta.empty() ? "" : "|") + c;
    return add(name, meta, std::move(help), target, [name, &target, choices](const Parser& p, const std::string& v) {
      if (std::find(choices.begin(), choices.end(), v) == choices.end()) p.fail(name + " expects " + join(choices, ", ") + "; got '" + v + "'");
      target = v;
    });
  }
  // An option that may repeat: on_value(value) for every occurrence, in command-line order.
  Option& each(const std::string& name, std::string metavar, std::string help, std::function<void(const std::string&)> on_value) {
    return add(name, std::move(metavar), std::move(help), "", [on_value](const Parser&, const std::string& v) { on_value(v); });
  }
  // A positional argument (in declaration order).
  Option& positional(std::string metavar, std::string& target, std::string help) {
    Option& o = add(metavar, "", std::move(help), "", [&target](const Parser&, const std::string& v) { target = v; });
    o.positional = true;
    return o;
  }

  // The options with one meaning in every program.
  Option& out(std::string& dir, const std::string& what) {
    return value("--out", dir, "DIR", what + "; created with its parents when missing");
  }
  Option& threads(int& n) {
    return value("--threads", n, "N", "worker threads; every result is the same for any N", 1, 256);
  }
  Option& seed(std::uint64_t& s, const std::string& what) {
    return value("--seed", s, "S", "the random seed of " + what, 0, (1ll << 62));
  }
  Option& fps(double& f, const std::string& default_text) {
    return value("--fps", f, "F", "resample the motion to F frames per second", 1e-3, 1e4).defaults(default_text);
  }
  Option& quiet(bool& q) { return flag("--quiet", q, "no progress on stderr (errors are still printed)"); }

  // Parses argv into the declared targets; exits 0 after --help / --version, 2 on misuse.
  void parse(int argc, char** argv) {
    std::size_t next_positional = 0;
    bool options_done = false;
    for (int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      if (!options_done && a == "--") {
        options_done = true;
        continue;
      }
      if (options_done || a.size() < 2 || a[0] != '-') {
        Option* p = nullptr;
        for (std::size_t k = 0, seen = 0; k < options_.size(); ++k)
          if (options_[k].positional && seen++ == next_positional) p = &options_[k];
        if (!p) fail("unexpected argument '" + a + "'");
        ++next_positional;
        p->seen = true;
        p->set(*this, a);
        continue;
      }
      if (a == "-h" || a == "--help") {
        std::cout << help();
        std::exit(0);
      }
      if (a == "--version") {
        std::cout << program_ << " (lego) " << LEGO_VERSION << "\n";
        std::exit(0);
      }
      std::string v;
      bool has_value = false;
      if (const std::size_t eq = a.find('='); eq != std::string::npos) {
        v = a.substr(eq + 1);
        a = a.substr(0, eq);
        has_value = true;
      }
      Option* o = find(a);
      if (!o) fail("unknown option '" + a + "'" + suggestion(a));
      if (o->metavar.empty()) {
        if (has_value) fail(a + " takes no value");
      } else if (!has_value) {
        if (i + 1 >= argc) fail("missing value after " + a + " (expected " + o->metavar + ")");
        v = argv[++i];
      }
      o->seen = true;
      o->set(*this, v);
    }
    for (const Option& o : options_)
      if (o.is_required && !o.seen) fail((o.positional ? o.name : o.name + " " + o.metavar) + " is required");
  }

  // Whether the option (or positional) was given on the command line.
  bool given(const std::string& name) const {
    for (const Option& o : options_)
      if (o.name == name) return o.seen;
    return false;
  }

  // "PROGRAM: message", the usage line and the --help pointer on stderr; exit 2.
  [[noreturn]] void fail(const std::string& message) const {
    std::cerr << program_ << ": " << message << "\n" << usage() << "Run '" << program_ << " --help' for every option.\n";
    std::exit(2);
  }

  std::string usage() const { return "usage: " + program_ + " " + synopsis() + "\n"; }

  // The --help text: usage, about, then one line per option.
  std::string help() const {
    std::vector<std::pair<std::string, std::string>> rows;
    for (const Option& o : options_) {
      std::string left = o.positional ? o.name : o.name + (o.metavar.empty() ? "" : " " + o.metavar);
      std::string right = o.help;
      if (o.is_required) right += " (required)";
      else if (!o.default_text.empty()) right += " (default: " + o.default_text + ")";
      rows.emplace_back(std::move(left), std::move(right));
    }
    rows.emplace_back("-h, --help", "print this help and exit");
    rows.emplace_back("--version", "print the version and exit");
    std::size_t width = 0;
    for (const auto& r : rows) width = std::max(width, r.first.size());
    width = std::min<std::size_t>(width, 26);
    std::string text = usage() + "\n" + about_ + "\n\n";
    const std::string indent(width + 4, ' ');
    for (const auto& [left, right] : rows) {
      text += "  " + left;
      text += left.size() <= width ? std::string(width - left.size() + 2, ' ') : "\n" + indent;
      text += wrap(right, indent) + "\n";
    }
    return text;
  }

  // `text` as a decimal integer in [lo, hi], or fail() naming `what`.
  long long parse_int(const std::string& what, const std::string& text, long long lo, long long hi) const {
    long long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
      fail(what + " expects an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text + "'");
    return v;
  }
  // `text` as a finite number in [lo, hi] (lego::parse_finite_double), or fail() naming `what`.
  double parse_double(const std::string& what, const std::string& text, double lo, double hi) const {
    double v = 0;
    if (const char* why = lego::parse_finite_double(text, v)) fail(what + ": " + why + ", got '" + text + "'");
    if (v < lo || v > hi) {
      const std::string range = std::isinf(hi) ? "≥ " + lego::format_number(lo)
                                               : "in [" + lego::format_number(lo) + ", " + lego::format_number(hi) + "]";
      fail(what + " expects a number " + range + ", got '" + text + "'");
    }
    return v;
  }

 private:
  Option& add(const std::string& name, std::string metavar, std::string help, std::string default_text,
              std::function<void(const Parser&, const std::string&)> set) {
    Option o;
    o.name = name;
    o.metavar = std::move(metavar);
    o.help = std::move(help);
    o.default_text = std::move(default_text);
    o.set = std::move(set);
    options_.push_back(std::move(o));
    return options_.back();  // a deque: references stay valid as options are added
  }
  Option* find(const std::string& name) {
    for (Option& o : options_)
      if (!o.positional && o.name == name) return &o;
    return nullptr;
  }
  std::string synopsis() const {
    if (!synopsis_.empty()) return synopsis_;
    std::string s;
    for (const Option& o : options_)
      if (o.is_required || o.positional) {
        const std::string item = o.positional ? o.name : o.name + (o.metavar.empty() ? "" : " " + o.metavar);
        s += (o.is_required ? item : "[" + item + "]") + " ";
      }
    return s + "[options]";
  }
  // " (did you mean --x?)" for the declared option closest in edit distance, when close.
  std::string suggestion(const std::string& name) const {
    std::size_t best = 3;
    std::string pick;
    for (const Option& o : options_)
      if (!o.positional)
        if (const std::size_t d = edit_distance(name, o.name); d < best) best = d, pick = o.name;
    return pick.empty() ? "" : " (did you mean " + pick + "?)";
  }
  static std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diagonal = up;
      }
    }
    return row[b.size()];
  }
  // `text` broken at spaces so that no line passes column 100, continuation lines after `indent`.
  static std::string wrap(const std::string& text, const std::string& indent) {
    const std::size_t room = std::max<std::size_t>(40, 100 - indent.size());
    std::string out, line;
    std::size_t at = 0;
    while (at < text.size()) {
      std::size_t end = text.find(' ', at);
      if (end == std::string::npos) end = text.size();
      const std::string word = text.substr(at, end - at);
      if (!line.empty() && line.size() + 1 + word.size() > room) out += line + "\n" + indent, line.clear();
      line += (line.empty() ? "" : " ") + word;
      at = end + 1;
    }
    return out + line;
  }
  // 1e-07 → "1e-7", 0.5 → "0.5": the shortest text of a default (%.6g).
  static std::string short_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    std::string s = buf;
    for (const char* z : {"e-0", "e+0"})
      if (const std::size_t at = s.find(z); at != std::string::npos) s.erase(at + 2, 1);
    if (const std::size_t at = s.find("e+"); at != std::string::npos) s.erase(at + 1, 1);
    return s;
  }
  static std::string join(const std::vector<std::string>& v, const std::string& sep) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
    return s;
  }

  std::string program_, about_, synopsis_;
  std::deque<Option> options_;
};

// The output directory and the file writer of the library (io/write_file.hpp): they create the
// parent directories and say why a write failed.
using lego::io::make_output_directory;
using lego::io::write_file;

}  // namespace lego_examples::cli
