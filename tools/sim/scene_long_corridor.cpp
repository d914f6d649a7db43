// "long_corridor": a 600 m × 2.4 m × 2.8 m corridor with nothing on its walls, walked in its
// middle 80 m: both ends stay more than 250 m away, beyond every simulated LiDAR's range, so no
// return constrains the position along the axis at all (the "corridor" scene's end walls and
// door recesses do, weakly, near its ends). The reference case for degeneracy detection.
#include "sim/scene_parts.hpp"
#include "sim/scenes.hpp"

namespace sextant::sim {

std::unique_ptr<Scene> MakeLongCorridorScene(std::uint64_t /*seed: nothing random here*/) {
  auto scene = std::make_unique<Scene>("long_corridor", 4.0);
  AddRoomShell(scene.get(), {-300.0, -1.2}, {300.0, 1.2}, 0.0, 2.8, 0.3, material::kPaint);
  SceneRoute& route = scene->route();
  route.waypoints = {{-40.0, -0.3}, {40.0, -0.3}, {40.0, 0.3}, {-40.0, 0.3}};
  route.corner_radius = 0.3;
  route.clearance = 0.6;
  route.max_speed = 2.0;
  route.ceiling_height = 2.4;
  scene->Finalize();
  return scene;
}

}  // namespace sextant::sim
