// The map-insert rule: which points of a registered scan enter the map. The map's on-map
// downsampling keeps one point per filter_size_map cube, and any point landing in an empty cube
// fills it, even one a few centimetres from a map point across the cube's face. With
// `min_spacing` a point enters only where the map holds no point that near (OdometryConfig::
// map_insert_spacing, off by default). Measured on the 20-minute street loop (issue #9): 2.4 %
// fewer map points after 4 minutes, the same growth per lap; the growth comes from cubes no point
// had hit before (more than 0.5 m from every map point for ~60 % of the new cubes).
#pragma once

#include <cstddef>
#include <vector>

#include "map/point_map.hpp"

namespace sextant::estimator {

/// Settings of the insert rule; every field has its default.
struct MapInsertOptions {
  float resolution = 0.5F;   ///< m: the map's downsampling cube (filter_size_map); <= 0: keep all
  float min_spacing = 0.25F; ///< m: a map point nearer than this makes a new point redundant (0: off)
};

/// What the rule did with one scan. Plain value.
struct MapInsertCounts {
  std::size_t candidates = 0;  ///< points offered
  std::size_t same_cube = 0;   ///< not the scan's point nearest its cube's centre
  std::size_t redundant = 0;   ///< a map point within min_spacing
  std::size_t selected = 0;    ///< handed to the map
};

/// The points of `world` to insert into `map`, in their input order. Deterministic: the winner
/// per cube is the nearest to its centre, ties to the earlier point.
std::vector<map::MapPoint> SelectInsertPoints(const std::vector<map::MapPoint>& world, const map::PointMap& map,
                                              const MapInsertOptions& options, MapInsertCounts* counts);

/// Map points found near one scan point by the update's last nearest-neighbour search of it (the
/// first ones, nearest first, with their ids), where that search was made and the bound of the
/// points it did not list (map::NearbyHint: the map's insert takes it as a hint). Plain value.
using NearbyMapPoints = map::NearbyHint;

/// Fills `out` from an exact Knn(query, k, max_dist) answer `found` (sorted by (dist2, id)): its
/// first NearbyMapPoints::kCapacity entries and the bound of every other map point, the last listed
/// dist2 when the list is full or cut (the others sort after it), else max_dist² (the search saw
/// every point within it).
void RecordNearby(const map::MapPoint& query, const std::vector<map::Neighbor>& found, std::size_t k,
                  float max_dist, NearbyMapPoints* out);

/// Removes, in place and keeping the order, the points of `world` that the map's downsampling
/// (PointMap::InsertDownsampled at `resolution`) would drop anyway: those whose cube holds one of
/// their `nearby` map points (same index) at most as far from the cube centre, outside every box of
/// `deleted`. Such a stored point (older, so it also wins a tie) or a new point nearer still keeps
/// the cube, so the map ends up the same point for point, and the ids' order is unchanged. Only
/// for maps with exactly that rule and no other state touched by a dropped insert (not the iVox,
/// whose voxels are ranked by last use). Returns how many were removed; `nearby` of another size
/// than `world` removes nothing. With `hints`, it receives the kept points' `nearby` (same order
/// as the new `world`) without the listed points inside `deleted` (the map no longer holds them):
/// hints for PointMap::InsertDownsampledHinted; emptied when `nearby` does not fit `world`.
std::size_t DropCoveredPoints(std::vector<map::MapPoint>* world, const std::vector<NearbyMapPoints>& nearby,
                              float resolution, const std::vector<map::Box>& deleted,
                              std::vector<NearbyMapPoints>* hints = nullptr);

}  // namespace sextant::estimator
