// Writing a whole file so that readers never see a partial one: a temporary file beside it,
// flushed to disk, then renamed over it.
#pragma once

#include <string>

namespace safemotion {

/// Writes TEXT to PATH atomically. Throws UserError naming PATH when it cannot be written.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace safemotion
