// One job's outcome as a worker sends it back, whatever carries it (a pipe from a forked worker,
// worker_pool.hpp; an MPI message from another rank, mpi_world.hpp): a kind and a payload, the
// job's reply (for a multistart, the run's CSV row) or an exception's message.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace safemotion::multistart {

/// What a worker runs for each seed: the reply text. A UserError it throws (an input error, the
/// same for every seed) ends the batch; any other exception is that seed's outcome.
using Job = std::function<std::string(std::uint64_t seed)>;

struct JobReply {
  static constexpr char kResult = 'R';     // payload: the job's reply
  static constexpr char kUserError = 'U';  // payload: the UserError's message
  static constexpr char kError = 'E';      // payload: another exception's what()
  char kind = kResult;
  std::string payload;
};

/// Runs JOB for SEED and catches what it throws, as a reply.
JobReply run_job(const Job& job, std::uint64_t seed);

}  // namespace safemotion::multistart
