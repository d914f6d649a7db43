// The files a `sextant run` writes at its end, offline or live: the health CSV closed, the
// trajectories (TUM), the map (PLY) and its top view (PNG).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/health_csv.hpp"
#include "common/map_accumulator.hpp"
#include "sextant/pose.hpp"
#include "sextant/status.hpp"

namespace sextant::tools {

/// Where each output goes; an empty path writes nothing.
struct RunOutputPaths {
  std::string trajectory;      ///< pose at every scan end (TUM)
  std::string imu_trajectory;  ///< IMU-rate pose (TUM)
  std::string map;             ///< accumulated map (PLY)
  std::string png;             ///< top view of the map with the trajectory (PNG)
};

/// Closes `health` (if open) and writes every requested output; the first failure is returned
/// and the later outputs are not written. `map` may be null when no map output was requested.
Status WriteRunOutputs(const RunOutputPaths& paths, const std::vector<Pose>& trajectory,
                       const std::vector<Pose>& imu_trajectory, const MapAccumulator* map,
                       std::optional<HealthCsvWriter>* health);

}  // namespace sextant::tools
