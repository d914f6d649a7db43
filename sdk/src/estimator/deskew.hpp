// Backward propagation (FAST-LIO2's motion compensation): every point, measured at its own time
// during the sweep, is moved into the LiDAR frame at the scan's end time using the IMU-rate
// trajectory between IMU samples.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "estimator/nav_state.hpp"
#include "sextant/point.hpp"

namespace sextant::estimator {

/// The IMU's kinematic state at one IMU sample during a sweep, with the (bias-corrected) body
/// rate and world acceleration held until the next sample.
struct ImuKnot {
  TimeNs t = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< ᴳR_I
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< ᴳp_I
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< ᴳv_I
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();         ///< body rate ω_m − b_ω after t
  Eigen::Vector3d accel_world = Eigen::Vector3d::Zero();   ///< R(a_m − b_a) + g after t
};

/// One knot seen from the LiDAR frame at the scan end: a point p_imu(t) at τ after the knot maps to
///   p_lidar_end = m·Exp(ω τ)·p_imu + c + v τ + a τ²
/// with m = R_ILᵀR_endᵀR_k, c = R_ILᵀ(R_endᵀ(p_k − p_end) − p_IL), v = R_ILᵀR_endᵀv_k, a = ½R_ILᵀR_endᵀa_k
/// (the extrinsic folded in per knot, not per point).
struct EndFrameKnot {
  TimeNs t = 0;
  Eigen::Matrix3d m;
  Eigen::Vector3d c;
  Eigen::Vector3d v;
  Eigen::Vector3d a;
  Eigen::Vector3d omega;
};

/// Deskewing split in its per-scan part (Prepare: the knots in the end frame) and its per-point
/// part, so that several threads can deskew parts of one scan with the knots computed once. A
/// point's result depends on that point and the prepared scan only, never on which part or thread
/// deskews it (the threads write disjoint outputs). Thread-safety: Prepare is not thread-safe;
/// DeskewSelected is const and may run concurrently on disjoint outputs.
class ScanDeskewer {
 public:
  /// Prepares a scan that starts at `start_time` (point time_offset_ns counts from it), moved to
  /// `end_time` through `knots` (sorted by time; none: points are copied) with the extrinsic of
  /// `state`. Reuses its buffer from scan to scan.
  void Prepare(TimeNs start_time, TimeNs end_time, const std::vector<ImuKnot>& knots, const NavState& state);
  /// Writes the deskewed points[indices[k]] into out[k] for k in [0, count).
  void DeskewSelected(const std::vector<Point>& points, const std::uint32_t* indices, std::size_t count,
                      Eigen::Vector3f* out) const;
  /// Writes the deskewed points[k] into out[k] for k in [0, points.size()).
  void DeskewAll(const std::vector<Point>& points, Eigen::Vector3f* out) const;

 private:
  template <typename PointAt>
  void DeskewPoints(std::size_t count, const PointAt& point_at, Eigen::Vector3f* out) const;

  TimeNs start_time_ = 0;
  std::vector<EndFrameKnot> knots_;  // empty: the scan had no knots (points are copied)
  Eigen::Matrix3d r_li_ = Eigen::Matrix3d::Identity();  // LiDAR → IMU rotation
  Eigen::Vector3d p_li_ = Eigen::Vector3d::Zero();      // LiDAR origin in the IMU frame
};

/// The IMU pose at time t from the last knot at or before t (constant rate and acceleration):
/// R = R_k·Exp(ω_k·τ), p = p_k + v_k·τ + ½a_k·τ². Times before the first knot use the first.
void PoseAt(const std::vector<ImuKnot>& knots, TimeNs t, Eigen::Matrix3d* rotation, Eigen::Vector3d* position);

/// Moves every point of `scan` into the LiDAR frame at `end_time` given the knots covering the
/// sweep (sorted by time) and the extrinsic of `state`. Returns the points as float triples in the
/// same order; the scan's other fields are untouched.
std::vector<Eigen::Vector3f> DeskewScan(const Scan& scan, TimeNs end_time, const std::vector<ImuKnot>& knots,
                                        const NavState& state);
/// The same into `out` (resized; its capacity is reused from scan to scan).
void DeskewScan(const Scan& scan, TimeNs end_time, const std::vector<ImuKnot>& knots, const NavState& state,
                std::vector<Eigen::Vector3f>* out);
/// The same for the points `points[indices[k]]` (k in order) of a scan that starts at `start_time`
/// (their time_offset_ns counts from it), without copying them into a Scan first.
void DeskewSelected(const std::vector<Point>& points, const std::vector<std::uint32_t>& indices, TimeNs start_time,
                    TimeNs end_time, const std::vector<ImuKnot>& knots, const NavState& state,
                    std::vector<Eigen::Vector3f>* out);

}  // namespace sextant::estimator
