// MakeLidarModel: CLI names → simulated sensors, and the option checks they share.
#include <cmath>
#include <string>

#include "sim/lidar_factories.hpp"
#include "sim/lidar_model.hpp"

namespace sextant::sim {

Status CheckLidarSimOptions(const LidarSimOptions& o) {
  if (!(o.range_noise_sigma >= 0.0) || !std::isfinite(o.range_noise_sigma)) {
    return Status(StatusCode::kInvalidArgument, "LiDAR range_noise_sigma must be a finite value >= 0 m");
  }
  if (!(o.dropout_probability >= 0.0 && o.dropout_probability <= 1.0)) {
    return Status(StatusCode::kInvalidArgument, "LiDAR dropout_probability must be in [0, 1]");
  }
  if (!(o.max_range >= 0.0) || !std::isfinite(o.max_range)) {
    return Status(StatusCode::kInvalidArgument, "LiDAR max_range must be a finite value >= 0 m (0 = the model's)");
  }
  if (!(o.dust_density >= 0.0) || !std::isfinite(o.dust_density) || !(o.dust_max_range > 0.0) ||
      !std::isfinite(o.dust_max_range)) {
    return Status(StatusCode::kInvalidArgument, "LiDAR dust_density must be a finite value >= 0 /m and dust_max_range > 0 m");
  }
  if (o.capture_latency_ns < 0) {
    return Status(StatusCode::kInvalidArgument, "LiDAR capture_latency_ns must be >= 0");
  }
  return Status::Ok();
}

Result<std::unique_ptr<LidarModel>> MakeLidarModel(std::string_view name, const LidarSimOptions& options) {
  Status ok = CheckLidarSimOptions(options);
  if (!ok.ok()) return ok;
  if (name == "vlp16") return MakeVelodyneLidar(drivers::VelodyneModel::kVlp16, options);
  if (name == "vlp32c") return MakeVelodyneLidar(drivers::VelodyneModel::kVlp32c, options);
  if (name == "hdl32e") return MakeVelodyneLidar(drivers::VelodyneModel::kHdl32e, options);
  if (name == "vls128") return MakeVelodyneLidar(drivers::VelodyneModel::kVls128, options);
  if (name == "avia") return MakeLivoxAviaLidar(options);
  if (name == "mid360") return MakeLivoxMid360Lidar(options);
  std::string known;
  for (const std::string& n : LidarModelNames()) known += (known.empty() ? "" : ", ") + n;
  return Status(StatusCode::kInvalidArgument,
                "unknown LiDAR model '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> LidarModelNames() {
  return {"vlp16", "vlp32c", "hdl32e", "vls128", "avia", "mid360"};
}

}  // namespace sextant::sim
