// A simulated Xsens MTi on a pseudo-terminal for the serial IMU end-to-end tests: a thread
// writes MTData2 frames at 1 kHz until the object is destroyed. Frame i is due at start + i ms
// (a late thread catches up), so the frames' device time (SampleTimeFine, 1 ms per frame) keeps
// pace with the host clock on a loaded machine, as a real device's crystal does; a frame nobody
// reads (the pty buffer full) waits at most until the simulator is destroyed. Counting (the default):
// frame i carries accel x = i, so a reader can check that every frame arrives once, in order.
// Still: a device at rest (gravity on z, no rotation), so an odometry engine initializes on it.
#pragma once

#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include "frames.hpp"
#include "pty.hpp"

namespace sextant::imu_test {

/// What the simulated device measures.
enum class XsensSignal {
  kCounting,  ///< accel (i, 0, 9.81) in frame i, gyro (0.25, -0.5, 1.0)
  kStill,     ///< accel (0, 0, 9.81), gyro 0: a device lying level and still
};

/// Plays the device on `pty`'s master side for its lifetime (at most 60 s of frames).
/// Thread-safety: owned by one test; the writer thread is joined in the destructor.
class XsensDeviceSimulator {
 public:
  explicit XsensDeviceSimulator(const Pty& pty, XsensSignal signal = XsensSignal::kCounting)
      : signal_(signal), thread_([this, &pty] { Run(pty); }) {}
  ~XsensDeviceSimulator() {
    stop_ = true;
    thread_.join();
  }
  XsensDeviceSimulator(const XsensDeviceSimulator&) = delete;
  XsensDeviceSimulator& operator=(const XsensDeviceSimulator&) = delete;

 private:
  void Run(const Pty& pty) {
    const bool still = signal_ == XsensSignal::kStill;
    const float gyr[3] = {still ? 0.0F : 0.25F, still ? 0.0F : -0.5F, still ? 0.0F : 1.0F};
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; !stop_ && i < 60000; ++i) {
      std::this_thread::sleep_until(start + std::chrono::milliseconds(i));
      const float acc[3] = {still ? 0.0F : static_cast<float>(i), 0.0F, 9.81F};
      Write(pty, XsensImuFrame(static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(i) * 10U, acc, gyr));
    }
  }
  // Pty::Write, but giving up when the simulator is destroyed (a blocked write would hang it).
  void Write(const Pty& pty, const Bytes& bytes) const {
    std::size_t done = 0;
    while (done < bytes.size() && !stop_) {
      pollfd writable{pty.master, POLLOUT, 0};
      if (::poll(&writable, 1, 10) <= 0 || (writable.revents & POLLOUT) == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));  // POLLHUP alone (no slave open) returns at once
        continue;
      }
      const ssize_t n = ::write(pty.master, bytes.data() + done, bytes.size() - done);
      if (n > 0) done += static_cast<std::size_t>(n);
    }
  }
  const XsensSignal signal_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace sextant::imu_test
