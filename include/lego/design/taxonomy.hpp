#pragma once
// The paper's anatomical taxonomy (App. A): 14 groups, their slot counts, the 20-slot half layout
// (torso, neck and the right arm; the left arm is its mirror) and the order of groups along the chain.
#include <array>
#include <string>
#include <string_view>

#include "lego/core/error.hpp"

namespace lego::design {

// The group kinds. Arm groups exist once per side; torso and neck once.
enum class Group : int { torso, neck, girdle, shoulder, upper_arm, elbow, forearm, wrist };
inline constexpr int num_group_kinds = 8;

enum class Side : int { left = 0, right = 1 };

// Maximum joints per group over the paper's 30 robots (App. A, Table "max joints").
constexpr int slot_count(Group g) {
  constexpr int counts[num_group_kinds] = {6, 4, 1, 3, 1, 1, 1, 3};
  return counts[int(g)];
}

// The group a group hangs from along the chain (torso → neck; torso → girdle → shoulder → upper arm →
// elbow → forearm → wrist), or the torso itself for the torso (it hangs from the base).
constexpr Group parent_group(Group g) {
  switch (g) {
    case Group::torso: return Group::torso;
    case Group::neck: return Group::torso;
    case Group::girdle: return Group::torso;
    default: return Group(int(g) - 1);
  }
}

constexpr bool is_arm_group(Group g) { return int(g) >= int(Group::girdle); }

// Slots of the half layout: torso 0–5, neck 6–9, girdle 10, shoulder 11–13, upper arm 14, elbow 15,
// forearm 16, wrist 17–19 (arm groups are the right arm's; the left arm mirrors them).
inline constexpr int half_slots = 20;
// Slots of the full layout: torso 0–5, neck 6–9, left arm 10–19, right arm 20–29.
inline constexpr int full_slots = 30;
inline constexpr int screw_values_per_slot = 6;                       // (ωx, ωy, ωz, qx, qy, qz)
inline constexpr int screw_features = half_slots * screw_values_per_slot;  // 120
inline constexpr int dh_values_per_slot = 5;                          // (θ, d, a, α, τ)
inline constexpr int dh_slots = half_slots + 1;                       // + the right TCP slot
inline constexpr int dh_features = dh_slots * dh_values_per_slot;     // 105

// First slot of group g in the half layout.
constexpr int half_offset(Group g) {
  int offset = 0;
  for (int k = 0; k < int(g); ++k) offset += slot_count(Group(k));
  return offset;
}

// First slot of group g (on `side` for arm groups) in the full layout.
constexpr int full_offset(Group g, Side side = Side::right) {
  if (!is_arm_group(g)) return half_offset(g);
  return half_offset(g) + (side == Side::right ? half_slots - half_offset(Group::girdle) : 0);
}

// The group kind of half-layout slot s.
constexpr Group half_group(int s) {
  int k = 0;
  while (s >= half_offset(Group(k)) + slot_count(Group(k))) ++k;
  return Group(k);
}

// The group kind of full-layout slot s (torso 0–5, neck 6–9, left arm 10–19, right arm 20–29).
constexpr Group full_group(int s) { return half_group(s < half_slots ? s : s - (half_slots - half_offset(Group::girdle))); }
// The side of full-layout slot s (centre slots report right: they are not mirrored).
constexpr Side full_side(int s) { return s >= half_offset(Group::girdle) && s < half_slots ? Side::left : Side::right; }
// The full-layout slot of half-layout slot h (the right arm for arm slots).
constexpr int full_of_half(int h) { return h < half_offset(Group::girdle) ? h : h + (half_slots - half_offset(Group::girdle)); }

constexpr std::string_view group_name(Group g) {
  constexpr std::string_view names[num_group_kinds] = {"torso", "neck", "girdle", "shoulder",
                                                       "upper_arm", "elbow", "forearm", "wrist"};
  return names[int(g)];
}

// The group called `name` ("torso", ..., "wrist"); throws InvalidArgument for an unknown name.
inline Group group_from_name(std::string_view name) {
  for (int k = 0; k < num_group_kinds; ++k)
    if (group_name(Group(k)) == name) return Group(k);
  throw InvalidArgument("unknown anatomical group '" + std::string(name) +
                        "' (expected torso, neck, girdle, shoulder, upper_arm, elbow, forearm or wrist)");
}

constexpr std::string_view side_prefix(Side side) { return side == Side::left ? "l_" : "r_"; }

// Names of the joints-of-interest frames every upper-body model built by lego carries, so that
// retargeting can address real and decoded designs alike: the shoulder, elbow and wrist of each side.
// A group's point of interest is the mean anchor of its slots (see docs/design.md).
inline constexpr std::array<std::string_view, 6> joi_frames = {"l_shoulder", "l_elbow", "l_wrist",
                                                              "r_shoulder", "r_elbow", "r_wrist"};

}  // namespace lego::design
