#include "estimator/degeneracy.hpp"

#include <Eigen/Eigenvalues>

namespace sextant::estimator {
namespace {

BlockDegeneracy AnalyzeBlock(const Eigen::Matrix3d& block, double ratio) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(0.5 * (block + block.transpose()));
  BlockDegeneracy result;
  result.eigenvalues = solver.eigenvalues();
  result.axes = solver.eigenvectors();
  // Eigen's sign of each eigenvector is arbitrary: make the largest component positive so that
  // the reported axis is the same for the same geometry.
  for (int i = 0; i < 3; ++i) {
    Eigen::Index largest = 0;
    result.axes.col(i).cwiseAbs().maxCoeff(&largest);
    if (result.axes(largest, i) < 0.0) result.axes.col(i) = -result.axes.col(i);
  }
  const double largest = result.eigenvalues(2);
  if (!(largest > 0.0)) {
    result.degenerate = 3;
    return result;
  }
  while (result.degenerate < 3 && result.eigenvalues(result.degenerate) < ratio * largest) ++result.degenerate;
  return result;
}

// Projector onto the span of the constrained axes of one block.
Eigen::Matrix3d ConstrainedProjector(const BlockDegeneracy& block) {
  Eigen::Matrix3d projector = Eigen::Matrix3d::Zero();
  for (int i = block.degenerate; i < 3; ++i) projector += block.axes.col(i) * block.axes.col(i).transpose();
  return projector;
}

}  // namespace

Degeneracy AnalyzeDegeneracy(const StateMatrix& information, double ratio) {
  Degeneracy d;
  d.rotation = AnalyzeBlock(information.block<3, 3>(kRot, kRot), ratio);
  d.position = AnalyzeBlock(information.block<3, 3>(kPos, kPos), ratio);
  return d;
}

void ProjectOntoConstrained(const Degeneracy& degeneracy, StateMatrix* information, StateVector* gradient) {
  if (!degeneracy.any()) return;
  StateMatrix projector = StateMatrix::Identity();
  projector.block<3, 3>(kRot, kRot) = ConstrainedProjector(degeneracy.rotation);
  projector.block<3, 3>(kPos, kPos) = ConstrainedProjector(degeneracy.position);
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
