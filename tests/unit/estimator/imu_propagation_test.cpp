// The propagation Jacobians against numerical differentiation of the discrete map, and the
// propagation against closed-form motion.
#include "estimator/imu_propagation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "math/so3.hpp"

namespace sextant::estimator {
namespace {

NavState MovingState() {
  NavState x;
  x.rotation = math::Exp(Eigen::Vector3d(0.3, -0.5, 1.2));
  x.position = Eigen::Vector3d(1, 2, 3);
  x.velocity = Eigen::Vector3d(0.5, -1.0, 0.2);
  x.gyro_bias = Eigen::Vector3d(0.01, -0.02, 0.005);
  x.accel_bias = Eigen::Vector3d(0.1, 0.05, -0.08);
  x.gravity = Eigen::Vector3d(0.05, -0.02, -9.8);
  x.extrinsic_rotation = math::Exp(Eigen::Vector3d(0.01, 0.02, -0.03));
  x.extrinsic_translation = Eigen::Vector3d(0.1, 0, 0.05);
  return x;
}

ImuInput Input() { return {Eigen::Vector3d(0.8, -2.5, 1.7), Eigen::Vector3d(1.2, 0.3, 9.5)}; }

// The discrete map with noise w = [n_ω, n_a, n_bω, n_ba] entering as in the model.
NavState NoisyStep(const NavState& x, const ImuInput& u, double dt, const Eigen::Matrix<double, 12, 1>& w) {
  ImuInput noisy = u;
  noisy.gyro -= w.segment<3>(0);
  noisy.accel -= w.segment<3>(3);
  NavState y = PropagateState(x, noisy, dt);
  y.gyro_bias += dt * w.segment<3>(6);
  y.accel_bias += dt * w.segment<3>(9);
  return y;
}

TEST(ImuPropagation, StateJacobianMatchesNumericalDerivative) {
  const NavState x = MovingState();
  const ImuInput u = Input();
  for (double dt : {0.001, 0.005, 0.02}) {
    const PropagationJacobians j = PropagationJacobian(x, u, dt);
    const NavState y = PropagateState(x, u, dt);
    StateMatrix numeric;
    const double h = 1e-7;
    for (int k = 0; k < kDof; ++k) {
      const StateVector e = StateVector::Unit(k) * h;
      numeric.col(k) = (BoxMinus(PropagateState(BoxPlus(x, e), u, dt), y) -
                        BoxMinus(PropagateState(BoxPlus(x, -e), u, dt), y)) / (2 * h);
    }
    EXPECT_LT((numeric - j.f_x).cwiseAbs().maxCoeff(), 1e-7) << "dt " << dt << "\n" << (numeric - j.f_x);
  }
}

TEST(ImuPropagation, NoiseJacobianMatchesNumericalDerivative) {
  const NavState x = MovingState();
  const ImuInput u = Input();
  const double dt = 0.005;
  const PropagationJacobians j = PropagationJacobian(x, u, dt);
  const NavState y = PropagateState(x, u, dt);
  Eigen::Matrix<double, kDof, 12> numeric;
  const double h = 1e-7;
  for (int k = 0; k < 12; ++k) {
    const Eigen::Matrix<double, 12, 1> e = Eigen::Matrix<double, 12, 1>::Unit(k) * h;
    numeric.col(k) = (BoxMinus(NoisyStep(x, u, dt, e), y) - BoxMinus(NoisyStep(x, u, dt, -e), y)) / (2 * h);
  }
  EXPECT_LT((numeric - j.f_w).cwiseAbs().maxCoeff(), 1e-8) << (numeric - j.f_w);
}

TEST(ImuPropagation, AtRestNothingMoves) {
  NavState x;  // identity attitude, gravity (0, 0, -9.81)
  StateMatrix p = StateMatrix::Identity() * 1e-6;
  const ImuInput at_rest{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81)};
  for (int i = 0; i < 2000; ++i) Propagate(at_rest, 0.005, ImuNoise{}, &x, &p);
  EXPECT_LT(x.position.norm(), 1e-12);
  EXPECT_LT(x.velocity.norm(), 1e-12);
  EXPECT_TRUE(x.rotation.isIdentity(1e-15));
  // Uncertainty grows, stays symmetric and positive definite.
  EXPECT_GT(p(kPos, kPos), 1e-6);
  EXPECT_TRUE(p.isApprox(p.transpose(), 0.0));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<StateMatrix>(p).eigenvalues().minCoeff(), 0.0);
}

TEST(ImuPropagation, ConstantRateAndAccelerationIntegrateExactlyWhereTheModelIsExact) {
  // Constant body rate: attitude after N steps is Exp(N·ω·dt) exactly (up to rounding).
  NavState x;
  x.gravity.setZero();
  StateMatrix p = StateMatrix::Zero();
  const ImuInput spin{Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero()};
  for (int i = 0; i < 1000; ++i) Propagate(spin, 0.001, ImuNoise{}, &x, &p);
  EXPECT_TRUE(x.rotation.isApprox(math::Exp(Eigen::Vector3d(0, 0, 1.0)), 1e-12));
  // Constant world acceleration with Euler integration: p_N = a·dt²·N(N−1)/2, v_N = a·dt·N.
  NavState y;
  y.gravity.setZero();
  const ImuInput push{Eigen::Vector3d::Zero(), Eigen::Vector3d(2.0, 0, 0)};
  for (int i = 0; i < 100; ++i) Propagate(push, 0.01, ImuNoise{}, &y, &p);
  EXPECT_NEAR(y.velocity.x(), 2.0, 1e-12);
  EXPECT_NEAR(y.position.x(), 2.0 * 0.01 * 0.01 * 100 * 99 / 2, 1e-12);
}

// Propagate works on the blocks of F_x and F_w; it must equal the dense formula it replaces.
TEST(ImuPropagation, BlockCovarianceEqualsTheDenseProduct) {
  std::mt19937_64 rng(7);
  StateMatrix a;
  for (int r = 0; r < kDof; ++r) {
    for (int c = 0; c < kDof; ++c) a(r, c) = static_cast<double>(rng() % 2001) / 1000.0 - 1.0;
  }
  const StateMatrix p0 = a * a.transpose() + StateMatrix::Identity();  // symmetric positive definite
  const ImuNoise noise{0.3, 0.2, 1e-3, 2e-3};
  const NavState x = MovingState();
  const double dt = 0.0025;
  const PropagationJacobians j = PropagationJacobian(x, Input(), dt);
  Eigen::Matrix<double, 12, 1> q;
  q << Eigen::Vector3d::Constant(noise.gyr_cov), Eigen::Vector3d::Constant(noise.acc_cov),
      Eigen::Vector3d::Constant(noise.b_gyr_cov), Eigen::Vector3d::Constant(noise.b_acc_cov);
  const StateMatrix dense = j.f_x * p0 * j.f_x.transpose() + j.f_w * q.asDiagonal() * j.f_w.transpose();
  StateMatrix p = p0;
  NavState y = x;
  Propagate(Input(), dt, noise, &y, &p);
  EXPECT_LT((p - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff()) << (p - dense);
  EXPECT_TRUE(p.isApprox(p.transpose(), 0.0));
  EXPECT_TRUE(y.rotation.isApprox(PropagateState(x, Input(), dt).rotation, 0.0));
}

}  // namespace
}  // namespace sextant::estimator
