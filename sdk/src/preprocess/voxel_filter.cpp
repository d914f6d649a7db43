#include "preprocess/voxel_filter.hpp"

#include <algorithm>

namespace sextant::preprocess {
namespace {

constexpr std::uint32_t kEmptySlot = 0xFFFFFFFFU;
constexpr std::size_t kInitialSlots = 1024;

// Fibonacci hashing: the top `bits` bits of key·2⁶⁴/φ, to which every key bit contributes (a
// multiply and a shift instead of splitmix64's five steps; the kept points do not depend on it).
std::size_t SlotOf(std::int64_t key, unsigned bits) {
  const std::uint64_t h = static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ULL;
  return static_cast<std::size_t>(h >> (64U - bits));
}

unsigned Log2(std::size_t power_of_two) {
  unsigned bits = 0;
  while ((std::size_t{1} << bits) < power_of_two) ++bits;
  return bits;
}

}  // namespace

inline VoxelFilter::Slot& VoxelFilter::Find(std::int64_t key) {
  const std::size_t mask = slots_.size() - 1;
  std::size_t slot = SlotOf(key, slot_bits_);
  while (slots_[slot].index != kEmptySlot && slots_[slot].key != key) slot = (slot + 1) & mask;
  return slots_[slot];
}

// Which point wins a voxel does not depend on the insertion order: (dist2, index) is a total order.
// Offer and Find are `inline` for the per-point loop (as calls they cost a tenth of it).
inline void VoxelFilter::Offer(const Slot& s) {
  Slot& slot = Find(s.key);
  if (slot.index == kEmptySlot) {
    slot = s;
    used_.push_back(static_cast<std::uint32_t>(&slot - slots_.data()));
    if (2 * used_.size() > slots_.size()) Grow();
  } else if (s.dist2 < slot.dist2 || (s.dist2 == slot.dist2 && s.index < slot.index)) {
    slot = s;
  }
}

// Doubles the table (at half load) and re-files this scan's voxels; the size is kept for the
// next scans, which then never grow unless they hold more voxels.
void VoxelFilter::Grow() {
  std::vector<Slot> old(2 * slots_.size(), Slot{0, 0.0F, kEmptySlot});
  old.swap(slots_);
  slot_bits_ = Log2(slots_.size());
  for (std::uint32_t& u : used_) {
    Slot& s = Find(old[u].key);
    s = old[u];
    u = static_cast<std::uint32_t>(&s - slots_.data());
  }
}

// Empties only the slots this scan filled: no pass over the whole table.
void VoxelFilter::Start() {
  if (slots_.empty()) {
    slots_.assign(kInitialSlots, Slot{0, 0.0F, kEmptySlot});
    slot_bits_ = Log2(kInitialSlots);
  }
  for (std::uint32_t u : used_) slots_[u].index = kEmptySlot;
  used_.clear();
}

void VoxelFilter::Downsample(const std::vector<Eigen::Vector3f>& points, float leaf,
                             std::vector<std::uint32_t>* kept) {
  kept->clear();
  if (!(leaf > 0.0F)) {
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      if (points[i].allFinite()) kept->push_back(i);
    }
    return;
  }
  Start();
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const VoxelCell c = VoxelCellOf(points[i], leaf);
    if (c.key != kNoVoxel) Offer({c.key, c.dist2, i});
  }
  CollectAscending(points.size(), kept);
}

void VoxelFilter::OfferCells(const std::vector<VoxelCell>& cells, std::size_t begin, std::size_t end,
                             std::size_t part, std::size_t parts) {
  for (std::size_t i = begin; i < end; ++i) {
    const VoxelCell& c = cells[i];
    if (c.key == kNoVoxel || (parts > 1 && VoxelPart(c.key, parts) != part)) continue;
    Offer({c.key, c.dist2, static_cast<std::uint32_t>(i)});
  }
}

void VoxelFilter::MarkWinners(std::vector<std::uint8_t>* flags) const {
  for (std::uint32_t u : used_) (*flags)[slots_[u].index] = 1;
}

// The winners in ascending order: few voxels for many points (a Livox scan) are cheaper sorted;
// many (a spinning LiDAR's) are flagged and read back in point order, without a sort.
void VoxelFilter::CollectAscending(std::size_t point_count, std::vector<std::uint32_t>* kept) {
  kept->reserve(used_.size());
  if (used_.size() * 16 < point_count) {
    for (std::uint32_t u : used_) kept->push_back(slots_[u].index);
    std::sort(kept->begin(), kept->end());
    return;
  }
  winner_.assign(point_count, 0);
  for (std::uint32_t u : used_) winner_[slots_[u].index] = 1;
  for (std::uint32_t i = 0; i < point_count; ++i) {
    if (winner_[i] != 0) kept->push_back(i);
  }
}

std::vector<std::uint32_t> VoxelDownsample(const std::vector<Eigen::Vector3f>& points, float leaf) {
  VoxelFilter filter;
  std::vector<std::uint32_t> kept;
  filter.Downsample(points, leaf, &kept);
  return kept;
}

}  // namespace sextant::preprocess
