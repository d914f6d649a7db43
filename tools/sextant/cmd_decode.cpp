// `sextant decode`: the LiDAR packets of a capture (Velodyne, Livox) → points, as CSV on stdout
// or one CSV/PLY/PCD file per scan; with --imu, the IMU samples (Livox IMU packets, recording IMU
// records) as CSV instead. The CSV columns are a contract (tools/common/point_writers.hpp).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/point_writers.hpp"
#include "common/progress.hpp"
#include "sextant/command.hpp"
#include "sextant/decode_livox.hpp"
#include "sextant/drivers/livox_options.hpp"
#include "sextant/drivers/recording_format.hpp"
#include "sextant/drivers/pcap_reader.hpp"
#include "sextant/drivers/velodyne.hpp"
#include "sextant/drivers/velodyne_calibration.hpp"
#include "sextant/drivers/velodyne_scan.hpp"

namespace sextant::tools {
namespace {

struct DecodeArgs {
  std::string capture;
  std::string model = "auto";
  std::string calibration;
  double min_range = 0.0;
  double max_range = 0.0;
  std::string format = "csv";
  std::string output_dir;
  int port = drivers::kVelodyneDataPort;
  std::string time_source = "device";
  double cut_azimuth = 0.0;
  unsigned decimation = 1;
  bool imu = false;
};

int Fail(const std::string& message, int code = kExitFailure) {
  std::fprintf(stderr, "sextant decode: %s\n", message.c_str());
  return code;
}

// Builds the decoder options; an empty string means success, else the usage/IO error.
std::string MakeOptions(const DecodeArgs& a, drivers::VelodyneDecoderOptions* o, int* code) {
  *code = kExitUsage;
  if (a.model != "auto" && !drivers::ParseLivoxModel(a.model)) {
    o->model = drivers::ParseVelodyneModel(a.model);
    if (o->model == drivers::VelodyneModel::kUnknown) return "unknown model '" + a.model + "'";
  }
  o->min_range_m = a.min_range;
  o->max_range_m = a.max_range;
  o->decimation = a.decimation;
  o->time_source = a.time_source == "capture" ? drivers::VelodyneTimeSource::kCapture
                                              : drivers::VelodyneTimeSource::kDevice;
  if (!a.calibration.empty()) {
    Result<drivers::VelodyneCalibration> cal = drivers::LoadVelodyneCalibration(a.calibration);
    if (!cal) {
      *code = kExitFailure;
      return cal.status().ToString();
    }
    o->calibration = *cal;
  }
  return {};
}

// Writes finished scans; false (with a message on stderr) on an output error.
bool WriteScans(const DecodeArgs& a, std::vector<drivers::VelodyneScan>* scans) {
  for (const drivers::VelodyneScan& s : *scans) {
    if (a.output_dir.empty()) {
      if (!WriteCsvRows(stdout, s)) return Fail("write to stdout failed") == kExitOk;
      continue;
    }
    char name[32];
    std::snprintf(name, sizeof name, "scan_%06u.%s", s.sequence, a.format.c_str());
    const std::string path = (std::filesystem::path(a.output_dir) / name).string();
    Status st;
    if (a.format == "ply") {
      st = WritePly(path, s);
    } else if (a.format == "pcd") {
      st = WritePcd(path, s);
    } else {
      std::FILE* f = std::fopen(path.c_str(), "w");
      const bool ok = f != nullptr && std::fprintf(f, "%s\n", DecodeCsvHeader()) > 0 && WriteCsvRows(f, s);
      const bool closed = f != nullptr && std::fclose(f) == 0;
      if (!ok || !closed) st = Status(StatusCode::kIoError, "cannot write " + path);
    }
    if (!st.ok()) return Fail(st.ToString()) == kExitOk;
  }
  scans->clear();
  return true;
}

// Every counter of VelodyneDecodeStats, so that nothing the decoder discarded goes unreported.
void Report(const drivers::VelodyneDecoder& d, std::uint64_t scans, std::uint64_t other) {
  const drivers::VelodyneDecodeStats& s = d.stats();
  const std::pair<const char*, std::uint64_t> dropped[] = {
      {"zero distance", s.zero_distance},
      {"below min range", s.below_min_range},
      {"above max range", s.above_max_range},
      {"decimated", s.decimated},
      {"short packets", s.short_packets},
      {"bad-flag blocks", s.bad_flag_blocks},
      {"bad-azimuth blocks", s.bad_azimuth_blocks},
      {"returns in bad blocks", s.bad_block_returns},
      {"unknown-model packets", s.unknown_model},
      {"packets waiting for the HDL-64E calibration stream", s.waiting_for_calibration},
      {"uncalibrated", s.uncalibrated_lasers},
  };
  std::string line;
  for (const auto& [name, count] : dropped) {
    line += (line.empty() ? "" : ", ") + std::to_string(count) + " " + name;
  }
  std::fprintf(stderr,
               "sextant decode: model %s, %llu packets, %llu points in %llu scans; dropped: %s; "
               "%llu identical dual pairs merged, %llu empty VLS-128 dual blocks, %llu device times "
               ">= 1 h (capture time used), %llu long packets (tail ignored); %llu other datagrams\n",
               drivers::VelodyneModelName(d.model()), static_cast<unsigned long long>(s.packets),
               static_cast<unsigned long long>(s.points), static_cast<unsigned long long>(scans), line.c_str(),
               static_cast<unsigned long long>(s.dual_identical),
               static_cast<unsigned long long>(s.empty_dual_blocks),
               static_cast<unsigned long long>(s.bad_timestamp), static_cast<unsigned long long>(s.long_packets),
               static_cast<unsigned long long>(other));
}

// Everything one pass over the capture holds.
struct DecodeState {
  drivers::VelodyneDecoder velodyne;
  drivers::VelodyneScanAssembler assembler;
  LivoxDecodeStreams livox;
  std::vector<drivers::VelodynePoint> points;
  std::vector<drivers::VelodyneScan> scans;  // finished, to write
  std::vector<Scan> livox_scans;             // finished, to convert and write
  std::vector<ImuSample> imu;                // decoded, to write (--imu)
  std::uint64_t imu_rows = 0;
  std::uint64_t imu_records_rejected = 0;
  std::uint64_t other = 0;
};

bool VelodyneWanted(const DecodeArgs& a) { return !drivers::ParseLivoxModel(a.model); }
bool LivoxWanted(const DecodeArgs& a) { return a.model == "auto" || drivers::ParseLivoxModel(a.model); }

void AddImuRecord(const drivers::Packet& packet, DecodeState* s) {
  auto record = drivers::DecodeImuRecord(packet.payload.data(), packet.payload.size());
  if (!record) {
    if (s->imu_records_rejected++ == 0) {
      std::fprintf(stderr, "sextant decode: IMU record %llu (offset %llu) rejected: %s\n",
                   static_cast<unsigned long long>(packet.index),
                   static_cast<unsigned long long>(packet.file_offset), record.status().ToString().c_str());
    }
    return;
  }
  s->imu.push_back(ImuSample{record->host_time_ns, record->gyro, record->accel});
}

void HandlePacket(const DecodeArgs& a, const drivers::Packet& packet, DecodeState* s) {
  if (packet.destination.port == drivers::kRecordingImuPort &&
      drivers::HasRecordMagic(packet.payload.data(), packet.payload.size())) {
    if (a.imu) AddImuRecord(packet, s);
    return;
  }
  if (VelodyneWanted(a) && packet.destination.port == a.port) {
    if (a.imu) return;
    s->points.clear();
    s->velodyne.Decode(packet.payload.data(), packet.payload.size(), packet.time, &s->points);
    s->assembler.Add(s->points, &s->scans);
    return;
  }
  if (LivoxWanted(a) && s->livox.Accept(packet, &s->livox_scans, &s->imu)) return;
  ++s->other;
}

bool WriteImu(DecodeState* s) {
  for (const ImuSample& m : s->imu) {
    if (std::printf("%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", static_cast<long long>(m.t), m.gyro[0], m.gyro[1],
                    m.gyro[2], m.accel[0], m.accel[1], m.accel[2]) < 0) {
      return Fail("write to stdout failed") == kExitOk;
    }
  }
  s->imu_rows += s->imu.size();
  s->imu.clear();
  return true;
}

// Writes what the last packet completed; false on an output error.
bool WriteCompleted(const DecodeArgs& a, DecodeState* s) {
  if (a.imu) {
    s->livox_scans.clear();
    return WriteImu(s);
  }
  for (const Scan& scan : s->livox_scans) s->scans.push_back(ToDecodeRows(scan));
  s->livox_scans.clear();
  s->imu.clear();
  return WriteScans(a, &s->scans);
}

bool Finish(const DecodeArgs& a, DecodeState* s) {
  s->points.clear();
  s->velodyne.Flush(&s->points);
  s->assembler.Add(s->points, &s->scans);
  s->assembler.Flush(&s->scans);
  s->livox.Flush(&s->livox_scans);
  if (a.imu) s->scans.clear();
  return WriteCompleted(a, s);
}

void ReportAll(const DecodeArgs& a, const DecodeState& s) {
  if (s.velodyne.stats().packets > 0 || !s.livox.any()) Report(s.velodyne, s.assembler.scans_emitted(), s.other);
  s.livox.Report(stderr);
  if (a.imu) {
    std::fprintf(stderr, "sextant decode: %llu IMU samples, %llu IMU records rejected\n",
                 static_cast<unsigned long long>(s.imu_rows),
                 static_cast<unsigned long long>(s.imu_records_rejected));
  }
}

// Progress in bytes of the pcap stream read: of the file size when it is not compressed (a
// compressed file's decompressed size is unknown until the end).
ProgressReporter::Options DecodeProgressOptions(const std::string& capture, bool compressed) {
  ProgressReporter::Options po;
  po.label = "decode";
  po.unit = "bytes";
  std::error_code ec;
  const auto size = std::filesystem::file_size(capture, ec);
  po.total = compressed || ec ? 0 : static_cast<std::uint64_t>(size);
  po.is_tty = IsTerminal(stderr);
  return po;
}

int Run(const DecodeArgs& a) {
  if (a.format != "csv" && a.output_dir.empty()) {
    return Fail("--format " + a.format + " writes one file per scan: give -o DIR", kExitUsage);
  }
  if (a.imu && !a.output_dir.empty()) return Fail("--imu writes CSV to stdout: drop -o", kExitUsage);
  drivers::VelodyneDecoderOptions options;
  int code = kExitOk;
  const std::string error = MakeOptions(a, &options, &code);
  if (!error.empty()) return Fail(error, code);
  Result<drivers::VelodyneDecoder> decoder = drivers::VelodyneDecoder::Create(options);
  if (!decoder) return Fail(decoder.status().ToString(), kExitUsage);
  Result<std::unique_ptr<drivers::PcapReader>> reader = drivers::PcapReader::Open(a.capture);
  if (!reader) return Fail(reader.status().ToString());
  if (!a.output_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.output_dir, ec);
    if (ec) return Fail("cannot create " + a.output_dir + ": " + ec.message());
  } else {
    std::printf("%s\n", a.imu ? "t_ns,gx,gy,gz,ax,ay,az" : DecodeCsvHeader());
  }
  drivers::VelodyneScanOptions scan_options;
  scan_options.cut_azimuth_deg = a.cut_azimuth;
  DecodeState state{std::move(*decoder), drivers::VelodyneScanAssembler(scan_options),
                    LivoxDecodeStreams(drivers::ParseLivoxModel(a.model)), {}, {}, {}, {}, 0, 0, 0};
  const ProgressReporter::Options progress_options = DecodeProgressOptions(a.capture, (*reader)->compressed());
  ProgressReporter progress(progress_options, stderr);
  drivers::Packet packet;
  Status status;
  while ((status = (*reader)->Next(&packet)).ok()) {
    HandlePacket(a, packet, &state);
    if (!WriteCompleted(a, &state)) return kExitFailure;
    progress.Update(packet.file_offset);
  }
  if (status.code() == StatusCode::kEndOfStream && progress_options.total > 0) progress.Update(progress_options.total);
  progress.Finish();
  if (!Finish(a, &state)) return kExitFailure;
  if (std::fflush(stdout) != 0) return Fail("write to stdout failed");
  ReportAll(a, state);
  if (status.code() != StatusCode::kEndOfStream) return Fail(status.ToString());
  return kExitOk;
}

}  // namespace

Command DecodeCommand() {
  return {"decode", "Decode LiDAR packets of a capture into points (CSV, PLY or PCD)",
          [](CLI::App& app) {
            auto args = std::make_shared<DecodeArgs>();
            app.add_option("capture", args->capture, "pcap, pcapng or .zst capture")->required();
            app.add_option("--model", args->model,
                           "auto, VLP-16, Puck-Hi-Res, VLP-32A/B, VLP-32C, HDL-32E, HDL-64E-S2, "
                           "HDL-64E-S3, VLS-128, or a Livox model: mid40, mid70, horizon, tele15, "
                           "avia, mid360, hap (auto finds Mid-360/HAP by port; SDK1 needs the model)")
                ->capture_default_str();
            app.add_option("--calibration", args->calibration,
                           "VeloView XML or ROS/nebula YAML (default: the model's built-in table)");
            app.add_option("--min-range", args->min_range, "Drop returns closer than this (m)")
                ->check(CLI::NonNegativeNumber)->capture_default_str();
            app.add_option("--max-range", args->max_range, "Drop returns farther than this (m; 0 = no limit)")
                ->check(CLI::NonNegativeNumber)->capture_default_str();
            app.add_option("--format", args->format, "csv, ply or pcd")
                ->check(CLI::IsMember({"csv", "ply", "pcd"}))->capture_default_str();
            app.add_option("-o,--output", args->output_dir, "Write one file per scan into this directory");
            app.add_option("--port", args->port, "UDP destination port of the data packets")
                ->check(CLI::Range(1, 65535))->capture_default_str();
            app.add_option("--time-source", args->time_source,
                           "device (µs past the hour, hour from the capture time) or capture")
                ->check(CLI::IsMember({"device", "capture"}))->capture_default_str();
            app.add_option("--cut-azimuth", args->cut_azimuth, "Start scans at this azimuth (deg)")
                ->check(CLI::Range(0.0, 360.0))->capture_default_str();
            app.add_option("--decimation", args->decimation, "Keep every N-th point")
                ->check(CLI::PositiveNumber)->capture_default_str();
            app.add_flag("--imu", args->imu,
                         "Print the IMU samples instead (Livox IMU packets, recording IMU records) "
                         "as CSV t_ns,gx,gy,gz,ax,ay,az: rad/s and m/s² (Livox g converted)");
            return [args](const GlobalOptions&) { return Run(*args); };
          }};
}

}  // namespace sextant::tools
