#include "estimator/map_insert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "map/map_geometry.hpp"

namespace sextant::estimator {
namespace {

struct Candidate {
  map::CubeKey key;
  double centre_dist2 = 0.0;
  std::uint32_t index = 0;
};

// Index of the point nearest its cube's centre, one per cube, in input order.
std::vector<std::uint32_t> NearestPerCube(const std::vector<map::MapPoint>& world, float resolution) {
  std::vector<Candidate> c(world.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    c[i].key = map::CubeOf(world[i], resolution);
    c[i].centre_dist2 = map::CubeCentreDist2(world[i], c[i].key, resolution);
    c[i].index = static_cast<std::uint32_t>(i);
  }
  std::sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) {
    if (!(a.key == b.key)) return a.key < b.key;
    return a.centre_dist2 != b.centre_dist2 ? a.centre_dist2 < b.centre_dist2 : a.index < b.index;
  });
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i == 0 || !(c[i].key == c[i - 1].key)) kept.push_back(c[i].index);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

// Whether one of the cube move's delete boxes holds q (it is gone from the map since its search).
bool InAnyBox(const std::vector<map::Box>& boxes, const map::MapPoint& q) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const map::Box& b) { return map::InBox(b, q); });
}

// A stored point of w's cube at most as far from its centre that the boxes do not delete.
bool CubeHeldBetter(const map::MapPoint& w, const NearbyMapPoints& nearby, float resolution,
                    const std::vector<map::Box>& deleted) {
  const map::CubeKey key = map::CubeOf(w, resolution);
  const double wd = map::CubeCentreDist2(w, key, resolution);
  for (std::size_t k = 0; k < nearby.count; ++k) {
    const map::MapPoint& q = nearby.points[k];
    // Two points of one cube are less than `resolution` apart on each axis, and rounding the
    // difference keeps it <= resolution: a cheap exact pre-test before the divisions of CubeOf.
    if (!(std::fabs(q.x - w.x) <= resolution && std::fabs(q.y - w.y) <= resolution &&
          std::fabs(q.z - w.z) <= resolution)) {
      continue;
    }
    if (!(map::CubeOf(q, resolution) == key) || map::CubeCentreDist2(q, key, resolution) > wd) continue;
    if (!InAnyBox(deleted, q)) return true;
  }
  return false;
}

// The hint of a kept point, less what the cube move's box deletes removed since its search.
NearbyMapPoints CurrentHint(const NearbyMapPoints& nearby, const std::vector<map::Box>& deleted) {
  if (deleted.empty()) return nearby;
  NearbyMapPoints h = nearby;
  h.count = 0;
  for (std::size_t k = 0; k < nearby.count; ++k) {
    const map::MapPoint& q = nearby.points[k];
    if (InAnyBox(deleted, q)) continue;
    h.points[h.count] = q;
    h.ids[h.count] = nearby.ids[k];
    ++h.count;
  }
  return h;
}

}  // namespace

void RecordNearby(const map::MapPoint& query, const std::vector<map::Neighbor>& found, std::size_t k,
                  float max_dist, NearbyMapPoints* out) {
  out->count = std::min(found.size(), NearbyMapPoints::kCapacity);
  for (std::size_t i = 0; i < out->count; ++i) {
    out->points[i] = found[i].p;
    out->ids[i] = found[i].id;
  }
  out->query = query;
  // Knn admits dist2 <= MaxDist2 and keeps the k least by (dist2, id): an unlisted point sorts after
  // the last listed one (so its dist2 is >=), or, when fewer than k were found, lies beyond max_dist.
  const bool cut = found.size() >= k || found.size() > out->count;
  out->bound2 = cut ? (out->count == 0 ? -1.0F : found[out->count - 1].dist2) : map::MaxDist2(max_dist);
}

std::size_t DropCoveredPoints(std::vector<map::MapPoint>* world, const std::vector<NearbyMapPoints>& nearby,
                              float resolution, const std::vector<map::Box>& deleted,
                              std::vector<NearbyMapPoints>* hints) {
  if (hints != nullptr) hints->clear();
  if (!(resolution > 0.0F) || !std::isfinite(resolution) || nearby.size() != world->size()) return 0;
  if (hints != nullptr) hints->reserve(world->size());
  std::size_t kept = 0;
  for (std::size_t i = 0; i < world->size(); ++i) {
    const map::MapPoint w = (*world)[i];
    if (map::IsFinite(w) && CubeHeldBetter(w, nearby[i], resolution, deleted)) continue;
    (*world)[kept++] = w;
    if (hints != nullptr) hints->push_back(CurrentHint(nearby[i], deleted));
  }
  const std::size_t dropped = world->size() - kept;
  world->resize(kept);
  return dropped;
}

std::vector<map::MapPoint> SelectInsertPoints(const std::vector<map::MapPoint>& world, const map::PointMap& map,
                                              const MapInsertOptions& options, MapInsertCounts* counts) {
  MapInsertCounts n;
  n.candidates = world.size();
  std::vector<map::MapPoint> out;
  if (!(options.resolution > 0.0F)) {
    out = world;
  } else {
    const std::vector<std::uint32_t> kept = NearestPerCube(world, options.resolution);
    n.same_cube = world.size() - kept.size();
    std::vector<map::Neighbor> near;
    for (std::uint32_t i : kept) {
      if (options.min_spacing > 0.0F && map.ValidSize() > 0) {
        map.Knn(world[i], 1, options.min_spacing, near);
        if (!near.empty()) {
          ++n.redundant;
          continue;
        }
      }
      out.push_back(world[i]);
    }
  }
  n.selected = out.size();
  if (counts != nullptr) *counts = n;
  return out;
}

}  // namespace sextant::estimator
