#include "runtime/planner/evaluation_threads.hpp"

#include <stdexcept>
#include <string>

#include "frontend/errors.hpp"

namespace safemotion::planner {

EvaluationThreads::EvaluationThreads(int threads) {
  if (threads < 1)
    throw std::invalid_argument("evaluation threads: " + std::to_string(threads) + " (at least 1)");
  // A thread started here inherits this thread's floating-point environment (POSIX), the one
  // the planner checks.
  try {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
  } catch (...) {  // a thread that could not start: stop those that did
    stop_workers();
    throw;
  }
}

void EvaluationThreads::stop_workers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
  workers_.clear();
}

EvaluationThreads::~EvaluationThreads() { stop_workers(); }

void EvaluationThreads::run(int count, const std::function<void(int, int)>& task) {
  if (running_.exchange(true)) throw InternalError("evaluation threads: a run within a run");
  struct Done {
    std::atomic<bool>& flag;
    ~Done() { flag = false; }
  } done{running_};
  if (workers_.empty() || count <= 1) {
    for (int i = 0; i < count; ++i) task(i, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    count_ = count;
    next_ = 0;
    error_ = nullptr;
    busy_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [this] { return busy_ == 0; });
    task_ = nullptr;
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

void EvaluationThreads::drain(int thread) {
  for (int i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) {
    try {
      (*task_)(i, thread);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      next_ = count_;
    }
  }
}

void EvaluationThreads::work(int thread) {
  unsigned long seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain(thread);
    std::lock_guard<std::mutex> lock(mutex_);
    if (--busy_ == 0) finished_.notify_one();
  }
}

}  // namespace safemotion::planner
