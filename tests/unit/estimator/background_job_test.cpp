// BackgroundJob: runs its job off the calling thread, hands results over at Wait, and rethrows.
#include "estimator/background_job.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace sextant::estimator {
namespace {

TEST(BackgroundJob, RunsEachJobOffTheCallerAndHandsItsWritesOverAtWait) {
  BackgroundJob job;
  EXPECT_FALSE(job.pending());
  job.Wait();  // nothing started: returns at once
  std::vector<int> order;
  std::thread::id ran_on;
  for (int k = 0; k < 50; ++k) {
    job.Start([&order, &ran_on, k] {
      order.push_back(k);  // not synchronised: only Start/Wait order the accesses
      ran_on = std::this_thread::get_id();
    });
    EXPECT_TRUE(job.pending());
  }
  job.Wait();  // each Start waited for the previous job
  EXPECT_FALSE(job.pending());
  ASSERT_EQ(order.size(), 50U);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(order[static_cast<std::size_t>(k)], k);
  EXPECT_NE(ran_on, std::this_thread::get_id());
}

TEST(BackgroundJob, RethrowsTheJobsExceptionOnceAtWait) {
  BackgroundJob job;
  job.Start([] { throw std::runtime_error("insert failed"); });
  EXPECT_THROW(job.Wait(), std::runtime_error);
  EXPECT_NO_THROW(job.Wait());  // reported once
  int value = 0;
  job.Start([&value] { value = 7; });  // still usable
  job.Wait();
  EXPECT_EQ(value, 7);
}

TEST(BackgroundJob, DestructorWaitsForARunningJob) {
  int value = 0;
  {
    BackgroundJob job;
    job.Start([&value] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      value = 1;
    });
  }
  EXPECT_EQ(value, 1);
}

}  // namespace
}  // namespace sextant::estimator
