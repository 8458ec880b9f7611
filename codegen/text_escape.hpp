// Text from the URDF or the command line (robot, link, joint and lock names, file names) made
// safe to write where it could otherwise change the meaning of what surrounds it.
#pragma once

#include <string>

namespace safemotion::codegen {

/// TEXT with every byte outside printable ASCII (0x20-0x7e), and every byte listed in ALSO,
/// written as \xHH (two lower-case hex digits). Bytes are taken one by one, so any byte string,
/// valid UTF-8 or not, has exactly one spelling, and a different text never gives the same one
/// as long as ALSO holds the backslash.
std::string hex_escaped(const std::string& text, const std::string& also);

/// TEXT made inert inside a `//` comment of emitted C++: hex_escaped() of TEXT, with '\', '?'
/// and '*' escaped too. Without a newline or other control byte nothing can end the comment;
/// without a raw backslash nothing can splice the next line into it (the only backslashes left
/// are followed by 'x'); without '?' no trigraph can form (to a compiler in C++14 mode, two
/// question marks and a slash are a backslash); without '*' no "*/" or "/*" can close or open a
/// block comment should the text ever be put into one. Printable ASCII without those three
/// characters, which covers the names real robots use, comes out unchanged.
std::string comment_text(const std::string& text);

}  // namespace safemotion::codegen
