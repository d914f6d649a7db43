// The Velodyne encoder: byte layout per model, and encode → decode → rebuild round trips for every
// model and return mode (the decoder is the reference for what the bytes mean).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "reconstruct.hpp"
#include "sextant/drivers/velodyne.hpp"
#include "sextant/drivers/velodyne_encoder.hpp"

namespace sextant::drivers {
namespace {

constexpr TimeNs kHour = 3600 * kNanosecondsPerSecond;

const VelodyneModel kAllModels[] = {VelodyneModel::kVlp16,    VelodyneModel::kPuckHiRes,
                                    VelodyneModel::kVlp32ab,  VelodyneModel::kVlp32c,
                                    VelodyneModel::kHdl32e,   VelodyneModel::kHdl64eS2,
                                    VelodyneModel::kHdl64eS3, VelodyneModel::kVls128};

// A calibration for the models without a built-in one (angles are irrelevant to the round trip).
VelodyneCalibration CalibrationFor(VelodyneModel model) {
  Result<VelodyneCalibration> def = DefaultVelodyneCalibration(model);
  if (def) return *def;
  VelodyneCalibration c;
  c.lasers.resize(static_cast<std::size_t>(VelodyneLaserCount(model)));
  for (std::size_t i = 0; i < c.lasers.size(); ++i) {
    c.lasers[i].vert_correction_deg = -20.0 + 0.5 * static_cast<double>(i);
  }
  return c;
}

// Random content that the decoder's output determines uniquely: every used block has channel 0
// set, and a dual pair is either identical or has both returns (never just one: the decoder
// reports "one return" the same way for both cases).
VelodyneDataPacketContent RandomContent(const VelodynePacketLayout& layout, std::uint64_t seed,
                                        VelodyneReturnMode mode) {
  std::mt19937_64 rng(seed);
  const auto next = [&](std::uint64_t n) { return rng() % n; };
  VelodyneDataPacketContent c;
  c.return_mode = mode;
  c.device_time_us = static_cast<std::uint32_t>(next(3'599'000'000ULL));
  const std::uint64_t az0 = next(36000);
  for (std::size_t b = 0; b < 12; ++b) {
    VelodyneBlockContent& blk = c.blocks[b];
    blk.azimuth = static_cast<std::uint16_t>((az0 + 37 * layout.group[b]) % 36000);
    for (std::size_t j = 0; j < 32; ++j) {
      const bool empty = j != 0 && next(8) == 0;
      blk.channels[j].distance = empty ? 0 : static_cast<std::uint16_t>(1 + next(65535));
      blk.channels[j].reflectivity = static_cast<std::uint8_t>(next(256));
    }
    const std::int8_t partner = layout.partner[b];
    if (layout.role[b] != VelodyneBlockRole::kStrongest || partner < 0) continue;
    const VelodyneBlockContent& last = c.blocks[static_cast<std::size_t>(partner)];
    for (std::size_t j = 0; j < 32; ++j) {
      VelodyneChannelReturn& ch = blk.channels[j];
      if (last.channels[j].distance == 0) ch.distance = 0;
      else if (next(3) == 0) ch = last.channels[j];  // one echo: the identical pair
      else if (ch.distance == 0) ch.distance = 1;
    }
  }
  return c;
}

VelodyneDecoder MakeDecoder(VelodyneModel model) {
  VelodyneDecoderOptions o;
  o.model = model;
  o.calibration = CalibrationFor(model);
  Result<VelodyneDecoder> d = VelodyneDecoder::Create(o);
  EXPECT_TRUE(d.has_value()) << d.status().ToString();
  return std::move(*d);
}

TEST(VelodyneEncoder, RoundTripEveryModelAndReturnMode) {
  const VelodyneReturnMode kModes[] = {VelodyneReturnMode::kStrongest, VelodyneReturnMode::kLast,
                                       VelodyneReturnMode::kDual};
  std::uint64_t seed = 1;
  for (VelodyneModel model : kAllModels) {
    for (VelodyneReturnMode mode : kModes) {
      const bool dual = mode == VelodyneReturnMode::kDual;
      const VelodynePacketLayout layout = VelodynePacketLayoutOf(model, dual);
      const std::string what = std::string(VelodyneModelName(model)) + (dual ? " dual" : " single");
      for (int k = 0; k < 20; ++k, ++seed) {
        const VelodyneDataPacketContent in = RandomContent(layout, seed, mode);
        std::vector<std::uint8_t> bytes;
        ASSERT_TRUE(EncodeVelodyneDataPacket(model, in, &bytes).ok()) << what;
        ASSERT_EQ(bytes.size(), kVelodyneDataPacketSize);
        VelodyneDecoder decoder = MakeDecoder(model);
        const TimeNs base = 5 * kHour + MicrosecondsToNs(in.device_time_us) -
                            std::llround(layout.stamp_after_first_firing_ns);
        std::vector<VelodynePoint> points;
        decoder.Decode(bytes.data(), bytes.size(), base + 400'000, &points);
        ASSERT_EQ(decoder.stats().bad_flag_blocks + decoder.stats().uncalibrated_lasers, 0U) << what;
        VelodyneDataPacketContent rebuilt;
        rebuilt.device_time_us = in.device_time_us;
        rebuilt.return_mode = in.return_mode;
        ASSERT_EQ(testing::ReconstructContent(layout, points, base, &rebuilt), 0) << what;
        for (std::size_t b = 0; b < 12; ++b) {
          if (layout.role[b] == VelodyneBlockRole::kUnused) continue;
          ASSERT_EQ(rebuilt.blocks[b].azimuth, in.blocks[b].azimuth) << what << " block " << b;
          for (std::size_t j = 0; j < 32; ++j) {
            ASSERT_EQ(rebuilt.blocks[b].channels[j].distance, in.blocks[b].channels[j].distance)
                << what << " block " << b << " channel " << j;
            if (in.blocks[b].channels[j].distance == 0) continue;  // reflectivity of no return is lost
            ASSERT_EQ(rebuilt.blocks[b].channels[j].reflectivity, in.blocks[b].channels[j].reflectivity)
                << what << " block " << b << " channel " << j;
          }
        }
        std::vector<std::uint8_t> again;
        ASSERT_TRUE(EncodeVelodyneDataPacket(model, rebuilt, &again).ok());
        Result<VelodyneDataPacketContent> parsed = ParseVelodyneDataPacket(model, bytes.data(), bytes.size());
        ASSERT_TRUE(parsed.has_value());
        std::vector<std::uint8_t> reparsed;
        ASSERT_TRUE(EncodeVelodyneDataPacket(model, *parsed, &reparsed).ok());
        EXPECT_EQ(reparsed, bytes) << what;  // parse is the exact inverse
      }
    }
  }
}

TEST(VelodyneEncoder, FlagsTrailerAndProductIds) {
  VelodyneDataPacketContent c;
  c.device_time_us = 0x01020304;
  c.return_mode = VelodyneReturnMode::kLast;
  std::vector<std::uint8_t> b;
  ASSERT_TRUE(EncodeVelodyneDataPacket(VelodyneModel::kVlp16, c, &b).ok());
  EXPECT_EQ(b[0], 0xFF);
  EXPECT_EQ(b[1], 0xEE);
  EXPECT_EQ(b[1100], 0xFF);
  EXPECT_EQ(b[1101], 0xEE);
  EXPECT_EQ(b[1200], 0x04);
  EXPECT_EQ(b[1203], 0x01);
  EXPECT_EQ(b[1204], 0x38);
  EXPECT_EQ(b[1205], 0x22);
  for (VelodyneModel m : kAllModels) {
    const std::uint8_t id = VelodyneProductId(m);
    if (id != 0) {
      EXPECT_EQ(ModelFromProductId(id), m) << static_cast<int>(id);
    }
  }
  // HDL-64E: upper/lower alternate; bytes 1204-1205 carry the status stream.
  c.hdl64_status_type = 'U';
  c.hdl64_status_value = 7;
  ASSERT_TRUE(EncodeVelodyneDataPacket(VelodyneModel::kHdl64eS3, c, &b).ok());
  EXPECT_EQ(b[1], 0xEE);
  EXPECT_EQ(b[101], 0xDD);
  EXPECT_EQ(b[1101], 0xDD);
  EXPECT_EQ(b[1204], 'U');
  EXPECT_EQ(b[1205], 7);
  // VLS-128: banks EE DD CC BB per block; dual: per block pair, blocks 8-11 zero.
  ASSERT_TRUE(EncodeVelodyneDataPacket(VelodyneModel::kVls128, c, &b).ok());
  const std::uint8_t kBanks[4] = {0xEE, 0xDD, 0xCC, 0xBB};
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(b[100 * i + 1], kBanks[i % 4]) << i;
  EXPECT_EQ(b[1205], 0xA1);
  c.return_mode = VelodyneReturnMode::kDual;
  c.blocks[9].azimuth = 123;
  ASSERT_TRUE(EncodeVelodyneDataPacket(VelodyneModel::kVls128, c, &b).ok());
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(b[100 * i + 1], kBanks[(i / 2) % 4]) << i;
  for (std::size_t i = 800; i < 1200; ++i) ASSERT_EQ(b[i], 0) << i;
  EXPECT_EQ(b[1204], 0x39);
}

TEST(VelodyneEncoder, DetectorRecognisesEncodedStreams) {
  for (VelodyneModel model : {VelodyneModel::kVlp16, VelodyneModel::kVlp32c, VelodyneModel::kHdl32e,
                              VelodyneModel::kHdl64eS3, VelodyneModel::kVls128, VelodyneModel::kPuckHiRes}) {
    VelodyneDecoderOptions o;
    Result<VelodyneDecoder> d = VelodyneDecoder::Create(o);
    ASSERT_TRUE(d.has_value());
    const TimeNs period = NominalPacketPeriodNs(model, false);
    std::vector<VelodynePoint> pts;
    for (int k = 0; k < 3; ++k) {
      VelodyneDataPacketContent c;
      c.device_time_us = static_cast<std::uint32_t>((1'000'000'000 + k * period) / 1000);
      for (std::size_t b = 0; b < 12; ++b) {
        c.blocks[b].azimuth = static_cast<std::uint16_t>(100 * (12 * k + static_cast<int>(b)));
        c.blocks[b].channels[0].distance = 1000;
      }
      std::vector<std::uint8_t> b;
      ASSERT_TRUE(EncodeVelodyneDataPacket(model, c, &b).ok());
      d->Decode(b.data(), b.size(), 1'000'000'000 + k * period, &pts);
    }
    EXPECT_EQ(d->model(), model) << VelodyneModelName(model);
  }
}

TEST(VelodyneEncoder, RejectsBadContent) {
  VelodyneDataPacketContent c;
  std::vector<std::uint8_t> b;
  EXPECT_EQ(EncodeVelodyneDataPacket(VelodyneModel::kUnknown, c, &b).code(), StatusCode::kInvalidArgument);
  c.blocks[5].azimuth = 36001;
  const Status s = EncodeVelodyneDataPacket(VelodyneModel::kVlp16, c, &b);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("block 5"), std::string::npos) << s.message();
  c.blocks[5].azimuth = 0;
  c.device_time_us = 3'600'000'000U;
  EXPECT_NE(EncodeVelodyneDataPacket(VelodyneModel::kVlp16, c, &b).message().find("device_time_us"),
            std::string::npos);
  EXPECT_FALSE(ParseVelodyneDataPacket(VelodyneModel::kVlp16, b.data(), 1000).has_value());
  c.device_time_us = 0;
  ASSERT_TRUE(EncodeVelodyneDataPacket(VelodyneModel::kVlp16, c, &b).ok());
  b[1204] = 0x40;
  EXPECT_FALSE(ParseVelodyneDataPacket(VelodyneModel::kVlp16, b.data(), b.size()).has_value());
}

}  // namespace
}  // namespace sextant::drivers
