// LiveDecoder: CaptureSource's per-packet handling (Handle / SelectsLidar / HandleLidar /
// HandleImuRecord) on packets that arrive one at a time. Without metadata the rules are those of
// a capture without a metadata record: the first LiDAR stream that fits the model (or the one
// named), the model from the option or detected, the first kind of IMU data seen.
#include "live_decoder.hpp"

#include <utility>

#include "capture_notes.hpp"

namespace sextant::drivers::pipeline {
namespace {

CaptureTimeSource Resolved(CaptureTimeSource t) {
  return t == CaptureTimeSource::kAuto ? CaptureTimeSource::kCapture : t;
}

}  // namespace

Result<std::unique_ptr<LiveDecoder>> LiveDecoder::Create(const CaptureSourceOptions& options) {
  Result<ModelChoice> choice = ParseSensorModel(options.sensor_model);
  if (!choice) return choice.status();
  return std::unique_ptr<LiveDecoder>(new LiveDecoder(options, *choice));
}

LiveDecoder::LiveDecoder(CaptureSourceOptions options, ModelChoice choice)
    : options_(std::move(options)),
      choice_(choice),
      imu_records_(options_.imu_stream_id, Resolved(options_.time_source)) {
  info_.path = "live";
  info_.time_source = Resolved(options_.time_source);
  info_.lidar_model = options_.sensor_model;
}

void LiveDecoder::Add(const Packet& p, std::vector<TimedEvent>* out) {
  ++packets_;
  last_was_lidar_ = false;
  const StreamKind kind = demux_.Route(p).kind;
  switch (kind) {
    case StreamKind::kSextantMetadata: ++metadata_; return;  // live: settings come from options
    case StreamKind::kSextantImu: HandleImuRecord(p, out); return;
    case StreamKind::kVelodynePosition: ++position_; return;
    case StreamKind::kUnknown: ++unclaimed_; return;
    default: break;
  }
  if (!SelectsLidar(p, kind)) {
    ++other_lidar_;
    return;
  }
  last_was_lidar_ = true;
  HandleLidar(p, kind, out);
}

bool LiveDecoder::SelectsLidar(const Packet& p, StreamKind kind) {
  return lidar_selection_.Selects(p, kind, options_.lidar_stream, choice_, &info_);
}

void LiveDecoder::HandleLidar(const Packet& p, StreamKind kind, std::vector<TimedEvent>* out) {
  if (!lidar_ && lidar_error_.ok()) {
    Result<LidarSetup> setup =
        MakeLidarSetup(options_, MetadataSettings{}, choice_, kind, p.destination.port, info_.time_source, &info_.notes);
    Result<std::unique_ptr<LidarStream>> stream =
        setup ? LidarStream::Create(*setup) : Result<std::unique_ptr<LidarStream>>(setup.status());
    if (!stream) {
      lidar_error_ = stream.status();
      Note("LiDAR decoder not set up: " + lidar_error_.ToString());
    } else {
      lidar_ = std::move(*stream);
    }
  }
  if (!lidar_) {
    ++lidar_rejected_;
    return;
  }
  scans_buffer_.clear();
  imu_buffer_.clear();
  const Status st = lidar_->Add(p, &scans_buffer_, &imu_buffer_);
  if (!st.ok()) {
    ++lidar_rejected_;
    Note(st.ToString());
  }
  for (const ImuSample& s : imu_buffer_) PushImu(s, p, CaptureImuSource::kLivox, out);
  for (Scan& s : scans_buffer_) PushScan(std::move(s), p.index, p.time, out);
  info_.lidar_model = lidar_->model();
}

void LiveDecoder::HandleImuRecord(const Packet& p, std::vector<TimedEvent>* out) {
  if (options_.lidar_only) {
    ++imu_ignored_;
    return;
  }
  Status error;
  const std::optional<ImuSample> sample = imu_records_.Decode(p, &error);
  if (!error.ok()) Note(error.ToString());
  if (sample) PushImu(*sample, p, CaptureImuSource::kRecord, out);
}

void LiveDecoder::PushImu(const ImuSample& s, const Packet& p, CaptureImuSource from,
                          std::vector<TimedEvent>* out) {
  if (!options_.lidar_only && info_.imu == CaptureImuSource::kNone) info_.imu = from;
  if (options_.lidar_only || info_.imu != from) {
    ++imu_ignored_;
    return;
  }
  TimedEvent& e = out->emplace_back();
  e.event.kind = CaptureEvent::Kind::kImu;
  e.event.imu = s;
  e.event.packet_index = p.index;
  e.received_ns = p.time;
  ++imu_samples_;
}

void LiveDecoder::PushScan(Scan&& scan, std::uint64_t index, TimeNs received, std::vector<TimedEvent>* out) {
  TimedEvent& e = out->emplace_back();
  e.event.kind = CaptureEvent::Kind::kScan;
  e.event.scan = std::move(scan);
  e.event.packet_index = index;
  e.received_ns = received;
  ++scans_;
}

void LiveDecoder::Flush(TimeNs now, std::vector<TimedEvent>* out) {
  if (!lidar_) return;
  scans_buffer_.clear();
  lidar_->Flush(&scans_buffer_);
  for (Scan& s : scans_buffer_) PushScan(std::move(s), packets_, now, out);
}

void LiveDecoder::Note(std::string note) {
  AddCaptureNote(&info_.notes, std::move(note));
}

std::vector<CaptureCounter> LiveDecoder::Counters(bool discards_only) const {
  const ImuRecordCounters& imu = imu_records_.counters();
  NamedCounters all = {{"packets", packets_, false},
                       {"scans", scans_, false},
                       {"points", lidar_ ? lidar_->points() : 0, false},
                       {"imu_samples", imu_samples_, false},
                       {"metadata_packets_ignored", metadata_, true},
                       {"unclaimed_packets", unclaimed_, true},
                       {"other_lidar_packets", other_lidar_, true},
                       {"velodyne_position_packets", position_, true},
                       {"lidar_packets_rejected", lidar_rejected_, true},
                       {"imu_ignored", imu_ignored_, true},
                       {"imu_records_undecodable", imu.undecodable, true},
                       {"imu_records_other_stream", imu.other_stream, true},
                       {"imu_records_non_finite", imu.non_finite, true},
                       {"imu_records_without_device_time", imu.no_device_time, false}};
  if (lidar_) lidar_->AppendCounters(&all);
  std::vector<CaptureCounter> result;
  for (const NamedCounter& c : all) {
    if (!discards_only || (c.discard && c.count > 0)) result.push_back({c.name, c.count});
  }
  return result;
}

}  // namespace sextant::drivers::pipeline
