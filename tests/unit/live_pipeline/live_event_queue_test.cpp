#include "pipeline/live_event_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace sextant::drivers::pipeline {
namespace {

LiveEvent ScanEvent(std::uint32_t sequence) {
  LiveEvent e;
  e.data.kind = CaptureEvent::Kind::kScan;
  e.data.scan.sequence = sequence;
  return e;
}

LiveEvent ImuEvent(TimeNs t) {
  LiveEvent e;
  e.data.kind = CaptureEvent::Kind::kImu;
  e.data.imu.t = t;
  return e;
}

TEST(LiveEventQueue, FullQueueDropsTheOldestWholeScanAndKeepsEveryImuSample) {
  LiveEventQueue q(2, 100);
  q.Push(ImuEvent(1));
  q.Push(ScanEvent(0));
  q.Push(ImuEvent(2));
  q.Push(ScanEvent(1));
  q.Push(ImuEvent(3));
  q.Push(ScanEvent(2));  // a third scan: scan 0 goes
  EXPECT_EQ(q.scans_dropped(), 1u);
  EXPECT_EQ(q.max_scans_seen(), 2u);
  std::vector<std::string> order;
  LiveEvent e;
  std::uint64_t dropped_reported = 0;
  while (q.Pop(&e, 0).ok()) {
    if (e.data.kind == CaptureEvent::Kind::kScan) {
      order.push_back("s" + std::to_string(e.data.scan.sequence));
      dropped_reported += e.scans_dropped_before;
    } else {
      order.push_back("i" + std::to_string(e.data.imu.t));
    }
  }
  EXPECT_EQ(order, (std::vector<std::string>{"i1", "i2", "s1", "i3", "s2"}));
  EXPECT_EQ(dropped_reported, 1u) << "the next delivered scan says one was dropped before it";
}

TEST(LiveEventQueue, PopTimesOutThenReportsTheCloseErrorOnceThenTheEnd) {
  LiveEventQueue q(4, 100);
  LiveEvent e;
  EXPECT_EQ(q.Pop(&e, 1).code(), StatusCode::kTimeout);
  q.Push(ImuEvent(7));
  q.Close(Status(StatusCode::kIoError, "socket broke"));
  EXPECT_TRUE(q.Pop(&e, 0).ok());
  EXPECT_EQ(e.data.imu.t, 7);
  EXPECT_EQ(q.Pop(&e, 0).code(), StatusCode::kIoError);
  EXPECT_EQ(q.Pop(&e, 0).code(), StatusCode::kEndOfStream);
  q.Push(ImuEvent(8));  // after the close: ignored
  EXPECT_EQ(q.Pop(&e, 0).code(), StatusCode::kEndOfStream);
}

TEST(LiveEventQueue, ImuBoundMakesTheProducerWaitInsteadOfDropping) {
  LiveEventQueue q(4, 2);
  std::atomic<int> pushed{0};
  std::thread producer([&] {
    for (int i = 0; i < 5; ++i) {
      q.Push(ImuEvent(i));
      ++pushed;
    }
  });
  while (q.imu_waits() == 0) std::this_thread::yield();
  EXPECT_LE(pushed.load(), 3);
  std::vector<TimeNs> got;
  LiveEvent e;
  while (got.size() < 5) {
    if (q.Pop(&e, 1000).ok()) got.push_back(e.data.imu.t);
  }
  producer.join();
  EXPECT_EQ(got, (std::vector<TimeNs>{0, 1, 2, 3, 4}));
  EXPECT_EQ(q.scans_dropped(), 0u);
}

}  // namespace
}  // namespace sextant::drivers::pipeline
