// Command-line pieces shared by safemotion's tools: chain selection flags, strict number lists,
// and the mapping of user and internal errors to exit codes (2 and 3).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "frontend/model.hpp"

namespace safemotion {

/// The URDF and chain flags of `safegen generate|eval|info` (docs/DESIGN.md, section 8).
struct ChainArgs {
  std::string urdf, root, tip, plane;
  std::vector<std::string> locks;
  std::vector<std::string> frames;  // --frame NAME=PARENT:X,Y,Z[:ROLL,PITCH,YAW]
  bool allow_out_of_range_locks = false;
  std::vector<std::string> accept_inertia;  // --accept-inertia LINK, repeatable

  void add_to(CLI::App& command);
  ChainOptions options() const;  // throws UserError for a malformed --lock or --frame
};

/// One --frame value, NAME=PARENT:X,Y,Z[:ROLL,PITCH,YAW] (metres, radians; the parent's frame):
/// the problem file's frames.NAME {parent, xyz, rpy}. The numbers are taken from the end, so a
/// parent name may hold ':'. Throws UserError on anything else.
FrameSpec parse_frame_flag(const std::string& text);

/// "a,b,c" -> numbers; throws UserError naming FLAG on anything that is not a finite number.
std::vector<double> parse_number_list(const std::string& text, const std::string& flag);

/// Runs a parsed tool body and turns exceptions into messages and exit codes.
int run_guarded(const std::string& tool, const std::function<int()>& body);

/// Parses argv; on --help prints usage and returns 0, on a usage error prints it and returns 2;
/// returns -1 when the command line is fine and the program should go on.
int parse_command_line(CLI::App& app, int argc, char** argv);

}  // namespace safemotion
