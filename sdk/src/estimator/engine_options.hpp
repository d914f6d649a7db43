// Engine settings that are not (yet) part of the public OdometryConfig: experiments whose effect
// on the public contract is still to be decided. Engine-internal: not a public header.
#pragma once

#include <memory>

#include "sextant/odometry.hpp"

namespace sextant::estimator {

/// Internal engine switches; every field has its default (the public engine's behaviour).
struct EngineOptions {
  /// The preprocess stage (blind cut, decimation, deskew, voxel filter) on the engine's thread
  /// only instead of the worker pool: the same bits either way (tested); for A/B of the pool's
  /// benefit, which depends on how fast the second core answers (on a loaded machine it loses).
  bool serial_preprocess = false;
};

/// Odometry::Create with internal switches.
Result<std::unique_ptr<Odometry>> CreateOdometry(const OdometryConfig& config, const EngineOptions& options,
                                                 Logger logger = Logger());

}  // namespace sextant::estimator
