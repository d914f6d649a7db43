// The simulator's scenes by name. Each is built from analytic solids, deterministic for a seed
// (clutter positions and sizes), with a route through its free space (docs/simulator.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sextant/status.hpp"
#include "sim/scene.hpp"

namespace sextant::sim {

/// "office" (default), "corridor", "tunnel", "street", "field", "forest", "long_corridor",
/// "long_street" or "long_avenue", finalized.
/// kInvalidArgument (listing the names) for anything else.
Result<std::unique_ptr<Scene>> MakeScene(std::string_view name, std::uint64_t seed);

/// Every name MakeScene accepts, in the order above.
std::vector<std::string> SceneNames();

// One builder per scene (scene_<name>.cpp); each returns a finalized scene.
std::unique_ptr<Scene> MakeOfficeScene(std::uint64_t seed);
std::unique_ptr<Scene> MakeCorridorScene(std::uint64_t seed);
std::unique_ptr<Scene> MakeTunnelScene(std::uint64_t seed);
std::unique_ptr<Scene> MakeStreetScene(std::uint64_t seed);
std::unique_ptr<Scene> MakeFieldScene(std::uint64_t seed);
std::unique_ptr<Scene> MakeForestScene(std::uint64_t seed);
std::unique_ptr<Scene> MakeLongCorridorScene(std::uint64_t seed);
std::unique_ptr<Scene> MakeLongStreetScene(std::uint64_t seed);
std::unique_ptr<Scene> MakeLongAvenueScene(std::uint64_t seed);

}  // namespace sextant::sim
