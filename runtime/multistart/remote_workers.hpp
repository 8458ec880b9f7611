// Workers the pool does not fork itself but reaches by messages: the other ranks of an MPI job
// (mpi_world.hpp). The pool gives them seeds and takes their replies as it does its own
// processes', so one scheduler serves both. It has no wait status for them: a rank that dies ends
// the whole MPI job (mpirun kills it), and a resume runs the seeds that had no reply again.
#pragma once

#include <cstdint>
#include <optional>

#include "runtime/multistart/job_reply.hpp"

namespace safemotion::multistart {

class RemoteWorkers {
 public:
  struct Reply {
    int worker = 0;  // 0 <= worker < count()
    JobReply reply;
  };
  /// What handling their replies cost the pool (receiving, the callbacks: parsing, appending the
  /// row, progress), for the batch's last line and docs/MPI.md's scaling estimate.
  struct Stats {
    long replies = 0;
    double seconds = 0.0;  // CPU time of the pool's thread
  };

  virtual ~RemoteWorkers() = default;
  virtual int count() const = 0;
  /// Sends SEED to WORKER, which has no seed.
  virtual void give(int worker, std::uint64_t seed) = 0;
  /// Tells WORKER, which has no seed, that there is nothing more: it leaves.
  virtual void release(int worker) = 0;
  /// A reply that has arrived from a worker given a seed, if any, without waiting.
  virtual std::optional<Reply> take_reply() = 0;

  Stats stats;  // filled in by the pool
};

}  // namespace safemotion::multistart
