// ikd-Tree compaction: the node pool's footprint follows the live nodes without ever holding a
// second copy of the tree. Two passes, both in the caller's thread and in tree order, so the
// layout is a function of the operation sequence (and of when parallel rebuilds were swapped in;
// no query result depends on the layout).
#include <algorithm>

#include "map/ikd_tree.hpp"

namespace sextant::map {

// Rebuilds free their sub-tree's nodes into the pool; when more than live / kCompactDivisor slots
// are free: (1) sub-trees with nothing valid left (lazily deleted ones no rebuild has reached) are
// freed; (2) the emptiest chunks are evacuated: their live nodes move elsewhere (a block as one
// run, other nodes to free slots), and each chunk goes back to the allocator as its last node leaves. At
// most max(live / kCompactDivisor, one chunk) nodes move per compaction, so the pool grows by at
// most that much while it runs; the next one waits for live / 64 more free slots, which bounds the
// moves per freed node.
void IkdTree::MaybeCompact() {
  if (JobActive()) return;
  const std::size_t free = pool_.FreeCount();
  if (free < IkdNodePool::kChunkSize || free <= pool_.LiveCount() / kCompactDivisor ||
      free < next_compaction_free_) {
    return;
  }
  if (root_ != kNilNode) root_ = PruneRec(root_);
  const std::size_t live = pool_.LiveCount();
  const std::size_t budget = std::max<std::size_t>(live / kCompactDivisor, IkdNodePool::kChunkSize);
  if (pool_.MarkVictims(0, budget) > 0) {
    if (root_ != kNilNode) root_ = RelocateRec(root_);
    pool_.EndEvacuation();  // a victim still live would simply be kept (CheckInvariants: none)
  }
  // A compaction that ran out of budget above the trigger level goes on at the next chance;
  // otherwise the next one waits for more free slots (bounding the moves per freed node).
  const std::size_t left = pool_.FreeCount();
  next_compaction_free_ =
      left > live / kCompactDivisor ? 0 : left + std::max<std::size_t>(live / 64, IkdNodePool::kChunkSize);
  ++counters_.compactions;
}

// Frees every sub-tree with nothing valid and recounts the sizes above it (boxes cover valid
// points only: they stay). A block that lost a node is no longer one: its pack is cleared, and so
// is the pack of every block around it (a block's nodes all head blocks; see kPackShift).
std::uint32_t IkdTree::PruneRec(std::uint32_t n) {
  IkdNode& node = pool_[n];
  if (node.invalid == node.size) {
    FreeRec(n);
    return kNilNode;
  }
  const std::uint32_t own = (node.flags & kNodeDeleted) != 0 ? 1U : 0U;
  if (node.invalid == own) return n;  // nothing deleted below: the common case, not entered
  const std::uint32_t end = n + node.pack();
  bool broken = false;
  node.size = 1;
  node.invalid = own;
  for (std::uint32_t* link : {&node.left, &node.right}) {
    if (*link == kNilNode) continue;
    const bool in_block = *link > n && *link < end;
    const IkdNode& child = pool_[*link];
    if (child.invalid == 0) {  // nothing deleted below: kept whole (PruneRec's early return)
      broken = broken || (in_block && child.pack() == 0);
      node.size += child.size;
      continue;
    }
    const std::uint32_t kept = PruneRec(*link);
    if (kept == kNilNode) {
      node.axis_bits = static_cast<std::uint8_t>(
          node.axis_bits & ~(link == &node.left ? kEscapeLeft : kEscapeRight));
      *link = kNilNode;
      broken = broken || in_block;
      continue;
    }
    broken = broken || (in_block && pool_[kept].pack() == 0);
    node.size += pool_[kept].size;
    node.invalid += pool_[kept].invalid;
  }
  if (broken) node.set_pack(0);
  return n;
}

std::uint32_t IkdTree::MoveNode(std::uint32_t n) {
  const std::uint32_t to = pool_.Alloc();  // never a victim's slot
  pool_[to] = pool_[n];
  pool_.Free(n);
  return to;
}

// A block moves as one run (its in-block links shift with it; escapes stay where they are).
std::uint32_t IkdTree::MoveBlock(std::uint32_t n, std::uint32_t pack) {
  const std::uint32_t to = pool_.AllocRun(pack);
  for (std::uint32_t k = 0; k < pack; ++k) {
    IkdNode& dst = pool_[to + k];
    dst = pool_[n + k];
    for (std::uint32_t* link : {&dst.left, &dst.right}) {
      if (*link != kNilNode && *link >= n && *link < n + pack) *link = *link - n + to;
    }
  }
  for (std::uint32_t k = 0; k < pack; ++k) pool_.Free(n + k);
  return to;
}

// Pre-order of n's sub-tree (n not nil) into [next, ...): every sub-tree of the copy is a block,
// escapes are absorbed. The originals are freed as they are left, in FreeRec's order (children
// first), so the pool ends as copying and then FreeRec left it.
std::uint32_t IkdTree::CopyUnitRec(std::uint32_t n, std::uint32_t& next) {
  const std::uint32_t i = next++;
  IkdNode& dst = pool_[i];  // (a fresh slot: the recursion below writes others only)
  dst = pool_[n];
  const std::uint32_t l = dst.left == kNilNode ? kNilNode : CopyUnitRec(dst.left, next);
  const std::uint32_t r = dst.right == kNilNode ? kNilNode : CopyUnitRec(dst.right, next);
  dst.left = l;
  dst.right = r;
  dst.axis_bits = dst.axis();
  dst.set_pack(dst.size);
  pool_.Free(n);
  return i;
}

// RelocateRec on node i's children named in `which` (escape bits), relinked to their new indices.
void IkdTree::RelocateChildren(std::uint32_t i, std::uint8_t which) {
  if ((which & kEscapeLeft) != 0 && pool_[i].left != kNilNode) {
    const std::uint32_t moved = RelocateRec(pool_[i].left);
    pool_[i].left = moved;
  }
  if ((which & kEscapeRight) != 0 && pool_[i].right != kNilNode) {
    const std::uint32_t moved = RelocateRec(pool_[i].right);
    pool_[i].right = moved;
  }
}

// Moves whatever lies in a victim chunk; returns n's new index. Reached only through links from
// outside any block or from a block to an escape, so a node with a pack heads its whole block,
// which moves as one run; a node outside any block moves alone (to a free slot elsewhere).
std::uint32_t IkdTree::RelocateRec(std::uint32_t n) {
  const std::uint32_t pack = pool_[n].pack();
  if (pool_.IsVictim(n) && pack != 0 && pool_[n].size <= kPackMax) {
    // The whole sub-tree (block and escapes) fits one block: re-pack it, as a build would.
    std::uint32_t next = pool_.AllocRun(pool_[n].size);
    return CopyUnitRec(n, next);  // (frees the originals)
  }
  if (pool_.IsVictim(n)) n = pack == 0 ? MoveNode(n) : MoveBlock(n, pack);
  // A node outside any block has only separate children. Inside a block the escape bits mark
  // exactly the children outside it (CheckPacked); in-block ones moved with the block. A block
  // inside one chunk is read as an array: one byte per node, no chunk lookup.
  if (pack == 0) {
    RelocateChildren(n, kEscapeLeft | kEscapeRight);
  } else if (IkdNodePool::OneChunk(n, pack)) {
    const IkdNode* const block = &pool_[n];
    for (std::uint32_t k = 0; k < pack; ++k) {
      const std::uint8_t outside = block[k].axis_bits & (kEscapeLeft | kEscapeRight);
      if (outside != 0) RelocateChildren(n + k, outside);
    }
  } else {
    for (std::uint32_t i = n; i < n + pack; ++i) {
      const std::uint8_t outside = pool_[i].axis_bits & (kEscapeLeft | kEscapeRight);
      if (outside != 0) RelocateChildren(i, outside);
    }
  }
  return n;
}

IkdTree::PoolStats IkdTree::Pool() const {
  PoolStats s;
  s.live_nodes = pool_.LiveCount();
  s.held_nodes = pool_.HeldChunks() * IkdNodePool::kChunkSize;
  s.peak_held_nodes = pool_.PeakChunks() * IkdNodePool::kChunkSize;
  return s;
}

}  // namespace sextant::map
