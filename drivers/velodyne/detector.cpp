// Model detection: product id first; for 0x21 (HDL-32E, but also early VLP-16 firmware) and for
// packets without a known id, the device-clock period between consecutive packets decides among
// the models with that block structure.
#include <cmath>
#include <cstdlib>

#include "sextant/drivers/velodyne.hpp"

namespace sextant::drivers {
namespace {

constexpr std::int64_t kHourUs = 3'600'000'000LL;

bool LooksDual(const VelodynePacketInfo& info) {
  if (info.return_mode == static_cast<std::uint8_t>(VelodyneReturnMode::kDual)) return true;
  // Dual packets repeat each azimuth in block pairs, and successive pairs are distinct firings
  // (a packet whose blocks all carry one azimuth, e.g. zeros or a stopped head, is not dual).
  for (std::size_t b = 0; b < 12; b += 2) {
    if (info.azimuths[b] != info.azimuths[b + 1]) return false;
    if (b + 2 < 12 && info.azimuths[b] == info.azimuths[b + 2]) return false;
  }
  return true;
}

bool IsHdl64(const VelodynePacketInfo& info) {
  for (std::size_t b = 0; b < 12; ++b) {
    if (info.flags[b] != (b % 2 == 0 ? 0xEEFF : 0xDDFF)) return false;
  }
  return true;
}

// The candidate whose nominal period is nearest to the measured one.
VelodyneModel NearestPeriod(const VelodyneModel* candidates, int n, bool dual, double period_ns) {
  VelodyneModel best = candidates[0];
  double best_err = 1e300;
  for (int i = 0; i < n; ++i) {
    const double err = std::fabs(static_cast<double>(NominalPacketPeriodNs(candidates[i], dual)) - period_ns);
    if (err < best_err) {
      best_err = err;
      best = candidates[i];
    }
  }
  return best;
}

}  // namespace

std::optional<VelodyneModel> VelodyneModelDetector::Offer(const VelodynePacketInfo& info) {
  if (decided_) return decided_;
  if (IsHdl64(info)) {
    // S2 and S3 share the layout; S3 is the later and commoner unit (override with --model).
    guess_ = VelodyneModel::kHdl64eS3;
    decided_ = guess_;
    return decided_;
  }
  const VelodyneModel by_id = ModelFromProductId(info.product_id);
  if (by_id != VelodyneModel::kUnknown && info.product_id != 0x21) {
    guess_ = by_id;
    decided_ = by_id;
    return decided_;
  }
  guess_ = by_id != VelodyneModel::kUnknown ? by_id : VelodyneModel::kVlp16;
  if (previous_) {
    std::int64_t dt = static_cast<std::int64_t>(info.device_time_us) -
                      static_cast<std::int64_t>(previous_->device_time_us);
    if (dt < 0) dt += kHourUs;  // the hour wrapped between the two packets
    if (dt > 0 && dt < 5000) {
      static constexpr VelodyneModel kId21[] = {VelodyneModel::kHdl32e, VelodyneModel::kVlp16};
      static constexpr VelodyneModel kAny[] = {VelodyneModel::kHdl32e, VelodyneModel::kVlp16,
                                               VelodyneModel::kVlp32c};
      const bool id21 = info.product_id == 0x21;
      decided_ = NearestPeriod(id21 ? kId21 : kAny, id21 ? 2 : 3, LooksDual(info),
                               static_cast<double>(dt) * 1000.0);
      guess_ = *decided_;
      return decided_;
    }
  }
  previous_ = info;
  return std::nullopt;
}

}  // namespace sextant::drivers
