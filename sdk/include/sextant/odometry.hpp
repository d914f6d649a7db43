// The LiDAR-inertial odometry engine (FAST-LIO2 family): push IMU samples and scans in time
// order, get the state at every scan end, deskewed points and an IMU-rate pose.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sextant/imu_sample.hpp"
#include "sextant/log.hpp"
#include "sextant/point.hpp"
#include "sextant/pose.hpp"
#include "sextant/status.hpp"

namespace sextant {

/// Engine settings. Names are FAST-LIO's where the meaning is the same; every field has its
/// default, and SetOdometryOption sets any of them by that name.
struct OdometryConfig {
  double blind = 0.5;                 ///< m: points nearer than this to the sensor are dropped
  /// Keep every N-th point of each ring / line (1 = all). 3 measured on the gate sequences
  /// (docs/architecture.md): a third of the deskew and voxel work, APE within every gate.
  int point_filter_num = 3;
  double det_range = 100.0;           ///< m: sensor range, used to move the local map
  double filter_size_surf = 0.5;      ///< m: voxel leaf of the scan downsampling before matching
  double filter_size_map = 0.5;       ///< m: on-map downsampling cube of inserted points
  double cube_side_length = 1000.0;   ///< m: side of the local map cube kept around the sensor
  /// Map insert: a scan point is left out when the map already holds a point nearer than this
  /// fraction of filter_size_map (0 = off: every cube a point lands in is filled, FAST-LIO's rule).
  double map_insert_spacing = 0.0;
  std::string map_type = "ikd_tree";  ///< "ikd_tree" (exact) or "ivox" (hashed voxels)
  int max_iteration = 4;              ///< iterated update: iterations at most
  double acc_cov = 0.1;               ///< accelerometer noise variance per sample, (m/s²)²
  double gyr_cov = 0.1;               ///< gyroscope noise variance per sample, (rad/s)²
  double b_acc_cov = 1e-4;            ///< accelerometer bias random walk per sample, (m/s²)²
  double b_gyr_cov = 1e-4;            ///< gyroscope bias random walk per sample, (rad/s)²
  double laser_point_cov = 0.001;     ///< point-to-plane residual variance, m²
  std::array<double, 3> extrinsic_T{0.0, 0.0, 0.0};  ///< LiDAR origin in the IMU frame, m
  std::array<double, 9> extrinsic_R{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< LiDAR-to-IMU rotation, row-major
  bool extrinsic_est_en = false;      ///< estimate the extrinsic online
  double time_offset_lidar_to_imu = 0.0;  ///< s: added to LiDAR times to put them on the IMU clock
  int num_neighbors = 5;              ///< map neighbours per point for the plane fit
  double max_neighbor_distance = 2.236;  ///< m: a farther neighbour rejects the match (√5 m)
  double plane_threshold = 0.1;       ///< m: every neighbour within this of the fitted plane
  double init_window = 1.0;           ///< s: still window for static initialization
  double gravity = 9.80665;           ///< m/s²: local gravity magnitude
  int threads = 1;                    ///< threads for preprocessing and matching (the caller's among them); results do not depend on it
  /// With threads >= 2, scan k's cube move and map insert run on one more thread while the caller
  /// takes scan k's result and feeds scan k+1 (the engine waits for it before the map is read
  /// again): the same poses, covariances and map bits either way, only stage_times differ.
  bool overlap_map_insert = true;
  /// No IMU: a constant-velocity prior between scans (acc_cov / gyr_cov then act as the variance
  /// of the per-scan velocity / rate change, so the pose prior grows by cov·Δt²); no
  /// initialization wait; IMU samples are ignored and counted; the world frame is the first
  /// scan's IMU-body frame (not gravity-aligned).
  bool lidar_only = false;
  double max_imu_gap = 0.05;          ///< s: a longer step between IMU samples is counted and logged as a gap
  /// s: a scan whose end (on the IMU clock) is farther than this from the latest IMU sample is
  /// dropped and counted as a LiDAR/IMU clock disagreement.
  double max_clock_offset = 1.0;
  double divergence_max_velocity = 100.0;   ///< m/s: a faster estimate is treated as divergence
  double divergence_max_residual_rms = 0.5;  ///< m: a larger point-to-plane RMS is treated as divergence
  /// A scan matching fewer than this fraction of its points (once the map exists) is not inserted
  /// into the map and its update is discarded (garbage or a lost track); counted.
  double min_match_ratio = 0.05;

  // Robustness methods (issue #11, docs/robustness.md: what each costs and buys).
  /// Adaptive voxel filter: the scan leaf starts at filter_size_surf and moves ×0.98 / ×1.02 per
  /// scan (within [0.05, 2] m) so that about adaptive_voxel_target points remain.
  bool adaptive_voxel = false;
  int adaptive_voxel_target = 10000;  ///< points wanted per filtered scan (adaptive_voxel)
  /// Range-image segmentation (spinning LiDARs, >= 8 rings; other scans are skipped and counted):
  /// clusters smaller than segment_min_cluster (dust, spray, mist) are dropped before matching.
  bool range_image_filter = false;
  int segment_min_cluster = 30;       ///< range-image cells: smaller clusters are noise
  /// Stability-weighted residuals: each match's map neighbourhood (W(r) = 5 + 10·r/(r + κ)
  /// neighbours) is stable when λ₂/λ₃ > 6; stable rows get R/w_s, unstable R/w_u (w_s = share of
  /// stable matches, w_u = 1 − w_s).
  bool stability_weighting = false;
  double stability_kappa = 5.0;       ///< m: κ of the window W(r) (its midpoint range)
  /// A pose direction is degenerate when its eigenvalue of HᵀR⁻¹H (position 3×3 block; rotation
  /// block relative to the points' lever arms) is below this fraction of the block's largest;
  /// 0 = never flagged.
  double degeneracy_ratio = 0.08;
  /// Keep the IMU prediction along degenerate directions: the update's information is projected
  /// onto the constrained subspace (solution remapping).
  bool degeneracy_remap = false;
  /// Ground vehicles: weight of the residuals of ground points (labelled by the range-image
  /// segmentation, which then runs even with range_image_filter off, dropping nothing) in R:
  /// R_j = laser_point_cov / ground_weight, so > 1 holds roll, pitch and height to the ground
  /// more firmly. 1 = off (no segmentation for it). Spinning LiDARs only (>= 8 rings).
  double ground_weight = 1.0;
};

/// Sets one OdometryConfig field by its name (e.g. "filter_size_surf", "extrinsic_T" as
/// "x,y,z", "extrinsic_R" as 9 comma-separated numbers, "map_type"); the error names the key.
Status SetOdometryOption(OdometryConfig* config, std::string_view key, std::string_view value);

/// Every key SetOdometryOption accepts, in declaration order.
std::vector<std::string> OdometryOptionKeys();

/// Checks every field; the message names the offending one.
Status ValidateOdometryConfig(const OdometryConfig& config);

/// Wall-clock time spent per stage of one scan, in nanoseconds (steady clock). Diagnostics only:
/// measured around the data path, never read by it, and not deterministic (excluded from every
/// reproducibility check). Thread-safety: a plain value.
struct ScanStageTimes {
  std::int64_t propagate_ns = 0;   ///< IMU propagation (or the constant-velocity prediction)
  std::int64_t preprocess_ns = 0;  ///< blind / decimation, deskew, voxel filter
  std::int64_t update_ns = 0;      ///< iterated update with its matching (and any wait for the previous insert)
  /// Local-map cube move and map insert; with overlap_map_insert only handing the insert over
  /// (its time then overlaps the caller's, and a wait for it lands in the next scan's update_ns).
  std::int64_t map_ns = 0;
  std::int64_t total_ns = 0;       ///< the whole scan
};

/// What happened to one scan. Thread-safety: a plain value.
struct ScanResult {
  std::uint32_t sequence = 0;       ///< Scan::sequence of the input
  State state;                      ///< at the scan's end time (IMU frame in the world frame)
  std::vector<Point> deskewed;      ///< downsampled points used for matching, deskewed into the
                                    ///< LiDAR frame at the scan end (time offsets kept)
  std::uint32_t points_in = 0;      ///< points of the input scan
  std::uint32_t points_blind = 0;   ///< dropped: nearer than `blind`, non-finite, or beyond 10 km
  std::uint32_t points_used = 0;    ///< after decimation and voxel downsampling
  std::uint32_t matches = 0;        ///< point-to-plane measurements at the last iterate
  int iterations = 0;               ///< iterated-update iterations
  bool converged = false;           ///< the update converged within max_iteration
  bool first_scan = false;          ///< the scan only seeded the map
  /// Ascending eigenvalues of the pose information HᵀR⁻¹H (rotation+position): a small one
  /// flags a direction the scan did not constrain (degeneracy).
  std::array<double, 6> information_eigenvalues{};
  std::uint64_t map_points = 0;     ///< points in the map the scan was matched against (before its insert)
  std::uint64_t map_bytes = 0;      ///< bytes that map holds (its MemoryUsage)
  double residual_rms = 0.0;        ///< m: RMS of the point-to-plane residuals at the last iterate
  /// Largest over smallest information eigenvalue (1 = isotropic; capped at 1e15 when a
  /// direction is unconstrained; 0 without update).
  double information_condition = 0.0;
  ScanStageTimes stage_times;       ///< wall-clock diagnostics; not deterministic
  /// The estimate diverged at this scan (non-finite state or covariance, velocity or residual
  /// beyond the divergence_* limits, covariance not positive definite). The engine then reset to
  /// the last good state carried forward at constant velocity (after 3 divergences in a row: a
  /// fresh map and, with an IMU, a new static initialization); `state` is that reset state.
  bool diverged = false;
  std::string divergence_reason;    ///< what diverged, with the offending value ("" when none)
  /// The scan matched fewer than min_match_ratio of its points: its update was discarded and it
  /// was not inserted into the map (`state` is the prediction).
  bool rejected = false;
  // Robustness methods (docs/robustness.md); zero / false when the method is off.
  double voxel_leaf = 0.0;          ///< m: leaf the scan was downsampled with
  std::uint32_t points_noise = 0;   ///< dropped by range_image_filter: clusters too small (dust)
  std::uint32_t points_ground = 0;  ///< labelled ground by range_image_filter or ground_weight (kept)
  bool segmentation_skipped = false;  ///< range_image_filter on but the scan has < 8 rings (Livox)
  std::uint32_t stable_matches = 0;   ///< stability_weighting: matches whose neighbourhood is stable
  /// Degeneracy at the last iterate: ascending eigenvalues of the position 3×3 block of HᵀR⁻¹H
  /// (m⁻²) and of the rotation block relative to the points' lever arms (0..1: the share of the
  /// information ideal normals would give about that rotation; docs/robustness.md), with their
  /// unit axes in the world frame; the first degenerate_* of each are below degeneracy_ratio ×
  /// the block's largest (unconstrained).
  std::array<double, 3> position_eigenvalues{};
  std::array<Vec3, 3> position_axes{};
  std::array<double, 3> rotation_eigenvalues{};
  std::array<Vec3, 3> rotation_axes{};
  std::uint8_t degenerate_position = 0;  ///< unconstrained position directions (0-3)
  std::uint8_t degenerate_rotation = 0;  ///< unconstrained rotation directions (0-3)
};

/// Counters of everything the engine discarded, by reason.
struct OdometryCounters {
  std::uint64_t imu_samples = 0;            ///< accepted IMU samples
  std::uint64_t imu_out_of_order = 0;       ///< rejected: older than the previous sample
  std::uint64_t scans = 0;                  ///< scans processed
  std::uint64_t scans_before_init = 0;      ///< dropped: arrived before static initialization
  std::uint64_t scans_out_of_order = 0;     ///< rejected: ended before the previous scan
  std::uint64_t scans_without_matches = 0;  ///< processed with too few matches (no update)
  std::uint64_t imu_nonfinite = 0;          ///< rejected: NaN or infinite gyro / accel
  std::uint64_t imu_ignored = 0;            ///< ignored: lidar_only mode
  std::uint64_t imu_gaps = 0;               ///< steps between samples longer than max_imu_gap
  std::uint64_t scans_clock_mismatch = 0;   ///< dropped: farther than max_clock_offset from the IMU
  std::uint64_t scans_rejected = 0;         ///< matched below min_match_ratio (see ScanResult::rejected)
  std::uint64_t divergences = 0;            ///< scans whose estimate diverged (see ScanResult::diverged)
  std::uint64_t reinitializations = 0;      ///< full restarts after repeated divergence
  std::uint64_t scans_degenerate = 0;       ///< scans with at least one degenerate direction
  std::uint64_t scans_segmentation_skipped = 0;  ///< range_image_filter skipped: < 8 rings
  std::uint64_t points_noise = 0;           ///< points dropped by range_image_filter
  /// Registered points not offered to the map because their cube already holds a point the map's
  /// downsampling keeps over them (the map is the same as if they had been offered).
  std::uint64_t points_map_skipped = 0;
};

/// The engine. Feed IMU samples and scans in time order (each stream on its own; scans are
/// processed once IMU data covers their end time). Processing is synchronous, inside AddImu /
/// AddScan (only the map insert may finish in the background: overlap_map_insert), and
/// deterministic: the same inputs give the same bits whatever `threads` is. An error of an
/// overlapped insert (out of memory) surfaces from the next call that waits for it (AddImu,
/// AddScan, counters, MapPoints), so it is never lost while the engine is in use.
/// Thread-safety: not thread-safe; one thread drives an instance. Instances are independent.
class Odometry {
 public:
  /// A new engine, or why the config is invalid.
  static Result<std::unique_ptr<Odometry>> Create(const OdometryConfig& config, Logger logger = Logger());
  virtual ~Odometry() = default;

  /// Adds an IMU sample (IMU frame, SI units; g-unit accelerometers are detected at
  /// initialization and scaled). Out-of-order and non-finite samples are rejected with an error
  /// and counted; gaps longer than max_imu_gap are counted and logged.
  virtual Status AddImu(const ImuSample& sample) = 0;
  /// Queues a scan (LiDAR frame; per-point times). A scan ending before the previous one, or
  /// farther than max_clock_offset from the IMU stream (clock disagreement), is rejected with an
  /// error and counted. Before initialization at most 20 scans wait; older ones are dropped.
  virtual Status AddScan(const Scan& scan) = 0;
  /// Takes the oldest unread result; false when there is none.
  virtual bool PopResult(ScanResult* result) = 0;
  /// True once static initialization has succeeded.
  virtual bool initialized() const = 0;
  /// Why initialization has not succeeded yet ("" when it has or nothing was tried).
  virtual std::string initialization_status() const = 0;
  /// The latest IMU-rate pose: the last scan's state propagated with every IMU sample since
  /// (does not feed back into the filter). Meaningful once initialized().
  virtual Pose imu_rate_pose() const = 0;
  /// Discard counters.
  virtual OdometryCounters counters() const = 0;
  /// Replaces `xyz` with the local map's points as x, y, z triples (world frame, metres), in
  /// insertion order (deterministic: independent of the map's internal layout). What the map
  /// holds after the last processed scan; empty before the first.
  virtual void MapPoints(std::vector<float>* xyz) const = 0;
};

}  // namespace sextant
