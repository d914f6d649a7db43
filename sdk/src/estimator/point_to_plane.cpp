#include "estimator/point_to_plane.hpp"

#include <Eigen/Dense>

#include <cmath>

#include "math/so3.hpp"

namespace sextant::estimator {

namespace {

// Least-squares w of A·w = −1 (rows of A: the neighbours). Up to kMaxFixedRows neighbours the
// matrix lives on the stack: the fit runs for every point at every search.
constexpr int kMaxFixedRows = 8;

template <typename Matrix>
Eigen::Vector3d SolveForW(const std::vector<Eigen::Vector3d>& neighbours) {
  Matrix a(static_cast<Eigen::Index>(neighbours.size()), 3);
  for (std::size_t i = 0; i < neighbours.size(); ++i) a.row(static_cast<Eigen::Index>(i)) = neighbours[i].transpose();
  using Vector = Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1, 0, Matrix::MaxRowsAtCompileTime, 1>;
  const Vector b = -Vector::Ones(a.rows());
  return a.colPivHouseholderQr().solve(b);
}

}  // namespace

std::optional<Plane> FitPlane(const std::vector<Eigen::Vector3d>& neighbours, double max_distance) {
  if (neighbours.size() < 3) return std::nullopt;
  // Solve A·w = −1 for w = u/d in the least-squares sense (planes through the origin are not
  // representable: d = 0 makes w infinite; map points are never all on such a plane in practice,
  // and then the fit is simply rejected).
  using FixedA = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxFixedRows, 3>;
  const Eigen::Vector3d w = neighbours.size() <= static_cast<std::size_t>(kMaxFixedRows)
                                ? SolveForW<FixedA>(neighbours)
                                : SolveForW<Eigen::MatrixX3d>(neighbours);
  const double norm = w.norm();
  if (!std::isfinite(norm) || norm < 1e-12) return std::nullopt;
  Plane plane;
  plane.normal = w / norm;
  plane.offset = 1.0 / norm;
  for (const Eigen::Vector3d& q : neighbours) {
    if (std::fabs(plane.normal.dot(q) + plane.offset) > max_distance) return std::nullopt;
  }
  return plane;
}

Eigen::Vector3d PointInWorld(const NavState& x, const Eigen::Vector3d& point_lidar) {
  return x.rotation * (x.extrinsic_rotation * point_lidar + x.extrinsic_translation) + x.position;
}

PlaneResidual PointToPlaneResidual(const NavState& x, const Eigen::Vector3d& point_lidar,
                                   const Plane& plane, bool with_extrinsic) {
  const Eigen::Vector3d point_imu = x.extrinsic_rotation * point_lidar + x.extrinsic_translation;
  PlaneResidual r;
  r.z = plane.normal.dot(x.rotation * point_imu + x.position) + plane.offset;
  // R·Exp(δθ)·p ≈ R·p − R[p]×δθ.
  const Eigen::RowVector3d u = plane.normal.transpose();
  r.h.block<1, 3>(0, kRot) = -u * x.rotation * math::Hat(point_imu);
  r.h.block<1, 3>(0, kPos) = u;
  if (with_extrinsic) {
    r.h.block<1, 3>(0, kExtRot) = -u * x.rotation * x.extrinsic_rotation * math::Hat(point_lidar);
    r.h.block<1, 3>(0, kExtPos) = u * x.rotation;
  }
  return r;
}

bool PassesResidualGate(double z, const Eigen::Vector3d& point_lidar) {
  const double range = point_lidar.norm();
  if (range <= 0.0) return false;
  return 1.0 - 0.9 * std::fabs(z) / std::sqrt(range) > 0.9;
}

}  // namespace sextant::estimator
