#include "runtime/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "frontend/errors.hpp"

namespace safemotion {

void write_file_atomically(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0)
    throw UserError(
        describe(path, "(file)", "a writable location",
                 std::string("cannot create a temporary file: ") + std::strerror(errno)));
  int error = ::fchmod(fd, 0644) == 0 ? 0 : errno;  // mkstemp creates 0600
  const char* data = text.data();
  std::size_t left = text.size();
  while (error == 0 && left > 0) {
    const ssize_t wrote = ::write(fd, data, left);
    if (wrote < 0) {
      if (errno != EINTR) error = errno;
      continue;
    }
    data += wrote;
    left -= static_cast<std::size_t>(wrote);
  }
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(tmp.c_str());
    throw UserError(describe(path, "(file)", "a writable location",
                             std::string("write failed: ") + std::strerror(error)));
  }
}

}  // namespace safemotion
