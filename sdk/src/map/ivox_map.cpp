#include "map/ivox_map.hpp"

#include <algorithm>
#include <cmath>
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

IVoxMap::IVoxMap(const IVoxConfig& config)
    : config_(config),
      voxel_limit_(std::max<std::uint32_t>(1U, std::min<std::uint32_t>(config.max_points_per_voxel,
                                                                       1U << 31U))),
      shell_(MakeShell(config.nearby)) {}

// ---------------------------------------------------------------- voxels and the LRU list

CubeKey IVoxMap::KeyOf(std::uint32_t v) const { return CubeOf(Points(v)->p, config_.resolution); }

const PackedEntry* IVoxMap::Points(std::uint32_t v) const {
  const Voxel& vox = voxels_[v];
  return pool_.Block(BlockClass(vox.count), vox.block);
}
PackedEntry* IVoxMap::Points(std::uint32_t v) {
  const Voxel& vox = voxels_[v];
  return pool_.Block(BlockClass(vox.count), vox.block);
}

std::uint32_t IVoxMap::FindVoxel(const CubeKey& key) const {
  return index_.Find(key, [this](std::uint32_t v) { return KeyOf(v); });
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

// A new voxel gets one point slot right away (a voxel is never empty): the caller writes it.
std::uint32_t IVoxMap::GetOrCreateVoxel(const CubeKey& key) {
  const std::uint32_t found = FindVoxel(key);
  if (found != kNone) return found;
  std::uint32_t v = free_head_;
  if (v != kNone) {
    free_head_ = voxels_[v].next;
    --free_slots_;
  } else {
    v = voxels_.Grow();
  }
  voxels_[v] = Voxel{pool_.Alloc(0), 0, kNone, kNone};
  return v;
}

void IVoxMap::RemoveVoxel(std::uint32_t v) {
  const CubeKey key = KeyOf(v);
  Unlink(v);
  index_.Erase(key, v);
  Voxel& vox = voxels_[v];
  point_count_ -= vox.count;
  pool_.Free(BlockClass(vox.count), vox.block);
  vox = Voxel{0, 0, kNone, free_head_};
  free_head_ = v;
  ++free_slots_;
}

// Moves voxel v's first min(count, old count) points into a block of class BlockClass(count)
// when the class changes. count >= 1.
void IVoxMap::Resize(std::uint32_t v, std::uint32_t count) {
  Voxel& vox = voxels_[v];
  const std::uint32_t from = BlockClass(vox.count);
  const std::uint32_t to = BlockClass(count);
  if (from != to) {
    const std::uint32_t block = pool_.Alloc(to);
    const PackedEntry* src = pool_.Block(from, vox.block);
    std::copy(src, src + std::min(count, vox.count), pool_.Block(to, block));
    pool_.Free(from, vox.block);
    vox.block = block;
  }
  vox.count = count;
}

// Free slots and blocks are reused first; once they outnumber the live ones (after big deletes)
// everything is copied into fresh storage in slot order so the memory goes back to the system.
// Slot order and the LRU order are kept, so nothing observable changes.
void IVoxMap::MaybeCompact() {
  const std::size_t live = index_.size();
  const bool slots = free_slots_ >= ChunkedArray<Voxel>::kChunkSize && free_slots_ > live;
  const std::size_t free_entries = pool_.FreeEntries();
  const bool points = free_entries >= (std::size_t{1} << IVoxBlockPool::kChunkBits) &&
                      free_entries > point_count_;
  if (!slots && !points) return;
  std::vector<std::uint32_t> remap(voxels_.size(), kNone);
  ChunkedArray<Voxel> voxels;
  IVoxBlockPool pool;
  for (std::uint32_t v = 0; v < voxels_.size(); ++v) {
    const Voxel& old = voxels_[v];
    if (old.count == 0) continue;
    remap[v] = voxels.Grow();
    const std::uint32_t cls = BlockClass(old.count);
    const std::uint32_t block = pool.Alloc(cls);
    const PackedEntry* src = pool_.Block(cls, old.block);
    std::copy(src, src + old.count, pool.Block(cls, block));
    voxels[remap[v]] = Voxel{block, old.count, old.prev, old.next};
  }
  auto map = [&remap](std::uint32_t v) { return v == kNone ? kNone : remap[v]; };
  for (std::uint32_t v = 0; v < voxels.size(); ++v) {
    voxels[v].prev = map(voxels[v].prev);
    voxels[v].next = map(voxels[v].next);
  }
  lru_head_ = map(lru_head_);
  lru_tail_ = map(lru_tail_);
  index_.RemapSlots(remap);
  voxels_ = std::move(voxels);
  pool_ = std::move(pool);
  free_head_ = kNone;
  free_slots_ = 0;
}

void IVoxMap::EvictOverBudget() {
  while (index_.size() > config_.capacity && lru_tail_ != kNone) {
    counters_.evicted += voxels_[lru_tail_].count;
    RemoveVoxel(lru_tail_);
  }
}

// ---------------------------------------------------------------- modifications

bool IVoxMap::AddPoint(const MapEntry& e) {
  const std::uint32_t v = GetOrCreateVoxel(CubeOf(e.p, config_.resolution));
  const std::uint32_t n = voxels_[v].count;
  if (n >= voxel_limit_) {
    ++counters_.voxel_full_dropped;
    return false;
  }
  if (n == 0) {
    index_.Insert(CubeOf(e.p, config_.resolution), v);
    voxels_[v].count = 1;
  } else {
    Resize(v, n + 1);
  }
  Points(v)[n] = PackedEntry::From(e);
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
    // Every point of a voxel lies within one voxel side of its first point, so "the first point
    // is inside b grown by a side (and a margin for rounding, in double)" selects a superset of
    // the voxels that hold points of b without computing a key (three divisions) per voxel.
    const double m = static_cast<double>(config_.resolution) * 1.001;
    const double lx = static_cast<double>(b.min.x) - m, hx = static_cast<double>(b.max.x) + m;
    const double ly = static_cast<double>(b.min.y) - m, hy = static_cast<double>(b.max.y) + m;
    const double lz = static_cast<double>(b.min.z) - m, hz = static_cast<double>(b.max.z) + m;
    // Beyond 2^61 sides CubeIndex clamps (a voxel there may be huge): always a candidate.
    const double far = 2305843009213693952.0 * static_cast<double>(config_.resolution);
    for (std::uint32_t v = 0; v < voxels_.size(); ++v) {  // slot order: deterministic
      if (voxels_[v].count == 0) continue;
      const MapPoint& p = Points(v)->p;
      const double x = static_cast<double>(p.x), y = static_cast<double>(p.y);
      const double z = static_cast<double>(p.z);
      const bool clamped = std::abs(x) >= far || std::abs(y) >= far || std::abs(z) >= far;
      if (clamped || (x >= lx && x <= hx && y >= ly && y <= hy && z >= lz && z <= hz)) f(v);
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
    if (v == kNone) return;
    const PackedEntry* pts = Points(v);
    for (std::uint32_t i = 0; i < voxels_[v].count; ++i) out.push_back(pts[i].Unpack());
    return;
  }
  ForEachVoxelIn(CubeSearchBox(key, res), [&](std::uint32_t v) {
    const PackedEntry* pts = Points(v);
    for (std::uint32_t i = 0; i < voxels_[v].count; ++i) {
      if (CubeOf(pts[i].p, res) == key) out.push_back(pts[i].Unpack());
    }
  });
}

std::size_t IVoxMap::DeleteWhere(const Box& b, const CubeKey* cube, float res,
                                 const PointId* except) {
  touched_.clear();
  ForEachVoxelIn(b, [&](std::uint32_t v) { touched_.push_back(v); });
  std::size_t removed = 0;
  for (std::uint32_t v : touched_) {
    PackedEntry* pts = Points(v);
    const std::uint32_t before = voxels_[v].count;
    const std::uint32_t kept = static_cast<std::uint32_t>(
        std::remove_if(pts, pts + before,
                       [&](const PackedEntry& e) {
                         return InBox(b, e.p) && (cube == nullptr || CubeOf(e.p, res) == *cube) &&
                                (except == nullptr || e.id() != *except);
                       }) -
        pts);
    removed += before - kept;
    if (kept == 0) {
      // remove_if wrote nothing (no point kept): pts[0] still names the voxel's key.
      RemoveVoxel(v);  // (subtracts the voxel's count from point_count_)
    } else if (kept != before) {
      point_count_ -= before - kept;
      Resize(v, kept);
    }
  }
  MaybeCompact();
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
  const PackedEntry* pts = Points(v);
  const std::uint32_t n = voxels_[v].count;
  std::uint32_t win = n;  // n: the new point
  double wd = CubeCentreDist2(best.p, key, res);
  for (std::uint32_t i = 0; i < n; ++i) {
    const double d = CubeCentreDist2(pts[i].p, key, res);
    const PointId win_id = win == n ? best.id : pts[win].id();
    if (d < wd || (d == wd && pts[i].id() < win_id)) {
      wd = d;
      win = i;
    }
  }
  const std::uint32_t removed = win == n ? n : n - 1;
  counters_.downsample_replaced += removed;
  point_count_ -= removed;
  const PackedEntry keep = win == n ? PackedEntry::From(best) : pts[win];
  Resize(v, 1);
  Points(v)[0] = keep;
  if (win == n) {
    ++point_count_;
    ++counters_.inserted;
    Touch(v);
    EvictOverBudget();
    return;
  }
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
    // The key check reads the voxel's first point: keep its block for the scan.
    const PackedEntry* pts = nullptr;
    const std::uint32_t v = index_.Find(Add(c, off), [&](std::uint32_t s) {
      pts = Points(s);
      return CubeOf(pts->p, config_.resolution);
    });
    if (v == kNone) continue;
    const std::uint32_t n = voxels_[v].count;
    for (std::uint32_t i = 0; i < n; ++i) best.Offer(pts[i].p, Dist2(query, pts[i].p), pts[i].id());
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
    const PackedEntry* pts = Points(v);
    for (std::uint32_t i = 0; i < voxels_[v].count; ++i) {
      const float d2 = Dist2(query, pts[i].p);
      if (d2 <= r2) out.push_back({pts[i].p, d2, pts[i].id()});
    }
  });
  std::sort(out.begin(), out.end(), NeighborLess);
}

void IVoxMap::BoxSearch(const Box& box, std::vector<MapEntry>& out) const {
  out.clear();
  ForEachVoxelIn(box, [&](std::uint32_t v) {
    const PackedEntry* pts = Points(v);
    for (std::uint32_t i = 0; i < voxels_[v].count; ++i) {
      if (InBox(box, pts[i].p)) out.push_back(pts[i].Unpack());
    }
  });
  SortById(out);
}

void IVoxMap::Flatten(std::vector<MapEntry>& out) const {
  out.clear();
  out.reserve(point_count_);
  for (std::uint32_t v = 0; v < voxels_.size(); ++v) {
    const PackedEntry* pts = voxels_[v].count == 0 ? nullptr : Points(v);
    for (std::uint32_t i = 0; i < voxels_[v].count; ++i) out.push_back(pts[i].Unpack());
  }
  SortById(out);
}

bool IVoxMap::Bounds(Box& out) const {
  bool any = false;
  for (std::uint32_t v = 0; v < voxels_.size(); ++v) {
    const PackedEntry* pts = voxels_[v].count == 0 ? nullptr : Points(v);
    for (std::uint32_t i = 0; i < voxels_[v].count; ++i) {
      const MapPoint& p = pts[i].p;
      if (!any) out = {p, p};
      any = true;
      out.min = {std::min(out.min.x, p.x), std::min(out.min.y, p.y), std::min(out.min.z, p.z)};
      out.max = {std::max(out.max.x, p.x), std::max(out.max.y, p.y), std::max(out.max.z, p.z)};
    }
  }
  return any;
}

std::size_t IVoxMap::MemoryUsage() const {
  std::size_t bytes = sizeof(*this) + voxels_.Bytes() + pool_.Bytes() + index_.Bytes();
  bytes += shell_.capacity() * sizeof(CubeKey);
  bytes += hits_.capacity() * sizeof(MapEntry) + touched_.capacity() * sizeof(std::uint32_t);
  return bytes;
}

}  // namespace sextant::map
