// Running safeplan (or mpirun) as a child process for the end-to-end tests of the batch commands:
// its exit code and output, its results file as it grows, and the processes it leaves.
#pragma once

#include <dirent.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace safemotion::multistart {

inline std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// `safeplan sweep` of PROBLEM's classical 4, 5 and 6 cm steps (start and end moved together by
/// --with), RUNS runs per point, the dense check on 2,000 samples, into LIBRARY, then MORE. The
/// --set and --with values are arguments 5 and 7.
inline std::vector<std::string> three_step_sweep(const std::string& problem,
                                                 const std::string& library, int runs,
                                                 const std::vector<std::string>& more = {}) {
  std::vector<std::string> args = {"sweep",
                                   problem,
                                   "--method",
                                   "classical",
                                   "--set",
                                   "boundary.end.x=0.04:0.06:0.01",
                                   "--with",
                                   "boundary.start.x=-0.04:-0.06:-0.01",
                                   "--runs-per-point",
                                   std::to_string(runs),
                                   "--samples",
                                   "2000",
                                   "-o",
                                   library};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  for (std::size_t end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
    lines.push_back(text.substr(at, end - at));
  return lines;
}

// Starts PROGRAM ARGS with stdin from /dev/null and stdout and stderr to OUT and ERR, in a
// process group of its own (as a shell's job: Ctrl-C signals the whole group).
inline pid_t start_program(const std::string& program, const std::vector<std::string>& args,
                           const std::string& out, const std::string& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int i = ::open("/dev/null", O_RDONLY);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(i, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv = {const_cast<char*>(program.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  if (pid > 0) ::setpgid(pid, pid);  // either side may run first
  return pid;
}

inline pid_t start_safeplan(const std::vector<std::string>& args, const std::string& out,
                            const std::string& err) {
  return start_program(SAFEPLAN_BINARY, args, out, err);
}

// The exit code, or 128 + the signal.
inline int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct Outcome {
  int code;
  std::string out, err;
};

inline Outcome run_program(const std::string& dir, const std::string& program,
                           const std::vector<std::string>& args) {
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  const int code = wait_for(start_program(program, args, out, err));
  return {code, file_text(out), file_text(err)};
}

inline Outcome safeplan(const std::string& dir, const std::vector<std::string>& args) {
  return run_program(dir, SAFEPLAN_BINARY, args);
}

// A file of /proc (PATH), empty when its process is gone. Read with read(2): a process that
// exits between readdir and the read fails it with ESRCH, which libstdc++'s filebuf throws as
// std::ios_base::failure (seen once in a full run).
inline std::string proc_text(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return {};
  std::string text;
  char buf[4096];
  ssize_t got = 0;
  while ((got = ::read(fd, buf, sizeof buf)) > 0) text.append(buf, static_cast<size_t>(got));
  ::close(fd);
  return got < 0 ? std::string() : text;
}

// Processes whose command line names DIR (a batch's workers are copies of safeplan).
inline int processes_naming(const std::string& dir) {
  int n = 0;
  DIR* proc = ::opendir("/proc");
  while (dirent* e = proc ? ::readdir(proc) : nullptr) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::string cmdline = proc_text(std::string("/proc/") + e->d_name + "/cmdline");
    for (char& c : cmdline) c = c ? c : ' ';
    if (cmdline.find(dir) != std::string::npos) ++n;
  }
  if (proc) ::closedir(proc);
  return n;
}

// Waits (up to TIMEOUT) until no process names DIR; how many still do.
inline int wait_until_none_names(const std::string& dir,
                                 std::chrono::seconds timeout = std::chrono::seconds(10)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (processes_naming(dir) > 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return processes_naming(dir);
}

// Waits (up to a minute) until CSV holds at least ROWS runs.
inline void wait_for_rows(const std::string& csv, std::size_t rows) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines_of(file_text(csv)).size() < rows + 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

}  // namespace safemotion::multistart
