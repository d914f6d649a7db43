// Degeneracy detection and the projection of the update onto the constrained subspace.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

#include "estimator/degeneracy.hpp"
#include "estimator/iterated_update.hpp"

namespace sextant::estimator {
namespace {

// Point-to-plane rows for points `p` on planes with normals `n` (identity pose: ∂z/∂δp = n,
// ∂z/∂δθ = −(n × p)ᵀ... the sign does not matter for the information).
MeasurementBatch PlaneRows(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals) {
  MeasurementBatch batch;
  const auto n = static_cast<Eigen::Index>(points.size());
  batch.z = Eigen::VectorXd::Zero(n);
  batch.h = Eigen::Matrix<double, Eigen::Dynamic, kDof>::Zero(n, kDof);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = points[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& u = normals[static_cast<std::size_t>(i)];
    batch.h.block<1, 3>(i, kRot) = p.cross(u).transpose();
    batch.h.block<1, 3>(i, kPos) = u.transpose();
  }
  return batch;
}

// A corridor along x: walls y = ±1.2, floor z = 0, ceiling z = 2.8, sampled from x = −20..20.
MeasurementBatch Corridor() {
  std::vector<Eigen::Vector3d> points, normals;
  for (int i = -20; i <= 20; ++i) {
    for (int j = 0; j < 5; ++j) {
      const double x = i, t = 0.5 * j;
      points.emplace_back(x, 1.2, 0.3 + t);   normals.emplace_back(0, -1, 0);
      points.emplace_back(x, -1.2, 0.3 + t);  normals.emplace_back(0, 1, 0);
      points.emplace_back(x, -1.0 + t, 0.0);  normals.emplace_back(0, 0, 1);
      points.emplace_back(x, -1.0 + t, 2.8);  normals.emplace_back(0, 0, -1);
    }
  }
  return PlaneRows(points, normals);
}

StateMatrix InformationOf(const MeasurementBatch& b) {
  return b.h.transpose() * b.h / 0.001;
}

TEST(Degeneracy, CorridorFlagsItsAxisOnly) {
  const Degeneracy d = AnalyzeDegeneracy(InformationOf(Corridor()), 0.01);
  EXPECT_EQ(d.position.degenerate, 1);
  EXPECT_NEAR(std::fabs(d.position.axes.col(0).x()), 1.0, 1e-9);  // the corridor's axis
  EXPECT_EQ(d.rotation.degenerate, 0);  // walls and floor pin every rotation
  EXPECT_TRUE(d.any());
}

// A long corridor seen to ±40 m (walls y = ±1.2, floor z = 0, ceiling z = 2.8) and the same
// length of a round bore of radius 2 (normals radial): the points and their information.
struct Section {
  std::vector<Eigen::Vector3d> points;
  StateMatrix information;
};
Section LongSection(bool round) {
  std::vector<Eigen::Vector3d> points, normals;
  for (int i = -40; i <= 40; ++i) {
    for (int j = 0; j < 24; ++j) {
      if (round) {
        const double a = 2.0 * 3.14159265358979 * j / 24.0;
        points.emplace_back(i, 2.0 * std::cos(a), 2.0 * std::sin(a));
        normals.emplace_back(0.0, -std::cos(a), -std::sin(a));
      } else {
        const double t = 0.1 * (j % 6);
        const Eigen::Vector3d p[4] = {{0.0, 1.2, 0.3 + 4 * t}, {0.0, -1.2, 0.3 + 4 * t}, {0.0, -1.0 + 4 * t, 0.0}, {0.0, -1.0 + 4 * t, 2.8}};
        const Eigen::Vector3d n[4] = {{0, -1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
        points.push_back(p[j / 6] + Eigen::Vector3d(i, 0, -1.4));  // sensor at mid height
        normals.push_back(n[j / 6]);
      }
    }
  }
  return {points, InformationOf(PlaneRows(points, normals))};
}

// Roll in a box corridor: pitch and yaw see lever arms of tens of metres, roll about a metre, so
// the raw rotation block puts roll far below the others; relative to the lever arms it is as
// well held as pitch. A round bore leaves roll free, and the normalised test says so.
TEST(Degeneracy, RollInALongCorridorIsConstrainedButNotInARoundBore) {
  const Section box = LongSection(false);
  const Degeneracy raw = AnalyzeDegeneracy(box.information, 0.05);
  ASSERT_EQ(raw.rotation.degenerate, 1) << "raw eigenvalues rank roll below 5 % of yaw";
  EXPECT_NEAR(std::fabs(raw.rotation.axes.col(0).x()), 1.0, 1e-6);
  const Eigen::Matrix3d m = LeverArmMatrix(box.points, NavState(), 0.001);
  const Degeneracy d = AnalyzeDegeneracy(box.information, 0.05, m);
  EXPECT_EQ(d.rotation.degenerate, 0);
  EXPECT_GT(d.rotation.eigenvalues(0), 0.1) << "roll gets a real share of its achievable information";
  EXPECT_LE(d.rotation.eigenvalues(2), 1.0 + 1e-9);
  EXPECT_EQ(d.position.degenerate, 1);  // the position block is unchanged: the axis is free
  EXPECT_NEAR(std::fabs(d.position.axes.col(0).x()), 1.0, 1e-9);

  const Section bore = LongSection(true);
  const Degeneracy b = AnalyzeDegeneracy(bore.information, 0.05, LeverArmMatrix(bore.points, NavState(), 0.001));
  ASSERT_EQ(b.rotation.degenerate, 1);
  EXPECT_NEAR(std::fabs(b.rotation.axes.col(0).x()), 1.0, 1e-6) << "the bore's roll";
  EXPECT_LT(b.rotation.eigenvalues(0), 1e-9);
}

// The oblique projector of the normalised rotation block removes exactly the free rotation.
TEST(Degeneracy, ProjectionRemovesTheBoresRoll) {
  const Section bore = LongSection(true);
  StateMatrix info = bore.information;
  info(kRot, kRot) += 1.0;  // a weak roll constraint
  const Degeneracy d = AnalyzeDegeneracy(info, 0.05, LeverArmMatrix(bore.points, NavState(), 0.001));
  ASSERT_EQ(d.rotation.degenerate, 1);
  StateVector gradient = StateVector::Ones();
  const StateMatrix before = info;
  ProjectOntoConstrained(d, &info, &gradient);
  EXPECT_NEAR(info.row(kRot).norm(), 0.0, 1e-6 * before.norm());
  EXPECT_NEAR(gradient(kRot), 0.0, 1e-9);
  EXPECT_NEAR(info(kRot + 1, kRot + 1), before(kRot + 1, kRot + 1), 1e-6 * before(kRot + 1, kRot + 1));
}

TEST(Degeneracy, ClosedRoomIsConstrained) {
  MeasurementBatch corridor = Corridor();
  std::vector<Eigen::Vector3d> points, normals;
  for (int j = 0; j < 5; ++j) {  // end walls at x = ±20
    points.emplace_back(20, -1.0 + 0.5 * j, 1.0);  normals.emplace_back(-1, 0, 0);
    points.emplace_back(-20, -1.0 + 0.5 * j, 1.0); normals.emplace_back(1, 0, 0);
  }
  const StateMatrix info = InformationOf(corridor) + InformationOf(PlaneRows(points, normals));
  const Degeneracy d = AnalyzeDegeneracy(info, 0.01);
  EXPECT_EQ(d.position.degenerate, 0);
  EXPECT_EQ(d.rotation.degenerate, 0);
  EXPECT_EQ(AnalyzeDegeneracy(InformationOf(Corridor()), 0.0).position.degenerate, 0);  // ratio 0: off
}

TEST(Degeneracy, NoInformationIsFullyDegenerate) {
  const Degeneracy d = AnalyzeDegeneracy(StateMatrix::Zero(), 0.01);
  EXPECT_EQ(d.position.degenerate, 3);
  EXPECT_EQ(d.rotation.degenerate, 3);
}

TEST(Degeneracy, ProjectionRemovesOnlyTheFreeDirection) {
  StateMatrix info = InformationOf(Corridor());
  info(kPos, kPos) += 1.0;  // a weak along-axis constraint: below 1 % of the walls'
  StateVector gradient = StateVector::Ones();
  const Degeneracy d = AnalyzeDegeneracy(info, 0.01);
  ASSERT_EQ(d.position.degenerate, 1);
  const StateMatrix before = info;
  ProjectOntoConstrained(d, &info, &gradient);
  EXPECT_NEAR(info.row(kPos).norm(), 0.0, 1e-6);
  EXPECT_NEAR(gradient(kPos), 0.0, 1e-12);
  EXPECT_NEAR(gradient(kPos + 1), 1.0, 1e-12);
  EXPECT_NEAR(info(kPos + 1, kPos + 1), before(kPos + 1, kPos + 1), 1e-6 * before(kPos + 1, kPos + 1));
}

// The update with remapping keeps the prior along the corridor axis even when the measurements
// (here: a few weak rows along x with residuals pulling along it) would move it.
TEST(Degeneracy, RemappedUpdateKeepsThePredictionAlongTheAxis) {
  const MeasurementBatch corridor = Corridor();
  constexpr Eigen::Index kWeak = 10;
  MeasurementBatch batch;
  batch.z = Eigen::VectorXd::Zero(corridor.z.size() + kWeak);
  batch.h = Eigen::Matrix<double, Eigen::Dynamic, kDof>::Zero(batch.z.size(), kDof);
  batch.h.topRows(corridor.h.rows()) = corridor.h;
  for (Eigen::Index i = corridor.z.size(); i < batch.z.size(); ++i) {
    batch.h(i, kPos) = 0.05;  // information 25 against the walls' 2e5: degenerate
    batch.z(i) = 0.01;
  }
  const MeasurementModel model = [&](const NavState&) { return batch; };
  for (const bool remap : {false, true}) {
    IteratedUpdateOptions options;
    options.max_iteration = 1;
    options.degeneracy_ratio = 0.01;
    options.degeneracy_remap = remap;
    NavState x;
    x.position = Eigen::Vector3d(3.0, 0.0, 1.0);
    StateMatrix p = StateMatrix::Identity() * 1e-2;
    const IteratedUpdateReport report = IteratedUpdate(model, options, &x, &p);
    ASSERT_TRUE(report.updated);
    EXPECT_EQ(report.degeneracy.position.degenerate, 1);
    if (remap) {
      EXPECT_NEAR(x.position.x(), 3.0, 1e-12) << "the prediction is kept along the axis";
    } else {
      EXPECT_GT(std::fabs(x.position.x() - 3.0), 0.01) << "without remapping the update moves along it";
    }
  }
}

}  // namespace
}  // namespace sextant::estimator
