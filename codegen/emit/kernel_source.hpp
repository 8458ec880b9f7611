// What every emitter needs to know besides the instruction list: the kernel's name, the banner
// that ties the file to its input, and the joint names to put in comments. Names and the command
// line are kept as given; every comment writes them through comment_text()
// (codegen/text_escape.hpp), so no name can end a comment or splice the next line into it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "codegen/ir/program.hpp"

namespace safemotion::codegen {

struct KernelSource {
  std::string name;                      // C identifier, prefix of every symbol
  std::string generator;                 // "safegen 0.1.0"
  std::string input_hash;                // hash of the normalised model, hex
  std::string model_text;                // the canonical text input_hash is the hash of
  std::string command;                   // the normalised command line
  std::vector<std::string> joint_names;  // chain order, URDF names
  const Program* program = nullptr;
};

/// The file's opening comment: what it is, from what, by what, and how to regenerate it (the
/// kernel name and the command line through comment_text()).
std::string banner(const KernelSource& k, const std::string& what);

/// An exact C++ literal for V (hexadecimal floating point), e.g. "0x1.8p+1", "-0x1p-3".
std::string hex_literal(double v);

/// V in decimal with round-trip precision, for comments.
std::string decimal(double v);

inline constexpr std::size_t kLiteralPieceBytes = 80;

/// TEXT as the elements of a C++ array of string literals, one a line, each indented by INDENT and
/// ending with a comma: a piece of at most kLiteralPieceBytes bytes of TEXT, cut after each
/// newline and otherwise before a space where possible, escaped ('"', '\', '?' and bytes
/// outside printable ASCII as octal). Joined in order, the pieces give TEXT back. One literal per
/// piece keeps every literal far below the 65536 characters C++ compilers must accept (clang's
/// -pedantic warns above that), whatever the length of TEXT.
std::string string_literal_lines(const std::string& text, const std::string& indent);

/// "q[2] l_hip_pitch": an input slot's meaning, the joint name through comment_text().
std::string input_comment(const KernelSource& k, int input);

/// "torque[2] l_hip_pitch", "zmp[0]": an output's meaning, the joint name through comment_text().
std::string output_comment(const KernelSource& k, int output);

/// Replaces {a}, {b} and {r} in a table spelling.
std::string substitute(const std::string& pattern, const std::string& a, const std::string& b,
                       const std::string& r = "");

/// The variable that holds slot K.
std::string slot_name(int k);

}  // namespace safemotion::codegen
