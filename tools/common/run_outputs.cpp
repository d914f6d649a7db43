#include "common/run_outputs.hpp"

#include <algorithm>
#include <cstdint>

#include "common/map_plot.hpp"
#include "common/point_writers.hpp"
#include "sextant/trajectory.hpp"

namespace sextant::tools {
namespace {

Status WriteMapPly(const std::string& path, const std::vector<MapPoint>& points) {
  drivers::VelodyneScan cloud;  // the PLY writer's point type; ring/return/time stay 0
  cloud.points.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cloud.points[i].x = points[i].x;
    cloud.points[i].y = points[i].y;
    cloud.points[i].z = points[i].z;
    cloud.points[i].intensity = static_cast<std::uint8_t>(std::clamp(points[i].intensity, 0.0F, 255.0F));
  }
  return WritePly(path, cloud);
}

}  // namespace

Status WriteRunOutputs(const RunOutputPaths& paths, const std::vector<Pose>& trajectory,
                       const std::vector<Pose>& imu_trajectory, const MapAccumulator* map,
                       std::optional<HealthCsvWriter>* health) {
  if (health != nullptr && health->has_value()) {
    const Status st = (*health)->Close();
    if (!st.ok()) return st;
  }
  if (!paths.trajectory.empty()) {
    const Status st = WriteTumTrajectory(paths.trajectory, trajectory);
    if (!st.ok()) return st;
  }
  if (!paths.imu_trajectory.empty()) {
    const Status st = WriteTumTrajectory(paths.imu_trajectory, imu_trajectory);
    if (!st.ok()) return st;
  }
  if (map == nullptr) return Status::Ok();
  const std::vector<MapPoint> points = map->Points();
  if (!paths.map.empty()) {
    const Status st = WriteMapPly(paths.map, points);
    if (!st.ok()) return st;
  }
  if (!paths.png.empty()) return WriteMapTopView(paths.png, points, trajectory);
  return Status::Ok();
}

}  // namespace sextant::tools
