// Scan-to-map registration: the odometry's measurement model (scan_matcher) and iterated update
// on a LiDAR-only state. Only the pose blocks of the 24-dof state are free: the others get a
// prior so tight that the update cannot move them, and the pose prior is weak, so the iterations
// amount to Gauss-Newton on the point-to-plane residuals started at the guess.
#include "sextant/registration.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "estimator/iterated_update.hpp"
#include "estimator/scan_matcher.hpp"
#include "map/map_config.hpp"
#include "math/eigen_conversions.hpp"
#include "preprocess/voxel_filter.hpp"

namespace sextant {
namespace {

using estimator::NavState;
using estimator::StateMatrix;

constexpr double kMaxPlausibleRange = 1e4;  // m: beyond it a coordinate is garbage, not a point
constexpr double kFixedBlockVariance = 1e-12;
constexpr int kCoarseIterations = 10;  // a coarse stage only needs to bring the estimate into the basin
// Coarse-to-fine stages: each loosens the gates by its factor and matches against a map
// downsampled by the same factor. The coarse map is what widens the basin: on the real pair a
// start 0.5 m / 10° off settles 0.9° from the answer when the coarse stages use the fine map, and
// at the answer when they use the coarse one (tests/integration/registration).
constexpr double kStageScales[] = {4.0, 2.0, 1.0};

std::vector<double> StageScales(const RegistrationConfig& c) {
  if (!c.coarse_to_fine) return {1.0};
  return {std::begin(kStageScales), std::end(kStageScales)};
}

bool Plausible(const Point& p) {
  const double x = p.x;
  const double y = p.y;
  const double z = p.z;
  const double r2 = x * x + y * y + z * z;
  return std::isfinite(r2) && r2 <= kMaxPlausibleRange * kMaxPlausibleRange;
}

StateMatrix PriorCovariance(const RegistrationConfig& c) {
  StateMatrix p = StateMatrix::Identity() * kFixedBlockVariance;
  p.block<3, 3>(estimator::kRot, estimator::kRot) = Eigen::Matrix3d::Identity() * (c.prior_rotation_std * c.prior_rotation_std);
  p.block<3, 3>(estimator::kPos, estimator::kPos) =
      Eigen::Matrix3d::Identity() * (c.prior_translation_std * c.prior_translation_std);
  return p;
}

// One map per stage, finest last.
using StageMaps = std::vector<std::unique_ptr<map::PointMap>>;

class RegistrationImpl final : public ScanToMapRegistration {
 public:
  RegistrationImpl(const RegistrationConfig& config, StageMaps maps, std::uint64_t dropped)
      : config_(config), maps_(std::move(maps)), target_dropped_(dropped) {
    matcher_.num_neighbors = config.num_neighbors;
    matcher_.max_neighbor_distance = static_cast<float>(config.max_neighbor_distance);
    matcher_.plane_threshold = config.plane_threshold;
    matcher_.variance = config.laser_point_cov;
    matcher_.threads = config.threads;
    update_.max_iteration = config.max_iteration;
    update_.convergence_epsilon = config.convergence_epsilon;
    update_.default_variance = config.laser_point_cov;
  }

  Result<RegistrationResult> Register(const std::vector<Point>& source, const Pose& initial_guess) const override;
  std::uint64_t map_points() const override { return maps_.back()->ValidSize(); }
  std::uint64_t target_dropped() const override { return target_dropped_; }

 private:
  RegistrationConfig config_;
  StageMaps maps_;
  std::uint64_t target_dropped_;
  estimator::ScanMatcherOptions matcher_;
  estimator::IteratedUpdateOptions update_;
};

Result<RegistrationResult> RegistrationImpl::Register(const std::vector<Point>& source, const Pose& initial_guess) const {
  RegistrationResult result;
  result.source_points = static_cast<std::uint32_t>(source.size());
  std::vector<Eigen::Vector3f> kept;
  kept.reserve(source.size());
  for (const Point& p : source) {
    if (Plausible(p)) {
      kept.emplace_back(p.x, p.y, p.z);
    } else {
      ++result.source_dropped;
    }
  }
  std::vector<Eigen::Vector3d> points;
  for (std::uint32_t i : preprocess::VoxelDownsample(kept, static_cast<float>(config_.filter_size_surf))) {
    points.push_back(kept[i].cast<double>());
  }
  result.source_used = static_cast<std::uint32_t>(points.size());
  const Eigen::Isometry3d guess = math::ToIsometry(initial_guess);
  NavState state;
  state.rotation = guess.linear();
  state.position = guess.translation();
  estimator::IteratedUpdateReport report;
  const std::vector<double> scales = StageScales(config_);
  int total_iterations = 0;
  for (std::size_t stage = 0; stage < scales.size(); ++stage) {
    const double scale = scales[stage];
    estimator::ScanMatcherOptions matcher = matcher_;
    matcher.gate_scale = scale;
    matcher.plane_threshold = config_.plane_threshold * scale;
    matcher.max_neighbor_distance = static_cast<float>(config_.max_neighbor_distance * std::sqrt(scale));
    const map::PointMap& stage_map = *maps_[stage];
    const estimator::MeasurementModel model = [&](const NavState& iterate) {
      return estimator::MatchScan(points, stage_map, iterate, matcher);
    };
    // Each stage starts from the last one's estimate with the same weak prior around it.
    StateMatrix covariance = PriorCovariance(config_);
    estimator::IteratedUpdateOptions update = update_;
    if (scale > 1.0) update.max_iteration = std::min(update.max_iteration, kCoarseIterations);
    report = estimator::IteratedUpdate(model, update, &state, &covariance);
    total_iterations += report.iterations;
    if (!report.updated) break;
  }
  if (!report.updated) {
    return Status(StatusCode::kInvalidArgument,
                  "registration: " + std::to_string(report.measurements) + " point-to-plane matches of " +
                      std::to_string(points.size()) + " source points at the initial guess; too few to register");
  }
  Eigen::Isometry3d estimate = Eigen::Isometry3d::Identity();
  estimate.linear() = state.rotation;
  estimate.translation() = state.position;
  result.transform = math::FromIsometry(estimate, 0);
  result.iterations = total_iterations;
  result.converged = report.converged;
  result.matches = static_cast<std::uint32_t>(report.measurements);
  result.residual_rms = report.residual_rms;
  for (int k = 0; k < 6; ++k) result.information_eigenvalues[static_cast<std::size_t>(k)] = report.information_eigenvalues(k);
  result.information_condition = estimator::ConditionNumber(report.information_eigenvalues);
  return result;
}

// The target map of a stage: downsampled `scale` times coarser than filter_size_map (with
// filter_size_map = 0 every stage keeps every point).
Result<std::unique_ptr<map::PointMap>> BuildStageMap(const std::vector<map::MapPoint>& points,
                                                     const RegistrationConfig& config, double scale) {
  map::MapConfig map_config;
  map_config.type = config.map_type == "ivox" ? map::MapType::kIVox : map::MapType::kIkdTree;
  map_config.filter_size_map = static_cast<float>(config.filter_size_map * scale);
  Result<std::unique_ptr<map::PointMap>> map = map::MakePointMap(map_config);
  if (!map) return map.status();
  (*map)->InsertDownsampled(points.data(), points.size(), map_config.filter_size_map);
  (*map)->Sync();
  return map;
}

}  // namespace

Status ValidateRegistrationConfig(const RegistrationConfig& c) {
  auto require = [](bool ok, const char* key, const char* rule) {
    return ok ? Status::Ok() : Status(StatusCode::kInvalidArgument, std::string("registration option ") + key + ": must be " + rule);
  };
  const Status checks[] = {
      require(c.filter_size_surf >= 0, "filter_size_surf", ">= 0"),
      require(c.filter_size_map >= 0, "filter_size_map", ">= 0"),
      require(c.map_type == "ikd_tree" || c.map_type == "ivox", "map_type", "ikd_tree or ivox"),
      require(c.max_iteration >= 1, "max_iteration", ">= 1"),
      require(c.convergence_epsilon > 0, "convergence_epsilon", "> 0"),
      require(c.num_neighbors >= 3, "num_neighbors", ">= 3"),
      require(c.max_neighbor_distance > 0, "max_neighbor_distance", "> 0"),
      require(c.plane_threshold > 0, "plane_threshold", "> 0"),
      require(c.laser_point_cov > 0, "laser_point_cov", "> 0"),
      require(c.prior_rotation_std > 0 && c.prior_translation_std > 0, "prior_rotation_std/prior_translation_std", "> 0"),
      require(c.threads >= 1 && c.threads <= 256, "threads", "in 1..256"),
  };
  for (const Status& s : checks) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Result<std::unique_ptr<ScanToMapRegistration>> ScanToMapRegistration::Create(const std::vector<Point>& target,
                                                                             const RegistrationConfig& config) {
  if (Status s = ValidateRegistrationConfig(config); !s.ok()) return s;
  std::vector<map::MapPoint> points;
  points.reserve(target.size());
  std::uint64_t dropped = 0;
  for (const Point& p : target) {
    if (Plausible(p)) {
      points.push_back({p.x, p.y, p.z});
    } else {
      ++dropped;
    }
  }
  if (points.size() < static_cast<std::size_t>(config.num_neighbors)) {
    return Status(StatusCode::kInvalidArgument, "registration: the target cloud has " + std::to_string(points.size()) +
                                                    " usable points; at least num_neighbors are needed");
  }
  StageMaps maps;
  for (double scale : StageScales(config)) {
    Result<std::unique_ptr<map::PointMap>> map = BuildStageMap(points, config, scale);
    if (!map) return map.status();
    maps.push_back(std::move(*map));
  }
  return std::unique_ptr<ScanToMapRegistration>(new RegistrationImpl(config, std::move(maps), dropped));
}

}  // namespace sextant
