// The data packet decoder: blocks → firings → calibrated points with times.
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "decoder_internal.hpp"
#include "layout.hpp"
#include "sextant/drivers/velodyne.hpp"
#include "sextant/point.hpp"
#include "trig_table.hpp"

namespace sextant::drivers {

using velodyne_internal::BlockRole;
using velodyne_internal::PacketLayout;

namespace {

constexpr std::uint32_t kMaxDeviceUs = 3'600'000'000U;
// A plausible azimuth step between firing groups, 0.01° (5°: far beyond any rotation rate).
constexpr float kMaxStepUnits = 500.0F;

std::uint16_t U16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

bool IsDual(VelodyneModel model, const std::uint8_t* data) {
  if (model == VelodyneModel::kHdl64eS2 || model == VelodyneModel::kHdl64eS3) {
    // No return-mode byte: dual packets repeat the firing in columns (0,1) and (2,3), and the
    // next firing (columns 4,5) has moved on; a packet whose azimuths are all equal is not dual.
    return U16(data + 2) == U16(data + 202) && U16(data) == U16(data + 200) &&
           U16(data + 2) != U16(data + 402);
  }
  return data[1204] == static_cast<std::uint8_t>(VelodyneReturnMode::kDual);
}

float Step(float from, float to) {
  float d = to - from;
  if (d < 0.0F) d += 36000.0F;
  return d <= kMaxStepUnits ? d : 0.0F;
}

}  // namespace

VelodyneDecoder::VelodyneDecoder(VelodyneDecoderOptions options) : options_(std::move(options)) {}

Result<VelodyneDecoder> VelodyneDecoder::Create(VelodyneDecoderOptions options) {
  if (!std::isfinite(options.min_range_m) || !std::isfinite(options.max_range_m) ||
      options.min_range_m < 0.0 || options.max_range_m < 0.0) {
    return Status(StatusCode::kInvalidArgument, "min_range_m and max_range_m must be >= 0");
  }
  if (options.max_range_m > 0.0 && options.max_range_m <= options.min_range_m) {
    return Status(StatusCode::kInvalidArgument, "max_range_m must be above min_range_m");
  }
  if (options.decimation == 0) {
    return Status(StatusCode::kInvalidArgument, "decimation must be >= 1");
  }
  VelodyneDecoder d(std::move(options));
  if (d.options_.model != VelodyneModel::kUnknown) {
    Status s = d.SetModel(d.options_.model);
    if (!s.ok()) return s;
  }
  return d;
}

Status VelodyneDecoder::SetModel(VelodyneModel model) {
  auto layouts = std::make_shared<Layouts>();
  layouts->single = velodyne_internal::MakeLayout(model, false);
  layouts->dual = velodyne_internal::MakeLayout(model, true);
  layouts->traits = velodyne_internal::TraitsOf(model);
  layouts_ = layouts;
  model_ = model;
  distance_unit_m_ = static_cast<float>(layouts->traits.distance_unit_m);
  const bool is64 = model == VelodyneModel::kHdl64eS2 || model == VelodyneModel::kHdl64eS3;
  if (!options_.calibration.lasers.empty()) return SetCalibration(options_.calibration);
  Result<VelodyneCalibration> def = DefaultVelodyneCalibration(model);
  if (def) return SetCalibration(*def);
  if (is64) return Status::Ok();  // the status stream will deliver it
  return Status(StatusCode::kInvalidArgument, def.status().message());
}

namespace {

// The HDL-64E extras of one laser: near-range correction and intensity data, when present.
template <typename Table, typename Extras>
void SetHdl64Corrections(const VelodyneLaserCalibration& c, Table* t, Extras* x) {
  // A laser without x/y values has no two-point calibration (the formula would then pull the
  // near range towards 0 correction): keep the far correction alone for it.
  t->near_range = c.dist_correction_x_m != 0.0 || c.dist_correction_y_m != 0.0;
  x->dist_corr_x = static_cast<float>(c.dist_correction_x_m);
  x->dist_corr_y = static_cast<float>(c.dist_correction_y_m);
  const double f = 1.0 - c.focal_distance_m / 131.0;  // the manual: cm / 13100
  x->focal_offset = static_cast<float>(256.0 * f * f);
  x->focal_slope = static_cast<float>(c.focal_slope);
  x->min_intensity = static_cast<float>(c.min_intensity);
  x->max_intensity = static_cast<float>(c.max_intensity);
  // Intensity data present (and a usable range: VeloView divides by max − min).
  t->intensity = c.min_intensity < c.max_intensity &&
                 (c.focal_slope != 0.0 || c.min_intensity != 0 || c.max_intensity != 255);
}

}  // namespace

Status VelodyneDecoder::SetCalibration(const VelodyneCalibration& cal) {
  const auto n = static_cast<std::size_t>(VelodyneLaserCount(model_));
  if (cal.lasers.size() < n) {
    return Status(StatusCode::kInvalidArgument,
                  "calibration '" + cal.source + "' has " + std::to_string(cal.lasers.size()) +
                      " lasers, " + VelodyneModelName(model_) + " needs " + std::to_string(n));
  }
  lasers_.assign(n, LaserTable{});
  hdl64_.assign(model_ == VelodyneModel::kHdl64eS2 || model_ == VelodyneModel::kHdl64eS3 ? n : 0,
                Hdl64Extras{});
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cal.lasers[a].vert_correction_deg < cal.lasers[b].vert_correction_deg;
  });
  constexpr double kDegToRad = 0.017453292519943295;
  const bool is64 = model_ == VelodyneModel::kHdl64eS2 || model_ == VelodyneModel::kHdl64eS3;
  for (std::size_t i = 0; i < n; ++i) {
    const VelodyneLaserCalibration& c = cal.lasers[i];
    LaserTable& t = lasers_[i];
    t.cos_vert = static_cast<float>(std::cos(c.vert_correction_deg * kDegToRad));
    t.sin_vert = static_cast<float>(std::sin(c.vert_correction_deg * kDegToRad));
    t.rot_units = static_cast<float>(c.rot_correction_deg * 100.0);
    t.dist_corr = static_cast<float>(c.dist_correction_m);
    t.vert_offset = static_cast<float>(c.vert_offset_m);
    t.horiz_offset = static_cast<float>(c.horiz_offset_m);
    t.calibrated = true;
    if (is64) SetHdl64Corrections(c, &t, &hdl64_[i]);
  }
  for (std::size_t rank = 0; rank < n; ++rank) lasers_[order[rank]].ring = static_cast<std::uint16_t>(rank);
  return Status::Ok();
}

void VelodyneDecoder::Decode(const std::uint8_t* data, std::size_t size, TimeNs capture_time,
                             std::vector<VelodynePoint>* out) {
  ++stats_.packets;
  if (data == nullptr || size < kVelodyneDataPacketSize) {
    ++stats_.short_packets;
    return;
  }
  if (size > kVelodyneDataPacketSize) ++stats_.long_packets;
  if (model_ == VelodyneModel::kUnknown) {
    Result<VelodynePacketInfo> info = ParseVelodynePacketInfo(data, size);
    const std::optional<VelodyneModel> decided = detector_.Offer(*info);
    if (!decided) {
      if (!held_.empty()) ++stats_.unknown_model;  // the held one is replaced
      held_.assign(data, data + kVelodyneDataPacketSize);
      held_time_ = capture_time;
      return;
    }
    if (*decided == VelodyneModel::kUnknown || !SetModel(*decided).ok()) {
      ++stats_.unknown_model;
      return;
    }
    if (!held_.empty()) {
      const std::vector<std::uint8_t> held = std::move(held_);
      held_.clear();
      DecodeKnown(held.data(), held_time_, out);
    }
  }
  DecodeKnown(data, capture_time, out);
}

void VelodyneDecoder::Flush(std::vector<VelodynePoint>* out) {
  if (held_.empty()) return;
  const std::vector<std::uint8_t> held = std::move(held_);
  held_.clear();
  const VelodyneModel guess = detector_.Guess();
  if (guess == VelodyneModel::kUnknown || !SetModel(guess).ok()) {
    ++stats_.unknown_model;
    return;
  }
  DecodeKnown(held.data(), held_time_, out);
}

TimeNs VelodyneDecoder::PacketBaseTime(const std::uint8_t* data, TimeNs capture_time) {
  if (options_.time_source == VelodyneTimeSource::kCapture) return capture_time;
  const std::uint32_t us = static_cast<std::uint32_t>(data[1200]) |
                           (static_cast<std::uint32_t>(data[1201]) << 8) |
                           (static_cast<std::uint32_t>(data[1202]) << 16) |
                           (static_cast<std::uint32_t>(data[1203]) << 24);
  if (us >= kMaxDeviceUs) {
    ++stats_.bad_timestamp;
    return capture_time;
  }
  // The stamp is resolved to a full time first, then moved back to the first firing in signed
  // time: a VLS-128 packet stamped 3 µs past the hour starts 5 µs before it (previous hour).
  const auto lead = static_cast<TimeNs>(std::llround(layouts_->traits.stamp_after_first_firing_ns));
  return ResolveTopOfHour(us, capture_time) - lead;
}

void VelodyneDecoder::DecodeKnown(const std::uint8_t* data, TimeNs capture_time,
                                  std::vector<VelodynePoint>* out) {
  const bool is64 = model_ == VelodyneModel::kHdl64eS2 || model_ == VelodyneModel::kHdl64eS3;
  if (is64) {
    hdl64_status_.Offer(data[1204], data[1205]);
    if (lasers_.empty()) {
      if (!hdl64_status_.calibration() || !SetCalibration(*hdl64_status_.calibration()).ok()) {
        ++stats_.waiting_for_calibration;
        return;
      }
    }
  }
  ++stats_.packets_decoded;
  const bool dual = IsDual(model_, data);
  const TimeNs base = PacketBaseTime(data, capture_time);
  PacketAzimuths az;
  ComputeAzimuths(data, dual, base, &az);
  for (int b = 0; b < 12; ++b) DecodeBlock(data, b, dual, base, az, out);
}

void VelodyneDecoder::ComputeAzimuths(const std::uint8_t* data, bool dual, TimeNs base,
                                      PacketAzimuths* az) {
  const PacketLayout& layout = dual ? layouts_->dual : layouts_->single;
  const int groups = layout.groups;
  for (int b = 11; b >= 0; --b) {  // the first block of each group wins
    const std::size_t g = layout.group[static_cast<std::size_t>(b)];
    az->group_azimuth[g] = static_cast<float>(velodyne_internal::NormalizeAzimuth(U16(data + 100 * b + 2)));
  }
  std::array<float, 12> step{};
  for (int g = 0; g + 1 < groups; ++g) {
    const auto ug = static_cast<std::size_t>(g);
    step[ug] = Step(az->group_azimuth[ug], az->group_azimuth[ug + 1]);
  }
  if (groups >= 2) {
    step[static_cast<std::size_t>(groups - 1)] = step[static_cast<std::size_t>(groups - 2)];
  } else {
    // One group per packet (VLS-128 dual): the step from the previous packet's group.
    const TimeNs dt = base - previous_base_;
    const float s = Step(static_cast<float>(previous_group0_azimuth_), az->group_azimuth[0]);
    if (has_previous_packet_ && dt > 0 && dt < 10 * kNanosecondsPerMillisecond) {
      step[0] = s * static_cast<float>(layout.group_period_ns / static_cast<double>(dt));
      if (step[0] > kMaxStepUnits) step[0] = 0.0F;  // packets not consecutive
    } else {
      step[0] = last_step_units_;
    }
  }
  last_step_units_ = step[static_cast<std::size_t>(groups - 1)];
  previous_group0_azimuth_ = static_cast<std::uint16_t>(az->group_azimuth[0]);
  previous_base_ = base;
  has_previous_packet_ = true;
  const bool interpolate = options_.interpolate_azimuth && !options_.veloview_compatible;
  for (std::size_t g = 0; g < 12; ++g) {
    az->rate[g] = interpolate ? step[g] / static_cast<float>(layout.group_period_ns) : 0.0F;
  }
}

bool VelodyneDecoder::Keep(float distance) {
  if (distance < static_cast<float>(options_.min_range_m)) {
    ++stats_.below_min_range;
    return false;
  }
  if (options_.max_range_m > 0.0 && distance > static_cast<float>(options_.max_range_m)) {
    ++stats_.above_max_range;
    return false;
  }
  if (options_.decimation > 1 && ++decimation_counter_ % options_.decimation != 0) {
    ++stats_.decimated;
    return false;
  }
  decimation_counter_ %= options_.decimation;
  return true;
}

}  // namespace sextant::drivers
