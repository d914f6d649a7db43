// Engine settings that are not (yet) part of the public OdometryConfig: experiments whose effect
// on the public contract is still to be decided. Engine-internal: not a public header.
#pragma once

#include <memory>

#include "sextant/odometry.hpp"

namespace sextant::estimator {

/// Internal engine switches; every field has its default (the public engine's behaviour).
struct EngineOptions {
  /// Overlapped map insert: scan k's box deletes and insert run on a background thread while the
  /// engine hands out scan k's pose and propagates and preprocesses scan k+1; the engine waits for
  /// it before anything reads or writes the map again (scan k+1's update, MapPoints, a restart).
  /// Poses, covariances and the map are the same bits as without it (the same operations in the
  /// same order). What changes: ScanResult::map_points / map_bytes of scan k describe the map scan k
  /// was matched against (before its own insert), stage_times.map_ns no longer holds the insert,
  /// and scan k+1's update_ns holds any wait for it.
  bool async_map_insert = false;
  /// The preprocess stage (blind cut, decimation, deskew, voxel filter) on the engine's thread
  /// only instead of the worker pool: the same bits either way (tested); for A/B of the pool's
  /// benefit, which depends on how fast the second core answers (on a loaded machine it loses).
  bool serial_preprocess = false;
};

/// Odometry::Create with internal switches.
Result<std::unique_ptr<Odometry>> CreateOdometry(const OdometryConfig& config, const EngineOptions& options,
                                                 Logger logger = Logger());

}  // namespace sextant::estimator
