// Writing files so that readers never see a partial one: a whole file through a temporary file
// beside it, flushed to disk, then renamed over it; and every byte of a buffer to a descriptor.
// Neither ever follows a symbolic link someone planted in the output directory.
#pragma once

#include <cstddef>
#include <string>

namespace safemotion {

/// Writes TEXT to PATH atomically. Throws UserError naming PATH when it cannot be written. A
/// symbolic link at PATH is replaced by the file, never written through; so is one planted at any
/// temporary name.
void write_file_atomically(const std::string& path, const std::string& text);

/// Writes TEXT to a new file named PREFIX and six random characters (created exclusively: never
/// an existing file, never through a symbolic link), mode 0644, flushed to disk, and returns its
/// name; the caller renames it into place. Throws UserError naming PATH (the final file).
std::string write_temporary_file(const std::string& prefix, const std::string& text,
                                 const std::string& path);

/// Throws the UserError write_file_atomically would when PATH's directory does not exist, is not
/// a directory or cannot be written, so that a command can refuse before its work rather than
/// after it.
void check_output_location(const std::string& path);

/// Writes the SIZE bytes at DATA to FD (a pipe, a file opened for appending), again after a
/// signal (EINTR) or a short write. Returns false with errno set when a write fails (a write that
/// makes no progress counts as EIO).
bool write_all(int fd, const void* data, std::size_t size);

}  // namespace safemotion
