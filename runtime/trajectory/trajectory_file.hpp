// The trajectory file (docs/DESIGN.md, section 8): JSON with "format": "safemotion-trajectory/1",
//
//   { "format": "safemotion-trajectory/1",
//     "model": { "urdf": PATH (relative to this file), "root": LINK, "tip": LINK, "plane":
//     "sagittal" | "none",
//                "locks": { JOINT: RAD, ... }, "joints": [ JOINT, ... ],   // chain order
//                "accept_inertia": [ LINK, ... ],   // optional; written only when not empty
//                "frames": { NAME: { "parent": LINK, "xyz": [X, Y, Z], "rpy": [R, P, Y] }, ... }
//              },   // "frames" only when the problem added some (frontend/added_frames.hpp)
//     "duration": SECONDS,
//     "spline": { "degree": P, "knots": [ ... ],  // the full clamped uniform knot vector
//                 "control_points": [ [ ... ], ... ] },  // one array per joint, all n of them
//     "problem": ..., "method": ..., "solver": ..., "certificate": ..., "note": ... }
//
// Every key this layer does not interpret (the optional blocks, and unknown keys at any level of
// "model" and "spline") is kept in TrajectoryDocument::extra and written back unchanged, so other
// tools' keys survive a read-modify-write. Key order is preserved (ordered_json).
//
// Reading validates everything and reports a UserError naming the file and the key, e.g.
//   "traj.json: spline.knots: expected a clamped knot vector of 8 values, got 7".
// The knots must be the clamped uniform vector: the end knots exactly 0 and 1, and interior knot
// j exactly the double nearest j/N (the exact rationals j/N are used for computation, so the
// file must name them unambiguously; writing produces exactly these doubles). Writing is atomic
// (a temporary file in the same directory, then rename) and numbers round-trip exactly.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "frontend/model.hpp"
#include "runtime/trajectory/trajectory.hpp"

namespace safemotion {

inline constexpr const char* kTrajectoryFormat = "safemotion-trajectory/1";

/// The most control points per joint a trajectory (or a problem file's trajectory block) may have
/// (docs/LIMITS.md); plans use tens.
inline constexpr int kMaxControlPoints = 1000;

/// How to rebuild the model the trajectory was planned for.
struct ModelReference {
  std::string urdf;
  std::string root;
  std::string tip;
  std::string plane = "none";                         // "sagittal" or "none"
  std::vector<std::pair<std::string, double>> locks;  // --lock NAME=VALUE, in file order
  std::vector<std::string> joints;                    // chain order, URDF names
  /// --accept-inertia / model.accept_inertia: links whose impossible inertia the plan was made
  /// with (frontend/inertia_check.hpp), so that every reader rebuilds the same model.
  std::vector<std::string> accept_inertia;
  std::vector<FrameSpec> frames;  // added to the URDF before the chain is built, in file order
  // Not stored in the file: where it was read from, and this run's choice.
  std::string source;                       // the problem or trajectory file, for messages
  std::string frames_key = "model.frames";  // where `source` holds the frames ("frames" in a
                                            // problem file), for messages
  bool allow_out_of_range_locks = false;    // --allow-out-of-range-locks
};

/// The chain options (root, tip, --plane, --lock, frames, --allow-out-of-range-locks,
/// --accept-inertia) that rebuild the model; lock, frame and inertia errors name `source` and its
/// model block or frames key.
ChainOptions chain_options(const ModelReference& model);

struct TrajectoryDocument {
  ModelReference model;
  Trajectory trajectory;
  /// The document as read (or the optional blocks to write). Its "format", "duration" and the
  /// interpreted keys of "model" and "spline" are replaced by the fields above when writing.
  nlohmann::ordered_json extra = nlohmann::ordered_json::object();
};

/// Validate and convert a parsed document; `source` names it in error messages.
TrajectoryDocument parse_trajectory(const nlohmann::ordered_json& doc, const std::string& source);

/// Read and validate a trajectory file. Throws UserError (naming the file and key).
TrajectoryDocument read_trajectory_file(const std::string& path);

/// The JSON document in the file at PATH (a trajectory or a walk), read within the limits of
/// docs/LIMITS.md. Throws UserError naming PATH when it cannot be read or is not JSON.
nlohmann::ordered_json read_json_file(const std::string& path);

/// The same from a file's TEXT (SOURCE names it in messages).
nlohmann::ordered_json parse_json_text(const std::string& text, const std::string& source);

/// The trajectory in a file's TEXT (SOURCE names it in messages).
TrajectoryDocument parse_trajectory_text(const std::string& text, const std::string& source);

/// The JSON document for a trajectory (known keys first, then the extra keys in their order).
/// Throws std::invalid_argument when model.joints does not match the trajectory's joint count.
nlohmann::ordered_json to_json(const TrajectoryDocument& doc);

/// Write atomically (never a partial file). Throws UserError when the file cannot be written.
void write_trajectory_file(const std::string& path, const TrajectoryDocument& doc);

/// The text write_trajectory_file writes.
std::string trajectory_file_text(const TrajectoryDocument& doc);

}  // namespace safemotion
