#include "runtime/multistart/worker_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <deque>
#include <map>
#include <optional>

#include "frontend/errors.hpp"
#include "runtime/multistart/job_reply.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion::multistart {
namespace {

volatile std::sig_atomic_t g_signal = 0;
void remember_signal(int signal) { g_signal = signal; }

const int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

// For the pool's lifetime: SIGINT, SIGTERM and SIGHUP only set g_signal (without SA_RESTART, so
// poll returns), SIGPIPE is ignored (a worker that died shows as EPIPE, not as our death), and
// SIGCHLD is the default (a parent started with it ignored, or with SA_NOCLDWAIT, would have its
// workers reaped by the kernel: waitpid would fail and their wait status be lost).
class SignalGuard {
 public:
  SignalGuard() {
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = remember_signal;
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 3; ++i) sigaction(kStopSignals[i], &sa, &old_[i]);
    sa.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &sa, &old_[3]);
    sa.sa_handler = SIG_DFL;
    sigaction(SIGCHLD, &sa, &old_[4]);
  }
  ~SignalGuard() {
    for (int i = 0; i < 3; ++i) sigaction(kStopSignals[i], &old_[i], nullptr);
    sigaction(SIGPIPE, &old_[3], nullptr);
    sigaction(SIGCHLD, &old_[4], nullptr);
  }

 private:
  struct sigaction old_[5];
};

bool read_exact(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// A reply: its kind (JobReply), its length (4 bytes), its payload.
bool write_frame(int fd, char kind, const std::string& payload) {
  std::string frame(5, kind);
  const std::uint32_t size = static_cast<std::uint32_t>(payload.size());
  std::memcpy(&frame[1], &size, 4);
  return write_all(fd, (frame + payload).data(), frame.size() + payload.size());
}

bool read_frame(int fd, char& kind, std::string& payload) {
  char head[5];
  if (!read_exact(fd, head, 5)) return false;
  kind = head[0];
  std::uint32_t size = 0;
  std::memcpy(&size, head + 1, 4);
  payload.assign(size, '\0');
  return read_exact(fd, payload.data(), size);
}

[[noreturn]] void worker_main(int seed_fd, int reply_fd, pid_t parent, const PoolCallbacks& cb) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(0);
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_DFL);
  std::signal(SIGHUP, SIG_DFL);
  std::signal(SIGPIPE, SIG_DFL);
  for (;;) {
    std::uint64_t seed = 0;
    if (!read_exact(seed_fd, &seed, sizeof seed)) ::_exit(0);
    const JobReply reply = run_job(cb.job, seed);
    if (!write_frame(reply_fd, reply.kind, reply.payload)) ::_exit(1);
  }
}

double thread_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string describe_status(int status) {
  if (WIFSIGNALED(status))
    return "signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  return "status " + std::to_string(status);
}

// A signal someone sent from outside (the worker's run is not at fault): retried once.
bool killed_from_outside(int status) {
  if (!WIFSIGNALED(status)) return false;
  const int s = WTERMSIG(status);
  return s == SIGKILL || s == SIGTERM || s == SIGHUP || s == SIGINT;
}

struct Worker {
  pid_t pid = -1;
  int seed_fd = -1;                   // the parent writes seeds here
  int reply_fd = -1;                  // and reads replies here
  std::optional<std::uint64_t> seed;  // the seed it is running
};

class Pool {
 public:
  Pool(const std::vector<std::uint64_t>& seeds, int workers, const PoolCallbacks& cb,
       RemoteWorkers* remote)
      : pending_(seeds.begin(), seeds.end()),
        workers_(workers),
        cb_(cb),
        remote_(remote),
        remote_seeds_(remote ? remote->count() : 0) {}
  ~Pool() {
    for (Worker& w : workers_) stop(w, SIGKILL);
  }

  int run() {
    for (Worker& w : workers_) give(w);
    for (int r = 0; r < static_cast<int>(remote_seeds_.size()); ++r) give_remote(r);
    for (;;) {
      if (g_signal) return g_signal;
      std::vector<pollfd> fds;
      std::vector<Worker*> owners;
      for (Worker& w : workers_)
        if (w.seed) {
          fds.push_back({w.reply_fd, POLLIN, 0});
          owners.push_back(&w);
        }
      if (fds.empty() && remote_busy_ == 0) return 0;
      // Remote replies come as messages, not on a descriptor: look for them every millisecond
      // (a rank waits that long at most for its next seed, against solves of a second).
      const int ready = ::poll(fds.data(), fds.size(), remote_busy_ > 0 ? 1 : 250);
      if (ready < 0 && errno != EINTR)
        throw InternalError(std::string("multistart: poll failed: ") + std::strerror(errno));
      for (std::size_t i = 0; ready > 0 && i < fds.size(); ++i)
        if (fds[i].revents != 0) collect(*owners[i]);
      if (remote_busy_ > 0) collect_remote();
      cb_.on_tick();
    }
  }

 private:
  void spawn(Worker& w) {
    // Close-on-exec: a job that starts a program (a compiler, say) does not pass them on.
    int seeds[2], replies[2];
    if (::pipe2(seeds, O_CLOEXEC) != 0) throw_system("cannot create a pipe");
    if (::pipe2(replies, O_CLOEXEC) != 0) {
      ::close(seeds[0]);
      ::close(seeds[1]);
      throw_system("cannot create a pipe");
    }
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : {seeds[0], seeds[1], replies[0], replies[1]}) ::close(fd);
      throw_system("cannot start a worker process");
    }
    if (pid == 0) {
      // Only its own two ends: another worker holding a seed pipe would hide its EOF. Nor the
      // descriptors the parent keeps for itself (the results file and its lock).
      for (const Worker& other : workers_)
        for (int fd : {other.seed_fd, other.reply_fd})
          if (fd >= 0) ::close(fd);
      for (int fd : cb_.parent_only_fds) ::close(fd);
      ::close(seeds[1]);
      ::close(replies[0]);
      worker_main(seeds[0], replies[1], parent, cb_);
    }
    ::close(seeds[0]);
    ::close(replies[1]);
    w.pid = pid;
    w.seed_fd = seeds[1];
    w.reply_fd = replies[0];
  }

  [[noreturn]] static void throw_system(const std::string& what) {
    throw UserError("safeplan multistart: " + what + ": " + std::strerror(errno));
  }

  // Closes W's pipes, sends SIGNAL (0: none, it leaves on EOF) and reaps it; its wait status.
  static int stop(Worker& w, int signal) {
    for (int* fd : {&w.seed_fd, &w.reply_fd})
      if (*fd >= 0) {
        ::close(*fd);
        *fd = -1;
      }
    int status = 0;
    if (w.pid > 0) {
      if (signal) ::kill(w.pid, signal);
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    w.pid = -1;
    w.seed.reset();
    return status;
  }

  // Hands W the next seed, replacing it if it is gone; with none left, lets it leave.
  void give(Worker& w) {
    for (int attempt = 0; !pending_.empty(); ++attempt) {
      if (attempt == 3) throw InternalError("multistart: worker processes die before any job");
      if (w.pid < 0) spawn(w);
      const std::uint64_t seed = pending_.front();
      if (write_all(w.seed_fd, &seed, sizeof seed)) {
        pending_.pop_front();
        w.seed = seed;
        return;
      }
      stop(w, SIGKILL);
    }
    stop(w, 0);
  }

  // A reply for SEED, from a worker process or a remote one.
  void dispatch(std::uint64_t seed, const JobReply& reply) {
    if (reply.kind == JobReply::kUserError) throw UserError(reply.payload);
    if (reply.kind == JobReply::kError)
      cb_.on_error(seed, reply.payload);
    else if (reply.kind == JobReply::kResult)
      cb_.on_reply(seed, reply.payload);
    else
      throw InternalError("multistart: a worker's reply of unknown kind " +
                          std::to_string(reply.kind));
  }

  // Gives remote worker R the next seed, or releases it when none is left.
  void give_remote(int r) {
    if (pending_.empty()) {
      remote_->release(r);
      return;
    }
    const std::uint64_t seed = pending_.front();
    remote_->give(r, seed);
    pending_.pop_front();
    remote_seeds_[r] = seed;
    ++remote_busy_;
  }

  // Every remote reply that has arrived, each timed (receiving it included) for Stats: in this
  // thread's CPU time, which is what a row takes from rank 0 however loaded the machine is.
  void collect_remote() {
    for (;;) {
      const double start = thread_seconds();
      const std::optional<RemoteWorkers::Reply> reply = remote_->take_reply();
      if (!reply) return;
      std::optional<std::uint64_t>& seed = remote_seeds_.at(reply->worker);
      if (!seed) throw InternalError("multistart: a reply from a remote worker given no seed");
      const std::uint64_t done = *seed;
      seed.reset();
      --remote_busy_;
      dispatch(done, reply->reply);
      give_remote(reply->worker);
      remote_->stats.replies += 1;
      remote_->stats.seconds += thread_seconds() - start;
    }
  }

  void collect(Worker& w) {
    const std::uint64_t seed = *w.seed;
    JobReply reply;
    if (read_frame(w.reply_fd, reply.kind, reply.payload)) {
      w.seed.reset();
      dispatch(seed, reply);
    } else {
      const int status = stop(w, 0);
      if (g_signal) return;
      if (killed_from_outside(status) && retried_[seed]++ == 0)
        pending_.push_front(seed);
      else
        cb_.on_crash(seed, describe_status(status));
    }
    give(w);
  }

  std::deque<std::uint64_t> pending_;
  std::vector<Worker> workers_;
  const PoolCallbacks& cb_;
  std::map<std::uint64_t, int> retried_;
  RemoteWorkers* remote_;
  std::vector<std::optional<std::uint64_t>> remote_seeds_;  // what each remote worker runs
  int remote_busy_ = 0;
};

}  // namespace

int run_worker_pool(const std::vector<std::uint64_t>& seeds, int workers,
                    const PoolCallbacks& callbacks, RemoteWorkers* remote) {
  const int remotes = remote ? remote->count() : 0;
  if (seeds.empty()) {
    for (int r = 0; r < remotes; ++r) remote->release(r);
    return 0;
  }
  if (workers < 1 && remotes < 1)
    throw InternalError("multistart: a pool with no worker, local or remote");
  const SignalGuard signals;
  // No more workers of its own than there are seeds for them: the remote ones take theirs first.
  const int seeds_left = static_cast<int>(seeds.size()) - std::min<int>(remotes, seeds.size());
  const int own = remotes > 0 ? std::min(std::max(workers, 0), seeds_left)
                              : std::max(1, std::min<int>(workers, static_cast<int>(seeds.size())));
  Pool pool(seeds, own, callbacks, remote);
  return pool.run();
}

}  // namespace safemotion::multistart
