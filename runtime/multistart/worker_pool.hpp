// Running one job per seed in separate worker processes (Debian's MUMPS, inside Ipopt, is not
// thread-safe, so each solve gets a process of its own).
//
// The parent forks the workers and never runs a job itself, so it never creates an Ipopt object
// and may fork again at any time (a worker that dies is replaced). Each worker has two pipes: the
// parent writes it one seed (8 bytes) at a time; the worker runs the job and writes back one
// framed reply (kind byte, 4-byte length, payload); a closed seed pipe tells it to leave. Workers
// leave with _exit (no atexit handlers, no LeakSanitizer pass on the copied heap), die with the
// parent (PR_SET_PDEATHSIG) and ignore SIGINT: Ctrl-C reaches the parent, which kills and reaps
// them all before it returns.
//
// Remote workers (remote_workers.hpp: the other ranks of an MPI job) may join the parent's own:
// the same queue of seeds feeds both, in the same order, and their replies reach the same
// callbacks. The parent then checks for their messages every millisecond.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runtime/multistart/job_reply.hpp"
#include "runtime/multistart/remote_workers.hpp"

namespace safemotion::multistart {

struct PoolCallbacks {
  /// Runs in a worker: the reply for SEED. A UserError it throws (an input error, the same for
  /// every seed) ends the whole pool, rethrown in the parent with its message; any other
  /// exception is that seed's outcome, passed to on_error, and the pool goes on.
  Job job;
  /// Runs in the parent, for each reply in the order they arrive.
  std::function<void(std::uint64_t seed, const std::string& reply)> on_reply;
  /// Runs in the parent when the job for SEED threw an exception other than UserError (WHAT: its
  /// what()); the seed is not retried.
  std::function<void(std::uint64_t seed, const std::string& what)> on_error;
  /// Runs in the parent when a worker died while running SEED (WHAT: "signal 11 (Segmentation
  /// fault)", "exit status 1"); the seed is not retried.
  std::function<void(std::uint64_t seed, const std::string& what)> on_crash;
  /// Runs in the parent after each reply and about four times a second.
  std::function<void()> on_tick;
  /// Descriptors the parent keeps open that workers must not hold (the results file, whose
  /// lock a worker would otherwise share): each worker closes them as soon as it is forked.
  std::vector<int> parent_only_fds;
};

/// Runs the job for every seed of SEEDS (in this order) on WORKERS processes and the REMOTE
/// workers (none when null; WORKERS may then be 0). Returns 0 when all are done, or the number of
/// the signal (SIGINT, SIGTERM, SIGHUP) that interrupted it; either way no worker process is left
/// running. Every remote worker is released once no seed is left for it; on a signal or an
/// exception, those still running a seed are left to their owner (mpi_world.hpp).
int run_worker_pool(const std::vector<std::uint64_t>& seeds, int workers,
                    const PoolCallbacks& callbacks, RemoteWorkers* remote = nullptr);

}  // namespace safemotion::multistart
