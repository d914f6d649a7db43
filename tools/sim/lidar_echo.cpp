// Beam → echo: max range, dropout, noise, intensity (formulas in lidar_echo.hpp).
#include "sim/lidar_echo.hpp"

#include <algorithm>
#include <cmath>

namespace sextant::sim {

std::uint8_t LidarIntensity(double reflectivity, double cos_incidence, double range) {
  constexpr double kFalloffRange = 100.0;  // m: where the reported value halves
  const double q = range / kFalloffRange;
  const double v = 255.0 * reflectivity * std::fabs(cos_incidence) / (1.0 + q * q);
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

EchoCaster::EchoCaster(const LidarSimOptions& options, double max_range)
    : rng_(options.seed),
      sigma_(options.range_noise_sigma),
      dropout_(options.dropout_probability),
      max_range_(options.max_range > 0.0 ? options.max_range : max_range),
      dust_density_(options.dust_density),
      dust_max_range_(options.dust_max_range) {}

LidarEcho EchoCaster::Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                           const CastFunction& cast) {
  const bool dropped = rng_.Uniform() < dropout_;
  const double noise = sigma_ * rng_.Gaussian();
  // Distance to the first dust particle on the beam: −ln(U)/μ (1 − U keeps the log finite).
  const double dust = dust_density_ > 0.0 ? -std::log(1.0 - rng_.Uniform()) / dust_density_ : 0.0;
  LidarEcho echo;
  RayHit hit;
  const bool surface = !dropped && cast(origin, direction, max_range_, &hit) && hit.range > 0.0 && hit.range <= max_range_;
  if (!dropped && dust_density_ > 0.0 && dust <= dust_max_range_ && (!surface || dust < hit.range)) {
    // A particle: a weak return at its distance (plus the same range noise), no surface normal.
    echo.true_range = dust;
    echo.range = std::max(0.01, dust + noise);
    echo.hit = true;
    echo.intensity = LidarIntensity(0.05, 1.0, dust);
    return echo;
  }
  if (!surface) return echo;
  echo.true_range = hit.range;
  echo.range = hit.range + noise;
  if (!(echo.range > 0.0)) return echo;
  echo.hit = true;
  echo.intensity = LidarIntensity(hit.reflectivity, hit.normal.dot(direction), hit.range);
  return echo;
}

}  // namespace sextant::sim
