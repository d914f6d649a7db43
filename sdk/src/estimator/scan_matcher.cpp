#include "estimator/scan_matcher.hpp"

#include <algorithm>
#include <atomic>
#include <optional>

namespace sextant::estimator {
namespace {

/// Per-thread scratch space, reused across the points a thread matches.
struct Scratch {
  std::vector<map::Neighbor> neighbours;
  std::vector<Eigen::Vector3d> positions;
  std::size_t searches = 0;
};

// Searches the neighbours of `world` and fits their plane into `a`.
void Associate(const Eigen::Vector3d& world, double range, const map::PointMap& map, const ScanMatcherOptions& options,
               Scratch& scratch, ScanMatcher::Association& a, NearbyMapPoints* nearby) {
  ++scratch.searches;
  a.searched = true;
  a.searched_at = world;
  a.has_plane = false;
  const map::MapPoint query{static_cast<float>(world.x()), static_cast<float>(world.y()),
                            static_cast<float>(world.z())};
  const auto k = static_cast<std::size_t>(options.num_neighbors);
  // Stability weighting reads a wider neighbourhood in the same query (its first k are the k-NN).
  const std::size_t window =
      options.stability.enabled ? std::max(k, StabilityWindow(range, options.stability)) : k;
  map.Knn(query, window, options.max_neighbor_distance, scratch.neighbours);
  if (nearby != nullptr) RecordNearby(query, scratch.neighbours, window, options.max_neighbor_distance, nearby);
  if (scratch.neighbours.size() < k) return;
  scratch.positions.clear();
  for (std::size_t i = 0; i < k; ++i) {
    const map::Neighbor& n = scratch.neighbours[i];
    scratch.positions.emplace_back(n.p.x, n.p.y, n.p.z);
  }
  const std::optional<Plane> plane = FitPlane(scratch.positions, options.plane_threshold);
  if (!plane) return;
  a.has_plane = true;
  a.plane = *plane;
  if (!options.stability.enabled) return;
  for (std::size_t i = k; i < scratch.neighbours.size(); ++i) {
    const map::Neighbor& n = scratch.neighbours[i];
    scratch.positions.emplace_back(n.p.x, n.p.y, n.p.z);
  }
  a.stable = IsStablePlane(scratch.positions, options.stability.plane_ratio);
}

std::optional<PlaneResidual> MatchPoint(const Eigen::Vector3d& point, const map::PointMap& map,
                                        const NavState& iterate, const ScanMatcherOptions& options,
                                        Scratch& scratch, ScanMatcher::Association& a, NearbyMapPoints* nearby) {
  const Eigen::Vector3d world = PointInWorld(iterate, point);
  const double reuse2 = options.reassociate_distance * options.reassociate_distance;
  if (!a.searched || (world - a.searched_at).squaredNorm() > reuse2) Associate(world, point.norm(), map, options, scratch, a, nearby);
  if (!a.has_plane) return std::nullopt;
  PlaneResidual residual = PointToPlaneResidual(iterate, point, a.plane, options.with_extrinsic);
  if (!PassesResidualGate(residual.z / options.gate_scale, point)) return std::nullopt;
  residual.stable = a.stable;
  return residual;
}

// R_j = σ²/w_j with the scan's stable / unstable weights (rows in point order).
void ApplyStabilityWeights(const std::vector<std::optional<PlaneResidual>>& results, const ScanMatcherOptions& options,
                           MeasurementBatch* batch) {
  const StabilityWeights w = ComputeStabilityWeights(static_cast<std::size_t>(batch->stable),
                                                     static_cast<std::size_t>(batch->z.size()),
                                                     options.stability.min_weight);
  Eigen::Index row = 0;
  for (const auto& r : results) {
    if (!r) continue;
    batch->variance(row++) = options.variance / (r->stable ? w.stable : w.unstable);
  }
}

// R_j /= the point's own weight (rows in point order).
void ApplyPointWeights(const std::vector<std::optional<PlaneResidual>>& results, const std::vector<double>& weights,
                       MeasurementBatch* batch) {
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i]) batch->variance(row++) /= weights[i];
  }
}

}  // namespace

ScanMatcher::ScanMatcher(const std::vector<Eigen::Vector3d>& points, const map::PointMap& map,
                         const ScanMatcherOptions& options, WorkerPool* pool)
    : points_(points), map_(map), options_(options), associations_(points.size()),
      nearby_(options.keep_nearby ? points.size() : 0), results_(points.size()), pool_(pool) {
  if (pool_ == nullptr) {
    own_pool_ = std::make_unique<WorkerPool>(static_cast<std::size_t>(std::max(1, options.threads)));
    pool_ = own_pool_.get();
  }
}

MeasurementBatch ScanMatcher::Match(const NavState& iterate) {
  std::vector<std::optional<PlaneResidual>>& results = results_;  // every slot is rewritten below
  const std::size_t wanted = std::min(pool_->size(), static_cast<std::size_t>(std::max(1, options_.threads)));
  const std::size_t threads = std::clamp<std::size_t>(wanted, 1, std::max<std::size_t>(1, points_.size() / 64));
  std::vector<Scratch> scratch(threads);
  // Threads take blocks of points as they get free (a search costs more in some parts of the map
  // than in others, and halves fixed in advance left one thread waiting). Which thread matches a
  // point varies from run to run; its result does not: it depends only on the point, the map and
  // the iterate, and lands in the point's own slot.
  constexpr std::size_t kBlock = 64;
  std::atomic<std::size_t> next_block{0};
  auto run = [&](std::size_t t) {
    for (;;) {
      const std::size_t begin = next_block.fetch_add(kBlock, std::memory_order_relaxed);
      if (begin >= points_.size()) return;
      const std::size_t end = std::min(points_.size(), begin + kBlock);
      for (std::size_t i = begin; i < end; ++i) {
        NearbyMapPoints* nearby = nearby_.empty() ? nullptr : &nearby_[i];
        results[i] = MatchPoint(points_[i], map_, iterate, options_, scratch[t], associations_[i], nearby);
      }
    }
  };
  pool_->Run(threads, run);  // the calling thread is one of them
  for (const Scratch& s : scratch) searches_ += s.searches;
  std::size_t count = 0;
  for (const auto& r : results) {
    if (r) ++count;
  }
  MeasurementBatch batch;
  batch.z.resize(static_cast<Eigen::Index>(count));
  batch.h.resize(static_cast<Eigen::Index>(count), kDof);
  batch.variance = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(count), options_.variance);
  Eigen::Index row = 0;
  for (const auto& r : results) {
    if (!r) continue;
    batch.z(row) = r->z;
    batch.h.row(row) = r->h;
    if (r->stable) ++batch.stable;
    ++row;
  }
  if (options_.stability.enabled) ApplyStabilityWeights(results, options_, &batch);
  if (options_.point_weights != nullptr) ApplyPointWeights(results, *options_.point_weights, &batch);
  return batch;
}

MeasurementBatch MatchScan(const std::vector<Eigen::Vector3d>& points, const map::PointMap& map,
                           const NavState& iterate, const ScanMatcherOptions& options) {
  return ScanMatcher(points, map, options).Match(iterate);
}

}  // namespace sextant::estimator
