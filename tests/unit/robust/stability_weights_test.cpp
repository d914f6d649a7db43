// Stability-weighted residuals: the window W(r), the plane stability test and the weights.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <vector>

#include "estimator/stability_weights.hpp"

namespace sextant::estimator {
namespace {

TEST(StabilityWeights, WindowGrowsWithRangeFromMinToMax) {
  const StabilityOptions o;
  EXPECT_EQ(StabilityWindow(0.0, o), 5U);
  EXPECT_EQ(StabilityWindow(5.0, o), 10U);    // r = κ: halfway
  EXPECT_EQ(StabilityWindow(1000.0, o), 15U);  // 5 + 10·1000/1005 = 14.95 → 15
  EXPECT_EQ(StabilityWindow(-1.0, o), 5U);
  EXPECT_LE(StabilityWindow(2.0, o), StabilityWindow(20.0, o));
}

TEST(StabilityWeights, PlaneIsStableLineAndBlobAreNot) {
  std::vector<Eigen::Vector3d> plane, line, blob;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) plane.emplace_back(0.1 * i, 0.1 * j, 0.001 * ((i + j) % 2));
    line.emplace_back(0.1 * i, 0.0, 0.0);
  }
  for (int i = 0; i < 8; ++i) blob.emplace_back(0.1 * (i & 1), 0.1 * ((i >> 1) & 1), 0.1 * ((i >> 2) & 1));
  EXPECT_TRUE(IsStablePlane(plane, 6.0));
  EXPECT_FALSE(IsStablePlane(line, 6.0));  // λ₂ = 0: not a plane
  EXPECT_FALSE(IsStablePlane(blob, 6.0));  // a cube's corners: λ₂ = λ₃
  EXPECT_FALSE(IsStablePlane({plane[0], plane[1]}, 6.0));
  // A thick slab passes at a lax ratio and fails at the paper's 6.
  std::vector<Eigen::Vector3d> slab;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) slab.emplace_back(0.1 * i, 0.1 * j, 0.1 * ((i + j) % 2));
  }
  EXPECT_TRUE(IsStablePlane(slab, 2.0));
  EXPECT_FALSE(IsStablePlane(slab, 6.0));
}

TEST(StabilityWeights, WeightsFollowTheStableShare) {
  const StabilityWeights w = ComputeStabilityWeights(80, 100, 0.01);
  EXPECT_NEAR(w.stable, 0.8, 1e-6);
  EXPECT_NEAR(w.unstable, 0.2, 1e-6);
  const StabilityWeights all = ComputeStabilityWeights(100, 100, 0.01);
  EXPECT_NEAR(all.stable, 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(all.unstable, 0.01);  // floored: R stays finite
  const StabilityWeights none = ComputeStabilityWeights(0, 0, 0.01);
  EXPECT_DOUBLE_EQ(none.stable, 0.01);
  EXPECT_DOUBLE_EQ(none.unstable, 1.0);
}

}  // namespace
}  // namespace sextant::estimator
