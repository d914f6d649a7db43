// ScanResult and OdometryCounters as their C structs.
#include "odometry_result.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

#include "handles.hpp"

namespace sextant::capi {

static void Copy3(const Vec3& v, double* out) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

static void Copy4(const Quaternion& q, double* out) {
  out[0] = q.w;
  out[1] = q.x;
  out[2] = q.y;
  out[3] = q.z;
}

// Eigenvalues and their axes, axis i at out_axes[3i..3i+3).
static void CopyEigen(const std::array<double, 3>& values, const std::array<Vec3, 3>& axes, double* out_values,
                      double* out_axes) {
  for (std::size_t i = 0; i < 3; ++i) {
    out_values[i] = values[i];
    Copy3(axes[i], out_axes + 3 * i);
  }
}

// The fields appended after the first release (robustness methods, divergence, degeneracy).
static void CopyHealth(const ScanResult& r, sextant_odometry_result* c) {
  c->residual_rms = r.residual_rms;
  c->information_condition = r.information_condition;
  c->diverged = r.diverged ? 1 : 0;
  c->rejected = r.rejected ? 1 : 0;
  c->divergence_reason = r.divergence_reason.c_str();  // lives as long as `r`: documented per call
  c->voxel_leaf = r.voxel_leaf;
  c->points_noise = r.points_noise;
  c->points_ground = r.points_ground;
  c->segmentation_skipped = r.segmentation_skipped ? 1 : 0;
  c->stable_matches = r.stable_matches;
  CopyEigen(r.position_eigenvalues, r.position_axes, c->position_eigenvalues, c->position_axes);
  CopyEigen(r.rotation_eigenvalues, r.rotation_axes, c->rotation_eigenvalues, c->rotation_axes);
  c->degenerate_position = r.degenerate_position;
  c->degenerate_rotation = r.degenerate_rotation;
  c->processing_ns = r.stage_times.total_ns;
  c->map_bytes = r.map_bytes;
}

sextant_odometry_result ResultToC(const ScanResult& r) {
  sextant_odometry_result c{};
  c.sequence = r.sequence;
  c.pose = capi::ToC(r.state.pose);
  Copy3(r.state.velocity, c.velocity);
  Copy3(r.state.gyro_bias, c.gyro_bias);
  Copy3(r.state.accel_bias, c.accel_bias);
  Copy3(r.state.gravity, c.gravity);
  Copy4(r.state.extrinsic_rotation, c.extrinsic_rotation_wxyz);
  Copy3(r.state.extrinsic_translation, c.extrinsic_translation);
  std::copy(r.state.covariance.begin(), r.state.covariance.end(), c.covariance);
  c.points_in = r.points_in;
  c.points_blind = r.points_blind;
  c.points_used = r.points_used;
  c.matches = r.matches;
  c.iterations = r.iterations;
  c.converged = r.converged ? 1 : 0;
  c.first_scan = r.first_scan ? 1 : 0;
  std::copy(r.information_eigenvalues.begin(), r.information_eigenvalues.end(), c.information_eigenvalues);
  c.map_points = r.map_points;
  c.deskewed_count = r.deskewed.size();
  CopyHealth(r, &c);
  return c;
}


sextant_odometry_counters CountersToC(const OdometryCounters& c) {
  sextant_odometry_counters value{};
  value.imu_samples = c.imu_samples;
  value.imu_out_of_order = c.imu_out_of_order;
  value.scans = c.scans;
  value.scans_before_init = c.scans_before_init;
  value.scans_out_of_order = c.scans_out_of_order;
  value.scans_without_matches = c.scans_without_matches;
  value.imu_nonfinite = c.imu_nonfinite;
  value.imu_ignored = c.imu_ignored;
  value.imu_gaps = c.imu_gaps;
  value.scans_clock_mismatch = c.scans_clock_mismatch;
  value.scans_rejected = c.scans_rejected;
  value.divergences = c.divergences;
  value.reinitializations = c.reinitializations;
  value.scans_degenerate = c.scans_degenerate;
  value.scans_segmentation_skipped = c.scans_segmentation_skipped;
  value.points_noise = c.points_noise;
  value.points_map_skipped = c.points_map_skipped;
  return value;
}

}  // namespace sextant::capi
