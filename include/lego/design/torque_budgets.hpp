#pragma once
// Torque budgets for decoded designs (docs/dynamics.md): per half-layout slot, how hard the curated
// robots' actuators may drive the joint in that slot, at a design's size. The files state effort
// limits (URDF <limit effort>, MJCF actuators: io::JointSource::effort). A robot's limit is divided
// by the fourth power of its base-to-neck length L (m): a body of fixed shape and density scaled by
// L weighs L³ and holds that weight at an arm of L, so the torque gravity asks for grows as L⁴. The
// slot's coefficient is the median over the robots that state a limit for it
// (design/robot_limits.hpp; curate_dataset writes data/torque_budgets.csv), and a design of
// base-to-neck L gets coefficient · L⁴ N·m there, its left arm the right arm's budgets. A slot no
// robot states a limit for has no budget.
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/types.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/io/csv.hpp"
#include "lego/io/xml.hpp"  // read_file
#include "lego/kinematics/model.hpp"

namespace lego::design {

// The size exponent: budget = coefficient · L^torque_size_exponent.
inline constexpr int torque_size_exponent = 4;
// Stated limits from here up (N·m) are exporters' placeholders for "unknown" (the shared files write
// 1e9, 3e6 and 5e4 on whole arms; the largest real upper-body limit among them is 475 N·m), not limits.
inline constexpr double placeholder_effort = 1e4;

template <class Scalar>
struct TorqueBudgetsTpl {
  std::array<Scalar, half_slots> coefficient{};  // N·m per m⁴ of base-to-neck; 0 = no budget
  std::array<int, half_slots> robots{};          // the robots the median is over

  // Slot h's budget (N·m) for a design of base-to-neck `base_to_neck` metres; 0 = none.
  Scalar budget(int h, Scalar base_to_neck) const {
    using std::pow;
    return coefficient[std::size_t(h)] * Scalar(pow(base_to_neck, torque_size_exponent));
  }
};
using TorqueBudgets = TorqueBudgetsTpl<double>;

// The columns of data/torque_budgets.csv (one row per half-layout slot, named by slot_name).
inline constexpr const char* torque_budgets_columns[] = {"slot", "robots", "coefficient_Nm_per_m4"};

// Per joint of `model` whose name is a slot's (design::slot_name, both arms: what decode_screw and
// decode_dh build), its budget at base-to-neck `base_to_neck` metres; 0 for a joint without one (no
// slot name, or a slot no robot states a limit for).
template <class S>
VectorX<S> joint_torque_budgets(const kinematics::ModelTpl<S>& model, const TorqueBudgetsTpl<S>& budgets, S base_to_neck) {
  require(base_to_neck > S(0) && std::isfinite(double(base_to_neck)), "joint_torque_budgets: base_to_neck must be positive");
  constexpr int shift = half_slots - half_offset(Group::girdle);  // right arm slot → left arm slot
  VectorX<S> out = VectorX<S>::Zero(model.num_joints());
  for (int h = 0; h < half_slots; ++h) {
    const int s = full_of_half(h);
    for (const int j : {model.find_joint(slot_name(s)), is_arm_group(half_group(h)) ? model.find_joint(slot_name(s - shift)) : -1})
      if (j >= 0) out[j] = budgets.budget(h, base_to_neck);
  }
  return out;
}

// The text of data/torque_budgets.csv: a comment, the header, one row per half-layout slot; numbers
// exact (the shortest text that reads back), so the file regenerates byte for byte.
template <class S>
std::string torque_budgets_csv(const TorqueBudgetsTpl<S>& budgets) {
  io::CsvTable t;
  t.comments = {{"torque_budgets", "per half-layout slot: the median over the curated robots that state an effort limit of "
                                   "limit / base-to-neck^4 (N m per m^4; docs/dynamics.md); robots 0 = no budget"}};
  t.header.assign(std::begin(torque_budgets_columns), std::end(torque_budgets_columns));
  t.values.resize(half_slots, 2);
  for (int h = 0; h < half_slots; ++h) {
    t.ids.push_back(slot_name(full_of_half(h)));
    t.values(h, 0) = budgets.robots[std::size_t(h)];
    t.values(h, 1) = double(budgets.coefficient[std::size_t(h)]);
  }
  return io::csv_table_text(t);
}

// Reads the table torque_budgets_csv writes from `text` (`source` names it in errors). Throws
// ParseError with the line for a wrong header, a missing, extra or misnamed slot, a robot count that
// is not a non-negative integer or a coefficient that is negative (what parse_csv_table throws too).
template <class S = double>
TorqueBudgetsTpl<S> parse_torque_budgets(std::string_view text, const std::string& source) {
  const io::CsvTable t = io::parse_csv_table(text, source);
  const std::vector<std::string> header(std::begin(torque_budgets_columns), std::end(torque_budgets_columns));
  if (t.header != header) throw ParseError(source, t.header_line, 1, "expected the header 'slot,robots,coefficient_Nm_per_m4'");
  if (t.ids.size() > std::size_t(half_slots))
    throw ParseError(source, t.lines[half_slots], 1, "expected the end of the table after the " + std::to_string(half_slots) + " slots");
  if (t.ids.size() < std::size_t(half_slots))
    throw ParseError(source, t.lines.empty() ? t.header_line : t.lines.back(), 0,
                     "expected " + std::to_string(half_slots) + " slots, got " + std::to_string(t.ids.size()));
  TorqueBudgetsTpl<S> out;
  for (int h = 0; h < half_slots; ++h) {
    const std::size_t line = t.lines[std::size_t(h)];
    const std::string slot = slot_name(full_of_half(h));
    if (t.ids[std::size_t(h)] != slot)
      throw ParseError(source, line, 1, "expected slot '" + slot + "' (the half-layout order), got '" + t.ids[std::size_t(h)] + "'");
    const double robots = t.values(h, 0), c = t.values(h, 1);
    if (!(robots >= 0 && robots <= 1e6 && robots == std::floor(robots)))
      throw ParseError(source, line, 0, "expected a non-negative integer in column 'robots' of slot '" + slot + "'");
    if (!(c >= 0)) throw ParseError(source, line, 0, "expected a coefficient >= 0 for slot '" + slot + "'");
    out.robots[std::size_t(h)] = int(robots);
    out.coefficient[std::size_t(h)] = S(c);
  }
  return out;
}

// Reads data/torque_budgets.csv (or any file torque_budgets_csv wrote); ParseError if it cannot be
// opened or parsed.
template <class S = double>
TorqueBudgetsTpl<S> load_torque_budgets(const std::string& path) {
  return parse_torque_budgets<S>(io::xml::read_file(path), path);
}

}  // namespace lego::design
