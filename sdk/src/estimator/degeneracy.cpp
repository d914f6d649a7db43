#include "estimator/degeneracy.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "math/so3.hpp"

namespace sextant::estimator {
namespace {

// Eigen's sign of each eigenvector is arbitrary: make the largest component positive so that
// the reported axis is the same for the same geometry.
Eigen::Vector3d CanonicalAxis(const Eigen::Vector3d& v) {
  const Eigen::Vector3d unit = v.normalized();
  Eigen::Index largest = 0;
  unit.cwiseAbs().maxCoeff(&largest);
  return unit(largest) < 0.0 ? Eigen::Vector3d(-unit) : unit;
}

// Generalised decomposition block·v = μ·metric·v with metric = L·Lᵀ: the ordinary one of
// N = L⁻¹·block·L⁻ᵀ, whose eigenvectors u give v = L⁻ᵀu (Vᵀ·metric·V = I).
BlockDegeneracy AnalyzeBlock(const Eigen::Matrix3d& block, double ratio, const Eigen::Matrix3d& metric) {
  const Eigen::LLT<Eigen::Matrix3d> llt(metric);
  const bool scaled = llt.info() == Eigen::Success;
  const Eigen::Matrix3d l = scaled ? Eigen::Matrix3d(llt.matrixL()) : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d m = scaled ? metric : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d sym = 0.5 * (block + block.transpose());
  const Eigen::Matrix3d half = l.triangularView<Eigen::Lower>().solve(sym);  // L⁻¹B
  const Eigen::Matrix3d n = l.triangularView<Eigen::Lower>().solve(half.transpose());  // L⁻¹BL⁻ᵀ
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(0.5 * (n + n.transpose()));
  const Eigen::Matrix3d v = l.transpose().triangularView<Eigen::Upper>().solve(solver.eigenvectors());
  BlockDegeneracy result;
  result.eigenvalues = solver.eigenvalues();
  for (int i = 0; i < 3; ++i) result.axes.col(i) = CanonicalAxis(v.col(i));
  const double largest = result.eigenvalues(2);
  if (!(largest > 0.0)) {
    result.degenerate = 3;
  } else {
    while (result.degenerate < 3 && result.eigenvalues(result.degenerate) < ratio * largest) ++result.degenerate;
  }
  // x = Σ cᵢvᵢ with c = Vᵀ·M·x: keeping the constrained terms is Π = V_c·V_cᵀ·M.
  const int free = result.degenerate;
  result.constrained_projector = v.rightCols(3 - free) * v.rightCols(3 - free).transpose() * m;
  return result;
}

}  // namespace

Degeneracy AnalyzeDegeneracy(const StateMatrix& information, double ratio, const Eigen::Matrix3d& lever_arms) {
  Degeneracy d;
  d.rotation = AnalyzeBlock(information.block<3, 3>(kRot, kRot), ratio, lever_arms);
  d.position = AnalyzeBlock(information.block<3, 3>(kPos, kPos), ratio, Eigen::Matrix3d::Identity());
  return d;
}

Eigen::Matrix3d LeverArmMatrix(const std::vector<Eigen::Vector3d>& points, const NavState& x, double variance) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) {  // in point order: deterministic
    const Eigen::Vector3d b = x.extrinsic_rotation * p + x.extrinsic_translation;
    m.noalias() += math::Hat(b).transpose() * math::Hat(b);  // |b|²I − bbᵀ
  }
  return m / variance;
}

void ProjectOntoConstrained(const Degeneracy& degeneracy, StateMatrix* information, StateVector* gradient) {
  if (!degeneracy.any()) return;
  StateMatrix projector = StateMatrix::Identity();
  projector.block<3, 3>(kRot, kRot) = degeneracy.rotation.constrained_projector;
  projector.block<3, 3>(kPos, kPos) = degeneracy.position.constrained_projector;
  *information = projector.transpose() * (*information) * projector;
  *gradient = projector.transpose() * (*gradient);
}

void ReportDegeneracy(const Degeneracy& degeneracy, const Eigen::Matrix3d& rotation, ScanResult* result) {
  const Eigen::Matrix3d rotation_axes = rotation * degeneracy.rotation.axes;
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    result->position_eigenvalues[k] = degeneracy.position.eigenvalues(i);
    result->rotation_eigenvalues[k] = degeneracy.rotation.eigenvalues(i);
    const Eigen::Vector3d p = degeneracy.position.axes.col(i);
    const Eigen::Vector3d r = rotation_axes.col(i);
    result->position_axes[k] = {p.x(), p.y(), p.z()};
    result->rotation_axes[k] = {r.x(), r.y(), r.z()};
  }
  result->degenerate_position = static_cast<std::uint8_t>(degeneracy.position.degenerate);
  result->degenerate_rotation = static_cast<std::uint8_t>(degeneracy.rotation.degenerate);
}

}  // namespace sextant::estimator
