// Model names, product ids, packet periods and the top-of-hour rule.
#include <algorithm>
#include <cctype>
#include <string>

#include "layout.hpp"
#include "sextant/drivers/velodyne.hpp"

namespace sextant::drivers {
namespace {

std::string Canonical(std::string_view name) {
  std::string out;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) != 0) {
      out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
  }
  return out;
}

}  // namespace

const char* VelodyneModelName(VelodyneModel model) noexcept {
  switch (model) {
    case VelodyneModel::kVlp16: return "VLP-16";
    case VelodyneModel::kPuckHiRes: return "Puck-Hi-Res";
    case VelodyneModel::kVlp32ab: return "VLP-32A/B";
    case VelodyneModel::kVlp32c: return "VLP-32C";
    case VelodyneModel::kHdl32e: return "HDL-32E";
    case VelodyneModel::kHdl64eS2: return "HDL-64E-S2";
    case VelodyneModel::kHdl64eS3: return "HDL-64E-S3";
    case VelodyneModel::kVls128: return "VLS-128";
    case VelodyneModel::kUnknown: break;
  }
  return "unknown";
}

VelodyneModel ParseVelodyneModel(std::string_view name) noexcept {
  const std::string c = Canonical(name);
  struct Alias {
    const char* name;
    VelodyneModel model;
  };
  static constexpr Alias kAliases[] = {
      {"vlp16", VelodyneModel::kVlp16},        {"pucklite", VelodyneModel::kVlp16},
      {"puck", VelodyneModel::kVlp16},         {"puckhires", VelodyneModel::kPuckHiRes},
      {"hires", VelodyneModel::kPuckHiRes},    {"vlp32ab", VelodyneModel::kVlp32ab},
      {"vlp32a", VelodyneModel::kVlp32ab},     {"vlp32b", VelodyneModel::kVlp32ab},
      {"vlp32c", VelodyneModel::kVlp32c},      {"vlp32", VelodyneModel::kVlp32c},
      {"hdl32e", VelodyneModel::kHdl32e},      {"hdl32", VelodyneModel::kHdl32e},
      {"hdl64es2", VelodyneModel::kHdl64eS2},  {"hdl64s2", VelodyneModel::kHdl64eS2},
      {"hdl64es3", VelodyneModel::kHdl64eS3},  {"hdl64s3", VelodyneModel::kHdl64eS3},
      {"hdl64e", VelodyneModel::kHdl64eS3},    {"hdl64", VelodyneModel::kHdl64eS3},
      {"vls128", VelodyneModel::kVls128},      {"alphaprime", VelodyneModel::kVls128},
  };
  for (const Alias& a : kAliases) {
    if (c == a.name) return a.model;
  }
  return VelodyneModel::kUnknown;
}

int VelodyneLaserCount(VelodyneModel model) noexcept {
  switch (model) {
    case VelodyneModel::kVlp16:
    case VelodyneModel::kPuckHiRes: return 16;
    case VelodyneModel::kVlp32ab:
    case VelodyneModel::kVlp32c:
    case VelodyneModel::kHdl32e: return 32;
    case VelodyneModel::kHdl64eS2:
    case VelodyneModel::kHdl64eS3: return 64;
    case VelodyneModel::kVls128: return 128;
    case VelodyneModel::kUnknown: break;
  }
  return 0;
}

VelodyneModel ModelFromProductId(std::uint8_t product_id) noexcept {
  switch (product_id) {
    case 0x21: return VelodyneModel::kHdl32e;
    case 0x22: return VelodyneModel::kVlp16;
    case 0x23: return VelodyneModel::kVlp32ab;
    case 0x24: return VelodyneModel::kPuckHiRes;
    case 0x28: return VelodyneModel::kVlp32c;
    case 0xA1: return VelodyneModel::kVls128;
    default: return VelodyneModel::kUnknown;
  }
}

TimeNs NominalPacketPeriodNs(VelodyneModel model, bool dual) noexcept {
  if (model == VelodyneModel::kUnknown) return 0;
  const auto layout = velodyne_internal::MakeLayout(model, dual);
  return static_cast<TimeNs>(layout.group_period_ns * layout.groups + 0.5);
}

TimeNs ResolveTopOfHour(std::uint32_t device_us, TimeNs reference) noexcept {
  constexpr TimeNs kHour = 3600 * kNanosecondsPerSecond;
  TimeNs hour_start = reference / kHour * kHour;
  if (reference < 0 && hour_start != reference) hour_start -= kHour;  // floor for negatives
  TimeNs t = hour_start + MicrosecondsToNs(device_us);
  if (t - reference > kHour / 2) t -= kHour;
  if (reference - t > kHour / 2) t += kHour;
  return t;
}

Result<VelodynePacketInfo> ParseVelodynePacketInfo(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr || size < kVelodyneDataPacketSize) {
    return Status(StatusCode::kCorruptData,
                  "Velodyne data packet is " + std::to_string(size) + " bytes, expected 1206");
  }
  VelodynePacketInfo info;
  for (std::size_t b = 0; b < 12; ++b) {
    const std::uint8_t* blk = data + 100 * b;
    info.flags[b] = static_cast<std::uint16_t>(blk[0] | (blk[1] << 8));
    info.azimuths[b] = static_cast<std::uint16_t>(blk[2] | (blk[3] << 8));
  }
  info.device_time_us = static_cast<std::uint32_t>(data[1200]) |
                        (static_cast<std::uint32_t>(data[1201]) << 8) |
                        (static_cast<std::uint32_t>(data[1202]) << 16) |
                        (static_cast<std::uint32_t>(data[1203]) << 24);
  info.return_mode = data[1204];
  info.product_id = data[1205];
  return info;
}

std::uint64_t VelodyneDecodeStats::DiscardedReturns() const {
  return zero_distance + below_min_range + above_max_range + decimated + uncalibrated_lasers +
         bad_block_returns;
}

}  // namespace sextant::drivers
