// `sextant run --live` with a serial IMU that is unplugged and plugged back during the run: a
// pty playing a still Xsens MTi behind a stable path (a symlink, re-pointed at a new pty after
// the "unplug", since a pty's slave name changes), a static VLP-16 stream from `sextant replay
// --to`. The process must stay up, report the loss and the return (stderr and the summary's
// counters), keep producing poses after the return and finalize its outputs on Ctrl-C.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "unit/imu/pty.hpp"
#include "unit/imu/xsens_device_simulator.hpp"

namespace sextant {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

// A shell command run in the background ("exec" first, so the pid is the tool's own).
class Child {
 public:
  explicit Child(const std::string& command) {
    const std::string line = "exec " + command;
    pid_ = ::fork();
    if (pid_ == 0) {
      // No inherited descriptor: a copy of a pty master would keep the "unplugged" device alive.
      for (int fd = 3; fd < 1024; ++fd) ::close(fd);
      ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~Child() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  bool started() const { return pid_ > 0; }
  bool running() {
    if (pid_ <= 0 || exited_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) Exited(status);
    return !exited_;
  }
  void Signal(int signal) const { ::kill(pid_, signal); }
  /// Exit code, or -1 when it did not exit normally within `timeout` (then it is killed).
  int Wait(seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (running() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(milliseconds(20));
    if (running()) return -1;
    return exit_code_;
  }

 private:
  void Exited(int status) {
    exited_ = true;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  pid_t pid_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
};

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool WaitForText(const fs::path& path, const std::string& text, seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (ReadFile(path).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(milliseconds(50));
  }
  return false;
}

// The first integer after `prefix` in `text` (-1 if absent).
long long CountAfter(const std::string& text, const std::string& prefix) {
  const std::size_t at = text.find(prefix);
  if (at == std::string::npos) return -1;
  return std::stoll(text.substr(at + prefix.size()));
}

// Times (first column) of a TUM file, in seconds.
std::vector<double> TumTimes(const fs::path& path) {
  std::vector<double> t;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') t.push_back(std::stod(line));
  }
  return t;
}

// The largest distance of a TUM file's positions from its first one, m.
double LargestExcursion(const fs::path& path) {
  std::ifstream in(path);
  double t = 0, x0 = 0, y0 = 0, z0 = 0, largest = 0;
  if (!(in >> t >> x0 >> y0 >> z0)) return -1.0;
  std::string rest;
  std::getline(in, rest);
  double x = 0, y = 0, z = 0;
  while (in >> t >> x >> y >> z) {
    std::getline(in, rest);
    largest = std::max(largest, std::sqrt((x - x0) * (x - x0) + (y - y0) * (y - y0) + (z - z0) * (z - z0)));
  }
  return largest;
}

double RealtimeSeconds() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return std::chrono::duration<double>(now).count();
}

// Points `link` at `target` atomically (a new symlink renamed over the old one).
void PointLink(const fs::path& link, const std::string& target) {
  const fs::path tmp = link.string() + ".new";
  fs::remove(tmp);
  fs::create_symlink(target, tmp);
  fs::rename(tmp, link);
}

std::string Cli() { return SEXTANT_CLI; }

TEST(RunLiveImuReplug, ProcessStaysUpReportsLossAndReturnAndPosesContinue) {
  const fs::path work = fs::path(SEXTANT_TEST_OUTPUT_DIR) / "imu_replug";
  fs::remove_all(work);
  fs::create_directories(work);
  auto first = std::make_unique<imu_test::Pty>();
  if (first->master < 0) GTEST_SKIP() << "no pseudo-terminal available (openpty failed)";
  const fs::path device = work / "imu";
  PointLink(device, first->slave);

  // 8 s of a still VLP-16 (the IMU below is still too): the scans match, the engine initializes.
  const std::string sim = Cli() + " sim -q --scene office --sensor vlp16 --motion static --duration 8 --seed 5 " +
                          "--extrinsic 0,0,0,0,0,0 -o " + (work / "sim.pcap").string() + " --ground-truth " +
                          (work / "gt.tum").string() + " >" + (work / "sim.out").string() + " 2>&1";
  ASSERT_EQ(std::system(sim.c_str()), 0) << ReadFile(work / "sim.out");

  const int lidar_port = 30000 + static_cast<int>(::getpid() % 5000) * 2;
  auto still = std::make_unique<imu_test::XsensDeviceSimulator>(*first, imu_test::XsensSignal::kStill);
  const std::string settings = " --model VLP-16 --set extrinsic_T=0,0,0 --set extrinsic_R=1,0,0,0,1,0,0,0,1";
  // A queue that never fills: a slow (sanitizer) build processes every scan late instead of
  // dropping some.
  Child live(Cli() + " run --live --udp 127.0.0.1:" + std::to_string(lidar_port) + " --imu 'serial:" +
             device.string() + "?protocol=xsens&baud=921600'" + settings + " --trajectory " +
             (work / "live.tum").string() + " --imu-trajectory " + (work / "live_imu.tum").string() +
             " --health " + (work / "live.csv").string() + " --max-queued-scans 1000 >" +
             (work / "live.out").string() + " 2>" + (work / "live.err").string());
  ASSERT_TRUE(live.started());
  ASSERT_TRUE(WaitForText(work / "live.err", "receiving", seconds(30))) << ReadFile(work / "live.err");

  // Every stream of the recording but the LiDAR goes to the discard port: the IMU is the pty.
  Child replay(Cli() + " replay " + (work / "sim.pcap").string() + " --to 127.0.0.1 --port-map 2368:" +
               std::to_string(lidar_port) + " --port-map 47800:9 --port-map 47801:9 >" +
               (work / "replay.out").string() + " 2>&1");
  std::this_thread::sleep_for(seconds(3));
  const double unplugged_at = RealtimeSeconds();
  still.reset();
  first.reset();  // the master closes: the reader sees a hang-up, as for a pulled USB cable
  std::this_thread::sleep_for(milliseconds(1200));
  auto second = std::make_unique<imu_test::Pty>();
  ASSERT_GE(second->master, 0);
  PointLink(device, second->slave);
  still = std::make_unique<imu_test::XsensDeviceSimulator>(*second, imu_test::XsensSignal::kStill);
  const double replugged_at = RealtimeSeconds();
  EXPECT_TRUE(live.running()) << "the live run died when the IMU went away\n" << ReadFile(work / "live.err");

  EXPECT_EQ(replay.Wait(seconds(120)), 0) << ReadFile(work / "replay.out");
  std::this_thread::sleep_for(seconds(1));  // the last packets are in the merge
  ASSERT_TRUE(live.running()) << ReadFile(work / "live.err");
  live.Signal(SIGINT);
  const int code = live.Wait(seconds(120));
  const std::string err = ReadFile(work / "live.err");
  ASSERT_EQ(code, 0) << err;

  // The loss and the return, reported as they happen and counted in the summary.
  EXPECT_NE(err.find("IMU lost at"), std::string::npos) << err;
  EXPECT_NE(err.find("IMU back at"), std::string::npos) << err;
  EXPECT_GE(CountAfter(err, "imu lost "), 1) << err;
  EXPECT_GE(CountAfter(err, "imu disconnects "), 1) << err;
  EXPECT_GE(CountAfter(err, "reconnects "), 1) << err;
  // The longest reported gap (a loaded machine may add short ones): the device was away 1.2 s.
  double gap = 0.0;
  const std::string back = "IMU back after ";
  for (std::size_t at = err.find(back); at != std::string::npos; at = err.find(back, at + 1)) {
    gap = std::max(gap, std::stod(err.substr(at + back.size())));
  }
  EXPECT_GT(gap, 1.0) << "the device was away for 1.2 s\n" << err;
  EXPECT_LT(gap, 10.0) << err;

  // Poses before the unplug and well after the return: the engine went on (re-initializing if
  // it had to); scan times are kernel receive times, on the clock of unplugged_at.
  const std::vector<double> poses = TumTimes(work / "live.tum");
  ASSERT_FALSE(poses.empty()) << err;
  EXPECT_LT(poses.front(), unplugged_at) << err;
  EXPECT_GT(poses.back(), replugged_at + 2.0) << "no poses long after the IMU came back\n" << err;
  std::size_t after = 0;
  for (const double t : poses) after += t > replugged_at + 0.5 ? 1 : 0;
  EXPECT_GE(after, 20u) << "scans after the return (10 Hz for about 4 s)\n" << err;
  // The sensor never moved: an engine that resumed well stays put (largest excursion measured
  // 6 cm on 2026-12-13; a diverged or badly re-initialized state goes much further).
  EXPECT_LT(LargestExcursion(work / "live.tum"), 0.3) << err;
  const std::vector<double> imu_poses = TumTimes(work / "live_imu.tum");
  ASSERT_FALSE(imu_poses.empty());
  EXPECT_GT(imu_poses.back(), replugged_at + 2.0) << "IMU-rate poses after the return";

  // Ctrl-C finalized every output: one health row per pose, one pose line on stdout per pose.
  const std::string health = ReadFile(work / "live.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(health.begin(), health.end(), '\n')), poses.size() + 1);
  const std::string out = ReadFile(work / "live.out");
  std::size_t scan_lines = 0;
  for (std::size_t at = out.find("\nscan,"); at != std::string::npos; at = out.find("\nscan,", at + 1)) ++scan_lines;
  EXPECT_EQ(scan_lines, poses.size());
}

}  // namespace
}  // namespace sextant
