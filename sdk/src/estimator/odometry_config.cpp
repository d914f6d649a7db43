// OdometryConfig by name: one table of keys shared by the C ABI, YAML files and the CLI.
#include <charconv>
#include <cmath>
#include <functional>
#include <string>

#include "sextant/odometry.hpp"

namespace sextant {
namespace {

using Setter = std::function<Status(OdometryConfig*, std::string_view)>;

struct Entry {
  const char* key;
  Setter set;
};

Status BadValue(std::string_view key, std::string_view value, const char* expected) {
  return Status(StatusCode::kInvalidArgument,
                "option " + std::string(key) + ": '" + std::string(value) + "' is not " + expected);
}

bool ParseNumber(std::string_view text, double* value) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

// "a,b,c" into exactly `n` numbers.
template <std::size_t N>
bool ParseList(std::string_view text, std::array<double, N>* out) {
  std::size_t i = 0;
  while (i < N) {
    const std::size_t comma = text.find(',');
    if (!ParseNumber(text.substr(0, comma), &(*out)[i])) return false;
    ++i;
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return i == N && text.find(',') == std::string_view::npos;
}

Entry Double(const char* key, double OdometryConfig::*field) {
  return {key, [key, field](OdometryConfig* c, std::string_view v) {
            double x = 0.0;
            if (!ParseNumber(v, &x)) return BadValue(key, v, "a number");
            c->*field = x;
            return Status::Ok();
          }};
}

Entry Int(const char* key, int OdometryConfig::*field) {
  return {key, [key, field](OdometryConfig* c, std::string_view v) {
            double x = 0.0;
            if (!ParseNumber(v, &x) || x != std::floor(x) || std::fabs(x) > 1e9) {
              return BadValue(key, v, "an integer");
            }
            c->*field = static_cast<int>(x);
            return Status::Ok();
          }};
}

Entry Bool(const char* key, bool OdometryConfig::*field) {
  return {key, [key, field](OdometryConfig* c, std::string_view v) {
            if (v == "true" || v == "1" || v == "on") {
              c->*field = true;
            } else if (v == "false" || v == "0" || v == "off") {
              c->*field = false;
            } else {
              return BadValue(key, v, "true or false");
            }
            return Status::Ok();
          }};
}

template <std::size_t N>
Entry List(const char* key, std::array<double, N> OdometryConfig::*field) {
  return {key, [key, field](OdometryConfig* c, std::string_view v) {
            std::array<double, N> values{};
            if (!ParseList(v, &values)) {
              return BadValue(key, v, N == 3 ? "3 comma-separated numbers" : "9 comma-separated numbers");
            }
            c->*field = values;
            return Status::Ok();
          }};
}

const std::vector<Entry>& Table() {
  static const std::vector<Entry> table = {
      Double("blind", &OdometryConfig::blind),
      Int("point_filter_num", &OdometryConfig::point_filter_num),
      Double("det_range", &OdometryConfig::det_range),
      Double("filter_size_surf", &OdometryConfig::filter_size_surf),
      Double("filter_size_map", &OdometryConfig::filter_size_map),
      Double("cube_side_length", &OdometryConfig::cube_side_length),
      Double("map_insert_spacing", &OdometryConfig::map_insert_spacing),
      {"map_type",
       [](OdometryConfig* c, std::string_view v) {
         if (v != "ikd_tree" && v != "ivox") return BadValue("map_type", v, "ikd_tree or ivox");
         c->map_type = std::string(v);
         return Status::Ok();
       }},
      Int("max_iteration", &OdometryConfig::max_iteration),
      Double("acc_cov", &OdometryConfig::acc_cov),
      Double("gyr_cov", &OdometryConfig::gyr_cov),
      Double("b_acc_cov", &OdometryConfig::b_acc_cov),
      Double("b_gyr_cov", &OdometryConfig::b_gyr_cov),
      Double("laser_point_cov", &OdometryConfig::laser_point_cov),
      List("extrinsic_T", &OdometryConfig::extrinsic_T),
      List("extrinsic_R", &OdometryConfig::extrinsic_R),
      Bool("extrinsic_est_en", &OdometryConfig::extrinsic_est_en),
      Double("time_offset_lidar_to_imu", &OdometryConfig::time_offset_lidar_to_imu),
      Int("num_neighbors", &OdometryConfig::num_neighbors),
      Double("max_neighbor_distance", &OdometryConfig::max_neighbor_distance),
      Double("plane_threshold", &OdometryConfig::plane_threshold),
      Double("init_window", &OdometryConfig::init_window),
      Double("gravity", &OdometryConfig::gravity),
      Int("threads", &OdometryConfig::threads),
      Bool("overlap_map_insert", &OdometryConfig::overlap_map_insert),
      Bool("lidar_only", &OdometryConfig::lidar_only),
      Double("max_imu_gap", &OdometryConfig::max_imu_gap),
      Double("max_clock_offset", &OdometryConfig::max_clock_offset),
      Double("divergence_max_velocity", &OdometryConfig::divergence_max_velocity),
      Double("divergence_max_residual_rms", &OdometryConfig::divergence_max_residual_rms),
      Double("min_match_ratio", &OdometryConfig::min_match_ratio),
      Bool("adaptive_voxel", &OdometryConfig::adaptive_voxel),
      Int("adaptive_voxel_target", &OdometryConfig::adaptive_voxel_target),
      Bool("range_image_filter", &OdometryConfig::range_image_filter),
      Int("segment_min_cluster", &OdometryConfig::segment_min_cluster),
      Bool("stability_weighting", &OdometryConfig::stability_weighting),
      Double("stability_kappa", &OdometryConfig::stability_kappa),
      Double("degeneracy_ratio", &OdometryConfig::degeneracy_ratio),
      Bool("degeneracy_remap", &OdometryConfig::degeneracy_remap),
      Double("ground_weight", &OdometryConfig::ground_weight),
  };
  return table;
}

Status Require(bool ok, const char* key, const char* rule) {
  return ok ? Status::Ok() : Status(StatusCode::kInvalidArgument, std::string("option ") + key + ": must be " + rule);
}

}  // namespace

Status SetOdometryOption(OdometryConfig* config, std::string_view key, std::string_view value) {
  for (const Entry& entry : Table()) {
    if (key == entry.key) return entry.set(config, value);
  }
  return Status(StatusCode::kNotFound, "unknown option '" + std::string(key) + "'");
}

std::vector<std::string> OdometryOptionKeys() {
  std::vector<std::string> keys;
  for (const Entry& entry : Table()) keys.emplace_back(entry.key);
  return keys;
}

Status ValidateOdometryConfig(const OdometryConfig& c) {
  const Status checks[] = {
      Require(c.blind >= 0, "blind", ">= 0"),
      Require(c.point_filter_num >= 1, "point_filter_num", ">= 1"),
      Require(c.det_range > 0, "det_range", "> 0"),
      Require(c.filter_size_surf >= 0, "filter_size_surf", ">= 0"),
      Require(c.filter_size_map >= 0, "filter_size_map", ">= 0"),
      Require(c.cube_side_length > 0, "cube_side_length", "> 0"),
      Require(c.map_insert_spacing >= 0 && c.map_insert_spacing <= 1, "map_insert_spacing", "in [0, 1]"),
      Require(c.map_type == "ikd_tree" || c.map_type == "ivox", "map_type", "ikd_tree or ivox"),
      Require(c.max_iteration >= 1, "max_iteration", ">= 1"),
      Require(c.acc_cov > 0 && c.gyr_cov > 0, "acc_cov/gyr_cov", "> 0"),
      Require(c.b_acc_cov > 0 && c.b_gyr_cov > 0, "b_acc_cov/b_gyr_cov", "> 0"),
      Require(c.laser_point_cov > 0, "laser_point_cov", "> 0"),
      Require(c.num_neighbors >= 3, "num_neighbors", ">= 3"),
      Require(c.max_neighbor_distance > 0, "max_neighbor_distance", "> 0"),
      Require(c.plane_threshold > 0, "plane_threshold", "> 0"),
      Require(c.init_window > 0, "init_window", "> 0"),
      Require(c.gravity > 0, "gravity", "> 0"),
      Require(c.threads >= 1 && c.threads <= 256, "threads", "in 1..256"),
      Require(c.max_imu_gap > 0, "max_imu_gap", "> 0"),
      Require(c.max_clock_offset > 0, "max_clock_offset", "> 0"),
      Require(c.divergence_max_velocity > 0, "divergence_max_velocity", "> 0"),
      Require(c.divergence_max_residual_rms > 0, "divergence_max_residual_rms", "> 0"),
      Require(c.min_match_ratio >= 0 && c.min_match_ratio < 1, "min_match_ratio", "in [0, 1)"),
      Require(c.adaptive_voxel_target >= 1, "adaptive_voxel_target", ">= 1"),
      Require(c.segment_min_cluster >= 1, "segment_min_cluster", ">= 1"),
      Require(c.stability_kappa > 0, "stability_kappa", "> 0"),
      Require(c.degeneracy_ratio >= 0 && c.degeneracy_ratio < 1, "degeneracy_ratio", "in [0, 1)"),
      Require(c.ground_weight > 0 && c.ground_weight <= 1000, "ground_weight", "in (0, 1000]"),
  };
  for (const Status& s : checks) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace sextant
