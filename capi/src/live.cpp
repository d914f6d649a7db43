// sextant_live_*: the library's live pipeline (receiving threads, bounded queue, drop policy)
// feeding an engine that runs on the thread calling sextant_live_poll, as `sextant run --live`
// does; outputs go to the caller's callback, latencies into constant-memory histograms.
#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "capture_counters.hpp"
#include "checks.hpp"
#include "handles.hpp"
#include "last_error.hpp"
#include "latency_histogram.hpp"
#include "live_options.hpp"
#include "odometry_result.hpp"
#include "sextant/drivers/live_pipeline.hpp"

namespace drv = sextant::drivers;
using sextant::Status;
using sextant::StatusCode;
using sextant::TimeNs;
using sextant::capi::Guarded;
using sextant::capi::NotNull;

/// What the engine thread has done, read by any thread (under sextant_live::mutex).
struct sextant_live_engine_side {
  std::uint64_t scans_to_engine = 0;
  std::uint64_t imu_to_engine = 0;
  std::uint64_t scan_poses = 0;
  std::uint64_t imu_poses = 0;
  sextant::capi::LatencyHistogram scan_latency;
  sextant::capi::LatencyHistogram imu_latency;
};

struct sextant_live {
  drv::LivePipelineOptions options;          ///< moved into the pipeline by start
  bool imu_rate_poses = false;
  std::unique_ptr<sextant::Odometry> engine;  ///< the engine thread's
  mutable std::mutex mutex;                   ///< guards pipeline, started, stopped, side
  std::unique_ptr<drv::LivePipeline> pipeline;
  bool started = false;
  bool stopped = false;
  sextant_live_engine_side side;
  // The engine thread's own state.
  std::atomic<bool> polling{false};           ///< inside poll: a callback calling poll is refused
  bool ended = false;                         ///< the pipeline gave kEndOfStream
  std::deque<std::pair<std::uint32_t, TimeNs>> waiting;  ///< scans fed: sequence, receive time
  sextant::ScanResult result;                 ///< reused between pops
};

namespace {

/// Where outputs go during one poll.
struct Sink {
  sextant_live_callback callback = nullptr;
  void* user_data = nullptr;
  std::size_t delivered = 0;
  void Emit(const sextant_live_output& output) {
    ++delivered;
    if (callback != nullptr) callback(user_data, &output);
  }
};

double MsBetween(TimeNs from, TimeNs to) { return static_cast<double>(to - from) * 1e-6; }

sextant_live_output NewOutput(std::int32_t kind, TimeNs received_ns) {
  sextant_live_output o{};
  o.size = sizeof o;
  o.kind = kind;
  o.received_ns = received_ns;
  return o;
}

// The receive time of the scan with `sequence` (0 when unknown), dropping older entries: the
// engine can drop scans (before initialization, clock mismatch) without a result.
TimeNs ReceivedAt(sextant_live* live, std::uint32_t sequence) {
  while (!live->waiting.empty() && live->waiting.front().first != sequence) live->waiting.pop_front();
  if (live->waiting.empty()) return 0;
  const TimeNs t = live->waiting.front().second;
  live->waiting.pop_front();
  return t;
}

void TakeResults(sextant_live* live, Sink* sink) {
  while (live->engine->PopResult(&live->result)) {
    const sextant::ScanResult& r = live->result;
    const TimeNs received = ReceivedAt(live, r.sequence);
    sextant_live_output o = NewOutput(SEXTANT_LIVE_SCAN_POSE, received);
    if (received != 0) o.latency_ms = MsBetween(received, drv::LiveClockNow());
    sextant_odometry_result c = sextant::capi::ResultToC(r);
    c.size = sizeof c;
    o.pose = c.pose;
    o.result = &c;
    o.deskewed = r.deskewed.empty() ? nullptr : sextant::capi::AsC(r.deskewed.data());
    o.deskewed_count = r.deskewed.size();
    {
      std::lock_guard<std::mutex> lock(live->mutex);
      ++live->side.scan_poses;
      if (received != 0) live->side.scan_latency.Add(o.latency_ms);
    }
    sink->Emit(o);
  }
}

void FeedImu(sextant_live* live, const drv::LiveEvent& e, Sink* sink) {
  {
    std::lock_guard<std::mutex> lock(live->mutex);
    ++live->side.imu_to_engine;
  }
  (void)live->engine->AddImu(e.data.imu);  // rejections are counted by the engine
  TakeResults(live, sink);
  if (!live->imu_rate_poses || !live->engine->initialized()) return;
  sextant_live_output o = NewOutput(SEXTANT_LIVE_IMU_POSE, e.received_ns);
  o.pose = sextant::capi::ToC(live->engine->imu_rate_pose());
  o.latency_ms = MsBetween(e.received_ns, drv::LiveClockNow());
  {
    std::lock_guard<std::mutex> lock(live->mutex);
    ++live->side.imu_poses;
    live->side.imu_latency.Add(o.latency_ms);
  }
  sink->Emit(o);
}

void FeedScan(sextant_live* live, const drv::LiveEvent& e, Sink* sink) {
  {
    std::lock_guard<std::mutex> lock(live->mutex);
    ++live->side.scans_to_engine;
  }
  live->waiting.emplace_back(e.data.scan.sequence, e.received_ns);
  (void)live->engine->AddScan(e.data.scan);  // rejections are counted by the engine
  TakeResults(live, sink);
}

std::int32_t SensorKind(drv::LiveEvent::Kind kind) {
  switch (kind) {
    case drv::LiveEvent::Kind::kLidarLost: return SEXTANT_LIVE_LIDAR_LOST;
    case drv::LiveEvent::Kind::kLidarBack: return SEXTANT_LIVE_LIDAR_BACK;
    case drv::LiveEvent::Kind::kImuLost: return SEXTANT_LIVE_IMU_LOST;
    case drv::LiveEvent::Kind::kImuBack: return SEXTANT_LIVE_IMU_BACK;
    case drv::LiveEvent::Kind::kData: break;
  }
  return -1;
}

void Handle(sextant_live* live, const drv::LiveEvent& e, Sink* sink) {
  if (e.kind != drv::LiveEvent::Kind::kData) {
    sink->Emit(NewOutput(SensorKind(e.kind), e.received_ns));
  } else if (e.data.kind == drv::CaptureEvent::Kind::kImu) {
    FeedImu(live, e, sink);
  } else {
    FeedScan(live, e, sink);
  }
}

drv::LivePipeline* StartedPipeline(const sextant_live* live) {
  std::lock_guard<std::mutex> lock(live->mutex);
  return live->pipeline.get();
}

/// Clears sextant_live::polling when a poll returns (also by an exception).
struct PollScope {
  std::atomic<bool>* flag;
  ~PollScope() { flag->store(false); }
};

// Feeds the first item (waited for) and every item ready after it, up to a bound so that poll
// returns now and then even under a flood.
Status Drain(sextant_live* live, drv::LivePipeline* pipeline, int timeout_ms, Sink* sink) {
  constexpr int kMaxItemsPerPoll = 4096;
  drv::LiveEvent event;
  Status st = pipeline->Next(&event, timeout_ms);
  if (st.code() == StatusCode::kTimeout) {
    return Status(StatusCode::kTimeout, "sextant_live_poll: nothing arrived within " + std::to_string(timeout_ms) + " ms");
  }
  for (int items = 0; items < kMaxItemsPerPoll; ++items) {
    if (st.code() == StatusCode::kEndOfStream) {
      live->ended = true;
      return items == 0 ? st : Status::Ok();  // the end is reported by the next poll
    }
    if (!st.ok()) return st;
    Handle(live, event, sink);
    st = pipeline->Next(&event, 0);
    if (st.code() == StatusCode::kTimeout) break;
  }
  return Status::Ok();
}

void CopyPipelineStats(const drv::LivePipelineStats& p, sextant_live_stats* c) {
  c->packets = p.packets;
  c->late_packets = p.late_packets;
  c->kernel_drops = p.kernel_drops;
  c->truncated = p.truncated;
  c->interface_non_udp = p.interface_non_udp;
  c->scans = p.scans;
  c->scans_dropped = p.scans_dropped;
  c->imu_samples = p.imu_samples;
  c->imu_waits = p.imu_waits;
  c->max_queued_scans = p.max_queued_scans;
  c->lidar_losses = p.lidar_losses;
  c->imu_losses = p.imu_losses;
  c->imu_disconnects = p.imu_disconnects;
  c->imu_reconnects = p.imu_reconnects;
  c->recorded = p.recorded;
}

}  // namespace

extern "C" {

SEXTANT_API sextant_status sextant_live_create(const sextant_live_options* options, const sextant_config* config,
                                               sextant_live** live) {
  if (live != nullptr) *live = nullptr;
  return Guarded([&] {
    if (Status s = NotNull(live, "sextant_live_create", "live"); !s.ok()) return s;
    const sextant_config defaults{};
    const sextant_config& c = config != nullptr ? *config : defaults;
    auto created = std::make_unique<sextant_live>();
    const sextant::Logger logger = sextant::capi::MakeLogger(c.log);
    if (Status s = sextant::capi::LiveOptionsFrom(options, logger, &created->options); !s.ok()) return s;
    created->imu_rate_poses = options != nullptr && options->imu_rate_poses != 0;
    sextant::Result<std::unique_ptr<sextant::Odometry>> engine = sextant::Odometry::Create(c.odometry, logger);
    if (!engine) return engine.status();
    created->engine = std::move(*engine);
    *live = created.release();
    return Status::Ok();
  });
}

SEXTANT_API void sextant_live_destroy(sextant_live* live) {
  if (live == nullptr) return;
  if (live->pipeline) live->pipeline->Stop();
  delete live;  // the pipeline's destructor joins its threads
}

SEXTANT_API sextant_status sextant_live_start(sextant_live* live) {
  return Guarded([&] {
    if (Status s = NotNull(live, "sextant_live_start", "live"); !s.ok()) return s;
    std::lock_guard<std::mutex> lock(live->mutex);
    if (live->started || live->stopped) {
      return Status(StatusCode::kBusy, "sextant_live_start: a live handle starts once (create a new one)");
    }
    const drv::LivePipelineOptions& o = live->options;
    if (o.udp.empty() && o.interface.empty() && o.imu_sources.empty()) {
      return Status(StatusCode::kInvalidArgument, "sextant_live_start: no source (set udp, imu and/or interface)");
    }
    sextant::Result<std::unique_ptr<drv::LivePipeline>> started = drv::LivePipeline::Start(live->options);
    if (!started) return started.status();
    live->pipeline = std::move(*started);
    live->started = true;
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_live_poll(sextant_live* live, int timeout_ms, sextant_live_callback callback,
                                             void* user_data, size_t* delivered) {
  if (delivered != nullptr) *delivered = 0;
  Sink sink{callback, user_data, 0};
  const sextant_status status = Guarded([&] {
    if (Status s = NotNull(live, "sextant_live_poll", "live"); !s.ok()) return s;
    if (live->polling.exchange(true)) {
      return Status(StatusCode::kBusy, "sextant_live_poll: called from this handle's own callback");
    }
    const PollScope scope{&live->polling};
    drv::LivePipeline* pipeline = StartedPipeline(live);
    if (pipeline == nullptr) return Status(StatusCode::kBusy, "sextant_live_poll: not started (sextant_live_start)");
    if (live->ended) return Status(StatusCode::kEndOfStream, "sextant_live_poll: stopped and drained");
    return Drain(live, pipeline, timeout_ms < 0 ? 3'600'000 : timeout_ms, &sink);
  });
  if (delivered != nullptr) *delivered = sink.delivered;
  return status;
}

SEXTANT_API sextant_status sextant_live_stop(sextant_live* live) {
  return Guarded([&] {
    if (Status s = NotNull(live, "sextant_live_stop", "live"); !s.ok()) return s;
    std::lock_guard<std::mutex> lock(live->mutex);
    live->stopped = true;
    if (live->pipeline) live->pipeline->Stop();
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_live_counters(const sextant_live* live, int discards_only,
                                                 sextant_counter* counters, size_t capacity, size_t* count) {
  return Guarded([&] {
    if (Status s = NotNull(live, "sextant_live_counters", "live"); !s.ok()) return s;
    if (Status s = NotNull(count, "sextant_live_counters", "count"); !s.ok()) return s;
    std::vector<drv::CaptureCounter> all;
    {
      std::lock_guard<std::mutex> lock(live->mutex);
      if (live->pipeline) all = discards_only != 0 ? live->pipeline->Discards() : live->pipeline->Counters();
    }
    return sextant::capi::CopyCounters(all, "sextant_live_counters", counters, capacity, count);
  });
}

SEXTANT_API sextant_status sextant_live_port(const sextant_live* live, size_t index, uint16_t* port) {
  return Guarded([&] {
    if (Status s = NotNull(live, "sextant_live_port", "live"); !s.ok()) return s;
    if (Status s = NotNull(port, "sextant_live_port", "port"); !s.ok()) return s;
    std::lock_guard<std::mutex> lock(live->mutex);
    if (!live->pipeline) return Status(StatusCode::kBusy, "sextant_live_port: not started (sextant_live_start)");
    const std::vector<std::uint16_t> ports = live->pipeline->local_ports();
    if (index >= ports.size()) {
      return Status(StatusCode::kInvalidArgument, "sextant_live_port: index " + std::to_string(index) + " but " +
                                                      std::to_string(ports.size()) + " UDP endpoints");
    }
    *port = ports[index];
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_live_odometry_counters(const sextant_live* live,
                                                          sextant_odometry_counters* counters) {
  return Guarded([&] {
    if (Status s = NotNull(live, "sextant_live_odometry_counters", "live"); !s.ok()) return s;
    if (Status s = NotNull(counters, "sextant_live_odometry_counters", "counters"); !s.ok()) return s;
    if (Status s = sextant::capi::SizeAtLeast(counters->size, SEXTANT_ODOMETRY_COUNTERS_V1_SIZE,
                                              "sextant_live_odometry_counters", "counters");
        !s.ok()) {
      return s;
    }
    sextant::capi::FillSized(sextant::capi::CountersToC(live->engine->counters()), counters);
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_live_stats_get(const sextant_live* live, sextant_live_stats* stats) {
  return Guarded([&] {
    if (Status s = NotNull(live, "sextant_live_stats_get", "live"); !s.ok()) return s;
    if (Status s = NotNull(stats, "sextant_live_stats_get", "stats"); !s.ok()) return s;
    if (Status s = sextant::capi::SizeAtLeast(stats->size, sizeof(sextant_live_stats), "sextant_live_stats_get",
                                              "stats");
        !s.ok()) {
      return s;
    }
    sextant_live_stats c{};
    std::lock_guard<std::mutex> lock(live->mutex);
    if (live->pipeline) CopyPipelineStats(live->pipeline->stats(), &c);
    const sextant_live_engine_side& e = live->side;
    c.scans_to_engine = e.scans_to_engine;
    c.imu_to_engine = e.imu_to_engine;
    c.scan_poses = e.scan_poses;
    c.imu_poses = e.imu_poses;
    c.scan_latency_median_ms = e.scan_latency.Quantile(0.5);
    c.scan_latency_p99_ms = e.scan_latency.Quantile(0.99);
    c.imu_latency_median_ms = e.imu_latency.Quantile(0.5);
    c.imu_latency_p99_ms = e.imu_latency.Quantile(0.99);
    sextant::capi::FillSized(c, stats);
    return Status::Ok();
  });
}

}  // extern "C"
