// `sextant imu <source>`: read an IMU (serial Xsens/MIP, HID) and print its samples as CSV
// t_ns,gx,gy,gz,ax,ay,az (SI units; t on the Unix-epoch clock), then the source's counters.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/live_imu_reader.hpp"  // MonotonicToRealtimeOffset
#include "sextant/command.hpp"
#include "sextant/drivers/imu_source.hpp"

namespace sextant::tools {
namespace {

// Set by the signal handler only (lock-free): Ctrl-C ends the read and prints the counters.
std::atomic<bool> g_imu_stop{false};
extern "C" void OnImuSignal(int) { g_imu_stop.store(true); }

struct ImuArgs {
  std::string source;
  std::uint64_t count = 0;
  double duration_s = 0.0;
  std::string format = "csv";
};

void PrintStats(const drivers::ImuSource& source) {
  const drivers::ImuSourceStats s = source.stats();
  std::fprintf(stderr,
               "sextant imu: %s: %llu samples; frames ok %llu, bad checksum %llu, bad length %llu, "
               "malformed %llu, bytes skipped %llu; "
               "lost samples %llu; incomplete %llu; disconnects %llu, reconnects %llu%s%s\n",
               source.description().c_str(), static_cast<unsigned long long>(s.samples),
               static_cast<unsigned long long>(s.parse.frames_ok),
               static_cast<unsigned long long>(s.parse.frames_bad_checksum),
               static_cast<unsigned long long>(s.parse.frames_bad_length),
               static_cast<unsigned long long>(s.parse.frames_malformed),
               static_cast<unsigned long long>(s.parse.bytes_skipped),
               static_cast<unsigned long long>(s.clock.lost_samples),
               static_cast<unsigned long long>(s.incomplete), static_cast<unsigned long long>(s.disconnects),
               static_cast<unsigned long long>(s.reconnects), s.last_error.empty() ? "" : "; last error: ",
               s.last_error.c_str());
}

bool Done(const ImuArgs& a, std::uint64_t printed, std::chrono::steady_clock::time_point start) {
  if (g_imu_stop.load()) return true;
  if (a.count > 0 && printed >= a.count) return true;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return a.duration_s > 0.0 && elapsed >= a.duration_s;
}

int RunImu(const ImuArgs& a) {
  drivers::ImuSourceOptions options;
  options.logger = Logger(StderrLogSink(), LogLevel::kWarn);  // disconnects and reconnects
  auto opened = drivers::OpenImuSource(a.source, options);
  if (!opened) {
    std::fprintf(stderr, "sextant imu: %s\n", opened.status().ToString().c_str());
    return opened.status().code() == StatusCode::kInvalidArgument ? kExitUsage : kExitFailure;
  }
  drivers::ImuSource& source = **opened;
  std::signal(SIGINT, OnImuSignal);
  std::signal(SIGTERM, OnImuSignal);
  const TimeNs offset = drivers::pipeline::MonotonicToRealtimeOffset();
  std::printf("t_ns,gx,gy,gz,ax,ay,az\n");
  std::vector<ImuSample> samples;
  std::uint64_t printed = 0;
  const auto start = std::chrono::steady_clock::now();
  Status status;
  while (!Done(a, printed, start)) {
    samples.clear();
    status = source.Poll(50 * kNanosecondsPerMillisecond, samples);
    for (const ImuSample& m : samples) {
      if (a.count > 0 && printed >= a.count) break;
      std::printf("%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", static_cast<long long>(m.t + offset), m.gyro[0],
                  m.gyro[1], m.gyro[2], m.accel[0], m.accel[1], m.accel[2]);
      ++printed;
    }
    std::fflush(stdout);
    if (!status.ok()) break;
  }
  PrintStats(source);
  if (!status.ok()) {
    std::fprintf(stderr, "sextant imu: %s\n", status.ToString().c_str());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

Command ImuCommand() {
  return {"imu", "Read an IMU (serial Xsens/MIP or USB HID) and print its samples as CSV",
          [](CLI::App& app) {
            auto args = std::make_shared<ImuArgs>();
            app.add_option("source", args->source,
                           "serial:/dev/ttyUSB0?protocol=xsens&baud=115200, serial:...?protocol=mip, "
                           "hid:VID:PID or hid:/dev/hidrawN")
                ->required();
            app.add_option("--count", args->count, "Stop after this many samples (0 = no limit)");
            app.add_option("--duration", args->duration_s, "Stop after this many seconds (0 = until Ctrl-C)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--format", args->format, "Output format")->check(CLI::IsMember({"csv"}))->capture_default_str();
            return CommandRunner([args](const GlobalOptions&) { return RunImu(*args); });
          }};
}

}  // namespace sextant::tools
