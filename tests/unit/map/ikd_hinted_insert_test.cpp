// Hinted on-map downsampling (issue #9, map stage): an insert whose cubes' content comes from the
// hints of an earlier exact kNN must leave the same map, point for point and id for id, as the
// searched insert and the brute-force definition, with the same counters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "estimator/map_insert.hpp"
#include "map/brute_force_map.hpp"
#include "map/ikd_tree.hpp"
#include "map/map_geometry.hpp"
#include "map_test_support.hpp"

namespace sextant::map {
namespace {

using testing::Rng;
using testing::Uniform;

constexpr float kRes = 0.5F;

::testing::AssertionResult SameEntries(const PointMap& a, const PointMap& b) {
  std::vector<MapEntry> ea;
  std::vector<MapEntry> eb;
  a.Flatten(ea);
  b.Flatten(eb);
  if (ea.size() != eb.size()) return ::testing::AssertionFailure() << ea.size() << " vs " << eb.size() << " points";
  for (std::size_t i = 0; i < ea.size(); ++i) {
    if (ea[i].id != eb[i].id || ea[i].p.x != eb[i].p.x || ea[i].p.y != eb[i].p.y || ea[i].p.z != eb[i].p.z) {
      return ::testing::AssertionFailure() << "entry " << i << ": id " << ea[i].id << " vs " << eb[i].id;
    }
  }
  return ::testing::AssertionSuccess();
}

// A scan: uniform and structured points (1 cm grid: ties on cube-centre distances and exact
// duplicates), some copies of stored points and some exact cube centres.
std::vector<MapPoint> MixedScan(Rng& rng, const PointMap& map, std::size_t n) {
  std::vector<MapPoint> scan = testing::UniformCloud(rng, n / 2, 3.0F);
  const std::vector<MapPoint> structured = testing::StructuredCloud(rng, n / 2, 3.0F);
  scan.insert(scan.end(), structured.begin(), structured.end());
  std::vector<MapEntry> stored;
  map.Flatten(stored);
  for (std::size_t i = 0; i < n / 20 && !stored.empty(); ++i) scan.push_back(stored[rng() % stored.size()].p);
  for (std::size_t i = 0; i < n / 20; ++i) {
    const auto c = [&] { return (static_cast<float>(rng() % 8) - 4.0F) * kRes + 0.25F; };
    scan.push_back({c(), c(), c()});
  }
  return scan;
}

// Each point's hint from an exact kNN at a jittered position (the update's last iterate is not
// the final pose), with k and max_dist varied so both kinds of bound occur.
std::vector<NearbyHint> HintsFor(Rng& rng, const PointMap& map, const std::vector<MapPoint>& scan) {
  std::vector<NearbyHint> hints(scan.size());
  std::vector<Neighbor> found;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const MapPoint q{scan[i].x + Uniform(rng, -0.1F, 0.1F), scan[i].y + Uniform(rng, -0.1F, 0.1F),
                     scan[i].z + Uniform(rng, -0.1F, 0.1F)};
    const std::size_t k = 1 + rng() % 8;
    const float max_dist = Uniform(rng, 0.3F, 2.5F);
    map.Knn(q, k, max_dist, found);
    estimator::RecordNearby(q, found, k, max_dist, &hints[i]);
  }
  return hints;
}

// What the caller must do after deleting from the map: take the removed points out of the lists.
void ForgetDeleted(std::vector<NearbyHint>& hints, const PointMap& map) {
  std::vector<MapEntry> stored;
  map.Flatten(stored);
  std::vector<PointId> ids;
  for (const MapEntry& e : stored) ids.push_back(e.id);
  for (NearbyHint& h : hints) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < h.count; ++k) {
      if (!std::binary_search(ids.begin(), ids.end(), h.ids[k])) continue;
      h.points[kept] = h.points[k];
      h.ids[kept++] = h.ids[k];
    }
    h.count = kept;
  }
}

std::size_t CoveredCubes(const std::vector<MapPoint>& scan, const std::vector<NearbyHint>& hints) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) n += HintCoversCube(hints[i], CubeOf(scan[i], kRes), kRes) ? 1 : 0;
  return n;
}

void CheckHintedEqualsSearched(RebuildMode mode) {
  IkdTreeConfig config;
  config.rebuild_mode = mode;
  config.rebuild_parallel_min = 64;   // parallel rebuilds (and their operation log) during the test
  IkdTree hinted(config);
  IkdTree searched(config);
  BruteForceMap brute;
  Rng rng(20261214);
  std::size_t covered = 0;
  for (int round = 0; round < 40; ++round) {
    const std::vector<MapPoint> scan = MixedScan(rng, brute, 600);
    std::vector<NearbyHint> hints = HintsFor(rng, hinted, scan);
    // Deletes between the search and the insert: a box (the cube move) and single points.
    if (round % 2 == 1) {
      const Box box = testing::RandomBox(rng, 2.0F, 0.8F);
      for (PointMap* m : std::initializer_list<PointMap*>{&hinted, &searched, &brute}) m->DeleteBox(box);
      std::vector<MapEntry> stored;
      brute.Flatten(stored);
      std::vector<MapPoint> gone;
      for (std::size_t i = 0; i < 10 && !stored.empty(); ++i) gone.push_back(stored[rng() % stored.size()].p);
      for (PointMap* m : std::initializer_list<PointMap*>{&hinted, &searched, &brute}) m->DeletePoints(gone.data(), gone.size());
      ForgetDeleted(hints, brute);
    }
    covered += CoveredCubes(scan, hints);
    hinted.InsertDownsampledHinted(scan.data(), scan.size(), kRes, hints.data());
    searched.InsertDownsampled(scan.data(), scan.size(), kRes);
    brute.InsertDownsampled(scan.data(), scan.size(), kRes);
    ASSERT_TRUE(SameEntries(hinted, brute)) << "round " << round;
    ASSERT_TRUE(SameEntries(searched, brute)) << "round " << round;
    ASSERT_TRUE(hinted.CheckInvariants()) << "round " << round;
    const MapCounters a = hinted.Counters();
    const MapCounters b = searched.Counters();  // (the brute force counts per point, not per cube)
    ASSERT_EQ(a.inserted, b.inserted);
    ASSERT_EQ(a.downsample_dropped, b.downsample_dropped);
    ASSERT_EQ(a.downsample_replaced, b.downsample_replaced);
    ASSERT_EQ(a.deleted, b.deleted);
  }
  hinted.Sync();
  searched.Sync();
  EXPECT_TRUE(SameEntries(hinted, brute));
  EXPECT_TRUE(hinted.CheckInvariants());
  EXPECT_GT(covered, 2000U);  // the hinted path did run
  if (mode == RebuildMode::kParallel) {
    EXPECT_GT(hinted.Counters().rebuilds_parallel, 0U);
  }
  EXPECT_TRUE(testing::SameKnnAtRandomPoints(hinted, brute, rng, 300, 2.5F, 1.0F));
}

TEST(IkdHintedInsert, EqualsTheSearchedInsertWithParallelRebuilds) {
  CheckHintedEqualsSearched(RebuildMode::kParallel);
}
TEST(IkdHintedInsert, EqualsTheSearchedInsertWithInlineRebuilds) {
  CheckHintedEqualsSearched(RebuildMode::kInline);
}
TEST(IkdHintedInsert, EqualsTheSearchedInsertWithoutRebuilds) { CheckHintedEqualsSearched(RebuildMode::kNone); }

// Only a hint whose bound clears the cube's farthest corner counts; a corner on the bound does not.
TEST(IkdHintedInsert, ACubeOnTheBoundIsNotCovered) {
  NearbyHint h;
  h.query = {0.25F, 0.25F, 0.25F};  // the centre of cube (0, 0, 0): every corner 3 * 0.25² away
  const CubeKey cube{0, 0, 0};
  h.bound2 = 0.1875F;
  EXPECT_FALSE(HintCoversCube(h, cube, kRes));
  h.bound2 = 0.1875F * (1.0F + 1e-6F);  // within the rounding margin
  EXPECT_FALSE(HintCoversCube(h, cube, kRes));
  h.bound2 = 0.19F;
  EXPECT_TRUE(HintCoversCube(h, cube, kRes));
  EXPECT_FALSE(HintCoversCube(h, CubeKey{1, 0, 0}, kRes));  // the next cube's far corner is farther
  h.bound2 = -1.0F;                                          // no hint
  EXPECT_FALSE(HintCoversCube(h, cube, kRes));
}

// The tree takes a covering hint's word for the cube (here a false one, to show the search is
// skipped): a point farther from the centre than the stored one is inserted beside it. A hint
// that does not cover the cube is not used.
TEST(IkdHintedInsert, ACoveringHintReplacesTheCubeSearch) {
  IkdTree tree;
  const MapPoint stored{0.25F, 0.25F, 0.25F};
  tree.Insert(&stored, 1);
  const MapPoint farther{0.4F, 0.25F, 0.25F};
  NearbyHint wrong;  // claims the cube is empty
  wrong.query = stored;
  wrong.bound2 = 0.19F;
  NearbyHint short_hint = wrong;
  short_hint.bound2 = 0.1F;
  tree.InsertDownsampledHinted(&farther, 1, kRes, &short_hint);
  EXPECT_EQ(tree.ValidSize(), 1U);  // searched: the stored point keeps the cube
  tree.InsertDownsampledHinted(&farther, 1, kRes, &wrong);
  EXPECT_EQ(tree.ValidSize(), 2U);
}

// Ties and several stored points (exact binary fractions, so distances tie exactly): the older of
// two equally near points keeps the cube, a nearer new point takes it over, and every other point
// of the cube goes; the same with and without hints.
TEST(IkdHintedInsert, TiesAndSeveralStoredPoints) {
  for (const bool use_hints : {false, true}) {
    IkdTree tree;
    BruteForceMap brute;
    // Cube (0, 0, 0), centre (0.25, 0.25, 0.25): ids 0 and 1 tie, id 2 is farther.
    const std::vector<MapPoint> stored = {{0.3125F, 0.25F, 0.25F}, {0.1875F, 0.25F, 0.25F}, {0.3125F, 0.3125F, 0.3125F}};
    tree.Insert(stored.data(), stored.size());
    brute.Insert(stored.data(), stored.size());
    const std::vector<std::vector<MapPoint>> scans = {
        {{0.25F, 0.3125F, 0.25F}, {0.25F, 0.25F, 0.3125F}},  // tie with id 0: id 0 stays
        {{0.25F, 0.25F, 0.28125F}}};                          // nearer: replaces id 0
    for (const std::vector<MapPoint>& scan : scans) {
      std::vector<NearbyHint> hints(scan.size());
      std::vector<Neighbor> found;
      for (std::size_t i = 0; i < scan.size(); ++i) {
        tree.Knn(scan[i], 5, 2.0F, found);
        estimator::RecordNearby(scan[i], found, 5, 2.0F, &hints[i]);
        ASSERT_TRUE(HintCoversCube(hints[i], CubeOf(scan[i], kRes), kRes));
      }
      tree.InsertDownsampledHinted(scan.data(), scan.size(), kRes, use_hints ? hints.data() : nullptr);
      brute.InsertDownsampled(scan.data(), scan.size(), kRes);
      EXPECT_TRUE(SameEntries(tree, brute)) << use_hints;
      EXPECT_EQ(tree.ValidSize(), 1U);
      EXPECT_TRUE(tree.CheckInvariants());
    }
    std::vector<MapEntry> left;
    tree.Flatten(left);
    ASSERT_EQ(left.size(), 1U);
    EXPECT_EQ(left[0].id, 5U);
    EXPECT_EQ(tree.Counters().downsample_replaced, 3U);  // ids 1 and 2, then id 0
    EXPECT_EQ(tree.Counters().downsample_dropped, 2U);   // ids 3 and 4
    EXPECT_EQ(tree.Counters().inserted, 4U);             // 3 plain + id 5
  }
}

}  // namespace
}  // namespace sextant::map
