// A simulated Xsens MTi on a pseudo-terminal for the serial IMU end-to-end tests: a thread
// writes MTData2 frames at about 1 kHz (counter i, accel x = i) until the object is destroyed.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include "frames.hpp"
#include "pty.hpp"

namespace sextant::imu_test {

/// Plays the device on `pty`'s master side for its lifetime (at most 60 s of frames).
/// Thread-safety: owned by one test; the writer thread is joined in the destructor.
class XsensDeviceSimulator {
 public:
  explicit XsensDeviceSimulator(const Pty& pty) : thread_([this, &pty] { Run(pty); }) {}
  ~XsensDeviceSimulator() {
    stop_ = true;
    thread_.join();
  }
  XsensDeviceSimulator(const XsensDeviceSimulator&) = delete;
  XsensDeviceSimulator& operator=(const XsensDeviceSimulator&) = delete;

 private:
  void Run(const Pty& pty) {
    const float gyr[3] = {0.25F, -0.5F, 1.0F};
    for (int i = 0; !stop_ && i < 60000; ++i) {
      const float acc[3] = {static_cast<float>(i), 0.0F, 9.81F};
      pty.Write(XsensImuFrame(static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(i) * 10U, acc, gyr));
      std::this_thread::sleep_for(std::chrono::microseconds(1000));
    }
  }
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace sextant::imu_test
