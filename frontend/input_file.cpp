#include "frontend/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "frontend/errors.hpp"

namespace safemotion {
namespace {

/// Closes the descriptor however the read ends.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string size_text(std::size_t max_bytes) {
  if (max_bytes % (std::size_t{1} << 20) == 0) return std::to_string(max_bytes >> 20) + " MiB";
  return std::to_string(max_bytes) + " bytes";
}

void check_json_depth(const std::string& text, const std::string& path,
                      const std::string& element) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character, a quote among them
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw UserError(describe(
            path, element, "JSON nested at most " + std::to_string(kMaxJsonDepth) + " deep",
            "more than " + std::to_string(kMaxJsonDepth) + " levels", "docs/LIMITS.md"));
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

std::string read_input_file(const std::string& path, const std::string& what,
                            std::size_t max_bytes) {
  const auto fail = [&](const std::string& got, const std::string& hint = "") {
    throw UserError(describe(path, "(file)", "a readable " + what, got, hint));
  };
  // O_NONBLOCK: opening a pipe with no writer must not wait; a regular file ignores it.
  const Descriptor in{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (in.fd < 0) fail(std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(in.fd, &st) != 0) fail(std::string("cannot inspect it: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail("a directory");
  if (!S_ISREG(st.st_mode)) fail("a special file (a device, a pipe or a socket)");
  const std::string limit_hint =
      "a " + what + " may hold at most " + size_text(max_bytes) + " (docs/LIMITS.md)";
  if (static_cast<std::size_t>(st.st_size) > max_bytes)
    fail("a file of " + std::to_string(st.st_size) + " bytes", limit_hint);
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(in.fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) fail(std::string("a read error: ") + std::strerror(errno));
    if (got == 0) return text;
    // A file that grows while it is read (or a /proc file that reports size 0) is still bounded.
    if (text.size() + static_cast<std::size_t>(got) > max_bytes)
      fail("a file of more than " + size_text(max_bytes), limit_hint);
    text.append(buffer, static_cast<std::size_t>(got));
  }
}

}  // namespace safemotion
