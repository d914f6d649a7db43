// "street": an urban block loop of 1 km (300 m × 200 m of streets, 12 m wide, continuing past the
// intersections), lined with buildings of random footprints and heights, lamp poles, trees and
// parked cars; the route drives the loop's centre line at vehicle scale. "long_street": the same
// streets around a 4 km × 3 km block (a 14 km loop: 20 minutes at vehicle speed never come back
// to the start, so the local map cube moves and bounds the map). "long_avenue": the same street
// dead straight for 16 km (one side of a 16 km × 600 m block): motions start near its beginning,
// so 20 minutes at vehicle speed (12 km) never reach its end, and what the moving cube holds is statistically the same all
// the way (no corners, where the cube holds two streets), so memory over a long drive measures
// the engine, not the route.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "sim/scene_parts.hpp"
#include "sim/scenes.hpp"

namespace sextant::sim {
namespace {

constexpr double kBuildingSetback = 10.0;  // m from the street's centre line to the facades
constexpr double kKerb = 6.0;              // m: half the street's width

// One side of a street from a to b (unit direction u, left normal n): facades, poles, trees and
// cars on the side `side` (+1 left of u, −1 right).
void LineStreetSide(Scene* scene, SimRandom* random, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    double side) {
  const Eigen::Vector2d u = (b - a).normalized();
  const Eigen::Vector2d n = side * Eigen::Vector2d(-u.y(), u.x());
  const double length = (b - a).norm();
  const double heading = std::atan2(u.y(), u.x());
  const Eigen::Matrix3d r = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (double s = 2.0; s < length - 2.0;) {  // buildings
    const double width = std::min(random->Uniform(10.0, 30.0), length - 2.0 - s);
    const double depth = random->Uniform(10.0, 20.0);
    const double height = random->Uniform(6.0, 30.0);
    const Eigen::Vector2d c = a + (s + 0.5 * width) * u + (kBuildingSetback + 0.5 * depth) * n;
    if (width > 3.0) {
      scene->Emplace<Box>(Eigen::Vector3d(c.x(), c.y(), 0.5 * height),
                          Eigen::Vector3d(0.5 * width, 0.5 * depth, 0.5 * height),
                          random->Uniform(0.2, 0.7), r);
    }
    s += width + random->Uniform(2.0, 8.0);
  }
  for (double s = 12.0; s < length - 12.0; s += 25.0) {  // lamp poles on the kerb
    const Eigen::Vector2d p = a + s * u + (kKerb + 1.0) * n;
    scene->Emplace<Cylinder>(Eigen::Vector3d(p.x(), p.y(), 0.0), Eigen::Vector3d::UnitZ(), 0.12, 7.0,
                             material::kMetal);
  }
  for (double s = 20.0 + random->Uniform(0.0, 10.0); s < length - 20.0; s += random->Uniform(12.0, 30.0)) {
    const Eigen::Vector2d p = a + s * u + (kKerb + 2.5) * n;  // trees on the sidewalk
    AddTree(scene, Eigen::Vector3d(p.x(), p.y(), 0.0), random->Uniform(0.15, 0.3), random->Uniform(2.5, 4.0),
            random->Uniform(1.5, 2.5));
  }
  for (double s = 25.0; s < length - 25.0; s += random->Uniform(6.0, 40.0)) {  // parked cars
    const Eigen::Vector2d p = a + s * u + (kKerb - 1.3) * n;
    AddCar(scene, Eigen::Vector3d(p.x(), p.y(), 0.0), heading, random->Uniform(0.2, 0.8));
  }
}

// A block loop through `corners` (counter-clockwise), built into `scene`, with its route.
std::unique_ptr<Scene> MakeBlockLoopScene(const char* name, std::uint64_t seed,
                                          const std::vector<Eigen::Vector2d>& corners) {
  auto scene = std::make_unique<Scene>(name, 5.0);
  SimRandom random(DeriveSeed(seed, 0x57EE7));
  scene->Emplace<HalfSpace>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), material::kAsphalt);
  for (std::size_t i = 0; i < corners.size(); ++i) {  // the streets run on 60 m past each corner
    const Eigen::Vector2d& a = corners[i];
    const Eigen::Vector2d& b = corners[(i + 1) % corners.size()];
    const Eigen::Vector2d u = (b - a).normalized();
    // Inner side between the intersections; outer side too, and the street's continuations.
    LineStreetSide(scene.get(), &random, a + kBuildingSetback * u, b - kBuildingSetback * u, 1.0);
    LineStreetSide(scene.get(), &random, a + kBuildingSetback * u, b - kBuildingSetback * u, -1.0);
    for (double side : {1.0, -1.0}) {
      LineStreetSide(scene.get(), &random, b + kBuildingSetback * u, b + (kBuildingSetback + 60.0) * u, side);
    }
  }
  SceneRoute& route = scene->route();
  route.waypoints = corners;
  route.corner_radius = 15.0;
  route.clearance = 3.0;
  route.max_speed = 12.0;
  route.ceiling_height = 5.0;
  scene->Finalize();
  return scene;
}

}  // namespace

std::unique_ptr<Scene> MakeStreetScene(std::uint64_t seed) {
  return MakeBlockLoopScene("street", seed, {{0.0, 0.0}, {300.0, 0.0}, {300.0, 200.0}, {0.0, 200.0}});
}

std::unique_ptr<Scene> MakeLongStreetScene(std::uint64_t seed) {
  return MakeBlockLoopScene("long_street", seed, {{0.0, 0.0}, {4000.0, 0.0}, {4000.0, 3000.0}, {0.0, 3000.0}});
}

std::unique_ptr<Scene> MakeLongAvenueScene(std::uint64_t seed) {
  std::unique_ptr<Scene> scene =
      MakeBlockLoopScene("long_avenue", seed, {{0.0, 0.0}, {16000.0, 0.0}, {16000.0, 600.0}, {0.0, 600.0}});
  // Starts 0.17-2 km into the first 16 km side (of a 33.2 km lap): 20 minutes of driving end
  // before its far corner.
  scene->route().start_from = 0.005;
  scene->route().start_to = 0.06;
  return scene;
}

}  // namespace sextant::sim
