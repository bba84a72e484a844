#pragma once
// Realistic joint ranges for decoded designs (docs/feasibility.md). A decoded joint gets ±150° about
// the A-pose (default_joint_range): that stays the default everywhere, as the paper's protocol has
// it. This header offers, per half-layout slot, the range the curated robots give the joint in that
// slot instead: the median of their lower offsets (lower limit − A-pose value) and the median of
// their upper offsets, over the robots whose slot holds a limited joint (right arm and centre: what
// the 120-D vector encodes; computed by design/robot_limits.hpp). A slot no limited robot fills
// keeps the ±150° default.
//
// Sense. An angle's sign is tied to the axis sense. Encoding never flips an axis (ω is the file's axis
// turned into the canonical frame), but the files choose the sense freely: one robot's elbow flexes
// by +θ, another's by −θ. Each slot therefore has a reference direction e, the principal axis of the
// robots' ω ωᵀ; a robot with ω·e < 0 contributes its range reversed, [−hi, −lo], and a decoded
// joint gets the slot's range in the sense of its own axis the same way. The left arm mirrors the
// right: a reflected joint's angle changes sign (mirror_angle), so its range is [−hi, −lo] of its twin's.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/types.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/detail/reflection.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/io/xml.hpp"  // read_file

namespace lego::design {

// One slot's range about the A-pose, in radians, for a joint whose axis points along `axis`.
template <class Scalar>
struct SlotRangeTpl {
  Scalar lower = -default_joint_range<Scalar>();
  Scalar upper = default_joint_range<Scalar>();
  Vector3<Scalar> axis = Vector3<Scalar>::Zero();  // reference direction e (unit); zero: a symmetric range, no sense
  int robots = 0;                                  // limited robots the medians come from; 0 = the default
};
using SlotRange = SlotRangeTpl<double>;

// The range of every half-layout slot (torso, neck, right arm; the left arm mirrors it).
template <class Scalar>
struct JointRangesTpl {
  std::array<SlotRangeTpl<Scalar>, half_slots> slots{};  // default: ±150° everywhere
};
using JointRanges = JointRangesTpl<double>;

// The columns of data/joint_ranges.csv.
inline constexpr const char* joint_ranges_header = "slot,robots,lower_deg,upper_deg,axis_x,axis_y,axis_z";

// The range of slot `r` for a joint turning about `axis` (unit): [lower, upper] when the axis points
// along the slot's reference direction (or the slot has none), else [−upper, −lower].
template <class S>
std::array<S, 2> range_about_axis(const SlotRangeTpl<S>& r, const Vector3<S>& axis) {
  if (r.axis.dot(axis) >= S(0)) return {r.lower, r.upper};
  return {-r.upper, -r.lower};
}

// Gives every joint of the decoded design `d` (decode_screw or decode_dh) its slot's range, about
// its A-pose (θ = 0) and in the sense of its own axis; a left-arm joint gets its right twin's range
// mirrored, [−hi, −lo], so that a left arm driven by the mirrored angles stays within its limits
// exactly when the right arm does.
template <class S>
void apply_joint_ranges(DecodedDesignTpl<S>& d, const JointRangesTpl<S>& ranges) {
  std::vector<kinematics::JointTpl<S>> joints = d.model.joints();
  constexpr int shift = half_slots - half_offset(Group::girdle);  // right arm slot → left arm slot
  for (int h = 0; h < half_slots; ++h) {
    const int s = full_of_half(h), j = d.joint_of_slot[s];
    if (j < 0) continue;
    const std::array<S, 2> r = range_about_axis(ranges.slots[std::size_t(h)], joints[std::size_t(j)].axis);
    joints[std::size_t(j)].limited = true;
    joints[std::size_t(j)].lower = r[0];
    joints[std::size_t(j)].upper = r[1];
    if (!is_arm_group(half_group(h))) continue;
    const int l = d.joint_of_slot[s - shift];
    if (l < 0) throw InvalidArgument("apply_joint_ranges: slot " + slot_name(s) + " has no left twin (not a mirrored design)");
    joints[std::size_t(l)].limited = true;
    joints[std::size_t(l)].lower = mirror_angle(r[1]);
    joints[std::size_t(l)].upper = mirror_angle(r[0]);
  }
  d.model = kinematics::ModelTpl<S>(std::move(joints), d.model.frames(), d.model.inertias());
}

// The text of data/joint_ranges.csv: a comment, the header, one row per half-layout slot (its
// design::slot_name), angles in degrees; 17 significant digits so the file regenerates byte for byte.
template <class S>
std::string joint_ranges_csv(const JointRangesTpl<S>& ranges) {
  std::string out =
      "# Joint ranges about the A-pose per half-layout slot: medians over the curated robots whose slot holds a "
      "limited joint, in the sense of axis (docs/feasibility.md); robots 0 = the default +-150 deg\n";
  out += std::string(joint_ranges_header) + "\n";
  char buf[64];
  auto add = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.17g", v);
    out += buf;
  };
  for (int h = 0; h < half_slots; ++h) {
    const SlotRangeTpl<S>& r = ranges.slots[std::size_t(h)];
    out += slot_name(full_of_half(h)) + "," + std::to_string(r.robots);
    add(double(rad2deg(r.lower)));
    add(double(rad2deg(r.upper)));
    for (int c = 0; c < 3; ++c) add(double(r.axis[c]));
    out += "\n";
  }
  return out;
}

// Reads the table written by joint_ranges_csv from `text` (`source` names it in errors): '#' lines
// and blank lines are skipped; then the header, and the 20 slots in half-layout order. Throws
// ParseError with the line (and column) for a wrong header, a missing, extra or misnamed slot, a
// field that is not a finite number (robots: a non-negative integer), lower > upper, or an axis that
// is neither zero nor unit.
template <class S = double>
JointRangesTpl<S> parse_joint_ranges(std::string_view text, const std::string& source) {
  JointRangesTpl<S> out;
  std::size_t pos = 0, line_no = 0;
  bool header = false;
  int h = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    if (!header) {
      if (line != joint_ranges_header)
        throw ParseError(source, line_no, 1, "expected the header '" + std::string(joint_ranges_header) + "'");
      header = true;
      continue;
    }
    if (h == half_slots) throw ParseError(source, line_no, 1, "expected the end of the table after the " + std::to_string(half_slots) + " slots");
    std::vector<std::string_view> fields;
    for (std::size_t start = 0;;) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      fields.push_back(line.substr(start, comma - start));
      if (comma == line.size()) break;
      start = comma + 1;
    }
    if (fields.size() != 7) throw ParseError(source, line_no, 1, "expected 7 fields, got " + std::to_string(fields.size()));
    const std::string slot = slot_name(full_of_half(h));
    if (fields[0] != slot) throw ParseError(source, line_no, 1, "expected slot '" + slot + "' (the half-layout order), got '" + std::string(fields[0]) + "'");
    std::size_t column = fields[0].size() + 2;
    long long robots = 0;
    if (const char* why = parse_count(fields[1], robots); why || robots > std::numeric_limits<int>::max())
      throw ParseError(source, line_no, column, std::string(why ? why : "integer out of range") + " in column 'robots'");
    double v[5];
    const char* names[5] = {"lower_deg", "upper_deg", "axis_x", "axis_y", "axis_z"};
    for (int k = 0; k < 5; ++k) {
      column += fields[std::size_t(k) + 1].size() + 1;
      if (const char* why = parse_finite_double(fields[std::size_t(k) + 2], v[k]))
        throw ParseError(source, line_no, column, std::string(why) + " in column '" + names[k] + "'");
    }
    if (!(v[0] <= v[1])) throw ParseError(source, line_no, 1, "expected lower_deg <= upper_deg for slot '" + slot + "'");
    const double norm = std::sqrt(v[2] * v[2] + v[3] * v[3] + v[4] * v[4]);
    if (norm != 0 && std::abs(norm - 1) > 1e-9)
      throw ParseError(source, line_no, 1, "expected a unit (or zero) axis for slot '" + slot + "', got length " + format_number(norm));
    SlotRangeTpl<S>& r = out.slots[std::size_t(h)];
    r.robots = int(robots);
    r.lower = deg2rad(S(v[0]));
    r.upper = deg2rad(S(v[1]));
    r.axis = Vector3<S>(S(v[2]), S(v[3]), S(v[4]));
    ++h;
  }
  if (!header) throw ParseError(source, line_no, 0, "expected the header '" + std::string(joint_ranges_header) + "'");
  if (h < half_slots)
    throw ParseError(source, line_no, 0, "expected " + std::to_string(half_slots) + " slots, got " + std::to_string(h) +
                                             " (missing '" + slot_name(full_of_half(h)) + "' and after)");
  return out;
}

// Reads data/joint_ranges.csv (or any file joint_ranges_csv wrote); ParseError if it cannot be opened
// or parsed.
template <class S = double>
JointRangesTpl<S> load_joint_ranges(const std::string& path) {
  return parse_joint_ranges<S>(io::xml::read_file(path), path);
}

}  // namespace lego::design

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_JOINT_RANGES_INSTANCES(prefix) prefix template design::JointRangesTpl<double> design::parse_joint_ranges<double>(std::string_view, const std::string&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_JOINT_RANGES_INSTANCES(extern)
}  // namespace lego
#endif
