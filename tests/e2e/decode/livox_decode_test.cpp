// `sextant decode` on Livox traffic: a Mid-360 capture built from the specification (SDK2 points
// on 56301, IMU on 56401, PTP time) decodes to exactly the points and IMU samples encoded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sextant/drivers/livox_encoder.hpp"
#include "sextant/drivers/pcap_writer.hpp"
#include "support/command_lines.hpp"

namespace sextant {
namespace {

constexpr TimeNs kT0 = 1'767'225'600'000'000'000;  // PTP time of the first packet
constexpr int kPackets = 30;                          // 10 ms apart: three 100 ms scans
constexpr int kPointsPerPacket = 96;

drivers::LivoxRawReturn PointOf(int packet, int i) {
  drivers::LivoxRawReturn r;
  r.x = 1000 + packet * 10 + i;  // mm
  r.y = -2000 + i * 7;
  r.z = 300 - i;
  r.reflectivity = static_cast<std::uint8_t>(i);
  return r;
}

drivers::Packet Datagram(TimeNs t, std::uint16_t src_port, std::uint16_t dst_port, std::vector<std::uint8_t> bytes) {
  drivers::Packet p;
  p.time = t;
  p.source = drivers::Endpoint::Ipv4(192, 168, 1, 12, src_port);
  p.destination = drivers::Endpoint::Ipv4(192, 168, 1, 50, dst_port);
  p.payload = std::move(bytes);
  return p;
}

std::vector<std::uint8_t> PointPacket(int k) {
  drivers::LivoxSdk2Packet packet;
  packet.header.udp_cnt = static_cast<std::uint16_t>(k);
  packet.header.time_interval = 100;  // 10 µs
  packet.header.time_type = static_cast<std::uint8_t>(drivers::LivoxSdk2TimeType::kPtp);
  packet.header.timestamp = static_cast<std::uint64_t>(kT0 + k * 10'000'000);
  for (int i = 0; i < kPointsPerPacket; ++i) packet.returns.push_back(PointOf(k, i));
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(drivers::EncodeLivoxSdk2(packet, {}, &bytes).ok());
  return bytes;
}

std::vector<std::uint8_t> ImuPacket(int k) {
  drivers::LivoxSdk2Packet packet;
  packet.header.data_type = static_cast<std::uint8_t>(drivers::LivoxSdk2DataType::kImu);
  packet.header.udp_cnt = static_cast<std::uint16_t>(k);
  packet.header.time_type = static_cast<std::uint8_t>(drivers::LivoxSdk2TimeType::kPtp);
  packet.header.timestamp = static_cast<std::uint64_t>(kT0 + k * 5'000'000);
  packet.imu.gyro = {0.01F * static_cast<float>(k), -0.02F, 0.5F};
  packet.imu.accel = {0.0F, 0.1F, 1.0F};  // g
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(drivers::EncodeLivoxSdk2(packet, {}, &bytes).ok());
  return bytes;
}

std::string WriteCapture(const std::string& name) {
  const std::string path = std::string(SEXTANT_TEST_OUTPUT_DIR) + "/" + name;
  auto writer = drivers::PcapWriter::Open(path);
  EXPECT_TRUE(writer.has_value()) << writer.status().ToString();
  for (int k = 0; k < kPackets; ++k) {
    const TimeNs t = kT0 + k * 10'000'000 + 1'000'000;
    EXPECT_TRUE((*writer)->WritePacket(Datagram(t, 56400, 56401, ImuPacket(2 * k))).ok());
    EXPECT_TRUE((*writer)->WritePacket(Datagram(t, 56300, 56301, PointPacket(k))).ok());
    EXPECT_TRUE((*writer)->WritePacket(Datagram(t + 5'000'000, 56400, 56401, ImuPacket(2 * k + 1))).ok());
  }
  EXPECT_TRUE((*writer)->Close().ok());
  return path;
}

struct CommandOutput {
  int exit_code = -1;
  std::vector<std::string> lines;
  std::string stderr_text;
};

CommandOutput RunCli(const std::string& args) {
  // One stderr file per test: ctest runs this binary's tests as parallel processes.
  const std::string err = std::string(SEXTANT_TEST_OUTPUT_DIR) + "/livox_decode_" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".stderr";
  const testing::CommandLines run = testing::RunCommandLines(std::string(SEXTANT_CLI) + " " + args + " 2>" + err);
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {run.exit_code, run.lines, text.str()};
}

// Column `index` as an integer (times in ns do not fit a double exactly).
long long IntField(const std::string& row, int index) {
  std::stringstream ss(row);
  std::string cell;
  for (int i = 0; i <= index; ++i) std::getline(ss, cell, ',');
  return std::stoll(cell);
}

std::vector<double> Fields(const std::string& row) {
  std::vector<double> v;
  std::stringstream ss(row);
  std::string cell;
  while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
  return v;
}

TEST(LivoxDecodeCli, PointsOfAMid360CaptureAsEncoded) {
  const CommandOutput out = RunCli("decode " + WriteCapture("mid360_points.pcap"));
  ASSERT_EQ(out.exit_code, 0) << out.stderr_text;
  ASSERT_EQ(out.lines.size(), 1u + kPackets * kPointsPerPacket) << out.stderr_text;
  EXPECT_EQ(out.lines[0], "scan,t_ns,x,y,z,intensity,ring,azimuth_deg,distance_m,return,laser,flags");
  for (std::size_t row = 1; row < out.lines.size(); ++row) {
    const int k = static_cast<int>((row - 1) / kPointsPerPacket);
    const int i = static_cast<int>((row - 1) % kPointsPerPacket);
    const std::vector<double> f = Fields(out.lines[row]);
    ASSERT_EQ(f.size(), 12u);
    const drivers::LivoxRawReturn want = PointOf(k, i);
    EXPECT_EQ(f[0], k / 10) << "scan of packet " << k;  // 100 ms windows on the PTP clock
    EXPECT_NEAR(f[2], want.x / 1000.0, 1e-6);
    EXPECT_NEAR(f[3], want.y / 1000.0, 1e-6);
    EXPECT_NEAR(f[4], want.z / 1000.0, 1e-6);
    EXPECT_EQ(f[5], want.reflectivity);
    const double distance = std::sqrt(f[2] * f[2] + f[3] * f[3] + f[4] * f[4]);
    EXPECT_NEAR(f[8], distance, 1e-3);
    double azimuth = std::atan2(-f[3], f[2]) * 180.0 / M_PI;  // clockwise from x, as Velodyne
    if (azimuth < 0.0) azimuth += 360.0;
    EXPECT_NEAR(f[7], azimuth, 1e-3);
    EXPECT_GT(f[7], 0.0);  // y < 0 lies clockwise of x: a small positive angle
    // PTP-synced device time is used as is: packet time + i × time_interval / dot_num.
    const double t_want = k * 10'000'000.0 + i * 10'000.0 / kPointsPerPacket;
    EXPECT_NEAR(static_cast<double>(IntField(out.lines[row], 1) - kT0), t_want, 1.0);
  }
  EXPECT_NE(out.stderr_text.find("Livox mid360 at 192.168.1.12"), std::string::npos) << out.stderr_text;
}

TEST(LivoxDecodeCli, ImuSamplesInSiUnits) {
  const CommandOutput out = RunCli("decode --imu " + WriteCapture("mid360_imu.pcap"));
  ASSERT_EQ(out.exit_code, 0) << out.stderr_text;
  ASSERT_EQ(out.lines.size(), 1u + 2 * kPackets) << out.stderr_text;
  EXPECT_EQ(out.lines[0], "t_ns,gx,gy,gz,ax,ay,az");
  for (std::size_t row = 1; row < out.lines.size(); ++row) {
    const int k = static_cast<int>(row - 1);
    const std::vector<double> f = Fields(out.lines[row]);
    ASSERT_EQ(f.size(), 7u);
    EXPECT_EQ(IntField(out.lines[row], 0) - kT0, k * 5'000'000LL);
    EXPECT_NEAR(f[1], 0.01 * k, 1e-6);
    EXPECT_NEAR(f[6], 9.80665, 1e-5) << "accelerometer g → m/s²";
    EXPECT_NEAR(f[5], 0.980665, 1e-5);
  }
  EXPECT_NE(out.stderr_text.find("60 IMU samples, 0 IMU records rejected"), std::string::npos) << out.stderr_text;
}

TEST(LivoxDecodeCli, Sdk1WithoutAModelIsSkippedWithAHint) {
  drivers::LivoxSdk1Packet packet;
  packet.header.data_type = static_cast<std::uint8_t>(drivers::LivoxSdk1DataType::kCartesian);
  packet.returns.resize(100);
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(drivers::EncodeLivoxSdk1(packet, &bytes).ok());
  const std::string path = std::string(SEXTANT_TEST_OUTPUT_DIR) + "/sdk1.pcap";
  auto writer = drivers::PcapWriter::Open(path);
  ASSERT_TRUE(writer.has_value());
  ASSERT_TRUE((*writer)->WritePacket(Datagram(kT0, 60001, 60001, bytes)).ok());
  ASSERT_TRUE((*writer)->Close().ok());
  const CommandOutput out = RunCli("decode " + path);
  EXPECT_EQ(out.exit_code, 0);
  EXPECT_NE(out.stderr_text.find("1 Livox SDK1-shaped packets skipped"), std::string::npos) << out.stderr_text;
  const CommandOutput avia = RunCli("decode --model avia " + path);
  EXPECT_EQ(avia.exit_code, 0) << avia.stderr_text;
  EXPECT_NE(avia.stderr_text.find("Livox avia"), std::string::npos) << avia.stderr_text;
}

}  // namespace
}  // namespace sextant
