// Generators and comparisons shared by the map tests.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "map/point_map.hpp"

namespace sextant::map::testing {

using Rng = std::mt19937_64;

inline float Uniform(Rng& rng, float lo, float hi) {
  // Own mapping from 64 random bits: identical on every standard library.
  const double u = static_cast<double>(rng() >> 11U) * (1.0 / 9007199254740992.0);
  return static_cast<float>(static_cast<double>(lo) + u * static_cast<double>(hi - lo));
}

inline MapPoint UniformPoint(Rng& rng, float half) {
  return {Uniform(rng, -half, half), Uniform(rng, -half, half), Uniform(rng, -half, half)};
}

inline std::vector<MapPoint> UniformCloud(Rng& rng, std::size_t n, float half) {
  std::vector<MapPoint> v(n);
  for (MapPoint& p : v) p = UniformPoint(rng, half);
  return v;
}

/// Points on a few axis-aligned planes, lines and tight clusters, quantised to a 1 cm grid so that
/// exact duplicates and distance ties are common (they exercise the id tie-break).
inline std::vector<MapPoint> StructuredCloud(Rng& rng, std::size_t n, float half) {
  std::vector<MapPoint> v;
  v.reserve(n);
  auto q = [](float x) { return static_cast<float>(static_cast<int>(x * 100.0F)) / 100.0F; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t kind = rng() % 4;
    MapPoint p = UniformPoint(rng, half);
    if (kind == 0) p.z = -half * 0.5F;                       // ground plane
    if (kind == 1) p.x = half * 0.7F;                        // wall
    if (kind == 2) { p.y = 0.25F; p.z = 1.0F; }              // a line (a pole or an edge)
    if (kind == 3) {                                         // a cluster
      p = {2.0F + Uniform(rng, -0.2F, 0.2F), -1.0F + Uniform(rng, -0.2F, 0.2F), Uniform(rng, -0.2F, 0.2F)};
    }
    v.push_back({q(p.x), q(p.y), q(p.z)});
  }
  return v;
}

inline Box RandomBox(Rng& rng, float half, float max_side) {
  const MapPoint c = UniformPoint(rng, half);
  const float sx = Uniform(rng, 0.0F, max_side);
  const float sy = Uniform(rng, 0.0F, max_side);
  const float sz = Uniform(rng, 0.0F, max_side);
  return {{c.x - sx, c.y - sy, c.z - sz}, {c.x + sx, c.y + sy, c.z + sz}};
}

inline std::string Describe(const std::vector<Neighbor>& v) {
  std::ostringstream s;
  for (const Neighbor& n : v) s << "[id " << n.id << " d2 " << n.dist2 << "] ";
  return s.str();
}

/// Bit-for-bit equality of two result lists.
inline ::testing::AssertionResult SameNeighbors(const std::vector<Neighbor>& a,
                                                const std::vector<Neighbor>& b) {
  bool same = a.size() == b.size();
  for (std::size_t i = 0; same && i < a.size(); ++i) {
    same = a[i].id == b[i].id && a[i].dist2 == b[i].dist2 && a[i].p.x == b[i].p.x &&
           a[i].p.y == b[i].p.y && a[i].p.z == b[i].p.z;
  }
  if (same) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << Describe(a) << "\nwant " << Describe(b);
}

/// 5-NN within max_dist at `queries` uniform points in ±half: `map` answers as `reference` does,
/// bit for bit (the first differing query is reported).
template <class MapA, class MapB>
::testing::AssertionResult SameKnnAtRandomPoints(const MapA& map, const MapB& reference, Rng& rng, int queries,
                                                 float half, float max_dist) {
  std::vector<Neighbor> got;
  std::vector<Neighbor> want;
  for (int i = 0; i < queries; ++i) {
    const MapPoint q = UniformPoint(rng, half);
    map.Knn(q, 5, max_dist, got);
    reference.Knn(q, 5, max_dist, want);
    if (::testing::AssertionResult same = SameNeighbors(got, want); !same) return same << "\nat query " << i;
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult SameEntries(const std::vector<MapEntry>& a,
                                              const std::vector<MapEntry>& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << "sizes " << a.size() << " vs " << b.size();
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].id != b[i].id || a[i].p.x != b[i].p.x || a[i].p.y != b[i].p.y || a[i].p.z != b[i].p.z) {
      return ::testing::AssertionFailure() << "entry " << i << ": id " << a[i].id << " vs " << b[i].id;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace sextant::map::testing
