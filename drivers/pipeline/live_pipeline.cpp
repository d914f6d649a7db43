// LivePipeline: one receiving thread (sockets, interface, merge, decoders, recorder) plus one
// thread per IMU device, feeding the bounded LiveEventQueue that the consumer pops.
#include "sextant/drivers/live_pipeline.hpp"

#include <poll.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <utility>

#include "live_decoder.hpp"
#include "live_event_queue.hpp"
#include "live_frame.hpp"
#include "live_imu_reader.hpp"
#include "live_merge.hpp"
#include "sextant/drivers/live_capture.hpp"
#include "sextant/drivers/pcap_writer.hpp"
#include "sextant/drivers/udp_receiver.hpp"
#include "sextant/version.hpp"

namespace sextant::drivers {
namespace {

using pipeline::LiveDecoder;
using pipeline::LiveEventQueue;
using pipeline::LiveImuReader;
using pipeline::PacketMerge;
using pipeline::TimedEvent;

constexpr int kPollMs = 2;            // idle wake-up: lets watermarks and loss checks advance
constexpr int kMaxBatchesPerRound = 64;  // per socket, so one busy port cannot starve the rest

double Seconds(TimeNs ns) { return static_cast<double>(ns) * 1e-9; }

class LivePipelineImpl final : public LivePipeline {
 public:
  explicit LivePipelineImpl(LivePipelineOptions options)
      : options_(std::move(options)), queue_(options_.max_queued_scans, options_.max_queued_imu) {}
  ~LivePipelineImpl() override;

  Status Open();
  void Launch() { thread_ = std::thread([this] { Run(); }); }

  Status Next(LiveEvent* event, int timeout_ms) override { return queue_.Pop(event, timeout_ms); }
  void Stop() override { stop_.store(true); }
  LivePipelineStats stats() const override;
  CaptureInfo info() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return decoder_->info();
  }
  std::vector<CaptureCounter> Counters() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return decoder_->Counters(false);
  }
  std::vector<CaptureCounter> Discards() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return decoder_->Counters(true);
  }
  std::vector<std::uint16_t> local_ports() const override;

 private:
  Status OpenSources();
  Status OpenRecorder();
  void Run();
  void Round();
  void ReceiveSockets(TimeNs round);
  void ReceiveInterface(TimeNs round);
  void ReceiveImu(TimeNs round);
  void Process(std::vector<Packet>* released, TimeNs now);
  void Deliver(const TimedEvent& e, TimeNs now);
  void Signal(LiveEvent::Kind kind, TimeNs now, const std::string& message);
  void CheckLoss(TimeNs now);
  void Finish();
  void Fail(Status st);
  void Snapshot();

  LivePipelineOptions options_;
  LiveEventQueue queue_;
  std::vector<std::unique_ptr<UdpReceiver>> receivers_;
  std::unique_ptr<LiveCapture> interface_;
  std::vector<std::unique_ptr<LiveImuReader>> imu_readers_;
  std::unique_ptr<PcapWriter> writer_;
  std::unique_ptr<LiveDecoder> decoder_;
  std::unique_ptr<PacketMerge> merge_;
  std::size_t interface_input_ = 0;
  std::size_t imu_input_ = 0;
  std::vector<Packet> batch_;
  std::vector<Packet> released_;
  std::vector<TimedEvent> events_;
  Status error_;                       // first receiving / recording error
  TimeNs lidar_last_ = 0;   // receive time of the newest LiDAR packet
  TimeNs imu_arrival_ = 0;  // clock when the newest IMU sample reached the decoders (see Deliver)
  bool lidar_seen_ = false, imu_seen_ = false, lidar_lost_ = false, imu_lost_ = false;
  std::uint64_t interface_non_udp_ = 0, recorded_ = 0, lidar_losses_ = 0, imu_losses_ = 0;
  std::uint64_t scans_ = 0, imu_samples_ = 0;
  mutable std::mutex mutex_;           // guards decoder_ (for info/Counters) and snapshot_
  LivePipelineStats snapshot_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

LivePipelineImpl::~LivePipelineImpl() {
  stop_.store(true);
  queue_.Close(Status());  // a producer waiting for IMU room gives up
  if (thread_.joinable()) thread_.join();
}

Status LivePipelineImpl::Open() {
  Result<std::unique_ptr<LiveDecoder>> decoder = LiveDecoder::Create(options_.decode);
  if (!decoder) return decoder.status();
  decoder_ = std::move(*decoder);
  Status st = OpenSources();
  if (!st.ok()) return st;
  interface_input_ = receivers_.size();
  imu_input_ = interface_input_ + (interface_ ? 1 : 0);
  merge_ = std::make_unique<PacketMerge>(imu_input_ + imu_readers_.size());
  return OpenRecorder();
}

// Datagrams are classified by destination port as in a capture (DetectStreamKind), so a LiDAR
// socket on a recording record port would have its data read as IMU or metadata records, live
// and in the recording of the run. Such a port is refused up front.
Status CheckNotRecordPort(const LiveUdpSource& u, std::uint16_t port) {
  const bool imu_port = port == kRecordingImuPort && !u.imu_records;
  if (!imu_port && port != kRecordingMetadataPort) return Status::Ok();
  return Status(StatusCode::kInvalidArgument,
                "UDP " + u.bind_address + ":" + std::to_string(port) + ": port " + std::to_string(port) +
                    " is the recording format's " + (imu_port ? "IMU" : "metadata") +
                    " record port; everything sent to it is read as " + (imu_port ? "IMU" : "metadata") +
                    " records (live and in a recording of the run). Receive sensor data on another "
                    "port" + (imu_port ? ", or give this one as the IMU source \"udp:[ADDR:]PORT\" if it carries IMU records" : ""));
}

// Binds `u`. A requested port 0 takes the kernel's free port, drawn again (the refused socket
// held meanwhile, so the next draw differs) in the rare case that it is a record port.
Result<std::unique_ptr<UdpReceiver>> OpenUdpSource(const LiveUdpSource& u) {
  if (u.port != 0) {
    Status st = CheckNotRecordPort(u, u.port);
    if (!st.ok()) return st;
  }
  UdpReceiverOptions ro;
  ro.bind_address = u.bind_address;
  ro.port = u.port;
  ro.receive_buffer_bytes = u.receive_buffer_bytes;
  std::vector<std::unique_ptr<UdpReceiver>> refused;
  for (int draw = 0;; ++draw) {
    Result<std::unique_ptr<UdpReceiver>> r = UdpReceiver::Open(ro);
    if (!r) return r.status().WithContext("UDP " + u.bind_address + ":" + std::to_string(u.port));
    Status st = CheckNotRecordPort(u, (*r)->local_port());
    if (st.ok()) return r;
    if (u.port != 0 || draw == 2) return st;
    refused.push_back(std::move(*r));
  }
}

Status LivePipelineImpl::OpenSources() {
  for (const LiveUdpSource& u : options_.udp) {
    Result<std::unique_ptr<UdpReceiver>> r = OpenUdpSource(u);
    if (!r) return r.status();
    receivers_.push_back(std::move(*r));
  }
  if (!options_.interface.empty()) {
    LiveCaptureOptions lo;
    lo.interface = options_.interface;
    lo.filter = options_.filter;
    Result<std::unique_ptr<LiveCapture>> live = LiveCapture::Open(lo);
    if (!live) return live.status();
    interface_ = std::move(*live);
  }
  for (std::size_t i = 0; i < options_.imu_sources.size(); ++i) {
    Result<std::unique_ptr<LiveImuReader>> reader =
        LiveImuReader::Start(options_.imu_sources[i], static_cast<std::uint32_t>(i), options_.logger);
    if (!reader) return reader.status().WithContext("IMU " + options_.imu_sources[i]);
    imu_readers_.push_back(std::move(*reader));
  }
  if (receivers_.empty() && !interface_ && imu_readers_.empty()) {
    return Status(StatusCode::kInvalidArgument, "no live source: give a UDP port, an interface or an IMU");
  }
  return Status::Ok();
}

Status LivePipelineImpl::OpenRecorder() {
  if (options_.record_path.empty()) return Status::Ok();
  MetadataRecord m = options_.record_metadata;
  if (m.software_version.empty()) m.software_version = std::string("sextant ") + kVersionString;
  PcapWriterOptions wo;
  wo.part_preamble = MakeMetadataPackets(m, LiveClockNow());
  Result<std::unique_ptr<PcapWriter>> writer = PcapWriter::Open(options_.record_path, wo);
  if (!writer) return writer.status();
  writer_ = std::move(*writer);
  return Status::Ok();
}

void LivePipelineImpl::Run() {
  while (!stop_.load() && error_.ok()) Round();
  Finish();
}

void LivePipelineImpl::Round() {
  std::vector<pollfd> fds;
  for (const auto& r : receivers_) fds.push_back({r->fd(), POLLIN, 0});
  if (interface_) fds.push_back({interface_->selectable_fd(), POLLIN, 0});
  if (!fds.empty()) {
    (void)::poll(fds.data(), fds.size(), kPollMs);
  } else {
    std::this_thread::sleep_for(std::chrono::milliseconds(kPollMs));
  }
  // Everything the kernel stamped before `round` is in a socket queue now: draining the sockets
  // makes round − slack a safe watermark for them.
  const TimeNs round = LiveClockNow();
  ReceiveSockets(round);
  ReceiveInterface(round);
  ReceiveImu(round);
  released_.clear();
  merge_->Release(&released_);
  Process(&released_, round);
  CheckLoss(round);
  Snapshot();
}

void LivePipelineImpl::ReceiveSockets(TimeNs round) {
  for (std::size_t i = 0; i < receivers_.size(); ++i) {
    for (int b = 0; b < kMaxBatchesPerRound; ++b) {
      batch_.clear();
      const Status st = receivers_[i]->Receive(&batch_, 0);
      for (Packet& p : batch_) {
        if (options_.udp[i].imu_records) p.destination.port = kRecordingImuPort;
        merge_->Add(i, std::move(p));
      }
      if (st.code() == StatusCode::kTimeout) break;
      if (!st.ok()) {
        Fail(st.WithContext("UDP port " + std::to_string(receivers_[i]->local_port())));
        return;
      }
    }
    merge_->SetWatermark(i, round - options_.merge_slack_ns);
  }
}

void LivePipelineImpl::ReceiveInterface(TimeNs round) {
  if (!interface_) return;
  const int link = interface_->link_type();
  Result<std::size_t> n = interface_->Dispatch(
      [&](TimeNs t, const std::uint8_t* frame, std::size_t size, std::uint32_t) {
        std::optional<Packet> p = pipeline::UdpFromFrame(link, t, frame, size);
        if (p) {
          merge_->Add(interface_input_, std::move(*p));
        } else {
          ++interface_non_udp_;
        }
      });
  if (!n) Fail(n.status().WithContext("interface " + options_.interface));
  merge_->SetWatermark(interface_input_, round - options_.merge_slack_ns);
}

void LivePipelineImpl::ReceiveImu(TimeNs round) {
  for (std::size_t i = 0; i < imu_readers_.size(); ++i) {
    const TimeNs newest = imu_readers_[i]->last_time();
    batch_.clear();
    imu_readers_[i]->Drain(&batch_);
    for (Packet& p : batch_) merge_->Add(imu_input_ + i, std::move(p));
    merge_->SetWatermark(imu_input_ + i, std::max(newest, round - options_.imu_hold_ns));
  }
}

void LivePipelineImpl::Process(std::vector<Packet>* released, TimeNs now) {
  for (const Packet& p : *released) {
    if (writer_) {
      const Status st = writer_->WritePacket(p);
      if (st.ok()) {
        ++recorded_;
      } else {
        Fail(st.WithContext("recording " + options_.record_path));
      }
    }
    events_.clear();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      decoder_->Add(p, &events_);
    }
    if (decoder_->last_was_lidar()) {
      if (lidar_lost_) Signal(LiveEvent::Kind::kLidarBack, p.time, "LiDAR back after " +
                                  std::to_string(Seconds(p.time - lidar_last_)) + " s");
      lidar_lost_ = false;
      lidar_seen_ = true;
      lidar_last_ = p.time;
    }
    for (const TimedEvent& e : events_) Deliver(e, now);
  }
}

// IMU liveness goes by when samples reach the decoders (`now`), not by their stamps: a device's
// stamps come from its own clock mapped onto the host's and may trail the wall clock (a device
// clock running slow, a burst after a stall) while samples keep coming.
void LivePipelineImpl::Deliver(const TimedEvent& e, TimeNs now) {
  if (e.event.kind == CaptureEvent::Kind::kImu) {
    if (imu_lost_) Signal(LiveEvent::Kind::kImuBack, now, "IMU back after " +
                              std::to_string(Seconds(now - imu_arrival_)) + " s");
    imu_lost_ = false;
    imu_seen_ = true;
    imu_arrival_ = now;
    ++imu_samples_;
  } else {
    ++scans_;
  }
  LiveEvent out;
  out.data = e.event;
  out.received_ns = e.received_ns;
  queue_.Push(std::move(out));
}

void LivePipelineImpl::Signal(LiveEvent::Kind kind, TimeNs now, const std::string& message) {
  options_.logger.Warn("live: " + message);
  LiveEvent e;
  e.kind = kind;
  e.received_ns = now;
  queue_.Push(std::move(e));
}

void LivePipelineImpl::CheckLoss(TimeNs now) {
  if (lidar_seen_ && !lidar_lost_ && now - lidar_last_ > options_.lidar_timeout_ns) {
    lidar_lost_ = true;
    ++lidar_losses_;
    Signal(LiveEvent::Kind::kLidarLost, now, "no LiDAR packet for " +
                                                 std::to_string(Seconds(now - lidar_last_)) + " s");
  }
  if (imu_seen_ && !imu_lost_ && now - imu_arrival_ > options_.imu_timeout_ns) {
    imu_lost_ = true;
    ++imu_losses_;
    Signal(LiveEvent::Kind::kImuLost, now, "no IMU sample for " +
                                               std::to_string(Seconds(now - imu_arrival_)) + " s");
  }
}

void LivePipelineImpl::Finish() {
  const TimeNs now = LiveClockNow();
  if (error_.ok()) ReceiveSockets(now);  // what arrived before the stop
  for (std::size_t i = 0; i < imu_readers_.size(); ++i) {
    const Status st = imu_readers_[i]->Stop();
    if (!st.ok()) Fail(st.WithContext("IMU " + options_.imu_sources[i]));
  }
  ReceiveImu(now);
  released_.clear();
  merge_->ReleaseAll(&released_);
  Process(&released_, now);
  events_.clear();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    decoder_->Flush(now, &events_);
  }
  for (const TimedEvent& e : events_) Deliver(e, now);
  if (writer_) {
    const Status st = writer_->Close();
    if (!st.ok()) Fail(st.WithContext("recording " + options_.record_path));
  }
  Snapshot();
  queue_.Close(error_);
}

void LivePipelineImpl::Fail(Status st) {
  options_.logger.Error("live: " + st.ToString());
  if (error_.ok()) error_ = std::move(st);
}

void LivePipelineImpl::Snapshot() {
  LivePipelineStats s;
  for (const auto& r : receivers_) {
    s.kernel_drops += r->stats().kernel_drops;
    s.truncated += r->stats().truncated;
  }
  if (interface_) s.kernel_drops += interface_->stats().kernel_drops;
  for (const auto& imu : imu_readers_) {
    const ImuSourceStats is = imu->stats();
    s.imu_disconnects += is.disconnects;
    s.imu_reconnects += is.reconnects;
  }
  s.late_packets = merge_->late();
  s.interface_non_udp = interface_non_udp_;
  s.scans = scans_;
  s.imu_samples = imu_samples_;
  s.lidar_losses = lidar_losses_;
  s.imu_losses = imu_losses_;
  s.recorded = recorded_;
  std::lock_guard<std::mutex> lock(mutex_);
  s.packets = decoder_->Counters(false).front().count;
  snapshot_ = s;
}

LivePipelineStats LivePipelineImpl::stats() const {
  LivePipelineStats s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = snapshot_;
  }
  s.scans_dropped = queue_.scans_dropped();
  s.imu_waits = queue_.imu_waits();
  s.max_queued_scans = queue_.max_scans_seen();
  return s;
}

std::vector<std::uint16_t> LivePipelineImpl::local_ports() const {
  std::vector<std::uint16_t> ports;
  for (const auto& r : receivers_) ports.push_back(r->local_port());
  return ports;
}

}  // namespace

Result<std::unique_ptr<LivePipeline>> LivePipeline::Start(LivePipelineOptions options) {
  auto pipeline = std::make_unique<LivePipelineImpl>(std::move(options));
  const Status st = pipeline->Open();
  if (!st.ok()) return st;
  pipeline->Launch();
  return std::unique_ptr<LivePipeline>(std::move(pipeline));
}

TimeNs LiveClockNow() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * kNanosecondsPerSecond + static_cast<TimeNs>(ts.tv_nsec);
}

}  // namespace sextant::drivers
