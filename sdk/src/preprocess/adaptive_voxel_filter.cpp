#include "preprocess/adaptive_voxel_filter.hpp"

#include <algorithm>


namespace sextant::preprocess {

AdaptiveVoxelFilter::AdaptiveVoxelFilter(AdaptiveVoxelConfig config)
    : config_(config), leaf_(std::clamp(config.initial_leaf, config.min_leaf, config.max_leaf)) {}

std::vector<std::uint32_t> AdaptiveVoxelFilter::Filter(const std::vector<Eigen::Vector3f>& points) {
  std::vector<std::uint32_t> kept;
  filter_.Downsample(points, leaf_, &kept);
  const float ratio = static_cast<float>(kept.size()) / static_cast<float>(std::max(config_.target_points, 1U));
  if (ratio < config_.low_ratio) leaf_ *= config_.shrink;
  if (ratio > config_.high_ratio) leaf_ *= config_.grow;
  leaf_ = std::clamp(leaf_, config_.min_leaf, config_.max_leaf);
  return kept;
}

}  // namespace sextant::preprocess
