#include "estimator/deskew.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "math/so3.hpp"

namespace sextant::estimator {
namespace {

// Three doubles: the per-point arithmetic below is written on scalars (Eigen's fixed-size Vector3d
// code spends as many instructions on packing and shuffling SSE registers as on the arithmetic).
struct D3 {
  double x;
  double y;
  double z;
};

D3 Cross(const D3& u, const D3& v) { return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x}; }

// m·v + o in the operation order of the Eigen 3.4 expression `m * v + o` (SSE2) this code replaced:
// rows 0 and 1 sum left to right, row 2 as m20·x + (m21·y + m22·z). Keeping that order kept every
// deskewed point bit-identical (checked on whole sequences); any fixed order is deterministic.
D3 MulAdd(const Eigen::Matrix3d& m, const D3& v, const D3& o) {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z + o.x, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z + o.y,
          (m(2, 0) * v.x + (m(2, 1) * v.y + m(2, 2) * v.z)) + o.z};
}

D3 ToD3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Exp(φ)·v by Rodrigues on the vector (no 3×3 matrix built): v + a·(φ×v) + b·φ×(φ×v), with
// a = sin θ/θ, b = (1 − cos θ)/θ². The coefficients depend on the time only: points sharing a
// firing time (a Livox shot's lines) share them.
struct ExpRotation {
  D3 phi{0.0, 0.0, 0.0};
  double a = 1.0;
  double b = 0.5;

  ExpRotation() = default;
  explicit ExpRotation(const D3& rotation_vector) : phi(rotation_vector) {
    const double t2 = phi.x * phi.x + phi.y * phi.y + phi.z * phi.z;
    if (t2 < 1e-2) {
      // θ < 0.1 rad (the usual rotation between IMU samples): the series to θ⁸, whose first
      // omitted terms (θ¹⁰/11!, θ¹⁰/12!) are below 3e-18, without sqrt, sin and cos per point.
      a = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0)));
      b = 0.5 * (1.0 - t2 / 12.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0 * (1.0 - t2 / 90.0))));
    } else {
      const double theta = std::sqrt(t2);
      a = std::sin(theta) / theta;
      b = (1.0 - std::cos(theta)) / t2;
    }
  }
  D3 Rotate(const D3& v) const {
    const D3 c = Cross(phi, v);
    const D3 cc = Cross(phi, c);
    return {v.x + a * c.x + b * cc.x, v.y + a * c.y + b * cc.y, v.z + a * c.z + b * cc.z};
  }
};

// The knots seen from the LiDAR frame at the scan end (EndFrameKnot), into `out` (resized).
void ToEndFrame(const std::vector<ImuKnot>& knots, const Eigen::Matrix3d& r_end, const Eigen::Vector3d& p_end,
                const NavState& state, std::vector<EndFrameKnot>* out) {
  out->resize(knots.size());
  const Eigen::Matrix3d to_lidar = state.extrinsic_rotation.transpose() * r_end.transpose();
  const Eigen::Matrix3d r_il = state.extrinsic_rotation.transpose();
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const ImuKnot& k = knots[i];
    (*out)[i] = {k.t, to_lidar * k.rotation, to_lidar * (k.position - p_end) - r_il * state.extrinsic_translation,
                 to_lidar * k.velocity, 0.5 * (to_lidar * k.accel_world), k.omega};
  }
}

// Whether knot k (< size) is the last one with t_k <= t. Points come in firing order, so the
// previous point's knot usually is: checked inline before the search.
bool KnotCovers(const std::vector<EndFrameKnot>& knots, std::size_t k, TimeNs t) {
  return knots[k].t <= t && (k + 1 == knots.size() || t < knots[k + 1].t);
}

// Index of the last knot with t_k <= t (0 when t precedes all).
std::size_t KnotIndex(const std::vector<EndFrameKnot>& knots, TimeNs t) {
  auto it = std::upper_bound(knots.begin(), knots.end(), t, [](TimeNs time, const EndFrameKnot& k) { return time < k.t; });
  return it == knots.begin() ? 0 : static_cast<std::size_t>(it - knots.begin()) - 1;
}

}  // namespace

void PoseAt(const std::vector<ImuKnot>& knots, TimeNs t, Eigen::Matrix3d* rotation, Eigen::Vector3d* position) {
  // The last knot with knot.t <= t (the first when t precedes all).
  auto it = std::upper_bound(knots.begin(), knots.end(), t, [](TimeNs time, const ImuKnot& k) { return time < k.t; });
  const ImuKnot& k = it == knots.begin() ? knots.front() : *(it - 1);
  const double tau = NsToSeconds(t - k.t);
  *rotation = k.rotation * math::Exp(k.omega * tau);
  *position = k.position + k.velocity * tau + 0.5 * k.accel_world * tau * tau;
}

namespace {

#if defined(__SSE2__)
// Two points at once, one per SSE2 lane: every lane performs the scalar code's operations in the
// same order (packed IEEE add/sub/mul/div round each lane as the scalar instruction does, and no
// multiply-add is fused), so each point comes out bit-identical to the scalar path, for about half
// the instructions and divisions.
struct P3 {
  __m128d x;
  __m128d y;
  __m128d z;
};

P3 CrossP(const P3& u, const P3& v) {
  return {_mm_sub_pd(_mm_mul_pd(u.y, v.z), _mm_mul_pd(u.z, v.y)), _mm_sub_pd(_mm_mul_pd(u.z, v.x), _mm_mul_pd(u.x, v.z)),
          _mm_sub_pd(_mm_mul_pd(u.x, v.y), _mm_mul_pd(u.y, v.x))};
}

// A 3×3 matrix with every entry broadcast to both lanes (row-major), built once per knot.
struct SplatMatrix {
  __m128d e[9];
  explicit SplatMatrix(const Eigen::Matrix3d& m) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) e[3 * r + c] = _mm_set1_pd(m(r, c));
    }
  }
};

// MulAdd's order per lane: rows 0 and 1 left to right, row 2 as m20·x + (m21·y + m22·z).
P3 MulAddP(const SplatMatrix& m, const P3& v, const P3& o) {
  const __m128d* e = m.e;
  const __m128d x = _mm_add_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(e[0], v.x), _mm_mul_pd(e[1], v.y)), _mm_mul_pd(e[2], v.z)), o.x);
  const __m128d y = _mm_add_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(e[3], v.x), _mm_mul_pd(e[4], v.y)), _mm_mul_pd(e[5], v.z)), o.y);
  const __m128d z = _mm_add_pd(_mm_add_pd(_mm_mul_pd(e[6], v.x), _mm_add_pd(_mm_mul_pd(e[7], v.y), _mm_mul_pd(e[8], v.z))), o.z);
  return {x, y, z};
}

P3 Splat(const D3& v) { return {_mm_set1_pd(v.x), _mm_set1_pd(v.y), _mm_set1_pd(v.z)}; }

// One knot's terms broadcast to both lanes (rebuilt when the points move on to the next knot).
struct SplatKnot {
  SplatMatrix m;
  P3 c;
  P3 v;
  P3 a;
  P3 omega;
  explicit SplatKnot(const EndFrameKnot& k)
      : m(k.m), c(Splat(ToD3(k.c))), v(Splat(ToD3(k.v))), a(Splat(ToD3(k.a))), omega(Splat(ToD3(k.omega))) {}
};

// 1 − t2/d·rest, as the scalar series writes each step.
__m128d SeriesStep(__m128d t2, double d, __m128d rest) {
  return _mm_sub_pd(_mm_set1_pd(1.0), _mm_mul_pd(_mm_div_pd(t2, _mm_set1_pd(d)), rest));
}

// Deskews two points of the same knot with times τ0, τ1 after it; false (nothing written) when a
// lane's rotation is not below 0.1 rad, which the scalar path handles with sin and cos.
bool DeskewPair(const SplatKnot& k, const SplatMatrix& r_li, const P3& p_li, const Point& p0, const Point& p1,
                double tau0, double tau1, Eigen::Vector3f* o0, Eigen::Vector3f* o1) {
  const __m128d tau = _mm_set_pd(tau1, tau0);  // lane 0: point 0
  const P3 phi{_mm_mul_pd(k.omega.x, tau), _mm_mul_pd(k.omega.y, tau), _mm_mul_pd(k.omega.z, tau)};
  const __m128d t2 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(phi.x, phi.x), _mm_mul_pd(phi.y, phi.y)), _mm_mul_pd(phi.z, phi.z));
  if (_mm_movemask_pd(_mm_cmplt_pd(t2, _mm_set1_pd(1e-2))) != 3) return false;
  const __m128d one = _mm_set1_pd(1.0);
  const __m128d a = SeriesStep(t2, 6.0, SeriesStep(t2, 20.0, SeriesStep(t2, 42.0, _mm_sub_pd(one, _mm_div_pd(t2, _mm_set1_pd(72.0))))));
  const __m128d b = _mm_mul_pd(_mm_set1_pd(0.5), SeriesStep(t2, 12.0, SeriesStep(t2, 30.0, SeriesStep(t2, 56.0,
                                                   _mm_sub_pd(one, _mm_div_pd(t2, _mm_set1_pd(90.0)))))));
  const auto drift = [&tau](__m128d v, __m128d acc) { return _mm_mul_pd(_mm_add_pd(v, _mm_mul_pd(acc, tau)), tau); };
  const P3 raw{_mm_set_pd(static_cast<double>(p1.x), static_cast<double>(p0.x)),
               _mm_set_pd(static_cast<double>(p1.y), static_cast<double>(p0.y)),
               _mm_set_pd(static_cast<double>(p1.z), static_cast<double>(p0.z))};
  const P3 v = MulAddP(r_li, raw, p_li);
  const P3 c = CrossP(phi, v);
  const P3 cc = CrossP(phi, c);
  const P3 rotated{_mm_add_pd(_mm_add_pd(v.x, _mm_mul_pd(a, c.x)), _mm_mul_pd(b, cc.x)),
                   _mm_add_pd(_mm_add_pd(v.y, _mm_mul_pd(a, c.y)), _mm_mul_pd(b, cc.y)),
                   _mm_add_pd(_mm_add_pd(v.z, _mm_mul_pd(a, c.z)), _mm_mul_pd(b, cc.z))};
  const P3 end = MulAddP(k.m, rotated, k.c);
  alignas(16) double x[2];
  alignas(16) double y[2];
  alignas(16) double z[2];
  _mm_store_pd(x, _mm_add_pd(end.x, drift(k.v.x, k.a.x)));
  _mm_store_pd(y, _mm_add_pd(end.y, drift(k.v.y, k.a.y)));
  _mm_store_pd(z, _mm_add_pd(end.z, drift(k.v.z, k.a.z)));
  *o0 = Eigen::Vector3f(static_cast<float>(x[0]), static_cast<float>(y[0]), static_cast<float>(z[0]));
  *o1 = Eigen::Vector3f(static_cast<float>(x[1]), static_cast<float>(y[1]), static_cast<float>(z[1]));
  return true;
}
#endif

}  // namespace

void ScanDeskewer::Prepare(TimeNs start_time, TimeNs end_time, const std::vector<ImuKnot>& knots,
                           const NavState& state) {
  start_time_ = start_time;
  r_li_ = state.extrinsic_rotation;
  p_li_ = state.extrinsic_translation;
  knots_.clear();
  if (knots.empty()) return;
  Eigen::Matrix3d r_end;
  Eigen::Vector3d p_end;
  PoseAt(knots, end_time, &r_end, &p_end);
  ToEndFrame(knots, r_end, p_end, state, &knots_);
}

// The deskew loop over `count` points, the k-th being point_at(k) (a scan's own points, or the
// ones an index list selects from it). Every point's result depends on that point alone (`hint`
// and the per-time cache only save work), so any split of a scan into parts gives the same bits.
template <typename PointAt>
void ScanDeskewer::DeskewPoints(std::size_t count, const PointAt& point_at, Eigen::Vector3f* out) const {
  if (knots_.empty()) {
    for (std::size_t i = 0; i < count; ++i) {
      const Point& pt = point_at(i);
      out[i] = Eigen::Vector3f(pt.x, pt.y, pt.z);
    }
    return;
  }
  const std::vector<EndFrameKnot>& end_knots = knots_;
  const TimeNs start_time = start_time_;
  const Eigen::Matrix3d& r_li = r_li_;
  const D3 p_li = ToD3(p_li_);
  // Per distinct point time (consecutive points often share one): the knot, the rotation and the
  // drift (V + A τ) τ; the same arithmetic as per point, so the result is bit-identical.
  std::size_t hint = 0;
  TimeNs last_t = 0;
  bool have_last = false;
  ExpRotation rotation;
  D3 drift{0.0, 0.0, 0.0};
#if defined(__SSE2__)
  const SplatMatrix r_li_splat(r_li);
  const P3 p_li_splat = Splat(p_li);
  std::size_t splat_index = 0;
  SplatKnot splat(end_knots[0]);
#endif
  for (std::size_t i = 0; i < count; ++i) {
    const Point& pt = point_at(i);
    const TimeNs t = PointTime(start_time, pt);
#if defined(__SSE2__)
    // Two points of one knot go through the SSE2 lanes; the rest (a knot boundary between them, a
    // rotation step of 0.1 rad or more, the last odd point) through the scalar code below.
    if (i + 1 < count) {
      const Point& next = point_at(i + 1);
      const TimeNs t_next = PointTime(start_time, next);
      if (!KnotCovers(end_knots, hint, t)) hint = KnotIndex(end_knots, t);
      const EndFrameKnot& k = end_knots[hint];
      if (splat_index != hint) {
        splat = SplatKnot(k);
        splat_index = hint;
      }
      if (KnotCovers(end_knots, hint, t_next) && DeskewPair(splat, r_li_splat, p_li_splat, pt, next, NsToSeconds(t - k.t),
                                                            NsToSeconds(t_next - k.t), &out[i], &out[i + 1])) {
        ++i;
        have_last = false;  // `hint` may have moved on from the scalar path's cached time
        continue;
      }
    }
#endif
    if (!have_last || t != last_t) {
      if (!KnotCovers(end_knots, hint, t)) hint = KnotIndex(end_knots, t);
      const EndFrameKnot& k = end_knots[hint];
      const double tau = NsToSeconds(t - k.t);
      rotation = ExpRotation({k.omega.x() * tau, k.omega.y() * tau, k.omega.z() * tau});
      drift = {(k.v.x() + k.a.x() * tau) * tau, (k.v.y() + k.a.y() * tau) * tau, (k.v.z() + k.a.z() * tau) * tau};
      last_t = t;
      have_last = true;
    }
    const EndFrameKnot& k = end_knots[hint];
    const D3 imu_t = MulAdd(r_li, {pt.x, pt.y, pt.z}, p_li);
    // Into the world at the point's time, then into the LiDAR frame at the end (one knot matrix).
    const D3 end = MulAdd(k.m, rotation.Rotate(imu_t), ToD3(k.c));
    out[i] = Eigen::Vector3f(static_cast<float>(end.x + drift.x), static_cast<float>(end.y + drift.y),
                             static_cast<float>(end.z + drift.z));
  }
}

void ScanDeskewer::DeskewSelected(const std::vector<Point>& points, const std::uint32_t* indices, std::size_t count,
                                  Eigen::Vector3f* out) const {
  const auto point_at = [&points, indices](std::size_t k) -> const Point& { return points[indices[k]]; };
  DeskewPoints(count, point_at, out);
}

void ScanDeskewer::DeskewAll(const std::vector<Point>& points, Eigen::Vector3f* out) const {
  const auto point_at = [&points](std::size_t i) -> const Point& { return points[i]; };
  DeskewPoints(points.size(), point_at, out);
}

void DeskewScan(const Scan& scan, TimeNs end_time, const std::vector<ImuKnot>& knots, const NavState& state,
                std::vector<Eigen::Vector3f>* out) {
  ScanDeskewer deskewer;
  deskewer.Prepare(scan.start_time, end_time, knots, state);
  out->resize(scan.points.size());
  deskewer.DeskewAll(scan.points, out->data());
}

void DeskewSelected(const std::vector<Point>& points, const std::vector<std::uint32_t>& indices, TimeNs start_time,
                    TimeNs end_time, const std::vector<ImuKnot>& knots, const NavState& state,
                    std::vector<Eigen::Vector3f>* out) {
  ScanDeskewer deskewer;
  deskewer.Prepare(start_time, end_time, knots, state);
  out->resize(indices.size());
  deskewer.DeskewSelected(points, indices.data(), indices.size(), out->data());
}

std::vector<Eigen::Vector3f> DeskewScan(const Scan& scan, TimeNs end_time, const std::vector<ImuKnot>& knots,
                                        const NavState& state) {
  std::vector<Eigen::Vector3f> out;
  DeskewScan(scan, end_time, knots, state, &out);
  return out;
}

}  // namespace sextant::estimator
