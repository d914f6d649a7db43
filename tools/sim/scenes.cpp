#include "sim/scenes.hpp"

namespace sextant::sim {

std::vector<std::string> SceneNames() {
  return {"office", "corridor", "tunnel", "street", "field", "forest", "long_corridor", "long_street",
          "long_avenue"};
}

Result<std::unique_ptr<Scene>> MakeScene(std::string_view name, std::uint64_t seed) {
  if (name == "office") return MakeOfficeScene(seed);
  if (name == "corridor") return MakeCorridorScene(seed);
  if (name == "tunnel") return MakeTunnelScene(seed);
  if (name == "street") return MakeStreetScene(seed);
  if (name == "field") return MakeFieldScene(seed);
  if (name == "forest") return MakeForestScene(seed);
  if (name == "long_corridor") return MakeLongCorridorScene(seed);
  if (name == "long_street") return MakeLongStreetScene(seed);
  if (name == "long_avenue") return MakeLongAvenueScene(seed);
  std::string names;
  for (const auto& n : SceneNames()) names += (names.empty() ? "" : ", ") + n;
  return Status(StatusCode::kInvalidArgument,
                "unknown scene '" + std::string(name) + "' (known: " + names + ")");
}

}  // namespace sextant::sim
