// EvaluationThreads: every task once, on the threads it has, exceptions back to the caller, and
// no run within a run.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <vector>

#include "frontend/errors.hpp"
#include "runtime/planner/evaluation_threads.hpp"

namespace safemotion::planner {
namespace {

TEST(EvaluationThreads, EveryTaskRunsOnceOnOneOfItsThreads) {
  for (int threads : {1, 2, 4}) {
    EvaluationThreads pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int count : {0, 1, 3, 257}) {
      std::vector<std::atomic<int>> runs(static_cast<size_t>(count));
      std::vector<int> thread_of(static_cast<size_t>(count), -1);
      pool.run(count, [&](int i, int thread) {
        ++runs[static_cast<size_t>(i)];
        thread_of[static_cast<size_t>(i)] = thread;
      });
      for (int i = 0; i < count; ++i) {
        EXPECT_EQ(runs[static_cast<size_t>(i)], 1) << threads << " threads, task " << i;
        EXPECT_GE(thread_of[static_cast<size_t>(i)], 0);
        EXPECT_LT(thread_of[static_cast<size_t>(i)], threads);
      }
    }
  }
}

TEST(EvaluationThreads, TheWorkersTakeTasksToo) {
  // Tasks that wait for each other can only finish when both threads run them.
  EvaluationThreads pool(2);
  std::atomic<int> arrived{0};
  std::set<int> threads;
  std::vector<int> thread_of(2, -1);
  pool.run(2, [&](int i, int thread) {
    thread_of[static_cast<size_t>(i)] = thread;
    ++arrived;
    while (arrived < 2) {
    }
  });
  threads.insert(thread_of.begin(), thread_of.end());
  EXPECT_EQ(threads, (std::set<int>{0, 1}));
}

TEST(EvaluationThreads, TheFirstExceptionReachesTheCallerAndThePoolServesAgain) {
  EvaluationThreads pool(2);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.run(100,
                        [&](int i, int) {
                          ++ran;
                          if (i == 5) throw std::invalid_argument("task 5");
                        }),
               std::invalid_argument);
  std::atomic<int> again{0};
  pool.run(10, [&](int, int) { ++again; });
  EXPECT_EQ(again, 10);
}

TEST(EvaluationThreads, ARunWithinARunIsAnInternalError) {
  EvaluationThreads pool(2);
  EXPECT_THROW(pool.run(2, [&](int, int) { pool.run(1, [](int, int) {}); }), InternalError);
  std::atomic<int> again{0};
  pool.run(3, [&](int, int) { ++again; });
  EXPECT_EQ(again, 3);
}

TEST(EvaluationThreads, RefusesFewerThanOneThread) {
  EXPECT_THROW(EvaluationThreads(0), std::invalid_argument);
}

}  // namespace
}  // namespace safemotion::planner
