// Where and when each of a Velodyne data packet's 12 blocks × 32 channels fires: the laser, the
// firing time from the packet start, the firing group (blocks sharing an azimuth), the block's
// flag and its role in a dual-return packet. The decoder, the encoder (velodyne_encoder.hpp) and
// the simulator all read these from one source: the firing timing tables in docs/velodyne.md.
#pragma once

#include <array>
#include <cstdint>

#include "sextant/drivers/velodyne_calibration.hpp"
#include "sextant/time.hpp"

namespace sextant::drivers {

/// The part a block plays in a packet. Thread-safety: a plain value.
enum class VelodyneBlockRole : std::uint8_t {
  kSingle,     ///< single-return packet
  kLast,       ///< dual: the last return (its partner holds the strongest)
  kStrongest,  ///< dual: strongest or second strongest
  kUnused,     ///< VLS-128 dual blocks 8-11 (written as zeros)
};

/// The layout of one packet kind (model × single/dual). Thread-safety: a plain value.
struct VelodynePacketLayout {
  VelodyneModel model = VelodyneModel::kUnknown;  ///< the model it describes
  bool dual = false;                 ///< dual-return packets
  std::uint8_t groups = 0;           ///< firing groups per packet (each has one azimuth)
  double group_period_ns = 0.0;      ///< time from one group's start to the next's
  TimeNs packet_period_ns = 0;       ///< time from one packet's start to the next's
  double distance_unit_m = 0.0;      ///< metres per distance count
  /// The packet's µs-past-the-hour stamp minus the time of its first firing, ns: 0 except
  /// VLS-128, whose stamp marks the start of the 4th firing group (7.995 µs after the first).
  double stamp_after_first_firing_ns = 0.0;
  std::array<VelodyneBlockRole, 12> role{};  ///< per block
  std::array<std::int8_t, 12> partner{};     ///< dual partner block, −1 if none
  std::array<std::uint8_t, 12> group{};      ///< firing group of each block
  std::array<std::uint16_t, 12> flag{};      ///< block flag (0xEEFF, 0xDDFF, ...; 0 if unused)
  /// Laser id (as the calibration numbers it) fired by block b, channel j.
  std::array<std::array<std::uint16_t, 32>, 12> laser{};
  /// Firing time of block b, channel j from the packet start (time of group 0's first firing),
  /// in ns: the decoder's per-point offset up to its rounding to whole nanoseconds.
  std::array<std::array<double, 32>, 12> offset_ns{};
  /// Start of each firing group from the packet start, ns (entries ≥ groups are 0).
  std::array<double, 12> group_start_ns{};
};

/// The layout of `model` in single or dual mode; groups == 0 for kUnknown.
VelodynePacketLayout VelodynePacketLayoutOf(VelodyneModel model, bool dual);

/// Byte 1205 of a model's data packets (0x21 HDL-32E, 0x22 VLP-16, ...); 0 for the HDL-64E,
/// whose bytes 1204-1205 carry the status stream instead, and for kUnknown.
std::uint8_t VelodyneProductId(VelodyneModel model) noexcept;

}  // namespace sextant::drivers
