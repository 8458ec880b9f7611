#include "runtime/cli/batch_flags.hpp"

#include <algorithm>
#include <thread>

#include "frontend/errors.hpp"
#include "runtime/multistart/mpi_world.hpp"

namespace safemotion {

void BatchFlags::add_to(CLI::App& command) {
  command
      .add_option("--jobs", jobs,
                  "worker processes J (default: the CPUs; with --mpi 1, 0: rank 0 only hands out "
                  "the runs)")
      ->check(CLI::Range(0, 256));
  command.add_flag("--mpi", mpi,
                   "run on the ranks of an MPI job (start it with mpirun): rank 0 writes the "
                   "results, every rank solves (docs/MPI.md)");
  command.add_option("--samples", dense_samples, "dense check samples per run")
      ->capture_default_str()
      ->check(CLI::Range(2, 1 << 24));
}

int BatchFlags::worker_processes() const {
  if (jobs == 0 && !mpi)
    throw UserError(
        "--jobs 0: expected at least 1 worker process, got 0; hint: --jobs 0 is for --mpi, "
        "where the other ranks solve");
  if (jobs >= 0) return jobs;
  if (mpi) return 1;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int BatchFlags::run(const std::function<multistart::Job()>& setup,
                    const std::function<int(multistart::RemoteWorkers*)>& batch) const {
  if (!mpi) return batch(nullptr);
  multistart::MpiWorld world;
  if (!world.coordinator()) return world.serve(setup);
  if (world.size() == 1 && worker_processes() == 0)
    throw UserError(
        "--jobs 0 --mpi: no rank would solve in an MPI job of one rank; hint: start more with "
        "mpirun -n R, or give rank 0 worker processes (--jobs 1)");
  const int code = batch(&world.workers());
  if (code >= 128) world.abandon();  // a signal: mpirun is stopping every rank
  return code;
}

}  // namespace safemotion
