#include "runtime/trajectory/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "frontend/errors.hpp"

namespace safemotion {

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) {
      errno = EIO;
      return false;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0)
    throw UserError(
        describe(path, "(file)", "a writable location",
                 std::string("cannot create a temporary file: ") + std::strerror(errno)));
  int error = ::fchmod(fd, 0644) == 0 ? 0 : errno;  // mkstemp creates 0600
  if (error == 0 && !write_all(fd, text.data(), text.size())) error = errno;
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
