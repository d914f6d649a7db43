// Scan-to-map registration with the engine's own measurement model and iterated update (LiDAR
// only, no IMU): a map is built from a target cloud, and a source cloud is aligned to it from an
// initial guess by iterated point-to-plane updates with a weak prior on that guess.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sextant/point.hpp"
#include "sextant/pose.hpp"
#include "sextant/status.hpp"

namespace sextant {

/// Registration settings; the names are the engine's (OdometryConfig) where they mean the same.
struct RegistrationConfig {
  double filter_size_surf = 0.5;      ///< m: voxel leaf of the source downsampling (0 = keep all)
  double filter_size_map = 0.2;       ///< m: on-map downsampling cube of the target map
  std::string map_type = "ikd_tree";  ///< "ikd_tree" (exact) or "ivox" (hashed voxels)
  int max_iteration = 40;             ///< iterations per stage at most (each re-finds the correspondences)
  double convergence_epsilon = 1e-5;  ///< stop when every step component (rad, m) is below this
  int num_neighbors = 5;              ///< map neighbours per point for the plane fit
  double max_neighbor_distance = 2.236;  ///< m: a farther neighbour rejects the match
  double plane_threshold = 0.1;       ///< m: every neighbour within this of the fitted plane
  double laser_point_cov = 0.001;     ///< point-to-plane residual variance, m²
  double prior_rotation_std = 1.0;    ///< rad: trust in the initial guess's rotation (weak)
  double prior_translation_std = 10.0;  ///< m: trust in the initial guess's translation (weak)
  int threads = 1;                    ///< matching threads; results do not depend on it
  /// Run two coarse stages first, against copies of the target map downsampled 4× and 2× coarser
  /// than filter_size_map, with the residual gate and plane_threshold loosened by the same factor
  /// and max_neighbor_distance by its square root (at most 10 iterations each): this widens the
  /// basin of convergence. The last stage always uses the map and the settings as given.
  bool coarse_to_fine = true;
};

/// Checks every field; the message names the offending one.
Status ValidateRegistrationConfig(const RegistrationConfig& config);

/// The outcome of one registration. Thread-safety: a plain value.
struct RegistrationResult {
  Pose transform;                  ///< T_target_source: maps source points into the target frame (t = 0)
  int iterations = 0;              ///< iterated-update iterations run, over all stages
  bool converged = false;          ///< the last step was below convergence_epsilon
  std::uint32_t source_points = 0;   ///< points of the source cloud
  std::uint32_t source_dropped = 0;  ///< source points dropped as non-finite or beyond 10 km
  std::uint32_t source_used = 0;     ///< after voxel downsampling
  std::uint32_t matches = 0;         ///< point-to-plane measurements at the last iterate
  double residual_rms = 0.0;         ///< m: RMS of those measurements' residuals
  /// Ascending eigenvalues of the pose information HᵀR⁻¹H (rotation+position).
  std::array<double, 6> information_eigenvalues{};
  /// Largest over smallest of those eigenvalues (capped at 1e15 when singular; 0 without update).
  double information_condition = 0.0;
};

/// A map built once from a target cloud, against which source clouds are registered.
/// Thread-safety: Register is const and may run concurrently from several threads.
class ScanToMapRegistration {
 public:
  /// Builds the map from `target` (target frame; non-finite points are dropped and counted).
  static Result<std::unique_ptr<ScanToMapRegistration>> Create(const std::vector<Point>& target,
                                                                const RegistrationConfig& config = {});
  virtual ~ScanToMapRegistration() = default;

  /// Aligns `source` (in its sensor frame: the residual gate scales with range) to the map from
  /// `initial_guess` (T_target_source). Fails when the source has too few matches.
  virtual Result<RegistrationResult> Register(const std::vector<Point>& source, const Pose& initial_guess) const = 0;
  /// Points in the map.
  virtual std::uint64_t map_points() const = 0;
  /// Target points dropped as non-finite or beyond 10 km.
  virtual std::uint64_t target_dropped() const = 0;
};

}  // namespace sextant
