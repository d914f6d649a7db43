// The iVox voxel index (open addressing, backward-shift erase) against std::map, and the
// inline / heap paths of the k-best list against a sorted radius search.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "map/brute_force_map.hpp"
#include "map/ikd_tree.hpp"
#include "map/map_geometry.hpp"
#include "map/voxel_hash.hpp"
#include "map_test_support.hpp"

namespace sextant::map {
namespace {

using testing::Rng;

// Random inserts and erases over a small key range (many probe-run collisions, growth and
// shrinking): every key's lookup must agree with the reference after every step.
TEST(VoxelHash, MatchesAReferenceMapThroughInsertsErasesAndResizes) {
  Rng rng(77);
  std::vector<CubeKey> keys;  // slot -> key, like IVoxMap's voxel array
  std::vector<std::uint32_t> free_slots;
  std::map<CubeKey, std::uint32_t> ref;
  VoxelHash hash;
  auto key_of = [&keys](std::uint32_t s) -> const CubeKey& { return keys[s]; };
  auto random_key = [&rng] {
    return CubeKey{static_cast<std::int64_t>(rng() % 24) - 12, static_cast<std::int64_t>(rng() % 24) - 12,
                   static_cast<std::int64_t>(rng() % 3) - 1};
  };
  std::size_t peak = 0;
  for (int step = 0; step < 40000; ++step) {
    const CubeKey k = random_key();
    const auto it = ref.find(k);
    const bool grow_phase = (step / 10000) % 2 == 0;  // fill, drain, fill, drain
    if (it == ref.end() && grow_phase) {
      std::uint32_t s = 0;
      if (free_slots.empty()) {
        s = static_cast<std::uint32_t>(keys.size());
        keys.push_back(k);
      } else {
        s = free_slots.back();
        free_slots.pop_back();
        keys[s] = k;
      }
      hash.Insert(k, s);
      ref[k] = s;
    } else if (it != ref.end() && !grow_phase) {
      hash.Erase(k, it->second);
      free_slots.push_back(it->second);
      ref.erase(it);
    }
    ASSERT_EQ(hash.size(), ref.size());
    peak = std::max(peak, hash.Bytes());
    if (step % 97 == 0) {
      for (int i = 0; i < 64; ++i) {
        const CubeKey q = random_key();
        const auto r = ref.find(q);
        ASSERT_EQ(hash.Find(q, key_of), r == ref.end() ? VoxelHash::kNone : r->second) << "step " << step;
      }
    }
  }
  for (const auto& [k, s] : ref) hash.Erase(k, s);  // keys the random drain missed
  EXPECT_EQ(hash.size(), 0U);
  for (const auto& [k, s] : ref) EXPECT_EQ(hash.Find(k, key_of), VoxelHash::kNone);
  EXPECT_GT(peak, 1000U * 8U) << "the table grew well beyond its first size";
  EXPECT_LT(hash.Bytes(), peak / 4) << "draining gives the buckets back";
}

TEST(VoxelHash, ExtremeKeysHashAndCompareExactly) {
  constexpr std::int64_t kBig = std::int64_t{1} << 62;
  std::vector<CubeKey> keys{{kBig, -kBig, 0}, {-kBig, kBig, 0}, {kBig, kBig, kBig}, {0, 0, 0}};
  VoxelHash hash;
  auto key_of = [&keys](std::uint32_t s) -> const CubeKey& { return keys[s]; };
  for (std::uint32_t s = 0; s < keys.size(); ++s) hash.Insert(keys[s], s);
  for (std::uint32_t s = 0; s < keys.size(); ++s) EXPECT_EQ(hash.Find(keys[s], key_of), s);
  EXPECT_EQ(hash.Find({kBig, -kBig, 1}, key_of), VoxelHash::kNone);
}

// IVoxMap compacts its voxel array and renames the stored slots in place.
TEST(VoxelHash, RemapSlotsRenamesEveryEntry) {
  std::vector<CubeKey> keys;
  for (std::int64_t i = 0; i < 300; ++i) keys.push_back({i, -i, i % 7});
  VoxelHash hash;
  for (std::uint32_t s = 0; s < keys.size(); ++s) hash.Insert(keys[s], s);
  std::vector<std::uint32_t> remap(keys.size());
  std::vector<CubeKey> renamed(keys.size());
  for (std::uint32_t s = 0; s < keys.size(); ++s) {
    remap[s] = static_cast<std::uint32_t>(keys.size()) - 1U - s;
    renamed[remap[s]] = keys[s];
  }
  hash.RemapSlots(remap);
  auto key_of = [&renamed](std::uint32_t s) { return renamed[s]; };  // by value, as IVoxMap's
  for (std::uint32_t s = 0; s < keys.size(); ++s) EXPECT_EQ(hash.Find(keys[s], key_of), remap[s]);
  EXPECT_EQ(hash.Find({1000, 0, 0}, key_of), VoxelHash::kNone);
}

// k up to KBest::kInline uses the stack buffer, larger k the output vector: both must equal the
// first k of an exhaustive radius search (sorted by the same total order, computed without KBest).
TEST(KBest, InlineAndHeapPathsEqualTheSortedRadiusPrefix) {
  Rng rng(8);
  const auto cloud = testing::StructuredCloud(rng, 4000, 3.0F);  // 1 cm grid: many distance ties
  IkdTree tree;
  BruteForceMap brute;
  tree.Insert(cloud.data(), cloud.size());
  brute.Insert(cloud.data(), cloud.size());
  std::vector<Neighbor> all;
  std::vector<Neighbor> got;
  for (int i = 0; i < 50; ++i) {
    const MapPoint q = testing::UniformPoint(rng, 3.0F);
    brute.Radius(q, 1.0F, all);
    for (std::size_t k : {std::size_t{1}, std::size_t{5}, KBest::kInline, KBest::kInline + 1,
                          std::size_t{40}}) {
      const std::vector<Neighbor> want(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(std::min(k, all.size())));
      tree.Knn(q, k, 1.0F, got);
      ASSERT_TRUE(testing::SameNeighbors(got, want)) << "ikd k=" << k;
      brute.Knn(q, k, 1.0F, got);
      ASSERT_TRUE(testing::SameNeighbors(got, want)) << "brute k=" << k;
    }
  }
  tree.Knn({0, 0, 0}, 0, 1.0F, got);
  EXPECT_TRUE(got.empty());
}

// Full() turns true with the k-th accepted candidate, never before, for both storage paths; until
// then the bound is the maximum distance. k = 0 is full from the start and takes nothing.
TEST(KBest, FullAfterTheKthCandidateAndTheBoundFollows) {
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{5}, KBest::kInline + 3}) {
    std::vector<Neighbor> out;
    {
      KBest best(out, k, 100.0F);
      EXPECT_EQ(best.Full(), k == 0) << "k=" << k;
      for (std::size_t i = 0; i < k; ++i) {
        EXPECT_FALSE(best.Full()) << "k=" << k << " i=" << i;
        EXPECT_EQ(best.Bound(), 100.0F);
        best.Offer({static_cast<float>(i), 0, 0}, static_cast<float>(k - i), i);  // nearer each time
      }
      EXPECT_TRUE(best.Full());
      if (k > 0) {
        EXPECT_EQ(best.Bound(), static_cast<float>(k));
      }
      best.Offer({}, 0.5F, 999);  // enters, pushes the farthest out
      best.Offer({}, 1000.0F, 1000);  // beyond the bound: ignored
    }
    ASSERT_EQ(out.size(), k);
    if (k == 0) continue;
    EXPECT_EQ(out.front().id, 999U);
    for (std::size_t i = 1; i < k; ++i) EXPECT_TRUE(NeighborLess(out[i - 1], out[i]));
  }
}

}  // namespace
}  // namespace sextant::map
