// Corner cases from real traffic, on spec-built packets: azimuth 36000 (sent by HDL-32E units),
// the dual-return structure test of the model detector, and the VLS-128 top-of-hour stamp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "packet_builder.hpp"
#include "sextant/drivers/velodyne.hpp"
#include "sextant/drivers/velodyne_layout.hpp"
#include "sextant/drivers/velodyne_scan.hpp"

namespace sextant::drivers {
namespace {

using sextant::testing::VelodynePacketBuilder;

constexpr TimeNs kHour = 3600LL * kNanosecondsPerSecond;

TEST(VelodyneEdgeCases, Azimuth36000IsZeroDegrees) {
  VelodynePacketBuilder b;
  b.Product(0x21).Azimuths(35840, 40).AllReturns(2500, 9);  // 5 m; block 4 would be 0
  b.Azimuth(4, 36000);                                       // what the sensor really sends
  VelodyneDecoderOptions o;
  o.model = VelodyneModel::kHdl32e;
  o.time_source = VelodyneTimeSource::kCapture;
  Result<VelodyneDecoder> d = VelodyneDecoder::Create(o);
  ASSERT_TRUE(d.has_value());
  std::vector<VelodynePoint> pts;
  d->Decode(b.bytes().data(), b.bytes().size(), 0, &pts);
  EXPECT_EQ(d->stats().bad_azimuth_blocks, 0U);
  ASSERT_EQ(pts.size(), 384U);
  for (int j = 0; j < 32; ++j) {
    const VelodynePoint& p = pts[static_cast<std::size_t>(4 * 32 + j)];
    EXPECT_EQ(p.block_azimuth, 0) << j;
    // Interpolated within the block: 0° plus at most one block step (0.4°).
    EXPECT_GE(p.azimuth_deg, 0.0F);
    EXPECT_LT(p.azimuth_deg, 0.41F);
    EXPECT_GT(p.x, 0.0F);  // straight ahead (HDL-32E has no azimuth offsets)
    EXPECT_LT(std::fabs(p.y), 5.0F * std::sin(0.41F * 0.017453292F) + 1e-4F);
    // Block 3 (359.6°) interpolates towards 360°, not backwards through the circle.
    const VelodynePoint& q = pts[static_cast<std::size_t>(3 * 32 + j)];
    EXPECT_GE(q.azimuth_deg, 359.59F);
    EXPECT_LT(q.azimuth_deg, 360.0F);
  }
  // The scan is cut there: blocks 0-3 end one sweep, 4-11 start the next.
  VelodyneScanAssembler assembler;
  std::vector<VelodyneScan> scans;
  assembler.Add(pts, &scans);
  assembler.Flush(&scans);
  ASSERT_EQ(scans.size(), 2U);
  EXPECT_EQ(scans[0].points.size(), 4U * 32U);
  EXPECT_EQ(scans[1].points.size(), 8U * 32U);
  // Values above 36000 are still bad blocks.
  b.Azimuth(4, 36001);
  d->Decode(b.bytes().data(), b.bytes().size(), 0, &pts);
  EXPECT_EQ(d->stats().bad_azimuth_blocks, 1U);
}

TEST(VelodyneEdgeCases, ReturnsInBadBlocksAreCounted) {
  VelodynePacketBuilder b;
  b.Product(0x22).Azimuths(0, 40).AllReturns(1000, 1).Flag(3, 0x1234).Azimuth(7, 40000);
  b.Return(3, 5, 0, 0);  // one empty channel in the bad-flag block: not a discarded return
  VelodyneDecoderOptions o;
  o.model = VelodyneModel::kVlp16;
  Result<VelodyneDecoder> d = VelodyneDecoder::Create(o);
  ASSERT_TRUE(d.has_value());
  std::vector<VelodynePoint> pts;
  d->Decode(b.bytes().data(), b.bytes().size(), 0, &pts);
  const VelodyneDecodeStats& s = d->stats();
  EXPECT_EQ(s.bad_flag_blocks, 1U);
  EXPECT_EQ(s.bad_azimuth_blocks, 1U);
  EXPECT_EQ(s.bad_block_returns, 63U);
  EXPECT_EQ(pts.size(), 320U);
  EXPECT_EQ(s.points + s.DiscardedReturns(), 383U);  // every non-empty slot accounted for
}

VelodynePacketInfo Info(std::uint32_t time_us, bool pairs, bool all_equal) {
  VelodynePacketInfo info;
  info.device_time_us = time_us;
  info.return_mode = 0;  // no return-mode byte to go by: the block structure decides
  info.product_id = 0;
  for (std::size_t b = 0; b < 12; ++b) {
    info.flags[b] = 0xEEFF;
    const std::size_t firing = pairs ? b / 2 : b;
    info.azimuths[b] = static_cast<std::uint16_t>(all_equal ? 1000 : 1000 + 20 * firing);
  }
  return info;
}

TEST(VelodyneEdgeCases, DetectorNeedsDistinctPairsForDual) {
  // 663.55 µs is both VLP-16 dual and VLP-32C single: only the block pairing tells them apart.
  struct Case {
    bool pairs, all_equal;
    VelodyneModel want;
  };
  for (const Case& c : {Case{true, false, VelodyneModel::kVlp16},     // real dual structure
                        Case{false, false, VelodyneModel::kVlp32c},   // single return
                        Case{false, true, VelodyneModel::kVlp32c}}) {  // all equal: not dual
    VelodyneModelDetector detector;
    EXPECT_FALSE(detector.Offer(Info(1000, c.pairs, c.all_equal)).has_value());
    const std::optional<VelodyneModel> m = detector.Offer(Info(1664, c.pairs, c.all_equal));
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(*m, c.want) << c.pairs << c.all_equal;
  }
}

TEST(VelodyneEdgeCases, Hdl64AllEqualAzimuthsAreNotDual) {
  VelodyneCalibration cal;
  cal.lasers.resize(64);
  for (std::size_t i = 0; i < 64; ++i) cal.lasers[i].vert_correction_deg = -24.0 + 0.5 * static_cast<double>(i);
  VelodyneDecoderOptions o;
  o.model = VelodyneModel::kHdl64eS3;
  o.calibration = cal;
  o.time_source = VelodyneTimeSource::kCapture;
  Result<VelodyneDecoder> d = VelodyneDecoder::Create(o);
  ASSERT_TRUE(d.has_value());
  VelodynePacketBuilder b;
  for (int blk = 0; blk < 12; ++blk) b.Flag(blk, blk % 2 == 0 ? 0xEEFF : 0xDDFF);
  b.Azimuths(500, 0).AllReturns(3000, 20).Mode('H').Product(1);
  std::vector<VelodynePoint> pts;
  d->Decode(b.bytes().data(), b.bytes().size(), 0, &pts);
  // Single return: all 384 returns, none merged as identical dual pairs.
  EXPECT_EQ(pts.size(), 384U);
  EXPECT_EQ(d->stats().dual_identical, 0U);
}

std::vector<VelodynePoint> DecodeVls(VelodyneDecoder* d, std::uint32_t stamp_us, TimeNs capture) {
  VelodynePacketBuilder b;
  b.Product(0xA1).Azimuths(100, 20, 4).AllReturns(2500, 3).Time(stamp_us);
  const std::uint16_t flags[4] = {0xEEFF, 0xDDFF, 0xCCFF, 0xBBFF};
  for (int blk = 0; blk < 12; ++blk) b.Flag(blk, flags[blk % 4]);
  std::vector<VelodynePoint> pts;
  d->Decode(b.bytes().data(), b.bytes().size(), capture, &pts);
  return pts;
}

TEST(VelodyneEdgeCases, Vls128TopOfHourStampIsTheFourthFiringGroup) {
  const VelodynePacketLayout layout = VelodynePacketLayoutOf(VelodyneModel::kVls128, false);
  // Lasers 24-31 (group 3) fire 3 channel times (3 × 2.665 µs) after the first group.
  EXPECT_NEAR(layout.stamp_after_first_firing_ns, 7995.0, 1e-6);
  EXPECT_NEAR(layout.stamp_after_first_firing_ns, layout.offset_ns[0][24] - layout.offset_ns[0][0], 1e-6);
  EXPECT_EQ(VelodynePacketLayoutOf(VelodyneModel::kHdl32e, false).stamp_after_first_firing_ns, 0.0);

  VelodyneDecoderOptions o;
  o.model = VelodyneModel::kVls128;  // device time (the default source)
  Result<VelodyneDecoder> d = VelodyneDecoder::Create(o);
  ASSERT_TRUE(d.has_value());
  const TimeNs hour = 7 * kHour;
  // Two consecutive packets around the rollover, 166 µs apart; the host sees them at +1 ms.
  const std::vector<VelodynePoint> before = DecodeVls(&*d, 3'599'999'837U, hour + 1'000'000);
  const std::vector<VelodynePoint> after = DecodeVls(&*d, 3U, hour + 1'166'000);
  ASSERT_EQ(before.size(), 384U);
  ASSERT_EQ(after.size(), 384U);
  // The stamp is the time of laser 24; the first firing is 7.995 µs earlier, in the previous hour.
  EXPECT_EQ(after[24].time, hour + 3000);
  EXPECT_EQ(after[0].time, hour + 3000 - 7995);
  EXPECT_LT(after[0].time, hour);
  EXPECT_EQ(before[24].time, hour - 163'000);
  // Time runs on across the hour: the second packet's firings all follow the first's.
  TimeNs last_before = before[0].time;
  for (const VelodynePoint& p : before) last_before = std::max(last_before, p.time);
  for (const VelodynePoint& p : after) EXPECT_GT(p.time, last_before);
  EXPECT_EQ(d->stats().bad_timestamp, 0U);
}

}  // namespace
}  // namespace sextant::drivers
