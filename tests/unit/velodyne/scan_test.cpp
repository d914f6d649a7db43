// Scan assembly: cuts at the azimuth wrap, at a set azimuth and by time; nothing lost or doubled.
#include <gtest/gtest.h>

#include <vector>

#include "sextant/drivers/velodyne_scan.hpp"

namespace sextant::drivers {
namespace {

// Points with block azimuths advancing `step` per point from `start` (wrapping), 1 µs apart.
std::vector<VelodynePoint> Sweep(int n, std::uint16_t start, std::uint16_t step, TimeNs t0) {
  std::vector<VelodynePoint> pts(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    VelodynePoint& p = pts[static_cast<std::size_t>(i)];
    p.block_azimuth = static_cast<std::uint16_t>((start + step * i) % 36000);
    p.time = t0 + 1000 * i;
    p.x = static_cast<float>(i);
    p.ring = static_cast<std::uint16_t>(i % 16);
  }
  return pts;
}

std::size_t Total(const std::vector<VelodyneScan>& scans) {
  std::size_t n = 0;
  for (const VelodyneScan& s : scans) n += s.points.size();
  return n;
}

TEST(VelodyneScanAssembler, CutsWhereAzimuthWraps) {
  VelodyneScanAssembler a;
  std::vector<VelodyneScan> scans;
  const auto pts = Sweep(1000, 30000, 100, 5000);  // wraps after 60 points, then every 360
  for (std::size_t i = 0; i < pts.size(); i += 37) {  // arbitrary packet sizes
    std::vector<VelodynePoint> chunk(pts.begin() + static_cast<long>(i),
                                     pts.begin() + static_cast<long>(std::min(pts.size(), i + 37)));
    a.Add(chunk, &scans);
  }
  a.Flush(&scans);
  ASSERT_EQ(scans.size(), 4U);
  EXPECT_EQ(scans[0].points.size(), 60U);
  EXPECT_EQ(scans[1].points.size(), 360U);
  EXPECT_EQ(scans[1].points.front().block_azimuth, 0);
  EXPECT_EQ(Total(scans), 1000U);
  TimeNs previous_end = 0;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    EXPECT_EQ(scans[k].sequence, k);
    EXPECT_EQ(scans[k].start_time, scans[k].points.front().time);
    EXPECT_EQ(scans[k].end_time, scans[k].points.back().time);
    EXPECT_GT(scans[k].start_time, previous_end);
    previous_end = scans[k].end_time;
  }
  const Scan s = ToScan(scans[1]);
  ASSERT_EQ(s.points.size(), 360U);
  EXPECT_EQ(s.start_time, scans[1].start_time);
  EXPECT_EQ(s.points[10].time_offset_ns, 10000U);
  EXPECT_EQ(s.points[10].x, scans[1].points[10].x);
  EXPECT_EQ(s.points[10].ring, scans[1].points[10].ring);
}

TEST(VelodyneScanAssembler, CutsAtConfiguredAzimuth) {
  VelodyneScanOptions o;
  o.cut_azimuth_deg = 90.0;
  VelodyneScanAssembler a(o);
  std::vector<VelodyneScan> scans;
  a.Add(Sweep(720, 0, 100, 0), &scans);
  a.Flush(&scans);
  ASSERT_EQ(scans.size(), 3U);
  EXPECT_EQ(scans[0].points.size(), 90U);
  EXPECT_EQ(scans[1].points.front().block_azimuth, 9000);
  EXPECT_EQ(Total(scans), 720U);
}

TEST(VelodyneScanAssembler, CutsByTime) {
  VelodyneScanOptions o;
  o.cut = VelodyneScanCut::kTime;
  o.scan_period_ns = 100'000;  // 100 µs = 100 points
  VelodyneScanAssembler a(o);
  std::vector<VelodyneScan> scans;
  a.Add(Sweep(450, 0, 7, 50'000), &scans);
  a.Flush(&scans);
  ASSERT_EQ(scans.size(), 5U);
  EXPECT_EQ(scans[0].points.size(), 50U);  // boundaries at multiples of the period
  EXPECT_EQ(scans[1].start_time, 100'000);
  EXPECT_EQ(scans[4].points.size(), 100U);
  EXPECT_EQ(Total(scans), 450U);
}

TEST(VelodyneScanAssembler, RecycledBuffersServeLaterScansWithoutReallocation) {
  VelodyneScanAssembler a;
  std::vector<VelodyneScan> scans;
  const auto pts = Sweep(360 * 12 + 5, 0, 100, 0);  // 12 sweeps of 360 points
  std::vector<const VelodynePoint*> buffers;
  std::vector<std::size_t> capacities;
  Scan engine;
  const Point* engine_buffer = nullptr;
  std::size_t emitted = 0;
  for (std::size_t i = 0; i < pts.size(); i += 40) {  // packets of 40 points
    const std::vector<VelodynePoint> chunk(pts.begin() + static_cast<long>(i),
                                           pts.begin() + static_cast<long>(std::min(pts.size(), i + 40)));
    a.Add(chunk, &scans);
    for (VelodyneScan& s : scans) {
      ASSERT_EQ(s.points.size(), 360U);
      EXPECT_EQ(s.sequence, emitted++);
      EXPECT_EQ(s.start_time, s.points.front().time);
      EXPECT_EQ(s.end_time, s.points.back().time);
      buffers.push_back(s.points.data());
      capacities.push_back(s.points.capacity());
      ToScan(s, &engine);
      ASSERT_EQ(engine.points.size(), 360U);
      EXPECT_EQ(engine.points[359].x, s.points[359].x);
      if (emitted > 1) {
        EXPECT_EQ(engine.points.data(), engine_buffer);  // reused, not regrown
      }
      engine_buffer = engine.points.data();
      a.Recycle(std::move(s));
    }
    scans.clear();
  }
  ASSERT_EQ(buffers.size(), 12U);
  // From the third scan on, every scan is filled in a recycled buffer: the one handed back two
  // scans earlier (the current scan's buffer is taken when its predecessor is emitted), and it
  // never grew while filling (a reallocation would have changed the pointer and capacity).
  for (std::size_t k = 3; k < buffers.size(); ++k) {
    EXPECT_EQ(buffers[k], buffers[k - 2]) << k;
    EXPECT_EQ(capacities[k], capacities[k - 2]) << k;
  }
}

TEST(VelodyneScanAssembler, EmptyFlushEmitsNothing) {
  VelodyneScanAssembler a;
  std::vector<VelodyneScan> scans;
  a.Flush(&scans);
  a.Add({}, &scans);
  EXPECT_TRUE(scans.empty());
}

}  // namespace
}  // namespace sextant::drivers
