// The engine's use of the range-image segmentation: drop the points of too-small clusters (dust,
// spray, mist) from a scan and count the ground. A range image needs a spinning multi-beam LiDAR:
// scans with fewer than kMinSegmentationRings rings (Livox: 1-6 lines in a non-repetitive
// pattern, or no ring numbers at all) are left untouched and reported as skipped.
#pragma once

#include <cstdint>
#include <vector>

#include "preprocess/range_image_segmentation.hpp"
#include "sextant/point.hpp"

namespace sextant::preprocess {

inline constexpr std::uint32_t kMinSegmentationRings = 8;

/// What the filter did to one scan. Thread-safety: a plain value.
struct ClusterNoiseReport {
  std::uint32_t noise = 0;   ///< points dropped as parts of small clusters
  std::uint32_t ground = 0;  ///< points labelled ground (kept)
  bool skipped = false;      ///< fewer than kMinSegmentationRings rings: nothing done
};

/// Removes the noise points from `points` and the same entries of `index` (kept parallel); with
/// `drop_noise` false only labels. `ground`, when given, receives 1 for each remaining point
/// labelled ground and 0 otherwise (parallel to `points`; all 0 when skipped).
ClusterNoiseReport DropNoiseClusters(const RangeImageConfig& config, std::vector<Point>* points,
                                     std::vector<std::uint32_t>* index, bool drop_noise = true,
                                     std::vector<std::uint8_t>* ground = nullptr);

}  // namespace sextant::preprocess
