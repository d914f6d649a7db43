// Deskewing a sweep taken while the sensor turns and moves: every point must land where a
// sensor frozen at the scan end would have seen it.
#include "estimator/deskew.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <iterator>

#include "math/so3.hpp"

namespace sextant::estimator {
namespace {

// True IMU pose at time t (s): constant yaw rate 1 rad/s and velocity (1, 0.5, 0) m/s.
void TruePose(double t, Eigen::Matrix3d* r, Eigen::Vector3d* p) {
  *r = math::Exp(Eigen::Vector3d(0, 0, 1.0 * t));
  *p = Eigen::Vector3d(1.0 * t, 0.5 * t, 0.0);
}

TEST(Deskew, PointsLandInTheEndFrame) {
  NavState state;
  state.extrinsic_rotation = math::Exp(Eigen::Vector3d(0.0, 0.0, 0.1));
  state.extrinsic_translation = Eigen::Vector3d(0.1, 0.0, 0.2);
  // Knots every 5 ms over a 0.1 s sweep, with the exact constant rates.
  std::vector<ImuKnot> knots;
  for (int k = 0; k <= 20; ++k) {
    ImuKnot knot;
    knot.t = k * 5'000'000LL;
    TruePose(NsToSeconds(knot.t), &knot.rotation, &knot.position);
    knot.velocity = Eigen::Vector3d(1.0, 0.5, 0.0);
    knot.omega = Eigen::Vector3d(0, 0, 1.0);
    knots.push_back(knot);
  }
  // World points on a wall; each observed at its own time from the true moving sensor.
  Scan scan;
  scan.start_time = 0;
  std::vector<Eigen::Vector3d> world;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d w(5.0, -2.0 + 0.04 * i, 0.5 + 0.01 * i);
    const double t = 0.001 * i;
    Eigen::Matrix3d r;
    Eigen::Vector3d p;
    TruePose(t, &r, &p);
    const Eigen::Vector3d lidar =
        state.extrinsic_rotation.transpose() * (r.transpose() * (w - p) - state.extrinsic_translation);
    Point pt;
    pt.x = static_cast<float>(lidar.x());
    pt.y = static_cast<float>(lidar.y());
    pt.z = static_cast<float>(lidar.z());
    pt.time_offset_ns = static_cast<std::uint32_t>(i) * 1'000'000U;
    scan.points.push_back(pt);
    world.push_back(w);
  }
  const TimeNs end = 100'000'000;
  const std::vector<Eigen::Vector3f> deskewed = DeskewScan(scan, end, knots, state);
  Eigen::Matrix3d r_end;
  Eigen::Vector3d p_end;
  TruePose(0.1, &r_end, &p_end);
  double worst = 0.0;
  double worst_raw = 0.0;
  for (std::size_t i = 0; i < world.size(); ++i) {
    const Eigen::Vector3d expected = state.extrinsic_rotation.transpose() *
                                     (r_end.transpose() * (world[i] - p_end) - state.extrinsic_translation);
    worst = std::max(worst, (deskewed[i].cast<double>() - expected).norm());
    const Eigen::Vector3d raw(scan.points[i].x, scan.points[i].y, scan.points[i].z);
    worst_raw = std::max(worst_raw, (raw - expected).norm());
  }
  EXPECT_LT(worst, 1e-5);     // float precision
  EXPECT_GT(worst_raw, 0.3);  // without deskew the error is large: the test has teeth
}

TEST(Deskew, PoseAtInterpolatesWithConstantRates) {
  ImuKnot knot;
  knot.t = 1'000'000'000;
  knot.velocity = Eigen::Vector3d(2, 0, 0);
  knot.accel_world = Eigen::Vector3d(0, 0, 1);
  knot.omega = Eigen::Vector3d(0.5, 0, 0);
  Eigen::Matrix3d r;
  Eigen::Vector3d p;
  PoseAt({knot}, 1'200'000'000, &r, &p);
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(0.4, 0, 0.02), 1e-12));
  EXPECT_TRUE(r.isApprox(math::Exp(Eigen::Vector3d(0.1, 0, 0)), 1e-12));
  PoseAt({knot}, 0, &r, &p);  // before the first knot: extrapolated backwards from it
  EXPECT_NEAR(p.x(), -2.0, 1e-12);
}

TEST(Deskew, PointsSharingATimeMatchThePointAlone) {
  // A Livox shot fires its lines at once: consecutive points share a time (and the per-time work).
  // Each must come out bit-identical to the same point deskewed in a scan of its own, including
  // when the times step back and forth across knots.
  NavState state;
  state.extrinsic_rotation = math::Exp(Eigen::Vector3d(0.05, -0.02, 0.1));
  state.extrinsic_translation = Eigen::Vector3d(0.1, 0.0, 0.2);
  std::vector<ImuKnot> knots;
  for (int k = 0; k <= 4; ++k) {
    ImuKnot knot;
    knot.t = k * 25'000'000LL;
    TruePose(NsToSeconds(knot.t), &knot.rotation, &knot.position);
    knot.velocity = Eigen::Vector3d(1.0, 0.5, 0.0);
    knot.accel_world = Eigen::Vector3d(0.2 * k, 0.0, 0.1);
    knot.omega = Eigen::Vector3d(0.1 * k, 0.0, 1.0 + 5.0 * k);  // some steps above 0.1 rad
    knots.push_back(knot);
  }
  Scan scan;
  const std::uint32_t times[] = {0, 0, 0, 30'000'000, 30'000'000, 10'000'000, 99'000'000, 99'000'000, 30'000'000};
  for (std::size_t i = 0; i < std::size(times); ++i) {
    Point pt;
    pt.x = 3.0F + 0.5F * static_cast<float>(i);
    pt.y = -1.0F + 0.25F * static_cast<float>(i);
    pt.z = 0.3F;
    pt.time_offset_ns = times[i];
    scan.points.push_back(pt);
  }
  const TimeNs end = 100'000'000;
  const std::vector<Eigen::Vector3f> together = DeskewScan(scan, end, knots, state);
  ASSERT_EQ(together.size(), scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    Scan alone;
    alone.points = {scan.points[i]};
    const Eigen::Vector3f single = DeskewScan(alone, end, knots, state).front();
    EXPECT_EQ(together[i], single) << "point " << i;
    const Eigen::Vector3f raw(scan.points[i].x, scan.points[i].y, scan.points[i].z);
    EXPECT_GT((together[i] - raw).norm(), 1e-3F) << "point " << i;  // it was moved
  }
}

TEST(Deskew, MatchesTheDirectFormulaOnEveryAxis) {
  // Rotation about all three axes, acceleration, a tilted extrinsic: each deskewed point equals
  // R_ILᵀ(R_endᵀ(R(t)(R_IL p + p_IL) + p(t) − p_end) − p_IL) with the pose at the point's time from
  // PoseAt (math::Exp, matrices), to float precision.
  NavState state;
  state.extrinsic_rotation = math::Exp(Eigen::Vector3d(0.3, -0.2, 0.5));
  state.extrinsic_translation = Eigen::Vector3d(-0.2, 0.15, 0.3);
  std::vector<ImuKnot> knots;
  for (int k = 0; k <= 10; ++k) {
    ImuKnot knot;
    knot.t = k * 10'000'000LL;
    knot.rotation = math::Exp(Eigen::Vector3d(0.1 * k, -0.05 * k, 0.2 + 0.03 * k));
    knot.position = Eigen::Vector3d(0.3 * k, -0.1 * k, 0.02 * k * k);
    knot.velocity = Eigen::Vector3d(3.0, -1.0, 0.4 * k);
    knot.accel_world = Eigen::Vector3d(0.5 * k, -2.0, 1.0);
    knot.omega = Eigen::Vector3d(2.0, -1.5 + 0.2 * k, 3.0);
    knots.push_back(knot);
  }
  Scan scan;
  scan.start_time = 2'000'000;
  for (std::uint32_t i = 0; i < 300; ++i) {
    Point pt;
    pt.x = 4.0F - 0.03F * static_cast<float>(i % 50);
    pt.y = -3.0F + 0.02F * static_cast<float>(i);
    pt.z = 1.0F - 0.01F * static_cast<float>(i % 7);
    pt.time_offset_ns = i * 320'000U;
    scan.points.push_back(pt);
  }
  const TimeNs end = 100'000'000;
  const std::vector<Eigen::Vector3f> deskewed = DeskewScan(scan, end, knots, state);
  Eigen::Matrix3d r_end;
  Eigen::Vector3d p_end;
  PoseAt(knots, end, &r_end, &p_end);
  const Eigen::Matrix3d& r_il = state.extrinsic_rotation;
  const Eigen::Vector3d& p_il = state.extrinsic_translation;
  double worst = 0.0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    Eigen::Matrix3d r;
    Eigen::Vector3d p;
    PoseAt(knots, PointTime(scan.start_time, scan.points[i]), &r, &p);
    const Eigen::Vector3d raw(scan.points[i].x, scan.points[i].y, scan.points[i].z);
    const Eigen::Vector3d expected = r_il.transpose() * (r_end.transpose() * (r * (r_il * raw + p_il) + p - p_end) - p_il);
    worst = std::max(worst, (deskewed[i].cast<double>() - expected).norm());
    ASSERT_GT((raw - expected).norm(), 1e-2) << "point " << i;  // the motion moves every point
  }
  EXPECT_LT(worst, 2e-6);  // float rounding of coordinates of a few metres
  // Consecutive points go through the SSE2 pair path where it exists; a point alone through the
  // scalar one: the two must agree bit for bit (knot boundaries fall inside and between pairs).
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    Scan alone;
    alone.start_time = scan.start_time;
    alone.points = {scan.points[i]};
    ASSERT_EQ(DeskewScan(alone, end, knots, state).front(), deskewed[i]) << "point " << i;
  }
}

TEST(Deskew, SelectedPointsMatchTheirCopyAsAScan) {
  // The engine deskews the points an index list picks from the raw scan (with the LiDAR-IMU time
  // offset applied to the start): bit-identical to copying them into a scan of their own.
  NavState state;
  state.extrinsic_rotation = math::Exp(Eigen::Vector3d(-0.03, 0.04, 0.2));
  state.extrinsic_translation = Eigen::Vector3d(0.05, -0.1, 0.15);
  std::vector<ImuKnot> knots;
  for (int k = 0; k <= 10; ++k) {
    ImuKnot knot;
    knot.t = k * 10'000'000LL;
    TruePose(NsToSeconds(knot.t), &knot.rotation, &knot.position);
    knot.velocity = Eigen::Vector3d(2.0, -0.5, 0.1 * k);
    knot.accel_world = Eigen::Vector3d(0.0, 0.3 * k, -0.1);
    knot.omega = Eigen::Vector3d(0.2, -0.1 * k, 0.5 + 2.0 * k);
    knots.push_back(knot);
  }
  std::vector<Point> raw;
  for (std::uint32_t i = 0; i < 500; ++i) {
    Point pt;
    pt.x = 2.0F + 0.01F * static_cast<float>(i);
    pt.y = -4.0F + 0.02F * static_cast<float>(i % 37);
    pt.z = 0.5F - 0.003F * static_cast<float>(i % 11);
    pt.time_offset_ns = (i / 3) * 600'000U;  // groups of three share a time
    raw.push_back(pt);
  }
  std::vector<std::uint32_t> indices;
  for (std::uint32_t i = 0; i < raw.size(); i += 1 + i % 4) indices.push_back(i);
  const TimeNs start = 1'500'000;  // the scan's start with the time offset
  const TimeNs end = 100'000'000;
  Scan copy;
  copy.start_time = start;
  for (std::uint32_t i : indices) copy.points.push_back(raw[i]);
  std::vector<Eigen::Vector3f> selected;
  DeskewSelected(raw, indices, start, end, knots, state, &selected);
  const std::vector<Eigen::Vector3f> expected = DeskewScan(copy, end, knots, state);
  ASSERT_EQ(selected.size(), indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) EXPECT_EQ(selected[k], expected[k]) << "point " << k;
  const Eigen::Vector3f first(raw[indices[0]].x, raw[indices[0]].y, raw[indices[0]].z);
  EXPECT_GT((selected[0] - first).norm(), 1e-3F);  // it was moved
}

TEST(Deskew, AnySplitIntoPartsGivesTheSameBits) {
  // The engine's threads deskew index ranges of one scan with one prepared ScanDeskewer: every
  // cut (inside an SSE2 pair, inside a group sharing a time, at a knot) gives the whole call's bits.
  NavState state;
  state.extrinsic_rotation = math::Exp(Eigen::Vector3d(0.1, 0.02, -0.3));
  state.extrinsic_translation = Eigen::Vector3d(0.05, 0.1, -0.1);
  std::vector<ImuKnot> knots;
  for (int k = 0; k <= 10; ++k) {
    ImuKnot knot;
    knot.t = k * 10'000'000LL;
    TruePose(NsToSeconds(knot.t), &knot.rotation, &knot.position);
    knot.velocity = Eigen::Vector3d(4.0, -1.0, 0.2);
    knot.accel_world = Eigen::Vector3d(0.5, 0.1 * k, 0.0);
    knot.omega = Eigen::Vector3d(0.1, 0.3, 1.0 + 1.5 * k);  // the later steps exceed 0.1 rad
    knots.push_back(knot);
  }
  std::vector<Point> raw;
  for (std::uint32_t i = 0; i < 400; ++i) {
    Point pt;
    pt.x = 5.0F - 0.02F * static_cast<float>(i % 41);
    pt.y = 1.0F + 0.015F * static_cast<float>(i);
    pt.z = -0.4F + 0.01F * static_cast<float>(i % 13);
    pt.time_offset_ns = (i / 2) * 500'000U;  // pairs share a time
    raw.push_back(pt);
  }
  std::vector<std::uint32_t> indices;
  for (std::uint32_t i = 0; i < raw.size(); i += 1 + i % 3) indices.push_back(i);
  std::vector<Eigen::Vector3f> whole;
  DeskewSelected(raw, indices, 0, 100'000'000, knots, state, &whole);
  ScanDeskewer deskewer;
  deskewer.Prepare(0, 100'000'000, knots, state);
  for (std::size_t step : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{7}, std::size_t{64}}) {
    std::vector<Eigen::Vector3f> parts(indices.size());
    for (std::size_t b = 0; b < indices.size(); b += step) {
      const std::size_t m = std::min(step, indices.size() - b);
      deskewer.DeskewSelected(raw, indices.data() + b, m, parts.data() + b);
    }
    for (std::size_t k = 0; k < indices.size(); ++k) {
      ASSERT_EQ(std::memcmp(parts[k].data(), whole[k].data(), sizeof(float) * 3), 0) << "step " << step << " point " << k;
    }
  }
  std::vector<Eigen::Vector3f> all(raw.size());
  deskewer.DeskewAll(raw, all.data());
  for (std::size_t k = 0; k < indices.size(); ++k) ASSERT_EQ(all[indices[k]], whole[k]) << "point " << k;
}

}  // namespace
}  // namespace sextant::estimator
