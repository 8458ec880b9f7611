// Which joint of a chain mirrors which (the left-right map of a cyclic step): by name for the
// common conventions, or from an explicit map.
//
// A name is sided when it marks a side, in this order of precedence: the word left or right in
// any case (left_hip, leg_left_1_joint, LeftKnee, l_leg_LEFT...: every occurrence swapped); a
// prefix l_ / r_ (or L_ / R_); a suffix _l / _r (or _L / _R); an infix _l_ / _r_ (or _L_ /
// _R_); a prefix L / R followed by an upper-case letter (LHipPitch). Its partner is the name with
// that marker swapped. A name with no marker (waist, head_pitch) is central and mirrors itself.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace safemotion {

/// The partner's name by the conventions above, or nothing for a central name.
std::optional<std::string> mirrored_name(const std::string& name);

struct MirrorPairing {
  std::vector<int> partner;  // joint i mirrors joint partner[i] (partner[i] == i: itself)
  /// The mirrored posture's signs: joint i takes sign[i] times partner[i]'s value. The names
  /// cannot tell them: +1 here, derived from the kinematics by mirror_signs
  /// (frontend/mirror_signs.hpp) where a chain is at hand.
  std::vector<int> sign;
  /// How each pair was found: "name" (the conventions), "map" (the explicit map) or "central".
  std::vector<std::string> how;
  /// Sided joints whose partner is not among the joints: "JOINT (no PARTNER)".
  std::vector<std::string> unpaired;
};

/// The pairing of JOINTS (unique names). EXPLICIT, when not empty, pairs names both ways (a key
/// or value that is not one of JOINTS, a joint named twice or paired with itself throws
/// std::invalid_argument with the reason); the others are paired by name.
MirrorPairing pair_mirror_joints(const std::vector<std::string>& joints,
                                 const std::map<std::string, std::string>& explicit_pairs = {});

}  // namespace safemotion
