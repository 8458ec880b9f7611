// Extracting the serial chain between two links of a URDF tree: the path may climb through the
// URDF's own root (joints crossed child-to-parent are reversed), fixed and locked joints are
// merged, and every subtree hanging off the chain is lumped into the body it hangs from.
#pragma once

#include "frontend/model.hpp"
#include "frontend/urdf_loader.hpp"

namespace safemotion {

/// The most moving joints a chain may have (docs/LIMITS.md): the generated dynamics grow faster
/// than the square of the joint count (48 joints: 2 s and 130 MB; 500 would take hours).
inline constexpr int kMaxChainJoints = 64;

/// OPTIONS.frames are added to (a copy of) the URDF first (frontend/added_frames.hpp), so the
/// root and tip may name them. Throws UserError (naming the file and the link or joint) when the
/// chain cannot be built.
Model build_chain(const LoadedUrdf& urdf, const ChainOptions& options);

}  // namespace safemotion
