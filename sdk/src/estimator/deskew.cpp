#include "estimator/deskew.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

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

// One knot seen from the LiDAR frame at the scan end: a point p_imu(t) at τ after the knot maps to
//   p_lidar_end = M·Exp(ω τ)·p_imu + c + V τ + A τ²
// with M = R_ILᵀR_endᵀR_k, c = R_ILᵀ(R_endᵀ(p_k − p_end) − p_IL), V = R_ILᵀR_endᵀv_k, A = ½R_ILᵀR_endᵀa_k
// (the extrinsic folded in per knot, not per point).
struct EndFrameKnot {
  TimeNs t = 0;
  Eigen::Matrix3d m;
  Eigen::Vector3d c;
  Eigen::Vector3d v;
  Eigen::Vector3d a;
  Eigen::Vector3d omega;
};

std::vector<EndFrameKnot> ToEndFrame(const std::vector<ImuKnot>& knots, const Eigen::Matrix3d& r_end,
                                     const Eigen::Vector3d& p_end, const NavState& state) {
  std::vector<EndFrameKnot> out(knots.size());
  const Eigen::Matrix3d to_lidar = state.extrinsic_rotation.transpose() * r_end.transpose();
  const Eigen::Matrix3d r_il = state.extrinsic_rotation.transpose();
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const ImuKnot& k = knots[i];
    out[i] = {k.t, to_lidar * k.rotation, to_lidar * (k.position - p_end) - r_il * state.extrinsic_translation,
              to_lidar * k.velocity, 0.5 * (to_lidar * k.accel_world), k.omega};
  }
  return out;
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

// The deskew loop over `count` points, the k-th being point_at(k) (a scan's own points, or the
// ones an index list selects from it).
template <typename PointAt>
void DeskewPoints(std::size_t count, const PointAt& point_at, TimeNs start_time, TimeNs end_time,
                  const std::vector<ImuKnot>& knots, const NavState& state, std::vector<Eigen::Vector3f>* out) {
  out->resize(count);
  if (knots.empty()) {
    for (std::size_t i = 0; i < count; ++i) {
      const Point& pt = point_at(i);
      (*out)[i] = Eigen::Vector3f(pt.x, pt.y, pt.z);
    }
    return;
  }
  Eigen::Matrix3d r_end;
  Eigen::Vector3d p_end;
  PoseAt(knots, end_time, &r_end, &p_end);
  const std::vector<EndFrameKnot> end_knots = ToEndFrame(knots, r_end, p_end, state);
  const Eigen::Matrix3d& r_li = state.extrinsic_rotation;
  const D3 p_li = ToD3(state.extrinsic_translation);
  // Per distinct point time (consecutive points often share one): the knot, the rotation and the
  // drift (V + A τ) τ; the same arithmetic as per point, so the result is bit-identical.
  std::size_t hint = 0;
  TimeNs last_t = 0;
  bool have_last = false;
  ExpRotation rotation;
  D3 drift{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < count; ++i) {
    const Point& pt = point_at(i);
    const TimeNs t = PointTime(start_time, pt);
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
    (*out)[i] = Eigen::Vector3f(static_cast<float>(end.x + drift.x), static_cast<float>(end.y + drift.y),
                                static_cast<float>(end.z + drift.z));
  }
}

}  // namespace

void DeskewScan(const Scan& scan, TimeNs end_time, const std::vector<ImuKnot>& knots, const NavState& state,
                std::vector<Eigen::Vector3f>* out) {
  const auto point_at = [&scan](std::size_t i) -> const Point& { return scan.points[i]; };
  DeskewPoints(scan.points.size(), point_at, scan.start_time, end_time, knots, state, out);
}

void DeskewSelected(const std::vector<Point>& points, const std::vector<std::uint32_t>& indices, TimeNs start_time,
                    TimeNs end_time, const std::vector<ImuKnot>& knots, const NavState& state,
                    std::vector<Eigen::Vector3f>* out) {
  const auto point_at = [&points, &indices](std::size_t k) -> const Point& { return points[indices[k]]; };
  DeskewPoints(indices.size(), point_at, start_time, end_time, knots, state, out);
}

std::vector<Eigen::Vector3f> DeskewScan(const Scan& scan, TimeNs end_time, const std::vector<ImuKnot>& knots,
                                        const NavState& state) {
  std::vector<Eigen::Vector3f> out;
  DeskewScan(scan, end_time, knots, state, &out);
  return out;
}

}  // namespace sextant::estimator
