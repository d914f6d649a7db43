#include "estimator/point_to_plane.hpp"

#include <Eigen/Dense>

#include <cmath>

#include "math/so3.hpp"

namespace sextant::estimator {

std::optional<Plane> FitPlane(const std::vector<Eigen::Vector3d>& neighbours, double max_distance) {
  if (neighbours.size() < 3) return std::nullopt;
  // Solve A·w = −1 for w = u/d in the least-squares sense (planes through the origin are not
  // representable: d = 0 makes w infinite; map points are never all on such a plane in practice,
  // and then the fit is simply rejected). By the normal equations AᵀA·w = −Aᵀ1 (3×3, on the
  // stack): this runs for every point at every search, and AᵀA stays well conditioned for
  // neighbour patches (κ(A)² ≈ (range / patch size)², far below double precision's limit).
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d at1 = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& q : neighbours) {
    ata.noalias() += q * q.transpose();
    at1 += q;
  }
  const Eigen::LDLT<Eigen::Matrix3d> solver(ata);
  if (solver.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d w = solver.solve(-at1);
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
