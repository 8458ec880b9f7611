// The flags of the commands that run batches of solves (`multistart`, `sweep`): where the solves
// run (--jobs worker processes, or --mpi: the ranks of an MPI job, docs/MPI.md) and the dense
// check each run ends with (--samples).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "runtime/multistart/job_reply.hpp"
#include "runtime/multistart/remote_workers.hpp"

namespace safemotion {

struct BatchFlags {
  int jobs = -1;  // -1: not given
  bool mpi = false;
  int dense_samples = 100000;

  /// Registers --jobs, --mpi and --samples on COMMAND.
  void add_to(CLI::App& command);

  /// The worker processes (of rank 0, with --mpi): --jobs, else the CPUs, or 1 with --mpi (the
  /// other ranks solve, and rank 0 too). --jobs 0 is a UserError without --mpi.
  int worker_processes() const;

  /// Without --mpi: BATCH(nullptr). With --mpi (under mpirun): rank 0 runs BATCH with the other
  /// ranks as remote workers; every other rank runs the job SETUP returns for each seed rank 0
  /// sends it (mpi_world.hpp). Returns the exit status of this process.
  int run(const std::function<multistart::Job()>& setup,
          const std::function<int(multistart::RemoteWorkers* remote)>& batch) const;
};

}  // namespace safemotion
