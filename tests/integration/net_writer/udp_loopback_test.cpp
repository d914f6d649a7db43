// UdpReceiver and paced replay over loopback: every packet intact, in order, with pacing error.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <thread>
#include <vector>

#include "capture_check.hpp"
#include "sextant/drivers/live_pipeline.hpp"  // LiveClockNow: the clock kernel stamps use
#include "sextant/drivers/replay.hpp"
#include "sextant/drivers/udp_receiver.hpp"
#include "support/shared_data.hpp"

namespace sd = sextant::drivers;
namespace st = sextant::testing;
using sextant::Status;
using sextant::StatusCode;
using sextant::TimeNs;

namespace {

sd::Endpoint Loopback(std::uint16_t port) {
  sd::Endpoint e;
  e.address = {127, 0, 0, 1};
  e.port = port;
  return e;
}

std::unique_ptr<sd::UdpReceiver> OpenReceiver(std::uint16_t port = 0) {
  sd::UdpReceiverOptions o;
  o.bind_address = "127.0.0.1";
  o.port = port;
  auto r = sd::UdpReceiver::Open(o);
  EXPECT_TRUE(r) << r.status().ToString();
  return r ? std::move(*r) : nullptr;
}

// Receives until `count` datagrams arrived or `idle_ms` passed without any.
std::vector<sd::Packet> ReceiveAll(sd::UdpReceiver* r, std::size_t count, int idle_ms = 2000) {
  std::vector<sd::Packet> got;
  while (got.size() < count) {
    Status s = r->Receive(&got, idle_ms);
    if (s.code() == StatusCode::kTimeout) break;
    EXPECT_TRUE(s.ok()) << s.ToString();
  }
  return got;
}

// The packets of a real capture (Ethernet/IPv4/UDP), read with libpcap.
std::vector<sd::Packet> LoadCapture(const std::string& path) {
  std::vector<sd::Packet> packets;
  for (const auto& rec : st::ReadPcapWithLibpcap(path)) {
    sd::Packet p;
    p.time = rec.time_ns;
    p.payload = st::UdpPayloadOf(rec.frame);
    p.destination.port = static_cast<std::uint16_t>((rec.frame[36] << 8) | rec.frame[37]);
    p.index = packets.size();
    packets.push_back(std::move(p));
  }
  return packets;
}

TEST(UdpReceiver, ReceivesBatchesWithKernelTimestampsAndDestination) {
  auto receiver = OpenReceiver();
  ASSERT_TRUE(receiver);
  auto sender = sd::UdpSender::Open();
  ASSERT_TRUE(sender);
  const TimeNs before = sd::LiveClockNow();
  for (std::uint8_t i = 0; i < 100; ++i) {
    std::vector<std::uint8_t> payload(1206, i);
    ASSERT_TRUE((*sender)->Send(Loopback(receiver->local_port()), payload.data(), payload.size()).ok());
  }
  const auto got = ReceiveAll(receiver.get(), 100);
  const TimeNs after = sd::LiveClockNow();
  ASSERT_EQ(got.size(), 100u);
  // Kernel stamps are CLOCK_REALTIME, which may step (NTP, a VM's clock sync: CI once saw one
  // 0.42 ms earlier than its predecessor): each must lie between the test's own readings before
  // sending and after receiving, give or take a second, not follow its predecessor.
  constexpr TimeNs kClockStep = 1'000'000'000;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].payload, std::vector<std::uint8_t>(1206, static_cast<std::uint8_t>(i)));
    EXPECT_EQ(got[i].destination, Loopback(receiver->local_port()));
    EXPECT_EQ(got[i].source.address[0], 127);
    EXPECT_EQ(got[i].index, i);
    EXPECT_GE(got[i].time, before - kClockStep) << "datagram " << i;
    EXPECT_LE(got[i].time, after + kClockStep) << "datagram " << i;
  }
  EXPECT_EQ(receiver->stats().timestamp_fallbacks, 0u);
  EXPECT_GT(got[0].time, 1'600'000'000'000'000'000);  // CLOCK_REALTIME ns
  EXPECT_LT(receiver->stats().batches, 100u);          // recvmmsg took several at once
  EXPECT_EQ(receiver->stats().kernel_drops, 0u);
}

TEST(UdpReceiver, OversizeDatagramIsCountedNotDelivered) {
  sd::UdpReceiverOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  o.max_datagram_bytes = 100;
  auto receiver = sd::UdpReceiver::Open(o);
  ASSERT_TRUE(receiver);
  auto sender = sd::UdpSender::Open();
  std::vector<std::uint8_t> big(101, 1), small(100, 2);
  ASSERT_TRUE((*sender)->Send(Loopback((*receiver)->local_port()), big.data(), big.size()).ok());
  ASSERT_TRUE((*sender)->Send(Loopback((*receiver)->local_port()), small.data(), small.size()).ok());
  const auto got = ReceiveAll(receiver->get(), 1, 500);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].payload, small);
  EXPECT_EQ((*receiver)->stats().truncated, 1u);
}

TEST(UdpReceiver, PortInUseIsBusyAndTimeoutIsReported) {
  auto first = OpenReceiver();
  ASSERT_TRUE(first);
  sd::UdpReceiverOptions o;
  o.bind_address = "127.0.0.1";
  o.port = first->local_port();
  auto second = sd::UdpReceiver::Open(o);
  ASSERT_FALSE(second);
  EXPECT_EQ(second.status().code(), StatusCode::kBusy);
  EXPECT_NE(second.status().message().find(std::to_string(o.port)), std::string::npos);
  std::vector<sd::Packet> none;
  EXPECT_EQ(first->Receive(&none, 10).code(), StatusCode::kTimeout);
  o.bind_address = "not-an-address";
  EXPECT_EQ(sd::UdpReceiver::Open(o).status().code(), StatusCode::kInvalidArgument);
  o.bind_address = "0.0.0.0";
  o.port = 0;
  o.multicast_group = "10.0.0.1";
  EXPECT_EQ(sd::UdpReceiver::Open(o).status().code(), StatusCode::kInvalidArgument);
}

TEST(UdpReceiver, JoinsAnIpv4MulticastGroupOnLoopback) {
  sd::UdpReceiverOptions o;
  o.port = 0;
  o.multicast_group = "239.255.76.67";
  o.multicast_interface = "127.0.0.1";
  auto r = sd::UdpReceiver::Open(o);
  if (!r && !st::RunningInCi()) GTEST_SKIP() << "multicast join refused here: " << r.status().ToString();
  ASSERT_TRUE(r) << r.status().ToString();
}

// Replays `packets` paced to a loopback receiver; checks every payload intact and in order.
void ReplayAndCheck(const std::vector<sd::Packet>& packets, sd::ReplayOptions options,
                    const char* label) {
  auto receiver = OpenReceiver();
  ASSERT_TRUE(receiver);
  auto sender = sd::UdpSender::Open();
  ASSERT_TRUE(sender);
  sd::ReplayTarget target;
  target.address = Loopback(receiver->local_port());  // data and position packets alike
  std::vector<sd::Packet> got;
  std::thread rx([&] { got = ReceiveAll(receiver.get(), packets.size(), 3000); });
  std::size_t pos = 0;
  auto clock = sd::MakeSteadyReplayClock();
  sd::ReplayStats stats;
  Status s = sd::RunPacedReplay(
      options, clock.get(),
      [&](sd::Packet* p) {
        if (pos == packets.size()) return Status(StatusCode::kEndOfStream, "end");
        *p = packets[pos++];
        return Status::Ok();
      },
      {}, [&](const sd::Packet& p) { return (*sender)->Send(target.For(p), p.payload.data(), p.payload.size()); },
      {}, &stats);
  rx.join();
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_EQ(stats.packets_sent, packets.size());
  ASSERT_EQ(got.size(), packets.size());
  for (std::size_t i = 0; i < packets.size(); ++i) ASSERT_EQ(got[i].payload, packets[i].payload) << i;
  EXPECT_EQ(receiver->stats().kernel_drops, 0u);
  // Receive-side pacing: arrival offsets against capture offsets (scaled).
  std::vector<TimeNs> arrival_error;
  for (std::size_t i = 0; i < packets.size(); ++i) {
    const double want = static_cast<double>(packets[i].time - packets[0].time) / options.rate;
    arrival_error.push_back((got[i].time - got[0].time) - static_cast<TimeNs>(want));
  }
  const auto [send_median, send_p99] = sd::PacingErrorPercentiles(stats.lateness_ns);
  const auto [rx_median, rx_p99] = sd::PacingErrorPercentiles(arrival_error);
  std::printf("[pacing] %s: %zu packets, send lateness median %lld ns p99 %lld ns; "
              "arrival error median %lld ns p99 %lld ns\n",
              label, packets.size(), static_cast<long long>(send_median), static_cast<long long>(send_p99),
              static_cast<long long>(rx_median), static_cast<long long>(rx_p99));
  if (!options.as_fast_as_possible) {
    // Generous: the 2-core CI machine is shared with compilers; the figures are printed above.
    EXPECT_LT(send_median, 20'000'000) << "median pacing error should be far below 20 ms";
  }
}

TEST(PacedReplay, RealVlp16CaptureAtRealTimeArrivesIntactInOrder) {
  SEXTANT_REQUIRE_SHARED(path, "data/velodyne/vlp16_strongest_rust-lidar-utils_velodyne_example.pcap");
  const auto packets = LoadCapture(path.string());
  ASSERT_EQ(packets.size(), 84u);
  ReplayAndCheck(packets, {}, "vlp16 84 packets rate 1");
}

TEST(PacedReplay, RealCaptureAtMaxRateArrivesIntactInOrder) {
  SEXTANT_REQUIRE_SHARED(path, "data/velodyne/vlp16_strongest_fw0x21_veloview_vlp-16-test-90deg-1-50-frames.pcap");
  auto packets = LoadCapture(path.string());
  ASSERT_EQ(packets.size(), 2269u);
  sd::ReplayOptions o;
  o.as_fast_as_possible = true;
  ReplayAndCheck(packets, o, "vlp16 2269 packets rate max");
}

TEST(PacedReplay, RealCaptureAtRealTimeLonger) {
  SEXTANT_REQUIRE_SHARED(path, "data/velodyne/vlp16_strongest_fw0x21_veloview_vlp-16-test-90deg-1-50-frames.pcap");
  auto packets = LoadCapture(path.string());
  packets.resize(1000);  // a slice: about 1.3 s
  ReplayAndCheck(packets, {}, "vlp16 1000 packets rate 1");
}

}  // namespace
