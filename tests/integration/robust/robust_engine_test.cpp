// Issue #11's methods inside the engine on the synthetic room (16-ring LiDAR, exact IMU): each
// option changes what the per-scan health reports, the room stays well constrained, the
// estimate stays accurate, and results do not depend on the thread count.
#include <gtest/gtest.h>

#include <cstring>
#include <utility>

#include "../odometry/engine_runner.hpp"

namespace sextant::testing {
namespace {

OdometryConfig AllMethods() {
  OdometryConfig c = RoomConfig();
  c.adaptive_voxel = true;
  c.adaptive_voxel_target = 1500;
  c.range_image_filter = true;
  c.stability_weighting = true;
  c.degeneracy_remap = true;
  c.ground_weight = 2.0;
  return c;
}

TEST(RobustEngine, HealthShowsWhatEachMethodDid) {
  const RoomSequence room = RoomUntil(4.0);
  const RunOutput out = RunEngine(AllMethods(), room.imu, room.scans);
  ASSERT_GT(out.results.size(), 10U);
  EXPECT_TRUE(out.all_finite);
  EXPECT_EQ(out.counters.divergences, 0U);
  EXPECT_EQ(out.counters.scans_segmentation_skipped, 0U);  // 16 rings: segmented
  const ScanResult& first = out.results.front();
  const ScanResult& last = out.results.back();
  EXPECT_FLOAT_EQ(static_cast<float>(first.voxel_leaf), 0.3F);  // starts at filter_size_surf
  EXPECT_NE(last.voxel_leaf, first.voxel_leaf) << "the adaptive leaf moves toward the target count";
  std::uint64_t ground = 0, stable = 0, matches = 0, degenerate = 0;
  for (const ScanResult& r : out.results) {
    ground += r.points_ground;
    stable += r.stable_matches;
    matches += r.matches;
    if (!r.first_scan && r.degenerate_position + r.degenerate_rotation > 0) ++degenerate;
    EXPECT_LE(r.stable_matches, r.matches);
  }
  EXPECT_GT(ground, 0U);
  EXPECT_GT(stable, matches / 2) << "a room of planes: most neighbourhoods are stable";
  EXPECT_EQ(degenerate, 0U) << "a closed room constrains every direction";
  // The reported axes are unit vectors in ascending eigenvalue order.
  const ScanResult& r = out.results[out.results.size() / 2];
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = r.position_axes[static_cast<std::size_t>(i)];
    EXPECT_NEAR(a.x * a.x + a.y * a.y + a.z * a.z, 1.0, 1e-9);
  }
  EXPECT_LE(r.position_eigenvalues[0], r.position_eigenvalues[2]);
  EXPECT_LT(Ape(out, room.trajectory).ape_trans.rmse, 0.1);
}

TEST(RobustEngine, MethodsOffLeaveTheirFieldsEmpty) {
  const RoomSequence room = RoomUntil(3.0);
  OdometryConfig off = RoomConfig();
  off.adaptive_voxel = false;
  off.range_image_filter = false;
  off.stability_weighting = false;
  off.degeneracy_remap = false;
  const RunOutput out = RunEngine(off, room.imu, room.scans);
  ASSERT_FALSE(out.results.empty());
  for (const ScanResult& r : out.results) {
    EXPECT_DOUBLE_EQ(r.voxel_leaf, 0.3);
    EXPECT_EQ(r.points_noise + r.points_ground + r.stable_matches, 0U);
  }
}

// The range-image segmentation sees the scan before point_filter_num: with every third point
// per ring the image would have two empty columns in three, clusters would fall apart and real
// surfaces would be dropped as "small clusters". The room has no dust, so what the filter drops
// must not grow with the decimation, and the decimation must still thin what reaches the map.
TEST(RobustEngine, RangeImageFilterSeesTheScanBeforeDecimation) {
  const RoomSequence room = RoomUntil(3.0);
  auto noise_and_used = [&](int point_filter_num) {
    OdometryConfig c = RoomConfig();
    c.range_image_filter = true;
    c.point_filter_num = point_filter_num;
    const RunOutput out = RunEngine(c, room.imu, room.scans);
    std::uint64_t noise = 0, used = 0;
    for (const ScanResult& r : out.results) {
      noise += r.points_noise;
      used += r.points_used;
    }
    return std::make_pair(noise, used);
  };
  const auto [noise1, used1] = noise_and_used(1);
  const auto [noise3, used3] = noise_and_used(3);
  EXPECT_EQ(noise3, noise1) << "the segmentation must see the same, undecimated scan";
  EXPECT_LT(used3, used1) << "the decimation still applies after the segmentation";
}

// ground_weight labels ground without range_image_filter (nothing dropped) and changes the
// estimate (the ground rows' R changes), which stays accurate in the room.
TEST(RobustEngine, GroundWeightUsesTheGroundWithoutDroppingAnything) {
  const RoomSequence room = RoomUntil(3.0);
  OdometryConfig plain = RoomConfig();
  OdometryConfig weighted = RoomConfig();
  weighted.ground_weight = 5.0;
  const RunOutput a = RunEngine(plain, room.imu, room.scans);
  const RunOutput b = RunEngine(weighted, room.imu, room.scans);
  ASSERT_EQ(a.results.size(), b.results.size());
  std::uint64_t ground = 0;
  bool differs = false;
  for (std::size_t i = 0; i < b.results.size(); ++i) {
    EXPECT_EQ(a.results[i].points_ground, 0U);
    EXPECT_EQ(b.results[i].points_noise, 0U);
    ground += b.results[i].points_ground;
    differs = differs || std::memcmp(&a.results[i].state.pose, &b.results[i].state.pose, sizeof(Pose)) != 0;
  }
  // Until the estimates part (the first scan), the same points reach the matcher: nothing dropped.
  EXPECT_EQ(b.results.front().points_used, a.results.front().points_used);
  EXPECT_GT(ground, 0U);
  EXPECT_TRUE(differs) << "ground rows weigh more";
  EXPECT_LT(Ape(b, room.trajectory).ape_trans.rmse, 0.1);
}

TEST(RobustEngine, ThreadCountDoesNotChangeResults) {
  const RoomSequence room = RoomUntil(3.0);
  OdometryConfig one = AllMethods();
  OdometryConfig two = AllMethods();
  two.threads = 2;
  const RunOutput a = RunEngine(one, room.imu, room.scans);
  const RunOutput b = RunEngine(two, room.imu, room.scans);
  ASSERT_EQ(a.results.size(), b.results.size());
  for (std::size_t i = 0; i < a.results.size(); ++i) {
    EXPECT_EQ(std::memcmp(&a.results[i].state.pose, &b.results[i].state.pose, sizeof(Pose)), 0) << "scan " << i;
    EXPECT_EQ(a.results[i].stable_matches, b.results[i].stable_matches);
  }
}

TEST(RobustEngine, OptionsByNameAndValidation) {
  OdometryConfig c;
  EXPECT_TRUE(SetOdometryOption(&c, "stability_weighting", "true").ok());
  EXPECT_TRUE(c.stability_weighting);
  EXPECT_TRUE(SetOdometryOption(&c, "degeneracy_ratio", "0.05").ok());
  EXPECT_DOUBLE_EQ(c.degeneracy_ratio, 0.05);
  EXPECT_FALSE(SetOdometryOption(&c, "adaptive_voxel_target", "1.5").ok());
  c.degeneracy_ratio = 1.5;
  const Status bad = ValidateOdometryConfig(c);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("degeneracy_ratio"), std::string::npos);
}

}  // namespace
}  // namespace sextant::testing
