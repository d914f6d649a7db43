#include "estimator/iterated_update.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <vector>

#include "math/so3.hpp"

namespace sextant::estimator {
namespace {

// (J^κ)⁻¹ for δ = x̂^κ ⊟ x̂_k. A perturbation x̃ of the iterate moves the difference by
// (x̂^κ ⊞ x̃) ⊟ x̂_k ≈ δ + Jr⁻¹(δθ)·x̃ on the rotation blocks (identity elsewhere), so
// J = blockdiag(Jr⁻¹(δθ), I, ...) and J⁻¹ = blockdiag(Jr(δθ), I, ...).
StateMatrix InverseIterateJacobian(const StateVector& delta) {
  StateMatrix j_inv = StateMatrix::Identity();
  j_inv.block<3, 3>(kRot, kRot) = math::RightJacobian(delta.segment<3>(kRot));
  j_inv.block<3, 3>(kExtRot, kExtRot) = math::RightJacobian(delta.segment<3>(kExtRot));
  return j_inv;
}

// The columns of H with a non-zero entry: point-to-plane rows touch only the pose (and
// extrinsic) blocks, so the products below skip the rest.
std::vector<Eigen::Index> ActiveColumns(const MeasurementBatch& batch) {
  std::vector<Eigen::Index> active;
  for (Eigen::Index c = 0; c < kDof; ++c) {
    if ((batch.h.col(c).array() != 0.0).any()) active.push_back(c);
  }
  return active;
}

// HᵀR⁻¹H and HᵀR⁻¹z, summed in measurement order (deterministic). Entries of inactive columns
// are exactly zero, as the full product would give.
void Information(const MeasurementBatch& batch, double default_variance, StateMatrix* hth,
                 StateVector* htz) {
  hth->setZero();
  htz->setZero();
  const std::vector<Eigen::Index> active = ActiveColumns(batch);
  const bool per_row = batch.variance.size() == batch.z.size();
  for (Eigen::Index j = 0; j < batch.z.size(); ++j) {
    const double w = 1.0 / (per_row ? batch.variance(j) : default_variance);
    for (const Eigen::Index a : active) {
      const double wa = w * batch.h(j, a);
      for (const Eigen::Index b : active) {
        if (b > a) break;
        (*hth)(a, b) += wa * batch.h(j, b);
      }
      (*htz)(a) += wa * batch.z(j);
    }
  }
  for (const Eigen::Index a : active) {
    for (const Eigen::Index b : active) {
      if (b > a) break;
      (*hth)(b, a) = (*hth)(a, b);
    }
  }
}

Eigen::Matrix<double, 6, 1> PoseInformationEigenvalues(const StateMatrix& hth) {
  Eigen::Matrix<double, 6, 6> pose = hth.block<6, 6>(0, 0);
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(pose, Eigen::EigenvaluesOnly).eigenvalues();
}

double ResidualRms(const Eigen::VectorXd& z) {
  if (z.size() == 0) return 0.0;
  double sum = 0.0;
  for (Eigen::Index j = 0; j < z.size(); ++j) sum += z(j) * z(j);  // index order: deterministic
  return std::sqrt(sum / static_cast<double>(z.size()));
}

}  // namespace

double ConditionNumber(const Eigen::Matrix<double, 6, 1>& eigenvalues) {
  constexpr double kCap = 1e15;
  const double largest = eigenvalues(5);
  if (!(largest > 0.0)) return 0.0;
  const double smallest = eigenvalues(0);
  if (!(smallest > 0.0) || largest / smallest > kCap) return kCap;
  return largest / smallest;
}

IteratedUpdateReport IteratedUpdate(const MeasurementModel& model, const IteratedUpdateOptions& options,
                                    NavState* x, StateMatrix* p) {
  IteratedUpdateReport report;
  const NavState prior = *x;
  const StateMatrix prior_covariance = *p;
  NavState iterate = prior;
  StateMatrix gain_h = StateMatrix::Zero();  // K·H at the last iterate
  StateMatrix covariance = prior_covariance;
  for (int k = 0; k < options.max_iteration; ++k) {
    const MeasurementBatch batch = model(iterate);
    report.measurements = static_cast<int>(batch.z.size());
    report.residual_rms = ResidualRms(batch.z);
    if (report.measurements < options.min_measurements) break;
    StateMatrix hth;
    StateVector htz;
    Information(batch, options.default_variance, &hth, &htz);
    report.information_eigenvalues = PoseInformationEigenvalues(hth);
    report.degeneracy = AnalyzeDegeneracy(hth, options.degeneracy_ratio, options.degeneracy_lever_arms);
    if (options.degeneracy_remap) ProjectOntoConstrained(report.degeneracy, &hth, &htz);
    const StateVector delta = BoxMinus(iterate, prior);
    const StateMatrix j_inv = InverseIterateJacobian(delta);
    covariance = j_inv * prior_covariance * j_inv.transpose();
    // (HᵀR⁻¹H + P⁻¹)⁻¹ via a Cholesky-based solve on the information matrix.
    const StateMatrix information = hth + covariance.inverse();
    const Eigen::LDLT<StateMatrix> solver(information);
    gain_h = solver.solve(hth);                 // K·H
    const StateVector k_z = solver.solve(htz);  // K·z
    const StateVector step = -k_z - (StateMatrix::Identity() - gain_h) * j_inv * delta;
    iterate = BoxPlus(iterate, step);
    report.iterations = k + 1;
    report.updated = true;
    report.converged = step.cwiseAbs().maxCoeff() < options.convergence_epsilon;
    if (report.converged) break;
  }
  if (!report.updated) return report;  // too few measurements: keep the prior as it was
  *x = iterate;
  *p = (StateMatrix::Identity() - gain_h) * covariance;
  *p = 0.5 * (*p + p->transpose());
  return report;
}

}  // namespace sextant::estimator
