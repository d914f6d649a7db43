// The public packet layout (velodyne_layout.hpp), built from the decoder's own tables (layout.cpp).
#include "layout.hpp"
#include "sextant/drivers/velodyne_layout.hpp"

namespace sextant::drivers {

using velodyne_internal::BlockRole;

VelodynePacketLayout VelodynePacketLayoutOf(VelodyneModel model, bool dual) {
  VelodynePacketLayout out;
  out.model = model;
  out.dual = dual;
  if (model == VelodyneModel::kUnknown) return out;
  const velodyne_internal::PacketLayout in = velodyne_internal::MakeLayout(model, dual);
  const velodyne_internal::ModelTraits traits = velodyne_internal::TraitsOf(model);
  out.groups = in.groups;
  out.group_period_ns = in.group_period_ns;
  out.packet_period_ns = NominalPacketPeriodNs(model, dual);
  out.distance_unit_m = traits.distance_unit_m;
  out.stamp_after_first_firing_ns = traits.stamp_after_first_firing_ns;
  out.role = in.role;
  out.partner = in.partner;
  out.group = in.group;
  const bool vls = model == VelodyneModel::kVls128;
  for (std::size_t b = 0; b < 12; ++b) {
    const int bank = velodyne_internal::StandardBank(model, dual, static_cast<int>(b));
    const bool used = in.role[b] != BlockRole::kUnused && bank >= 0;
    out.flag[b] = used ? velodyne_internal::FlagOfBank(bank) : std::uint16_t{0};
    const double group_start = vls ? in.group_period_ns * in.group[b]
                                   : static_cast<double>(in.offset_ns[b][0]) - static_cast<double>(in.in_group_ns[b][0]);
    if (in.group[b] < out.groups) out.group_start_ns[in.group[b]] = group_start;
    for (std::size_t j = 0; j < 32; ++j) {
      if (!used) continue;
      const int laser = velodyne_internal::LaserOf(traits, bank, static_cast<int>(j));
      out.laser[b][j] = static_cast<std::uint16_t>(laser);
      out.offset_ns[b][j] = vls ? group_start + velodyne_internal::Vls128LaserOffsetNs(laser)
                                : static_cast<double>(in.offset_ns[b][j]);
    }
  }
  return out;
}

std::uint8_t VelodyneProductId(VelodyneModel model) noexcept {
  switch (model) {
    case VelodyneModel::kHdl32e: return 0x21;
    case VelodyneModel::kVlp16: return 0x22;
    case VelodyneModel::kVlp32ab: return 0x23;
    case VelodyneModel::kPuckHiRes: return 0x24;
    case VelodyneModel::kVlp32c: return 0x28;
    case VelodyneModel::kVls128: return 0xA1;
    default: return 0;
  }
}

}  // namespace sextant::drivers
