// Degeneracy of a scan's measurements (after Zhang, Kaess & Singh's solution remapping): the
// eigen-decomposition of the information HᵀR⁻¹H, taken separately on its rotation and position
// 3×3 blocks, shows which directions the scan constrains. An eigenvalue below `ratio` times the
// block's largest marks a direction the geometry leaves free (a corridor's axis, a field's yaw).
// Projecting the information onto the constrained subspace keeps the IMU prediction along the
// free directions instead of letting noise there move the estimate.
//
// Rotation is compared in proportion to its lever arms. The information about a rotation δθ
// about axis v grows with the points' squared distance from that axis: in a corridor 60 m long
// and 2.4 m wide pitch and yaw see lever arms of tens of metres, roll about a metre, so the raw
// block ranks roll 300× below yaw although floor, ceiling and walls pin it to a milliradian.
// The rotation block is therefore decomposed relative to the points' lever-arm matrix
// M = Σ w (|p|²I − ppᵀ) (what the points would give if every normal were ideal): generalised
// eigenvalues μ of I_rot·v = μ·M·v, the share (0..1) of the achievable information each
// rotation gets. A round bore (normals radial) gives roll μ ≈ 0; a box section does not.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "estimator/nav_state.hpp"
#include "sextant/odometry.hpp"

namespace sextant::estimator {

/// One 3×3 block. Thread-safety: a plain value.
struct BlockDegeneracy {
  /// Ascending: the block's eigenvalues (position, m⁻²), or for rotation the generalised ones
  /// relative to the lever-arm matrix (dimensionless, see above; rad⁻² when none was given).
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< column i: unit axis of eigenvalue i
  int degenerate = 0;  ///< the first `degenerate` eigenvalues are below the threshold
  /// Projector onto the constrained axes along the degenerate ones (oblique for rotation:
  /// the generalised axes are M-orthogonal, not orthogonal).
  Eigen::Matrix3d constrained_projector = Eigen::Matrix3d::Identity();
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
/// `lever_arms` is M for the rotation block (LeverArmMatrix); identity (or not positive
/// definite) compares the raw rotation eigenvalues.
Degeneracy AnalyzeDegeneracy(const StateMatrix& information, double ratio,
                             const Eigen::Matrix3d& lever_arms = Eigen::Matrix3d::Identity());

/// M = Σ (|p|²I − ppᵀ)/variance over `points` (LiDAR frame) taken into the IMU body frame with
/// the extrinsic of `x`: the rotation information these points would give with ideal normals.
Eigen::Matrix3d LeverArmMatrix(const std::vector<Eigen::Vector3d>& points, const NavState& x, double variance);

/// Removes the degenerate directions from the measurement information: with Π the projector
/// onto the constrained subspace (identity outside the rotation and position blocks),
/// information ← Πᵀ·information·Π and gradient ← Πᵀ·gradient. The update then leaves the prior
/// (the IMU prediction) untouched along the degenerate directions.
void ProjectOntoConstrained(const Degeneracy& degeneracy, StateMatrix* information, StateVector* gradient);

/// Copies `degeneracy` into the result's degeneracy fields, the rotation axes turned into the
/// world frame with `rotation` (ᴳR_I of the estimate).
void ReportDegeneracy(const Degeneracy& degeneracy, const Eigen::Matrix3d& rotation, ScanResult* result);

}  // namespace sextant::estimator
