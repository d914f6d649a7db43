// Point storage of the iVox map: every voxel's points sit in one block of a power-of-two size class
// (1, 2, 4, ... entries) carved from chunks shared by all voxels of that class, with an intrusive
// free list per class. A heap std::vector per voxel cost a 24-byte header, a separate allocation
// and up to 2x capacity slack; at ~1 point per voxel (the LIO case) that was most of the map.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "map/point_map.hpp"

namespace sextant::map {

/// A stored iVox point: position and a 48-bit id (2.8e14 points) in 20 bytes (MapEntry pads to 24).
struct PackedEntry {
  MapPoint p;                 ///< position
  std::uint32_t id_lo = 0;    ///< low 32 bits of the point id (free block: next free block)
  std::uint16_t id_hi = 0;    ///< bits 32..47 of the point id
  std::uint16_t spare = 0;    ///< padding, always 0

  PointId id() const { return (static_cast<PointId>(id_hi) << 32U) | id_lo; }
  static PackedEntry From(const MapEntry& e) {
    return {e.p, static_cast<std::uint32_t>(e.id), static_cast<std::uint16_t>(e.id >> 32U), 0};
  }
  MapEntry Unpack() const { return {p, id()}; }
};
static_assert(sizeof(PackedEntry) == 20, "20 bytes per stored point");

/// Size class of a block that holds `count` >= 1 points: ceil(log2(count)).
inline std::uint32_t BlockClass(std::uint32_t count) {
#if defined(__GNUC__) || defined(__clang__)
  return count <= 1U ? 0U : 32U - static_cast<std::uint32_t>(__builtin_clz(count - 1U));
#else
  std::uint32_t c = 0;
  while ((std::uint64_t{1} << c) < count) ++c;
  return c;
#endif
}

/// Blocks of 2^class entries. A block is named by (class, index within the class); blocks never
/// move, so a pointer to one stays valid until it is freed. Thread-safety: none (owned by one map).
class IVoxBlockPool {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFU;
  /// Entries per chunk (blocks of a bigger class get a chunk each).
  static constexpr std::uint32_t kChunkBits = 10;

  /// A free block of class `cls` (reused first, else carved from the class's last chunk).
  std::uint32_t Alloc(std::uint32_t cls) {
    if (cls >= classes_.size()) classes_.resize(cls + 1);
    SizeClass& sc = classes_[cls];
    if (sc.free_head != kNone) {
      const std::uint32_t b = sc.free_head;
      sc.free_head = Block(cls, b)->id_lo;
      --sc.free_count;
      return b;
    }
    const std::uint32_t b = sc.carved++;
    if ((b & BlocksPerChunkMask(cls)) == 0) {
      sc.chunks.push_back(std::make_unique<PackedEntry[]>(ChunkEntries(cls)));
    }
    return b;
  }
  void Free(std::uint32_t cls, std::uint32_t b) {
    SizeClass& sc = classes_[cls];
    Block(cls, b)->id_lo = sc.free_head;
    sc.free_head = b;
    ++sc.free_count;
  }
  PackedEntry* Block(std::uint32_t cls, std::uint32_t b) {
    const std::uint32_t shift = ChunkShift(cls);
    return classes_[cls].chunks[b >> shift].get() +
           (static_cast<std::size_t>(b & BlocksPerChunkMask(cls)) << cls);
  }
  const PackedEntry* Block(std::uint32_t cls, std::uint32_t b) const {
    const std::uint32_t shift = ChunkShift(cls);
    return classes_[cls].chunks[b >> shift].get() +
           (static_cast<std::size_t>(b & BlocksPerChunkMask(cls)) << cls);
  }
  /// Entries in free blocks (not counting never-carved chunk tails).
  std::size_t FreeEntries() const {
    std::size_t n = 0;
    for (std::size_t c = 0; c < classes_.size(); ++c) n += classes_[c].free_count << c;
    return n;
  }
  /// Heap bytes held.
  std::size_t Bytes() const {
    std::size_t bytes = classes_.capacity() * sizeof(SizeClass);
    for (std::size_t c = 0; c < classes_.size(); ++c) {
      const SizeClass& sc = classes_[c];
      bytes += sc.chunks.capacity() * sizeof(std::unique_ptr<PackedEntry[]>) +
               sc.chunks.size() * ChunkEntries(static_cast<std::uint32_t>(c)) * sizeof(PackedEntry);
    }
    return bytes;
  }

 private:
  struct SizeClass {
    std::vector<std::unique_ptr<PackedEntry[]>> chunks;
    std::uint32_t carved = 0;          // blocks handed out from chunks so far
    std::uint32_t free_head = kNone;   // intrusive list through PackedEntry::id_lo
    std::uint32_t free_count = 0;
  };
  // log2 of the blocks per chunk.
  static std::uint32_t ChunkShift(std::uint32_t cls) { return cls >= kChunkBits ? 0U : kChunkBits - cls; }
  static std::uint32_t BlocksPerChunkMask(std::uint32_t cls) { return (1U << ChunkShift(cls)) - 1U; }
  static std::size_t ChunkEntries(std::uint32_t cls) {
    return std::size_t{1} << (cls >= kChunkBits ? cls : kChunkBits);
  }

  std::vector<SizeClass> classes_;
};

}  // namespace sextant::map
