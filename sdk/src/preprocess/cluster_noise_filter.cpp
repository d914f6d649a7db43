#include "preprocess/cluster_noise_filter.hpp"

#include <algorithm>

namespace sextant::preprocess {

ClusterNoiseReport DropNoiseClusters(const RangeImageConfig& config, std::vector<Point>* points,
                                     std::vector<std::uint32_t>* index, bool drop_noise,
                                     std::vector<std::uint8_t>* ground) {
  ClusterNoiseReport report;
  if (ground != nullptr) ground->assign(points->size(), 0);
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
      if (drop_noise) continue;
    }
    (*points)[out] = (*points)[i];
    (*index)[out] = (*index)[i];
    if (ground != nullptr) (*ground)[out] = segmentation.labels[i] == SegmentLabel::kGround ? 1 : 0;
    ++out;
  }
  points->resize(out);
  index->resize(out);
  if (ground != nullptr) ground->resize(out);
  if (!drop_noise) report.noise = 0;  // labelled, not dropped
  return report;
}

}  // namespace sextant::preprocess
