// The C ABI's live IMU source end to end: a pseudo-terminal plays an Xsens MTi (as in
// tests/e2e/imu) and the plain-C program imu_source_c reads it through libsextant, by poll and by
// the reader thread's callback, checking order, counters and the start/stop rules.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>
#include <thread>

#include "sextant.h"
#include "support/command_lines.hpp"
#include "unit/imu/frames.hpp"
#include "unit/imu/pty.hpp"
#include "unit/imu/xsens_device_simulator.hpp"

namespace sextant {
namespace {

TEST(CApiImuSource, CProgramReadsASimulatedXsensByPollAndByCallback) {
  imu_test::Pty pty;
  ASSERT_GE(pty.master, 0);
  imu_test::XsensDeviceSimulator device(pty);
  const std::string spec = "'serial:" + pty.slave + "?protocol=xsens&baud=921600'";
  const testing::CommandLines run = testing::RunCommandLines(std::string(SEXTANT_IMU_SOURCE_C) + " " + spec);
  ASSERT_EQ(run.exit_code, 0) << "see the FAILED lines on stderr";
  ASSERT_EQ(run.lines.size(), 1u);
  unsigned long polled = 0, started = 0, total = 0;
  ASSERT_EQ(std::sscanf(run.lines[0].c_str(), "polled=%lu started=%lu total=%lu", &polled, &started, &total), 3)
      << run.lines[0];
  EXPECT_GE(polled, 50u);
  EXPECT_GE(started, 200u);
  EXPECT_GE(total, polled + started);
}

// The example tools/examples/imu_print.c: COUNT CSV rows, consecutive (accel x = frame counter).
TEST(CApiImuSource, ExampleImuPrintPrintsTheSamples) {
  imu_test::Pty pty;
  ASSERT_GE(pty.master, 0);
  imu_test::XsensDeviceSimulator device(pty);
  const std::string spec = "'serial:" + pty.slave + "?protocol=xsens&baud=921600'";
  const testing::CommandLines run =
      testing::RunCommandLines(std::string(SEXTANT_EXAMPLE_IMU_PRINT) + " " + spec + " 120 2>/dev/null");
  ASSERT_EQ(run.exit_code, 0);
  ASSERT_EQ(run.lines.size(), 121u);
  EXPECT_EQ(run.lines[0], "t_ns,gx,gy,gz,ax,ay,az");
  double previous_x = 0.0;
  long long previous_t = 0;
  for (std::size_t i = 1; i < run.lines.size(); ++i) {
    long long t = 0;
    double g[3] = {}, a[3] = {};
    ASSERT_EQ(std::sscanf(run.lines[i].c_str(), "%lld,%lf,%lf,%lf,%lf,%lf,%lf", &t, &g[0], &g[1], &g[2], &a[0], &a[1],
                          &a[2]),
              7)
        << run.lines[i];
    if (i > 1) {
      EXPECT_EQ(a[0], previous_x + 1.0) << "row " << i;
      EXPECT_GT(t, previous_t) << "row " << i;
    }
    EXPECT_NEAR(g[0], 0.25, 1e-6);
    EXPECT_NEAR(a[2], 9.81, 1e-5);
    previous_x = a[0];
    previous_t = t;
  }
}

TEST(CApiImuSource, CProgramFailsWhenTheDeviceSendsNothing) {
  imu_test::Pty pty;  // a port that never speaks: the program must notice, not pass vacuously
  ASSERT_GE(pty.master, 0);
  const std::string spec = "'serial:" + pty.slave + "?protocol=xsens&baud=921600'";
  const testing::CommandLines run =
      testing::RunCommandLines(std::string(SEXTANT_IMU_SOURCE_C) + " " + spec + " 2>/dev/null");
  EXPECT_EQ(run.exit_code, 1);
}

std::uint64_t Counter(sextant_imu_source* source, const std::string& name) {
  std::vector<sextant_counter> list(64);
  size_t count = 0;
  EXPECT_EQ(sextant_imu_source_counters(source, list.data(), list.size(), &count), SEXTANT_OK);
  for (size_t i = 0; i < count; ++i) {
    if (name == list[i].name) return list[i].count;
  }
  ADD_FAILURE() << "no counter " << name;
  return 0;
}

struct Received {
  std::mutex mutex;
  std::size_t count = 0;
};

void CountSample(void* user_data, const sextant_imu_sample*) {
  auto* r = static_cast<Received*>(user_data);
  std::lock_guard<std::mutex> lock(r->mutex);
  ++r->count;
}

// Unplugging (the pty master closes) while started is counted and is not an error: the reader
// keeps trying to reopen, stop returns OK, destroy is clean.
TEST(CApiImuSource, AnUnplugWhileStartedIsCountedNotAnError) {
  auto pty = std::make_unique<imu_test::Pty>();
  ASSERT_GE(pty->master, 0);
  const std::string spec = "serial:" + pty->slave + "?protocol=xsens&baud=921600";
  sextant_imu_source* source = nullptr;
  ASSERT_EQ(sextant_imu_source_open(spec.c_str(), nullptr, &source), SEXTANT_OK) << sextant_last_error_message();
  Received received;
  {
    imu_test::XsensDeviceSimulator device(*pty);
    ASSERT_EQ(sextant_imu_source_start(source, CountSample, &received), SEXTANT_OK);
    for (int i = 0; i < 500 && Counter(source, "delivered") < 50; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  pty.reset();  // the device goes away
  for (int i = 0; i < 500 && Counter(source, "disconnects") == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_GE(Counter(source, "disconnects"), 1u);
  EXPECT_EQ(Counter(source, "connected"), 0u);
  EXPECT_EQ(Counter(source, "running"), 1u);  // still trying to reopen
  EXPECT_EQ(sextant_imu_source_stop(source), SEXTANT_OK) << sextant_last_error_message();
  EXPECT_GE(received.count, 50u);
  EXPECT_EQ(Counter(source, "delivered"), received.count);
  sextant_imu_source_destroy(source);
}

}  // namespace
}  // namespace sextant
