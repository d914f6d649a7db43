// Voxel-grid downsampling that keeps raw points: in every occupied cube of side `leaf`, the point
// nearest the cube centre survives (ties: the lower index). Deterministic by construction: the
// winner of a voxel is a total order on (distance, index), independent of the hash table's
// insertion or iteration order, and the kept indices are returned sorted.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sextant::preprocess {

/// Indices (ascending) of the points kept by a voxel filter with cube side `leaf` (> 0; else all
/// points are kept). Non-finite points are never kept.
std::vector<std::uint32_t> VoxelDownsample(const std::vector<Eigen::Vector3f>& points, float leaf);

}  // namespace sextant::preprocess
