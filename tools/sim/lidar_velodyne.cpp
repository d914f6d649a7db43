// Simulated spinning Velodynes (vlp16, vlp32c, hdl32e, vls128): every channel of every packet fires
// at the time the drivers' layout gives it (velodyne_layout.hpp), at the azimuth the head has at
// that instant, from the sensor pose at that instant; packets are built with the drivers' encoder.
#include <cmath>
#include <string>
#include <vector>

#include "sextant/drivers/velodyne_encoder.hpp"
#include "sim/lidar_echo.hpp"
#include "sim/lidar_factories.hpp"
#include "sim/packet_schedule.hpp"

namespace sextant::sim {
namespace {

using drivers::VelodyneBlockRole;
using drivers::VelodyneModel;

constexpr double kDegToRad = 0.017453292519943295;
constexpr TimeNs kHourUs = 3'600'000'000LL;
// Dual return: the second beam's offset (about half a Velodyne beam's 3 mrad divergence) and the
// range gap beyond which the two make separate echoes.
constexpr double kEdgeOffsetDeg = 0.1;
constexpr double kSecondEchoGapM = 0.5;

// Specified maximum ranges, m (the manuals' figures).
double MaxRangeOf(VelodyneModel model) {
  switch (model) {
    case VelodyneModel::kVlp32c: return 200.0;
    case VelodyneModel::kVls128: return 245.0;
    default: return 100.0;  // VLP-16, HDL-32E
  }
}

// The pose at firing time t; firings sharing a time (VLP-32C pairs, VLS-128 groups of 8) share
// one PoseFunction call.
class PoseCache {
 public:
  explicit PoseCache(const PoseFunction& pose) : pose_(pose) {}
  const Eigen::Isometry3d& At(TimeNs t) {
    if (!valid_ || t != time_) {
      value_ = pose_(t);
      time_ = t;
      valid_ = true;
    }
    return value_;
  }

 private:
  const PoseFunction& pose_;
  Eigen::Isometry3d value_ = Eigen::Isometry3d::Identity();
  TimeNs time_ = 0;
  bool valid_ = false;
};

class VelodyneLidar final : public LidarModel {
 public:
  VelodyneLidar(VelodyneModel model, const LidarSimOptions& o, drivers::VelodyneCalibration cal)
      : model_(model),
        options_(o),
        layout_(drivers::VelodynePacketLayoutOf(model, o.dual_return)),
        caster_(o, MaxRangeOf(model)),
        schedule_(layout_.packet_period_ns, LastFiringNs(layout_)),
        rotation_ns_(std::llround(60e9 / o.rotation_rpm)) {
    for (const drivers::VelodyneLaserCalibration& l : cal.lasers) {
      const double w = l.vert_correction_deg * kDegToRad;
      lasers_.push_back({std::cos(w), std::sin(w), l.rot_correction_deg});
    }
  }

  std::string sensor_model() const override { return drivers::VelodyneModelName(model_); }
  std::string source_address() const override { return "192.168.1.201"; }
  std::uint16_t data_port() const override { return drivers::kVelodyneDataPort; }
  std::uint16_t source_port() const override { return drivers::kVelodyneDataPort; }

  Status Emit(TimeNs begin, TimeNs end, const PoseFunction& pose, const CastFunction& cast,
              const DatagramSink& sink) override {
    const PacketRange range = schedule_.Take(begin, end);
    PoseCache poses(pose);
    for (std::int64_t k = range.first; k < range.last; ++k) {
      SimDatagram d;
      Status s = BuildPacket(schedule_.Start(k), poses, cast, &d);
      if (!s.ok()) return s;
      sink(std::move(d));
    }
    return Status::Ok();
  }

 private:
  struct ChannelPair {
    drivers::VelodyneChannelReturn last;       ///< the last (farthest) echo
    drivers::VelodyneChannelReturn strongest;  ///< the strongest, or second strongest (see Fire)
  };
  struct Laser {
    double cos_elev = 1.0;
    double sin_elev = 0.0;
    double azimuth_offset_deg = 0.0;  ///< δ: the beam points at head azimuth − δ
  };

  static TimeNs LastFiringNs(const drivers::VelodynePacketLayout& layout) {
    double last = 0.0;
    for (std::size_t b = 0; b < 12; ++b) {
      if (layout.role[b] == VelodyneBlockRole::kUnused) continue;
      for (double t : layout.offset_ns[b]) last = std::max(last, t);
    }
    return static_cast<TimeNs>(std::ceil(last));
  }

  // Head azimuth in degrees at packet_start + offset_ns (exact: the phase is taken in integers).
  double HeadAzimuthDeg(TimeNs packet_start, double offset_ns) const {
    TimeNs phase = packet_start % rotation_ns_;
    if (phase < 0) phase += rotation_ns_;
    const double turns = (static_cast<double>(phase) + offset_ns) / static_cast<double>(rotation_ns_);
    return 360.0 * (turns - std::floor(turns));
  }

  // The channel value of an echo: distance counts of the model's unit, 0 for none.
  drivers::VelodyneChannelReturn ToChannel(const LidarEcho& e, std::uint8_t intensity) const {
    drivers::VelodyneChannelReturn r;
    if (!e.hit) return r;
    const long raw = std::lround(e.range / layout_.distance_unit_m);
    if (raw <= 0 || raw > 65535) return r;
    r.distance = static_cast<std::uint16_t>(raw);
    r.reflectivity = intensity;
    return r;
  }

  // One firing: the last and the strongest return (equal for a single echo). In dual mode a
  // second beam kEdgeOffsetDeg beside the first (the edge of the footprint) is cast too; when it
  // hits more than kSecondEchoGapM farther or nearer, the pulse has two echoes, each with half the
  // intensity: the last block gets the far one, the strongest block the near one (the strongest,
  // or the second strongest when the far one is also the strongest, as the format defines).
  ChannelPair Fire(TimeNs start, std::size_t b, std::size_t j, PoseCache& poses, const CastFunction& cast) {
    const double offset = layout_.offset_ns[b][j];
    const Laser& L = lasers_[layout_.laser[b][j]];
    const double alpha = (HeadAzimuthDeg(start, offset) - L.azimuth_offset_deg) * kDegToRad;
    const Eigen::Isometry3d& T = poses.At(start + std::llround(offset));
    const LidarEcho e = caster_.Cast(T.translation(), T.linear() * BeamDirection(L, alpha), cast);
    ChannelPair out;
    out.last = out.strongest = ToChannel(e, e.intensity);
    if (!layout_.dual || !e.hit) return out;
    const double edge_alpha = alpha + kEdgeOffsetDeg * kDegToRad;
    const LidarEcho edge = caster_.Cast(T.translation(), T.linear() * BeamDirection(L, edge_alpha), cast);
    if (!edge.hit || std::fabs(edge.true_range - e.true_range) <= kSecondEchoGapM) return out;
    const LidarEcho& near = edge.true_range < e.true_range ? edge : e;
    const LidarEcho& far = edge.true_range < e.true_range ? e : edge;
    out.last = ToChannel(far, static_cast<std::uint8_t>((far.intensity + 1) / 2));
    out.strongest = ToChannel(near, static_cast<std::uint8_t>((near.intensity + 1) / 2));
    return out;
  }

  static Eigen::Vector3d BeamDirection(const Laser& L, double alpha) {
    return {L.cos_elev * std::cos(alpha), -L.cos_elev * std::sin(alpha), L.sin_elev};
  }

  Status BuildPacket(TimeNs start, PoseCache& poses, const CastFunction& cast, SimDatagram* out) {
    drivers::VelodyneDataPacketContent c;
    // The stamp marks the layout's stamp point (VLS-128: the 4th firing group), not the start.
    const TimeNs stamp = start + std::llround(layout_.stamp_after_first_firing_ns);
    TimeNs us = stamp / 1000;
    if (stamp % 1000 < 0) --us;  // floor: the device clock counts whole µs
    c.device_time_us = static_cast<std::uint32_t>(((us % kHourUs) + kHourUs) % kHourUs);
    c.return_mode = layout_.dual ? drivers::VelodyneReturnMode::kDual : drivers::VelodyneReturnMode::kStrongest;
    for (std::size_t b = 0; b < 12; ++b) {
      const VelodyneBlockRole role = layout_.role[b];
      if (role == VelodyneBlockRole::kUnused) continue;
      if (role == VelodyneBlockRole::kStrongest) continue;  // filled with its last-return partner
      const double group_start = layout_.group_start_ns[layout_.group[b]];
      const long az = std::lround(HeadAzimuthDeg(start, group_start) * 100.0) % 36000;
      drivers::VelodyneBlockContent& blk = c.blocks[b];
      blk.azimuth = static_cast<std::uint16_t>(az);
      const std::int8_t partner = layout_.partner[b];
      drivers::VelodyneBlockContent* strongest =
          partner >= 0 ? &c.blocks[static_cast<std::size_t>(partner)] : nullptr;
      if (strongest != nullptr) strongest->azimuth = blk.azimuth;
      for (std::size_t j = 0; j < 32; ++j) {
        const ChannelPair fired = Fire(start, b, j, poses, cast);
        blk.channels[j] = strongest != nullptr ? fired.last : fired.strongest;
        if (strongest != nullptr) strongest->channels[j] = fired.strongest;
      }
    }
    out->time = start + schedule_.span() + options_.capture_latency_ns;
    out->source_port = source_port();
    out->destination_port = data_port();
    return drivers::EncodeVelodyneDataPacket(model_, c, &out->payload);
  }

  VelodyneModel model_;
  LidarSimOptions options_;
  drivers::VelodynePacketLayout layout_;
  EchoCaster caster_;
  PacketSchedule schedule_;
  TimeNs rotation_ns_;
  std::vector<Laser> lasers_;
};

}  // namespace

Result<std::unique_ptr<LidarModel>> MakeVelodyneLidar(VelodyneModel model, const LidarSimOptions& options) {
  if (!(options.rotation_rpm >= 300.0 && options.rotation_rpm <= 1200.0)) {
    return Status(StatusCode::kInvalidArgument, "Velodyne rotation_rpm must be in [300, 1200], got " +
                                                    std::to_string(options.rotation_rpm));
  }
  Result<drivers::VelodyneCalibration> cal = drivers::DefaultVelodyneCalibration(model);
  if (!cal) return cal.status();
  return std::unique_ptr<LidarModel>(std::make_unique<VelodyneLidar>(model, options, std::move(*cal)));
}

}  // namespace sextant::sim
