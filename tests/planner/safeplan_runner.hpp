// Running the safeplan executable from a test, for the tests that go through its command line:
// its exit code and what it printed, with standard input closed.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace safemotion::testing {

struct CommandRun {
  int exit = -1;  // -1 when it did not exit normally (a signal)
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `SAFEPLAN ARGS`, its output captured in DIR/stdout and DIR/stderr.
inline CommandRun run_safeplan(const std::string& safeplan, const std::string& args,
                               const std::filesystem::path& dir) {
  const std::filesystem::path out = dir / "stdout", err = dir / "stderr";
  const std::string cmd =
      safeplan + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  CommandRun r;
  r.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace safemotion::testing
