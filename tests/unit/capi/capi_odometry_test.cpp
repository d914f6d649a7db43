// sextant_odometry_*: the engine through the C ABI on the synthetic room gives the very bits the
// C++ engine gives; logging, IMU-rate pose, counters and error paths.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "capi_handles.hpp"
#include "sextant/odometry.hpp"
#include "support/synthetic_lio.hpp"

namespace sextant::testing {
namespace {

constexpr double kDuration = 2.3;  // 1.5 s still (initialization), then moving

struct Input {
  std::vector<ImuSample> imu;
  std::vector<Scan> scans;
};

const Input& SyntheticInput() {
  static const Input input = [] {
    Trajectory traj;
    return Input{SimulateImu(traj, kDuration + 0.2, 200.0), SimulateScans(traj, kDuration)};
  }();
  return input;
}

ConfigPtr FastConfig() {
  sextant_config* c = nullptr;
  EXPECT_EQ(sextant_config_create(&c), SEXTANT_OK);
  EXPECT_EQ(sextant_config_set(c, "filter_size_surf", "0.3"), SEXTANT_OK);
  EXPECT_EQ(sextant_config_set(c, "filter_size_map", "0.3"), SEXTANT_OK);
  return ConfigPtr(c);
}

sextant_imu_sample ToC(const ImuSample& s) {
  sextant_imu_sample c{};
  c.t_ns = s.t;
  std::memcpy(c.gyro, s.gyro.data(), sizeof c.gyro);
  std::memcpy(c.accel, s.accel.data(), sizeof c.accel);
  return c;
}

// Feeds everything in time order (each scan once IMU covers its end); calls `on_result` per result.
template <typename PushImu, typename PushScan>
void Feed(const Input& in, PushImu push_imu, PushScan push_scan) {
  size_t next_scan = 0;
  for (const ImuSample& s : in.imu) {
    push_imu(s);
    while (next_scan < in.scans.size() && in.scans[next_scan].end_time <= s.t) push_scan(in.scans[next_scan++]);
  }
}

constexpr unsigned char kUntouched = 0xAB;  // fill of the caller's struct before each pop

// `result_size`: what the caller puts in result->size (an older caller's smaller struct).
std::vector<sextant_odometry_result> RunThroughC(sextant_odometry* odo, std::vector<size_t>* deskewed = nullptr,
                                                 size_t result_size = sizeof(sextant_odometry_result)) {
  std::vector<sextant_odometry_result> results;
  auto pop = [&] {
    for (;;) {
      sextant_odometry_result r;
      std::memset(static_cast<void*>(&r), kUntouched, sizeof r);
      r.size = result_size;
      int has = 0;
      EXPECT_EQ(sextant_odometry_pop_result(odo, &r, &has), SEXTANT_OK);
      if (has == 0) return;
      const sextant_point* points = nullptr;
      size_t count = 0;
      EXPECT_EQ(sextant_odometry_deskewed_points(odo, &points, &count), SEXTANT_OK);
      EXPECT_EQ(count, r.deskewed_count);
      if (deskewed != nullptr) deskewed->push_back(count);
      results.push_back(r);
    }
  };
  Feed(
      SyntheticInput(),
      [&](const ImuSample& s) {
        const sextant_imu_sample c = ToC(s);
        EXPECT_EQ(sextant_odometry_push_imu(odo, &c), SEXTANT_OK) << LastError();
      },
      [&](const Scan& s) {
        sextant_scan* scan = nullptr;
        ASSERT_EQ(sextant_scan_create(s.start_time, s.end_time, s.sequence,
                                      reinterpret_cast<const sextant_point*>(s.points.data()), s.points.size(), &scan),
                  SEXTANT_OK);
        ScanPtr owned(scan);
        EXPECT_EQ(sextant_odometry_push_scan(odo, scan), SEXTANT_OK) << LastError();
        pop();
      });
  pop();
  return results;
}

TEST(CApiOdometry, SameBitsAsTheCxxEngine) {
  ConfigPtr config = FastConfig();
  sextant_odometry* raw = nullptr;
  ASSERT_EQ(sextant_odometry_create(config.get(), &raw), SEXTANT_OK) << LastError();
  OdometryPtr odo(raw);
  std::vector<size_t> deskewed;
  const std::vector<sextant_odometry_result> c = RunThroughC(odo.get(), &deskewed);

  OdometryConfig cxx_config;
  cxx_config.filter_size_surf = 0.3;
  cxx_config.filter_size_map = 0.3;
  auto engine = Odometry::Create(cxx_config, Logger::Silent());
  ASSERT_TRUE(engine);
  std::vector<ScanResult> cxx;
  Feed(
      SyntheticInput(), [&](const ImuSample& s) { ASSERT_TRUE((*engine)->AddImu(s).ok()); },
      [&](const Scan& s) {
        ASSERT_TRUE((*engine)->AddScan(s).ok());
        for (ScanResult r; (*engine)->PopResult(&r);) cxx.push_back(r);
      });
  for (ScanResult r; (*engine)->PopResult(&r);) cxx.push_back(r);

  ASSERT_GE(c.size(), 5u);
  ASSERT_EQ(c.size(), cxx.size());
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i].sequence, cxx[i].sequence);
    EXPECT_EQ(c[i].pose.t_ns, cxx[i].state.pose.t);
    EXPECT_EQ(c[i].pose.position[0], cxx[i].state.pose.position.x) << i;
    EXPECT_EQ(c[i].pose.position[1], cxx[i].state.pose.position.y) << i;
    EXPECT_EQ(c[i].pose.rotation_wxyz[0], cxx[i].state.pose.rotation.w) << i;
    EXPECT_EQ(c[i].velocity[2], cxx[i].state.velocity.z) << i;
    EXPECT_EQ(std::memcmp(c[i].covariance, cxx[i].state.covariance.data(), sizeof c[i].covariance), 0) << i;
    EXPECT_EQ(c[i].matches, cxx[i].matches);
    EXPECT_EQ(c[i].points_used, cxx[i].points_used);
    EXPECT_EQ(c[i].converged, cxx[i].converged ? 1 : 0);
    EXPECT_EQ(c[i].first_scan, cxx[i].first_scan ? 1 : 0);
    EXPECT_EQ(c[i].map_points, cxx[i].map_points);
    EXPECT_EQ(c[i].map_bytes, cxx[i].map_bytes) << i;
    EXPECT_GT(c[i].map_bytes, 0u) << i;
    EXPECT_EQ(c[i].information_eigenvalues[0], cxx[i].information_eigenvalues[0]);
    EXPECT_EQ(deskewed[i], cxx[i].deskewed.size());
  }
  // And the engine really tracked the motion (the run is not trivially equal by both failing).
  const Pose truth = TruePose(Trajectory{}, c.back().pose.t_ns);
  EXPECT_NEAR(c.back().pose.position[0], truth.position.x, 0.1);
  EXPECT_NEAR(c.back().pose.position[1], truth.position.y, 0.1);

  int initialized = 0;
  const char* reason = nullptr;
  ASSERT_EQ(sextant_odometry_initialized(odo.get(), &initialized, &reason), SEXTANT_OK);
  EXPECT_EQ(initialized, 1);
  EXPECT_STREQ(reason, "");
  sextant_pose pose{};
  ASSERT_EQ(sextant_odometry_imu_pose(odo.get(), &pose), SEXTANT_OK);
  EXPECT_EQ(pose.t_ns, SyntheticInput().imu.back().t);
  sextant_odometry_counters counters{};
  counters.size = sizeof counters;
  ASSERT_EQ(sextant_odometry_get_counters(odo.get(), &counters), SEXTANT_OK);
  EXPECT_EQ(counters.imu_samples, SyntheticInput().imu.size());
  EXPECT_EQ(counters.scans, c.size());
  EXPECT_EQ(counters.scans + counters.scans_before_init, SyntheticInput().scans.size());
}

// The robustness methods on, so that every health field carries something.
ConfigPtr RobustConfig() {
  ConfigPtr c = FastConfig();
  for (const char* key : {"adaptive_voxel", "range_image_filter", "stability_weighting"}) {
    EXPECT_EQ(sextant_config_set(c.get(), key, "true"), SEXTANT_OK) << key;
  }
  EXPECT_EQ(sextant_config_set(c.get(), "adaptive_voxel_target", "3000"), SEXTANT_OK);
  return c;
}

OdometryConfig RobustCxxConfig() {
  OdometryConfig c;
  c.filter_size_surf = 0.3;
  c.filter_size_map = 0.3;
  c.adaptive_voxel = true;
  c.range_image_filter = true;
  c.stability_weighting = true;
  c.adaptive_voxel_target = 3000;
  return c;
}

void ExpectAxes(const double* c, const std::array<Vec3, 3>& cxx, size_t scan) {
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(c[3 * i], cxx[i].x) << scan;
    EXPECT_EQ(c[3 * i + 1], cxx[i].y) << scan;
    EXPECT_EQ(c[3 * i + 2], cxx[i].z) << scan;
  }
}

void ExpectSameHealth(const sextant_odometry_result& c, const ScanResult& cxx, size_t i) {
  EXPECT_EQ(c.residual_rms, cxx.residual_rms) << i;
  EXPECT_EQ(c.information_condition, cxx.information_condition) << i;
  EXPECT_EQ(c.diverged, cxx.diverged ? 1 : 0) << i;
  EXPECT_EQ(c.rejected, cxx.rejected ? 1 : 0) << i;
  EXPECT_STREQ(c.divergence_reason, cxx.divergence_reason.c_str()) << i;
  EXPECT_EQ(c.voxel_leaf, cxx.voxel_leaf) << i;
  EXPECT_EQ(c.points_noise, cxx.points_noise) << i;
  EXPECT_EQ(c.points_ground, cxx.points_ground) << i;
  EXPECT_EQ(c.segmentation_skipped, cxx.segmentation_skipped ? 1 : 0) << i;
  EXPECT_EQ(c.stable_matches, cxx.stable_matches) << i;
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(c.position_eigenvalues[k], cxx.position_eigenvalues[k]) << i;
    EXPECT_EQ(c.rotation_eigenvalues[k], cxx.rotation_eigenvalues[k]) << i;
  }
  ExpectAxes(c.position_axes, cxx.position_axes, i);
  ExpectAxes(c.rotation_axes, cxx.rotation_axes, i);
  EXPECT_EQ(c.degenerate_position, cxx.degenerate_position) << i;
  EXPECT_EQ(c.degenerate_rotation, cxx.degenerate_rotation) << i;
}

TEST(CApiOdometry, HealthFieldsAreTheEngines) {
  ConfigPtr config = RobustConfig();
  sextant_odometry* raw = nullptr;
  ASSERT_EQ(sextant_odometry_create(config.get(), &raw), SEXTANT_OK) << LastError();
  OdometryPtr odo(raw);
  const std::vector<sextant_odometry_result> c = RunThroughC(odo.get());

  auto engine = Odometry::Create(RobustCxxConfig(), Logger::Silent());
  ASSERT_TRUE(engine);
  std::vector<ScanResult> cxx;
  Feed(
      SyntheticInput(), [&](const ImuSample& s) { ASSERT_TRUE((*engine)->AddImu(s).ok()); },
      [&](const Scan& s) {
        ASSERT_TRUE((*engine)->AddScan(s).ok());
        for (ScanResult r; (*engine)->PopResult(&r);) cxx.push_back(r);
      });
  for (ScanResult r; (*engine)->PopResult(&r);) cxx.push_back(r);
  ASSERT_GE(c.size(), 5u);
  ASSERT_EQ(c.size(), cxx.size());
  bool leaf_moved = false;
  bool constrained = false;
  for (size_t i = 0; i < c.size(); ++i) {
    ExpectSameHealth(c[i], cxx[i], i);
    EXPECT_GT(c[i].voxel_leaf, 0.0) << i;
    EXPECT_GE(c[i].processing_ns, 0) << i;
    leaf_moved = leaf_moved || c[i].voxel_leaf != 0.3;
    constrained = constrained || c[i].position_eigenvalues[2] > 0.0;
  }
  EXPECT_TRUE(leaf_moved) << "adaptive_voxel never moved the leaf: the test would not see a wrong field";
  EXPECT_TRUE(constrained) << "no scan had position information";

  sextant_odometry_counters counters;
  std::memset(static_cast<void*>(&counters), kUntouched, sizeof counters);
  counters.size = sizeof counters;
  ASSERT_EQ(sextant_odometry_get_counters(odo.get(), &counters), SEXTANT_OK);
  const OdometryCounters k = (*engine)->counters();
  EXPECT_EQ(counters.imu_nonfinite, k.imu_nonfinite);
  EXPECT_EQ(counters.imu_ignored, k.imu_ignored);
  EXPECT_EQ(counters.imu_gaps, k.imu_gaps);
  EXPECT_EQ(counters.scans_clock_mismatch, k.scans_clock_mismatch);
  EXPECT_EQ(counters.scans_rejected, k.scans_rejected);
  EXPECT_EQ(counters.divergences, k.divergences);
  EXPECT_EQ(counters.reinitializations, k.reinitializations);
  EXPECT_EQ(counters.scans_degenerate, k.scans_degenerate);
  EXPECT_EQ(counters.scans_segmentation_skipped, k.scans_segmentation_skipped);
  EXPECT_EQ(counters.points_noise, k.points_noise);
  EXPECT_EQ(counters.points_map_skipped, k.points_map_skipped);
  EXPECT_GT(counters.points_map_skipped, 0u) << "the test would not see a wrong field";
}

// A caller built against the first release passes its smaller struct: accepted, filled up to its
// size with the same values a current caller gets, and not one byte beyond.
TEST(CApiOdometry, FirstReleaseSizedStructsAreFilledOnlyAsFarAsTheirSize) {
  static_assert(SEXTANT_ODOMETRY_RESULT_V1_SIZE < sizeof(sextant_odometry_result));
  ConfigPtr config = RobustConfig();
  sextant_odometry* raw = nullptr;
  ASSERT_EQ(sextant_odometry_create(config.get(), &raw), SEXTANT_OK);
  OdometryPtr full_odo(raw);
  ASSERT_EQ(sextant_odometry_create(config.get(), &raw), SEXTANT_OK);
  OdometryPtr old_odo(raw);
  const std::vector<sextant_odometry_result> full = RunThroughC(full_odo.get());
  const std::vector<sextant_odometry_result> old = RunThroughC(old_odo.get(), nullptr, SEXTANT_ODOMETRY_RESULT_V1_SIZE);
  ASSERT_GE(full.size(), 5u);
  ASSERT_EQ(old.size(), full.size());
  const size_t head = offsetof(sextant_odometry_result, sequence);
  for (size_t i = 0; i < full.size(); ++i) {
    EXPECT_EQ(old[i].size, SEXTANT_ODOMETRY_RESULT_V1_SIZE);
    const auto* o = reinterpret_cast<const unsigned char*>(&old[i]);
    const auto* f = reinterpret_cast<const unsigned char*>(&full[i]);
    EXPECT_EQ(std::memcmp(o + head, f + head, SEXTANT_ODOMETRY_RESULT_V1_SIZE - head), 0) << i;
    size_t touched = 0;
    for (size_t b = SEXTANT_ODOMETRY_RESULT_V1_SIZE; b < sizeof(sextant_odometry_result); ++b) {
      touched += o[b] != kUntouched ? 1 : 0;
    }
    EXPECT_EQ(touched, 0u) << "bytes written past an old caller's struct, scan " << i;
  }
  // One byte short of the first release is refused.
  sextant_odometry_result r{};
  r.size = SEXTANT_ODOMETRY_RESULT_V1_SIZE - 1;
  int has = 1;
  EXPECT_EQ(sextant_odometry_pop_result(full_odo.get(), &r, &has), SEXTANT_INVALID_ARGUMENT);

  sextant_odometry_counters counters;
  std::memset(static_cast<void*>(&counters), kUntouched, sizeof counters);
  counters.size = SEXTANT_ODOMETRY_COUNTERS_V1_SIZE;
  ASSERT_EQ(sextant_odometry_get_counters(old_odo.get(), &counters), SEXTANT_OK) << LastError();
  EXPECT_EQ(counters.scans, full.size());
  const auto* bytes = reinterpret_cast<const unsigned char*>(&counters);
  for (size_t b = SEXTANT_ODOMETRY_COUNTERS_V1_SIZE; b < sizeof counters; ++b) EXPECT_EQ(bytes[b], kUntouched) << b;
  counters.size = SEXTANT_ODOMETRY_COUNTERS_V1_SIZE - 1;
  EXPECT_EQ(sextant_odometry_get_counters(old_odo.get(), &counters), SEXTANT_INVALID_ARGUMENT);
}

TEST(CApiOdometry, MapExportIsTheEngineMapWithASizeQuery) {
  ConfigPtr config = FastConfig();
  sextant_odometry* raw = nullptr;
  ASSERT_EQ(sextant_odometry_create(config.get(), &raw), SEXTANT_OK) << LastError();
  OdometryPtr odo(raw);
  size_t count = 99;
  ASSERT_EQ(sextant_odometry_map_points(odo.get(), nullptr, 0, &count), SEXTANT_OK) << LastError();
  EXPECT_EQ(count, 0u);  // no scan yet

  const std::vector<sextant_odometry_result> c = RunThroughC(odo.get());
  ASSERT_FALSE(c.empty());
  ASSERT_EQ(sextant_odometry_map_points(odo.get(), nullptr, 0, &count), SEXTANT_OK) << LastError();
  EXPECT_GE(count, c.back().map_points);  // map_points: the map before the last scan's insert
  ASSERT_GT(count, 100u);

  // Too small: refused, the count still set, the buffer untouched.
  std::vector<float> small(3 * (count - 1), -7.0F);
  size_t again = 0;
  EXPECT_EQ(sextant_odometry_map_points(odo.get(), small.data(), count - 1, &again), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(again, count);
  EXPECT_NE(std::string(sextant_last_error_message()).find("capacity"), std::string::npos);
  EXPECT_EQ(small.front(), -7.0F);

  std::vector<float> xyz(3 * count + 3, -7.0F);
  ASSERT_EQ(sextant_odometry_map_points(odo.get(), xyz.data(), count + 1, &again), SEXTANT_OK) << LastError();
  EXPECT_EQ(again, count);
  EXPECT_EQ(xyz.back(), -7.0F);  // nothing written past the points

  // The very points of the C++ engine fed the same input, in the same order.
  OdometryConfig cxx_config;
  cxx_config.filter_size_surf = 0.3;
  cxx_config.filter_size_map = 0.3;
  auto engine = Odometry::Create(cxx_config, Logger::Silent());
  ASSERT_TRUE(engine);
  Feed(
      SyntheticInput(), [&](const ImuSample& s) { ASSERT_TRUE((*engine)->AddImu(s).ok()); },
      [&](const Scan& s) {
        ASSERT_TRUE((*engine)->AddScan(s).ok());
        for (ScanResult r; (*engine)->PopResult(&r);) {
        }
      });
  std::vector<float> cxx;
  (*engine)->MapPoints(&cxx);
  ASSERT_EQ(cxx.size(), 3 * count);
  EXPECT_EQ(std::memcmp(cxx.data(), xyz.data(), cxx.size() * sizeof(float)), 0);

  EXPECT_EQ(sextant_odometry_map_points(nullptr, nullptr, 0, &count), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_map_points(odo.get(), nullptr, 0, nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_map_points(odo.get(), nullptr, 5, &count), SEXTANT_INVALID_ARGUMENT);
}

struct LogCapture {
  std::vector<std::string> messages;
  std::vector<sextant_log_level> levels;
};

void CaptureLog(void* user_data, sextant_log_level level, const char* message) {
  auto* capture = static_cast<LogCapture*>(user_data);
  capture->messages.emplace_back(message);
  capture->levels.push_back(level);
}

void ThrowingLog(void* user_data, sextant_log_level, const char*) {
  ++*static_cast<int*>(user_data);
  throw std::runtime_error("a C++ caller's callback threw");
}

// Feeds the still part only: static initialization logs one info line.
void FeedStill(sextant_odometry* odo) {
  for (const ImuSample& s : SyntheticInput().imu) {
    if (s.t > 1'400'000'000) break;
    const sextant_imu_sample c = ToC(s);
    ASSERT_EQ(sextant_odometry_push_imu(odo, &c), SEXTANT_OK) << LastError();
  }
}

TEST(CApiOdometry, LogCallbackReceivesEngineMessagesOnTheCallingThread) {
  ConfigPtr config = FastConfig();
  LogCapture capture;
  ASSERT_EQ(sextant_config_set_log_callback(config.get(), SEXTANT_LOG_INFO, CaptureLog, &capture), SEXTANT_OK);
  sextant_odometry* raw = nullptr;
  ASSERT_EQ(sextant_odometry_create(config.get(), &raw), SEXTANT_OK);
  OdometryPtr odo(raw);
  FeedStill(odo.get());
  ASSERT_EQ(capture.messages.size(), 1u);
  EXPECT_NE(capture.messages[0].find("static initialization done"), std::string::npos) << capture.messages[0];
  EXPECT_EQ(capture.levels[0], SEXTANT_LOG_INFO);

  // Above the level: nothing arrives.
  LogCapture quiet;
  ASSERT_EQ(sextant_config_set_log_callback(config.get(), SEXTANT_LOG_WARN, CaptureLog, &quiet), SEXTANT_OK);
  ASSERT_EQ(sextant_odometry_create(config.get(), &raw), SEXTANT_OK);
  OdometryPtr second(raw);
  FeedStill(second.get());
  EXPECT_TRUE(quiet.messages.empty());
}

// A C++ caller whose callback throws: the exception stops in the log trampoline, the push
// succeeds and the engine carries on (initialized), instead of unwinding through C frames.
TEST(CApiOdometry, ThrowingLogCallbackNeverEscapes) {
  ConfigPtr config = FastConfig();
  int calls = 0;
  ASSERT_EQ(sextant_config_set_log_callback(config.get(), SEXTANT_LOG_TRACE, ThrowingLog, &calls), SEXTANT_OK);
  sextant_odometry* raw = nullptr;
  ASSERT_EQ(sextant_odometry_create(config.get(), &raw), SEXTANT_OK);
  OdometryPtr odo(raw);
  FeedStill(odo.get());
  EXPECT_GE(calls, 1);
  int initialized = 0;
  ASSERT_EQ(sextant_odometry_initialized(odo.get(), &initialized, nullptr), SEXTANT_OK);
  EXPECT_EQ(initialized, 1);
}

TEST(CApiOdometry, ErrorsAreNamedAndCounted) {
  sextant_config* c = nullptr;
  ASSERT_EQ(sextant_config_create(&c), SEXTANT_OK);
  ConfigPtr config(c);
  ASSERT_EQ(sextant_config_set(c, "max_iteration", "0"), SEXTANT_OK);  // parses, but invalid
  sextant_odometry* raw = reinterpret_cast<sextant_odometry*>(1);
  EXPECT_EQ(sextant_odometry_create(c, &raw), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(raw, nullptr);
  EXPECT_NE(LastError().find("max_iteration"), std::string::npos) << LastError();

  ASSERT_EQ(sextant_odometry_create(nullptr, &raw), SEXTANT_OK);  // defaults
  OdometryPtr odo(raw);
  sextant_pose pose{};
  EXPECT_EQ(sextant_odometry_imu_pose(odo.get(), &pose), SEXTANT_NOT_FOUND);
  int initialized = 1;
  const char* reason = nullptr;
  ASSERT_EQ(sextant_odometry_initialized(odo.get(), &initialized, &reason), SEXTANT_OK);
  EXPECT_EQ(initialized, 0);
  ASSERT_NE(reason, nullptr);
  sextant_imu_sample s{};
  s.t_ns = 1000;
  s.accel[2] = 9.8;
  ASSERT_EQ(sextant_odometry_push_imu(odo.get(), &s), SEXTANT_OK);
  s.t_ns = 500;
  EXPECT_EQ(sextant_odometry_push_imu(odo.get(), &s), SEXTANT_INVALID_ARGUMENT);
  EXPECT_FALSE(LastError().empty());
  sextant_odometry_counters counters{};
  counters.size = sizeof counters;
  ASSERT_EQ(sextant_odometry_get_counters(odo.get(), &counters), SEXTANT_OK);
  EXPECT_EQ(counters.imu_out_of_order, 1u);
  EXPECT_EQ(counters.imu_samples, 1u);

  sextant_odometry_result r{};
  int has = 1;
  EXPECT_EQ(sextant_odometry_pop_result(odo.get(), &r, &has), SEXTANT_INVALID_ARGUMENT);  // size unset
  EXPECT_EQ(has, 0);
  r.size = sizeof r;
  ASSERT_EQ(sextant_odometry_pop_result(odo.get(), &r, &has), SEXTANT_OK);
  EXPECT_EQ(has, 0);
  const sextant_point* points = nullptr;
  size_t count = 1;
  ASSERT_EQ(sextant_odometry_deskewed_points(odo.get(), &points, &count), SEXTANT_OK);
  EXPECT_EQ(count, 0u);

  EXPECT_EQ(sextant_odometry_create(nullptr, nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_push_imu(nullptr, &s), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_push_imu(odo.get(), nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_push_scan(nullptr, nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_push_scan(odo.get(), nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_pop_result(nullptr, &r, &has), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_pop_result(odo.get(), nullptr, &has), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_pop_result(odo.get(), &r, nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_deskewed_points(nullptr, &points, &count), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_deskewed_points(odo.get(), nullptr, &count), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_imu_pose(nullptr, &pose), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_imu_pose(odo.get(), nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_initialized(nullptr, &initialized, nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_initialized(odo.get(), nullptr, nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_odometry_get_counters(nullptr, &counters), SEXTANT_INVALID_ARGUMENT);
  counters.size = 3;
  EXPECT_EQ(sextant_odometry_get_counters(odo.get(), &counters), SEXTANT_INVALID_ARGUMENT);
  sextant_odometry_destroy(nullptr);
}

}  // namespace
}  // namespace sextant::testing
