// Frames the user adds to a URDF without editing it (a problem file's `frames:`, safegen's
// --frame): each becomes a massless link on a fixed joint "frame:NAME", so the chain builder
// treats it exactly as the same <link> and <joint type="fixed"> written into the URDF by hand.
#pragma once

#include <cstddef>
#include <string>
#include <utility>

#include "frontend/model.hpp"
#include "frontend/urdf_loader.hpp"

namespace safemotion {

/// The most frames one chain may add (docs/LIMITS.md): far more than soles and tool points need,
/// and few enough that the checks among them (parents, cycles) stay instant.
inline constexpr std::size_t kMaxAddedFrames = 256;

/// The name of the fixed joint that attaches frame NAME to its parent.
std::string frame_joint_name(const std::string& frame);

/// A copy of URDF with OPTIONS.frames added (URDF itself is left as it is, so one loaded URDF can
/// serve several chains). A frame may hang from a URDF link or from another frame, in any order.
/// Throws UserError naming OPTIONS.frames_file (or the URDF and --frame) and the frame's key: an
/// unknown parent (with the nearest names), a name that is already a link (or a joint's), a
/// cycle among frames, a non-finite offset, more than kMaxAddedFrames frames.
LoadedUrdf with_frames(const LoadedUrdf& urdf, const ChainOptions& options);

/// The file and key a message about frame NAME (and its sub-key FIELD, if any) names: the
/// URDF and "--frame NAME" on the command line, else the frames' file and "KEY.NAME.FIELD".
std::pair<std::string, std::string> frame_element(const ChainOptions& options,
                                                  const std::string& urdf_path,
                                                  const std::string& name,
                                                  const std::string& field = "");

}  // namespace safemotion
