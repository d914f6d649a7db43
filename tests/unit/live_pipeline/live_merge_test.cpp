#include "pipeline/live_merge.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sextant::drivers::pipeline {
namespace {

Packet At(TimeNs t, std::uint8_t tag) {
  Packet p;
  p.time = t;
  p.payload = {tag};
  return p;
}

std::vector<std::uint8_t> Tags(const std::vector<Packet>& packets) {
  std::vector<std::uint8_t> tags;
  for (const Packet& p : packets) tags.push_back(p.payload.at(0));
  return tags;
}

TEST(PacketMerge, HoldsUntilEveryWatermarkPassesThenReleasesInTimeOrder) {
  PacketMerge merge(2);
  merge.Add(0, At(30, 1));
  merge.Add(1, At(10, 2));
  merge.Add(0, At(20, 3));
  std::vector<Packet> out;
  merge.SetWatermark(0, 100);
  merge.Release(&out);
  EXPECT_TRUE(out.empty()) << "input 1 has not promised anything yet";
  merge.SetWatermark(1, 25);
  merge.Release(&out);
  EXPECT_EQ(Tags(out), (std::vector<std::uint8_t>{2, 3}));
  EXPECT_EQ(out[0].index, 0u);
  EXPECT_EQ(out[1].index, 1u);
  EXPECT_EQ(merge.held(), 1u);
  out.clear();
  merge.ReleaseAll(&out);
  EXPECT_EQ(Tags(out), (std::vector<std::uint8_t>{1}));
  EXPECT_EQ(out[0].index, 2u);
}

TEST(PacketMerge, TiesBreakByInputThenArrival) {
  PacketMerge merge(3);
  merge.Add(2, At(5, 1));
  merge.Add(0, At(5, 2));
  merge.Add(1, At(5, 3));
  merge.Add(0, At(5, 4));
  std::vector<Packet> out;
  merge.ReleaseAll(&out);
  EXPECT_EQ(Tags(out), (std::vector<std::uint8_t>{2, 4, 3, 1}));
}

TEST(PacketMerge, LatePacketIsReleasedNextAndCounted) {
  PacketMerge merge(1);
  merge.Add(0, At(50, 1));
  merge.SetWatermark(0, 60);
  std::vector<Packet> out;
  merge.Release(&out);
  merge.Add(0, At(70, 2));
  merge.Add(0, At(40, 3));  // older than the released 50
  merge.SetWatermark(0, 80);
  merge.Release(&out);
  EXPECT_EQ(Tags(out), (std::vector<std::uint8_t>{1, 3, 2}));
  EXPECT_EQ(merge.late(), 1u);
  EXPECT_EQ(out[1].time, 40) << "the packet keeps its own time";
}

TEST(PacketMerge, WatermarksNeverMoveBack) {
  PacketMerge merge(1);
  merge.SetWatermark(0, 100);
  merge.SetWatermark(0, 10);
  merge.Add(0, At(90, 1));
  std::vector<Packet> out;
  merge.Release(&out);
  EXPECT_EQ(out.size(), 1u);
}

}  // namespace
}  // namespace sextant::drivers::pipeline
