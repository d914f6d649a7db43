// The engine's preprocessing on its worker threads (estimator/scan_preprocessor): for 1, 2 and 4
// threads and any split of the scan, bit for bit the output of the serial composition it replaced
// (ring decimator over the whole scan, blind cut, DeskewSelected, VoxelDownsample).
#include "estimator/scan_preprocessor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "math/so3.hpp"
#include "preprocess/ring_decimator.hpp"
#include "preprocess/voxel_filter.hpp"

namespace sextant::estimator {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Uniform in [lo, hi) from the engine's raw bits (std distributions differ between libraries).
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + static_cast<double>(rng() >> 11) * 0x1.0p-53 * (hi - lo);
}

// A spinning LiDAR's sweep in firing order: `firings` × `lasers` points, ranges 0.2-60 m (some
// inside a 1 m blind zone), a few NaN and absurdly far returns, rings interleaved laser by laser.
Scan SpinningScan(std::mt19937_64& rng, int firings, int lasers) {
  Scan scan;
  scan.start_time = 5'000'000;
  for (int f = 0; f < firings; ++f) {
    const double azimuth = 2.0 * kPi * f / firings;
    for (int l = 0; l < lasers; ++l) {
      const double elevation = -0.5 + 0.7 * l / lasers;
      const double range = Uniform(rng, 0.0, 1.0) < 0.05 ? Uniform(rng, 0.2, 1.0) : Uniform(rng, 1.0, 60.0);
      Point p;
      p.x = static_cast<float>(range * std::cos(elevation) * std::cos(azimuth));
      p.y = static_cast<float>(range * std::cos(elevation) * std::sin(azimuth));
      p.z = static_cast<float>(range * std::sin(elevation));
      const double odd = Uniform(rng, 0.0, 1.0);
      if (odd < 0.002) p.x = std::numeric_limits<float>::quiet_NaN();
      if (odd > 0.998) p.y = 3e4F;
      p.ring = static_cast<std::uint16_t>(l);
      p.time_offset_ns = static_cast<std::uint32_t>(100'000'000LL * f / firings);
      scan.points.push_back(p);
    }
  }
  return scan;
}

// Knots every 5 ms over the sweep; fast turns (some steps of 0.1 rad and more take the deskew's
// sin/cos path) and acceleration.
std::vector<ImuKnot> Knots(double rate) {
  std::vector<ImuKnot> knots;
  for (int k = 0; k <= 21; ++k) {
    ImuKnot knot;
    knot.t = k * 5'000'000LL;
    knot.rotation = math::Exp(Eigen::Vector3d(0.01 * k, -0.02 * k, rate * 0.005 * k));
    knot.position = Eigen::Vector3d(0.05 * k, 0.01 * k, 0.0);
    knot.velocity = Eigen::Vector3d(10.0, 2.0, 0.1 * k);
    knot.accel_world = Eigen::Vector3d(0.3 * k, -1.0, 0.2);
    knot.omega = Eigen::Vector3d(0.3, -0.2, rate + 0.5 * k);
    knots.push_back(knot);
  }
  return knots;
}

NavState Extrinsic() {
  NavState state;
  state.extrinsic_rotation = math::Exp(Eigen::Vector3d(0.02, -0.03, 0.4));
  state.extrinsic_translation = Eigen::Vector3d(0.1, -0.05, 0.2);
  return state;
}

// What the engine's Preprocess computed before it ran on threads, step by step on one thread.
PreprocessedScan SerialReference(const Scan& scan, TimeNs start, TimeNs end, const std::vector<ImuKnot>& knots,
                                 const NavState& state, const ScanPreprocessOptions& o) {
  preprocess::RingDecimator decimator(o.point_filter_num);
  decimator.StartScan();
  PreprocessedScan ref;
  std::vector<std::uint32_t> kept;
  for (std::uint32_t i = 0; i < scan.points.size(); ++i) {
    const Point& p = scan.points[i];
    const bool skip = !decimator.Keep(p.ring);
    const double r2 = static_cast<double>(p.x) * p.x + static_cast<double>(p.y) * p.y + static_cast<double>(p.z) * p.z;
    if (!(r2 >= o.blind * o.blind) || !(r2 <= o.max_range * o.max_range)) {
      ++ref.blind;
      continue;
    }
    if (!skip) kept.push_back(i);
  }
  std::vector<Eigen::Vector3f> deskewed;
  DeskewSelected(scan.points, kept, start, end, knots, state, &deskewed);
  for (std::uint32_t v : preprocess::VoxelDownsample(deskewed, o.voxel_leaf)) {
    ref.points.push_back(deskewed[v]);
    ref.source.push_back(kept[v]);
  }
  return ref;
}

// Same bits (not just ==: -0 and +0 would compare equal).
void ExpectSameBits(const PreprocessedScan& got, const PreprocessedScan& want, const std::string& what) {
  ASSERT_EQ(got.points.size(), want.points.size()) << what;
  EXPECT_EQ(got.source, want.source) << what;
  EXPECT_EQ(got.blind, want.blind) << what;
  for (std::size_t i = 0; i < got.points.size(); ++i) {
    ASSERT_EQ(std::memcmp(got.points[i].data(), want.points[i].data(), sizeof(float) * 3), 0) << what << ", point " << i;
  }
}

ScanPreprocessOptions Options(std::uint32_t every, float leaf, std::size_t min_points) {
  ScanPreprocessOptions o;
  o.blind = 1.0;
  o.point_filter_num = every;
  o.voxel_leaf = leaf;
  o.min_points_per_thread = min_points;
  return o;
}

TEST(ScanPreprocessor, AnyThreadCountGivesTheSerialResultBitForBit) {
  std::mt19937_64 rng(7);
  const Scan scan = SpinningScan(rng, 700, 32);  // 22 400 points
  const std::vector<ImuKnot> knots = Knots(25.0);
  const NavState state = Extrinsic();
  const TimeNs start = scan.start_time + 1'000'000;  // a LiDAR-IMU offset
  const TimeNs end = 105'000'000;
  for (std::uint32_t every : {1U, 3U, 4U}) {
    for (float leaf : {0.5F, 0.0F}) {
      const ScanPreprocessOptions o = Options(every, leaf, 1000);
      const PreprocessedScan want = SerialReference(scan, start, end, knots, state, o);
      ASSERT_GT(want.blind, 0U);  // the cut has something to cut
      ASSERT_GT(want.points.size(), 1000U);
      if (leaf > 0.0F) {
        ASSERT_LT(want.points.size(), (scan.points.size() - want.blind) / every);  // voxels merge points
      }
      for (std::size_t threads : {1U, 2U, 3U, 4U}) {
        WorkerPool pool(threads);
        ScanPreprocessor preprocessor(o, &pool);
        PreprocessedScan got;
        preprocessor.Run(scan, start, end, knots, state, &got);
        ExpectSameBits(got, want, "every " + std::to_string(every) + " leaf " + std::to_string(leaf) + ", " +
                                      std::to_string(threads) + " threads");
      }
    }
  }
}

// Splits that cut rings' strides and knots anywhere: tiny parts, parts with no kept point, scans
// smaller than the thread count, an empty scan, no knots; one preprocessor reused for all.
TEST(ScanPreprocessor, OddSplitsAndSizesReuseTheBuffers) {
  std::mt19937_64 rng(11);
  const NavState state = Extrinsic();
  const std::vector<ImuKnot> knots = Knots(3.0);
  WorkerPool pool(4);
  for (std::size_t min_points : {1U, 7U, 333U}) {
    const ScanPreprocessOptions o = Options(3, 0.3F, min_points);
    ScanPreprocessor preprocessor(o, &pool);
    ScanPreprocessor alone(o, nullptr);
    for (int firings : {200, 0, 1, 50, 3, 400}) {
      const Scan scan = SpinningScan(rng, firings, 5);
      for (bool with_knots : {true, false}) {
        const std::vector<ImuKnot> k = with_knots ? knots : std::vector<ImuKnot>();
        const PreprocessedScan want = SerialReference(scan, scan.start_time, 105'000'000, k, state, o);
        PreprocessedScan got;
        preprocessor.Run(scan, scan.start_time, 105'000'000, k, state, &got);
        const std::string what = std::to_string(firings) + " firings, min " + std::to_string(min_points);
        ExpectSameBits(got, want, what);
        alone.Run(scan, scan.start_time, 105'000'000, k, state, &got);
        ExpectSameBits(got, want, what + ", no pool");
      }
    }
  }
}

// A Livox-like scan: few rings, many points per voxel (the winners are a small share), points
// of one shot sharing a time.
TEST(ScanPreprocessor, DenseScanWithSharedTimes) {
  std::mt19937_64 rng(3);
  Scan scan;
  for (std::uint32_t i = 0; i < 24000; ++i) {
    Point p;
    p.x = static_cast<float>(Uniform(rng, 2.0, 4.0));
    p.y = static_cast<float>(Uniform(rng, -1.0, 1.0));
    p.z = static_cast<float>(Uniform(rng, 0.0, 1.0));
    p.ring = static_cast<std::uint16_t>(i % 6);
    p.time_offset_ns = (i / 6) * 25'000U;
    scan.points.push_back(p);
  }
  const ScanPreprocessOptions o = Options(3, 0.5F, 2048);
  const NavState state = Extrinsic();
  const std::vector<ImuKnot> knots = Knots(2.0);
  const PreprocessedScan want = SerialReference(scan, 0, 100'000'000, knots, state, o);
  ASSERT_LT(want.points.size() * 16, scan.points.size());
  for (std::size_t threads : {1U, 2U, 4U}) {
    WorkerPool pool(threads);
    ScanPreprocessor preprocessor(o, &pool);
    PreprocessedScan got;
    for (int repeat = 0; repeat < 2; ++repeat) {
      preprocessor.Run(scan, 0, 100'000'000, knots, state, &got);
      ExpectSameBits(got, want, std::to_string(threads) + " threads, run " + std::to_string(repeat));
    }
  }
}

}  // namespace
}  // namespace sextant::estimator
