// Shared arithmetic of all maps. Every map (and the brute-force reference) computes distances,
// box membership and downsampling cubes with these functions, so their answers agree bit for bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "map/point_map.hpp"

namespace sextant::map {

/// Squared distance in float, always summed x, y, z in this order.
inline float Dist2(const MapPoint& a, const MapPoint& b) {
  const float dx = a.x - b.x;
  const float dy = a.y - b.y;
  const float dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

inline bool IsFinite(const MapPoint& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

inline bool InBox(const Box& b, const MapPoint& p) {
  return p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y &&
         p.z >= b.min.z && p.z <= b.max.z;
}

/// Squared distance from q to the nearest point of box b (0 inside). Rounding is monotonic, so this
/// never exceeds Dist2(q, p) for any p inside b: pruning with it is exact.
/// Branch-free (max instructions): for a non-empty box at most one of the two differences per axis
/// is positive, and it is the same value the comparison form would pick.
inline float BoxDist2(const Box& b, const MapPoint& q) {
  const float dx = std::max(std::max(b.min.x - q.x, q.x - b.max.x), 0.0F);
  const float dy = std::max(std::max(b.min.y - q.y, q.y - b.max.y), 0.0F);
  const float dz = std::max(std::max(b.min.z - q.z, q.z - b.max.z), 0.0F);
  return dx * dx + dy * dy + dz * dz;
}

/// Integer coordinates of a cube of side `res` (floor(x / res) in double).
struct CubeKey {
  std::int64_t x = 0;  ///< cube index along x
  std::int64_t y = 0;  ///< cube index along y
  std::int64_t z = 0;  ///< cube index along z
  bool operator==(const CubeKey& o) const { return x == o.x && y == o.y && z == o.z; }
  bool operator<(const CubeKey& o) const {
    return x != o.x ? x < o.x : (y != o.y ? y < o.y : z < o.z);
  }
};

/// floor(v / res), clamped to +-2^62 so that huge or infinite box corners stay defined.
/// The floor is truncation plus a correction, exact inside the clamp range: std::floor is a libm
/// call on baseline x86-64 (no SSE4.1 round instruction) and the iVox computes this on every lookup.
inline std::int64_t CubeIndex(float v, float res) {
  constexpr double kLimit = 4611686018427387904.0;  // 2^62
  const double d = static_cast<double>(v) / static_cast<double>(res);
  constexpr std::int64_t kLimitInt = std::int64_t{1} << 62;
  // (floor(d) > -2^62 exactly when d > -2^62: doubles there are 1024 apart; likewise above.)
  if (!(d > -kLimit)) return -kLimitInt;
  if (!(d < kLimit)) return kLimitInt;
  const auto t = static_cast<std::int64_t>(d);  // toward zero; exact, |d| < 2^62
  return static_cast<double>(t) > d ? t - 1 : t;
}

inline CubeKey CubeOf(const MapPoint& p, float res) {
  return {CubeIndex(p.x, res), CubeIndex(p.y, res), CubeIndex(p.z, res)};
}

/// Squared distance (double) from p to the centre of cube `c`: the downsampling score.
inline double CubeCentreDist2(const MapPoint& p, const CubeKey& c, float res) {
  const double r = static_cast<double>(res);
  const double dx = static_cast<double>(p.x) - (static_cast<double>(c.x) + 0.5) * r;
  const double dy = static_cast<double>(p.y) - (static_cast<double>(c.y) + 0.5) * r;
  const double dz = static_cast<double>(p.z) - (static_cast<double>(c.z) + 0.5) * r;
  return dx * dx + dy * dy + dz * dz;
}

/// A closed float box that contains cube `c` with a margin, for a coarse search; callers filter
/// the candidates with CubeOf so that membership is decided by one function only.
inline Box CubeSearchBox(const CubeKey& c, float res) {
  const double r = static_cast<double>(res);
  const double m = r * 1e-3;
  auto lo = [&](std::int64_t i) { return static_cast<float>(static_cast<double>(i) * r - m); };
  auto hi = [&](std::int64_t i) { return static_cast<float>(static_cast<double>(i + 1) * r + m); };
  return {{lo(c.x), lo(c.y), lo(c.z)}, {hi(c.x), hi(c.y), hi(c.z)}};
}

/// Whether `hint` lists every valid map point of cube `c`: the cube's farthest corner is nearer its
/// query than the bound of the unlisted points, with margins for float rounding (Dist2 in float is
/// within 1e-6 of the exact distance relative; CubeOf's double division may put a point a hair
/// outside the cube's exact faces). Conservative: a false answer only costs a search.
inline bool HintCoversCube(const NearbyHint& hint, const CubeKey& c, float res) {
  if (!(hint.bound2 > 0.0F)) return false;
  const double r = static_cast<double>(res);
  const double q[3] = {static_cast<double>(hint.query.x), static_cast<double>(hint.query.y),
                       static_cast<double>(hint.query.z)};
  const std::int64_t key[3] = {c.x, c.y, c.z};
  double far2 = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    const double lo = static_cast<double>(key[a]) * r;
    const double hi = lo + r;
    const double eps = 1e-9 * (std::fabs(lo) + r);
    const double d = std::max(q[a] - (lo - eps), (hi + eps) - q[a]);
    far2 += d * d;
  }
  return far2 * (1.0 + 1e-5) + 1e-20 < static_cast<double>(hint.bound2);
}

/// max_dist squared; a negative or NaN max_dist admits nothing.
inline float MaxDist2(float max_dist) {
  return max_dist >= 0.0F ? max_dist * max_dist : -1.0F;
}

/// Total order of search results.
inline bool NeighborLess(const Neighbor& a, const Neighbor& b) {
  return a.dist2 != b.dist2 ? a.dist2 < b.dist2 : a.id < b.id;
}

inline void SortById(std::vector<MapEntry>& v) {
  std::sort(v.begin(), v.end(), [](const MapEntry& a, const MapEntry& b) { return a.id < b.id; });
}

/// Bounded sorted list of the k best neighbours seen so far. For k <= kInline it lives in a small
/// array on the caller's stack (no allocation, no vector bookkeeping per offer) and is copied to
/// `out` when the KBest is destroyed; larger k use `out` directly. Either way `out` holds the
/// result, sorted by (dist2, id), once the KBest is gone.
class KBest {
 public:
  static constexpr std::size_t kInline = 16;

  KBest(std::vector<Neighbor>& out, std::size_t k, float max_dist2)
      : out_(out), k_(k), bound_(k == 0 ? -1.0F : max_dist2), inline_(k <= kInline), full_(k == 0) {
    out_.clear();
  }
  ~KBest() {
    if (!inline_) return;
    out_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) out_[i] = buf_[i].n;
  }
  KBest(const KBest&) = delete;
  KBest& operator=(const KBest&) = delete;

  /// Current pruning bound: a candidate with dist2 > Bound() can never enter.
  float Bound() const { return bound_; }
  /// Whether k candidates are held (before that, Bound() is the maximum distance).
  bool Full() const { return full_; }
  void Offer(const MapPoint& p, float d2, PointId id) {
    if (d2 > bound_) return;
    const Neighbor n{p, d2, id};
    if (inline_) {
      OfferInline(n);
    } else {
      OfferVector(n);
    }
  }

 private:
  // Written before read: no initialisation per search (16 Neighbors' defaults cost more than
  // a typical 5-NN search's insertions).
  union Slot {
    Slot() {}  // (not "= default": that would be deleted, and n is left unset on purpose)
    Neighbor n;
  };

  void OfferInline(const Neighbor& n) {
    std::size_t i = n_;
    if (full_) {
      if (!NeighborLess(n, buf_[i - 1].n)) return;
      --i;
    } else {
      ++n_;
    }
    for (; i > 0 && NeighborLess(n, buf_[i - 1].n); --i) buf_[i].n = buf_[i - 1].n;
    buf_[i].n = n;
    if (n_ == k_) {
      bound_ = buf_[n_ - 1].n.dist2;
      full_ = true;
    }
  }
  void OfferVector(const Neighbor& n) {
    if (full_) {
      if (!NeighborLess(n, out_.back())) return;
      out_.pop_back();
    }
    auto pos = std::upper_bound(out_.begin(), out_.end(), n, NeighborLess);
    out_.insert(pos, n);
    if (out_.size() == k_) {
      bound_ = out_.back().dist2;
      full_ = true;
    }
  }

  std::vector<Neighbor>& out_;
  std::size_t k_;
  float bound_;
  bool inline_;
  bool full_;
  std::size_t n_ = 0;
  Slot buf_[kInline];
};

}  // namespace sextant::map
