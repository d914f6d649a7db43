// Node storage of the ikd-Tree: fixed-size chunks (addresses never move, so references stay
// valid while the tree grows), 32-bit indices instead of pointers, an intrusive free list.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "map/ikd_box_code.hpp"
#include "map/map_geometry.hpp"
#include "map/point_map.hpp"

namespace sextant::map {

inline constexpr std::uint32_t kNilNode = 0xFFFFFFFFU;

/// A search's or an insert's point, with SSE2 also in lanes 0..2 (lane 3: 0): built once per
/// search or descent, kept in a register (a reference to the caller's point would be re-read after
/// every store, and the lanes rebuilt for every node).
struct QueryPoint {
  explicit QueryPoint(const MapPoint& q) : p(q) {
#if defined(__SSE2__)
    v = _mm_set_ps(0.0F, q.z, q.y, q.x);
#endif
  }
  MapPoint p;
#if defined(__SSE2__)
  __m128 v;
#endif
};

/// One tree node holding one point: 48 bytes.
/// The first 32 bytes (range, size, invalid, p) are what a parent reads to prune a child (the
/// range is coded relative to p); the rest is what a visit reads.
struct IkdNode {
  BoxCode range;                     ///< bounds of the valid points below, rel. to p (see box())
  std::uint32_t size = 1;            ///< nodes in this sub-tree, deleted ones included
  std::uint32_t invalid = 0;         ///< deleted nodes in this sub-tree
  MapPoint p;                        ///< the node's point
  std::uint32_t left = kNilNode;     ///< child inserts below p[axis] go to (free list: next)
  std::uint32_t right = kNilNode;    ///< child the other inserts go to (a replaced p may not split them)
  std::uint32_t id_lo = 0;           ///< low 32 bits of the point id
  std::uint16_t id_hi = 0;           ///< bits 32..47 of the point id
  std::uint8_t axis_bits = 0;        ///< split axis 0..2 | kEscapeLeft | kEscapeRight
  std::uint8_t flags = 0;            ///< kNodeDeleted | kNodeTreeDeleted | pack << kPackShift

  std::uint8_t axis() const { return static_cast<std::uint8_t>(axis_bits & 3U); }
  /// A box containing every valid point of the sub-tree (conservative: up to ~0.4 % of each
  /// face's offset from p looser than the tight box; empty: min > max).
  Box box() const { return DecodeBox(range, p); }
  /// BoxDist2(box(), q), bit for bit (same per-axis operations, same summation order).
  float BoxDist2To(const MapPoint& q) const { return BoxDist2To(QueryPoint(q)); }
  float BoxDist2To(const QueryPoint& q) const;
  /// Dist2(q.p, p), bit for bit (the same products, summed in the same order).
  float Dist2To(const QueryPoint& q) const;
  /// Whether box() contains q (exactly as InBox(box(), q)).
  bool BoxContains(const MapPoint& q) const;
  /// Whether box() and b overlap, and whether box() lies inside b (closed boxes, as box()).
  struct Relation {
    bool intersects = false;  ///< some point in both
    bool inside = false;      ///< box() within b
  };
  Relation RelationTo(const Box& b) const;
  /// RelationTo({q.p, q.p}), bit for bit: whether box() contains the point, and is just the point.
  Relation RelationToPoint(const QueryPoint& q) const;

  PointId id() const { return (static_cast<PointId>(id_hi) << 32U) | id_lo; }
  void set_id(PointId v) {
    id_lo = static_cast<std::uint32_t>(v);
    id_hi = static_cast<std::uint16_t>(v >> 32U);
  }
  /// Size of this node's block (see kPackShift); 0: not the root of a block.
  std::uint32_t pack() const;
  void set_pack(std::uint32_t v);
};
static_assert(sizeof(IkdNode) == 48, "48 bytes per node keeps the map under 64 B per valid point");

inline constexpr std::uint8_t kNodeDeleted = 1U;      // this node's point is deleted
inline constexpr std::uint8_t kNodeTreeDeleted = 2U;  // lazy label: the whole sub-tree is deleted
// Blocks: a sub-tree built (or compacted) in pre-order on consecutive indices has its build-time
// nodes at exactly [n, n + pack) for every node n inside it. Inserts hang new nodes off a block
// (children outside the range: "escapes") without breaking it; splicing a rebuilt sub-tree in
// clears the pack of every ancestor. Blocks keep a sub-tree's nodes on few cache lines and let a
// compaction move them as one run. pack <= kPackMax.
inline constexpr std::uint32_t kPackShift = 2;
inline constexpr std::uint32_t kPackMax = 63;
inline constexpr std::uint8_t kLabelMask = kNodeDeleted | kNodeTreeDeleted;
// Escape bits (in axis_bits): the left / right child was linked after the build, outside this
// node's block. Compaction reads these instead of comparing both child indices to the range.
// Set whenever a child is linked outside a build (InsertAt); builds and copies write 0.
inline constexpr std::uint8_t kEscapeLeft = 4U;
inline constexpr std::uint8_t kEscapeRight = 8U;

// The pruning test of every search step. With SSE2 the six codes are widened to floats by two
// unpacks (a code is the upper half of a float) and the three axes are done at once: half the
// instructions of the scalar form. Lane 3 (neighbouring fields) is masked to zero.
#if defined(__SSE2__)
namespace ikd_simd {
/// min and max faces of the node's decoded box in lanes 0..2 (lane 3: 0).
struct Faces {
  __m128 lo;
  __m128 hi;
};
/// The node's point in lanes 0..2 (lane 3: 0).
inline __m128 PointLanes(const char* node) {
  const __m128 keep3 = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
  return _mm_and_ps(_mm_loadu_ps(reinterpret_cast<const float*>(node + 20)), keep3);
}
inline Faces DecodeFaces(const char* node) {
  const __m128i zero = _mm_setzero_si128();
  const __m128 keep3 = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
  const __m128i min_codes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(node));
  const __m128i max_codes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(node + 6));
  const __m128 min_off = _mm_and_ps(_mm_castsi128_ps(_mm_unpacklo_epi16(zero, min_codes)), keep3);
  const __m128 max_off = _mm_and_ps(_mm_castsi128_ps(_mm_unpacklo_epi16(zero, max_codes)), keep3);
  const __m128 ref = _mm_and_ps(_mm_loadu_ps(reinterpret_cast<const float*>(node + 20)), keep3);
  return {_mm_add_ps(ref, min_off), _mm_add_ps(ref, max_off)};
}
}  // namespace ikd_simd
#endif

inline float IkdNode::BoxDist2To(const QueryPoint& q) const {
#if defined(__SSE2__)
  static_assert(offsetof(IkdNode, range) == 0 && offsetof(IkdNode, p) == 20,
                "the loads below read [0, 16), [6, 22) and [20, 36) of the node");
  const ikd_simd::Faces f = ikd_simd::DecodeFaces(reinterpret_cast<const char*>(this));
  const __m128 d = _mm_max_ps(_mm_max_ps(_mm_sub_ps(f.lo, q.v), _mm_sub_ps(q.v, f.hi)), _mm_setzero_ps());
  const __m128 d2 = _mm_mul_ps(d, d);
  __m128 sum = _mm_add_ss(d2, _mm_shuffle_ps(d2, d2, 0x55));  // x + y
  sum = _mm_add_ss(sum, _mm_movehl_ps(d2, d2));                // + z
  return _mm_cvtss_f32(sum);
#else
  return BoxDist2(box(), q.p);
#endif
}

inline float IkdNode::Dist2To(const QueryPoint& q) const {
#if defined(__SSE2__)
  const __m128 d = _mm_sub_ps(q.v, ikd_simd::PointLanes(reinterpret_cast<const char*>(this)));
  const __m128 d2 = _mm_mul_ps(d, d);
  __m128 sum = _mm_add_ss(d2, _mm_shuffle_ps(d2, d2, 0x55));  // dx * dx + dy * dy
  sum = _mm_add_ss(sum, _mm_movehl_ps(d2, d2));                // + dz * dz
  return _mm_cvtss_f32(sum);
#else
  return Dist2(q.p, p);
#endif
}

inline bool IkdNode::BoxContains(const MapPoint& q) const {
#if defined(__SSE2__)
  const ikd_simd::Faces f = ikd_simd::DecodeFaces(reinterpret_cast<const char*>(this));
  const __m128 qv = _mm_set_ps(0.0F, q.z, q.y, q.x);
  // q >= lo and q <= hi on all lanes (lane 3: 0 >= 0 and 0 <= 0; NaN-free inputs).
  const __m128 ok = _mm_and_ps(_mm_cmpge_ps(qv, f.lo), _mm_cmple_ps(qv, f.hi));
  return _mm_movemask_ps(ok) == 0xF;
#else
  return InBox(box(), q);
#endif
}

inline IkdNode::Relation IkdNode::RelationTo(const Box& b) const {
#if defined(__SSE2__)
  const ikd_simd::Faces f = ikd_simd::DecodeFaces(reinterpret_cast<const char*>(this));
  const __m128 bmin = _mm_set_ps(0.0F, b.min.z, b.min.y, b.min.x);  // lane 3: 0 vs 0, true
  const __m128 bmax = _mm_set_ps(0.0F, b.max.z, b.max.y, b.max.x);
  const __m128 meets = _mm_and_ps(_mm_cmple_ps(f.lo, bmax), _mm_cmpge_ps(f.hi, bmin));
  const __m128 within = _mm_and_ps(_mm_cmpge_ps(f.lo, bmin), _mm_cmple_ps(f.hi, bmax));
  return {_mm_movemask_ps(meets) == 0xF, _mm_movemask_ps(within) == 0xF};
#else
  const Box a = box();
  const bool meets = a.min.x <= b.max.x && a.max.x >= b.min.x && a.min.y <= b.max.y &&
                     a.max.y >= b.min.y && a.min.z <= b.max.z && a.max.z >= b.min.z;
  const bool within = a.min.x >= b.min.x && a.max.x <= b.max.x && a.min.y >= b.min.y &&
                      a.max.y <= b.max.y && a.min.z >= b.min.z && a.max.z <= b.max.z;
  return {meets, within};
#endif
}

inline IkdNode::Relation IkdNode::RelationToPoint(const QueryPoint& q) const {
#if defined(__SSE2__)
  const ikd_simd::Faces f = ikd_simd::DecodeFaces(reinterpret_cast<const char*>(this));
  const __m128 meets = _mm_and_ps(_mm_cmple_ps(f.lo, q.v), _mm_cmpge_ps(f.hi, q.v));
  const __m128 within = _mm_and_ps(_mm_cmpge_ps(f.lo, q.v), _mm_cmple_ps(f.hi, q.v));
  return {_mm_movemask_ps(meets) == 0xF, _mm_movemask_ps(within) == 0xF};
#else
  return RelationTo(Box{q.p, q.p});
#endif
}

inline std::uint32_t IkdNode::pack() const { return static_cast<std::uint32_t>(flags) >> kPackShift; }
inline void IkdNode::set_pack(std::uint32_t v) {
  const std::uint32_t bits = v <= kPackMax ? v : 0U;
  flags = static_cast<std::uint8_t>((flags & kLabelMask) | (bits << kPackShift));
}

/// Chunked node allocator whose footprint follows the live nodes.
///
/// Every chunk has its own free list and live count. Single nodes (inserted leaves, the upper
/// levels of a rebuilt sub-tree) come from the free lists first; runs of consecutive indices (a
/// rebuilt sub-tree's blocks, at most one chunk) come from the "bump" chunk, which is the
/// lowest-numbered released chunk slot when a new one is needed. A chunk whose last live node is
/// freed goes back to the allocator at once. A compaction (IkdTree) marks the emptiest chunks as
/// victims, moves their live nodes elsewhere and so releases them one by one: the pool never
/// holds a second copy of the tree. All choices are by index order: deterministic.
///
/// Thread-safety: none (owned by one tree).
class IkdNodePool {
 public:
  static constexpr std::uint32_t kChunkBits = 10;
  static constexpr std::uint32_t kChunkSize = 1U << kChunkBits;

  static std::uint32_t ChunkOf(std::uint32_t i) { return i >> kChunkBits; }
  /// Whether nodes [first, first + count) lie in one chunk (then they are one plain array).
  static bool OneChunk(std::uint32_t first, std::uint32_t count) {
    return (first >> kChunkBits) == ((first + count - 1) >> kChunkBits);
  }
  IkdNode& operator[](std::uint32_t i) { return nodes_[i >> kChunkBits][i & (kChunkSize - 1)]; }
  const IkdNode& operator[](std::uint32_t i) const {
    return nodes_[i >> kChunkBits][i & (kChunkSize - 1)];
  }

  /// One node: a free slot of a non-victim chunk if there is one, else from the bump chunk.
  std::uint32_t Alloc() {
    while (!with_free_.empty()) {
      Chunk& c = info_[with_free_.back()];
      if (c.free_count == 0 || c.victim) {  // stale entry: emptied, released or being evacuated
        c.listed = false;
        with_free_.pop_back();
        continue;
      }
      const std::uint32_t i = c.free_head;
      c.free_head = (*this)[i].left;
      --c.free_count;
      ++c.live;
      ++live_count_;
      return i;
    }
    return AllocRun(1);
  }
  /// `count` (1..kChunkSize) consecutive indices inside one chunk, from the bump chunk.
  std::uint32_t AllocRun(std::uint32_t count) {
    if (bump_ == kNilNode || (bump_ & (kChunkSize - 1)) + count > kChunkSize) {
      OpenBumpChunk();
    }
    const std::uint32_t first = bump_;
    bump_ += count;
    info_[ChunkOf(first)].live += count;
    live_count_ += count;
    if ((bump_ & (kChunkSize - 1)) == 0) bump_ = kNilNode;  // chunk full: next run opens another
    return first;
  }
  void Free(std::uint32_t i) {
    const std::uint32_t ci = ChunkOf(i);
    Chunk& c = info_[ci];
    (*this)[i].left = c.free_head;
    c.free_head = i;
    ++c.free_count;
    --c.live;
    --live_count_;
    if (c.live == 0) {
      if (IsBumpChunk(ci)) bump_ = kNilNode;
      Release(ci);
    } else if (!c.listed && !c.victim) {
      c.listed = true;
      with_free_.push_back(ci);
    }
  }
  /// Slots held but not live (free lists and the bump chunk's unused tail).
  std::size_t FreeCount() const { return held_chunks_ * std::size_t{kChunkSize} - live_count_; }
  std::size_t LiveCount() const { return live_count_; }
  std::size_t Bytes() const {
    return held_chunks_ * (kChunkSize * sizeof(IkdNode)) +
           nodes_.capacity() * sizeof(std::unique_ptr<IkdNode[]>) +
           info_.capacity() * sizeof(Chunk) + with_free_.capacity() * sizeof(std::uint32_t);
  }
  /// Chunks holding memory now, and the most held since ResetPeak().
  std::size_t HeldChunks() const { return held_chunks_; }
  std::size_t PeakChunks() const { return peak_chunks_; }
  void ResetPeak() { peak_chunks_ = held_chunks_; }

  /// Compaction, step 1: marks the emptiest chunks (fewest live nodes, then lowest index; never
  /// the bump chunk) as victims until at most `target_free` free slots stay outside them or their
  /// live nodes would exceed `move_budget`. Returns the number of victims.
  std::size_t MarkVictims(std::size_t target_free, std::size_t move_budget);
  bool IsVictim(std::uint32_t i) const { return info_[ChunkOf(i)].victim; }
  /// Compaction, step 2 (after every live node of the victims was moved): clears the marks.
  /// Returns false if a victim still holds live nodes (a bug; the chunk is simply kept).
  bool EndEvacuation();

 private:
  struct Chunk {
    std::uint32_t live = 0;            ///< allocated nodes in the chunk
    std::uint32_t free_head = kNilNode;  ///< the chunk's free list (through IkdNode::left)
    std::uint32_t free_count = 0;      ///< nodes on that list
    bool listed = false;               ///< in with_free_
    bool victim = false;               ///< being evacuated by a compaction
  };
  bool IsBumpChunk(std::uint32_t chunk) const { return bump_ != kNilNode && ChunkOf(bump_) == chunk; }
  void OpenBumpChunk();
  void Release(std::uint32_t chunk);

  std::vector<std::unique_ptr<IkdNode[]>> nodes_;  // null: released slot (hot: read per node)
  std::vector<Chunk> info_;                        // per chunk slot
  std::vector<std::uint32_t> with_free_;           // chunks that may have free slots (a stack)
  std::uint32_t bump_ = kNilNode;                  // next index of the bump chunk, if any
  std::size_t held_chunks_ = 0;
  std::size_t peak_chunks_ = 0;
  std::size_t live_count_ = 0;
};

}  // namespace sextant::map
