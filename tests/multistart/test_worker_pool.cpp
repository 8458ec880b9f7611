// The worker processes: every seed answered once, jobs really run in other processes, a worker
// that dies is reported and replaced (one killed from outside is retried once), an input error
// ends the pool while another exception is only its seed's error, workers are reaped even when
// the parent ignored SIGCHLD and do not hold the parent's own descriptors, and a signal stops it
// with no worker left behind. Remote workers (as MPI ranks are) share the seeds with the worker
// processes, or run them all, and are each released once.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <fstream>
#include <map>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "frontend/errors.hpp"
#include "runtime/multistart/worker_pool.hpp"
#include "temp_dir.hpp"
#include "tests/user_error.hpp"

namespace safemotion::multistart {
namespace {

using safemotion::test_support::user_error;

std::vector<std::uint64_t> seeds(std::uint64_t first, int count) {
  std::vector<std::uint64_t> s(static_cast<std::size_t>(count));
  std::iota(s.begin(), s.end(), first);
  return s;
}

// No child process of this test is left, running or unreaped.
void expect_no_children() {
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

TEST(WorkerPool, AnswersEverySeedOnceFromOtherProcesses) {
  std::map<std::uint64_t, std::string> replies;
  PoolCallbacks cb;
  cb.job = [](std::uint64_t seed) {
    return std::to_string(seed * seed) + " from " + std::to_string(::getpid());
  };
  cb.on_reply = [&](std::uint64_t seed, const std::string& reply) {
    EXPECT_TRUE(replies.emplace(seed, reply).second) << "seed " << seed << " twice";
  };
  cb.on_crash = [](std::uint64_t seed, const std::string& what) {
    ADD_FAILURE() << "seed " << seed << ": " << what;
  };
  cb.on_tick = [] {};
  EXPECT_EQ(run_worker_pool(seeds(10, 9), 2, cb), 0);
  ASSERT_EQ(replies.size(), 9u);
  const std::string self = " from " + std::to_string(::getpid());
  for (const auto& [seed, reply] : replies) {
    EXPECT_EQ(reply.substr(0, reply.find(' ')), std::to_string(seed * seed));
    EXPECT_EQ(reply.find(self), std::string::npos) << "ran in the parent";
  }
  expect_no_children();
}

TEST(WorkerPool, AWorkerThatDiesIsReportedAndReplaced) {
  std::vector<std::uint64_t> answered;
  std::map<std::uint64_t, std::string> crashed;
  PoolCallbacks cb;
  cb.job = [](std::uint64_t seed) -> std::string {
    if (seed == 3) ::_exit(7);
    return "ok";
  };
  cb.on_reply = [&](std::uint64_t seed, const std::string&) { answered.push_back(seed); };
  cb.on_error = [](std::uint64_t seed, const std::string& what) {
    ADD_FAILURE() << "seed " << seed << ": " << what;
  };
  cb.on_crash = [&](std::uint64_t seed, const std::string& what) { crashed[seed] = what; };
  cb.on_tick = [] {};
  EXPECT_EQ(run_worker_pool(seeds(1, 6), 2, cb), 0);
  EXPECT_EQ(answered.size(), 5u);
  ASSERT_EQ(crashed.size(), 1u);
  EXPECT_EQ(crashed[3], "exit status 7");
  expect_no_children();
}

TEST(WorkerPool, AWorkerKilledFromOutsideIsRetriedOnce) {
  // Seed 2 is killed (as by the OOM killer or `kill -9`) the first time it runs, seed 4 every
  // time: 2 is answered by a fresh worker, 4 is reported after its one retry.
  const TempDir dir;
  const std::string marker = dir.path + "/seed2-ran";
  std::map<std::uint64_t, int> answered;
  std::map<std::uint64_t, std::string> crashed;
  PoolCallbacks cb;
  cb.job = [&](std::uint64_t seed) -> std::string {
    if (seed == 4) ::raise(SIGKILL);
    if (seed == 2 && !std::ifstream(marker).good()) {
      std::ofstream(marker) << "1";
      ::raise(SIGKILL);
    }
    return "ok";
  };
  cb.on_reply = [&](std::uint64_t seed, const std::string&) { ++answered[seed]; };
  cb.on_crash = [&](std::uint64_t seed, const std::string& what) { crashed[seed] = what; };
  cb.on_tick = [] {};
  EXPECT_EQ(run_worker_pool(seeds(1, 5), 2, cb), 0);
  EXPECT_EQ(answered, (std::map<std::uint64_t, int>{{1, 1}, {2, 1}, {3, 1}, {5, 1}}));
  ASSERT_EQ(crashed.size(), 1u);
  EXPECT_EQ(crashed[4].rfind("signal 9", 0), 0u) << crashed[4];
  expect_no_children();
}

TEST(WorkerPool, AUserErrorInAJobEndsThePool) {
  PoolCallbacks cb;
  cb.job = [](std::uint64_t seed) -> std::string {
    if (seed == 2) throw UserError("problem.yaml: zmp.y: expected nothing, got a range");
    return "ok";
  };
  cb.on_reply = [](std::uint64_t, const std::string&) {};
  cb.on_crash = [](std::uint64_t, const std::string&) {};
  cb.on_tick = [] {};
  try {
    run_worker_pool(seeds(1, 4), 2, cb);
    ADD_FAILURE() << "no UserError";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "problem.yaml: zmp.y: expected nothing, got a range");
  }
  expect_no_children();
}

TEST(WorkerPool, AnotherExceptionInAJobIsThatSeedsErrorAndThePoolGoesOn) {
  std::vector<std::uint64_t> answered;
  std::map<std::uint64_t, std::string> errors;
  PoolCallbacks cb;
  cb.job = [](std::uint64_t seed) -> std::string {
    if (seed == 3) throw std::runtime_error("bad_alloc in seed 3");
    if (seed == 5) throw InternalError("an internal error in seed 5");
    if (seed == 6) throw 6;
    return "ok";
  };
  cb.on_reply = [&](std::uint64_t seed, const std::string&) { answered.push_back(seed); };
  cb.on_error = [&](std::uint64_t seed, const std::string& what) {
    EXPECT_TRUE(errors.emplace(seed, what).second) << "seed " << seed << " twice";
  };
  cb.on_crash = [](std::uint64_t seed, const std::string& what) {
    ADD_FAILURE() << "seed " << seed << ": " << what;
  };
  cb.on_tick = [] {};
  EXPECT_EQ(run_worker_pool(seeds(1, 8), 2, cb), 0);
  std::sort(answered.begin(), answered.end());
  EXPECT_EQ(answered, (std::vector<std::uint64_t>{1, 2, 4, 7, 8}));
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[3], "bad_alloc in seed 3");
  EXPECT_EQ(errors[5], "an internal error in seed 5");
  EXPECT_NE(errors[6].find("not a std::exception"), std::string::npos) << errors[6];
  expect_no_children();
}

// In a child process that ignores SIGCHLD (as a parent may leave it to its children): the pool
// still gets its workers' wait status (a worker that exits 7 is reported as such), and SIGCHLD
// is ignored again afterwards. The child's exit status says what went wrong.
TEST(WorkerPool, WorkersAreReapedWhenTheParentIgnoresSigchld) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGCHLD, SIG_IGN);
    std::map<std::uint64_t, std::string> crashed;
    int replies = 0;
    PoolCallbacks cb;
    cb.job = [](std::uint64_t seed) -> std::string {
      if (seed == 2) ::_exit(7);
      return "ok";
    };
    cb.on_reply = [&](std::uint64_t, const std::string&) { ++replies; };
    cb.on_error = [](std::uint64_t, const std::string&) { ::_exit(10); };
    cb.on_crash = [&](std::uint64_t seed, const std::string& what) { crashed[seed] = what; };
    cb.on_tick = [] {};
    if (run_worker_pool(seeds(1, 4), 2, cb) != 0) ::_exit(11);
    if (replies != 3 || crashed.size() != 1) ::_exit(12);
    if (crashed[2] != "exit status 7") ::_exit(13);  // what waitpid reports, not "failed"
    struct sigaction now {};
    ::sigaction(SIGCHLD, nullptr, &now);
    ::_exit(now.sa_handler == SIG_IGN ? 0 : 14);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "status " << status;
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "11: interrupted, 12: replies or crashes missing, 13: the crash's exit status lost, "
         "14: SIGCHLD not restored";
  expect_no_children();
}

TEST(WorkerPool, WorkersDoNotHoldTheParentsOwnDescriptors) {
  const TempDir dir;
  const int kept = ::open((dir.path + "/results.csv").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(kept, 0);
  std::map<std::uint64_t, std::string> replies;
  PoolCallbacks cb;
  cb.job = [kept](std::uint64_t) -> std::string {
    return ::fcntl(kept, F_GETFD) == -1 && errno == EBADF ? "closed" : "open";
  };
  cb.on_reply = [&](std::uint64_t seed, const std::string& reply) { replies[seed] = reply; };
  cb.on_error = [](std::uint64_t seed, const std::string& what) {
    ADD_FAILURE() << "seed " << seed << ": " << what;
  };
  cb.on_crash = [](std::uint64_t seed, const std::string& what) {
    ADD_FAILURE() << "seed " << seed << ": " << what;
  };
  cb.on_tick = [] {};
  cb.parent_only_fds = {kept};
  EXPECT_EQ(run_worker_pool(seeds(1, 3), 2, cb), 0);
  EXPECT_EQ(replies,
            (std::map<std::uint64_t, std::string>{{1, "closed"}, {2, "closed"}, {3, "closed"}}));
  EXPECT_EQ(::fcntl(kept, F_GETFD), FD_CLOEXEC);  // still open in the parent
  ::close(kept);
  expect_no_children();
}

// Remote workers that answer in this process, at the pool's next look: what MPI ranks are to it.
class InProcessRemotes : public RemoteWorkers {
 public:
  InProcessRemotes(int count, Job job) : seeds_(count), released(count, 0), job_(std::move(job)) {}
  int count() const override { return static_cast<int>(seeds_.size()); }
  void give(int w, std::uint64_t seed) override {
    EXPECT_FALSE(seeds_.at(w)) << "remote " << w << " given a second seed";
    EXPECT_EQ(released.at(w), 0) << "remote " << w << " given a seed after its release";
    seeds_[w] = seed;
  }
  void release(int w) override {
    EXPECT_FALSE(seeds_.at(w)) << "remote " << w << " released while running";
    ++released.at(w);
  }
  std::optional<Reply> take_reply() override {
    for (int w = 0; w < count(); ++w)
      if (seeds_[w]) {
        const std::uint64_t seed = *seeds_[w];
        seeds_[w].reset();
        ++answered;
        return Reply{w, run_job(job_, seed)};
      }
    return std::nullopt;
  }

  std::vector<std::optional<std::uint64_t>> seeds_;
  std::vector<int> released;
  long answered = 0;

 private:
  Job job_;
};

TEST(WorkerPool, RemoteWorkersShareTheSeedsWithTheWorkerProcesses) {
  const Job job = [](std::uint64_t seed) {
    if (seed % 2 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return std::to_string(seed) + " from " + std::to_string(::getpid());
  };
  for (int own : {0, 1}) {
    std::map<std::uint64_t, std::string> replies;
    PoolCallbacks cb;
    cb.job = job;
    cb.on_reply = [&](std::uint64_t seed, const std::string& reply) {
      EXPECT_TRUE(replies.emplace(seed, reply).second) << "seed " << seed << " twice";
    };
    cb.on_crash = [](std::uint64_t seed, const std::string& what) {
      ADD_FAILURE() << "seed " << seed << ": " << what;
    };
    cb.on_tick = [] {};
    InProcessRemotes remotes(2, job);
    EXPECT_EQ(run_worker_pool(seeds(1, 12), own, cb, &remotes), 0);
    ASSERT_EQ(replies.size(), 12u) << own << " worker processes";
    const std::string here = " from " + std::to_string(::getpid());
    long remote_replies = 0;
    for (const auto& [seed, reply] : replies) {
      EXPECT_EQ(reply.substr(0, reply.find(' ')), std::to_string(seed));
      remote_replies += reply.find(here) != std::string::npos;
    }
    EXPECT_EQ(remote_replies, remotes.answered);
    EXPECT_EQ(remotes.stats.replies, remotes.answered);
    if (own == 0) {
      EXPECT_EQ(remotes.answered, 12);
    }
    EXPECT_GE(remotes.answered, 2);
    EXPECT_EQ(remotes.released, (std::vector<int>{1, 1}));
    expect_no_children();
  }
}

TEST(WorkerPool, ARemoteWorkersUserErrorEndsThePool) {
  const Job job = [](std::uint64_t seed) -> std::string {
    if (seed == 2) throw UserError("problem.yaml: zmp.y: expected nothing, got a range (rank 1)");
    return "ok";
  };
  PoolCallbacks cb;
  cb.job = job;
  cb.on_reply = [](std::uint64_t, const std::string&) {};
  cb.on_crash = [](std::uint64_t, const std::string&) {};
  cb.on_tick = [] {};
  InProcessRemotes remotes(3, job);
  EXPECT_EQ(user_error([&] { run_worker_pool(seeds(1, 6), 0, cb, &remotes); }),
            "problem.yaml: zmp.y: expected nothing, got a range (rank 1)");
  // Nothing to run: every remote worker is released at once.
  InProcessRemotes idle(2, job);
  EXPECT_EQ(run_worker_pool({}, 1, cb, &idle), 0);
  EXPECT_EQ(idle.released, (std::vector<int>{1, 1}));
  expect_no_children();
}

TEST(WorkerPool, ASignalStopsItAndKillsTheWorkers) {
  int replies = 0;
  PoolCallbacks cb;
  cb.job = [](std::uint64_t seed) {
    if (seed > 1) std::this_thread::sleep_for(std::chrono::seconds(60));
    return std::string("ok");
  };
  cb.on_reply = [&](std::uint64_t, const std::string&) {
    ++replies;
    ::kill(::getpid(), SIGINT);  // as Ctrl-C does; the workers ignore it
  };
  cb.on_crash = [](std::uint64_t seed, const std::string& what) {
    ADD_FAILURE() << "seed " << seed << ": " << what;
  };
  cb.on_tick = [] {};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(run_worker_pool(seeds(1, 8), 2, cb), SIGINT);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_EQ(replies, 1);
  expect_no_children();
}

}  // namespace
}  // namespace safemotion::multistart
