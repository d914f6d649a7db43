// The iterated error-state Kalman update of FAST-LIO2 (its eq. 18), in the state-dimension form
//   K = (HᵀR⁻¹H + P⁻¹)⁻¹HᵀR⁻¹,
//   x̂^{κ+1} = x̂^κ ⊞ (−K z^κ − (I − KH)(J^κ)⁻¹(x̂^κ ⊟ x̂_k)),   P_k = (I − KH)P  at convergence,
// with P = (J^κ)⁻¹ P̂_k (J^κ)⁻ᵀ. The measurement model is a callback, so that the correspondences
// (nearest neighbours, planes) are found again at every iterate, as the paper does.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <vector>

#include "estimator/degeneracy.hpp"
#include "estimator/nav_state.hpp"

namespace sextant::estimator {

/// Stacked measurements at one iterate: residuals z (m) and Jacobian H (m×24). H is row-major: the
/// matcher writes it a whole row per point, and the update reads it a row at a time.
struct MeasurementBatch {
  Eigen::VectorXd z;
  Eigen::Matrix<double, Eigen::Dynamic, kDof, Eigen::RowMajor> h;
  /// Per-measurement noise variances R_j (m); empty means all equal to the default variance.
  Eigen::VectorXd variance;
  int stable = 0;  ///< rows whose neighbourhood is a stable plane (stability weighting)
};

/// Computes the measurements at a state iterate. Must be deterministic.
using MeasurementModel = std::function<MeasurementBatch(const NavState& iterate)>;

/// Settings of the iterated update; every field has its default.
struct IteratedUpdateOptions {
  int max_iteration = 4;              ///< iterations at most (FAST-LIO's max_iteration)
  double convergence_epsilon = 1e-3;  ///< stop when every |δx| component is below this
  double default_variance = 0.001;    ///< R_j when the batch gives none (FAST-LIO's LASER_POINT_COV)
  int min_measurements = 3;           ///< fewer usable measurements: no update, reported
  double degeneracy_ratio = 0.0;      ///< see AnalyzeDegeneracy (0 = nothing flagged)
  bool degeneracy_remap = false;      ///< project the information onto the constrained subspace
  /// The scan's lever-arm matrix for the rotation block's degeneracy (LeverArmMatrix); identity
  /// compares raw rotation eigenvalues.
  Eigen::Matrix3d degeneracy_lever_arms = Eigen::Matrix3d::Identity();
};

/// What the update did.
struct IteratedUpdateReport {
  int iterations = 0;           ///< iterations run
  bool converged = false;       ///< the last step was below convergence_epsilon
  int measurements = 0;         ///< measurements at the last iterate
  bool updated = false;         ///< false when there were too few measurements
  /// Eigenvalues (ascending) of HᵀR⁻¹H's pose block at the last iterate: small ones mean a
  /// poorly constrained direction (degeneracy).
  Eigen::Matrix<double, 6, 1> information_eigenvalues = Eigen::Matrix<double, 6, 1>::Zero();
  /// RMS of the residuals at the last iterate (m); 0 without measurements.
  double residual_rms = 0.0;
  /// Degenerate directions of the information at the last iterate (before any projection).
  Degeneracy degeneracy;
};

/// Largest over smallest of ascending `eigenvalues`: 0 when all are zero (no information), capped
/// at 1e15 when the smallest is not positive (a singular direction).
double ConditionNumber(const Eigen::Matrix<double, 6, 1>& eigenvalues);

/// Updates the prior (x, p) in place with the measurements of `model`.
IteratedUpdateReport IteratedUpdate(const MeasurementModel& model, const IteratedUpdateOptions& options,
                                    NavState* x, StateMatrix* p);

}  // namespace sextant::estimator
