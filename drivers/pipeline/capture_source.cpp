// CaptureSource: pcap reader → demux → (metadata | recorder IMU | LiDAR decoder) → events.
// Open() reads ahead a few packets so the metadata and the LiDAR stream are known before the
// first event; those packets are then handled like every other, in file order.
#include "sextant/drivers/capture_source.hpp"

#include <deque>
#include <optional>
#include <utility>

#include "capture_metadata.hpp"
#include "capture_notes.hpp"
#include "capture_setup.hpp"
#include "imu_record_stream.hpp"
#include "lidar_selection.hpp"
#include "lidar_stream.hpp"
#include "named_counter.hpp"
#include "sextant/drivers/demux.hpp"
#include "sextant/drivers/pcap_reader.hpp"

namespace sextant::drivers {
namespace {

using pipeline::NamedCounter;
using pipeline::NamedCounters;

bool IsLidar(StreamKind k) {
  return k == StreamKind::kVelodyneData || k == StreamKind::kLivoxSdk1 || k == StreamKind::kLivoxSdk2;
}

/// Counts kept by the source itself (decoders keep their own).
struct SourceCounts {
  std::uint64_t packets = 0;              // UDP datagrams read
  std::uint64_t metadata_packets = 0;     // metadata parts read
  std::uint64_t metadata_rejected = 0;    // parts the assembler refused, or a document not decoded
  std::uint64_t unclaimed = 0;            // packets of streams nobody claimed
  std::uint64_t other_lidar = 0;          // packets of LiDAR streams other than the chosen one
  std::uint64_t position = 0;             // Velodyne position packets (not used)
  std::uint64_t imu_ignored = 0;          // lidar_only, or the other IMU source
  std::uint64_t lidar_rejected = 0;       // LiDAR packets the decoder refused
  std::uint64_t scans = 0;                // scans delivered
  std::uint64_t imu_samples = 0;          // samples delivered
};

class CaptureSourceImpl final : public CaptureSource {
 public:
  CaptureSourceImpl(std::string path, CaptureSourceOptions options, pipeline::ModelChoice choice,
                    std::unique_ptr<PcapReader> reader)
      : options_(std::move(options)), option_choice_(choice), reader_(std::move(reader)) {
    info_.path = std::move(path);
  }

  Status Start();
  Status Next(CaptureEvent* event) override;
  const CaptureInfo& info() const override { return info_; }
  std::vector<CaptureCounter> Counters() const override { return Public(All(), false); }
  std::vector<CaptureCounter> Discards() const override { return Public(All(), true); }
  std::uint64_t bytes_read() const override { return reader_->stats().bytes; }

 private:
  struct Held {
    Packet packet;
    StreamKind kind = StreamKind::kUnknown;
  };

  StreamKind Route(const Packet& p);
  void Handle(const Packet& p, StreamKind kind);
  void HandleMetadata(const Packet& p);
  bool SelectsLidar(const Packet& p, StreamKind kind);
  void HandleLidar(const Packet& p, StreamKind kind);
  void HandleImuRecord(const Packet& p);
  void PushImu(const ImuSample& sample, std::uint64_t index, CaptureImuSource from);
  void PushScan(Scan&& scan, std::uint64_t index);
  Status OpenLidar(StreamKind kind, std::uint16_t port);
  pipeline::ModelChoice EffectiveChoice();
  void Settle();
  void Finish();
  void Note(std::string note);
  NamedCounters All() const;
  static std::vector<CaptureCounter> Public(const NamedCounters& all, bool discards_only);

  CaptureSourceOptions options_;
  pipeline::ModelChoice option_choice_;
  std::unique_ptr<PcapReader> reader_;
  Demux demux_;
  CaptureInfo info_;
  MetadataAssembler metadata_assembler_;
  pipeline::MetadataSettings meta_;
  std::deque<Held> lookahead_;
  Status lookahead_status_;               // how the read-ahead ended (ok: not at the end)
  std::deque<CaptureEvent> pending_;
  std::unique_ptr<pipeline::LidarStream> lidar_;
  std::optional<pipeline::ImuRecordStream> imu_records_;
  pipeline::LidarSelection lidar_selection_;
  bool unselected_seen_ = false;          // the read-ahead met a LiDAR stream it did not choose
  Status fatal_;                          // a setup error found after Open
  Status end_status_;                     // kEndOfStream or the reader's error, once done
  bool done_ = false;
  SourceCounts counts_;
  Packet packet_;
  std::vector<Scan> scans_;
  std::vector<ImuSample> imu_;
};

StreamKind CaptureSourceImpl::Route(const Packet& p) {
  ++counts_.packets;
  return demux_.Route(p).kind;
}

Status CaptureSourceImpl::Start() {
  while (lookahead_.size() < options_.lookahead_packets) {
    Held held;
    lookahead_status_ = reader_->Next(&held.packet);
    if (!lookahead_status_.ok()) break;
    held.kind = Route(held.packet);
    if (held.kind == StreamKind::kSextantMetadata) {
      HandleMetadata(held.packet);
      continue;
    }
    const bool lidar = IsLidar(held.kind) && SelectsLidar(held.packet, held.kind);
    if (IsLidar(held.kind) && !lidar) unselected_seen_ = true;
    lookahead_.push_back(std::move(held));
    const bool metadata_half_read = counts_.metadata_packets > 0 && !info_.has_metadata;
    if (lidar && !metadata_half_read) break;  // the LiDAR is known, no document half read
  }
  Settle();
  for (const Held& held : lookahead_) {
    if (lidar_selection_.selected()) break;
    if (IsLidar(held.kind)) SelectsLidar(held.packet, held.kind);
  }
  if (lidar_selection_.selected()) return OpenLidar(lidar_selection_.kind(), lidar_selection_.port());
  return Status::Ok();
}

// Fixes what the rest of the capture cannot change: the clock, the IMU record decoder, the
// engine settings from the metadata.
void CaptureSourceImpl::Settle() {
  if (!lidar_selection_.selected() && unselected_seen_ && options_.lidar_stream.empty() && !meta_.lidar_stream.empty()) {
    Note("metadata LiDAR stream " + meta_.lidar_stream + " not seen in the first packets: using the first LiDAR stream");
    meta_.lidar_stream.clear();
  }
  info_.time_source = options_.time_source != CaptureTimeSource::kAuto ? options_.time_source
                      : meta_.time_source != CaptureTimeSource::kAuto  ? meta_.time_source
                                                                       : CaptureTimeSource::kCapture;
  imu_records_.emplace(options_.imu_stream_id, info_.time_source);
  if (!options_.lidar_only) info_.imu = meta_.imu;
  info_.odometry_settings = meta_.odometry_settings;
  for (const std::string& note : meta_.notes) Note(note);
}

void CaptureSourceImpl::HandleMetadata(const Packet& p) {
  ++counts_.metadata_packets;
  if (info_.has_metadata) return;  // the first document rules (split parts repeat it)
  Result<MetadataPart> part = DecodeMetadataPart(p.payload.data(), p.payload.size());
  Status st = part ? metadata_assembler_.Add(std::move(*part)) : part.status();
  if (st.ok() && metadata_assembler_.complete()) {
    Result<MetadataRecord> record = metadata_assembler_.Take();
    if (record) {
      info_.has_metadata = true;
      info_.metadata = std::move(*record);
      meta_ = pipeline::InterpretMetadata(info_.metadata);
      if (lidar_) Note("metadata arrived after the LiDAR data: its sensor settings were not used");
      return;
    }
    st = record.status();
  }
  if (st.ok()) return;
  ++counts_.metadata_rejected;
  Note(st.WithContext("metadata in packet " + std::to_string(p.index) + " at offset " +
                      std::to_string(p.file_offset)).ToString());
}

pipeline::ModelChoice CaptureSourceImpl::EffectiveChoice() {
  if (option_choice_.kind != CaptureLidarKind::kNone || meta_.lidar_model.empty()) return option_choice_;
  Result<pipeline::ModelChoice> meta = pipeline::ParseSensorModel(meta_.lidar_model);
  if (meta) return *meta;
  Note("metadata sensor model: " + meta.status().message() + "; detecting the model instead");
  meta_.lidar_model.clear();
  return option_choice_;
}

bool CaptureSourceImpl::SelectsLidar(const Packet& p, StreamKind kind) {
  const std::string& wanted = !options_.lidar_stream.empty() ? options_.lidar_stream : meta_.lidar_stream;
  return lidar_selection_.Selects(p, kind, wanted, EffectiveChoice(), &info_);
}

Status CaptureSourceImpl::OpenLidar(StreamKind kind, std::uint16_t port) {
  Result<pipeline::LidarSetup> setup = pipeline::MakeLidarSetup(
      options_, meta_, EffectiveChoice(), kind, port, info_.time_source, &info_.notes);
  if (!setup) return setup.status().WithContext(info_.path);
  Result<std::unique_ptr<pipeline::LidarStream>> stream = pipeline::LidarStream::Create(*setup);
  if (!stream) return stream.status().WithContext(info_.path);
  lidar_ = std::move(*stream);
  info_.lidar_model = lidar_->model();
  return Status::Ok();
}

void CaptureSourceImpl::Handle(const Packet& p, StreamKind kind) {
  switch (kind) {
    case StreamKind::kSextantMetadata: HandleMetadata(p); return;
    case StreamKind::kSextantImu: HandleImuRecord(p); return;
    case StreamKind::kVelodynePosition: ++counts_.position; return;
    case StreamKind::kUnknown: ++counts_.unclaimed; return;
    default: break;
  }
  if (!SelectsLidar(p, kind)) {
    ++counts_.other_lidar;
    return;
  }
  HandleLidar(p, kind);
}

void CaptureSourceImpl::HandleLidar(const Packet& p, StreamKind kind) {
  if (!lidar_) {
    fatal_ = OpenLidar(kind, p.destination.port);
    if (!fatal_.ok()) return;
  }
  scans_.clear();
  imu_.clear();
  const Status st = lidar_->Add(p, &scans_, &imu_);
  if (!st.ok()) {
    ++counts_.lidar_rejected;
    Note(st.ToString());
  }
  for (const ImuSample& s : imu_) PushImu(s, p.index, CaptureImuSource::kLivox);
  for (Scan& s : scans_) PushScan(std::move(s), p.index);
  info_.lidar_model = lidar_->model();
}

void CaptureSourceImpl::HandleImuRecord(const Packet& p) {
  if (options_.lidar_only) {
    ++counts_.imu_ignored;
    return;
  }
  Status error;
  const std::optional<ImuSample> sample = imu_records_->Decode(p, &error);
  if (!error.ok()) Note(error.ToString());
  if (sample) PushImu(*sample, p.index, CaptureImuSource::kRecord);
}

void CaptureSourceImpl::PushImu(const ImuSample& sample, std::uint64_t index, CaptureImuSource from) {
  if (!options_.lidar_only && info_.imu == CaptureImuSource::kNone) info_.imu = from;
  if (options_.lidar_only || info_.imu != from) {
    ++counts_.imu_ignored;
    return;
  }
  CaptureEvent& e = pending_.emplace_back();
  e.kind = CaptureEvent::Kind::kImu;
  e.imu = sample;
  e.packet_index = index;
  ++counts_.imu_samples;
}

void CaptureSourceImpl::PushScan(Scan&& scan, std::uint64_t index) {
  CaptureEvent& e = pending_.emplace_back();
  e.kind = CaptureEvent::Kind::kScan;
  e.scan = std::move(scan);
  e.packet_index = index;
  ++counts_.scans;
}

void CaptureSourceImpl::Finish() {
  done_ = true;
  if (!lidar_) return;
  scans_.clear();
  lidar_->Flush(&scans_);
  for (Scan& s : scans_) PushScan(std::move(s), counts_.packets);
}

Status CaptureSourceImpl::Next(CaptureEvent* event) {
  while (pending_.empty()) {
    if (!fatal_.ok()) return fatal_;
    if (done_) return end_status_;
    if (!lookahead_.empty()) {
      Held held = std::move(lookahead_.front());
      lookahead_.pop_front();
      Handle(held.packet, held.kind);
      continue;
    }
    Status st = lookahead_status_.ok() ? reader_->Next(&packet_) : lookahead_status_;
    lookahead_status_ = Status::Ok();
    if (st.ok()) {
      Handle(packet_, Route(packet_));
      continue;
    }
    end_status_ = std::move(st);
    Finish();
  }
  *event = std::move(pending_.front());
  pending_.pop_front();
  return Status::Ok();
}

void CaptureSourceImpl::Note(std::string note) {
  pipeline::AddCaptureNote(&info_.notes, std::move(note));
}

NamedCounters CaptureSourceImpl::All() const {
  const PcapReadStats& r = reader_->stats();
  const std::uint64_t points = lidar_ ? lidar_->points() : 0;
  NamedCounters all = {
      {"packets", counts_.packets, false},
      {"metadata_packets", counts_.metadata_packets, false},
      {"scans", counts_.scans, false},
      {"points", points, false},
      {"imu_samples", counts_.imu_samples, false},
      {"pcap_out_of_order_time", r.out_of_order_time, false},
      {"pcap_non_ip", r.non_ip, true},
      {"pcap_non_udp", r.non_udp, true},
      {"pcap_truncated", r.truncated, true},
      {"pcap_malformed", r.malformed, true},
      {"pcap_ipv6_fragments", r.ipv6_fragments, true},
      {"pcap_reassembly_failed", r.reassembly_failed, true},
      {"metadata_rejected", counts_.metadata_rejected, true},
      {"unclaimed_packets", counts_.unclaimed, true},
      {"other_lidar_packets", counts_.other_lidar, true},
      {"velodyne_position_packets", counts_.position, true},
      {"lidar_packets_rejected", counts_.lidar_rejected, true},
      {"imu_ignored", counts_.imu_ignored, true}};
  const pipeline::ImuRecordCounters& imu = imu_records_->counters();
  all.insert(all.end(), {{"imu_records_undecodable", imu.undecodable, true},
                         {"imu_records_other_stream", imu.other_stream, true},
                         {"imu_records_non_finite", imu.non_finite, true},
                         {"imu_records_without_device_time", imu.no_device_time, false}});
  if (lidar_) lidar_->AppendCounters(&all);
  return all;
}

std::vector<CaptureCounter> CaptureSourceImpl::Public(const NamedCounters& all, bool discards_only) {
  std::vector<CaptureCounter> out;
  for (const NamedCounter& c : all) {
    if (!discards_only || (c.discard && c.count > 0)) out.push_back({c.name, c.count});
  }
  return out;
}

}  // namespace

Result<std::unique_ptr<CaptureSource>> CaptureSource::Open(const std::string& path,
                                                           CaptureSourceOptions options) {
  Result<pipeline::ModelChoice> choice = pipeline::ParseSensorModel(options.sensor_model);
  if (!choice) return choice.status();
  Result<std::unique_ptr<PcapReader>> reader = PcapReader::Open(path);
  if (!reader) return reader.status();
  auto source = std::make_unique<CaptureSourceImpl>(path, std::move(options), *choice, std::move(*reader));
  const Status st = source->Start();
  if (!st.ok()) return st;
  return std::unique_ptr<CaptureSource>(std::move(source));
}

const char* CaptureTimeSourceName(CaptureTimeSource source) {
  switch (source) {
    case CaptureTimeSource::kAuto: return "auto";
    case CaptureTimeSource::kCapture: return "capture";
    case CaptureTimeSource::kDevice: return "device";
  }
  return "auto";
}

const char* CaptureImuSourceName(CaptureImuSource source) {
  switch (source) {
    case CaptureImuSource::kNone: return "none";
    case CaptureImuSource::kRecord: return "record";
    case CaptureImuSource::kLivox: return "livox";
  }
  return "none";
}

}  // namespace sextant::drivers
