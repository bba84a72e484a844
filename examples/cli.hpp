#pragma once
// The command-line conventions every example follows: flags are '--name' optionally followed by one
// value; '--help' / '-h' prints the usage on stdout and exits 0; a bad argument prints
// "PROGRAM: message" and the usage on stderr and exits 2. Numbers are parsed with std::from_chars
// (the same in every locale).
//
//   lego_examples::cli::Arguments args(argc, argv, "train_latent", kUsage);
//   while (args.next()) {
//     if (args.flag() == "--quick") quick = true;                 // a switch: no value
//     else if (args.flag() == "--out") out = args.value();        // "missing value after --out"
//     else if (args.flag() == "--epochs") epochs = int(args.int_value(0, 1000000));
//     else args.unknown();
//   }
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <system_error>
#include <utility>

#include "lego/core/number.hpp"

namespace lego_examples::cli {

class Arguments {
 public:
  // program: the name the messages start with; usage: printed after every message and by --help.
  Arguments(int argc, char** argv, std::string program, std::string usage)
      : argc_(argc), argv_(argv), program_(std::move(program)), usage_(std::move(usage)) {}

  // Advances to the next flag (false after the last one); --help / -h print the usage and exit 0.
  bool next() {
    if (++i_ >= argc_) return false;
    flag_ = argv_[i_];
    if (flag_ == "--help" || flag_ == "-h") {
      std::cout << usage_;
      std::exit(0);
    }
    return true;
  }
  // The current flag.
  const std::string& flag() const { return flag_; }
  // The argument after the current flag (consumed), or exit 2 with "missing value after FLAG".
  std::string value() {
    if (i_ + 1 >= argc_) bad_argument("missing value after " + flag_);
    return argv_[++i_];
  }
  // value() as an integer in [lo, hi], or exit 2 saying the range.
  long long int_value(long long lo, long long hi) { return parse_int(flag_, value(), lo, hi); }
  // value() as a finite number in [lo, hi] (hi may be +infinity), or exit 2 saying the range.
  double double_value(double lo, double hi) { return parse_double(flag_, value(), lo, hi); }
  // Exit 2 with "unknown argument 'FLAG'".
  [[noreturn]] void unknown() const { bad_argument("unknown argument '" + flag_ + "'"); }

  // Prints "PROGRAM: message" and the usage on stderr, exits 2.
  [[noreturn]] void bad_argument(const std::string& message) const {
    std::cerr << program_ << ": " << message << "\n" << usage_;
    std::exit(2);
  }
  // `text` as a decimal integer in [lo, hi], or bad_argument() naming `flag`.
  long long parse_int(const std::string& flag, const std::string& text, long long lo, long long hi) const {
    long long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
      bad_argument(flag + " expects an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text + "'");
    return v;
  }
  // `text` as a finite number in [lo, hi] (lego::parse_finite_double), or bad_argument() naming `flag`.
  double parse_double(const std::string& flag, const std::string& text, double lo, double hi) const {
    double v = 0;
    if (const char* why = lego::parse_finite_double(text, v)) bad_argument(flag + ": " + why + ", got '" + text + "'");
    if (v < lo || v > hi) {
      const std::string range = std::isinf(hi) ? "≥ " + lego::format_number(lo)
                                               : "in [" + lego::format_number(lo) + ", " + lego::format_number(hi) + "]";
      bad_argument(flag + " expects a number " + range + ", got '" + text + "'");
    }
    return v;
  }

 private:
  int argc_;
  char** argv_;
  std::string program_, usage_;
  int i_ = 0;
  std::string flag_;
};

}  // namespace lego_examples::cli
