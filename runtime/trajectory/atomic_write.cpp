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

namespace {

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

void check_output_location(const std::string& path) {
  const std::string dir = directory_of(path);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0)
    throw UserError(describe(path, "(file)", "a file in an existing directory",
                             "no directory '" + dir + "'", "create it first: mkdir -p " + dir));
  if (!S_ISDIR(st.st_mode))
    throw UserError(
        describe(path, "(file)", "a file in a directory", "'" + dir + "' is not a directory"));
  if (::access(dir.c_str(), W_OK) != 0)
    throw UserError(
        describe(path, "(file)", "a writable location",
                 "the directory '" + dir + "' is not writable: " + std::strerror(errno)));
}

std::string write_temporary_file(const std::string& prefix, const std::string& text,
                                 const std::string& path) {
  // mkstemp creates the file with O_CREAT | O_EXCL: a name that exists, a symbolic link planted
  // there among them, is never opened, so the text cannot land anywhere but in a new file.
  std::string tmp = prefix + "XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) {
    const int error = errno;
    check_output_location(path);  // a missing or read-only directory, said as such
    throw UserError(
        describe(path, "(file)", "a writable location",
                 std::string("cannot create a temporary file: ") + std::strerror(error)));
  }
  int error = ::fchmod(fd, 0644) == 0 ? 0 : errno;  // mkstemp creates 0600
  if (error == 0 && !write_all(fd, text.data(), text.size())) error = errno;
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(tmp.c_str());
    throw UserError(describe(path, "(file)", "a writable location",
                             std::string("write failed: ") + std::strerror(error)));
  }
  return tmp;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = write_temporary_file(path + ".tmp-", text, path);
  // rename() replaces whatever PATH names, a symbolic link included, and never writes through it.
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    throw UserError(describe(path, "(file)", "a writable location",
                             std::string("write failed: ") + std::strerror(error)));
  }
}

}  // namespace safemotion
