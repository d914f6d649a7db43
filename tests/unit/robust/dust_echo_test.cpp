// The simulator's airborne dust: the share of beams returning from a particle follows
// Beer-Lambert (1 − e^{−μ·min(surface, dust_max_range)}), particles are nearer than the surface,
// and clear air draws nothing extra (existing sequences keep their bytes).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/lidar_echo.hpp"

namespace sextant::sim {
namespace {

// A wall `distance` metres ahead of every ray.
CastFunction Wall(double distance) {
  return [distance](const Eigen::Vector3d&, const Eigen::Vector3d&, double max_range, RayHit* hit) {
    if (distance > max_range) return false;
    hit->range = distance;
    hit->normal = -Eigen::Vector3d::UnitX();
    return true;
  };
}

double DustShare(double density, double wall, int beams) {
  LidarSimOptions o;
  o.range_noise_sigma = 0.0;
  o.dust_density = density;
  EchoCaster caster(o, 100.0);
  int dust = 0;
  for (int i = 0; i < beams; ++i) {
    const LidarEcho e = caster.Cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Wall(wall));
    EXPECT_TRUE(e.hit);
    if (e.true_range < wall) {
      ++dust;
      EXPECT_LE(e.true_range, o.dust_max_range);
    }
  }
  return static_cast<double>(dust) / beams;
}

TEST(DustEcho, ShareFollowsBeerLambert) {
  const int beams = 20000;
  EXPECT_NEAR(DustShare(0.05, 20.0, beams), 1.0 - std::exp(-0.05 * 8.0), 0.015);  // capped at 8 m
  EXPECT_NEAR(DustShare(0.05, 4.0, beams), 1.0 - std::exp(-0.05 * 4.0), 0.015);   // the wall is nearer
  EXPECT_NEAR(DustShare(0.5, 20.0, beams), 1.0 - std::exp(-0.5 * 8.0), 0.01);
  EXPECT_EQ(DustShare(0.0, 20.0, beams), 0.0);
}

TEST(DustEcho, ClearAirDrawsNothingExtra) {
  // Clear air: exactly the documented draws per beam (one uniform, one Gaussian), so sequences
  // recorded before dust existed are unchanged.
  LidarSimOptions clear;
  EchoCaster caster(clear, 100.0);
  LidarRng reference(clear.seed);
  for (int i = 0; i < 100; ++i) {
    const LidarEcho e = caster.Cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Wall(10.0));
    (void)reference.Uniform();
    const double expected = 10.0 + clear.range_noise_sigma * reference.Gaussian();
    ASSERT_EQ(e.range, expected) << "beam " << i;
  }
}

}  // namespace
}  // namespace sextant::sim
