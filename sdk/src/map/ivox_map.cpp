#include "map/ivox_map.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>

namespace sextant::map {
namespace {

std::vector<CubeKey> MakeShell(IVoxNearby nearby) {
  std::vector<CubeKey> shell{{0, 0, 0}};
  const int order = static_cast<int>(nearby);
  for (int manhattan = 1; manhattan <= 3; ++manhattan) {
    if ((manhattan == 1 && order < 6) || (manhattan == 2 && order < 18) ||
        (manhattan == 3 && order < 26)) {
      break;
    }
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          if (std::llabs(dx) + std::llabs(dy) + std::llabs(dz) == manhattan) {
            shell.push_back({dx, dy, dz});
          }
        }
      }
    }
  }
  return shell;
}

CubeKey Add(const CubeKey& a, const CubeKey& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

}  // namespace

IVoxMap::IVoxMap(const IVoxConfig& config) : config_(config), shell_(MakeShell(config.nearby)) {}

// ---------------------------------------------------------------- voxels and the LRU list

std::uint32_t IVoxMap::FindVoxel(const CubeKey& key) const {
  return index_.Find(key, [this](std::uint32_t v) -> const CubeKey& { return voxels_[v].key; });
}

void IVoxMap::Unlink(std::uint32_t v) {
  Voxel& vox = voxels_[v];
  if (vox.prev != kNone) voxels_[vox.prev].next = vox.next;
  if (vox.next != kNone) voxels_[vox.next].prev = vox.prev;
  if (lru_head_ == v) lru_head_ = vox.next;
  if (lru_tail_ == v) lru_tail_ = vox.prev;
  vox.prev = kNone;
  vox.next = kNone;
}

void IVoxMap::Touch(std::uint32_t v) {
  if (lru_head_ == v) return;
  Unlink(v);
  voxels_[v].next = lru_head_;
  if (lru_head_ != kNone) voxels_[lru_head_].prev = v;
  lru_head_ = v;
  if (lru_tail_ == kNone) lru_tail_ = v;
}

std::uint32_t IVoxMap::GetOrCreateVoxel(const CubeKey& key) {
  const std::uint32_t found = FindVoxel(key);
  if (found != kNone) return found;
  std::uint32_t v = 0;
  if (!free_slots_.empty()) {
    v = free_slots_.back();
    free_slots_.pop_back();
  } else {
    v = static_cast<std::uint32_t>(voxels_.size());
    voxels_.emplace_back();
  }
  Voxel& vox = voxels_[v];
  vox.key = key;
  vox.alive = true;
  vox.prev = kNone;
  vox.next = kNone;
  index_.Insert(key, v);
  Touch(v);
  return v;
}

void IVoxMap::RemoveVoxel(std::uint32_t v) {
  Unlink(v);
  Voxel& vox = voxels_[v];
  index_.Erase(vox.key, v);
  point_count_ -= vox.points.size();
  std::vector<MapEntry>().swap(vox.points);  // give the memory back
  vox.alive = false;
  free_slots_.push_back(v);
}

void IVoxMap::EvictOverBudget() {
  while (index_.size() > config_.capacity && lru_tail_ != kNone) {
    counters_.evicted += voxels_[lru_tail_].points.size();
    RemoveVoxel(lru_tail_);
  }
}

// ---------------------------------------------------------------- modifications

bool IVoxMap::AddPoint(const MapEntry& e) {
  const std::uint32_t v = GetOrCreateVoxel(CubeOf(e.p, config_.resolution));
  Voxel& vox = voxels_[v];
  if (vox.points.size() >= config_.max_points_per_voxel) {
    ++counters_.voxel_full_dropped;
    if (vox.points.empty()) RemoveVoxel(v);
    return false;
  }
  vox.points.push_back(e);
  ++point_count_;
  ++counters_.inserted;
  Touch(v);
  return true;
}

void IVoxMap::Insert(const MapPoint* points, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    const PointId id = next_id_++;
    if (!IsFinite(points[i])) {
      ++counters_.rejected_nonfinite;
      continue;
    }
    AddPoint({points[i], id});
    EvictOverBudget();
  }
}

template <typename F>
void IVoxMap::ForEachVoxelIn(const Box& b, F&& f) const {
  const CubeKey lo = CubeOf(b.min, config_.resolution);
  const CubeKey hi = CubeOf(b.max, config_.resolution);
  if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) return;
  auto span = [](std::int64_t from, std::int64_t to) {  // in double: to - from may overflow
    return static_cast<double>(to) - static_cast<double>(from) + 1.0;
  };
  const double cells = span(lo.x, hi.x) * span(lo.y, hi.y) * span(lo.z, hi.z);
  if (cells > static_cast<double>(index_.size())) {
    for (std::uint32_t v = 0; v < voxels_.size(); ++v) {  // slot order: deterministic
      const Voxel& vox = voxels_[v];
      if (vox.alive && vox.key.x >= lo.x && vox.key.x <= hi.x && vox.key.y >= lo.y &&
          vox.key.y <= hi.y && vox.key.z >= lo.z && vox.key.z <= hi.z) {
        f(v);
      }
    }
    return;
  }
  for (std::int64_t x = lo.x; x <= hi.x; ++x) {
    for (std::int64_t y = lo.y; y <= hi.y; ++y) {
      for (std::int64_t z = lo.z; z <= hi.z; ++z) {
        const std::uint32_t v = FindVoxel({x, y, z});
        if (v != kNone) f(v);
      }
    }
  }
}

void IVoxMap::CollectCube(const CubeKey& key, float res, std::vector<MapEntry>& out) const {
  out.clear();
  if (res == config_.resolution) {  // the cube is exactly one voxel
    const std::uint32_t v = FindVoxel(key);
    if (v != kNone) out = voxels_[v].points;
    return;
  }
  ForEachVoxelIn(CubeSearchBox(key, res), [&](std::uint32_t v) {
    for (const MapEntry& e : voxels_[v].points) {
      if (CubeOf(e.p, res) == key) out.push_back(e);
    }
  });
}

std::size_t IVoxMap::DeleteWhere(const Box& b, const CubeKey* cube, float res,
                                 const PointId* except) {
  touched_.clear();
  ForEachVoxelIn(b, [&](std::uint32_t v) { touched_.push_back(v); });
  std::size_t removed = 0;
  for (std::uint32_t v : touched_) {
    std::vector<MapEntry>& pts = voxels_[v].points;
    const auto before = pts.size();
    pts.erase(std::remove_if(pts.begin(), pts.end(),
                             [&](const MapEntry& e) {
                               return InBox(b, e.p) && (cube == nullptr || CubeOf(e.p, res) == *cube) &&
                                      (except == nullptr || e.id != *except);
                             }),
              pts.end());
    removed += before - pts.size();
    point_count_ -= before - pts.size();
    if (pts.empty()) RemoveVoxel(v);
  }
  return removed;
}

// The cube is exactly one voxel (same side, same CubeOf): decide and edit that voxel in place, the
// same outcome as the general path without a 27-voxel search box. An existing voxel is never
// empty (emptied voxels are removed), so it holds at least one point and allows one.
void IVoxMap::DownsampleVoxel(const CubeKey& key, const MapEntry& best) {
  const std::uint32_t v = FindVoxel(key);
  if (v == kNone) {
    AddPoint(best);
    EvictOverBudget();
    return;
  }
  const float res = config_.resolution;
  std::vector<MapEntry>& pts = voxels_[v].points;
  std::size_t win = pts.size();  // pts.size(): the new point
  double wd = CubeCentreDist2(best.p, key, res);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = CubeCentreDist2(pts[i].p, key, res);
    const PointId win_id = win == pts.size() ? best.id : pts[win].id;
    if (d < wd || (d == wd && pts[i].id < win_id)) {
      wd = d;
      win = i;
    }
  }
  const std::size_t removed = win == pts.size() ? pts.size() : pts.size() - 1;
  counters_.downsample_replaced += removed;
  point_count_ -= removed;
  if (win == pts.size()) {
    pts.assign(1, best);
    ++point_count_;
    ++counters_.inserted;
    Touch(v);
    EvictOverBudget();
    return;
  }
  if (pts.size() > 1) pts.assign(1, MapEntry{pts[win]});
  ++counters_.downsample_dropped;
}

void IVoxMap::DownsampleCube(const CubeKey& key, float res, const MapEntry& best) {
  if (res == config_.resolution) {
    DownsampleVoxel(key, best);
    return;
  }
  CollectCube(key, res, hits_);
  MapEntry winner = best;
  bool new_wins = true;
  double wd = CubeCentreDist2(best.p, key, res);
  for (const MapEntry& h : hits_) {
    const double d = CubeCentreDist2(h.p, key, res);
    if (d < wd || (d == wd && h.id < winner.id)) {
      wd = d;
      winner = h;
      new_wins = false;
    }
  }
  if (hits_.size() > (new_wins ? 0U : 1U)) {
    const PointId keep = winner.id;
    counters_.downsample_replaced +=
        DeleteWhere(CubeSearchBox(key, res), &key, res, new_wins ? nullptr : &keep);
  }
  if (!new_wins) {
    ++counters_.downsample_dropped;
    return;
  }
  AddPoint(best);
  EvictOverBudget();
}

void IVoxMap::InsertDownsampled(const MapPoint* points, std::size_t count, float resolution) {
  if (!(resolution > 0.0F) || !std::isfinite(resolution)) {
    Insert(points, count);
    return;
  }
  struct Keyed {
    CubeKey key;
    MapEntry e;
  };
  std::vector<Keyed> batch;
  batch.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const PointId id = next_id_++;
    if (IsFinite(points[i])) {
      batch.push_back({CubeOf(points[i], resolution), {points[i], id}});
    } else {
      ++counters_.rejected_nonfinite;
    }
  }
  std::sort(batch.begin(), batch.end(), [](const Keyed& a, const Keyed& b) {
    return a.key == b.key ? a.e.id < b.e.id : a.key < b.key;
  });
  for (std::size_t i = 0; i < batch.size();) {
    std::size_t j = i + 1;
    MapEntry best = batch[i].e;
    double bd = CubeCentreDist2(best.p, batch[i].key, resolution);
    for (; j < batch.size() && batch[j].key == batch[i].key; ++j) {
      const double d = CubeCentreDist2(batch[j].e.p, batch[i].key, resolution);
      if (d < bd) {
        bd = d;
        best = batch[j].e;
      }
    }
    counters_.downsample_dropped += j - i - 1;
    DownsampleCube(batch[i].key, resolution, best);
    i = j;
  }
}

std::size_t IVoxMap::DeleteBox(const Box& box) {
  const std::size_t n = DeleteWhere(box, nullptr, 0.0F, nullptr);
  counters_.deleted += n;
  return n;
}

std::size_t IVoxMap::DeletePoints(const MapPoint* points, std::size_t count) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (IsFinite(points[i])) n += DeleteWhere({points[i], points[i]}, nullptr, 0.0F, nullptr);
  }
  counters_.deleted += n;
  return n;
}

// ---------------------------------------------------------------- queries

void IVoxMap::Knn(const MapPoint& query, std::size_t k, float max_dist,
                  std::vector<Neighbor>& out) const {
  KBest best(out, k, MaxDist2(max_dist));
  if (k == 0 || !IsFinite(query)) return;
  const CubeKey c = CubeOf(query, config_.resolution);
  for (const CubeKey& off : shell_) {
    const std::uint32_t v = FindVoxel(Add(c, off));
    if (v == kNone) continue;
    for (const MapEntry& e : voxels_[v].points) best.Offer(e.p, Dist2(query, e.p), e.id);
  }
}

void IVoxMap::Radius(const MapPoint& query, float radius, std::vector<Neighbor>& out) const {
  out.clear();
  if (!IsFinite(query) || !(radius >= 0.0F)) return;
  const float r2 = MaxDist2(radius);
  // A slightly larger box than the sphere: the exact test below decides.
  const float m = radius * 1.001F + 1e-6F;
  const Box b{{query.x - m, query.y - m, query.z - m}, {query.x + m, query.y + m, query.z + m}};
  ForEachVoxelIn(b, [&](std::uint32_t v) {
    for (const MapEntry& e : voxels_[v].points) {
      const float d2 = Dist2(query, e.p);
      if (d2 <= r2) out.push_back({e.p, d2, e.id});
    }
  });
  std::sort(out.begin(), out.end(), NeighborLess);
}

void IVoxMap::BoxSearch(const Box& box, std::vector<MapEntry>& out) const {
  out.clear();
  ForEachVoxelIn(box, [&](std::uint32_t v) {
    for (const MapEntry& e : voxels_[v].points) {
      if (InBox(box, e.p)) out.push_back(e);
    }
  });
  SortById(out);
}

void IVoxMap::Flatten(std::vector<MapEntry>& out) const {
  out.clear();
  out.reserve(point_count_);
  for (const Voxel& vox : voxels_) {
    if (vox.alive) out.insert(out.end(), vox.points.begin(), vox.points.end());
  }
  SortById(out);
}

bool IVoxMap::Bounds(Box& out) const {
  bool any = false;
  for (const Voxel& vox : voxels_) {
    if (!vox.alive) continue;
    for (const MapEntry& e : vox.points) {
      if (!any) out = {e.p, e.p};
      any = true;
      out.min = {std::min(out.min.x, e.p.x), std::min(out.min.y, e.p.y), std::min(out.min.z, e.p.z)};
      out.max = {std::max(out.max.x, e.p.x), std::max(out.max.y, e.p.y), std::max(out.max.z, e.p.z)};
    }
  }
  return any;
}

std::size_t IVoxMap::MemoryUsage() const {
  std::size_t bytes = sizeof(*this) + voxels_.capacity() * sizeof(Voxel);
  for (const Voxel& vox : voxels_) bytes += vox.points.capacity() * sizeof(MapEntry);
  bytes += index_.Bytes();
  bytes += free_slots_.capacity() * sizeof(std::uint32_t) + shell_.capacity() * sizeof(CubeKey);
  bytes += hits_.capacity() * sizeof(MapEntry) + touched_.capacity() * sizeof(std::uint32_t);
  return bytes;
}

}  // namespace sextant::map
