// The engine's persistent threads: every task of every job runs exactly once, on whichever thread
// claims it first (the caller included, so a late worker does not hold it up), tasks run
// concurrently, errors come back to the caller.
#include "estimator/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace sextant::estimator {
namespace {

TEST(WorkerPool, RunsEachTaskOnceJobAfterJob) {
  WorkerPool pool(3);
  ASSERT_EQ(pool.size(), 3U);
  for (int job = 0; job < 500; ++job) {
    std::vector<std::atomic<int>> runs(3);
    pool.Run(3, [&](std::size_t t) { ++runs[t]; });
    for (std::size_t t = 0; t < 3; ++t) EXPECT_EQ(runs[t].load(), 1) << "job " << job << " task " << t;
  }
}

// Tasks run in parallel: task 0 can wait for task 1 to start (a worker or the caller takes it,
// whichever of them is not running task 0), and it does not deadlock.
TEST(WorkerPool, TasksRunConcurrently) {
  WorkerPool pool(2);
  for (int job = 0; job < 50; ++job) {
    std::atomic<bool> started{false};
    bool saw = false;
    pool.Run(2, [&](std::size_t t) {
      if (t == 1) {
        started = true;
        return;
      }
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (!started && std::chrono::steady_clock::now() < until) std::this_thread::yield();
      saw = started;
    });
    EXPECT_TRUE(saw) << "job " << job;
  }
}

// The caller takes tasks no worker has started (a late worker never holds it up), and a worker
// takes tasks while the caller is busy: task 1 runs on both kinds of thread over the jobs, and
// per-task results reduced in task order are the same in every job all the same.
TEST(WorkerPool, TaskToThreadVariesButTaskOrderReductionsDoNot) {
  WorkerPool pool(2);
  const std::thread::id caller = std::this_thread::get_id();
  int task1_on_caller = 0;
  int task1_on_worker = 0;
  const auto partial = [](std::size_t t) {
    double sum = 0.0;
    for (int i = 1; i <= 1000; ++i) sum += 1.0 / (static_cast<double>(t) * 1000.0 + i);
    return sum;
  };
  const double expected = partial(0) + partial(1);
  for (int job = 0; job < 400; ++job) {
    std::vector<double> part(2, 0.0);
    std::vector<std::thread::id> ids(2);
    pool.Run(2, [&](std::size_t t) {
      ids[t] = std::this_thread::get_id();
      if (t == 0 && job % 2 == 1) std::this_thread::sleep_for(std::chrono::milliseconds(2));
      part[t] = partial(t);
    });
    EXPECT_EQ(part[0] + part[1], expected) << "job " << job;
    if (ids[1] == caller) ++task1_on_caller;
    if (ids[1] != caller) ++task1_on_worker;
  }
  EXPECT_GT(task1_on_caller, 0);
  EXPECT_GT(task1_on_worker, 0);
}

TEST(WorkerPool, FewerTasksThanThreadsLeavesTheRestIdle) {
  WorkerPool pool(4);
  std::atomic<int> calls{0};
  pool.Run(2, [&](std::size_t t) {
    EXPECT_LT(t, 2U);
    ++calls;
  });
  EXPECT_EQ(calls.load(), 2);
  pool.Run(0, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls.load(), 2);
  pool.Run(9, [&](std::size_t) { ++calls; });  // capped at the pool's size
  EXPECT_EQ(calls.load(), 6);
}

TEST(WorkerPool, OneThreadRunsInline) {
  WorkerPool pool(1);
  EXPECT_EQ(pool.size(), 1U);
  std::thread::id id;
  pool.Run(1, [&](std::size_t) { id = std::this_thread::get_id(); });
  EXPECT_EQ(id, std::this_thread::get_id());
}

TEST(WorkerPool, AnExceptionInATaskReachesTheCallerAndThePoolKeepsWorking) {
  WorkerPool pool(2);
  EXPECT_THROW(pool.Run(2, [](std::size_t t) {
                 if (t == 1) throw std::runtime_error("task 1");
               }),
               std::runtime_error);
  int sum = 0;
  std::vector<int> part(2, 0);
  pool.Run(2, [&](std::size_t t) { part[t] = static_cast<int>(t) + 1; });
  for (int v : part) sum += v;
  EXPECT_EQ(sum, 3);
}

}  // namespace
}  // namespace sextant::estimator
