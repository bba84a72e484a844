#pragma once
// Progress of a long program on stderr: elapsed time, the share done and an estimate of the time
// left. On a terminal it is one line rewritten in place; otherwise (a pipe, a CI log) plain lines,
// one per update, so logs stay readable. --quiet silences it.
//
//   Progress p("reproduce_paper", quiet);
//   p.plan({{"training", 2}, {"experiments", 96}, {"oracle", 2}});  // expected shares of the time
//   p.begin("experiments");
//   p.update(0.25, "run 40/160 ...");   // a quarter of this stage done
//   p.end();                            // "experiments done in 12.3 s"
//
// The estimate of the time left is that of the whole plan: elapsed × (1 − F) / F, F the planned
// share done (stages outside the plan count as their own whole). Nothing here changes a result.
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace lego_examples {

class Progress {
 public:
  // tty: rewrite one line in place (default: whether `out` is a terminal).
  Progress(std::string program, bool quiet, std::FILE* out = stderr)
      : program_(std::move(program)), quiet_(quiet), out_(out), tty_(isatty(fileno(out)) == 1) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() { clear_line(); }

  void force_terminal(bool tty) { tty_ = tty; }
  bool terminal() const { return tty_; }

  // The stages to come, with their expected shares of the total time (any positive weights).
  void plan(std::vector<std::pair<std::string, double>> stages) { plan_ = std::move(stages); }

  // Starts a stage.
  void begin(const std::string& stage) {
    stage_ = stage;
    stage_start_ = Clock::now();
    fraction_ = 0;
    if (!quiet_ && !tty_) line("[" + clock(seconds(start_)) + "] " + stage);
  }
  // fraction ∈ [0, 1] of the current stage is done; detail says what just finished.
  void update(double fraction, const std::string& detail) {
    fraction_ = std::clamp(fraction, 0.0, 1.0);
    if (quiet_) return;
    std::string text = "[" + clock(seconds(start_)) + "] " + stage_ + " " + std::to_string(int(100 * fraction_)) + "%";
    if (!detail.empty()) text += "  " + detail;
    text += "  - " + left();
    if (tty_) {
      std::fprintf(out_, "\r%s\033[K", text.substr(0, width()).c_str());
      std::fflush(out_);
      drawn_ = true;
    } else {
      line(text);
    }
  }
  // Ends the current stage: "[t] STAGE done in X s" (a permanent line).
  void end() {
    done_weight_ += weight(stage_);
    fraction_ = 0;
    if (!quiet_) line("[" + clock(seconds(start_)) + "] " + stage_ + " done in " + clock(seconds(stage_start_)));
    stage_.clear();
  }
  // A permanent line (it does not disturb the updating one on a terminal).
  void note(const std::string& text) {
    if (!quiet_) line(text);
  }

  // A permanent line that --quiet does not silence (a failure the user must see).
  void warn(const std::string& text) { line(text); }

  // "about 1 min 05 s left", or "estimating time left" while under 2 % is done.
  std::string left() const {
    double total = 0;
    for (const auto& s : plan_) total += s.second;
    double done = 0;
    if (total > 0 && weight(stage_) > 0) done = (done_weight_ + weight(stage_) * fraction_) / total;
    else done = fraction_, total = 0;  // a stage outside the plan: its own estimate
    const double t = total > 0 ? seconds(start_) : seconds(stage_start_);
    if (done < 0.02) return "estimating time left";
    return "about " + duration(t * (1 - done) / done) + " left";
  }

  // 42 → "42 s", 65 → "1 min 05 s", 3725 → "1 h 02 min".
  static std::string duration(double s) {
    char buf[32];
    const long t = long(s + 0.5);
    if (t < 60) std::snprintf(buf, sizeof buf, "%ld s", t);
    else if (t < 3600) std::snprintf(buf, sizeof buf, "%ld min %02ld s", t / 60, t % 60);
    else std::snprintf(buf, sizeof buf, "%ld h %02ld min", t / 3600, (t % 3600) / 60);
    return buf;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  static std::string clock(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%7.1f s", s);
    return buf;
  }
  double weight(const std::string& stage) const {
    for (const auto& s : plan_)
      if (s.first == stage) return s.second;
    return 0;
  }
  void clear_line() {
    if (drawn_) std::fprintf(out_, "\r\033[K");
    drawn_ = false;
  }
  void line(const std::string& text) {
    clear_line();
    std::fprintf(out_, "%s: %s\n", program_.c_str(), text.c_str());
    std::fflush(out_);
  }
  // The terminal's width (the updating line must not wrap), 100 when unknown.
  std::size_t width() const {
    winsize ws{};
    return ioctl(fileno(out_), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1 ? std::size_t(ws.ws_col - 1) : 100;
  }

  std::string program_;
  bool quiet_;
  std::FILE* out_;
  bool tty_;
  bool drawn_ = false;
  std::vector<std::pair<std::string, double>> plan_;
  std::string stage_;
  double done_weight_ = 0, fraction_ = 0;
  Clock::time_point start_ = Clock::now(), stage_start_ = Clock::now();
};

}  // namespace lego_examples
