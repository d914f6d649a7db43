#include "estimator/iterated_update.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "math/so3.hpp"

namespace sextant::estimator {
namespace {

// (J^κ)⁻¹·v for δ = x̂^κ ⊟ x̂_k. A perturbation x̃ of the iterate moves the difference by
// (x̂^κ ⊞ x̃) ⊟ x̂_k ≈ δ + Jr⁻¹(δθ)·x̃ on the rotation blocks (identity elsewhere), so
// J = blockdiag(Jr⁻¹(δθ), I, ...) and J⁻¹ = blockdiag(Jr(δθ), I, ...).
StateVector InverseIterateJacobianTimes(const StateVector& delta, const StateVector& v) {
  StateVector out = v;
  out.segment<3>(kRot) = math::RightJacobian(delta.segment<3>(kRot)) * v.segment<3>(kRot);
  out.segment<3>(kExtRot) = math::RightJacobian(delta.segment<3>(kExtRot)) * v.segment<3>(kExtRot);
  return out;
}

// The columns of H with a non-zero entry: point-to-plane rows touch only the pose (and
// extrinsic) blocks, so the products below skip the rest.
std::vector<Eigen::Index> ActiveColumns(const MeasurementBatch& batch) {
  std::array<bool, static_cast<std::size_t>(kDof)> nonzero{};
  const double* h = batch.h.data();
  for (Eigen::Index j = 0; j < batch.h.rows(); ++j, h += kDof) {
    for (std::size_t c = 0; c < nonzero.size(); ++c) nonzero[c] = nonzero[c] || h[c] != 0.0;
  }
  std::vector<Eigen::Index> active;
  for (std::size_t c = 0; c < nonzero.size(); ++c) {
    if (nonzero[c]) active.push_back(static_cast<Eigen::Index>(c));
  }
  return active;
}

// Active columns gathered for Information: their indices in a row of H and a local lower triangle.
struct Accumulator {
  static constexpr auto kSide = static_cast<std::size_t>(kDof);
  std::array<std::size_t, kSide> cols{};
  std::array<double, kSide * kSide> lower{};  // (a, b), b <= a, at a * kSide + b
  std::array<double, kSide> rhs{};
};

// Sums of the rows of `batch` over n active columns; N = n known at compile time (0: not).
template <std::size_t N>
void Accumulate(const MeasurementBatch& batch, double default_variance, std::size_t n, Accumulator* acc) {
  if constexpr (N != 0) n = N;
  const bool per_row = batch.variance.size() == batch.z.size();
  const double* z = batch.z.data();
  std::array<double, Accumulator::kSide> row{};
  const double* h = batch.h.data();
  for (Eigen::Index j = 0; j < batch.z.size(); ++j, h += kDof) {
    const double w = 1.0 / (per_row ? batch.variance(j) : default_variance);
    for (std::size_t i = 0; i < n; ++i) row[i] = h[acc->cols[i]];
    for (std::size_t a = 0; a < n; ++a) {
      const double wa = w * row[a];
      double* out = &acc->lower[a * Accumulator::kSide];
      for (std::size_t b = 0; b <= a; ++b) out[b] += wa * row[b];
      acc->rhs[a] += wa * z[j];
    }
  }
}

// HᵀR⁻¹H and HᵀR⁻¹z, summed in measurement order (deterministic). Entries of inactive columns
// are exactly zero, as the full product would give. Every entry sees the same products in the same
// order as the plain triple loop over (j, a, b); the common active sets (the pose: 6 columns, with
// the extrinsic: 12) get loops of fixed length because this runs over every row at every iterate.
void Information(const MeasurementBatch& batch, double default_variance, StateMatrix* hth,
                 StateVector* htz) {
  hth->setZero();
  htz->setZero();
  const std::vector<Eigen::Index> active = ActiveColumns(batch);
  const std::size_t n = active.size();
  Accumulator acc;
  for (std::size_t i = 0; i < n; ++i) acc.cols[i] = static_cast<std::size_t>(active[i]);
  if (n == 6) {
    Accumulate<6>(batch, default_variance, n, &acc);
  } else if (n == 12) {
    Accumulate<12>(batch, default_variance, n, &acc);
  } else {
    Accumulate<0>(batch, default_variance, n, &acc);
  }
  for (std::size_t a = 0; a < n; ++a) {
    (*htz)(active[a]) = acc.rhs[a];
    for (std::size_t b = 0; b <= a; ++b) {
      (*hth)(active[a], active[b]) = acc.lower[a * Accumulator::kSide + b];
      (*hth)(active[b], active[a]) = acc.lower[a * Accumulator::kSide + b];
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

// At most kDof rows / columns, on the stack (no heap per iterate).
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kDof, kDof + 1>;
using TallMatrix = Eigen::Matrix<double, kDof, Eigen::Dynamic, 0, kDof, kDof + 1>;

// Rows / columns where the information has a non-zero entry (the pose, with the extrinsic when
// it is estimated; degeneracy remapping stays inside the pose blocks).
std::vector<Eigen::Index> ActiveIndices(const StateMatrix& hth) {
  std::vector<Eigen::Index> active;
  for (Eigen::Index c = 0; c < kDof; ++c) {
    if ((hth.col(c).array() != 0.0).any()) active.push_back(c);
  }
  return active;
}

// J⁻¹ P J⁻ᵀ with J⁻¹ = blockdiag(Jr(δθ), I, ..., Jr(δθ_LI), I): only the two rotation row and
// column blocks change.
StateMatrix TransformCovariance(const StateVector& delta, const StateMatrix& p) {
  const Eigen::Matrix3d jr = math::RightJacobian(delta.segment<3>(kRot));
  const Eigen::Matrix3d jr_ext = math::RightJacobian(delta.segment<3>(kExtRot));
  StateMatrix c = p;
  c.middleRows<3>(kRot) = jr * p.middleRows<3>(kRot);
  c.middleRows<3>(kExtRot) = jr_ext * p.middleRows<3>(kExtRot);
  const Eigen::Matrix<double, kDof, 3> rot_cols = c.middleCols<3>(kRot);
  const Eigen::Matrix<double, kDof, 3> ext_cols = c.middleCols<3>(kExtRot);
  c.middleCols<3>(kRot) = rot_cols * jr.transpose();
  c.middleCols<3>(kExtRot) = ext_cols * jr_ext.transpose();
  return c;
}

// K·H and K·z for K = (A + P⁻¹)⁻¹HᵀR⁻¹, A = HᵀR⁻¹H zero outside the active set S. Woodbury with
// P_S = P·S, P_SS = SᵀPS, A_S = SᵀAS gives (A + P⁻¹)⁻¹S = P_S(I + A_S P_SS)⁻¹ (valid for a
// singular A_S), so K·H = P_S(I + A_S P_SS)⁻¹A_S Sᵀ and K·z = P_S(I + A_S P_SS)⁻¹ b_S: one |S|×|S|
// solve instead of inverting P and factoring the 24×24 information at every iterate.
// `gain_cols` receives K·H's active columns (24×|S|).
StateVector GainProducts(const StateMatrix& hth, const StateVector& htz, const StateMatrix& p,
                         const std::vector<Eigen::Index>& active, TallMatrix* gain_cols) {
  const auto n = static_cast<Eigen::Index>(active.size());
  TallMatrix p_s(kDof, n);
  SmallMatrix system(n, n);
  SmallMatrix rhs(n, n + 1);
  for (Eigen::Index j = 0; j < n; ++j) p_s.col(j) = p.col(active[static_cast<std::size_t>(j)]);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index ai = active[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < n; ++j) rhs(i, j) = hth(ai, active[static_cast<std::size_t>(j)]);
    rhs(i, n) = htz(ai);
  }
  SmallMatrix p_ss(n, n);
  for (Eigen::Index i = 0; i < n; ++i) p_ss.row(i) = p_s.row(active[static_cast<std::size_t>(i)]);
  system = SmallMatrix::Identity(n, n) + rhs.leftCols(n) * p_ss;
  const SmallMatrix y = system.partialPivLu().solve(rhs);
  *gain_cols = p_s * y.leftCols(n);
  return p_s * y.col(n);
}

// (I − K·H)·v with K·H non-zero only in the active columns.
StateVector ApplyOneMinusGain(const TallMatrix& gain_cols, const std::vector<Eigen::Index>& active, const StateVector& v) {
  StateVector out = v;
  for (std::size_t j = 0; j < active.size(); ++j) out -= gain_cols.col(static_cast<Eigen::Index>(j)) * v(active[j]);
  return out;
}

// (I − K·H)·C likewise, symmetrized.
StateMatrix PosteriorCovariance(const TallMatrix& gain_cols, const std::vector<Eigen::Index>& active, const StateMatrix& c) {
  StateMatrix out = c;
  for (std::size_t j = 0; j < active.size(); ++j) {
    out.noalias() -= gain_cols.col(static_cast<Eigen::Index>(j)) * c.row(active[j]);
  }
  const StateMatrix symmetric = 0.5 * (out + out.transpose());  // a temporary: no aliasing
  return symmetric;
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
  std::vector<Eigen::Index> active;  // of the information at the last iterate
  TallMatrix gain_cols(kDof, 0);     // K·H's active columns at the last iterate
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
    covariance = TransformCovariance(delta, prior_covariance);
    active = ActiveIndices(hth);
    const StateVector k_z = GainProducts(hth, htz, covariance, active, &gain_cols);
    const StateVector step = -k_z - ApplyOneMinusGain(gain_cols, active, InverseIterateJacobianTimes(delta, delta));
    iterate = BoxPlus(iterate, step);
    report.iterations = k + 1;
    report.updated = true;
    report.converged = step.cwiseAbs().maxCoeff() < options.convergence_epsilon;
    if (report.converged) break;
  }
  if (!report.updated) return report;  // too few measurements: keep the prior as it was
  *x = iterate;
  *p = PosteriorCovariance(gain_cols, active, covariance);
  return report;
}

}  // namespace sextant::estimator
