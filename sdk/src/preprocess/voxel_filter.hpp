// Voxel-grid downsampling that keeps raw points: in every occupied cube of side `leaf`, the point
// nearest the cube centre survives (ties: the lower index). Deterministic by construction: the
// winner of a voxel is a total order on (distance, index), independent of the hash table's
// insertion or iteration order or size, and the kept indices are returned ascending.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sextant::preprocess {

/// The filter with buffers reused scan after scan (an open-addressing table from voxel key to the
/// voxel's best point, its capacity settling at the largest scan; no allocation per scan once
/// settled). Thread-safety: not thread-safe; one per engine or stream.
class VoxelFilter {
 public:
  /// Writes into `kept` (cleared first) the ascending indices of the points kept with cube side
  /// `leaf` (> 0; else every finite point is kept). Non-finite points are never kept.
  void Downsample(const std::vector<Eigen::Vector3f>& points, float leaf, std::vector<std::uint32_t>* kept);

 private:
  struct Slot {
    std::int64_t key;
    float dist2;          // to the voxel centre
    std::uint32_t index;  // kEmptySlot: unused
  };
  void Offer(const Slot& s);
  Slot& Find(std::int64_t key);
  void Grow();
  void Clear();
  void CollectAscending(std::size_t point_count, std::vector<std::uint32_t>* kept);

  std::vector<Slot> slots_;             // power-of-two size, at most half full
  unsigned slot_bits_ = 0;              // log2(slots_.size())
  std::vector<std::uint32_t> used_;     // slot numbers filled in this scan (to clear and collect)
  std::vector<std::uint8_t> winner_;    // per point of the scan: 1 when it won its voxel
};

/// Indices (ascending) of the points kept by a voxel filter with cube side `leaf` (> 0; else all
/// points are kept). Non-finite points are never kept. A one-shot VoxelFilter.
std::vector<std::uint32_t> VoxelDownsample(const std::vector<Eigen::Vector3f>& points, float leaf);

}  // namespace sextant::preprocess
