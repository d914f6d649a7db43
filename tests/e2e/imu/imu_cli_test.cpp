// `sextant imu` and `sextant record --imu` end to end over a pseudo-terminal playing an Xsens
// MTi: the samples printed, and those recorded (read back with `decode --imu` and `info`), are
// the device's frames, in order, each once.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/command_lines.hpp"
#include "unit/imu/frames.hpp"
#include "unit/imu/pty.hpp"
#include "unit/imu/xsens_device_simulator.hpp"

namespace sextant {
namespace {

std::vector<std::string> RunLines(const std::string& command) { return testing::RunCommandLines(command).lines; }

std::vector<double> Fields(const std::string& row) {
  std::vector<double> v;
  std::stringstream ss(row);
  std::string cell;
  while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
  return v;
}

// Rows after the header: accel x counts up by one from row to row, gyro and gravity as sent.
void ExpectConsecutiveSamples(const std::vector<std::string>& lines, std::size_t at_least) {
  ASSERT_GE(lines.size(), at_least + 1);
  EXPECT_EQ(lines[0], "t_ns,gx,gy,gz,ax,ay,az");
  double previous_x = -1.0;
  long long previous_t = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<double> f = Fields(lines[i]);
    ASSERT_EQ(f.size(), 7u) << lines[i];
    const long long t = std::stoll(lines[i].substr(0, lines[i].find(',')));
    if (i > 1) {
      EXPECT_EQ(f[4], previous_x + 1.0) << "row " << i;
      EXPECT_GT(t, previous_t) << "row " << i;
    }
    EXPECT_NEAR(f[1], 0.25, 1e-6);
    EXPECT_NEAR(f[3], 1.0, 1e-6);
    EXPECT_NEAR(f[6], 9.81, 1e-5);
    previous_x = f[4];
    previous_t = t;
  }
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const long long now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
  EXPECT_LT(std::llabs(previous_t - now_ns), 60LL * 1'000'000'000) << "times on the epoch clock";
}

std::string Source(const imu_test::Pty& pty) { return "'serial:" + pty.slave + "?protocol=xsens&baud=921600'"; }

TEST(ImuCli, PrintsTheDevicesSamples) {
  imu_test::Pty pty;
  ASSERT_GE(pty.master, 0);
  imu_test::XsensDeviceSimulator device(pty);
  const auto lines = RunLines(std::string(SEXTANT_CLI) + " imu " + Source(pty) + " --count 200 2>/dev/null");
  ASSERT_EQ(lines.size(), 201u);
  ExpectConsecutiveSamples(lines, 200);
}

TEST(ImuCli, RecordsTheDevicesSamples) {
  imu_test::Pty pty;
  ASSERT_GE(pty.master, 0);
  const std::string rec = std::string(SEXTANT_TEST_OUTPUT_DIR) + "/imu_record.pcap";
  std::filesystem::remove(rec);
  {
    imu_test::XsensDeviceSimulator device(pty);
    const auto out = RunLines(std::string(SEXTANT_CLI) + " record -o " + rec + " --imu " + Source(pty) +
                              " --duration 1.5 2>&1");
    bool summary = false;
    for (const auto& l : out) summary = summary || l.find("imu0 serial:") != std::string::npos;
    EXPECT_TRUE(summary) << "record's summary names the IMU";
  }
  const auto rows = RunLines(std::string(SEXTANT_CLI) + " decode --imu " + rec + " 2>/dev/null");
  ExpectConsecutiveSamples(rows, 500);  // ~1.5 s at 1 kHz, minus start-up
  const auto info = RunLines(std::string(SEXTANT_CLI) + " info " + rec);
  bool stream = false, sensor = false;
  for (const auto& l : info) {
    stream = stream || l.rfind("IMU stream 0: " + std::to_string(rows.size() - 1) + " samples", 0) == 0;
    sensor = sensor || l.find("sensor imu0: serial:") != std::string::npos;
  }
  EXPECT_TRUE(stream) << "info counts every recorded sample";
  EXPECT_TRUE(sensor) << "the metadata names the IMU source";
}

}  // namespace
}  // namespace sextant
