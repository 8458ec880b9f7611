// Writing a whole buffer to a descriptor (a pipe, a file opened for appending): write() again
// after a signal interrupted it (EINTR) or after a short write, until every byte is written.
#pragma once

#include <cstddef>

namespace safemotion::multistart {

/// Writes the SIZE bytes at DATA to FD. Returns false with errno set when a write fails (a
/// write that makes no progress counts as EIO).
bool write_all(int fd, const void* data, std::size_t size);

}  // namespace safemotion::multistart
