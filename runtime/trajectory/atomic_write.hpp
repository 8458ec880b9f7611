// Writing files so that readers never see a partial one: a whole file through a temporary file
// beside it, flushed to disk, then renamed over it; and every byte of a buffer to a descriptor.
#pragma once

#include <cstddef>
#include <string>

namespace safemotion {

/// Writes TEXT to PATH atomically. Throws UserError naming PATH when it cannot be written.
void write_file_atomically(const std::string& path, const std::string& text);

/// Throws the UserError write_file_atomically would when PATH's directory does not exist, is not
/// a directory or cannot be written, so that a command can refuse before its work rather than
/// after it.
void check_output_location(const std::string& path);

/// Writes the SIZE bytes at DATA to FD (a pipe, a file opened for appending), again after a
/// signal (EINTR) or a short write. Returns false with errno set when a write fails (a write that
/// makes no progress counts as EIO).
bool write_all(int fd, const void* data, std::size_t size);

}  // namespace safemotion
