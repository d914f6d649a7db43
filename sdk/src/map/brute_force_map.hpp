// The reference map: a flat array searched exhaustively. Exact by construction; used by the tests
// as the oracle and selectable by config for tiny maps.
#pragma once

#include <vector>

#include "map/point_map.hpp"

namespace sextant::map {

/// Exhaustive map. Thread-safety: as PointMap (const calls concurrently, writers exclusive).
class BruteForceMap final : public PointMap {
 public:
  void Insert(const MapPoint* points, std::size_t count) override;
  void InsertDownsampled(const MapPoint* points, std::size_t count, float resolution) override;
  std::size_t DeleteBox(const Box& box) override;
  std::size_t DeletePoints(const MapPoint* points, std::size_t count) override;
  void Knn(const MapPoint& query, std::size_t k, float max_dist,
           std::vector<Neighbor>& out) const override;
  void Radius(const MapPoint& query, float radius, std::vector<Neighbor>& out) const override;
  void BoxSearch(const Box& box, std::vector<MapEntry>& out) const override;
  void Flatten(std::vector<MapEntry>& out) const override;
  std::size_t ValidSize() const override { return points_.size(); }
  std::size_t StoredSize() const override { return points_.size(); }
  bool Bounds(Box& out) const override;
  std::size_t MemoryUsage() const override;
  MapCounters Counters() const override { return counters_; }
  bool KeepsNearestToCubeCentre() const override { return true; }

 private:
  void InsertOneDownsampled(const MapPoint& p, PointId id, float resolution);
  std::vector<MapEntry> points_;  // kept sorted by id (appends only)
  PointId next_id_ = 0;
  MapCounters counters_;
};

}  // namespace sextant::map
