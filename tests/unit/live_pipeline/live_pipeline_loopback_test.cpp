// The pipeline on a loopback socket with IMU records: samples arrive in order with their kernel
// receive times, a silence is reported as lost and then back, and the recording it writes gives
// the same samples when read back as a capture.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "sextant/drivers/capture_source.hpp"
#include "sextant/drivers/live_pipeline.hpp"
#include "sextant/drivers/recording_format.hpp"
#include "sextant/drivers/replay.hpp"

namespace sextant::drivers {
namespace {

struct Received {
  std::vector<ImuSample> imu;
  std::vector<LiveEvent::Kind> notices;
};

// Pops until `want` samples came (or 5 s passed).
void PopSamples(LivePipeline* p, std::size_t want, Received* r) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  LiveEvent e;
  while (r->imu.size() < want && std::chrono::steady_clock::now() < deadline) {
    if (!p->Next(&e, 20).ok()) continue;
    if (e.kind != LiveEvent::Kind::kData) {
      r->notices.push_back(e.kind);
    } else if (e.data.kind == CaptureEvent::Kind::kImu) {
      r->imu.push_back(e.data.imu);
    }
  }
}

void SendSamples(UdpSender* sender, std::uint16_t port, int first, int count) {
  for (int i = first; i < first + count; ++i) {
    ImuRecord r;
    r.gyro = {0.001 * i, 0.0, 0.0};
    r.accel = {0.0, 0.0, 9.81};
    r.sample_counter = static_cast<std::uint64_t>(i);
    const std::vector<std::uint8_t> payload = EncodeImuRecord(r);
    ASSERT_TRUE(sender->Send(Endpoint::Ipv4(127, 0, 0, 1, port), payload.data(), payload.size()).ok());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// One loopback UDP source on `port` (0: the kernel picks one).
LiveUdpSource LoopbackSource(std::uint16_t port, bool imu_records) {
  LiveUdpSource u;
  u.bind_address = "127.0.0.1";
  u.port = port;
  u.imu_records = imu_records;
  return u;
}

TEST(LivePipelineLoopback, ImuRecordsSilenceAndRecording) {
  const std::string rec = (std::filesystem::temp_directory_path() /
                           ("sextant_live_" + std::to_string(::getpid()) + ".pcap")).string();
  LivePipelineOptions o;
  LiveUdpSource u = LoopbackSource(0, true);
  u.receive_buffer_bytes = 1 << 20;
  o.udp.push_back(u);
  o.imu_timeout_ns = 250 * kNanosecondsPerMillisecond;  // well above a loaded sender's stalls
  o.record_path = rec;
  o.logger = Logger::Silent();
  Result<std::unique_ptr<LivePipeline>> p = LivePipeline::Start(o);
  ASSERT_TRUE(p) << p.status().ToString();
  const std::uint16_t port = (*p)->local_ports().at(0);
  ASSERT_NE(port, 0);
  Result<std::unique_ptr<UdpSender>> sender = UdpSender::Open();
  ASSERT_TRUE(sender);

  Received r;
  SendSamples(sender->get(), port, 0, 20);
  PopSamples(p->get(), 20, &r);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // silence beyond imu_timeout
  SendSamples(sender->get(), port, 20, 20);
  PopSamples(p->get(), 40, &r);
  (*p)->Stop();
  LiveEvent e;
  Status st;
  while ((st = (*p)->Next(&e, 100)).ok() || st.code() == StatusCode::kTimeout) {}
  EXPECT_EQ(st.code(), StatusCode::kEndOfStream) << st.ToString();

  ASSERT_EQ(r.imu.size(), 40u);
  for (std::size_t i = 0; i < r.imu.size(); ++i) {
    EXPECT_DOUBLE_EQ(r.imu[i].gyro[0], 0.001 * static_cast<double>(i));
    if (i > 0) {
      EXPECT_GE(r.imu[i].t, r.imu[i - 1].t);
    }
  }
  EXPECT_GT(r.imu[20].t - r.imu[19].t, 600 * kNanosecondsPerMillisecond) << "kernel receive times";
  EXPECT_EQ(r.notices, (std::vector<LiveEvent::Kind>{LiveEvent::Kind::kImuLost, LiveEvent::Kind::kImuBack}));
  const LivePipelineStats stats = (*p)->stats();
  EXPECT_EQ(stats.imu_losses, 1u);
  EXPECT_EQ(stats.imu_samples, 40u);
  EXPECT_EQ(stats.recorded, 40u);
  p->reset();

  // The recording read as a capture gives the very samples the pipeline delivered.
  Result<std::unique_ptr<CaptureSource>> capture = CaptureSource::Open(rec);
  ASSERT_TRUE(capture) << capture.status().ToString();
  std::vector<ImuSample> offline;
  CaptureEvent ce;
  while ((*capture)->Next(&ce).ok()) {
    if (ce.kind == CaptureEvent::Kind::kImu) offline.push_back(ce.imu);
  }
  ASSERT_EQ(offline.size(), r.imu.size());
  for (std::size_t i = 0; i < offline.size(); ++i) {
    EXPECT_EQ(offline[i].t, r.imu[i].t);
    EXPECT_EQ(offline[i].gyro, r.imu[i].gyro);
    EXPECT_EQ(offline[i].accel, r.imu[i].accel);
  }
  std::filesystem::remove(rec);
}

TEST(LivePipelineLoopback, PortInUseFailsAtStart) {
  LivePipelineOptions o;
  o.udp.push_back(LoopbackSource(0, false));
  Result<std::unique_ptr<LivePipeline>> first = LivePipeline::Start(o);
  ASSERT_TRUE(first);
  o.udp[0].port = (*first)->local_ports().at(0);
  Result<std::unique_ptr<LivePipeline>> second = LivePipeline::Start(o);
  ASSERT_FALSE(second);
  EXPECT_NE(second.status().message().find(std::to_string(o.udp[0].port)), std::string::npos)
      << second.status().ToString();
}

// A LiDAR socket on a record port would have its data read as records (the CI failure of
// 2026-12-13: a LiDAR port drawn at random was 47800 and every scan became an undecodable IMU
// record). Refused at start, saying which port and why; an IMU-record port may be 47800.
TEST(LivePipelineLoopback, SensorDataOnARecordPortIsRefused) {
  for (const std::uint16_t port : {kRecordingImuPort, kRecordingMetadataPort}) {
    for (const bool imu_records : {false, true}) {
      if (port == kRecordingImuPort && imu_records) continue;  // allowed: binds, checked below
      LivePipelineOptions o;
      o.udp.push_back(LoopbackSource(port, imu_records));
      Result<std::unique_ptr<LivePipeline>> p = LivePipeline::Start(o);
      ASSERT_FALSE(p) << port;
      EXPECT_EQ(p.status().code(), StatusCode::kInvalidArgument);
      EXPECT_NE(p.status().message().find("127.0.0.1:" + std::to_string(port)), std::string::npos)
          << p.status().ToString();
      EXPECT_NE(p.status().message().find(port == kRecordingImuPort ? "IMU record port" : "metadata record port"),
                std::string::npos)
          << p.status().ToString();
    }
  }
  LivePipelineOptions imu;
  imu.udp.push_back(LoopbackSource(kRecordingImuPort, true));
  imu.logger = Logger::Silent();
  Result<std::unique_ptr<LivePipeline>> p = LivePipeline::Start(imu);
  // The port may be taken by another process; anything but the record-port refusal is fine.
  if (!p) {
    EXPECT_EQ(p.status().message().find("record port"), std::string::npos) << p.status().ToString();
  }
}

TEST(LivePipelineLoopback, NoSourceIsAnError) {
  LivePipelineOptions none;
  Result<std::unique_ptr<LivePipeline>> p = LivePipeline::Start(none);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sextant::drivers
