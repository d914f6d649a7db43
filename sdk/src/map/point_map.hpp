// The one interface every incremental map implements (ikd-Tree, iVox, brute force).
// Engine-internal: not a public header.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sextant::map {

/// A map point's position in metres (world frame). Plain value.
struct MapPoint {
  float x = 0.0F;  ///< metres
  float y = 0.0F;  ///< metres
  float z = 0.0F;  ///< metres
};

/// Stable identity of a stored point: its insertion sequence number. Every point handed to
/// Insert or InsertDownsampled consumes the next id (0, 1, 2, ...), kept or not, so two maps fed
/// the same operations give every point the same id. Ties in distance are broken by it.
using PointId = std::uint64_t;

/// A stored point with its id. Plain value.
struct MapEntry {
  MapPoint p;      ///< position
  PointId id = 0;  ///< insertion sequence number
};

/// A search result: a stored point and its squared distance to the query. Plain value.
struct Neighbor {
  MapPoint p;          ///< position
  float dist2 = 0.0F;  ///< squared Euclidean distance in float, computed by Dist2(query, p)
  PointId id = 0;      ///< insertion sequence number
};

/// Axis-aligned box, closed on every side: min <= x <= max. Plain value.
struct Box {
  MapPoint min;  ///< lower corner
  MapPoint max;  ///< upper corner
};

/// What an exact nearest-neighbour search told a caller about the map around one point it is about
/// to insert with InsertDownsampledHinted: every valid map point not in the list lies at
/// Dist2(query, p) >= bound2 (float, as the search computed it). The engine keeps one per scan
/// point from the update's last kNN of it (estimator::NearbyMapPoints). Plain value.
struct NearbyHint {
  static constexpr std::size_t kCapacity = 5;  ///< FAST-LIO's 5 neighbours
  std::array<MapPoint, kCapacity> points{};    ///< the first `count` are valid, nearest first
  std::array<PointId, kCapacity> ids{};        ///< their ids (same index)
  std::size_t count = 0;                       ///< valid entries
  MapPoint query{};                            ///< where the search was made
  float bound2 = -1.0F;                        ///< m²: the unlisted points' lower bound; < 0: no hint
};

/// What a map did with its input, by reason. Plain value.
struct MapCounters {
  std::uint64_t inserted = 0;             ///< points added to the map
  std::uint64_t rejected_nonfinite = 0;   ///< input points with a NaN or infinite coordinate
  std::uint64_t downsample_dropped = 0;   ///< new points not kept because a better point holds the cube
  std::uint64_t downsample_replaced = 0;  ///< stored points removed because a new point is nearer the centre
  std::uint64_t deleted = 0;              ///< stored points removed by DeleteBox / DeletePoints
  std::uint64_t voxel_full_dropped = 0;   ///< iVox: new points dropped because their voxel was full
  std::uint64_t evicted = 0;              ///< iVox: points removed with least-recently-used voxels
  std::uint64_t rebuilds_inline = 0;      ///< ikd-Tree: sub-tree rebuilds done in the caller's thread
  std::uint64_t rebuilds_parallel = 0;    ///< ikd-Tree: sub-tree rebuilds done by the worker thread
  std::uint64_t compactions = 0;          ///< ikd-Tree: node pool compactions (emptiest chunks evacuated)
};

/// An incremental point map.
///
/// Thread-safety (all implementations): like a standard container. Const member functions may run
/// concurrently with each other; a non-const call needs exclusive access. An implementation may own
/// an internal worker thread (the ikd-Tree's parallel rebuild); it touches only private copies and
/// never changes a query result.
///
/// Determinism: results are sorted by (dist2, id) (searches) or by id (box search, flatten), so
/// they do not depend on internal layout, rebuild timing or hash order.
class PointMap {
 public:
  virtual ~PointMap() = default;
  PointMap() = default;
  PointMap(const PointMap&) = delete;
  PointMap& operator=(const PointMap&) = delete;

  /// Adds every finite point (non-finite ones are counted and dropped).
  virtual void Insert(const MapPoint* points, std::size_t count) = 0;
  /// On-map downsampling at cube side `resolution` (> 0, else plain insert): afterwards each
  /// resolution-cube touched holds one point, the one nearest the cube centre among the points it
  /// held and the new ones (ties: smaller id, i.e. the older point, wins).
  virtual void InsertDownsampled(const MapPoint* points, std::size_t count, float resolution) = 0;
  /// InsertDownsampled with one hint per point (same index; null: none): where a point's hint bounds
  /// its whole cube (the cube's farthest corner strictly nearer the query than the bound), the map
  /// may take the cube's stored points from the hint instead of searching for them. The caller
  /// guarantees every hint describes the map as it is at this call for the points of the hinted
  /// point's own cube (listed points deleted since then must have been taken out of the list:
  /// a batch only changes the cubes it touches, so other points' cubes stay as described). Same
  /// result as InsertDownsampled, bit for bit; maps that cannot use hints ignore them (default).
  virtual void InsertDownsampledHinted(const MapPoint* points, std::size_t count, float resolution,
                                       const NearbyHint* hints) {
    (void)hints;
    InsertDownsampled(points, count, resolution);
  }
  /// Removes every stored point inside `box` (closed). Returns how many were removed.
  virtual std::size_t DeleteBox(const Box& box) = 0;
  /// Removes every stored point whose coordinates equal one of `points` exactly. Returns the count.
  virtual std::size_t DeletePoints(const MapPoint* points, std::size_t count) = 0;

  /// The up-to-k nearest stored points with dist2 <= max_dist^2, sorted by (dist2, id).
  virtual void Knn(const MapPoint& query, std::size_t k, float max_dist,
                   std::vector<Neighbor>& out) const = 0;
  /// Every stored point with dist2 <= radius^2, sorted by (dist2, id).
  virtual void Radius(const MapPoint& query, float radius, std::vector<Neighbor>& out) const = 0;
  /// Every stored point inside `box` (closed), sorted by id.
  virtual void BoxSearch(const Box& box, std::vector<MapEntry>& out) const = 0;
  /// Every stored point, sorted by id.
  virtual void Flatten(std::vector<MapEntry>& out) const = 0;

  /// Points that searches can return.
  virtual std::size_t ValidSize() const = 0;
  /// Point slots held, including lazily deleted ones not yet reclaimed.
  virtual std::size_t StoredSize() const = 0;
  /// Tight bounds of the valid points; false when the map is empty.
  virtual bool Bounds(Box& out) const = 0;
  /// Heap bytes owned by the map (including the object itself).
  virtual std::size_t MemoryUsage() const = 0;
  /// What happened to the input so far.
  virtual MapCounters Counters() const = 0;
  /// Waits for background work (if any) and applies it. Never changes query results.
  virtual void Sync() {}
  /// True when InsertDownsampled decides each point by the points of its cube alone (the nearest to
  /// the centre stays, ties to the older) and a point it drops changes no other state: a caller may
  /// then leave out points whose cube already holds a point at least as near the centre
  /// (estimator::DropCoveredPoints) and get the same map. False unless an implementation says so
  /// (the iVox ranks its voxels by last use, which a dropped insert touches).
  virtual bool KeepsNearestToCubeCentre() const { return false; }
};

}  // namespace sextant::map
