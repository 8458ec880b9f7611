#include "runtime/multistart/job_reply.hpp"

#include <exception>

#include "frontend/errors.hpp"

namespace safemotion::multistart {

JobReply run_job(const Job& job, std::uint64_t seed) {
  JobReply reply;
  try {
    reply.payload = job(seed);
  } catch (const UserError& e) {
    reply = {JobReply::kUserError, e.what()};
  } catch (const std::exception& e) {
    reply = {JobReply::kError, e.what()};
  } catch (...) {
    reply = {JobReply::kError, "the job threw something that is not a std::exception"};
  }
  return reply;
}

}  // namespace safemotion::multistart
