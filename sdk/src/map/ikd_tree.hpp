// Incremental k-d tree after FAST-LIO2's ikd-Tree (Xu et al., 2022, section V), written from the
// paper: on-tree downsampling, lazy box-wise delete with labels, alpha-balanced / alpha-deleted
// re-balancing, parallel rebuild of large sub-trees with an operation log, exact kNN.
#pragma once

#include <memory>
#include <vector>

#include "map/ikd_node_pool.hpp"
#include "map/ikd_rebuild_worker.hpp"
#include "map/map_config.hpp"
#include "map/map_geometry.hpp"
#include "map/point_map.hpp"

namespace sextant::map {

/// Fixed-point bits of IkdAlphaFilter.
inline constexpr int kIkdAlphaFilterBits = 20;
/// alpha in units of 2^-kIkdAlphaFilterBits, rounded down from alpha * (1 - 2^-30): for integers
/// x, y below 2^32, (x << kIkdAlphaFilterBits) < filter * y proves double(x) < double(alpha) *
/// double(y) (that product is at most 2^-53 relative below the exact one), the balance criteria's
/// test. 0 (no filter) for alpha outside [0, 2048], where the products could overflow.
std::uint64_t IkdAlphaFilter(float alpha);

/// The ikd-Tree. Exact: every search equals the brute-force answer bit for bit, so results depend
/// only on the operation sequence, never on the tree's shape or on when rebuilds finish.
///
/// Thread-safety: as PointMap. The parallel rebuild worker works on a private copy; its result is
/// spliced in by the next non-const call (or Sync()), in the caller's thread.
class IkdTree final : public PointMap {
 public:
  explicit IkdTree(const IkdTreeConfig& config = {});
  ~IkdTree() override;

  void Insert(const MapPoint* points, std::size_t count) override;
  void InsertDownsampled(const MapPoint* points, std::size_t count, float resolution) override;
  /// Cubes a hint covers are not searched: their stored points are the hint's.
  void InsertDownsampledHinted(const MapPoint* points, std::size_t count, float resolution,
                               const NearbyHint* hints) override;
  std::size_t DeleteBox(const Box& box) override;
  std::size_t DeletePoints(const MapPoint* points, std::size_t count) override;
  void Knn(const MapPoint& query, std::size_t k, float max_dist,
           std::vector<Neighbor>& out) const override;
  void Radius(const MapPoint& query, float radius, std::vector<Neighbor>& out) const override;
  void BoxSearch(const Box& box, std::vector<MapEntry>& out) const override;
  void Flatten(std::vector<MapEntry>& out) const override;
  std::size_t ValidSize() const override;
  std::size_t StoredSize() const override;
  bool Bounds(Box& out) const override;
  std::size_t MemoryUsage() const override;
  MapCounters Counters() const override { return counters_; }
  void Sync() override;
  bool KeepsNearestToCubeCentre() const override { return true; }

  /// Height of the tree (tests: the balance criteria keep it logarithmic).
  std::size_t Height() const;
  /// Checks every stored attribute against a recomputation; false on the first mismatch.
  bool CheckInvariants() const;
  /// The node pool's occupancy (tests: its footprint follows the live nodes).
  struct PoolStats {
    std::size_t live_nodes = 0;  ///< nodes allocated (valid, deleted and not yet reclaimed)
    std::size_t held_nodes = 0;  ///< node slots in the chunks held now
    std::size_t peak_held_nodes = 0;  ///< most slots held at once since ResetPoolPeak()
  };
  PoolStats Pool() const;
  void ResetPoolPeak() { pool_.ResetPeak(); }

 private:
  /// A deletion predicate: inside `box`, and optionally in cube `key`, not point `except`, only
  /// point `only`.
  struct Region {
    Box box;
    CubeKey key;
    float res = 0.0F;
    PointId except = 0;
    PointId only = 0;
    bool use_cube = false;
    bool use_except = false;
    bool use_only = false;
    bool point_only = false;  // a point-wise delete (box {p, p}, no cube or except): boxes are not re-coded
  };
  /// One modification, recorded while a parallel rebuild runs, replayed onto its result.
  struct LoggedOp {
    bool is_insert = false;
    MapEntry entry;
    Region region;
  };
  struct Candidate {
    std::uint32_t node = kNilNode;
    std::vector<std::uint32_t> path;  // ancestors, root first
    bool inside_job = false;
  };

  /// The pool is compacted when more than live / kCompactDivisor of its nodes are free.
  static constexpr std::size_t kCompactDivisor = 8;

  // Primitive operations (each followed by MaybeRebalance()).
  void InsertEntry(const MapEntry& e);
  std::size_t DeleteRegion(const Region& r);
  void DownsampleCube(const CubeKey& key, float res, const MapEntry& best, const NearbyHint* hint);
  void InsertDownsampledBatch(const MapPoint* points, std::size_t count, float resolution,
                              const NearbyHint* hints);
  static Region PointRegion(const MapEntry& e);
  void RemoveEntry(const MapEntry& e);
  bool ReplaceEntry(const MapEntry& old, const MapEntry& fresh);
  std::uint32_t FindRec(std::uint32_t n, const MapEntry& e);

  // Recursions.
  std::uint32_t NewLeaf(const MapEntry& e, std::uint8_t axis);
  void InsertAt(std::uint32_t& root, const MapEntry& e);
  void DescentPath(std::uint32_t root, std::uint32_t n, const MapPoint& p,
                   std::vector<std::uint32_t>& out) const;
  void DeleteRec(std::uint32_t n, const Region& r, std::size_t& removed);
  void DeleteFrom(std::uint32_t n, const Region& r, std::size_t& removed);
  /// DeleteRec for a point region r, its point also as p.
  void DeletePointAt(std::uint32_t n, const Region& r, const QueryPoint& p, std::size_t& removed);
  void DeletePointRec(std::uint32_t n, const Region& r, const QueryPoint& p, std::size_t& removed);
  /// Searches the sub-tree at `node`, its box already tested.
  void KnnRec(const IkdNode* node, const QueryPoint& q, KBest& best) const;
  bool KnnFirstStep(const IkdNode*& node, const QueryPoint& q, KBest& best) const;
  /// Offers the node's point if it is not deleted.
  static void OfferNode(const IkdNode& node, const QueryPoint& q, KBest& best) {
    if ((node.flags & kNodeDeleted) == 0) best.Offer(node.p, node.Dist2To(q), node.id());
  }
  void RadiusRec(std::uint32_t n, const MapPoint& q, float r2, std::vector<Neighbor>& out) const;
  void BoxRec(std::uint32_t n, const Box& b, std::vector<MapEntry>& out) const;
  void CollectValid(std::uint32_t n, std::vector<MapEntry>& out) const;
  void BoundsRec(std::uint32_t n, Box& acc) const;
  void FreeRec(std::uint32_t n);
  std::uint32_t Materialize(const std::vector<MapEntry>& e, const std::vector<std::uint8_t>& axes);
  std::uint32_t RecycledRun(std::uint32_t want) const;
  std::uint32_t TakeRecycled(std::uint32_t count);
  void CollectNodes(std::uint32_t n, std::vector<std::uint32_t>& out) const;
  std::uint32_t MaterializeRange(const std::vector<MapEntry>& e,
                                 const std::vector<std::uint8_t>& axes, std::size_t a, std::size_t b);
  std::uint32_t MaterializeAt(const std::vector<MapEntry>& e, const std::vector<std::uint8_t>& axes,
                              std::size_t a, std::size_t b, std::uint32_t first);
  bool CheckPacked(std::uint32_t n) const;

  std::size_t HeightRec(std::uint32_t n) const;
  bool CheckRec(std::uint32_t n, Box& exact) const;

  // Node attributes.
  void Update(std::uint32_t n);
  void PushDown(std::uint32_t n);
  void MarkTreeDeleted(std::uint32_t n);
  /// alpha-balanced (given the bigger child's size) or alpha-deleted. Inline: once per path level.
  /// Almost every node on a path is far from both criteria: an integer test proves that first.
  bool ViolatesSizes(const IkdNode& node, std::uint32_t bigger_child) const {
    if (node.size < config_.balance_min_size) return false;
    if ((std::uint64_t{bigger_child} << kFilterBits) < balance_filter_ * (node.size - 1U) &&
        (std::uint64_t{node.invalid} << kFilterBits) < delete_filter_ * node.size) {
      return false;
    }
    return ViolatesExact(node, bigger_child);
  }
  /// The criteria in double, as the paper states them (the rare nodes the filter leaves).
  bool ViolatesExact(const IkdNode& node, std::uint32_t bigger_child) const;
  static constexpr int kFilterBits = kIkdAlphaFilterBits;
  /// ViolatesSizes with the children's sizes read. Inline: once per level of a delete's path.
  bool Violates(const IkdNode& node) const {
    if (node.size < config_.balance_min_size) return false;
    const std::uint32_t ls = node.left == kNilNode ? 0U : pool_[node.left].size;
    const std::uint32_t rs = node.right == kNilNode ? 0U : pool_[node.right].size;
    return ViolatesSizes(node, ls > rs ? ls : rs);
  }
  /// Notes n as the candidate if it violates a criterion and can be rebuilt now. Inline: the
  /// first tests are all that nearly every call runs.
  void NoteCandidate(std::uint32_t n) {
    if (!recording_ || config_.rebuild_mode == RebuildMode::kNone) return;
    if (Violates(pool_[n])) NoteViolator(n);
  }
  void NoteViolator(std::uint32_t n);
  bool Actionable(const IkdNode& node, bool inside_job) const;

  // Rebuilding.
  void MaybeRebalance();
  void RebuildInline(std::uint32_t n, const std::vector<std::uint32_t>& path);
  void SpawnRebuild(std::uint32_t n, const std::vector<std::uint32_t>& path);
  void PollRebuild(bool wait);
  void PushDownPath(const std::vector<std::uint32_t>& path);
  std::uint32_t* DetachSubtree(const std::vector<std::uint32_t>& path, std::uint32_t old_root);
  void AttachSubtree(const std::vector<std::uint32_t>& path, std::uint32_t* link,
                     std::uint32_t new_root);

  // Compaction (ikd_tree_compact.cpp).
  void MaybeCompact();
  std::uint32_t PruneRec(std::uint32_t n);
  std::uint32_t RelocateRec(std::uint32_t n);
  void RelocateChildren(std::uint32_t i, std::uint8_t which);
  std::uint32_t MoveNode(std::uint32_t n);
  std::uint32_t MoveBlock(std::uint32_t n, std::uint32_t pack);
  std::uint32_t CopyUnitRec(std::uint32_t n, std::uint32_t& next);
  bool JobActive() const { return job_ != nullptr; }

  IkdTreeConfig config_;
  std::uint64_t balance_filter_ = 0;  // IkdAlphaFilter(alpha_balance)
  std::uint64_t delete_filter_ = 0;   // IkdAlphaFilter(alpha_delete)
  IkdNodePool pool_;
  std::size_t next_compaction_free_ = 0;  // free slots needed before the next compaction
  std::uint32_t root_ = kNilNode;
  PointId next_id_ = 0;
  MapCounters counters_;

  std::vector<std::uint32_t> path_;  // recursion stack of the running primitive
  Candidate candidate_;              // highest sub-tree violating a criterion in that primitive
  bool recording_ = true;            // false while replaying the log

  std::shared_ptr<RebuildJob> job_;      // the parallel rebuild in flight, if any
  std::uint32_t job_root_ = kNilNode;    // the sub-tree it replaces
  std::vector<std::uint32_t> job_path_;  // that sub-tree's ancestors, root first
  std::vector<LoggedOp> log_;            // operations since the snapshot
  std::unique_ptr<RebuildWorker> worker_;

  std::vector<std::uint32_t> recycle_;   // slots of the sub-tree being replaced, ascending
  std::size_t recycle_pos_ = 0;          // the first not yet reused
  std::vector<MapEntry> scratch_;        // reused buffers (no allocation per call)
  std::vector<std::uint8_t> scratch_axes_;
  std::vector<MapEntry> cube_hits_;
  struct KeyedEntry {
    CubeKey key;
    MapEntry e;
  };
  std::vector<KeyedEntry> batch_;
};

}  // namespace sextant::map
