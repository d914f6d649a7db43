#include "map/ikd_node_pool.hpp"

#include <algorithm>

namespace sextant::map {

// The old bump chunk's unused tail joins its free list (or the chunk goes if nothing in it is
// live); the new one is the lowest released slot, so a pool that shrank and grows again reuses
// the same index range and the allocator sees chunks of one size come and go.
void IkdNodePool::OpenBumpChunk() {
  if (bump_ != kNilNode) {
    const std::uint32_t ci = ChunkOf(bump_);
    const std::uint32_t tail = bump_;
    const std::uint32_t end = (ci + 1U) << kChunkBits;
    bump_ = kNilNode;
    Chunk& c = info_[ci];
    if (c.live == 0) {
      Release(ci);
    } else {
      for (std::uint32_t i = end; i > tail; --i) {  // pushed high to low: popped low to high
        (*this)[i - 1].left = c.free_head;
        c.free_head = i - 1;
        ++c.free_count;
      }
      if (!c.listed) {
        c.listed = true;
        with_free_.push_back(ci);
      }
    }
  }
  std::uint32_t slot = 0;
  while (slot < nodes_.size() && nodes_[slot] != nullptr) ++slot;
  if (slot == nodes_.size()) {
    nodes_.emplace_back();
    info_.emplace_back();
  }
  nodes_[slot] = std::make_unique<IkdNode[]>(kChunkSize);
  info_[slot] = Chunk{};
  ++held_chunks_;
  peak_chunks_ = std::max(peak_chunks_, held_chunks_);
  bump_ = slot << kChunkBits;
}

void IkdNodePool::Release(std::uint32_t chunk) {
  if (info_[chunk].listed) {
    with_free_.erase(std::find(with_free_.begin(), with_free_.end(), chunk));
  }
  nodes_[chunk].reset();
  info_[chunk] = Chunk{};
  --held_chunks_;
  // Trailing released slots are dropped so the index space shrinks with the pool.
  while (!nodes_.empty() && nodes_.back() == nullptr) {
    nodes_.pop_back();
    info_.pop_back();
  }
}

std::size_t IkdNodePool::MarkVictims(std::size_t target_free, std::size_t move_budget) {
  std::vector<std::uint32_t> order;
  for (std::uint32_t ci = 0; ci < nodes_.size(); ++ci) {
    if (nodes_[ci] != nullptr && !IsBumpChunk(ci)) order.push_back(ci);
  }
  std::sort(order.begin(), order.end(), [this](std::uint32_t a, std::uint32_t b) {
    return info_[a].live != info_[b].live ? info_[a].live < info_[b].live : a < b;
  });
  std::size_t outside_free = FreeCount();
  std::size_t moved = 0;
  std::size_t victims = 0;
  for (const std::uint32_t ci : order) {
    const std::uint32_t live = info_[ci].live;
    if (outside_free <= target_free || live == kChunkSize || moved + live > move_budget) break;
    info_[ci].victim = true;
    outside_free -= kChunkSize - live;
    moved += live;
    ++victims;
  }
  return victims;
}

bool IkdNodePool::EndEvacuation() {
  bool all_released = true;
  for (std::uint32_t ci = 0; ci < info_.size(); ++ci) {
    Chunk& c = info_[ci];
    if (!c.victim) continue;
    c.victim = false;
    all_released = false;
    if (c.free_count > 0 && !c.listed) {
      c.listed = true;
      with_free_.push_back(ci);
    }
  }
  return all_released;
}

}  // namespace sextant::map
