// Voxel-grid downsampling that keeps raw points: in every occupied cube of side `leaf`, the point
// nearest the cube centre survives (ties: the lower index). Deterministic by construction: the
// winner of a voxel is a total order on (distance, index), independent of the hash table's
// insertion or iteration order or size, and the kept indices are returned ascending.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sextant::preprocess {

/// A point's voxel: its key (three 21-bit cube coordinates) and squared distance to the cube centre.
struct VoxelCell {
  std::int64_t key = 0;  ///< kNoVoxel: the point is not finite (never kept)
  float dist2 = 0.0F;    ///< m², to the centre of the point's cube
};
/// VoxelCell::key of a non-finite point (no cube's key: those use 63 bits).
constexpr std::int64_t kNoVoxel = -1;

/// floor(v) as an integer for finite |v| < 2^62, without the libm call std::floor becomes on
/// x86-64's baseline ISA (no SSE4.1 round): the same value, a fraction of the cost per point.
inline std::int64_t FloorToInt(float v) {
  const auto i = static_cast<std::int64_t>(v);  // truncates toward zero
  return static_cast<float>(i) > v ? i - 1 : i;
}

/// Packs three 21-bit voxel coordinates (±1 048 575 voxels per axis) into one key.
inline std::int64_t VoxelKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t kBias = 1 << 20;
  constexpr std::int64_t kMask = (1 << 21) - 1;
  return (((x + kBias) & kMask) << 42) | (((y + kBias) & kMask) << 21) | ((z + kBias) & kMask);
}

/// The cell of `p` in cubes of side `leaf` (> 0). Inline: one call per point of every scan, and
/// every caller (serial or per thread) computes it with the same operations, hence the same bits.
inline VoxelCell VoxelCellOf(const Eigen::Vector3f& p, float leaf) {
  if (!p.allFinite()) return {kNoVoxel, 0.0F};
  const Eigen::Vector3f scaled = p / leaf;
  const std::int64_t cx = FloorToInt(scaled.x());
  const std::int64_t cy = FloorToInt(scaled.y());
  const std::int64_t cz = FloorToInt(scaled.z());
  const Eigen::Vector3f cell(static_cast<float>(cx), static_cast<float>(cy), static_cast<float>(cz));
  const Eigen::Vector3f centre = (cell.array() + 0.5F) * leaf;
  return {VoxelKey(cx, cy, cz), (p - centre).squaredNorm()};
}

/// Which of `parts` (>= 1) disjoint sets of voxels `key` belongs to: a fixed function of the key
/// (bits 32-47 of its Fibonacci hash; the table slot uses the top bits), so every voxel, with all
/// its points, goes to one part whatever thread looks at it.
inline std::size_t VoxelPart(std::int64_t key, std::size_t parts) {
  const std::uint64_t h = static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ULL;
  return static_cast<std::size_t>((((h >> 32U) & 0xFFFFU) * parts) >> 16U);
}

/// The filter with buffers reused scan after scan (an open-addressing table from voxel key to the
/// voxel's best point, its capacity settling at the largest scan; no allocation per scan once
/// settled). Thread-safety: not thread-safe; one per engine or stream.
class VoxelFilter {
 public:
  /// Writes into `kept` (cleared first) the ascending indices of the points kept with cube side
  /// `leaf` (> 0; else every finite point is kept). Non-finite points are never kept.
  void Downsample(const std::vector<Eigen::Vector3f>& points, float leaf, std::vector<std::uint32_t>* kept);

  // The parts of Downsample, for a caller that computes the cells itself (e.g. one filter per
  // thread, each given the voxels of one VoxelPart): Start, OfferCells, then MarkWinners.
  /// Empties the table for a new scan (keeping its size).
  void Start();
  /// Offers cells[i] as point i for every i in [begin, end) with VoxelPart(key, parts) == part
  /// (non-finite cells are skipped).
  void OfferCells(const std::vector<VoxelCell>& cells, std::size_t begin, std::size_t end, std::size_t part,
                  std::size_t parts);
  /// Sets flags[i] = 1 for each point i that won its voxel since Start (flags must hold it).
  void MarkWinners(std::vector<std::uint8_t>* flags) const;
  /// Voxels filled since Start.
  std::size_t voxels() const { return used_.size(); }

 private:
  struct Slot {
    std::int64_t key;
    float dist2;          // to the voxel centre
    std::uint32_t index;  // kEmptySlot: unused
  };
  void Offer(const Slot& s);
  Slot& Find(std::int64_t key);
  void Grow();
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
