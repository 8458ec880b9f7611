#include "runtime/multistart/mpi_world.hpp"

// The C interface only: mpi.h otherwise declares the deprecated C++ bindings, whose library
// (libmpi_cxx) is not linked.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#include <time.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "frontend/errors.hpp"

// Debian's sequential MUMPS (inside Ipopt) exports stand-ins for MPI_Init, MPI_Comm_rank,
// MPI_Finalize and MPI_Wtime from its shared libraries, and the library first in the link order
// owns those names. Open MPI alone has the profiling names PMPI_*, so those three are called by
// them; every other MPI function used here exists in Open MPI only.

namespace safemotion::multistart {
namespace {

constexpr int kSeedTag = 1, kStopTag = 2, kReplyTag = 3;

// Waits for a message from SOURCE with TAG by MPI_Iprobe and short sleeps, not by a blocking
// receive: Open MPI's spins a core, which an idle rank would take from a solving one beside it.
MPI_Status wait_for(int source, int tag) {
  long pause_ns = 20000;
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) return status;
    const timespec pause{0, pause_ns};
    ::nanosleep(&pause, nullptr);
    pause_ns = std::min(2 * pause_ns, 1000000L);
  }
}

// The message PROBED announces (bytes: every message here is sent as MPI_BYTE).
std::string receive(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::string data(static_cast<std::size_t>(count), '\0');
  MPI_Recv(data.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return data;
}

void send(const std::string& data, int destination, int tag) {
  MPI_Send(data.data(), static_cast<int>(data.size()), MPI_BYTE, destination, tag, MPI_COMM_WORLD);
}

// Rank 0's view of the others: remote worker W is rank W + 1.
class Ranks : public RemoteWorkers {
 public:
  explicit Ranks(int size) : busy_(size - 1, false), released_(size - 1, false) {}

  int count() const override { return static_cast<int>(busy_.size()); }

  void give(int w, std::uint64_t seed) override {
    std::string data(sizeof seed, '\0');
    std::memcpy(data.data(), &seed, sizeof seed);
    send(data, w + 1, kSeedTag);
    busy_.at(w) = true;
  }

  void release(int w) override {
    if (released_.at(w)) return;
    send(std::string(), w + 1, kStopTag);
    released_[w] = true;
  }

  std::optional<Reply> take_reply() override {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kReplyTag, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) return std::nullopt;
    return take(status);
  }

  // The replies still due (their runs are lost: the batch is ending on an error), then a stop
  // for every rank, so that every rank reaches MPI_Finalize.
  void shut_down() {
    for (int w = 0; w < count(); ++w)
      if (busy_[w]) take(wait_for(w + 1, kReplyTag));
    for (int w = 0; w < count(); ++w) release(w);
  }

 private:
  Reply take(const MPI_Status& status) {
    const std::string data = receive(status);
    const int w = status.MPI_SOURCE - 1;
    if (data.empty() || w < 0 || w >= count())
      throw InternalError("multistart: a malformed reply from MPI rank " +
                          std::to_string(status.MPI_SOURCE));
    busy_[w] = false;
    return {w, {data[0], data.substr(1)}};
  }

  std::vector<bool> busy_, released_;
};

}  // namespace

struct MpiWorld::State {
  int rank = 0, size = 1;
  bool abandoned = false;
  std::unique_ptr<Ranks> ranks;  // rank 0 only
};

MpiWorld::MpiWorld() : state_(std::make_unique<State>()) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) throw InternalError("multistart: MPI is initialised already");
  PMPI_Init(nullptr, nullptr);
  PMPI_Comm_rank(MPI_COMM_WORLD, &state_->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &state_->size);
  if (state_->rank == 0) state_->ranks = std::make_unique<Ranks>(state_->size);
}

MpiWorld::~MpiWorld() {
  if (state_->abandoned) return;
  try {
    if (state_->ranks) state_->ranks->shut_down();
  } catch (...) {
    MPI_Abort(MPI_COMM_WORLD, 3);  // a rank that cannot be stopped would keep the job alive
  }
  PMPI_Finalize();
}

int MpiWorld::rank() const { return state_->rank; }
int MpiWorld::size() const { return state_->size; }

RemoteWorkers& MpiWorld::workers() {
  if (!state_->ranks) throw InternalError("multistart: only MPI rank 0 has workers");
  return *state_->ranks;
}

int MpiWorld::serve(const std::function<Job()>& setup) {
  Job job;
  std::string failure;
  try {
    job = setup();
  } catch (const std::exception& e) {
    failure = std::string(e.what()) + " (MPI rank " + std::to_string(state_->rank) + ")";
  }
  for (;;) {
    const MPI_Status status = wait_for(0, MPI_ANY_TAG);
    const std::string message = receive(status);
    if (status.MPI_TAG == kStopTag) return failure.empty() ? 0 : 2;
    std::uint64_t seed = 0;
    if (status.MPI_TAG != kSeedTag || message.size() != sizeof seed)
      throw InternalError("multistart: a malformed message from MPI rank 0");
    std::memcpy(&seed, message.data(), sizeof seed);
    const JobReply reply =
        failure.empty() ? run_job(job, seed) : JobReply{JobReply::kUserError, failure};
    send(std::string(1, reply.kind) + reply.payload, 0, kReplyTag);
  }
}

void MpiWorld::abandon() { state_->abandoned = true; }

}  // namespace safemotion::multistart
