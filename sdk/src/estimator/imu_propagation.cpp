#include "estimator/imu_propagation.hpp"

#include "math/so3.hpp"

namespace sextant::estimator {

NavState PropagateState(const NavState& x, const ImuInput& u, double dt) {
  const Eigen::Vector3d omega = u.gyro - x.gyro_bias;
  const Eigen::Vector3d accel_world = x.rotation * (u.accel - x.accel_bias) + x.gravity;
  NavState y = x;
  y.rotation = x.rotation * math::Exp(omega * dt);
  y.position = x.position + x.velocity * dt;
  y.velocity = x.velocity + accel_world * dt;
  return y;
}

PropagationJacobians PropagationJacobian(const NavState& x, const ImuInput& u, double dt) {
  const Eigen::Vector3d omega = u.gyro - x.gyro_bias;
  const Eigen::Vector3d accel = u.accel - x.accel_bias;
  const Eigen::Matrix3d jr = math::RightJacobian(omega * dt);
  const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
  PropagationJacobians j;
  j.f_x.setIdentity();
  // δθ' = Exp(−ωΔt)·δθ − Jr(ωΔt)·Δt·δb_ω
  j.f_x.block<3, 3>(kRot, kRot) = math::Exp(-omega * dt);
  j.f_x.block<3, 3>(kRot, kBiasGyro) = -jr * dt;
  // δp' = δp + Δt·δv
  j.f_x.block<3, 3>(kPos, kVel) = i3 * dt;
  // δv' = δv − R[a]×Δt·δθ − RΔt·δb_a + Δt·δg
  j.f_x.block<3, 3>(kVel, kRot) = -x.rotation * math::Hat(accel) * dt;
  j.f_x.block<3, 3>(kVel, kBiasAcc) = -x.rotation * dt;
  j.f_x.block<3, 3>(kVel, kGravity) = i3 * dt;
  j.f_w.setZero();
  j.f_w.block<3, 3>(kRot, 0) = -jr * dt;
  j.f_w.block<3, 3>(kVel, 3) = -x.rotation * dt;
  j.f_w.block<3, 3>(kBiasGyro, 6) = i3 * dt;
  j.f_w.block<3, 3>(kBiasAcc, 9) = i3 * dt;
  return j;
}

namespace {

// M = F_x·P: F_x is the identity except in the rotation, position and velocity rows, so only
// those 9 rows of P change (each a sum of 3×24 products by the non-zero blocks).
void LeftMultiply(const PropagationJacobians& j, StateMatrix* p) {
  const double dt = j.f_x(kPos, kVel);
  const Eigen::Matrix<double, 3, kDof> rot = p->middleRows<3>(kRot);
  p->middleRows<3>(kRot) = j.f_x.block<3, 3>(kRot, kRot) * rot + j.f_x.block<3, 3>(kRot, kBiasGyro) * p->middleRows<3>(kBiasGyro);
  p->middleRows<3>(kPos) += dt * p->middleRows<3>(kVel);
  p->middleRows<3>(kVel) += j.f_x.block<3, 3>(kVel, kRot) * rot + j.f_x.block<3, 3>(kVel, kBiasAcc) * p->middleRows<3>(kBiasAcc) +
                            dt * p->middleRows<3>(kGravity);
}

// M·F_xᵀ: likewise only the rotation, position and velocity columns change.
void RightMultiplyTransposed(const PropagationJacobians& j, StateMatrix* m) {
  const double dt = j.f_x(kPos, kVel);
  const Eigen::Matrix<double, kDof, 3> rot = m->middleCols<3>(kRot);
  m->middleCols<3>(kRot) = rot * j.f_x.block<3, 3>(kRot, kRot).transpose() +
                           m->middleCols<3>(kBiasGyro) * j.f_x.block<3, 3>(kRot, kBiasGyro).transpose();
  m->middleCols<3>(kPos) += dt * m->middleCols<3>(kVel);
  m->middleCols<3>(kVel) += rot * j.f_x.block<3, 3>(kVel, kRot).transpose() +
                            m->middleCols<3>(kBiasAcc) * j.f_x.block<3, 3>(kVel, kBiasAcc).transpose() +
                            dt * m->middleCols<3>(kGravity);
}

}  // namespace

void Propagate(const ImuInput& u, double dt, const ImuNoise& noise, NavState* x, StateMatrix* p) {
  const PropagationJacobians j = PropagationJacobian(*x, u, dt);
  // P = F_x P F_xᵀ + F_w Q F_wᵀ by blocks (the dense 24×24 products were most of this function's
  // cost: F_x has 6 non-identity blocks, F_w one 3×3 block per noise). f_w already carries Δt,
  // so F_w Q F_wᵀ is FAST-LIO's (Δt·F_w) Q (Δt·F_w)ᵀ; Q is diagonal with one variance per noise.
  LeftMultiply(j, p);
  RightMultiplyTransposed(j, p);
  const auto noise_block = [&](int row, int col, double variance) {
    const Eigen::Matrix3d g = j.f_w.block<3, 3>(row, col);
    p->block<3, 3>(row, row) += variance * (g * g.transpose());
  };
  noise_block(kRot, 0, noise.gyr_cov);
  noise_block(kVel, 3, noise.acc_cov);
  noise_block(kBiasGyro, 6, noise.b_gyr_cov);
  noise_block(kBiasAcc, 9, noise.b_acc_cov);
  const StateMatrix symmetric = 0.5 * (*p + p->transpose());  // against rounding; a temporary: no aliasing
  *p = symmetric;
  *x = PropagateState(*x, u, dt);
}

}  // namespace sextant::estimator
