// Physical validation of a parsed URDF: what urdfdom accepts but a dynamics model cannot use
// (a graph that is not a tree, a negative or non-finite mass, non-finite numbers or numbers
// beyond any robot's, a zero axis, reversed limits). Whether an inertia is a rigid body's is a
// question for the chain builder (frontend/inertia_check.hpp): the answer's consequence depends on
// where the link is.
#pragma once

#include <urdf_model/model.h>

#include <string>
#include <vector>

namespace safemotion {

/// The largest magnitudes a URDF may give (docs/LIMITS.md), far beyond any robot's, so that the
/// products the dynamics fold into constants stay finite: a link 1e308 m away makes its
/// inertia about the joint infinite, and the generated kernels meaningless.
inline constexpr double kMaxLength = 1e4;    // metres: an <origin> xyz, a prismatic joint's value
inline constexpr double kMaxMass = 1e6;      // kilograms
inline constexpr double kMaxInertia = 1e12;  // kilogram square metres, each <inertia> entry
inline constexpr double kMaxMimicFactor = 1e4;  // a <mimic> multiplier and offset

/// Throws UserError naming FILE and the first offending link or joint; appends warnings.
void validate_urdf(const urdf::ModelInterface& model, const std::string& file,
                   std::vector<std::string>& warnings);

}  // namespace safemotion
