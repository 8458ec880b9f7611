// MpiWorld when CMake found no MPI (runtime/multistart/CMakeLists.txt): --mpi is an input error
// that says how to get it, and nothing else changes.
#include "frontend/errors.hpp"
#include "runtime/multistart/mpi_world.hpp"

namespace safemotion::multistart {

struct MpiWorld::State {};

MpiWorld::MpiWorld() {
  throw UserError(
      "--mpi: this safeplan was built without MPI; rebuild with libopenmpi-dev installed "
      "(scripts/install-deps), then run it under mpirun");
}

MpiWorld::~MpiWorld() = default;
int MpiWorld::rank() const { return 0; }
int MpiWorld::size() const { return 1; }

RemoteWorkers& MpiWorld::workers() { throw InternalError("multistart: built without MPI"); }

int MpiWorld::serve(const std::function<Job()>&) {
  throw InternalError("multistart: built without MPI");
}

void MpiWorld::abandon() {}

}  // namespace safemotion::multistart
