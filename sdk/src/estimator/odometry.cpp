// The engine pipeline, per scan: propagate the IMU to the scan end (recording knots), deskew,
// downsample, iterated update against the map, move the local map cube, insert into the map.
#include "sextant/odometry.hpp"

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <deque>

#include "estimator/background_job.hpp"
#include "estimator/degeneracy.hpp"
#include "estimator/engine_options.hpp"
#include "estimator/deskew.hpp"
#include "estimator/imu_propagation.hpp"
#include "estimator/iterated_update.hpp"
#include "estimator/local_map.hpp"
#include "estimator/map_insert.hpp"
#include "estimator/point_to_plane.hpp"
#include "estimator/scan_matcher.hpp"
#include "estimator/scan_preprocessor.hpp"
#include "estimator/static_initializer.hpp"
#include "estimator/worker_pool.hpp"
#include "map/map_config.hpp"
#include "math/so3.hpp"
#include "preprocess/adaptive_voxel_filter.hpp"
#include "preprocess/cluster_noise_filter.hpp"
#include "preprocess/ring_decimator.hpp"
#include "preprocess/voxel_filter.hpp"

namespace sextant {
namespace {

using estimator::ImuInput;
using estimator::ImuKnot;
using estimator::NavState;
using estimator::StateMatrix;

// Initial uncertainty after static initialization, per error-state block (variances).
StateMatrix InitialCovariance() {
  StateMatrix p = StateMatrix::Zero();
  const double variances[8] = {1e-4, 1e-4, 1e-2, 1e-4, 1e-3, 1e-5, 1e-5, 1e-5};
  for (int block = 0; block < 8; ++block) {
    p.block<3, 3>(3 * block, 3 * block) = Eigen::Matrix3d::Identity() * variances[block];
  }
  return p;
}

Eigen::Matrix3d ExtrinsicRotation(const OdometryConfig& c) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = c.extrinsic_R[static_cast<std::size_t>(i)];
  return r;
}

ImuInput Average(const ImuSample& a, const ImuSample& b, double accel_scale) {
  ImuInput u;
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    u.gyro(k) = 0.5 * (a.gyro[i] + b.gyro[i]);
    u.accel(k) = 0.5 * (a.accel[i] + b.accel[i]) * accel_scale;
  }
  return u;
}

preprocess::AdaptiveVoxelConfig MakeAdaptiveVoxelConfig(const OdometryConfig& c) {
  preprocess::AdaptiveVoxelConfig a;
  a.target_points = static_cast<std::uint32_t>(c.adaptive_voxel_target);
  a.initial_leaf = static_cast<float>(c.filter_size_surf);
  return a;
}

// The fast path's settings (no segmentation, fixed voxel leaf).
estimator::ScanPreprocessOptions MakePreprocessOptions(const OdometryConfig& c, double max_range) {
  estimator::ScanPreprocessOptions p;
  p.blind = c.blind;
  p.max_range = max_range;
  p.point_filter_num = static_cast<std::uint32_t>(c.point_filter_num);
  p.voxel_leaf = static_cast<float>(c.filter_size_surf);
  return p;
}

map::MapConfig MakeMapConfig(const OdometryConfig& c) {
  map::MapConfig m;
  m.type = c.map_type == "ivox" ? map::MapType::kIVox : map::MapType::kIkdTree;
  m.filter_size_map = static_cast<float>(c.filter_size_map);
  m.cube_side_length = static_cast<float>(c.cube_side_length);
  return m;
}

// m: a point keeps its plane between iterates of one update while it moves less than this (a
// tenth of the default map voxel; the plane of 5 neighbours spans ~1 m). Saves most of the
// nearest-neighbour searches of the later iterates, which move points by millimetres.
constexpr double kReassociateDistance = 0.1;

constexpr double kMaxPlausibleRange = 1e4;  // m: a farther "point" is garbage

class OdometryImpl final : public Odometry {
 public:
  OdometryImpl(const OdometryConfig& config, const estimator::EngineOptions& options, Logger logger,
               std::unique_ptr<map::PointMap> map)
      : config_(config), options_(options), logger_(std::move(logger)), map_(std::move(map)),
        cube_(config.cube_side_length, config.det_range), adaptive_voxel_(MakeAdaptiveVoxelConfig(config)),
        decimator_(static_cast<std::uint32_t>(config.point_filter_num)),
        pool_(static_cast<std::size_t>(config.threads)),
        preprocessor_(MakePreprocessOptions(config, kMaxPlausibleRange), options.serial_preprocess ? nullptr : &pool_) {
    estimator::StaticInitializerOptions init;
    init.window_s = config.init_window;
    init.gravity_magnitude = config.gravity;
    init_options_ = init;
    initializer_ = estimator::StaticInitializer(init);
    noise_ = {config.gyr_cov, config.acc_cov, config.b_gyr_cov, config.b_acc_cov};
    matcher_.num_neighbors = config.num_neighbors;
    matcher_.max_neighbor_distance = static_cast<float>(config.max_neighbor_distance);
    matcher_.plane_threshold = config.plane_threshold;
    matcher_.with_extrinsic = config.extrinsic_est_en && !config.lidar_only;  // unobservable without an IMU
    matcher_.variance = config.laser_point_cov;
    matcher_.threads = config.threads;
    matcher_.reassociate_distance = kReassociateDistance;
    update_.max_iteration = config.max_iteration;
    update_.default_variance = config.laser_point_cov;
    update_.degeneracy_ratio = config.degeneracy_ratio;
    update_.degeneracy_remap = config.degeneracy_remap;
    matcher_.stability.enabled = config.stability_weighting;
    matcher_.stability.kappa = config.stability_kappa;
    segmentation_.min_cluster_points = static_cast<std::uint32_t>(config.segment_min_cluster);
  }

  Status AddImu(const ImuSample& sample) override;
  Status AddScan(const Scan& scan) override;
  bool PopResult(ScanResult* result) override;
  bool initialized() const override { return initialized_ || config_.lidar_only; }
  std::string initialization_status() const override { return initializer_.last_rejection(); }
  Pose imu_rate_pose() const override;
  ~OdometryImpl() override {
    try {
      insert_job_.Wait();  // before the map and cube it writes go
    } catch (...) {
    }
  }
  OdometryCounters counters() const override;
  void MapPoints(std::vector<float>* xyz) const override;

 private:
  void Initialize(const estimator::StaticInitialization& init, const ImuSample& last);
  void TryProcess();
  std::vector<ImuKnot> PropagateTo(TimeNs t_end);
  const estimator::PreprocessedScan& Preprocess(const Scan& scan, const std::vector<ImuKnot>& knots, TimeNs t_end,
                                                ScanResult* result);
  const estimator::PreprocessedScan& PreprocessSerial(const Scan& scan, const std::vector<ImuKnot>& knots,
                                                      TimeNs t_end, ScanResult* result);
  std::vector<ImuKnot> PredictConstantVelocity(TimeNs t_end);
  void ProcessScan(const Scan& scan, TimeNs t_end);
  void UpdateAgainstMap(const std::vector<Eigen::Vector3d>& points, ScanResult* result);
  void LearnConstantVelocity(const NavState& before, TimeNs before_time, const ScanResult& result);
  std::string DivergenceReason(const ScanResult& result) const;
  void Recover(TimeNs t_end, const std::string& reason, ScanResult* result);
  void Restart(TimeNs t_end);
  NavState CarryGoodState(TimeNs t_end) const;
  void DropDecimated(const std::vector<std::uint8_t>& decimated, Scan* kept, std::vector<std::uint32_t>* kept_index,
                     std::vector<std::uint8_t>* ground);
  void DropNoise(Scan* kept, std::vector<std::uint32_t>* kept_index, ScanResult* result,
                 std::vector<std::uint8_t>* ground);
  bool GroundWeighted() const { return config_.ground_weight != 1.0; }
  // A scan's start and end on the IMU clock (time_offset_lidar_to_imu added).
  TimeNs StartOnImuClock(const Scan& scan) const { return scan.start_time + LidarToImuNs(); }
  TimeNs EndOnImuClock(const Scan& scan) const { return scan.end_time + LidarToImuNs(); }
  TimeNs LidarToImuNs() const { return SecondsToNs(config_.time_offset_lidar_to_imu); }
  // The overlapped insert takes one more thread, so a single-threaded engine keeps it inline.
  bool OverlapInsert() const { return config_.overlap_map_insert && config_.threads >= 2; }
  void Downsample(const std::vector<Eigen::Vector3f>& deskewed, ScanResult* result, std::vector<std::uint32_t>* kept);
  std::uint64_t InsertIntoMap(const std::vector<Eigen::Vector3d>& points, const NavState& state,
                              const std::vector<estimator::NearbyMapPoints>& nearby);
  void StartMapInsert(std::vector<Eigen::Vector3d> points);
  void FinishMapInsert() const;
  void ResetImuRatePose();
  Status CheckScanClock(const Scan& scan);

  OdometryConfig config_;
  estimator::EngineOptions options_;
  Logger logger_;
  std::unique_ptr<map::PointMap> map_;
  estimator::LocalMapCube cube_;
  estimator::StaticInitializerOptions init_options_;
  estimator::StaticInitializer initializer_;
  estimator::ImuNoise noise_;
  estimator::ScanMatcherOptions matcher_;
  estimator::IteratedUpdateOptions update_;
  preprocess::AdaptiveVoxelFilter adaptive_voxel_;
  preprocess::VoxelFilter voxel_filter_;  // filter_size_surf (adaptive_voxel off)
  preprocess::RingDecimator decimator_;
  preprocess::RangeImageConfig segmentation_;
  estimator::WorkerPool pool_;  // the preprocessor's and matcher's threads, started once
  estimator::ScanPreprocessor preprocessor_;  // on pool_: blind, decimation, deskew, voxel filter
  // overlap_map_insert: the insert running in the background, and the skip count it reports.
  mutable estimator::BackgroundJob insert_job_;
  std::uint64_t insert_skipped_ = 0;                // written by the job, read after its Wait
  mutable std::uint64_t insert_skipped_total_ = 0;  // folded in by FinishMapInsert

  bool initialized_ = false;
  double accel_scale_ = 1.0;
  NavState state_;
  StateMatrix covariance_ = StateMatrix::Zero();
  TimeNs state_time_ = 0;
  ImuSample last_imu_;               // the sample at or just before state_time_
  std::deque<ImuSample> imu_;        // samples after state_time_, raw units
  std::deque<Scan> scans_;
  std::deque<ScanResult> results_;
  TimeNs last_imu_time_ = 0;
  bool have_imu_ = false;
  TimeNs last_scan_end_ = 0;
  bool have_scan_ = false;
  NavState rate_state_;
  TimeNs rate_time_ = 0;
  ImuSample rate_last_imu_;
  OdometryCounters counters_;
  // Divergence recovery: the last scan that passed every check.
  bool have_good_ = false;
  NavState good_state_;
  StateMatrix good_covariance_ = StateMatrix::Zero();
  TimeNs good_time_ = 0;
  Eigen::Vector3d good_omega_ = Eigen::Vector3d::Zero();
  int consecutive_divergences_ = 0;
  int consecutive_rejections_ = 0;
  // Preprocessing buffers, reused scan after scan (their capacity settles at the largest scan).
  estimator::PreprocessedScan preprocessed_;  // Preprocess's output
  Scan kept_;
  std::vector<std::uint32_t> kept_index_;
  std::vector<std::uint8_t> decimated_;  // per scan point: skipped by point_filter_num (segmentation only)
  std::vector<Eigen::Vector3f> deskewed_;
  std::vector<std::uint32_t> voxel_kept_;  // indices into deskewed_ the voxel filter keeps
  std::vector<double> point_weights_;  // ground_weight: per matched point of the current scan
  std::vector<estimator::NearbyMapPoints> nearby_;  // per update point: map points its last search found
  // lidar_only: the body rate of the constant-velocity model and whether a scan was seen.
  Eigen::Vector3d cv_omega_ = Eigen::Vector3d::Zero();
  bool cv_started_ = false;
};

constexpr std::size_t kMaxScansBeforeInit = 20;
constexpr int kRestartAfterDivergences = 3;
constexpr int kLostAfterRejections = 10;

bool AllFinite(const NavState& x) {
  return x.rotation.allFinite() && x.position.allFinite() && x.velocity.allFinite() && x.gyro_bias.allFinite() &&
         x.accel_bias.allFinite() && x.gravity.allFinite() && x.extrinsic_rotation.allFinite() &&
         x.extrinsic_translation.allFinite();
}

bool AllFinite(const ImuSample& s) {
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!std::isfinite(s.gyro[i]) || !std::isfinite(s.accel[i])) return false;
  }
  return true;
}

std::string Seconds(TimeNs t) { return std::to_string(NsToSeconds(t)) + " s"; }

std::int64_t ElapsedNs(std::chrono::steady_clock::time_point from, std::chrono::steady_clock::time_point to) {
  return static_cast<std::int64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(to - from).count());
}

OdometryCounters OdometryImpl::counters() const {
  FinishMapInsert();
  OdometryCounters c = counters_;
  c.points_map_skipped += insert_skipped_total_;
  return c;
}

// overlap_map_insert: waits for the background insert (if any). Every map access starts with it.
void OdometryImpl::FinishMapInsert() const {
  if (!insert_job_.pending()) return;
  insert_job_.Wait();
  insert_skipped_total_ += insert_skipped_;
}

void OdometryImpl::MapPoints(std::vector<float>* xyz) const {
  FinishMapInsert();
  std::vector<map::MapEntry> entries;
  map_->Flatten(entries);  // sorted by insertion id
  xyz->clear();
  xyz->reserve(entries.size() * 3);
  for (const map::MapEntry& e : entries) {
    xyz->push_back(e.p.x);
    xyz->push_back(e.p.y);
    xyz->push_back(e.p.z);
  }
}

Pose OdometryImpl::imu_rate_pose() const {
  // Never hand out a non-finite pose: a wild sample since the last scan falls back to that scan.
  if (config_.lidar_only || !AllFinite(rate_state_)) return estimator::ToPublicState(state_, StateMatrix::Zero(), state_time_).pose;
  return estimator::ToPublicState(rate_state_, StateMatrix::Zero(), rate_time_).pose;
}

Status OdometryImpl::AddImu(const ImuSample& sample) {
  if (config_.lidar_only) {
    ++counters_.imu_ignored;
    return Status::Ok();
  }
  if (!AllFinite(sample)) {
    ++counters_.imu_nonfinite;
    return Status(StatusCode::kInvalidArgument,
                  "IMU sample at " + std::to_string(sample.t) + " ns has a non-finite gyro or accel value; dropped");
  }
  if (have_imu_ && sample.t - last_imu_time_ > SecondsToNs(config_.max_imu_gap)) {
    ++counters_.imu_gaps;
    if (counters_.imu_gaps <= 5 || counters_.imu_gaps % 100 == 0) {
      logger_.Warn("IMU gap of " + Seconds(sample.t - last_imu_time_) + " before the sample at " + Seconds(sample.t) +
                   " (max_imu_gap " + std::to_string(config_.max_imu_gap) + " s; " + std::to_string(counters_.imu_gaps) +
                   " gaps so far); propagating across it");
    }
  }
  if (have_imu_ && sample.t < last_imu_time_) {
    ++counters_.imu_out_of_order;
    return Status(StatusCode::kInvalidArgument, "IMU sample at " + std::to_string(sample.t) +
                                                    " ns is older than the previous one at " +
                                                    std::to_string(last_imu_time_) + " ns; dropped");
  }
  have_imu_ = true;
  last_imu_time_ = sample.t;
  ++counters_.imu_samples;
  if (!initialized_) {
    if (auto init = initializer_.Add(sample)) Initialize(*init, sample);
    TryProcess();
    return Status::Ok();
  }
  imu_.push_back(sample);
  // IMU-rate pose: the latest estimate carried forward with this sample (not fed back).
  const ImuInput u = Average(rate_last_imu_, sample, accel_scale_);
  rate_state_ = estimator::PropagateState(rate_state_, u, NsToSeconds(sample.t - rate_time_));
  rate_time_ = sample.t;
  rate_last_imu_ = sample;
  TryProcess();
  return Status::Ok();
}

Status OdometryImpl::AddScan(const Scan& scan) {
  if (have_scan_ && scan.end_time < last_scan_end_) {
    ++counters_.scans_out_of_order;
    return Status(StatusCode::kInvalidArgument, "scan " + std::to_string(scan.sequence) +
                                                    " ends before the previous scan; dropped");
  }
  if (Status clock = CheckScanClock(scan); !clock.ok()) return clock;
  have_scan_ = true;
  last_scan_end_ = scan.end_time;
  scans_.push_back(scan);
  TryProcess();
  return Status::Ok();
}

Status OdometryImpl::CheckScanClock(const Scan& scan) {
  if (config_.lidar_only || !have_imu_) return Status::Ok();
  const TimeNs t_end = EndOnImuClock(scan);
  const TimeNs apart = t_end - last_imu_time_;
  if (std::fabs(NsToSeconds(apart)) <= config_.max_clock_offset) return Status::Ok();
  ++counters_.scans_clock_mismatch;
  return Status(StatusCode::kInvalidArgument,
                "scan " + std::to_string(scan.sequence) + " ends at " + Seconds(t_end) +
                    " on the IMU clock but the latest IMU sample is at " + Seconds(last_imu_time_) + " (" +
                    Seconds(apart) + " apart, max_clock_offset " + std::to_string(config_.max_clock_offset) +
                    " s): the LiDAR and IMU clocks disagree; check time_offset_lidar_to_imu and the sources' time "
                    "alignment; dropped");
}

bool OdometryImpl::PopResult(ScanResult* result) {
  if (results_.empty()) return false;
  *result = std::move(results_.front());
  results_.pop_front();
  return true;
}

void OdometryImpl::Initialize(const estimator::StaticInitialization& init, const ImuSample& last) {
  initialized_ = true;
  accel_scale_ = init.accel_scale;
  state_ = init.state;
  state_.extrinsic_rotation = ExtrinsicRotation(config_);
  state_.extrinsic_translation = Eigen::Vector3d(config_.extrinsic_T[0], config_.extrinsic_T[1], config_.extrinsic_T[2]);
  covariance_ = InitialCovariance();
  state_time_ = init.time;
  last_imu_ = last;
  ResetImuRatePose();
  logger_.Info(std::string("static initialization done: accelerometer in ") +
               (init.accel_unit == estimator::AccelUnit::kStandardGravity ? "g (scaled to m/s2)" : "m/s2") +
               ", " + std::to_string(init.samples) + " samples");
}

void OdometryImpl::ResetImuRatePose() {
  rate_state_ = state_;
  rate_time_ = state_time_;
  rate_last_imu_ = last_imu_;
  for (const ImuSample& s : imu_) {
    rate_state_ = estimator::PropagateState(rate_state_, Average(rate_last_imu_, s, accel_scale_),
                                            NsToSeconds(s.t - rate_time_));
    rate_time_ = s.t;
    rate_last_imu_ = s;
  }
}

void OdometryImpl::TryProcess() {
  if (config_.lidar_only) {
    for (; !scans_.empty(); scans_.pop_front()) {
      ProcessScan(scans_.front(), EndOnImuClock(scans_.front()));
    }
    return;
  }
  while (!initialized_ && scans_.size() > kMaxScansBeforeInit) {
    ++counters_.scans_before_init;
    scans_.pop_front();
  }
  while (!scans_.empty()) {
    const Scan& scan = scans_.front();
    const TimeNs t_end = EndOnImuClock(scan);
    const bool imu_covers = have_imu_ && last_imu_time_ > t_end;
    if (!initialized_ || t_end <= state_time_) {
      if (!imu_covers && !initialized_) return;  // may still initialize before this scan ends
      ++counters_.scans_before_init;
      scans_.pop_front();
      continue;
    }
    if (!imu_covers) return;
    ProcessScan(scan, t_end);
    scans_.pop_front();
  }
}

std::vector<ImuKnot> OdometryImpl::PropagateTo(TimeNs t_end) {
  std::vector<ImuKnot> knots;
  auto step = [&](const ImuInput& u, TimeNs t_next) {
    ImuKnot knot;
    knot.t = state_time_;
    knot.rotation = state_.rotation;
    knot.position = state_.position;
    knot.velocity = state_.velocity;
    knot.omega = u.gyro - state_.gyro_bias;
    knot.accel_world = state_.rotation * (u.accel - state_.accel_bias) + state_.gravity;
    knots.push_back(knot);
    estimator::Propagate(u, NsToSeconds(t_next - state_time_), noise_, &state_, &covariance_);
    state_time_ = t_next;
  };
  while (!imu_.empty() && imu_.front().t <= t_end) {
    const ImuSample s = imu_.front();
    imu_.pop_front();
    if (s.t > state_time_) step(Average(last_imu_, s, accel_scale_), s.t);
    last_imu_ = s;
  }
  // The last partial interval up to the scan end, with the next sample (it exists: the IMU
  // stream covers t_end).
  if (state_time_ < t_end) step(Average(last_imu_, imu_.front(), accel_scale_), t_end);
  return knots;
}

// The deskewed, downsampled points of `scan` and their scan indices. Without the segmentation and
// the adaptive leaf: the ScanPreprocessor on the pool's threads; with them: PreprocessSerial.
const estimator::PreprocessedScan& OdometryImpl::Preprocess(const Scan& scan, const std::vector<ImuKnot>& knots,
                                                            TimeNs t_end, ScanResult* result) {
  point_weights_.clear();
  if (config_.range_image_filter || GroundWeighted() || config_.adaptive_voxel) {
    return PreprocessSerial(scan, knots, t_end, result);
  }
  preprocessor_.Run(scan, StartOnImuClock(scan), t_end, knots, state_, &preprocessed_);
  result->points_blind = preprocessed_.blind;
  result->voxel_leaf = config_.filter_size_surf;
  return preprocessed_;
}

// Preprocess with the range-image segmentation (range_image_filter, ground_weight) or the
// adaptive voxel leaf, on the engine's thread.
const estimator::PreprocessedScan& OdometryImpl::PreprocessSerial(const Scan& scan, const std::vector<ImuKnot>& knots,
                                                                  TimeNs t_end, ScanResult* result) {
  Scan& kept = kept_;  // buffers kept across scans: no allocation per scan
  kept.start_time = StartOnImuClock(scan);
  kept.end_time = t_end;
  kept.points.clear();
  std::vector<std::uint32_t>& kept_index = kept_index_;  // resized (not cleared) below
  const double blind2 = config_.blind * config_.blind;
  // The range-image segmentation needs every beam's neighbours: it sees the scan before the
  // point_filter_num decimation, which then applies to what it kept.
  const bool segment = config_.range_image_filter || GroundWeighted();
  std::vector<std::uint8_t>& decimated = decimated_;
  decimated.assign(segment ? scan.points.size() : 0, 0);
  decimator_.StartScan();
  // The kept indices are written in place and cut to their count after the loop. The points are
  // copied only for the segmentation; otherwise deskew reads them through the indices.
  kept_index.resize(scan.points.size());
  std::size_t kept_count = 0;
  for (std::uint32_t i = 0; i < scan.points.size(); ++i) {
    const Point& p = scan.points[i];
    // Blind points count in their ring's stride, so the kept ones stay evenly spaced in angle.
    const bool skip = !decimator_.Keep(p.ring);
    if (!estimator::WithinRange(p, blind2, kMaxPlausibleRange * kMaxPlausibleRange)) {
      ++result->points_blind;
      continue;
    }
    if (skip && !segment) continue;
    if (segment) {
      decimated[i] = skip ? 1 : 0;
      kept.points.push_back(p);
    }
    kept_index[kept_count++] = i;
  }
  kept_index.resize(kept_count);
  std::vector<std::uint8_t> ground;  // ground_weight: 1 per ground point of `kept`
  if (segment) {
    DropNoise(&kept, &kept_index, result, &ground);
    DropDecimated(decimated, &kept, &kept_index, &ground);
  }
  std::vector<Eigen::Vector3f>& deskewed = deskewed_;
  if (segment) {
    estimator::DeskewScan(kept, t_end, knots, state_, &deskewed);
  } else {
    estimator::DeskewSelected(scan.points, kept_index, kept.start_time, t_end, knots, state_, &deskewed);
  }
  std::vector<std::uint32_t>& voxel = voxel_kept_;
  Downsample(deskewed, result, &voxel);
  estimator::PreprocessedScan& out = preprocessed_;
  out.points.clear();
  out.source.clear();
  out.blind = result->points_blind;
  for (std::uint32_t v : voxel) {
    out.points.push_back(deskewed[v]);
    out.source.push_back(kept_index[v]);
    if (GroundWeighted()) point_weights_.push_back(ground[v] != 0 ? config_.ground_weight : 1.0);
  }
  return out;
}

// Removes the points the decimator skipped (marked by their scan index) from `kept` and the
// vectors parallel to it, after the segmentation saw them.
void OdometryImpl::DropDecimated(const std::vector<std::uint8_t>& decimated, Scan* kept,
                                 std::vector<std::uint32_t>* kept_index, std::vector<std::uint8_t>* ground) {
  std::size_t out = 0;
  for (std::size_t k = 0; k < kept->points.size(); ++k) {
    if (decimated[(*kept_index)[k]] != 0) continue;
    kept->points[out] = kept->points[k];
    (*kept_index)[out] = (*kept_index)[k];
    if (!ground->empty()) (*ground)[out] = (*ground)[k];
    ++out;
  }
  kept->points.resize(out);
  kept_index->resize(out);
  if (!ground->empty()) ground->resize(out);
}

// range_image_filter: small clusters (dust, spray) leave before deskew and downsampling;
// ground_weight alone only labels the ground.
void OdometryImpl::DropNoise(Scan* kept, std::vector<std::uint32_t>* kept_index, ScanResult* result,
                             std::vector<std::uint8_t>* ground) {
  const preprocess::ClusterNoiseReport noise = preprocess::DropNoiseClusters(
      segmentation_, &kept->points, kept_index, config_.range_image_filter, ground);
  result->points_noise = noise.noise;
  result->points_ground = noise.ground;
  result->segmentation_skipped = noise.skipped;
  counters_.points_noise += noise.noise;
  if (noise.skipped) ++counters_.scans_segmentation_skipped;
}

void OdometryImpl::Downsample(const std::vector<Eigen::Vector3f>& deskewed, ScanResult* result,
                              std::vector<std::uint32_t>* kept) {
  if (!config_.adaptive_voxel) {
    result->voxel_leaf = config_.filter_size_surf;
    voxel_filter_.Downsample(deskewed, static_cast<float>(config_.filter_size_surf), kept);
    return;
  }
  result->voxel_leaf = static_cast<double>(adaptive_voxel_.leaf());
  *kept = adaptive_voxel_.Filter(deskewed);
}

// Box deletes and the insert of `points` (LiDAR frame) registered at `state`; returns how many
// the exact skip left out. Touches only map_ and cube_ (the background insert runs this).
std::uint64_t OdometryImpl::InsertIntoMap(const std::vector<Eigen::Vector3d>& points, const NavState& state,
                                          const std::vector<estimator::NearbyMapPoints>& nearby) {
  std::vector<map::MapPoint> world;
  world.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d w = estimator::PointInWorld(state, p);
    world.push_back({static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z())});
  }
  const std::vector<map::Box> deleted = cube_.Update(state.position);
  for (const map::Box& box : deleted) map_->DeleteBox(box);
  const auto cube = static_cast<float>(config_.filter_size_map);
  // Points whose cube the map would keep anyway cost it a cube search each: drop them here. The
  // others' last searches tell the map most of their cubes' content (hints: no cube search).
  std::vector<estimator::NearbyMapPoints> hints;
  const std::size_t skipped = estimator::DropCoveredPoints(&world, nearby, cube, deleted, &hints);
  const estimator::MapInsertOptions rule{cube, static_cast<float>(config_.map_insert_spacing * config_.filter_size_map)};
  if (rule.min_spacing > 0.0F) {
    world = estimator::SelectInsertPoints(world, *map_, rule, nullptr);
    hints.clear();  // (no longer one per point)
  }
  map_->InsertDownsampledHinted(world.data(), world.size(), cube, hints.size() == world.size() ? hints.data() : nullptr);
  return skipped;
}

// overlap_map_insert: the same insert on the background thread, with its own copies of what the
// engine changes meanwhile (the state; the points and nearby map points are moved in).
void OdometryImpl::StartMapInsert(std::vector<Eigen::Vector3d> points) {
  FinishMapInsert();
  insert_job_.Start([this, points = std::move(points), state = state_, nearby = std::move(nearby_)] {
    insert_skipped_ = InsertIntoMap(points, state, nearby);
  });
  nearby_.clear();  // moved from: valid, emptied for the next scan
}

std::vector<ImuKnot> OdometryImpl::PredictConstantVelocity(TimeNs t_end) {
  std::vector<ImuKnot> knots;
  if (!cv_started_) {  // the first scan defines the world frame
    cv_started_ = true;
    state_time_ = t_end;
    covariance_ = InitialCovariance();
    return knots;
  }
  const double dt = NsToSeconds(t_end - state_time_);
  ImuKnot knot;
  knot.t = state_time_;
  knot.rotation = state_.rotation;
  knot.position = state_.position;
  knot.velocity = state_.velocity;
  knot.omega = cv_omega_;
  knots.push_back(knot);
  state_.rotation = state_.rotation * math::Exp(cv_omega_ * dt);
  state_.position += state_.velocity * dt;
  // Only the pose carries over; the other blocks stay at their fixed prior (no measurement
  // touches them without an IMU).
  StateMatrix p = InitialCovariance();
  p.topLeftCorner<6, 6>() = covariance_.topLeftCorner<6, 6>();
  p.block<3, 3>(estimator::kRot, estimator::kRot) += Eigen::Matrix3d::Identity() * (config_.gyr_cov * dt * dt);
  p.block<3, 3>(estimator::kPos, estimator::kPos) += Eigen::Matrix3d::Identity() * (config_.acc_cov * dt * dt);
  covariance_ = p;
  state_time_ = t_end;
  return knots;
}

void OdometryImpl::UpdateAgainstMap(const std::vector<Eigen::Vector3d>& points, ScanResult* result) {
  FinishMapInsert();  // the previous scan's background insert, if any
  nearby_.clear();
  if (map_->ValidSize() == 0) {
    result->first_scan = true;
    return;
  }
  const NavState prior = state_;
  const StateMatrix prior_covariance = covariance_;
  estimator::ScanMatcherOptions matching = matcher_;
  if (GroundWeighted()) matching.point_weights = &point_weights_;
  matching.keep_nearby = map_->KeepsNearestToCubeCentre();  // only such maps take the exact skip
  estimator::ScanMatcher matcher(points, *map_, matching, &pool_);
  int stable = 0;  // stability weighting: stable rows at the last iterate
  const estimator::MeasurementModel model = [&](const NavState& iterate) {
    estimator::MeasurementBatch batch = matcher.Match(iterate);
    stable = batch.stable;
    return batch;
  };
  estimator::IteratedUpdateOptions update = update_;
  update.degeneracy_lever_arms = estimator::LeverArmMatrix(points, state_, config_.laser_point_cov);
  const estimator::IteratedUpdateReport report = estimator::IteratedUpdate(model, update, &state_, &covariance_);
  if (matching.keep_nearby) nearby_ = matcher.TakeNearby();  // for InsertIntoMap's exact skip
  result->matches = static_cast<std::uint32_t>(report.measurements);
  result->iterations = report.iterations;
  result->converged = report.converged;
  result->residual_rms = report.residual_rms;
  for (int k = 0; k < 6; ++k) result->information_eigenvalues[static_cast<std::size_t>(k)] = report.information_eigenvalues(k);
  result->information_condition = estimator::ConditionNumber(report.information_eigenvalues);
  result->stable_matches = static_cast<std::uint32_t>(stable);
  estimator::ReportDegeneracy(report.degeneracy, state_.rotation, result);
  if (report.updated && report.degeneracy.any()) ++counters_.scans_degenerate;
  if (!report.updated) ++counters_.scans_without_matches;
  const double needed = config_.min_match_ratio * static_cast<double>(points.size());
  if (static_cast<double>(result->matches) < needed) {  // garbage or a lost track: keep the prediction
    state_ = prior;
    covariance_ = prior_covariance;
    result->rejected = true;
    ++counters_.scans_rejected;
    ++consecutive_rejections_;
  } else {
    consecutive_rejections_ = 0;
  }
}

// lidar_only: the velocity and body rate of the constant-velocity model from the last two poses.
void OdometryImpl::LearnConstantVelocity(const NavState& before, TimeNs before_time, const ScanResult& result) {
  const double dt = NsToSeconds(state_time_ - before_time);
  if (result.first_scan || result.rejected || !(dt > 0.0)) return;
  state_.velocity = (state_.position - before.position) / dt;
  cv_omega_ = math::Log(before.rotation.transpose() * state_.rotation) / dt;
}

std::string OdometryImpl::DivergenceReason(const ScanResult& result) const {
  if (!AllFinite(state_)) return "non-finite state";
  if (!covariance_.allFinite()) return "non-finite covariance";
  const double speed = state_.velocity.norm();
  if (speed > config_.divergence_max_velocity) {
    return "velocity " + std::to_string(speed) + " m/s > divergence_max_velocity " +
           std::to_string(config_.divergence_max_velocity);
  }
  if (!result.rejected && result.residual_rms > config_.divergence_max_residual_rms) {
    return "residual RMS " + std::to_string(result.residual_rms) + " m > divergence_max_residual_rms " +
           std::to_string(config_.divergence_max_residual_rms);
  }
  if (Eigen::LLT<StateMatrix>(covariance_).info() != Eigen::Success) return "covariance not positive definite";
  if (consecutive_rejections_ >= kLostAfterRejections) {
    return "track lost: " + std::to_string(consecutive_rejections_) + " scans in a row matched below min_match_ratio";
  }
  return "";
}

void OdometryImpl::Recover(TimeNs t_end, const std::string& reason, ScanResult* result) {
  ++counters_.divergences;
  ++consecutive_divergences_;
  result->diverged = true;
  result->divergence_reason = reason;
  const bool restart = !have_good_ || consecutive_divergences_ >= kRestartAfterDivergences;
  logger_.Warn("scan " + std::to_string(result->sequence) + ": the estimate diverged (" + reason + "); " +
               (restart ? "restarting with a fresh map" : "reset to the last good state"));
  if (restart) {
    Restart(t_end);
    return;
  }
  // The last good state carried to this scan's end at constant velocity, with its pose and
  // velocity uncertainty inflated so that the next scans can pull it back.
  state_ = CarryGoodState(t_end);
  cv_omega_ = good_omega_;
  covariance_ = good_covariance_;
  covariance_.block<3, 3>(estimator::kRot, estimator::kRot) += Eigen::Matrix3d::Identity() * 1e-3;
  covariance_.block<3, 3>(estimator::kPos, estimator::kPos) += Eigen::Matrix3d::Identity() * 1e-2;
  covariance_.block<3, 3>(estimator::kVel, estimator::kVel) += Eigen::Matrix3d::Identity() * 1e-1;
  state_time_ = t_end;
}

NavState OdometryImpl::CarryGoodState(TimeNs t_end) const {
  const double dt = NsToSeconds(t_end - good_time_);
  NavState x = good_state_;
  x.position += x.velocity * dt;
  x.rotation = x.rotation * math::Exp(good_omega_ * dt);
  return x;
}

// A fresh map. With an IMU and a good scan before: that scan's state carried forward (a warm
// restart; waiting for a new static initialization would lose the rest of a run that never stops
// moving); with an IMU and no good scan: a new static initialization; without an IMU: the last
// good pose at rest.
void OdometryImpl::Restart(TimeNs t_end) {
  FinishMapInsert();  // before the map and cube are replaced
  ++counters_.reinitializations;
  consecutive_divergences_ = 0;
  consecutive_rejections_ = 0;
  if (Result<std::unique_ptr<map::PointMap>> fresh = map::MakePointMap(MakeMapConfig(config_)); fresh) {
    map_ = std::move(*fresh);
  }
  cube_ = estimator::LocalMapCube(config_.cube_side_length, config_.det_range);
  const bool warm = have_good_ && !config_.lidar_only;
  const NavState carried = have_good_ ? CarryGoodState(t_end) : NavState();
  const NavState keep = have_good_ ? good_state_ : NavState();
  have_good_ = false;
  state_ = NavState();
  covariance_ = InitialCovariance();
  state_time_ = t_end;
  cv_omega_.setZero();
  if (config_.lidar_only) {
    state_.rotation = keep.rotation;
    state_.position = keep.position;
    state_.extrinsic_rotation = keep.extrinsic_rotation;
    state_.extrinsic_translation = keep.extrinsic_translation;
    return;
  }
  if (warm) {
    state_ = carried;
    covariance_.block<3, 3>(estimator::kVel, estimator::kVel) += Eigen::Matrix3d::Identity() * 1e-1;
    return;
  }
  initialized_ = false;
  initializer_ = estimator::StaticInitializer(init_options_);
  imu_.clear();
}

void OdometryImpl::ProcessScan(const Scan& scan, TimeNs t_end) {
  using Clock = std::chrono::steady_clock;  // diagnostics only: never read by the data path
  const Clock::time_point t0 = Clock::now();
  ScanResult result;
  result.sequence = scan.sequence;
  result.points_in = static_cast<std::uint32_t>(scan.points.size());
  const NavState before = state_;
  const TimeNs before_time = state_time_;
  const std::vector<ImuKnot> knots = config_.lidar_only ? PredictConstantVelocity(t_end) : PropagateTo(t_end);
  const Clock::time_point t1 = Clock::now();
  const estimator::PreprocessedScan& kept = Preprocess(scan, knots, t_end, &result);
  const std::vector<Eigen::Vector3f>& points_f = kept.points;  // valid until the next scan's Preprocess
  std::vector<Eigen::Vector3d> points(points_f.size());
  for (std::size_t i = 0; i < points_f.size(); ++i) points[i] = points_f[i].cast<double>();
  result.points_used = static_cast<std::uint32_t>(points.size());
  const Clock::time_point t2 = Clock::now();
  UpdateAgainstMap(points, &result);
  if (config_.lidar_only) LearnConstantVelocity(before, before_time, result);
  const Clock::time_point t3 = Clock::now();
  result.map_points = map_->ValidSize();  // the map this scan was matched against
  result.map_bytes = map_->MemoryUsage();
  if (const std::string reason = DivergenceReason(result); !reason.empty()) {
    Recover(t_end, reason, &result);
  } else {
    if (!result.rejected) {
      if (OverlapInsert()) {
        StartMapInsert(std::move(points));
      } else {
        counters_.points_map_skipped += InsertIntoMap(points, state_, nearby_);
      }
    }
    consecutive_divergences_ = 0;
    have_good_ = true;
    good_state_ = state_;
    good_covariance_ = covariance_;
    good_time_ = t_end;
    good_omega_ = cv_omega_;
  }
  const Clock::time_point t4 = Clock::now();
  result.state = estimator::ToPublicState(state_, covariance_, t_end);
  result.deskewed.reserve(points_f.size());
  for (std::size_t i = 0; i < points_f.size(); ++i) {
    Point p = scan.points[kept.source[i]];
    p.x = points_f[i].x();
    p.y = points_f[i].y();
    p.z = points_f[i].z();
    result.deskewed.push_back(p);
  }
  result.stage_times = {ElapsedNs(t0, t1), ElapsedNs(t1, t2), ElapsedNs(t2, t3), ElapsedNs(t3, t4), ElapsedNs(t0, t4)};
  ++counters_.scans;
  results_.push_back(std::move(result));
  if (!config_.lidar_only) ResetImuRatePose();
}

}  // namespace

Result<std::unique_ptr<Odometry>> Odometry::Create(const OdometryConfig& config, Logger logger) {
  return estimator::CreateOdometry(config, estimator::EngineOptions(), std::move(logger));
}

Result<std::unique_ptr<Odometry>> estimator::CreateOdometry(const OdometryConfig& config, const EngineOptions& options,
                                                            Logger logger) {
  if (Status s = ValidateOdometryConfig(config); !s.ok()) return s;
  const Eigen::Matrix3d r = ExtrinsicRotation(config);
  if (!(r.transpose() * r).isIdentity(1e-6) || r.determinant() < 0.0) {
    return Status(StatusCode::kInvalidArgument, "option extrinsic_R: not a rotation matrix (orthonormal, det +1)");
  }
  Result<std::unique_ptr<map::PointMap>> map = map::MakePointMap(MakeMapConfig(config));
  if (!map) return map.status();
  return std::unique_ptr<Odometry>(new OdometryImpl(config, options, std::move(logger), std::move(*map)));
}

}  // namespace sextant
