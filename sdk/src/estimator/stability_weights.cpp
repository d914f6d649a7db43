#include "estimator/stability_weights.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace sextant::estimator {

std::size_t StabilityWindow(double range, const StabilityOptions& options) {
  const double r = std::max(0.0, range);
  const double w = options.window_min + (options.window_max - options.window_min) * r / (r + options.kappa);
  return static_cast<std::size_t>(std::max(1L, std::lround(w)));
}

bool IsStablePlane(const std::vector<Eigen::Vector3d>& neighbours, double ratio) {
  if (neighbours.size() < 3) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& q : neighbours) mean += q;
  mean /= static_cast<double>(neighbours.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& q : neighbours) covariance += (q - mean) * (q - mean).transpose();
  covariance /= static_cast<double>(neighbours.size());
  // Ascending: λ₃ = eigenvalues(0), λ₂ = eigenvalues(1).
  const Eigen::Vector3d eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance, Eigen::EigenvaluesOnly).eigenvalues();
  return eigenvalues(1) > ratio * std::max(0.0, eigenvalues(0)) && eigenvalues(1) > 0.0;
}

StabilityWeights ComputeStabilityWeights(std::size_t n_stable, std::size_t n_total, double min_weight) {
  constexpr double kEpsilon = 1e-6;
  StabilityWeights w;
  w.stable = static_cast<double>(n_stable) / (static_cast<double>(n_total) + kEpsilon);
  w.unstable = 1.0 - w.stable;
  w.stable = std::max(w.stable, min_weight);
  w.unstable = std::max(w.unstable, min_weight);
  return w;
}

}  // namespace sextant::estimator
