// The iterated update on a synthetic room: points on known planes seen from a true pose; the
// filter starts from a perturbed prior and must converge to the truth.
#include "estimator/iterated_update.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "estimator/point_to_plane.hpp"
#include "math/so3.hpp"

namespace sextant::estimator {
namespace {

struct Room {
  std::vector<Plane> planes;
  std::vector<Eigen::Vector3d> points_lidar;  // body-frame points
  std::vector<int> plane_of_point;
};

// A 10 × 8 × 3 m box seen from `truth`: sample world points on each wall, express them in the
// LiDAR frame of the true state.
Room MakeRoom(const NavState& truth, std::mt19937_64& rng, bool only_floor) {
  Room room;
  room.planes = {{{0, 0, 1}, 0.0},  {{0, 0, -1}, 3.0}, {{1, 0, 0}, 5.0},
                 {{-1, 0, 0}, 5.0}, {{0, 1, 0}, 4.0},  {{0, -1, 0}, 4.0}};
  std::uniform_real_distribution<double> u(-1, 1);
  const int planes = only_floor ? 1 : 6;
  for (int k = 0; k < planes; ++k) {
    for (int i = 0; i < 60; ++i) {
      Eigen::Vector3d w(4.5 * u(rng), 3.5 * u(rng), 1.5 + 1.4 * u(rng));
      const Plane& pl = room.planes[static_cast<std::size_t>(k)];
      w -= (pl.normal.dot(w) + pl.offset) * pl.normal;  // project onto the plane
      const Eigen::Vector3d imu = truth.rotation.transpose() * (w - truth.position);
      room.points_lidar.push_back(truth.extrinsic_rotation.transpose() * (imu - truth.extrinsic_translation));
      room.plane_of_point.push_back(k);
    }
  }
  return room;
}

MeasurementModel RoomModel(const Room& room, bool with_extrinsic = false) {
  return [&room, with_extrinsic](const NavState& x) {
    MeasurementBatch batch;
    const auto m = static_cast<Eigen::Index>(room.points_lidar.size());
    batch.z.resize(m);
    batch.h.resize(m, kDof);
    for (Eigen::Index j = 0; j < m; ++j) {
      const auto i = static_cast<std::size_t>(j);
      const PlaneResidual r = PointToPlaneResidual(
          x, room.points_lidar[i], room.planes[static_cast<std::size_t>(room.plane_of_point[i])], with_extrinsic);
      batch.z(j) = r.z;
      batch.h.row(j) = r.h;
    }
    return batch;
  };
}

NavState Truth() {
  NavState x;
  x.rotation = math::Exp(Eigen::Vector3d(0.05, -0.03, 0.8));
  x.position = Eigen::Vector3d(1.0, -0.5, 1.2);
  x.extrinsic_translation = Eigen::Vector3d(0.04, 0.0, 0.08);
  return x;
}

TEST(IteratedUpdate, ConvergesToTheTruePoseFromAPerturbedPrior) {
  std::mt19937_64 rng(21);
  const NavState truth = Truth();
  const Room room = MakeRoom(truth, rng, false);
  StateVector perturbation = StateVector::Zero();
  perturbation.segment<3>(kRot) = Eigen::Vector3d(0.03, -0.02, 0.05);
  perturbation.segment<3>(kPos) = Eigen::Vector3d(0.15, -0.1, 0.08);
  NavState x = BoxPlus(truth, perturbation);
  StateMatrix p = StateMatrix::Identity() * 0.01;
  IteratedUpdateOptions options;
  options.max_iteration = 10;
  const IteratedUpdateReport report = IteratedUpdate(RoomModel(room), options, &x, &p);
  EXPECT_TRUE(report.updated);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(report.measurements, 360);
  const StateVector error = BoxMinus(x, truth);
  EXPECT_LT(error.segment<3>(kRot).norm(), 1e-4);
  EXPECT_LT(error.segment<3>(kPos).norm(), 1e-3);
  // The pose block of the covariance shrank.
  EXPECT_LT((p.block<6, 6>(0, 0).trace()), 0.06 * 0.1);
  EXPECT_GT(report.information_eigenvalues.minCoeff(), 1.0);
}

TEST(IteratedUpdate, OnlyAFloorLeavesTheHorizontalDirectionsUnconstrained) {
  std::mt19937_64 rng(22);
  const NavState truth = Truth();
  const Room room = MakeRoom(truth, rng, true);
  NavState x = truth;
  StateMatrix p = StateMatrix::Identity() * 0.01;
  const IteratedUpdateReport report = IteratedUpdate(RoomModel(room), IteratedUpdateOptions{}, &x, &p);
  ASSERT_TRUE(report.updated);
  // A plane constrains 3 of 6 pose directions (height, roll, pitch): three eigenvalues vanish.
  EXPECT_LT(report.information_eigenvalues(2), 1e-6 * report.information_eigenvalues(5));
  EXPECT_GT(report.information_eigenvalues(3), 1.0);
  // x, y and yaw keep their prior uncertainty.
  EXPECT_NEAR(p(kPos, kPos), 0.01, 1e-6);
  EXPECT_NEAR(p(kPos + 1, kPos + 1), 0.01, 1e-6);
  EXPECT_LT(p(kPos + 2, kPos + 2), 1e-4);
}

TEST(IteratedUpdate, TooFewMeasurementsLeaveThePriorUntouched) {
  const NavState truth = Truth();
  NavState x = truth;
  StateMatrix p = StateMatrix::Identity() * 0.01;
  const MeasurementModel empty = [](const NavState&) { return MeasurementBatch{}; };
  const IteratedUpdateReport report = IteratedUpdate(empty, IteratedUpdateOptions{}, &x, &p);
  EXPECT_FALSE(report.updated);
  EXPECT_TRUE(BoxMinus(x, truth).isZero(0.0));
  EXPECT_TRUE(p.isApprox(StateMatrix::Identity() * 0.01, 0.0));
}

TEST(IteratedUpdate, IsDeterministic) {
  std::mt19937_64 rng(23);
  const NavState truth = Truth();
  const Room room = MakeRoom(truth, rng, false);
  StateVector perturbation = StateVector::Zero();
  perturbation.segment<3>(kPos) = Eigen::Vector3d(0.1, 0.1, -0.1);
  NavState a = BoxPlus(truth, perturbation);
  NavState b = a;
  StateMatrix pa = StateMatrix::Identity() * 0.01;
  StateMatrix pb = pa;
  IteratedUpdate(RoomModel(room), IteratedUpdateOptions{}, &a, &pa);
  IteratedUpdate(RoomModel(room), IteratedUpdateOptions{}, &b, &pb);
  EXPECT_EQ(a.position, b.position);  // bit-identical
  EXPECT_EQ(pa, pb);
}

// The update as FAST-LIO2's eq. 18 writes it, with dense 24×24 algebra: the reference for the
// block-sparse (Woodbury) form the filter uses.
void DenseIteratedUpdate(const MeasurementModel& model, int iterations, NavState* x, StateMatrix* p) {
  const NavState prior = *x;
  NavState iterate = prior;
  StateMatrix gain_h = StateMatrix::Zero();
  StateMatrix covariance = *p;
  for (int k = 0; k < iterations; ++k) {
    const MeasurementBatch batch = model(iterate);
    const double w = 1.0 / IteratedUpdateOptions{}.default_variance;
    const StateMatrix hth = w * batch.h.transpose() * batch.h;
    const StateVector htz = w * batch.h.transpose() * batch.z;
    const StateVector delta = BoxMinus(iterate, prior);
    StateMatrix j_inv = StateMatrix::Identity();
    j_inv.block<3, 3>(kRot, kRot) = math::RightJacobian(delta.segment<3>(kRot));
    j_inv.block<3, 3>(kExtRot, kExtRot) = math::RightJacobian(delta.segment<3>(kExtRot));
    covariance = j_inv * (*p) * j_inv.transpose();
    const StateMatrix information_inverse = (hth + covariance.inverse()).inverse();
    gain_h = information_inverse * hth;
    const StateVector step = -information_inverse * htz - (StateMatrix::Identity() - gain_h) * j_inv * delta;
    iterate = BoxPlus(iterate, step);
  }
  *x = iterate;
  *p = (StateMatrix::Identity() - gain_h) * covariance;
}

TEST(IteratedUpdate, EqualsTheDenseInformationFormWithCorrelatedPriorAndExtrinsic) {
  std::mt19937_64 rng(5);
  const NavState truth = Truth();
  const Room room = MakeRoom(truth, rng, false);
  StateVector perturbation = StateVector::Zero();
  perturbation.segment<3>(kRot) = Eigen::Vector3d(0.02, -0.03, 0.05);
  perturbation.segment<3>(kPos) = Eigen::Vector3d(0.1, -0.05, 0.08);
  perturbation.segment<3>(kExtRot) = Eigen::Vector3d(0.01, 0.0, -0.01);
  const NavState prior = BoxPlus(truth, perturbation);
  // A correlated prior: every block coupled to every other.
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  StateMatrix a;
  for (int r = 0; r < kDof; ++r) {
    for (int c = 0; c < kDof; ++c) a(r, c) = u(rng);
  }
  const StateMatrix prior_p = 1e-3 * (a * a.transpose()) + 1e-4 * StateMatrix::Identity();
  IteratedUpdateOptions options;
  options.convergence_epsilon = 0.0;  // run every iterate, as the reference does
  options.max_iteration = 4;
  NavState x = prior;
  StateMatrix p = prior_p;
  IteratedUpdate(RoomModel(room, true), options, &x, &p);
  NavState x_ref = prior;
  StateMatrix p_ref = prior_p;
  DenseIteratedUpdate(RoomModel(room, true), 4, &x_ref, &p_ref);
  EXPECT_LT(BoxMinus(x, x_ref).cwiseAbs().maxCoeff(), 1e-9) << BoxMinus(x, x_ref).transpose();
  EXPECT_LT((p - p_ref).cwiseAbs().maxCoeff(), 1e-9 * p_ref.cwiseAbs().maxCoeff());
  EXPECT_GT(BoxMinus(prior, x).norm(), 0.05);  // it did move: the comparison has teeth
}

}  // namespace
}  // namespace sextant::estimator
