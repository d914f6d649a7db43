// The real-data registration gate of issue #9: each real scan pair is registered with the engine's
// point-to-plane iterated update and compared with its reference transform, from the identity and
// from a fixed set of starts around the reference (±0.5 m and ±10°: the 8 corners, each with a
// rotation about its own diagonal, and the 6 axis cases, each rotated about its axis).
//
// The two folders hold the same clouds (every count matches) with references 2 cm / 0.22° apart,
// so no estimate can be within 0.3° of both unless it sits between them. The rotation gate from
// the identity is 0.3° against small_gicp's reference and 0.3° plus the references' disagreement
// against fast_gicp's. Measured 2026-12-13: 0.6 cm / 0.18° (small_gicp ref), 2.2 cm / 0.40°
// (fast_gicp ref), and all 14 perturbed starts converge to that same estimate. (Before the coarse
// stages matched against coarser maps, the 6 starts with +x translation settled in a local minimum
// 3.8 cm / 0.85° away, a roll about x with a z offset: the gate below caught it.)
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

#include "math/eigen_conversions.hpp"
#include "point_cloud_files.hpp"
#include "sextant/registration.hpp"
#include "support/shared_data.hpp"

namespace sextant {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Pair {
  std::vector<Point> source;
  std::vector<Point> target;
  Eigen::Isometry3d reference = Eigen::Isometry3d::Identity();
};

Eigen::Isometry3d FromRowMajor(const std::array<double, 16>& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) t.matrix()(r, c) = m[static_cast<std::size_t>(4 * r + c)];
  }
  // Re-orthonormalise the printed rotation (6 digits).
  t.linear() = Eigen::Quaterniond(t.rotation()).normalized().toRotationMatrix();
  return t;
}

struct PoseError {
  double translation_m = 0.0;
  double rotation_deg = 0.0;
};

PoseError Compare(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& reference) {
  const Eigen::Isometry3d delta = reference.inverse() * estimate;
  return {delta.translation().norm(), Eigen::AngleAxisd(delta.rotation()).angle() * 180.0 / kPi};
}

// The 14 perturbations (T_reference · Δ), as (translation, rotation vector).
std::vector<Eigen::Isometry3d> Perturbations() {
  std::vector<Eigen::Isometry3d> out;
  const double angle = 10.0 * kPi / 180.0;
  auto add = [&](const Eigen::Vector3d& t, const Eigen::Vector3d& axis) {
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    d.translation() = t;
    d.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    out.push_back(d);
  };
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d s((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
    add(0.5 * s, s);
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d e = sign * Eigen::Vector3d::Unit(axis);
      add(0.5 * e, e);
    }
  }
  return out;
}

RegistrationConfig GateConfig() {
  RegistrationConfig config;
  config.threads = 2;
  return config;
}

void RunGate(const Pair& pair, const char* name, double identity_rotation_gate_deg, bool perturbed) {
  auto registration = ScanToMapRegistration::Create(pair.target, GateConfig());
  ASSERT_TRUE(registration) << registration.status().ToString();
  EXPECT_EQ((*registration)->target_dropped(), 0U);
  // From the identity: 3 cm / 0.3°.
  auto from_identity = (*registration)->Register(pair.source, Pose{});
  ASSERT_TRUE(from_identity) << from_identity.status().ToString();
  const PoseError e0 = Compare(math::ToIsometry(from_identity->transform), pair.reference);
  std::printf("%s identity: %.4f m %.4f deg, %d iterations, %u matches of %u, rms %.4f m\n", name, e0.translation_m,
              e0.rotation_deg, from_identity->iterations, from_identity->matches, from_identity->source_used,
              from_identity->residual_rms);
  EXPECT_LT(e0.translation_m, 0.03) << name;
  EXPECT_LT(e0.rotation_deg, identity_rotation_gate_deg) << name;
  EXPECT_TRUE(from_identity->converged) << name;
  if (!perturbed) return;
  // From the perturbed starts: 5 cm / 0.5°.
  const std::vector<Eigen::Isometry3d> starts = Perturbations();
  double worst_t = 0.0;
  double worst_r = 0.0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Pose guess = math::FromIsometry(pair.reference * starts[i], 0);
    auto r = (*registration)->Register(pair.source, guess);
    ASSERT_TRUE(r) << name << " start " << i << ": " << r.status().ToString();
    const PoseError e = Compare(math::ToIsometry(r->transform), pair.reference);
    std::printf("%s start %zu: %.4f m %.4f deg, %d iterations, rms %.4f m\n", name, i, e.translation_m, e.rotation_deg,
                r->iterations, r->residual_rms);
    worst_t = std::max(worst_t, e.translation_m);
    worst_r = std::max(worst_r, e.rotation_deg);
    EXPECT_LT(e.translation_m, 0.05) << name << " start " << i;
    EXPECT_LT(e.rotation_deg, 0.5) << name << " start " << i;
    EXPECT_TRUE(r->converged) << name << " start " << i;
  }
  std::printf("%s perturbed (%zu starts): worst %.4f m %.4f deg\n", name, starts.size(), worst_t, worst_r);
}

TEST(RealRegistration, SmallGicpPairWithinTheGate) {
  SEXTANT_REQUIRE_SHARED(dir, "data/registration/small_gicp");
  Pair pair;
  auto source = testing::ReadPly((dir / "source.ply").string());
  auto target = testing::ReadPly((dir / "target.ply").string());
  auto reference = testing::ReadMatrix4((dir / "T_target_source.txt").string());
  ASSERT_TRUE(source) << source.status().ToString();
  ASSERT_TRUE(target) << target.status().ToString();
  ASSERT_TRUE(reference) << reference.status().ToString();
  ASSERT_EQ(source->size(), 69792U);  // the header's vertex count: the reader read them all
  pair.source = std::move(*source);
  pair.target = std::move(*target);
  pair.reference = FromRowMajor(*reference);
  RunGate(pair, "small_gicp", 0.3, /*perturbed=*/true);
}

TEST(RealRegistration, FastGicpPairWithinTheGate) {
  SEXTANT_REQUIRE_SHARED(dir, "data/registration/fast_gicp");
  Pair pair;
  auto source = testing::ReadPcd((dir / "251371071.pcd").string());
  auto target = testing::ReadPcd((dir / "251370668.pcd").string());
  auto reference = testing::ReadMatrix4((dir / "relative.txt").string());
  ASSERT_TRUE(source) << source.status().ToString();
  ASSERT_TRUE(target) << target.status().ToString();
  ASSERT_TRUE(reference) << reference.status().ToString();
  ASSERT_EQ(target->size(), 69088U);
  pair.source = std::move(*source);
  pair.target = std::move(*target);
  pair.reference = FromRowMajor(*reference);
  SEXTANT_REQUIRE_SHARED(other_dir, "data/registration/small_gicp");
  auto other = testing::ReadMatrix4((other_dir / "T_target_source.txt").string());
  ASSERT_TRUE(other) << other.status().ToString();
  const PoseError disagreement = Compare(FromRowMajor(*other), pair.reference);
  EXPECT_LT(disagreement.translation_m, 0.03);  // SOURCES.md: about 2 cm
  // The clouds are small_gicp's (the test above runs the perturbed starts on them); here the
  // reader and the identity gate against this folder's own reference.
  ASSERT_EQ(pair.source.size(), 69792U);
  RunGate(pair, "fast_gicp", 0.3 + disagreement.rotation_deg, /*perturbed=*/false);
}

}  // namespace
}  // namespace sextant
