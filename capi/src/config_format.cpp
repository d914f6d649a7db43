// Formatting OdometryConfig fields by key. Doubles use the shortest text that parses back to the
// same bits (std::to_chars), so get-then-set is the identity. The capi test checks that every key
// of OdometryOptionKeys() is handled here, so a new engine option cannot be silently missing.
#include "config_format.hpp"

#include <array>
#include <charconv>
#include <cstddef>
#include <initializer_list>
#include <utility>

namespace sextant::capi {
namespace {

std::string Number(double v) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), result.ptr);
}

template <std::size_t N>
std::string List(const std::array<double, N>& values) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) text += (i == 0 ? "" : ",") + Number(values[i]);
  return text;
}

struct DoubleField {
  const char* key;
  double OdometryConfig::*field;
};
struct IntField {
  const char* key;
  int OdometryConfig::*field;
};

constexpr DoubleField kDoubles[] = {
    {"blind", &OdometryConfig::blind},
    {"det_range", &OdometryConfig::det_range},
    {"filter_size_surf", &OdometryConfig::filter_size_surf},
    {"filter_size_map", &OdometryConfig::filter_size_map},
    {"cube_side_length", &OdometryConfig::cube_side_length},
    {"map_insert_spacing", &OdometryConfig::map_insert_spacing},
    {"acc_cov", &OdometryConfig::acc_cov},
    {"gyr_cov", &OdometryConfig::gyr_cov},
    {"b_acc_cov", &OdometryConfig::b_acc_cov},
    {"b_gyr_cov", &OdometryConfig::b_gyr_cov},
    {"laser_point_cov", &OdometryConfig::laser_point_cov},
    {"time_offset_lidar_to_imu", &OdometryConfig::time_offset_lidar_to_imu},
    {"max_neighbor_distance", &OdometryConfig::max_neighbor_distance},
    {"plane_threshold", &OdometryConfig::plane_threshold},
    {"init_window", &OdometryConfig::init_window},
    {"gravity", &OdometryConfig::gravity},
    {"max_imu_gap", &OdometryConfig::max_imu_gap},
    {"max_clock_offset", &OdometryConfig::max_clock_offset},
    {"divergence_max_velocity", &OdometryConfig::divergence_max_velocity},
    {"divergence_max_residual_rms", &OdometryConfig::divergence_max_residual_rms},
    {"min_match_ratio", &OdometryConfig::min_match_ratio},
    {"stability_kappa", &OdometryConfig::stability_kappa},
    {"degeneracy_ratio", &OdometryConfig::degeneracy_ratio},
    {"ground_weight", &OdometryConfig::ground_weight},
};
constexpr IntField kInts[] = {
    {"point_filter_num", &OdometryConfig::point_filter_num},
    {"max_iteration", &OdometryConfig::max_iteration},
    {"num_neighbors", &OdometryConfig::num_neighbors},
    {"threads", &OdometryConfig::threads},
    {"adaptive_voxel_target", &OdometryConfig::adaptive_voxel_target},
    {"segment_min_cluster", &OdometryConfig::segment_min_cluster},
};

}  // namespace

Result<std::string> FormatOdometryOption(const OdometryConfig& config, std::string_view key) {
  for (const DoubleField& f : kDoubles) {
    if (key == f.key) return Number(config.*(f.field));
  }
  for (const IntField& f : kInts) {
    if (key == f.key) return std::to_string(config.*(f.field));
  }
  if (key == "map_type") return config.map_type;
  if (key == "extrinsic_T") return List(config.extrinsic_T);
  if (key == "extrinsic_R") return List(config.extrinsic_R);
  if (key == "extrinsic_est_en") return std::string(config.extrinsic_est_en ? "true" : "false");
  if (key == "lidar_only") return std::string(config.lidar_only ? "true" : "false");
  for (const auto& [name, field] : {std::pair{"adaptive_voxel", &OdometryConfig::adaptive_voxel},
                                    std::pair{"range_image_filter", &OdometryConfig::range_image_filter},
                                    std::pair{"stability_weighting", &OdometryConfig::stability_weighting},
                                    std::pair{"degeneracy_remap", &OdometryConfig::degeneracy_remap},
                                    std::pair{"overlap_map_insert", &OdometryConfig::overlap_map_insert}}) {
    if (key == name) return std::string(config.*field ? "true" : "false");
  }
  return Status(StatusCode::kNotFound, "unknown option '" + std::string(key) + "'");
}

}  // namespace sextant::capi
