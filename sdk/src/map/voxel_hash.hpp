// The iVox voxel index: an open-addressing hash from a voxel's CubeKey to its slot in the owner's
// voxel array. One 8-byte entry per bucket (a 32-bit hash tag and the slot), linear probing,
// power-of-two size at most 3/4 full, backward-shift erase (no tombstones). The keys are the
// owner's (it may derive them from the voxel's points), so a lookup touches one bucket line and
// then the voxel it was going to read anyway; std::unordered_map spent a heap node (~64 B) and a
// pointer chase per voxel. At ~1 point per voxel the buckets are a third of the map's bytes, hence
// 3/4 rather than 1/2: 11-21 B per voxel instead of 16-32, for ~2x longer (cache-line) probe runs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "map/map_geometry.hpp"

namespace sextant::map {

/// Hash index of voxel keys. `KeyOf` is a callable slot -> CubeKey (or const CubeKey&); it is
/// called only for buckets whose 32-bit tag matches.
/// Deterministic: no iteration API, so hash order can never leak into results.
/// Thread-safety: const calls concurrently; modifications exclusive.
class VoxelHash {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFU;

  /// 64-bit mix of the three cube indices (splitmix64 finaliser over a prime-weighted sum).
  static std::uint64_t Hash(const CubeKey& k) {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ULL;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4FULL;
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ULL;
    h ^= h >> 31U;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 29U;
    return h;
  }

  /// The slot stored for `key`, or kNone.
  template <typename KeyOf>
  std::uint32_t Find(const CubeKey& key, const KeyOf& key_of) const {
    if (count_ == 0) return kNone;
    const auto tag = static_cast<std::uint32_t>(Hash(key));
    for (std::size_t b = tag & mask_;; b = (b + 1) & mask_) {
      const Bucket& e = buckets_[b];
      if (e.slot == kNone) return kNone;
      if (e.tag == tag && key_of(e.slot) == key) return e.slot;
    }
  }

  /// Adds `key` -> `slot`; `key` must be absent.
  void Insert(const CubeKey& key, std::uint32_t slot) {
    if (4 * (count_ + 1) > 3 * buckets_.size()) Resize(buckets_.empty() ? 16 : 2 * buckets_.size());
    Place({static_cast<std::uint32_t>(Hash(key)), slot});
    ++count_;
  }

  /// Removes the entry of `key`, which must map to `slot`.
  void Erase(const CubeKey& key, std::uint32_t slot) {
    std::size_t b = static_cast<std::uint32_t>(Hash(key)) & mask_;
    while (buckets_[b].slot != slot) b = (b + 1) & mask_;
    // Backward shift: pull later members of the probe run into the hole they may occupy.
    for (std::size_t next = (b + 1) & mask_; buckets_[next].slot != kNone; next = (next + 1) & mask_) {
      const std::size_t home = buckets_[next].tag & mask_;
      if (((next - home) & mask_) >= ((next - b) & mask_)) {
        buckets_[b] = buckets_[next];
        b = next;
      }
    }
    buckets_[b] = Bucket{};
    --count_;
    if (buckets_.size() > 16 && 8 * count_ < buckets_.size()) Resize(buckets_.size() / 2);
  }

  /// Renames every stored slot s to old_to_new[s] (the owner compacted its voxel array).
  void RemapSlots(const std::vector<std::uint32_t>& old_to_new) {
    for (Bucket& e : buckets_) {
      if (e.slot != kNone) e.slot = old_to_new[e.slot];
    }
  }

  std::size_t size() const { return count_; }
  /// Heap bytes held.
  std::size_t Bytes() const { return buckets_.capacity() * sizeof(Bucket); }

 private:
  struct Bucket {
    std::uint32_t tag = 0;      // low 32 bits of Hash(key); its low bits give the home bucket
    std::uint32_t slot = kNone;  // kNone: empty bucket
  };

  void Place(const Bucket& e) {
    std::size_t b = e.tag & mask_;
    while (buckets_[b].slot != kNone) b = (b + 1) & mask_;
    buckets_[b] = e;
  }
  void Resize(std::size_t n) {
    std::vector<Bucket> old;
    old.swap(buckets_);
    buckets_.assign(n, Bucket{});
    buckets_.shrink_to_fit();
    mask_ = n - 1;
    for (const Bucket& e : old) {
      if (e.slot != kNone) Place(e);
    }
  }

  std::vector<Bucket> buckets_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
};

}  // namespace sextant::map
