// The direct point-to-plane measurement of FAST-LIO2: a raw LiDAR point, transformed by the
// current state, should lie on the plane fitted to its nearest map neighbours.
//   z = uᵀ(ᴳT_I ᴵT_L ᴸp − q) = uᵀ·ᴳp + d   (plane uᵀx + d = 0, |u| = 1)
#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

#include "estimator/nav_state.hpp"

namespace sextant::estimator {

/// A plane uᵀx + d = 0 with unit normal u.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< u, unit length
  double offset = 0.0;                                ///< d
};

/// Fits a plane to `neighbours` (≥ 3) by least squares (uᵀx = −1 scaled, as FAST-LIO does) and
/// accepts it only if every neighbour lies within `max_distance` of it.
std::optional<Plane> FitPlane(const std::vector<Eigen::Vector3d>& neighbours, double max_distance);

/// The point in the world frame under state x: R(R_LI·p + p_LI) + t.
Eigen::Vector3d PointInWorld(const NavState& x, const Eigen::Vector3d& point_lidar);

/// The residual z and its Jacobian row ∂z/∂x̃ (1×24; rotation, position and extrinsic blocks are
/// non-zero; the extrinsic blocks only when `with_extrinsic`).
struct PlaneResidual {
  double z = 0.0;
  Eigen::Matrix<double, 1, kDof> h = Eigen::Matrix<double, 1, kDof>::Zero();
  bool stable = false;  ///< stability weighting: the match's neighbourhood is a stable plane
};
PlaneResidual PointToPlaneResidual(const NavState& x, const Eigen::Vector3d& point_lidar,
                                   const Plane& plane, bool with_extrinsic);

/// FAST-LIO's robustness gate: keep a match when 1 − 0.9·|z|/√‖ᴸp‖ > 0.9, i.e. distant points
/// may be farther from their plane.
bool PassesResidualGate(double z, const Eigen::Vector3d& point_lidar);

}  // namespace sextant::estimator
