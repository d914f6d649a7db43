// The counters of a live IMU source as the C ABI's name/count list (stable snake_case names).
#pragma once

#include <cstdint>
#include <vector>

#include "sextant.h"
#include "sextant/drivers/imu_source.hpp"

namespace sextant::capi {

/// Every counter of `stats` (parser, clock, transport), then "delivered" (samples handed to
/// callbacks), "connected" and "running" (0/1). Names are static storage.
std::vector<sextant_counter> ImuSourceCounters(const drivers::ImuSourceStats& stats, std::uint64_t delivered,
                                               bool running);

}  // namespace sextant::capi
