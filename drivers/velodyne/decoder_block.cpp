// One block of a data packet: 32 channels → points (dual pairing, calibration, time, azimuth).
#include "decoder_geometry.hpp"
#include "decoder_internal.hpp"
#include "layout.hpp"
#include "sextant/drivers/velodyne.hpp"
#include "sextant/point.hpp"
#include "trig_table.hpp"

namespace sextant::drivers {

using velodyne_internal::BlockRole;
using velodyne_internal::PacketLayout;

namespace {

std::uint16_t U16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

// Return index and flags of channel `j` of a dual block, from its partner; false = skip (the
// pair is identical and was emitted with the last-return block).
bool DualRole(BlockRole role, const std::uint8_t* blk, const std::uint8_t* partner, int j,
              std::uint8_t* index, std::uint8_t* flags, bool* identical) {
  const std::uint8_t* c = blk + 4 + 3 * j;
  const std::uint8_t* p = partner + 4 + 3 * j;
  const std::uint16_t d = U16(c), pd = U16(p);
  *identical = d == pd && c[2] == p[2];
  if (*identical) {
    *index = 0;
    *flags = kPointStrongest | kPointLast;
    return role == BlockRole::kLast;
  }
  if (pd == 0) {  // the partner has no return: this is the only one
    *index = 0;
    *flags = kPointStrongest | kPointLast;
    return true;
  }
  if (role == BlockRole::kLast) {
    *index = 1;
    *flags = static_cast<std::uint8_t>(kPointLast | (c[2] > p[2] ? kPointStrongest : 0));
  } else {
    *index = 0;
    *flags = static_cast<std::uint8_t>(c[2] >= p[2] ? kPointStrongest : 0);
  }
  return true;
}

// Returns with a non-zero distance in a block (what dropping the block discards).
std::uint64_t NonZeroReturns(const std::uint8_t* blk) {
  std::uint64_t n = 0;
  for (int j = 0; j < 32; ++j) n += U16(blk + 4 + 3 * j) != 0 ? 1U : 0U;
  return n;
}

int BankOf(const velodyne_internal::ModelTraits& traits, int lasers, std::uint16_t flag) {
  if (!traits.bank_flags) return flag == 0xEEFF ? 0 : -1;
  const int bank = velodyne_internal::BankOfFlag(flag);
  return (lasers == 64 && bank > 1) ? -1 : bank;
}

}  // namespace

void VelodyneDecoder::DecodeBlock(const std::uint8_t* data, int b, bool dual, TimeNs base,
                                  const PacketAzimuths& az, std::vector<VelodynePoint>* out) {
  const PacketLayout& layout = dual ? layouts_->dual : layouts_->single;
  const velodyne_internal::ModelTraits& traits = layouts_->traits;
  const auto ub = static_cast<std::size_t>(b);
  const std::uint8_t* blk = data + 100 * b;
  const BlockRole role = layout.role[ub];
  if (role == BlockRole::kUnused) {
    ++stats_.empty_dual_blocks;
    return;
  }
  const std::uint16_t raw_az = velodyne_internal::NormalizeAzimuth(U16(blk + 2));
  const int bank = BankOf(traits, traits.lasers, U16(blk));
  if (bank < 0) {
    ++stats_.bad_flag_blocks;
    stats_.bad_block_returns += NonZeroReturns(blk);
    return;
  }
  if (raw_az >= 36000) {  // 36000 itself is 360° = 0° (real HDL-32E data has it)
    ++stats_.bad_azimuth_blocks;
    stats_.bad_block_returns += NonZeroReturns(blk);
    return;
  }
  const bool veloview = options_.veloview_compatible;
  const std::uint8_t* partner =
      (role == BlockRole::kSingle || veloview) ? nullptr : data + 100 * layout.partner[ub];
  float half_step = 0.0F;
  if (veloview && traits.sixteen_per_firing && has_previous_block_) {
    half_step = static_cast<float>((raw_az + 36000 - previous_block_azimuth_) % 36000) * 0.5F;
  }
  previous_block_azimuth_ = raw_az;
  has_previous_block_ = true;
  const std::uint8_t single_flags = data[1204] == static_cast<std::uint8_t>(VelodyneReturnMode::kLast)
                                        ? std::uint8_t{kPointLast}
                                        : std::uint8_t{kPointStrongest};
  const std::size_t g = layout.group[ub];
  const bool vls = model_ == VelodyneModel::kVls128;
  const velodyne_internal::TrigTable& trig = velodyne_internal::TrigTable::Get();
  for (int j = 0; j < 32; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    std::uint8_t index = 0;
    std::uint8_t flags = single_flags;
    bool identical = false;
    if (partner != nullptr && !DualRole(role, blk, partner, j, &index, &flags, &identical)) continue;
    const std::uint8_t* c = blk + 4 + 3 * j;
    const std::uint16_t raw = U16(c);
    if (raw == 0) {
      ++stats_.zero_distance;
      continue;
    }
    if (identical) ++stats_.dual_identical;
    const int laser = velodyne_internal::LaserOf(traits, bank, j);
    if (static_cast<std::size_t>(laser) >= lasers_.size()) {
      ++stats_.uncalibrated_lasers;
      continue;
    }
    const LaserTable& L = lasers_[static_cast<std::size_t>(laser)];
    const float d = static_cast<float>(raw) * distance_unit_m_ + L.dist_corr;
    if (!Keep(d)) continue;
    const auto bank_u = static_cast<std::size_t>(bank);
    const float in_group = vls ? layout.bank_offset_ns[bank_u][uj] : layout.in_group_ns[ub][uj];
    const TimeNs offset =
        vls ? static_cast<TimeNs>(layout.group_period_ns * static_cast<double>(g) +
                                  static_cast<double>(in_group) + 0.5)
            : static_cast<TimeNs>(layout.offset_ns[ub][uj]);
    float a = static_cast<float>(raw_az) + (veloview ? (j >= 16 ? half_step : 0.0F)
                                                     : az.rate[g] * in_group);
    a = velodyne_internal::WrapUnits(a);
    float cs = 1.0F, sn = 0.0F;
    trig.At(velodyne_internal::WrapUnits(a - L.rot_units), &cs, &sn);
    VelodynePoint p;
    Place(L, static_cast<std::size_t>(laser), d, cs, sn, &p);
    p.distance_m = d;
    p.azimuth_deg = a * 0.01F;
    p.time = base + offset;
    p.laser = static_cast<std::uint16_t>(laser);
    p.ring = L.ring;
    p.block_azimuth = raw_az;
    p.intensity = L.intensity ? CorrectedIntensity(hdl64_[static_cast<std::size_t>(laser)], raw, c[2]) : c[2];
    p.return_index = index;
    p.flags = flags;
    out->push_back(p);
    ++stats_.points;
  }
}

}  // namespace sextant::drivers
