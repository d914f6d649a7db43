// Packet layouts from the vendors' firing timing tables (docs/velodyne.md gives the sources).
#include "layout.hpp"

#include <cmath>

namespace sextant::drivers::velodyne_internal {
namespace {

constexpr double kUs = 1000.0;  // ns per µs

// VLS-128: firing sequence period settled from the real capture (165.8 µs per 3 sequences), and
// the channel time and mid-sequence gap of the public timing description (see docs/velodyne.md).
constexpr double kVlsSequenceNs = 165.8 * kUs / 3.0;
constexpr double kVlsChannelNs = 2.665 * kUs;
constexpr double kVlsGapNs = 2.0 * kVlsChannelNs;

double Vlp16Offset(int group, int channel) {
  return 55.296 * kUs * (2.0 * group + channel / 16) + 2.304 * kUs * (channel % 16);
}
double Vlp32Offset(int group, int channel) {
  return 55.296 * kUs * group + 2.304 * kUs * (channel / 2);
}
double Hdl32Offset(int group, int channel) { return 46.08 * kUs * group + 1.152 * kUs * channel; }

double Hdl64Offset(bool s3, int group, int channel) {
  static constexpr double kS2[4] = {0.0, 1.26, 2.46, 3.66};
  static constexpr double kS3[4] = {0.0, 1.3, 2.5, 3.7};
  const double column = s3 ? 57.6 : 48.0;
  const double step = s3 ? 7.2 : 6.0;
  const double within = s3 ? kS3[channel % 4] : kS2[channel % 4];
  return kUs * (column * group + step * (channel / 4) + within);
}

double GroupPeriodNs(VelodyneModel model) {
  switch (model) {
    case VelodyneModel::kVlp16:
    case VelodyneModel::kPuckHiRes: return 2.0 * 55.296 * kUs;
    case VelodyneModel::kVlp32ab:
    case VelodyneModel::kVlp32c: return 55.296 * kUs;
    case VelodyneModel::kHdl32e: return 46.08 * kUs;
    case VelodyneModel::kHdl64eS2: return 48.0 * kUs;
    case VelodyneModel::kHdl64eS3: return 57.6 * kUs;
    case VelodyneModel::kVls128: return kVlsSequenceNs;
    case VelodyneModel::kUnknown: break;
  }
  return 0.0;
}

// Blocks per firing group in single-return mode.
int BlocksPerGroup(VelodyneModel model) {
  if (model == VelodyneModel::kVls128) return 4;
  if (model == VelodyneModel::kHdl64eS2 || model == VelodyneModel::kHdl64eS3) return 2;
  return 1;
}

void AssignRoles(VelodyneModel model, bool dual, PacketLayout* layout) {
  const int per_group = BlocksPerGroup(model);
  const bool is64 = per_group == 2;
  for (int b = 0; b < 12; ++b) {
    const auto ub = static_cast<std::size_t>(b);
    layout->partner[ub] = -1;
    layout->role[ub] = BlockRole::kSingle;
    if (!dual) {
      layout->group[ub] = static_cast<std::uint8_t>(b / per_group);
      continue;
    }
    if (model == VelodyneModel::kVls128) {
      // One firing sequence: pairs (0|1) ... (6|7), blocks 8-11 empty.
      layout->group[ub] = 0;
      if (b >= 8) {
        layout->role[ub] = BlockRole::kUnused;
        continue;
      }
    } else if (is64) {
      // Columns (blocks 4k, 4k+1) and (4k+2, 4k+3) carry the same firing.
      layout->group[ub] = static_cast<std::uint8_t>(b / 4);
      const bool first = (b % 4) < 2;
      layout->partner[ub] = static_cast<std::int8_t>(first ? b + 2 : b - 2);
      layout->role[ub] = first ? BlockRole::kLast : BlockRole::kStrongest;
      continue;
    } else {
      layout->group[ub] = static_cast<std::uint8_t>(b / 2);
    }
    const bool even = b % 2 == 0;
    layout->partner[ub] = static_cast<std::int8_t>(even ? b + 1 : b - 1);
    layout->role[ub] = even ? BlockRole::kLast : BlockRole::kStrongest;
  }
  const int blocks_used = (dual && model == VelodyneModel::kVls128) ? 8 : 12;
  const int per = dual ? (model == VelodyneModel::kVls128 ? 8 : 2 * per_group) : per_group;
  layout->groups = static_cast<std::uint8_t>(blocks_used / per);
}

double ChannelOffset(VelodyneModel model, int group, int block, int channel) {
  switch (model) {
    case VelodyneModel::kVlp16:
    case VelodyneModel::kPuckHiRes: return Vlp16Offset(group, channel);
    case VelodyneModel::kVlp32ab:
    case VelodyneModel::kVlp32c: return Vlp32Offset(group, channel);
    case VelodyneModel::kHdl32e: return Hdl32Offset(group, channel);
    case VelodyneModel::kHdl64eS2: return Hdl64Offset(false, group, channel);
    case VelodyneModel::kHdl64eS3: return Hdl64Offset(true, group, channel);
    case VelodyneModel::kVls128: {
      const int bank = block;  // the caller passes the bank here
      return kVlsSequenceNs * group + Vls128LaserOffsetNs(32 * bank + channel);
    }
    case VelodyneModel::kUnknown: break;
  }
  return 0.0;
}

}  // namespace

double Vls128LaserOffsetNs(int laser) noexcept {
  const int firing_group = laser / 8;  // lasers fire 8 at a time, 16 groups per sequence
  return kVlsChannelNs * firing_group + (firing_group >= 8 ? kVlsGapNs : 0.0);
}

int BankOfFlag(std::uint16_t flag) noexcept {
  switch (flag) {
    case 0xEEFF: return 0;
    case 0xDDFF: return 1;
    case 0xCCFF: return 2;
    case 0xBBFF: return 3;
    default: return -1;
  }
}

std::uint16_t FlagOfBank(int bank) noexcept {
  static constexpr std::uint16_t kFlags[4] = {0xEEFF, 0xDDFF, 0xCCFF, 0xBBFF};
  return kFlags[bank & 3];
}

int StandardBank(VelodyneModel model, bool dual, int block) noexcept {
  if (model == VelodyneModel::kVls128) {
    if (dual) return block < 8 ? (block / 2) % 4 : -1;
    return block % 4;
  }
  if (model == VelodyneModel::kHdl64eS2 || model == VelodyneModel::kHdl64eS3) return block % 2;
  return 0;
}

ModelTraits TraitsOf(VelodyneModel model) noexcept {
  ModelTraits t;
  t.lasers = VelodyneLaserCount(model);
  switch (model) {
    case VelodyneModel::kVlp32ab:
    case VelodyneModel::kVlp32c:
    case VelodyneModel::kVls128: t.distance_unit_m = 0.004; break;
    default: t.distance_unit_m = 0.002; break;
  }
  t.bank_flags = model == VelodyneModel::kHdl64eS2 || model == VelodyneModel::kHdl64eS3 ||
                 model == VelodyneModel::kVls128;
  t.sixteen_per_firing = model == VelodyneModel::kVlp16 || model == VelodyneModel::kPuckHiRes;
  // VLS-128: the top of the hour is aligned with the 4th firing group (lasers 24-31) of the
  // sequence; with our channel time that is 3 × 2.665 µs (8.7 µs in decoders using 2.89 µs).
  if (model == VelodyneModel::kVls128) t.stamp_after_first_firing_ns = Vls128LaserOffsetNs(24);
  return t;
}

PacketLayout MakeLayout(VelodyneModel model, bool dual) {
  PacketLayout layout;
  AssignRoles(model, dual, &layout);
  layout.group_period_ns = GroupPeriodNs(model);
  for (int b = 0; b < 12; ++b) {
    const auto ub = static_cast<std::size_t>(b);
    const int g = layout.group[ub];
    // VLS-128: the standard bank order; the decoder uses bank_offset_ns by the block's flag.
    const int bank_or_block = model == VelodyneModel::kVls128 ? (dual ? b / 2 : b) % 4 : b;
    const double group_start =
        model == VelodyneModel::kVls128 ? kVlsSequenceNs * g : ChannelOffset(model, g, b, 0);
    for (int j = 0; j < 32; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const double t = ChannelOffset(model, g, bank_or_block, j);
      layout.offset_ns[ub][uj] = static_cast<std::int32_t>(std::lround(t));
      layout.in_group_ns[ub][uj] = static_cast<float>(t - group_start);
    }
  }
  for (int bank = 0; bank < 4; ++bank) {
    for (int j = 0; j < 32; ++j) {
      layout.bank_offset_ns[static_cast<std::size_t>(bank)][static_cast<std::size_t>(j)] =
          static_cast<float>(Vls128LaserOffsetNs(32 * bank + j));
    }
  }
  return layout;
}

}  // namespace sextant::drivers::velodyne_internal
