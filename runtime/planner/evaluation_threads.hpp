// Threads that share one evaluation of the planner's program (PlannerNlp): the safe rows'
// enclosures sub-interval by sub-interval, the Jacobian's gradients point by point. Ipopt asks for
// one evaluation at a time, and almost all of a safe solve's time is spent in them
// (docs/PERFORMANCE.md), so one solve uses the machine's cores.
//
// Every task writes its own results only, and each task's arithmetic does not depend on which
// thread runs it: a plan is the same to the bit with any number of threads.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace safemotion::planner {

class EvaluationThreads {
 public:
  /// THREADS in all, the caller of run() included (THREADS - 1 are started here; 1: none).
  /// Throws std::invalid_argument when THREADS < 1.
  explicit EvaluationThreads(int threads);
  ~EvaluationThreads();
  EvaluationThreads(const EvaluationThreads&) = delete;
  EvaluationThreads& operator=(const EvaluationThreads&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// Calls TASK(i, thread) once for each i in [0, COUNT), on the caller's thread (thread 0) and
  /// the others (1 .. size() - 1), and returns when all have returned. Once an exception is
  /// caught no task is handed out (one already taken may still start), and the first exception
  /// caught is rethrown here. One run at a time: a run from
  /// within a task, or from two threads at once, is an InternalError.
  void run(int count, const std::function<void(int task, int thread)>& task);

 private:
  void work(int thread);
  void drain(int thread);
  void stop_workers();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const std::function<void(int, int)>* task_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;                  // workers still in this run
  unsigned long generation_ = 0;  // one per run: how a worker tells a new run from a spurious wake
  bool stop_ = false;
  std::atomic<bool> running_{false};
  std::exception_ptr error_;
};

}  // namespace safemotion::planner
