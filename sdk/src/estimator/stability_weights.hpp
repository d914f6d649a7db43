// Stability-weighted residuals (the geometric-consistency paper, §3.1-3.4, adapted to the direct
// point-to-plane measurement): each matched point's map neighbourhood grows with range,
// W(r) = W_min + (W_max − W_min)·r/(r + κ) neighbours (the map thins out with distance), and is
// classified from the eigenvalues λ₁ ≥ λ₂ ≥ λ₃ of its covariance: a plane is stable when
// λ₂/λ₃ > 6 (spread in two directions, thin in the third). The scan's weights are
// w_s = N_stable/(N_total + ε) for stable rows and w_u = 1 − w_s for the others, applied in the
// Kalman update as R_j = σ²/w_j: when most matches are stable, the few unstable ones (foliage,
// clutter, edges a plane fit straddles) barely count.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace sextant::estimator {

/// Settings; every field has its default. Thread-safety: a plain value.
struct StabilityOptions {
  bool enabled = false;      ///< classify and weight (off: every row has weight 1)
  int window_min = 5;        ///< W_min: neighbours at range 0
  int window_max = 15;       ///< W_max: neighbours far away
  double kappa = 5.0;        ///< m: κ, the range at which W is halfway
  double plane_ratio = 6.0;  ///< stable plane when λ₂ > plane_ratio·λ₃
  double min_weight = 0.01;  ///< floor of a row's weight, so that R_j stays finite
};

/// W(r), rounded to the nearest integer.
std::size_t StabilityWindow(double range, const StabilityOptions& options);

/// Whether `neighbours` (≥ 3) form a stable plane: λ₂ > ratio·λ₃ of their covariance.
bool IsStablePlane(const std::vector<Eigen::Vector3d>& neighbours, double ratio);

/// The weights of one scan's rows. Thread-safety: a plain value.
struct StabilityWeights {
  double stable = 1.0;    ///< w_s
  double unstable = 1.0;  ///< w_u
};

/// w_s = n_stable/(n_total + ε), w_u = 1 − w_s, each at least min_weight.
StabilityWeights ComputeStabilityWeights(std::size_t n_stable, std::size_t n_total, double min_weight);

}  // namespace sextant::estimator
