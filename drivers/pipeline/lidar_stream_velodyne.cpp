// Velodyne: decoder (model detection, calibration, clock) + azimuth/time scan assembler.
#include <utility>

#include "lidar_stream.hpp"
#include "sextant/drivers/velodyne_calibration.hpp"

namespace sextant::drivers::pipeline {
namespace {

class VelodyneLidarStream final : public LidarStream {
 public:
  VelodyneLidarStream(VelodyneDecoder decoder, const VelodyneScanOptions& scan)
      : decoder_(std::move(decoder)), assembler_(scan) {}

  Status Add(const Packet& packet, std::vector<Scan>* scans, std::vector<ImuSample>*) override {
    points_.clear();
    decoder_.Decode(packet.payload.data(), packet.payload.size(), packet.time, &points_);
    Assemble(scans);
    return Status::Ok();  // the decoder counts what it rejects; nothing to say per packet
  }

  void Flush(std::vector<Scan>* scans) override {
    points_.clear();
    decoder_.Flush(&points_);
    Assemble(scans);
    assembler_.Flush(&done_);
    Deliver(scans);
  }

  std::string model() const override {
    return decoder_.model() == VelodyneModel::kUnknown ? "auto" : VelodyneModelName(decoder_.model());
  }
  std::uint64_t points() const override { return points_out_; }

  void AppendCounters(NamedCounters* out) const override {
    const VelodyneDecodeStats& s = decoder_.stats();
    out->insert(out->end(), {{"velodyne_packets", s.packets, false},
                             {"velodyne_short_packets", s.short_packets, true},
                             {"velodyne_long_packets", s.long_packets, false},
                             {"velodyne_unknown_model_packets", s.unknown_model, true},
                             {"velodyne_waiting_for_calibration", s.waiting_for_calibration, true},
                             {"velodyne_bad_flag_blocks", s.bad_flag_blocks, true},
                             {"velodyne_bad_azimuth_blocks", s.bad_azimuth_blocks, true},
                             {"velodyne_bad_timestamps", s.bad_timestamp, false},
                             {"velodyne_zero_distance", s.zero_distance, true},
                             {"velodyne_below_min_range", s.below_min_range, true},
                             {"velodyne_above_max_range", s.above_max_range, true},
                             {"velodyne_decimated", s.decimated, true},
                             {"velodyne_uncalibrated_lasers", s.uncalibrated_lasers, true},
                             {"velodyne_dual_identical", s.dual_identical, false}});
  }

 private:
  void Assemble(std::vector<Scan>* scans) {
    if (!points_.empty()) assembler_.Add(points_, &done_);
    Deliver(scans);
  }
  void Deliver(std::vector<Scan>* scans) {
    for (VelodyneScan& s : done_) {
      scans->push_back(ToScan(s));
      points_out_ += s.points.size();
      assembler_.Recycle(std::move(s));  // its buffer holds a later scan: no fresh 10 MB pages
    }
    done_.clear();
  }

  VelodyneDecoder decoder_;
  VelodyneScanAssembler assembler_;
  std::vector<VelodynePoint> points_;
  std::vector<VelodyneScan> done_;
  std::uint64_t points_out_ = 0;
};

}  // namespace

Result<std::unique_ptr<LidarStream>> CreateVelodyneStream(const LidarSetup& setup) {
  Result<VelodyneDecoder> decoder = VelodyneDecoder::Create(setup.velodyne);
  if (!decoder) return decoder.status();
  return std::unique_ptr<LidarStream>(
      std::make_unique<VelodyneLidarStream>(std::move(*decoder), setup.velodyne_scan));
}

}  // namespace sextant::drivers::pipeline
