// Trajectories: the analytic derivatives against central finite differences (C² in position,
// continuous rate and angular acceleration), exact rest at the start, the aggressive bursts'
// peak rate, and every motion staying in the free space of every scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/bspline.hpp"
#include "sim/scenes.hpp"
#include "sim/trajectory.hpp"

namespace sextant::sim {
namespace {

Trajectory Make(const std::string& motion, const Scene& scene, double duration, std::uint64_t seed = 1) {
  auto profile = MakeMotionProfile(motion, scene.route(), duration, seed);
  EXPECT_TRUE(profile.has_value()) << profile.status().ToString();
  return Trajectory(*profile, scene.route(), duration);
}

// The body rate from orientations: Log(R(t − h)ᵀ R(t + h)) / 2h.
Eigen::Vector3d NumericRate(const Trajectory& tr, double t, double h) {
  const Eigen::Quaterniond a = tr.At(t - h).orientation;
  const Eigen::Quaterniond b = tr.At(t + h).orientation;
  const Eigen::AngleAxisd delta(a.conjugate() * b);
  return delta.angle() * delta.axis() / (2.0 * h);
}

void ExpectDerivativesMatch(const std::string& scene_name, const std::string& motion) {
  auto scene = MakeScene(scene_name, 2);
  ASSERT_TRUE(scene.has_value());
  const Trajectory tr = Make(motion, **scene, 12.0, 2);
  const double h = 1e-5;
  double worst_v = 0, worst_a = 0, worst_w = 0, worst_alpha = 0;
  for (double t = 0.013; t < 12.0; t += 0.0371) {
    const KinematicState s = tr.At(t);
    const KinematicState lo = tr.At(t - h);
    const KinematicState hi = tr.At(t + h);
    worst_v = std::max(worst_v, ((hi.position - lo.position) / (2 * h) - s.velocity).norm());
    worst_a = std::max(worst_a, ((hi.velocity - lo.velocity) / (2 * h) - s.acceleration).norm());
    worst_w = std::max(worst_w, (NumericRate(tr, t, h) - s.angular_velocity).norm());
    worst_alpha = std::max(worst_alpha,
                           ((hi.angular_velocity - lo.angular_velocity) / (2 * h) - s.angular_acceleration).norm());
  }
  // Central differences with h = 1e-5 s: truncation ~h²·(third derivative), rounding ~1e-16/h.
  EXPECT_LT(worst_v, 1e-6) << scene_name << "/" << motion;
  EXPECT_LT(worst_a, 1e-5) << scene_name << "/" << motion;
  EXPECT_LT(worst_w, 1e-5) << scene_name << "/" << motion;
  EXPECT_LT(worst_alpha, 5e-4) << scene_name << "/" << motion;
}

TEST(SimTrajectory, DerivativesAreExactHandheldOffice) { ExpectDerivativesMatch("office", "handheld"); }
TEST(SimTrajectory, DerivativesAreExactAggressiveOffice) { ExpectDerivativesMatch("office", "aggressive"); }
TEST(SimTrajectory, DerivativesAreExactVehicleStreet) { ExpectDerivativesMatch("street", "vehicle"); }
TEST(SimTrajectory, DerivativesAreExactDroneField) { ExpectDerivativesMatch("field", "drone"); }
TEST(SimTrajectory, DerivativesAreExactHandheldForest) { ExpectDerivativesMatch("forest", "handheld"); }

TEST(SimTrajectory, SplineIsContinuousAcrossKnots) {
  // At a knot the two neighbouring segments' polynomials meet in value, slope and curvature.
  for (double x = 1.0; x <= 5.0; x += 1.0) {
    const Jet below = CardinalQuinticBSpline(x - 1e-9);
    const Jet above = CardinalQuinticBSpline(x + 1e-9);
    EXPECT_NEAR(below.f, above.f, 1e-8);
    EXPECT_NEAR(below.d, above.d, 1e-8);
    EXPECT_NEAR(below.dd, above.dd, 1e-7);
  }
  double sum = 0.0;  // partition of unity
  for (int j = 0; j < 6; ++j) sum += CardinalQuinticBSpline(0.37 + j).f;
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(SimTrajectory, StartsAtExactRestThenMoves) {
  auto scene = MakeScene("office", 1);
  const Trajectory tr = Make("handheld", **scene, 10.0);
  const KinematicState first = tr.At(0.0);
  for (double t = 0.0; t <= tr.profile().still_s; t += 0.01) {
    const KinematicState s = tr.At(t);
    EXPECT_EQ(s.velocity.norm(), 0.0) << t;
    EXPECT_EQ(s.angular_velocity.norm(), 0.0) << t;
    EXPECT_EQ((s.position - first.position).norm(), 0.0) << t;
  }
  const KinematicState walking = tr.At(6.0);
  EXPECT_NEAR(walking.velocity.head<2>().norm(), 1.2, 0.3);
}

TEST(SimTrajectory, AggressiveBurstsExceed1000DegreesPerSecond) {
  auto scene = MakeScene("office", 1);
  const Trajectory tr = Make("aggressive", **scene, 10.0);
  double peak = 0.0;
  for (double t = 0.0; t < 10.0; t += 0.001) peak = std::max(peak, tr.At(t).angular_velocity.norm());
  EXPECT_GE(peak, 1000.0 * M_PI / 180.0);
  const Trajectory calm = Make("handheld", **scene, 10.0);
  double calm_peak = 0.0;
  for (double t = 0.0; t < 10.0; t += 0.001) calm_peak = std::max(calm_peak, calm.At(t).angular_velocity.norm());
  EXPECT_LT(calm_peak, 3.0);
}

TEST(SimTrajectory, VehicleDrivesAtTenMetresPerSecondOnTheStreet) {
  auto scene = MakeScene("street", 1);
  const Trajectory tr = Make("vehicle", **scene, 30.0);
  EXPECT_NEAR(tr.At(20.0).velocity.norm(), 10.0, 1.0);
  EXPECT_GT((tr.At(30.0).position - tr.At(0.0).position).norm(), 100.0);
}

// long_avenue is for memory over long straight drives: whatever the seed, 20 minutes of driving
// stay on its first 16 km side (y = 0), heading +x, and end before its far corner.
TEST(SimTrajectory, LongAvenueDrivesTwentyMinutesStraight) {
  auto scene = MakeScene("long_avenue", 1);
  ASSERT_TRUE(scene.has_value());
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Trajectory tr = Make("vehicle", **scene, 1200.0, seed);
    double previous_x = -1.0;
    for (double t = 0.0; t <= 1200.0; t += 10.0) {
      const Eigen::Vector3d p = tr.At(t).position;
      ASSERT_NEAR(p.y(), 0.0, 3.0) << "seed " << seed << " t=" << t;
      ASSERT_GT(p.x(), 100.0) << "seed " << seed << " t=" << t;
      ASSERT_LT(p.x(), 15900.0) << "seed " << seed << " t=" << t;
      ASSERT_GE(p.x(), previous_x) << "seed " << seed << " t=" << t;
      previous_x = p.x();
    }
    EXPECT_GT(previous_x - tr.At(0.0).position.x(), 10000.0) << "seed " << seed;
  }
}

// Every motion in every scene: never inside a solid, at least 15 cm from any surface around.
TEST(SimTrajectory, EveryMotionStaysInFreeSpace) {
  std::vector<Eigen::Vector3d> directions;
  for (int i = 0; i < 26; ++i) {
    const Eigen::Vector3d d((i % 3) - 1.0, ((i / 3) % 3) - 1.0, ((i / 9) % 3) - 1.0);
    if (d.norm() > 0) directions.push_back(d.normalized());
  }
  for (const std::string& scene_name : SceneNames()) {
    auto scene = MakeScene(scene_name, 4);
    ASSERT_TRUE(scene.has_value());
    for (const std::string& motion : MotionNames()) {
      const Trajectory tr = Make(motion, **scene, 20.0, 4);
      double closest = 1e9;
      for (double t = 0.0; t <= 20.0; t += 0.05) {
        const Eigen::Vector3d p = tr.At(t).position;
        ASSERT_FALSE((*scene)->Contains(p)) << scene_name << "/" << motion << " t=" << t;
        for (const auto& d : directions) {
          RayHit hit;
          if ((*scene)->Cast(p, d, 10.0, &hit)) closest = std::min(closest, hit.range);
        }
      }
      EXPECT_GT(closest, 0.15) << scene_name << "/" << motion;
    }
  }
}

TEST(SimTrajectory, UnknownMotionIsAnError) {
  auto scene = MakeScene("office", 1);
  auto p = MakeMotionProfile("skydive", (*scene)->route(), 10.0, 1);
  ASSERT_FALSE(p.has_value());
  EXPECT_NE(p.status().message().find("handheld"), std::string::npos);
}

}  // namespace
}  // namespace sextant::sim
