// `sextant record`: UDP sockets and/or a libpcap interface into a recording (docs/recording-format.md).
//
// One thread polls every source and writes as it goes; the sockets' large receive buffers absorb
// the writer's compression bursts (their overflow is reported as kernel drops). IMU devices
// (--imu SOURCE, drivers/imu_source.hpp) are read on threads of their own (a blocking serial or
// HID read must not stall the sockets); the loop drains their samples as MakeImuPacket()
// datagrams through the same PcapWriter, so an IMU record lands within one poll (≤ 100 ms) of
// the LiDAR packets received at the same time.
#include <CLI/CLI.hpp>
#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/live_imu_reader.hpp"  // the library's IMU reading thread
#include "sextant/command.hpp"
#include "sextant/drivers/live_capture.hpp"
#include "sextant/drivers/pcap_writer.hpp"
#include "sextant/drivers/recording_format.hpp"
#include "sextant/drivers/udp_receiver.hpp"
#include "sextant/version.hpp"

namespace sextant::tools {
namespace {

// The signal handler only sets this lock-free flag (the one sanctioned global of this file).
std::atomic<bool> g_record_stop{false};
extern "C" void OnRecordSignal(int) { g_record_stop.store(true); }

struct RecordArgs {
  std::string output;
  std::vector<std::string> udp;
  std::vector<std::string> imu;
  std::string interface;
  std::string filter;
  double duration_s = 0;
  double split_size_mb = 0;
  double split_duration_s = 0;
  std::vector<std::string> metadata;
  int zstd_level = 1;
  int buffer_mb = 64;
};

double SteadySeconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

struct StreamCount {
  std::uint64_t packets = 0;
  std::uint64_t bytes = 0;
};

struct Recorder {
  std::unique_ptr<drivers::PcapWriter> writer;
  std::vector<std::unique_ptr<drivers::UdpReceiver>> receivers;
  std::unique_ptr<drivers::LiveCapture> live;
  std::vector<std::unique_ptr<drivers::pipeline::LiveImuReader>> imus;
  std::map<std::pair<drivers::Endpoint, drivers::Endpoint>, StreamCount> streams;
  StreamCount live_count;
  Status error;
  double last_write_s = 0;
};

Result<drivers::UdpReceiverOptions> ParseUdp(const std::string& text, int buffer_mb) {
  drivers::UdpReceiverOptions o;
  o.receive_buffer_bytes = buffer_mb << 20;
  const std::size_t colon = text.rfind(':');
  const std::string port_text = colon == std::string::npos ? text : text.substr(colon + 1);
  if (colon != std::string::npos) o.bind_address = text.substr(0, colon);
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 1 || port > 65535) {
    return Status(StatusCode::kInvalidArgument, "--udp '" + text + "': expected [ADDR:]PORT");
  }
  o.port = static_cast<std::uint16_t>(port);
  return o;
}

Result<drivers::MetadataRecord> BuildMetadata(const RecordArgs& args) {
  drivers::MetadataRecord m;
  m.software_version = std::string("sextant ") + kVersionString;
  m.units = "SI; angles rad; time ns since Unix epoch";
  for (const auto& u : args.udp) m.sensors.push_back({"udp:" + u, ""});
  if (!args.interface.empty()) m.sensors.push_back({"interface:" + args.interface, ""});
  for (const auto& kv : args.metadata) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      return Status(StatusCode::kInvalidArgument, "--metadata '" + kv + "': expected KEY=VALUE");
    }
    m.key_values.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  return m;
}

Status OpenImuSources(const RecordArgs& args, Recorder* r) {
  for (const auto& spec : args.imu) {
    const auto id = static_cast<std::uint32_t>(r->imus.size());
    auto imu = drivers::pipeline::LiveImuReader::Start(spec, id, Logger(StderrLogSink(), LogLevel::kWarn));
    if (!imu) return Status(imu.status().code(), "--imu '" + spec + "': " + imu.status().message());
    r->imus.push_back(std::move(*imu));
  }
  return Status::Ok();
}

// Sensor entries "imu<N>" (N = the records' stream_id) with the source's description.
void AddImuMetadata(const Recorder& r, drivers::MetadataRecord* m) {
  for (const auto& imu : r.imus) {
    const std::string id = "imu" + std::to_string(imu->stream_id());
    m->sensors.push_back({id, imu->description()});
    m->key_values.emplace_back(id + ".source", "record");
  }
}

Status OpenSources(const RecordArgs& args, Recorder* r) {
  for (const auto& u : args.udp) {
    auto options = ParseUdp(u, args.buffer_mb);
    if (!options) return options.status();
    auto receiver = drivers::UdpReceiver::Open(*options);
    if (!receiver) return receiver.status();
    r->receivers.push_back(std::move(*receiver));
  }
  if (!args.interface.empty()) {
    drivers::LiveCaptureOptions lo;
    lo.interface = args.interface;
    lo.filter = args.filter;
    auto live = drivers::LiveCapture::Open(lo);
    if (!live) return live.status();
    if ((*live)->link_type() != 1) {
      return Status(StatusCode::kUnsupported, "interface '" + args.interface +
                                                  "' is not Ethernet (link type " +
                                                  std::to_string((*live)->link_type()) + ")");
    }
    r->live = std::move(*live);
  }
  Status imu = OpenImuSources(args, r);
  if (!imu.ok()) return imu;
  if (r->receivers.empty() && !r->live && r->imus.empty()) {
    return Status(StatusCode::kInvalidArgument,
                  "nothing to record: give --udp PORT, --interface IF and/or --imu SOURCE");
  }
  return Status::Ok();
}

void WriteBatch(Recorder* r, std::vector<drivers::Packet>* batch) {
  for (const auto& p : *batch) {
    StreamCount& c = r->streams[{p.source, p.destination}];
    ++c.packets;
    c.bytes += p.payload.size();
    Status s = r->writer->WritePacket(p);
    if (!s.ok() && r->error.ok()) r->error = s;
  }
  if (!batch->empty()) r->last_write_s = SteadySeconds();
  batch->clear();
}

void PollOnce(Recorder* r, std::vector<drivers::Packet>* batch) {
  std::vector<pollfd> fds;
  for (const auto& rx : r->receivers) fds.push_back({rx->fd(), POLLIN, 0});
  if (r->live) fds.push_back({r->live->selectable_fd(), POLLIN, 0});
  if (::poll(fds.data(), fds.size(), 100) <= 0) return;
  for (std::size_t i = 0; i < r->receivers.size(); ++i) {
    if ((fds[i].revents & POLLIN) == 0) continue;
    Status s = r->receivers[i]->Receive(batch, 0);
    if (!s.ok() && s.code() != StatusCode::kTimeout && r->error.ok()) r->error = s;
    WriteBatch(r, batch);
  }
  if (r->live && (fds.back().revents & POLLIN) != 0) {
    auto n = r->live->Dispatch([r](TimeNs t, const std::uint8_t* f, std::size_t size, std::uint32_t len) {
      ++r->live_count.packets;
      r->live_count.bytes += size;
      Status s = r->writer->WriteFrame(t, f, size, len);
      if (!s.ok() && r->error.ok()) r->error = s;
    });
    if (!n && r->error.ok()) r->error = n.status();
    if (n && *n > 0) r->last_write_s = SteadySeconds();
  }
}

void DrainImu(Recorder* r, std::vector<drivers::Packet>* batch) {
  for (const auto& imu : r->imus) imu->Drain(batch);
  WriteBatch(r, batch);
}

struct Totals {
  std::uint64_t packets = 0, bytes = 0, kernel_drops = 0, own_drops = 0;
};

Totals Sum(Recorder* r) {
  Totals t;
  for (const auto& [key, c] : r->streams) {
    t.packets += c.packets;
    t.bytes += c.bytes;
  }
  t.packets += r->live_count.packets;
  t.bytes += r->live_count.bytes;
  for (const auto& rx : r->receivers) {
    t.kernel_drops += rx->stats().kernel_drops;
    t.own_drops += rx->stats().truncated;
  }
  if (r->live) t.kernel_drops += r->live->stats().kernel_drops;
  return t;
}

void PrintImuSummary(Recorder* r) {
  for (const auto& imu : r->imus) {
    const drivers::ImuSourceStats s = imu->stats();
    std::printf("imu%u %s: %llu samples, bad frames %llu, lost samples %llu, disconnects %llu, reconnects %llu\n",
                imu->stream_id(), imu->description().c_str(), static_cast<unsigned long long>(s.samples),
                static_cast<unsigned long long>(s.parse.frames_bad_checksum + s.parse.frames_bad_length +
                                                s.parse.frames_malformed),
                static_cast<unsigned long long>(s.clock.lost_samples),
                static_cast<unsigned long long>(s.disconnects), static_cast<unsigned long long>(s.reconnects));
  }
}

void PrintSummary(Recorder* r) {
  PrintImuSummary(r);
  for (const auto& [key, c] : r->streams) {
    std::printf("stream %s -> %s: %llu packets, %llu bytes\n", key.first.ToString().c_str(),
                key.second.ToString().c_str(), static_cast<unsigned long long>(c.packets),
                static_cast<unsigned long long>(c.bytes));
  }
  if (r->live) {
    const auto ls = r->live->stats();
    std::printf("interface: %llu frames, %llu bytes, kernel drops %llu, interface drops %llu\n",
                static_cast<unsigned long long>(ls.frames), static_cast<unsigned long long>(ls.bytes),
                static_cast<unsigned long long>(ls.kernel_drops),
                static_cast<unsigned long long>(ls.interface_drops));
  }
  const Totals t = Sum(r);
  std::printf("total: %llu packets, %llu bytes, kernel drops %llu, own drops %llu\n",
              static_cast<unsigned long long>(t.packets), static_cast<unsigned long long>(t.bytes),
              static_cast<unsigned long long>(t.kernel_drops), static_cast<unsigned long long>(t.own_drops));
  const auto& ws = r->writer->stats();
  std::printf("written: %llu records in %llu file(s), %llu bytes on disk, %llu frames\n",
              static_cast<unsigned long long>(ws.packets), static_cast<unsigned long long>(ws.parts),
              static_cast<unsigned long long>(ws.compressed_bytes), static_cast<unsigned long long>(ws.frames));
}

int Run(const RecordArgs& args) {
  auto metadata = BuildMetadata(args);
  if (!metadata) {
    std::fprintf(stderr, "sextant record: %s\n", metadata.status().message().c_str());
    return kExitUsage;
  }
  Recorder r;
  Status s = OpenSources(args, &r);
  if (!s.ok()) {
    std::fprintf(stderr, "sextant record: %s\n", s.ToString().c_str());
    return s.code() == StatusCode::kInvalidArgument ? kExitUsage : kExitFailure;
  }
  AddImuMetadata(r, &*metadata);
  drivers::PcapWriterOptions wo;
  wo.zstd_level = args.zstd_level;
  wo.split_bytes = static_cast<std::uint64_t>(args.split_size_mb * 1e6);
  wo.split_duration_ns = static_cast<TimeNs>(args.split_duration_s * 1e9);
  wo.part_preamble = drivers::MakeMetadataPackets(*metadata, 0);
  auto writer = drivers::PcapWriter::Open(args.output, wo);
  if (!writer) {
    std::fprintf(stderr, "sextant record: %s\n", writer.status().ToString().c_str());
    return kExitFailure;
  }
  r.writer = std::move(*writer);
  std::signal(SIGINT, OnRecordSignal);
  std::signal(SIGTERM, OnRecordSignal);
  const bool tty = ::isatty(2) != 0;
  const double start = SteadySeconds();
  double last_report = start;
  std::vector<drivers::Packet> batch;
  while (!g_record_stop.load() && r.error.ok()) {
    const double now = SteadySeconds();
    if (args.duration_s > 0 && now - start >= args.duration_s) break;
    PollOnce(&r, &batch);
    DrainImu(&r, &batch);
    if (SteadySeconds() - r.last_write_s >= 1.0) {
      Status f = r.writer->Flush();  // idle: put the open frame on disk (a crash loses ≤ 1 s)
      if (!f.ok() && r.error.ok()) r.error = f;
    }
    if (tty && now - last_report >= 1.0) {
      last_report = now;
      const Totals t = Sum(&r);
      std::fprintf(stderr, "\rrecord: %llu packets, %.1f MB, kernel drops %llu, own drops %llu   ",
                   static_cast<unsigned long long>(t.packets), static_cast<double>(t.bytes) / 1e6,
                   static_cast<unsigned long long>(t.kernel_drops), static_cast<unsigned long long>(t.own_drops));
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  Status imu_error;
  for (const auto& imu : r.imus) {
    Status stopped = imu->Stop();
    if (!stopped.ok() && imu_error.ok()) imu_error = stopped;
  }
  DrainImu(&r, &batch);  // what the threads read before they stopped
  Status closed = r.writer->Close();
  PrintSummary(&r);
  for (const Status& e : {r.error, imu_error, closed}) {
    if (!e.ok()) {
      std::fprintf(stderr, "sextant record: %s\n", e.ToString().c_str());
      return kExitFailure;
    }
  }
  return kExitOk;
}

}  // namespace

Command RecordCommand() {
  return {"record", "Record LiDAR traffic and IMU samples into a pcap(.zst) recording",
          [](CLI::App& app) {
            auto args = std::make_shared<RecordArgs>();
            app.add_option("-o,--output", args->output, "Recording to write (.pcap or .pcap.zst)")->required();
            app.add_option("--udp", args->udp, "Receive UDP on [ADDR:]PORT (repeatable)");
            app.add_option("--imu", args->imu,
                           "Record an IMU: serial:/dev/ttyUSB0?protocol=xsens&baud=921600, "
                           "serial:...?protocol=mip, hid:VID:PID or hid:/dev/hidrawN (repeatable)");
            app.add_option("--interface", args->interface, "Capture on this interface with libpcap");
            app.add_option("--filter", args->filter, "BPF filter for --interface, e.g. 'udp port 2368'");
            app.add_option("--duration", args->duration_s, "Stop after this many seconds (0 = until Ctrl-C)");
            app.add_option("--split-size", args->split_size_mb, "Start a new file every this many MB");
            app.add_option("--split-duration", args->split_duration_s, "Start a new file every this many seconds");
            app.add_option("--metadata", args->metadata, "KEY=VALUE stored in the metadata record (repeatable)");
            app.add_option("--zstd-level", args->zstd_level, "zstd level for .zst outputs")->default_val(1);
            app.add_option("--buffer-mb", args->buffer_mb, "Socket receive buffer per UDP port, MB")->default_val(64);
            return [args](const GlobalOptions&) { return Run(*args); };
          }};
}

}  // namespace sextant::tools
