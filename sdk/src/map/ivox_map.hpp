// Hashed sparse voxel map after the iVox idea of Faster-LIO (Bai et al., 2022), written from the
// paper's description: voxels of side `resolution` in a hash table, a bounded point list per
// voxel, kNN over the query's voxel and a 0/6/18/26 neighbour shell, LRU eviction beyond a voxel
// budget.
#pragma once

#include <cstdint>
#include <vector>

#include "map/chunked_array.hpp"
#include "map/ivox_block_pool.hpp"
#include "map/map_config.hpp"
#include "map/map_geometry.hpp"
#include "map/point_map.hpp"
#include "map/voxel_hash.hpp"

namespace sextant::map {

/// iVox map. Approximate only in Knn: it sees the points of the neighbour shell, so a true
/// neighbour farther than the shell is missed (Knn is exact when nearby = 26 and max_dist <=
/// resolution). Radius, BoxSearch, deletes and downsampling are exact. The LRU order is the order
/// of inserts into voxels (a linked list in operation order, never the clock); queries do not
/// refresh it, so they stay const and concurrent.
///
/// Memory: a 16-byte slot per voxel, 20 bytes per point in pooled power-of-two blocks, 8-byte hash
/// buckets at most 3/4 full; freed slots and blocks are compacted away once they outnumber the
/// live ones.
///
/// Thread-safety: as PointMap (const calls concurrently; writers exclusive). No threads.
class IVoxMap final : public PointMap {
 public:
  explicit IVoxMap(const IVoxConfig& config = {});

  void Insert(const MapPoint* points, std::size_t count) override;
  void InsertDownsampled(const MapPoint* points, std::size_t count, float resolution) override;
  std::size_t DeleteBox(const Box& box) override;
  std::size_t DeletePoints(const MapPoint* points, std::size_t count) override;
  void Knn(const MapPoint& query, std::size_t k, float max_dist,
           std::vector<Neighbor>& out) const override;
  void Radius(const MapPoint& query, float radius, std::vector<Neighbor>& out) const override;
  void BoxSearch(const Box& box, std::vector<MapEntry>& out) const override;
  void Flatten(std::vector<MapEntry>& out) const override;
  std::size_t ValidSize() const override { return point_count_; }
  std::size_t StoredSize() const override { return point_count_; }
  bool Bounds(Box& out) const override;
  std::size_t MemoryUsage() const override;
  MapCounters Counters() const override { return counters_; }

  /// Voxels currently held.
  std::size_t VoxelCount() const { return index_.size(); }

 private:
  /// A voxel slot. Its points are the first `count` entries of block `block` of class
  /// BlockClass(count) in pool_; count 0 marks a free slot (`next`: next free slot). The key is not
  /// stored: a voxel is never empty and every point in it has CubeOf(p, resolution) == key.
  struct Voxel {
    std::uint32_t block = 0;
    std::uint32_t count = 0;
    std::uint32_t prev = kNone;  // LRU list: towards more recent
    std::uint32_t next = kNone;  // LRU list: towards less recent (free slot: next free)
  };
  static_assert(sizeof(Voxel) == 16, "16 bytes per voxel");
  static constexpr std::uint32_t kNone = 0xFFFFFFFFU;

  CubeKey KeyOf(std::uint32_t v) const;
  const PackedEntry* Points(std::uint32_t v) const;
  PackedEntry* Points(std::uint32_t v);
  std::uint32_t FindVoxel(const CubeKey& key) const;
  std::uint32_t GetOrCreateVoxel(const CubeKey& key);
  void Touch(std::uint32_t v);
  void Unlink(std::uint32_t v);
  void RemoveVoxel(std::uint32_t v);
  void Resize(std::uint32_t v, std::uint32_t count);
  void MaybeCompact();
  void EvictOverBudget();
  bool AddPoint(const MapEntry& e);
  void DownsampleCube(const CubeKey& key, float res, const MapEntry& best);
  void DownsampleVoxel(const CubeKey& key, const MapEntry& best);
  /// Calls f(voxel index) for every voxel that may hold points of box b (each once).
  template <typename F>
  void ForEachVoxelIn(const Box& b, F&& f) const;
  void CollectCube(const CubeKey& key, float res, std::vector<MapEntry>& out) const;
  std::size_t DeleteWhere(const Box& b, const CubeKey* cube, float res, const PointId* except);

  IVoxConfig config_;
  std::uint32_t voxel_limit_ = 1;  // max_points_per_voxel, at most 2^31 (the largest block class)
  std::vector<CubeKey> shell_;  // neighbour offsets, the centre first
  VoxelHash index_;  // key -> slot in voxels_
  ChunkedArray<Voxel> voxels_;
  IVoxBlockPool pool_;
  std::uint32_t free_head_ = kNone;  // free voxel slots, linked through Voxel::next
  std::size_t free_slots_ = 0;
  std::uint32_t lru_head_ = kNone;  // most recently inserted into
  std::uint32_t lru_tail_ = kNone;  // eviction candidate
  std::size_t point_count_ = 0;
  PointId next_id_ = 0;
  MapCounters counters_;
  std::vector<MapEntry> hits_;
  std::vector<std::uint32_t> touched_;
};

}  // namespace sextant::map
