// Degeneracy of a scan's measurements (after Zhang, Kaess & Singh's solution remapping): the
// eigen-decomposition of the information HᵀR⁻¹H, taken separately on its rotation and position
// 3×3 blocks, shows which directions the scan constrains. An eigenvalue below `ratio` times the
// block's largest marks a direction the geometry leaves free (a corridor's axis, a field's yaw).
// Projecting the information onto the constrained subspace keeps the IMU prediction along the
// free directions instead of letting noise there move the estimate.
#pragma once

#include <Eigen/Core>

#include "estimator/nav_state.hpp"
#include "sextant/odometry.hpp"

namespace sextant::estimator {

/// One 3×3 block. Thread-safety: a plain value.
struct BlockDegeneracy {
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  ///< ascending
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();     ///< column i: unit axis of eigenvalue i
  int degenerate = 0;  ///< the first `degenerate` eigenvalues are below the threshold
};

/// Both blocks, in the error state's frames (rotation: the body frame of the right
/// perturbation; position: the world frame). Thread-safety: a plain value.
struct Degeneracy {
  BlockDegeneracy rotation;
  BlockDegeneracy position;
  bool any() const { return rotation.degenerate > 0 || position.degenerate > 0; }
};

/// Analyses `information` (HᵀR⁻¹H, 24×24). `ratio` 0 flags nothing; a block without any
/// information (largest eigenvalue not positive) has all three directions degenerate.
Degeneracy AnalyzeDegeneracy(const StateMatrix& information, double ratio);

/// Removes the degenerate directions from the measurement information: with Π the projector
/// onto the constrained subspace (identity outside the rotation and position blocks),
/// information ← Πᵀ·information·Π and gradient ← Πᵀ·gradient. The update then leaves the prior
/// (the IMU prediction) untouched along the degenerate directions.
void ProjectOntoConstrained(const Degeneracy& degeneracy, StateMatrix* information, StateVector* gradient);

/// Copies `degeneracy` into the result's degeneracy fields, the rotation axes turned into the
/// world frame with `rotation` (ᴳR_I of the estimate).
void ReportDegeneracy(const Degeneracy& degeneracy, const Eigen::Matrix3d& rotation, ScanResult* result);

}  // namespace sextant::estimator
