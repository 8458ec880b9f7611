// The ranks of an MPI job: `safeplan multistart --mpi` and `safeplan sweep --mpi` started under
// mpirun (docs/MPI.md). Rank 0 runs the batch as it runs without MPI (the results file, progress,
// summary: multistart.hpp, sweep.hpp) with the other ranks as remote workers
// (remote_workers.hpp) beside its own worker processes; every other rank only runs the seeds
// rank 0 sends it. So the batch logic exists once, and this is only the transport:
//
//   rank 0 -> rank r   a seed (8 bytes), or a stop (empty)
//   rank r -> rank 0   a reply: its kind byte (JobReply), then the payload, the same text a
//                      worker process writes to its pipe (a multistart run's CSV row)
//
// Without MPI found by CMake, the constructor throws a UserError saying how to get it
// (mpi_world_unavailable.cpp), and everything else builds and runs as before.
#pragma once

#include <functional>
#include <memory>

#include "runtime/multistart/job_reply.hpp"
#include "runtime/multistart/remote_workers.hpp"

namespace safemotion::multistart {

class MpiWorld {
 public:
  /// MPI_Init. Throws UserError when this program was built without MPI.
  MpiWorld();
  /// Rank 0: waits for the replies still due from ranks running a seed, stops every rank that
  /// has not been stopped; then, on every rank, MPI_Finalize (unless abandoned).
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const;
  int size() const;
  bool coordinator() const { return rank() == 0; }

  /// Rank 0: the other ranks, to pass to run_worker_pool.
  RemoteWorkers& workers();

  /// Any other rank: SETUP (read the problem, load the model) returns the job; then every seed
  /// rank 0 sends is run and answered until it sends a stop. Returns 0, or 2 when SETUP threw:
  /// its message goes back as a UserError reply to the first seed (rank 0 reports it and ends
  /// the batch); when rank 0 stops this rank without a seed (it failed too: it has said why),
  /// nothing is printed.
  int serve(const std::function<Job()>& setup);

  /// After a signal (mpirun turns Ctrl-C into SIGTERM for every rank): leave without waiting
  /// for the other ranks, which are gone or going.
  void abandon();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace safemotion::multistart
