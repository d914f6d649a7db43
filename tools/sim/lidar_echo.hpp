// One beam of a simulated LiDAR: cast it, then apply what the sensor does to the echo: the max
// range, dropouts, Gaussian range noise and an intensity from reflectivity, incidence and range.
#pragma once

#include <Eigen/Core>

#include <cstdint>

#include "sim/lidar_model.hpp"
#include "sim/lidar_noise.hpp"
#include "sim/sim_types.hpp"

namespace sextant::sim {

/// What the sensor measured for one beam. Thread-safety: a plain value.
struct LidarEcho {
  bool hit = false;             ///< false: no return (miss, out of range or dropout)
  double true_range = 0.0;      ///< m, the exact cast range (tests compare against it)
  double range = 0.0;           ///< m, measured: true range + noise
  std::uint8_t intensity = 0;   ///< 0-255
};

/// Reported intensity: round(255 · ρ · |cos β| / (1 + (r / 100 m)²)), clamped to 0..255, with ρ
/// the surface's diffuse reflectivity and β the incidence angle. Velodyne and Livox report a
/// range-compensated reflectivity, so range only matters far out (the SNR loss: half at 100 m).
std::uint8_t LidarIntensity(double reflectivity, double cos_incidence, double range);

/// Casts beams for one sensor. Draws per cast, in this order: one uniform (dropout), then one
/// Gaussian (noise), then, only with dust_density > 0, one uniform (the dust distance), whether
/// or not the beam hits (a model that casts extra beams only on a hit, like the Velodyne
/// dual-return edge beam, says so). Thread-safety: not thread-safe (owns the RNG).
class EchoCaster {
 public:
  /// `max_range`: the model's; options.max_range > 0 overrides it.
  EchoCaster(const LidarSimOptions& options, double max_range);
  /// Casts the world-frame ray (origin, unit direction).
  LidarEcho Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 const CastFunction& cast);
  double max_range() const { return max_range_; }

 private:
  LidarRng rng_;
  double sigma_;
  double dropout_;
  double max_range_;
  double dust_density_;
  double dust_max_range_;
};

}  // namespace sextant::sim
