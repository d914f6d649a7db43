// Adaptive voxel filter (the underground-LIO paper's rule): the downsampling leaf follows the scene
// so that the filtered scan holds about `target_points`, which keeps the per-scan cost of the
// update the same from a narrow corridor (few raw points spread thin: the leaf shrinks) to an open
// field (many: it grows). After each scan the leaf is multiplied by 0.98 when the kept count is
// below 95 % of the target and by 1.02 above 105 %, and clamped to [min_leaf, max_leaf]. The leaf
// used for a scan depends only on the counts of the scans before it: deterministic.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "preprocess/voxel_filter.hpp"

namespace sextant::preprocess {

/// Settings. Thread-safety: a plain value.
struct AdaptiveVoxelConfig {
  std::uint32_t target_points = 10000;  ///< points wanted after filtering
  float initial_leaf = 0.5F;            ///< m: leaf of the first scan
  float min_leaf = 0.05F;               ///< m: the leaf never shrinks below this
  float max_leaf = 2.0F;                ///< m: nor grows above this
  float shrink = 0.98F;                 ///< factor when kept < low_ratio × target
  float grow = 1.02F;                   ///< factor when kept > high_ratio × target
  float low_ratio = 0.95F;              ///< lower edge of the dead band
  float high_ratio = 1.05F;             ///< upper edge of the dead band
};

/// The filter with its state (the current leaf). Thread-safety: not thread-safe; one per stream.
class AdaptiveVoxelFilter {
 public:
  explicit AdaptiveVoxelFilter(AdaptiveVoxelConfig config = {});

  /// Indices (ascending) of the points kept with the current leaf; then adapts the leaf.
  std::vector<std::uint32_t> Filter(const std::vector<Eigen::Vector3f>& points);
  /// The leaf the next Filter() call uses.
  float leaf() const { return leaf_; }

 private:
  AdaptiveVoxelConfig config_;
  float leaf_;
  VoxelFilter filter_;  // its buffers are reused scan after scan
};

}  // namespace sextant::preprocess
