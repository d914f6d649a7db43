#include "live_imu_reader.hpp"

#include <time.h>

#include <utility>

#include "sextant/drivers/recording_format.hpp"

namespace sextant::drivers::pipeline {
namespace {

TimeNs ClockNs(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * kNanosecondsPerSecond + static_cast<TimeNs>(ts.tv_nsec);
}

}  // namespace

TimeNs MonotonicToRealtimeOffset() { return ClockNs(CLOCK_REALTIME) - ClockNs(CLOCK_MONOTONIC); }

Result<std::unique_ptr<LiveImuReader>> LiveImuReader::Start(const std::string& spec, std::uint32_t stream_id,
                                                            Logger logger) {
  ImuSourceOptions options;
  options.logger = std::move(logger);
  Result<std::unique_ptr<ImuSource>> source = OpenImuSource(spec, options);
  if (!source) return source.status();
  std::unique_ptr<LiveImuReader> reader(new LiveImuReader(std::move(*source), stream_id));
  reader->thread_ = std::thread([raw = reader.get()] { raw->Run(); });
  return reader;
}

LiveImuReader::LiveImuReader(std::unique_ptr<ImuSource> source, std::uint32_t stream_id)
    : source_(std::move(source)),
      stream_id_(stream_id),
      description_(source_->description()),
      clock_offset_(MonotonicToRealtimeOffset()) {}

LiveImuReader::~LiveImuReader() { (void)Stop(); }

void LiveImuReader::Run() {
  std::vector<ImuSample> samples;
  while (!stop_.load()) {
    samples.clear();
    const Status polled = source_->Poll(20 * kNanosecondsPerMillisecond, samples);
    std::lock_guard<std::mutex> lock(mutex_);
    stats_ = source_->stats();
    for (const ImuSample& s : samples) {
      ImuRecord r;
      r.host_time_ns = s.t + clock_offset_;
      r.gyro = s.gyro;
      r.accel = s.accel;
      r.sample_counter = counter_++;
      r.stream_id = stream_id_;
      inbox_.push_back(MakeImuPacket(r));
      last_time_ = r.host_time_ns;
    }
    if (!polled.ok()) {
      error_ = polled;
      return;
    }
  }
}

void LiveImuReader::Drain(std::vector<Packet>* out) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Packet& p : inbox_) out->push_back(std::move(p));
  inbox_.clear();
}

TimeNs LiveImuReader::last_time() {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_time_;
}

Status LiveImuReader::Stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

ImuSourceStats LiveImuReader::stats() {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace sextant::drivers::pipeline
