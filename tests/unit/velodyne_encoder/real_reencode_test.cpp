// Real captures (../shared) through the encoder: parse → encode gives the captured bytes, and
// decode → rebuild from the points → encode gives them too wherever the format allows (the
// reflectivity byte of a channel without a return is not in any point).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "reconstruct.hpp"
#include "sextant/drivers/pcap_reader.hpp"
#include "sextant/drivers/velodyne.hpp"
#include "sextant/drivers/velodyne_encoder.hpp"
#include "support/shared_data.hpp"

namespace sextant::drivers {
namespace {

struct ReencodeCounts {
  int packets = 0;
  int parse_identical = 0;    ///< parse → encode equals the capture
  int rebuild_identical = 0;  ///< decode → rebuild → encode equals the capture
  int rebuild_identical_but_empty_reflectivity = 0;  ///< equal once no-return channels are zeroed
  int azimuth_36000 = 0;  ///< packets with a block azimuth of 36000 (decoded as 0°)
};

// The captured bytes with the reflectivity of every zero-distance channel set to 0.
std::vector<std::uint8_t> ZeroEmptyReflectivity(std::vector<std::uint8_t> b) {
  for (std::size_t blk = 0; blk < 12; ++blk) {
    for (std::size_t j = 0; j < 32; ++j) {
      std::uint8_t* c = b.data() + 100 * blk + 4 + 3 * j;
      if (c[0] == 0 && c[1] == 0) c[2] = 0;
    }
  }
  return b;
}

ReencodeCounts Reencode(const std::string& path, VelodyneModel model) {
  ReencodeCounts n;
  Result<std::unique_ptr<PcapReader>> reader = PcapReader::Open(path);
  EXPECT_TRUE(reader.has_value());
  if (!reader) return n;
  VelodyneDecoderOptions o;
  o.model = model;
  o.time_source = VelodyneTimeSource::kDevice;
  Result<VelodyneDecoder> decoder = VelodyneDecoder::Create(o);
  EXPECT_TRUE(decoder.has_value());
  const VelodynePacketLayout layout = VelodynePacketLayoutOf(model, false);
  Packet packet;
  std::vector<VelodynePoint> points;
  while ((*reader)->Next(&packet).ok()) {
    if (packet.destination.port != kVelodyneDataPort || packet.payload.size() != kVelodyneDataPacketSize) continue;
    ++n.packets;
    const std::vector<std::uint8_t>& bytes = packet.payload;
    Result<VelodyneDataPacketContent> parsed = ParseVelodyneDataPacket(model, bytes.data(), bytes.size());
    std::vector<std::uint8_t> out;
    if (parsed && EncodeVelodyneDataPacket(model, *parsed, &out).ok() && out == bytes) ++n.parse_identical;
    points.clear();
    const std::uint64_t bad_before = decoder->stats().bad_azimuth_blocks;
    decoder->Decode(bytes.data(), bytes.size(), packet.time, &points);
    EXPECT_EQ(decoder->stats().bad_azimuth_blocks, bad_before);  // 36000 is 0°, not bad
    // The rebuilt packet says 0 where the sensor said 36000 (the same angle); all else equal.
    std::vector<std::uint8_t> expected = ZeroEmptyReflectivity(bytes);
    bool has_36000 = false;
    for (std::size_t blk = 0; blk < 12; ++blk) {
      std::uint8_t* az = expected.data() + 100 * blk + 2;
      if (az[0] == 0xA0 && az[1] == 0x8C) {  // 36000 little-endian
        az[0] = az[1] = 0;
        has_36000 = true;
      }
    }
    n.azimuth_36000 += has_36000;
    VelodyneDataPacketContent rebuilt;
    rebuilt.return_mode = parsed ? parsed->return_mode : VelodyneReturnMode::kStrongest;
    rebuilt.device_time_us = parsed ? parsed->device_time_us : 0;
    for (std::size_t b = 0; b < 12; ++b) rebuilt.blocks[b].azimuth = parsed ? parsed->blocks[b].azimuth : 0;
    const TimeNs base = ResolveTopOfHour(rebuilt.device_time_us, packet.time) -
                        std::llround(layout.stamp_after_first_firing_ns);
    if (testing::ReconstructContent(layout, points, base, &rebuilt) != 0) continue;
    if (!EncodeVelodyneDataPacket(model, rebuilt, &out).ok()) continue;
    if (out == bytes) ++n.rebuild_identical;
    if (out == expected) ++n.rebuild_identical_but_empty_reflectivity;
  }
  return n;
}

void ExpectReencodes(const std::string& relative, VelodyneModel model) {
  const std::filesystem::path path = testing::SharedPath(relative);
  const ReencodeCounts n = Reencode(path.string(), model);
  std::printf("%s: %d packets, parse→encode identical %d, decode→rebuild→encode identical %d "
              "(%d once no-return reflectivity is zeroed), %d with a block azimuth of 36000\n",
              relative.c_str(), n.packets, n.parse_identical, n.rebuild_identical,
              n.rebuild_identical_but_empty_reflectivity, n.azimuth_36000);
  ASSERT_GT(n.packets, 0);
  EXPECT_EQ(n.parse_identical, n.packets) << relative;
  EXPECT_EQ(n.rebuild_identical_but_empty_reflectivity, n.packets) << relative;
  EXPECT_LE(n.azimuth_36000, 1) << relative;  // seen once, in the HDL-32E monterey capture
}

TEST(VelodyneEncoderRealCapture, Vlp16) {
  SEXTANT_REQUIRE_SHARED(p, "data/velodyne/vlp16_strongest_rust-lidar-utils_velodyne_example.pcap");
  ExpectReencodes("data/velodyne/vlp16_strongest_rust-lidar-utils_velodyne_example.pcap", VelodyneModel::kVlp16);
}

TEST(VelodyneEncoderRealCapture, Hdl32e) {
  SEXTANT_REQUIRE_SHARED(p, "data/velodyne/hdl32e_strongest_veloview_monterey-first-100-packets.pcap");
  ExpectReencodes("data/velodyne/hdl32e_strongest_veloview_monterey-first-100-packets.pcap", VelodyneModel::kHdl32e);
}

TEST(VelodyneEncoderRealCapture, Vlp32c) {
  SEXTANT_REQUIRE_SHARED(p, "data/velodyne/vlp32c_strongest_nebula_from_rosbag.pcap");
  ExpectReencodes("data/velodyne/vlp32c_strongest_nebula_from_rosbag.pcap", VelodyneModel::kVlp32c);
}

TEST(VelodyneEncoderRealCapture, Vls128) {
  SEXTANT_REQUIRE_SHARED(p, "data/velodyne/vls128_strongest_nebula_from_rosbag.pcap");
  ExpectReencodes("data/velodyne/vls128_strongest_nebula_from_rosbag.pcap", VelodyneModel::kVls128);
}

}  // namespace
}  // namespace sextant::drivers
