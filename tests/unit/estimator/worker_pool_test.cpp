// The matcher's persistent threads: every task of every job runs exactly once, task t always on
// the same thread, the caller takes task 0, errors come back to the caller.
#include "estimator/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace sextant::estimator {
namespace {

TEST(WorkerPool, RunsEachTaskOnceOnAFixedThreadJobAfterJob) {
  WorkerPool pool(3);
  ASSERT_EQ(pool.size(), 3U);
  std::vector<std::thread::id> first(3);
  for (int job = 0; job < 500; ++job) {
    std::vector<int> runs(3, 0);
    std::vector<std::thread::id> ids(3);
    pool.Run(3, [&](std::size_t t) {
      ++runs[t];
      ids[t] = std::this_thread::get_id();
    });
    EXPECT_EQ(runs, (std::vector<int>{1, 1, 1})) << "job " << job;
    EXPECT_EQ(ids[0], std::this_thread::get_id());
    if (job == 0) first = ids;
    EXPECT_EQ(ids, first) << "job " << job;
  }
  EXPECT_NE(first[1], first[2]);
  EXPECT_NE(first[1], first[0]);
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

TEST(WorkerPool, AnExceptionInAWorkerReachesTheCallerAndThePoolKeepsWorking) {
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
