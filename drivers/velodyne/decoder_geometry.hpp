// Where a return lands: the calibration's geometry (angles, offsets, the HDL-64E two-point
// near-range distance correction) and the HDL-64E intensity correction. The formulas are the
// HDL-64E S2/S3 manuals' as documented by VeloView and ROS velodyne_pointcloud (docs/velodyne.md).
// Inline: included by decoder_block.cpp only, on the per-point path.
#pragma once

#include <algorithm>
#include <cmath>

#include "sextant/drivers/velodyne.hpp"

namespace sextant::drivers {
namespace velodyne_internal {

// Two-point calibration distances of the HDL-64E near-range correction, metres: the lateral
// (Velodyne X) correction is measured at 2.4 m, the forward (Velodyne Y) one at 1.93 m, and the
// far correction dist_correction at 25.04 m; in between the correction is linear.
inline constexpr float kNearX = 2.4F;
inline constexpr float kNearY = 1.93F;
inline constexpr float kFar = 25.04F;

// The correction to add to the far-corrected distance for a return whose |coordinate| along the
// axis is `along`: dist_corr_near at `near_at`, 0 at kFar (where dist_corr applies alone).
inline float NearCorrection(float far_corr, float near_corr, float along, float near_at) {
  return (far_corr - near_corr) * (along - near_at) / (kFar - near_at) + near_corr - far_corr;
}

}  // namespace velodyne_internal

inline void VelodyneDecoder::Place(const LaserTable& L, std::size_t id, float d, float cs,
                                   float sn, VelodynePoint* p) const {
  // ROS frame: forward x = xy·cos α + h·sin α, left y = −(xy·sin α − h·cos α); the Velodyne
  // manuals' frame is Y-forward with X = xy·sin α − h·cos α (= −y), Y = x.
  if (L.near_range && options_.hdl64_near_range_correction) {
    PlaceNearRange(L, hdl64_[id], d, cs, sn, p);
  } else {
    const float xy = d * L.cos_vert - L.vert_offset * L.sin_vert;
    p->x = xy * cs + L.horiz_offset * sn;
    p->y = -xy * sn + L.horiz_offset * cs;
    p->z = d * L.sin_vert + L.vert_offset * L.cos_vert;
  }
  if (options_.veloview_compatible) {  // VeloView's frame is Y-forward: x_vv = −y, y_vv = x
    const float x = p->x;
    p->x = -p->y;
    p->y = x;
  }
}

inline void VelodyneDecoder::PlaceNearRange(const LaserTable& L, const Hdl64Extras& x, float d,
                                            float cs, float sn, VelodynePoint* p) const {
  // Each axis' distance is corrected at that axis' |coordinate| of the far-corrected return.
  const float xy = d * L.cos_vert - L.vert_offset * L.sin_vert;
  const float lateral = std::fabs(xy * sn - L.horiz_offset * cs);
  const float forward = std::fabs(xy * cs + L.horiz_offset * sn);
  const float dx = d + velodyne_internal::NearCorrection(L.dist_corr, x.dist_corr_x, lateral,
                                                         velodyne_internal::kNearX);
  const float dy = d + velodyne_internal::NearCorrection(L.dist_corr, x.dist_corr_y, forward,
                                                         velodyne_internal::kNearY);
  const float xy_x = dx * L.cos_vert - L.vert_offset * L.sin_vert;  // for the lateral axis
  const float xy_y = dy * L.cos_vert - L.vert_offset * L.sin_vert;  // for the forward axis
  p->x = xy_y * cs + L.horiz_offset * sn;
  p->y = -xy_x * sn + L.horiz_offset * cs;
  // The manuals take z from the forward-corrected distance (asymmetric, but that is the model).
  p->z = dy * L.sin_vert + L.vert_offset * L.cos_vert;
}

inline std::uint8_t VelodyneDecoder::CorrectedIntensity(const Hdl64Extras& x, std::uint16_t raw,
                                                        std::uint8_t reflectivity) const {
  const VelodyneIntensityCorrection mode = options_.hdl64_intensity;
  if (mode == VelodyneIntensityCorrection::kNone) return reflectivity;
  const float r = 1.0F - static_cast<float>(raw) / 65535.0F;
  const float focal_term = x.focal_slope * std::fabs(x.focal_offset - 256.0F * r * r);
  float value = static_cast<float>(reflectivity);
  float lo = x.min_intensity, hi = x.max_intensity;
  if (mode == VelodyneIntensityCorrection::kVeloView) {
    value = std::max(0.0F, (value - x.min_intensity) / (x.max_intensity - x.min_intensity) * 255.0F);
    lo = 1.0F;
    hi = 255.0F;
  }
  value = std::clamp(value + focal_term, lo, hi);
  return static_cast<std::uint8_t>(value);  // truncation, as VeloView and ROS do
}

}  // namespace sextant::drivers
