// How the 12 blocks × 32 channels of a data packet map to lasers, firing times, azimuth groups
// and return roles, per model and return mode. Internal to drivers/velodyne.
#pragma once

#include <array>
#include <cstdint>

#include "sextant/drivers/velodyne.hpp"
#include "sextant/drivers/velodyne_layout.hpp"

namespace sextant::drivers::velodyne_internal {

/// The part a block plays in a dual-return packet (the public enum: one definition for the
/// decoder, the encoder and the public layout).
using BlockRole = VelodyneBlockRole;

/// Fixed facts of a model.
struct ModelTraits {
  int lasers = 0;                 ///< laser count
  double distance_unit_m = 0.002; ///< metres per distance count
  bool bank_flags = false;        ///< laser = 32·bank(flag) + channel (HDL-64E, VLS-128)
  bool sixteen_per_firing = false;  ///< VLP-16 / Hi-Res: channel j is laser j mod 16
  /// How far the packet's µs-past-the-hour stamp lies after its first firing, ns (VLS-128: the
  /// stamp marks the start of the 4th firing group, so the first firings of a packet stamped just
  /// after the hour belong to the previous hour; 0 for the other models).
  double stamp_after_first_firing_ns = 0.0;
};

ModelTraits TraitsOf(VelodyneModel model) noexcept;

/// Per-block and per-channel layout of one packet kind.
struct PacketLayout {
  std::array<BlockRole, 12> role{};
  std::array<std::int8_t, 12> partner{};     ///< dual partner block, −1 if none
  std::array<std::uint8_t, 12> group{};      ///< firing group (blocks sharing an azimuth)
  std::uint8_t groups = 12;                  ///< number of firing groups
  double group_period_ns = 0.0;              ///< time from one group's start to the next's
  std::array<std::array<std::int32_t, 32>, 12> offset_ns{};  ///< firing time from packet start
  std::array<std::array<float, 32>, 12> in_group_ns{};       ///< firing time from group start
  std::array<std::array<float, 32>, 4> bank_offset_ns{};     ///< VLS-128: by bank, from group start
};

/// The layout of `model` in single or dual mode. For VLS-128 the laser is 32·bank + channel and
/// its time depends on the bank (from the block flag): use bank_offset_ns.
PacketLayout MakeLayout(VelodyneModel model, bool dual);

/// VLS-128 firing time of laser `laser` (0-127) from the start of its firing sequence.
double Vls128LaserOffsetNs(int laser) noexcept;

/// The bank (0-3) of a block flag, or −1 for a flag that is not a bank flag.
int BankOfFlag(std::uint16_t flag) noexcept;

/// The flag of bank 0-3 (0xEEFF, 0xDDFF, 0xCCFF, 0xBBFF).
std::uint16_t FlagOfBank(int bank) noexcept;

/// The bank the sensor writes into block `block` (0 for models without banks; HDL-64E upper/lower
/// alternate; VLS-128 banks cycle per block, per block pair in dual mode); −1 for unused blocks.
int StandardBank(VelodyneModel model, bool dual, int block) noexcept;

/// A block azimuth with 36000 (360°, sent by real HDL-32E units) folded to 0; other values as
/// they are (≥ 36000 stays invalid).
inline std::uint16_t NormalizeAzimuth(std::uint16_t raw) noexcept {
  return raw == 36000 ? std::uint16_t{0} : raw;
}

/// The laser id of channel `channel` in a block of bank `bank`.
inline int LaserOf(const ModelTraits& traits, int bank, int channel) noexcept {
  if (traits.bank_flags) return 32 * bank + channel;
  return traits.sixteen_per_firing ? channel % 16 : channel;
}

}  // namespace sextant::drivers::velodyne_internal
