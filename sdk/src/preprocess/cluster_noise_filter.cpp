#include "preprocess/cluster_noise_filter.hpp"

#include <algorithm>

namespace sextant::preprocess {

ClusterNoiseReport DropNoiseClusters(const RangeImageConfig& config, std::vector<Point>* points,
                                     std::vector<std::uint32_t>* index) {
  ClusterNoiseReport report;
  std::uint32_t rings = 0;
  for (const Point& p : *points) rings = std::max(rings, static_cast<std::uint32_t>(p.ring) + 1U);
  if (rings < kMinSegmentationRings) {
    report.skipped = true;
    return report;
  }
  const Segmentation segmentation = SegmentRangeImage(*points, config);
  report.ground = segmentation.ground;
  std::size_t out = 0;
  for (std::size_t i = 0; i < points->size(); ++i) {
    if (segmentation.labels[i] == SegmentLabel::kNoise) {
      ++report.noise;
      continue;
    }
    (*points)[out] = (*points)[i];
    (*index)[out] = (*index)[i];
    ++out;
  }
  points->resize(out);
  index->resize(out);
  return report;
}

}  // namespace sextant::preprocess
