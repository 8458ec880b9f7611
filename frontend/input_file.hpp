// Reading a user's input file whole, within a stated size (docs/LIMITS.md): every reader (URDF,
// problem, trajectory, results, kernel cache) goes through here, so that no file can make one
// read without end (/dev/zero, a pipe) or take the memory of the machine (a 1 GB "URDF").
#pragma once

#include <cstddef>
#include <string>

namespace safemotion {

/// The largest input file each reader takes (docs/LIMITS.md).
inline constexpr std::size_t kMaxUrdfBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxProblemBytes = std::size_t{4} << 20;
inline constexpr std::size_t kMaxTrajectoryBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxResultsBytes = std::size_t{64} << 20;

/// The bytes of the file at PATH, which a reader of WHAT ("URDF file", "problem file", ...)
/// reads. Throws UserError "PATH: (file): expected a readable WHAT, got ..." when it cannot be
/// opened, is a directory or not a regular file (a device or a pipe may never end), or holds
/// more than MAX_BYTES.
std::string read_input_file(const std::string& path, const std::string& what,
                            std::size_t max_bytes);

/// How deep a JSON document read from a user's file may nest arrays and objects (docs/LIMITS.md):
/// safemotion's own files nest 6 deep, and code that walks a document (to print or compare it)
/// recurses once per level.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// Throws UserError naming PATH and ELEMENT when the JSON TEXT nests arrays and objects deeper
/// than kMaxJsonDepth (brackets inside strings do not count). Nothing else is checked: the JSON
/// parser refuses what is not JSON.
void check_json_depth(const std::string& text, const std::string& path, const std::string& element);

/// MAX_BYTES as people write it ("64 MiB").
std::string size_text(std::size_t max_bytes);

}  // namespace safemotion
