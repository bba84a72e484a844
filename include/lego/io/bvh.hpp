#pragma once
// BVH (Biovision Hierarchy) motion files → skeleton + per-frame channel values, read in one pass
// over the text with no per-token allocation. Forward kinematics of the skeleton: io/bvh_fk.hpp.
// Format and conventions: docs/formats.md, section BVH.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"
#include "lego/core/types.hpp"

namespace lego::io {

// One motion channel; the axis is int(c) % 3 (x, y, z), rotations are the last three.
enum class BvhChannel : std::uint8_t { x_position, y_position, z_position, x_rotation, y_rotation, z_rotation };

// The axis (0 = x, 1 = y, 2 = z) a channel moves along or about.
constexpr int axis_of(BvhChannel c) noexcept { return int(c) % 3; }
// Whether a channel is a rotation (degrees) rather than a position (file units).
constexpr bool is_rotation(BvhChannel c) noexcept { return int(c) >= 3; }
// The channel's name as BVH spells it ("Zrotation").
inline const char* channel_name(BvhChannel c) noexcept {
  static const char* const names[] = {"Xposition", "Yposition", "Zposition",
                                      "Xrotation", "Yrotation", "Zrotation"};
  return names[int(c)];
}

// A ROOT, JOINT or End Site of the hierarchy.
template <class Scalar>
struct BvhJointTpl {
  // End Sites have no name in BVH; lego names them "<parent name>_end" (as Blender's importer).
  std::string name;
  // Index of the parent joint, -1 for a ROOT; parents precede their children.
  int parent = -1;
  // Translation from the parent's frame to this joint's frame, file units.
  Vector3<Scalar> offset = Vector3<Scalar>::Zero();
  // Channels in file order; rotations compose in this order (intrinsic, R = R_c1 · R_c2 · R_c3).
  std::vector<BvhChannel> channels;
  // Column of this joint's first channel in a frame row.
  std::size_t first_channel = 0;
  bool end_site = false;
};

// A parsed BVH file: the skeleton (joints in depth-first file order) and its motion.
template <class Scalar>
struct BvhMotionTpl {
  using Frames = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  std::vector<BvhJointTpl<Scalar>> joints;
  // Sum of every joint's channel count (the length of one frame row).
  std::size_t num_channels = 0;
  // Seconds per frame (> 0).
  Scalar frame_time = 0;
  // Channel values, one row per frame (contiguous, row-major): positions in file units, angles in degrees.
  Frames values;

  // Number of frames (the file's "Frames:" count).
  std::size_t num_frames() const { return std::size_t(values.rows()); }
  std::size_t num_joints() const { return joints.size(); }
  // Index of the first joint called `name`, or -1.
  int find_joint(std::string_view name) const {
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (joints[j].name == name) return int(j);
    return -1;
  }
};

using BvhJoint = BvhJointTpl<double>;
using BvhMotion = BvhMotionTpl<double>;

namespace detail {

// Hand-written scanner: tracks line and column so every error can say where it happened.
template <class Scalar>
class BvhParser {
 public:
  static constexpr int max_depth = 128;  // deeper files are malformed (or hostile), not skeletons

  BvhParser(std::string_view text, const std::string& file)
      : p_(text.data()), end_(text.data() + text.size()), line_start_(text.data()), file_(file) {
    if (end_ - p_ >= 3 && std::string_view(p_, 3) == "\xEF\xBB\xBF") p_ += 3, line_start_ = p_;
  }

  BvhMotionTpl<Scalar> parse() {
    BvhMotionTpl<Scalar> m;
    Token t = next_token();
    if (t.text != "HIERARCHY") fail(t, "expected HIERARCHY at the start of a BVH file");
    t = next_token();
    if (t.text != "ROOT") fail(t, "expected ROOT after HIERARCHY");
    while (t.text == "ROOT") {
      parse_joint(m, -1, 1, t);
      t = next_token();
    }
    if (t.text != "MOTION") fail(t, "expected ROOT or MOTION after the closing '}' of a ROOT");
    parse_motion(m);
    return m;
  }

 private:
  struct Token {
    std::string_view text;  // empty at end of input
    std::size_t line, column;
  };

  static bool is_space(char c) noexcept {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }
  // A line ends at '\n', at a lone '\r' (old Mac files) or at the end of the input; "\r\n" ends once.
  bool at_line_end() const noexcept {
    return p_ == end_ || *p_ == '\n' || (*p_ == '\r' && (p_ + 1 == end_ || p_[1] != '\n'));
  }
  void consume_space() noexcept {
    if (at_line_end()) {
      ++p_;
      ++line_;
      line_start_ = p_;
    } else {
      ++p_;
    }
  }
  // Skips whitespace, newlines included.
  void skip_space() noexcept {
    while (p_ != end_ && is_space(*p_)) consume_space();
  }
  // Skips whitespace up to the end of the current line.
  void skip_inline_space() noexcept {
    while (p_ != end_ && is_space(*p_) && !at_line_end()) ++p_;
  }
  std::size_t column() const noexcept { return std::size_t(p_ - line_start_) + 1; }
  Token here() const noexcept { return {std::string_view(), line_, column()}; }

  Token next_token() noexcept {
    skip_space();
    Token t{std::string_view(), line_, column()};
    const char* b = p_;
    while (p_ != end_ && !is_space(*p_)) ++p_;
    t.text = std::string_view(b, std::size_t(p_ - b));
    return t;
  }
  // The next token, which must be on the current line (empty text if the line ends first).
  Token next_token_on_line() noexcept {
    skip_inline_space();
    if (at_line_end()) return here();
    return next_token();
  }

  // The token for an error message; an empty one is the end of the line or of the file.
  std::string shown(const Token& t) const {
    if (t.text.empty()) return p_ == end_ ? "end of file" : "end of line";
    std::string s(t.text.substr(0, 40));
    return "'" + s + (t.text.size() > 40 ? "...'" : "'");
  }
  [[noreturn]] void fail(const Token& at, const std::string& what) const {
    throw ParseError(file_, at.line, at.column, what + ", found " + shown(at));
  }
  [[noreturn]] void fail_plain(const Token& at, const std::string& what) const {
    throw ParseError(file_, at.line, at.column, what);
  }

  // A finite number filling the whole token.
  Scalar number(const Token& t, const char* what) const {
    double v = 0;
    if (const char* why = parse_finite_double(t.text, v))
      fail(t, std::string(why) + " for " + what);
    if (!representable(v)) fail(t, std::string("number out of the range of the scalar for ") + what);
    return Scalar(v);
  }
  // Whether v stays finite as a Scalar (a float cannot hold 1e300).
  static bool representable(double v) noexcept {
    if constexpr (std::is_same_v<Scalar, double>) {
      (void)v;
      return true;
    } else {
      return std::isfinite(Scalar(v));
    }
  }
  // A non-negative integer filling the whole token.
  long long count(const Token& t, const char* what) const {
    long long v = 0;
    if (const char* why = parse_count(t.text, v)) fail(t, std::string(why) + " for " + what);
    return v;
  }

  // "ROOT name {" or "JOINT name {" has been read up to the keyword `kw`; reads through its '}'.
  void parse_joint(BvhMotionTpl<Scalar>& m, int parent, int depth, const Token& kw) {
    if (depth > max_depth)
      fail_plain(kw, "hierarchy nested deeper than " + std::to_string(max_depth) + " joints");
    // The name is the rest of the line: some exporters put spaces in names.
    skip_inline_space();
    const Token name_at = here();
    const char* b = p_;
    while (!at_line_end()) ++p_;
    std::string_view name(b, std::size_t(p_ - b));
    while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
    bool brace_on_name_line = false;
    if (!name.empty() && name.back() == '{') {
      brace_on_name_line = true;
      name.remove_suffix(1);
      while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
    }
    if (name.empty()) fail_plain(name_at, "expected a joint name after " + std::string(kw.text));
    // A set of views into the text: a linear scan would make many-joint files quadratic.
    if (!names_.insert(name).second)
      fail_plain(name_at, "duplicate joint name '" + std::string(name) + "'");

    const int self = int(m.joints.size());
    m.joints.emplace_back();
    m.joints.back().name = std::string(name);
    m.joints.back().parent = parent;
    m.joints.back().first_channel = m.num_channels;
    const std::string what = std::string(kw.text) + " '" + std::string(name) + "'";
    if (!brace_on_name_line) expect_open_brace(what);
    parse_body(m, self, depth, kw, what);
  }

  void expect_open_brace(const std::string& what) {
    const Token t = next_token();
    if (t.text != "{") fail(t, "expected '{' after " + what);
  }

  // OFFSET and CHANNELS (each once, before any child), then children, then '}'.
  void parse_body(BvhMotionTpl<Scalar>& m, int self, int depth, const Token& opened,
                  const std::string& what) {
    bool have_offset = false, have_channels = false, have_children = false;
    for (;;) {
      const Token t = next_token();
      if (t.text == "OFFSET") {
        if (have_offset) fail_plain(t, what + " has a second OFFSET");
        if (have_children) fail_plain(t, "OFFSET of " + what + " must come before its children");
        m.joints[std::size_t(self)].offset = read_offset();
        have_offset = true;
      } else if (t.text == "CHANNELS") {
        if (m.joints[std::size_t(self)].end_site)
          fail_plain(t, "an End Site has no CHANNELS (expected OFFSET or '}')");
        if (have_channels) fail_plain(t, what + " has a second CHANNELS");
        if (have_children) fail_plain(t, "CHANNELS of " + what + " must come before its children");
        read_channels(m, self);
        have_channels = true;
      } else if (t.text == "JOINT" || t.text == "End") {
        if (m.joints[std::size_t(self)].end_site)
          fail(t, "an End Site has no children: expected '}' closing the End Site");
        if (!have_offset) fail(t, "expected OFFSET of " + what + " before its children");
        have_children = true;
        if (t.text == "JOINT") {
          parse_joint(m, self, depth + 1, t);
        } else {
          const Token site = next_token_on_line();
          if (site.text != "Site") fail(site, "expected 'Site' after 'End'");
          parse_end_site(m, self, depth + 1, t);
        }
      } else if (t.text == "}") {
        if (!have_offset) fail(t, "expected OFFSET in " + what);
        return;
      } else if (t.text.empty()) {
        fail_plain(t, "expected '}' closing " + what + " (opened at line " +
                          std::to_string(opened.line) + "), found end of file");
      } else {
        fail(t, "expected OFFSET, CHANNELS, JOINT, End Site or '}' closing " + what +
                    " (opened at line " + std::to_string(opened.line) + ")");
      }
    }
  }

  void parse_end_site(BvhMotionTpl<Scalar>& m, int parent, int depth, const Token& kw) {
    if (depth > max_depth)
      fail_plain(kw, "hierarchy nested deeper than " + std::to_string(max_depth) + " joints");
    const int self = int(m.joints.size());
    m.joints.emplace_back();
    auto& j = m.joints.back();
    j.name = m.joints[std::size_t(parent)].name + "_end";
    j.parent = parent;
    j.first_channel = m.num_channels;
    j.end_site = true;
    const std::string what = "the End Site of '" + m.joints[std::size_t(parent)].name + "'";
    // "End Site {" on one line is accepted too.
    skip_inline_space();
    if (p_ != end_ && *p_ == '{')
      ++p_;
    else
      expect_open_brace(what);
    parse_body(m, self, depth, kw, what);
  }

  Vector3<Scalar> read_offset() {
    Vector3<Scalar> v;
    for (int i = 0; i < 3; ++i) {
      const Token t = next_token_on_line();
      if (t.text.empty())
        fail_plain(t, "OFFSET needs 3 numbers on its line, found " + std::to_string(i));
      v[i] = number(t, "an OFFSET coordinate");
    }
    const Token extra = next_token_on_line();
    if (!extra.text.empty()) fail(extra, "expected the end of the OFFSET line after 3 numbers");
    return v;
  }

  static bool parse_channel(std::string_view s, BvhChannel& c) noexcept {
    if (s.size() != 9) return false;
    const char axis = char(s[0] | 0x20);
    if (axis < 'x' || axis > 'z') return false;
    std::string_view rest = s.substr(1);
    char lower[8];
    for (int i = 0; i < 8; ++i) lower[i] = char(rest[std::size_t(i)] | 0x20);
    const std::string_view l(lower, 8);
    if (l == "position")
      c = BvhChannel(axis - 'x');
    else if (l == "rotation")
      c = BvhChannel(3 + axis - 'x');
    else
      return false;
    return true;
  }

  void read_channels(BvhMotionTpl<Scalar>& m, int self) {
    const Token count_at = next_token_on_line();
    if (count_at.text.empty()) fail(count_at, "expected the channel count after CHANNELS");
    const long long n = count(count_at, "the channel count");
    if (n > 6) fail(count_at, "expected a channel count from 0 to 6");
    auto& j = m.joints[std::size_t(self)];
    for (long long i = 0; i < n; ++i) {
      const Token t = next_token_on_line();
      if (t.text.empty())
        fail_plain(t, "CHANNELS declares " + std::to_string(n) + " channels but lists " +
                          std::to_string(i));
      BvhChannel c;
      if (!parse_channel(t.text, c))
        fail(t, "expected a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation or "
                "Zrotation)");
      for (BvhChannel prev : j.channels)
        if (prev == c) fail(t, "each channel may appear once per joint");
      j.channels.push_back(c);
    }
    const Token extra = next_token_on_line();
    if (!extra.text.empty())
      fail(extra, "CHANNELS declares " + std::to_string(n) + " channels but lists more");
    m.num_channels += std::size_t(n);
  }

  void parse_motion(BvhMotionTpl<Scalar>& m) {
    Token t = next_token();
    if (t.text != "Frames:") fail(t, "expected 'Frames:' after MOTION");
    const Token count_at = next_token_on_line();
    const long long frames = count(count_at, "the frame count");
    t = next_token();
    if (t.text != "Frame") fail(t, "expected 'Frame Time:' after the frame count");
    t = next_token_on_line();
    if (t.text != "Time:") fail(t, "expected 'Time:' after 'Frame'");
    const Token time_at = next_token_on_line();
    m.frame_time = number(time_at, "the frame time");
    if (!(m.frame_time > Scalar(0))) fail(time_at, "expected a positive frame time");
    t = next_token_on_line();
    if (!t.text.empty()) fail(t, "expected the end of the 'Frame Time:' line");

    // Check the data can be there before allocating for it: every value takes at least one
    // character and one separator, so a lying frame count cannot trigger a giant allocation.
    const std::size_t channels = m.num_channels;
    const std::size_t remaining = std::size_t(end_ - p_);
    if (channels > 0 && std::size_t(frames) > (remaining + 1) / (2 * channels))
      fail_plain(count_at, "Frames: " + std::to_string(frames) + " needs " +
                               std::to_string(channels) + " values per frame, but only " +
                               std::to_string(remaining) + " bytes follow");
    m.values.resize(Eigen::Index(frames), Eigen::Index(channels));

    Scalar* out = m.values.data();
    // Without channels a frame is empty: nothing to read, however many frames are claimed.
    for (long long f = 0; channels > 0 && f < frames; ++f) {
      skip_space();
      if (p_ == end_)
        fail_plain(here(), "expected frame " + std::to_string(f + 1) + " of " +
                               std::to_string(frames) + " (Frames: at line " +
                               std::to_string(count_at.line) + "), found end of file");
      for (std::size_t c = 0; c < channels; ++c) {
        if (c > 0) {
          // One frame per line: a line break inside a frame is a short frame, not a wrap.
          skip_inline_space();
          if (at_line_end())
            fail_plain(here(), "frame " + std::to_string(f + 1) + " has " + std::to_string(c) +
                                   " values, expected " + std::to_string(channels) +
                                   " (one per channel of the hierarchy)");
        }
        const char* e = p_;
        while (e != end_ && !is_space(*e)) ++e;
        double v = 0;
        if (const char* why = parse_finite_double(std::string_view(p_, std::size_t(e - p_)), v))
          fail_value(m, f, c, why);
        if (!representable(v)) fail_value(m, f, c, "number out of the range of the scalar");
        *out++ = Scalar(v);
        p_ = e;
      }
      skip_inline_space();
      if (!at_line_end())
        fail_plain(here(), "frame " + std::to_string(f + 1) + " has more than " +
                               std::to_string(channels) +
                               " values (one per channel of the hierarchy)");
    }
    skip_space();
    if (p_ != end_) {
      const Token extra = next_token();
      fail(extra, "expected the end of the file after " + std::to_string(frames) +
                      " frames (Frames: at line " + std::to_string(count_at.line) + ")");
    }
  }

  // The value of channel c in frame f could not be read: say which joint and channel it was.
  [[noreturn]] void fail_value(const BvhMotionTpl<Scalar>& m, long long f, std::size_t c,
                               const char* why) {
    const Token at = here();
    const char* b = p_;
    const char* e = b;
    while (e != end_ && !is_space(*e)) ++e;
    const Token tok{std::string_view(b, std::size_t(e - b)), at.line, at.column};
    throw ParseError(file_, at.line, at.column,
                     std::string(why) + " for frame " + std::to_string(f + 1) + ", channel " +
                         std::to_string(c + 1) + " (" + channel_label(m, c) + "), found " +
                         shown(tok));
  }

  // "Joint.Xrotation" for column c of a frame row.
  static std::string channel_label(const BvhMotionTpl<Scalar>& m, std::size_t c) {
    for (const auto& j : m.joints)
      if (c >= j.first_channel && c < j.first_channel + j.channels.size())
        return j.name + "." + channel_name(j.channels[c - j.first_channel]);
    return "?";
  }

  const char* p_;
  const char* end_;
  const char* line_start_;
  std::size_t line_ = 1;
  const std::string& file_;
  std::unordered_set<std::string_view> names_;
};

}  // namespace detail

// Parses BVH text; `filename` only labels errors. Throws ParseError(file, line, column, what was
// expected) on any malformed input.
template <class Scalar = double>
BvhMotionTpl<Scalar> parse_bvh(std::string_view text, const std::string& filename) {
  return detail::BvhParser<Scalar>(text, filename).parse();
}

// Reads and parses the BVH file at `path`; throws ParseError (line 0 if the file cannot be read).
template <class Scalar = double>
BvhMotionTpl<Scalar> load_bvh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, 0, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw ParseError(path, 0, 0, "cannot read the file");
  const std::string text = buffer.str();
  return parse_bvh<Scalar>(text, path);
}

}  // namespace lego::io

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_BVH_INSTANCES(prefix) prefix template class io::detail::BvhParser<double>;
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_BVH_INSTANCES(extern)
}  // namespace lego
#endif
