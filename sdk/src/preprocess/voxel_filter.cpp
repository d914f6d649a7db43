#include "preprocess/voxel_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sextant::preprocess {
namespace {

struct Keyed {
  std::int64_t key;
  float dist2;         // to the voxel centre
  std::uint32_t index;
};

// Packs three 21-bit voxel coordinates (±1 048 575 voxels per axis) into one key.
std::int64_t VoxelKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t kBias = 1 << 20;
  constexpr std::int64_t kMask = (1 << 21) - 1;
  return (((x + kBias) & kMask) << 42) | (((y + kBias) & kMask) << 21) | ((z + kBias) & kMask);
}

// floor(v) as an integer for finite |v| < 2^62, without the libm call std::floor becomes on
// x86-64's baseline ISA (no SSE4.1 round): the same value, a fraction of the cost per point.
std::int64_t FloorToInt(float v) {
  const auto i = static_cast<std::int64_t>(v);  // truncates toward zero
  return static_cast<float>(i) > v ? i - 1 : i;
}

// The best point of each voxel: nearest its centre, ties to the lower index.
bool Better(const Keyed& a, const Keyed& b) {
  if (a.dist2 != b.dist2) return a.dist2 < b.dist2;
  return a.index < b.index;
}

// An open-addressing table from voxel key to the voxel's best point so far. Which point wins a
// voxel does not depend on the insertion order (Better is a total order), and the kept indices
// are sorted at the end, so the result is the same as a sort by (key, dist2, index) would give.
class VoxelTable {
 public:
  // Starts small and doubles at half load: a scan has far fewer voxels than points, and a
  // table that fits the cache is what makes this fast.
  VoxelTable() { slots_.assign(1024, Keyed{0, 0.0F, kEmpty}); }
  void Offer(const Keyed& k) {
    Keyed& s = Find(k.key);
    if (s.index == kEmpty) {
      s = k;
      if (2 * ++used_ > slots_.size()) Grow();
    } else if (Better(k, s)) {
      s = k;
    }
  }
  std::vector<std::uint32_t> SortedIndices() const {
    std::vector<std::uint32_t> kept;
    for (const Keyed& s : slots_) {
      if (s.index != kEmpty) kept.push_back(s.index);
    }
    std::sort(kept.begin(), kept.end());
    return kept;
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFU;
  Keyed& Find(std::int64_t key) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t slot = Hash(key) & mask;
    while (slots_[slot].index != kEmpty && slots_[slot].key != key) slot = (slot + 1) & mask;
    return slots_[slot];
  }
  void Grow() {
    std::vector<Keyed> old(2 * slots_.size(), Keyed{0, 0.0F, kEmpty});
    old.swap(slots_);
    for (const Keyed& k : old) {
      if (k.index != kEmpty) Find(k.key) = k;
    }
  }
  static std::size_t Hash(std::int64_t key) {
    std::uint64_t h = static_cast<std::uint64_t>(key);  // splitmix64's finalizer: every key bit reaches the low bits
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ULL;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
  std::vector<Keyed> slots_;
  std::size_t used_ = 0;
};

}  // namespace

std::vector<std::uint32_t> VoxelDownsample(const std::vector<Eigen::Vector3f>& points, float leaf) {
  std::vector<std::uint32_t> kept;
  if (!(leaf > 0.0F)) {
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      if (points[i].allFinite()) kept.push_back(i);
    }
    return kept;
  }
  VoxelTable table;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) continue;
    const Eigen::Vector3f scaled = p / leaf;
    const std::int64_t cx = FloorToInt(scaled.x());
    const std::int64_t cy = FloorToInt(scaled.y());
    const std::int64_t cz = FloorToInt(scaled.z());
    const Eigen::Vector3f cell(static_cast<float>(cx), static_cast<float>(cy), static_cast<float>(cz));
    const Eigen::Vector3f centre = (cell.array() + 0.5F) * leaf;
    table.Offer({VoxelKey(cx, cy, cz), (p - centre).squaredNorm(), i});
  }
  return table.SortedIndices();
}

}  // namespace sextant::preprocess
