// Point-to-plane matching of a scan against the map at one state iterate: for each point, its
// nearest map neighbours, a plane fit, the residual gate, and the measurement row. Threads take
// blocks of points as they get free; each point's result lands in its own slot and the batch is
// assembled in point order, so the result is the same for any thread count and timing.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <vector>

#include "estimator/iterated_update.hpp"
#include "estimator/map_insert.hpp"
#include "estimator/nav_state.hpp"
#include "estimator/point_to_plane.hpp"
#include "estimator/stability_weights.hpp"
#include "estimator/worker_pool.hpp"
#include "map/point_map.hpp"

namespace sextant::estimator {

/// Matching settings; every field has its default.
struct ScanMatcherOptions {
  int num_neighbors = 5;               ///< neighbours per plane fit
  float max_neighbor_distance = 2.236F;  ///< m: the k-th neighbour must be within this
  double plane_threshold = 0.1;        ///< m: neighbours within this of their plane
  bool with_extrinsic = false;         ///< fill the extrinsic Jacobian columns
  double variance = 0.001;             ///< residual variance, m²
  int threads = 1;                     ///< worker threads (results do not depend on it)
  /// Scales the residual a match may have under FAST-LIO's gate (1 = the gate as published;
  /// registration's coarse stages loosen it to widen the basin of convergence).
  double gate_scale = 1.0;
  /// m: across the iterations of one update, a point keeps its neighbours' plane while the
  /// iterate moves it less than this from where they were searched (0: search at every iterate).
  double reassociate_distance = 0.0;
  StabilityOptions stability;  ///< stability-weighted residuals (off by default)
  /// Per point of the scan (same order): R_j is divided by it (ground_weight); null: all 1.
  /// Must outlive the matcher.
  const std::vector<double>* point_weights = nullptr;
  /// Keep each point's nearby map points from its last search for TakeNearby (the engine's exact
  /// insert skip, on maps that KeepsNearestToCubeCentre); false: not copied, TakeNearby is empty.
  bool keep_nearby = false;
};

/// Matching of one scan over the iterations of its update. A point's nearest neighbours and plane
/// are searched again only when the iterate has moved the point by more than
/// `reassociate_distance` since they were last searched (FAST-LIO2 likewise keeps its
/// correspondences between iterates); the residual and its Jacobian are always recomputed at the
/// current iterate. Each point's association is its own slot, so the batch is the same for any
/// thread count. Thread-safety: not thread-safe; `points`, `map` and `pool` must outlive it
/// unchanged.
class ScanMatcher {
 public:
  /// `pool`: the threads to match on (at most options.threads of them are used); null: the
  /// matcher starts its own options.threads - 1 workers, kept across its iterates.
  ScanMatcher(const std::vector<Eigen::Vector3d>& points, const map::PointMap& map, const ScanMatcherOptions& options,
              WorkerPool* pool = nullptr);
  /// Measurements at `iterate`.
  MeasurementBatch Match(const NavState& iterate);
  /// Nearest-neighbour searches done so far (diagnostics).
  std::size_t searches() const { return searches_; }

  /// What a point was matched to when it was last searched.
  struct Association {
    bool searched = false;         ///< false until the first search
    Eigen::Vector3d searched_at;   ///< world position of the point at that search
    bool has_plane = false;        ///< a valid plane was found
    Plane plane;                   ///< that plane
    bool stable = false;           ///< stability weighting: its neighbourhood is a stable plane
  };
  /// Per point (same order): the map points its last search found (for DropCoveredPoints); empty
  /// unless options.keep_nearby. Moves them out: call once, after the last Match.
  std::vector<NearbyMapPoints> TakeNearby() { return std::move(nearby_); }

 private:
  const std::vector<Eigen::Vector3d>& points_;
  const map::PointMap& map_;
  ScanMatcherOptions options_;
  std::vector<Association> associations_;
  std::vector<NearbyMapPoints> nearby_;  // per point, beside its association (same index)
  // Per point: its measurement at the current iterate. Kept across iterates: ~200 B a point, a
  // fresh megabyte per iterate was page-faulted in anew each time (the allocator returns it).
  std::vector<std::optional<PlaneResidual>> results_;
  std::unique_ptr<WorkerPool> own_pool_;  // when no pool was given
  WorkerPool* pool_;
  std::size_t searches_ = 0;
};

/// Measurements of `points` (LiDAR frame) against `map` at `iterate`.
MeasurementBatch MatchScan(const std::vector<Eigen::Vector3d>& points, const map::PointMap& map,
                           const NavState& iterate, const ScanMatcherOptions& options);

}  // namespace sextant::estimator
